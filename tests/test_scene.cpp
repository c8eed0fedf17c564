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

TEMPLATE_TEST_CASE("the scene's nearest hit is the nearest over all object types", "[scene]", WHITTED_TEST_SCALARS) {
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

TEMPLATE_TEST_CASE("brute-force nearest hit agrees with the scene query for random rays", "[scene]", WHITTED_TEST_SCALARS) {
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

TEMPLATE_TEST_CASE("shadow queries see only blockers before the light", "[scene]", WHITTED_TEST_SCALARS) {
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

TEST_CASE("a light with a negative colour is rejected", "[scene]") {
    Scene<double, Ball<double>> scene;
    CHECK_THROWS_WITH(scene.add(PointLight<double>{{0, 0, 5}, Rgb<double>(1, -0.1, 1)}), Catch::Contains("negative"));
    CHECK_NOTHROW(scene.add(PointLight<double>{{0, 0, 5}, Rgb<double>(0, 0, 0)}));
}

TEMPLATE_TEST_CASE("spheres whose squared size overflows are rejected", "[scene][sphere]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const T huge = std::sqrt(std::numeric_limits<T>::max()) * T(2);
    CHECK_THROWS_WITH(Sphere<T>({0, 0, 0}, huge), Catch::Contains("overflow"));
    CHECK_THROWS_WITH(Sphere<T>({huge, 0, 0}, T(1)), Catch::Contains("overflow"));
    // The largest accepted sphere can be hit and does not contain everything.
    const T big = std::sqrt(std::numeric_limits<T>::max()) / T(8);
    const Sphere<T> s({0, 0, 0}, big);
    CHECK(s.intersect({{T(2) * big, 0, 0}, {-1, 0, 0}}, infinity<T>()).hit());
    CHECK_FALSE(s.contains({T(2) * big, 0, 0}));
}

TEST_CASE("a material whose reflectivity and transparency add up to more than 1 is rejected", "[scene][refraction]") {
    LightingProperties<double> p;
    p.reflectivity = 0.5;
    p.transparency = Rgb<double>(0.2, 0.6, 0.2);
    CHECK_THROWS_WITH(GlassMaterial<double>(p), Catch::Contains("reflectivity + transparency"));
    p.transparency = Rgb<double>(0.2, 0.5, 0.2);
    CHECK_NOTHROW(GlassMaterial<double>(p));
}

TEMPLATE_TEST_CASE("a ray trapped by total internal reflection gains no energy", "[scene][refraction]", WHITTED_TEST_SCALARS) {
    // A glass ball of index 3, the ray starting inside it at a grazing angle: every bounce is
    // totally reflected, so with reflectivity + transparency <= 1 the colour stays within the
    // brightest thing it can see (the background) — not the 3.7e18 of an unchecked material.
    using T = TestType;
    using Glass = Object<Sphere<T>, GlassMaterial<T>>;
    LightingProperties<T> p;
    p.ambient = Rgb<T>(T(0));
    p.diffuse = Rgb<T>(T(0));
    p.specular = Rgb<T>(T(0));
    p.reflectivity = T(0.05);
    p.transparency = Rgb<T>(T(0.95));
    p.index_of_refraction = T(3);
    Scene<T, Glass> scene;
    scene.background = Rgb<T>(T(1));
    scene.add(Glass{Sphere<T>({0, 0, 0}, 1), GlassMaterial<T>(p), "glass"});
    Settings settings;
    settings.max_depth = 64;
    settings.min_contribution = 0;
    const Rgb<T> c = trace(scene, Ray<T>{{T(0.99), 0, 0}, {0, 1, T(0.05)}}, settings);
    CHECK(is_finite(c));
    CHECK(max_channel(c) <= T(1) + T(1e-4));
}
