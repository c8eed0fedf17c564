// Renders a one-sphere scene with the installed headers and checks the centre pixel is lit;
// checks <whitted/version.hpp> against the version of the package CMake found; prints the
// packet width the consumer's flags give ("lanes: N").
#include <whitted/version.hpp>
#include <whitted/whitted.hpp>

#include <cstdio>
#include <string_view>

int main() {
    using namespace whitted;
    if (version_string != std::string_view(PACKAGE_VERSION)) {
        std::printf("version.hpp says %s, the package %s\n", WHITTED_VERSION_STRING, PACKAGE_VERSION);
        return 1;
    }
    using Ball = Object<Sphere<float>, SimpleMaterial<float>>;
    Scene<float, Ball> scene;
    scene.add(Ball{Sphere<float>({0, 0, 0}, 1), SimpleMaterial<float>(LightingProperties<float>{}), "ball"});
    scene.add(PointLight<float>{{0, 0, 10}});
    Image image(9, 9);
    render(scene, Camera<float>({0, 0, 5}, {0, 0, 0}, 0.6f, 1.0f), Settings{}, image);
    const Rgb<float> centre = image.at(4, 4);
    std::printf("centre pixel: %g %g %g\n", double(centre.r), double(centre.g), double(centre.b));
    std::printf("lanes: %d\n", Lanes<Packet<float>>::size);
    return centre.r > 0.5f ? 0 : 1;
}
