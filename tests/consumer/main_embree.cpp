// Links whitted::embree from the installed package and traces one ray through Embree.
#include <whitted/embree/embree_scene.hpp>
#include <whitted/whitted.hpp>

int main() {
    using namespace whitted;
    using Ball = Object<Sphere<float>, SimpleMaterial<float>>;
    Scene<float, Ball> scene;
    scene.add(Ball{Sphere<float>({0, 0, 0}, 1), SimpleMaterial<float>(LightingProperties<float>{}), "ball"});
    const EmbreeScene<float, Ball> embree(std::move(scene));
    const SceneHit<float> hit = embree.intersect({{0, 0, 5}, {0, 0, -1}});
    return hit.hit() && hit.t > 3.99f && hit.t < 4.01f ? 0 : 1;
}
