// Renders a one-sphere scene with the installed headers and checks the centre pixel is lit.
#include <whitted/whitted.hpp>

#include <cstdio>

int main() {
    using namespace whitted;
    using Ball = Object<Sphere<float>, SimpleMaterial<float>>;
    Scene<float, Ball> scene;
    scene.add(Ball{Sphere<float>({0, 0, 0}, 1), SimpleMaterial<float>(LightingProperties<float>{}), "ball"});
    scene.add(PointLight<float>{{0, 0, 10}});
    Image image(9, 9);
    render(scene, Camera<float>({0, 0, 5}, {0, 0, 0}, 0.6f, 1.0f), Settings{}, image);
    const Rgb<float> centre = image.at(4, 4);
    std::printf("centre pixel: %g %g %g\n", double(centre.r), double(centre.g), double(centre.b));
    return centre.r > 0.5f ? 0 : 1;
}
