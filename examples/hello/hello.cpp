// A red ball and a mirror ball on a floor, under one light, written to hello.png.
#include <whitted/io/image_io.hpp>  // whitted::image_io: PNG and EXR files
#include <whitted/whitted.hpp>       // whitted::whitted: the header-only core

int main() {
    using namespace whitted;
    using Ball = Object<Sphere<float>, SimpleMaterial<float>>;
    using Floor = Object<Plane<float>, SimpleMaterial<float>>;

    LightingProperties<float> red, mirror, grey;
    red.diffuse = {0.8f, 0.1f, 0.1f};
    mirror.diffuse = {0.05f, 0.05f, 0.05f};
    mirror.reflectivity = 0.9f;
    grey.diffuse = {0.5f, 0.5f, 0.5f};
    grey.specular = {0, 0, 0};

    Scene<float, Ball, Floor> scene;  // the object types are fixed at compile time: no virtual calls
    scene.add(Ball{Sphere<float>({-1.1f, 0, 1}, 1), SimpleMaterial<float>(red), "red ball"});
    scene.add(Ball{Sphere<float>({1.1f, 0.5f, 1}, 1), SimpleMaterial<float>(mirror), "mirror ball"});
    scene.add(Floor{Plane<float>({0, 0, 1}, {0, 0, 0}), SimpleMaterial<float>(grey), "floor"});
    scene.add(PointLight<float>{{4, -5, 8}});
    scene.background = {0.3f, 0.5f, 0.8f};

    // World up is +z; look from the front, a little above, at the balls' centres.
    const Camera<float> camera({0, -7, 2.5f}, {0, 0, 1}, 0.7f, 640.0f / 480.0f);
    Image image(640, 480);
    render(scene, camera, Settings{}, image);
    write_image(image, "hello.png");  // 8-bit sRGB; throws std::runtime_error naming the file on failure
}
