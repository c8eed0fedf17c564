#include <catch2/catch.hpp>

#include <whitted/whitted.hpp>

#include "test_main_helpers.hpp"

using namespace whitted;

namespace {
using test::Ball;
using test::Ground;
template <class T>
SimpleMaterial<T> plain() { return SimpleMaterial<T>(LightingProperties<T>{}); }
}  // namespace

TEMPLATE_TEST_CASE("the scene's nearest hit is the nearest over all object types", "[scene]", float, double) {
    using T = TestType;
    Scene<T, Ball<T>, Ground<T>> scene;
    scene.add(Ball<T>{Sphere<T>({0, 0, 5}, 1), plain<T>(), "far ball"});
    scene.add(Ball<T>{Sphere<T>({0, 0, 2}, T(0.5)), plain<T>(), "near ball"});
    scene.add(Ground<T>{Plane<T>({0, 0, -1}, {0, 0, 8}), plain<T>(), "ceiling"});

    const SceneHit<T> h = scene.intersect({{0, 0, 0}, {0, 0, 1}});
    REQUIRE(h.hit());
    CHECK(h.t == Approx(1.5));
    scene.visit(h, [](const auto& object) { CHECK(object.name == "near ball"); });

    // Sideways the ceiling is the only thing in the way.
    const SceneHit<T> up = scene.intersect({{3, 0, 0}, {0, 0, 1}});
    REQUIRE(up.hit());
    CHECK(up.t == Approx(8.0));
    CHECK(up.type_index == 1);
    CHECK_FALSE(scene.intersect({{3, 0, 0}, {0, 0, -1}}).hit());
}

TEMPLATE_TEST_CASE("brute-force nearest hit agrees with the scene query for random rays", "[scene]", float, double) {
    using T = TestType;
    test::Rng rng(5);
    Scene<T, Ball<T>> scene;
    std::vector<Sphere<T>> spheres;
    for (int i = 0; i < 30; ++i) {
        spheres.emplace_back(rng.in_box<T>(10), T(rng.uniform(0.2, 2)));
        scene.add(Ball<T>{spheres.back(), plain<T>(), "ball"});
    }
    for (int i = 0; i < 2000; ++i) {
        const Ray<T> ray{rng.in_box<T>(15), rng.unit_vector<T>()};
        T best = infinity<T>();
        for (const auto& s : spheres) {
            const ShapeHit<T> h = s.intersect(ray, infinity<T>());
            if (h.hit() && h.t < best) best = h.t;
        }
        const SceneHit<T> h = scene.intersect(ray);
        CHECK(h.t == best);
        CHECK(scene.occluded(ray, infinity<T>()) == (best < infinity<T>()));
    }
}

TEMPLATE_TEST_CASE("shadow queries see only blockers before the light", "[scene]", float, double) {
    using T = TestType;
    Scene<T, Ball<T>> scene;
    scene.add(Ball<T>{Sphere<T>({0, 0, 5}, 1), plain<T>(), "ball"});
    const Ray<T> to_light{{0, 0, 0}, {0, 0, 10}};  // light at t = 1
    CHECK(scene.occluded(to_light, T(1)));
    const Ray<T> to_near_light{{0, 0, 0}, {0, 0, 3}};  // light in front of the ball
    CHECK_FALSE(scene.occluded(to_near_light, T(1)));
}

TEST_CASE("a light with a non-finite position is rejected", "[scene]") {
    Scene<double, Ball<double>> scene;
    CHECK_THROWS_WITH(scene.add(PointLight<double>{{0, 0, std::numeric_limits<double>::infinity()}}), Catch::Contains("light"));
}
