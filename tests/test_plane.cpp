#include <catch2/catch.hpp>

#include <limits>

#include <whitted/shape/plane.hpp>

#include "test_main_helpers.hpp"

using namespace whitted;

TEMPLATE_TEST_CASE("a ray hits a plane at the analytic distance from either side", "[plane]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const Plane<T> floor({0, 0, 2}, {0, 0, 1});  // z = 1, normal length 2 is normalised
    CHECK(floor.intersect({{0, 0, 5}, {0, 0, -1}}, infinity<T>()).t == Approx(4.0));
    CHECK(floor.intersect({{0, 0, -3}, {0, 0, 2}}, infinity<T>()).t == Approx(2.0));
    // Oblique: from (0,0,3) along (1,0,−1): 2 units down at t = 2.
    CHECK(floor.intersect({{0, 0, 3}, {1, 0, -1}}, infinity<T>()).t == Approx(2.0));
}

TEMPLATE_TEST_CASE("rays parallel to or leaving a plane miss it", "[plane]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const Plane<T> floor({0, 0, 1}, {0, 0, 0});
    CHECK_FALSE(floor.intersect({{0, 0, 1}, {1, 0, 0}}, infinity<T>()).hit());
    CHECK_FALSE(floor.intersect({{0, 0, 0}, {1, 0, 0}}, infinity<T>()).hit());  // in the plane
    CHECK_FALSE(floor.intersect({{0, 0, 1}, {0, 0, 1}}, infinity<T>()).hit());
    CHECK_FALSE(floor.intersect({{0, 0, 1}, {0, 0, -1}}, T(0.5)).hit());
}

TEMPLATE_TEST_CASE("a plane's spans are the half-line below it", "[plane]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const Plane<T> floor({0, 0, 1}, {0, 0, 0});
    const auto down = floor.spans({{0, 0, 2}, {0, 0, -1}});
    REQUIRE(down.count == 1);
    CHECK(down.spans[0].enter.t == Approx(2.0));
    CHECK(down.spans[0].exit.t == infinity<T>());
    const auto parallel_below = floor.spans({{0, 0, -1}, {1, 0, 0}});
    REQUIRE(parallel_below.count == 1);
    CHECK(parallel_below.spans[0].enter.t == -infinity<T>());
    CHECK(floor.spans({{0, 0, 1}, {1, 0, 0}}).empty());
}

TEMPLATE_TEST_CASE("a plane's normal, inside test and local frame", "[plane]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const Plane<T> p({1, 1, 0}, {1, 0, 0});
    const Vec3<T> n = p.normal({0, 0, 0});
    CHECK(length(n) == Approx(1.0));
    CHECK(n.x == Approx(std::sqrt(0.5)));
    CHECK(p.contains({0, 0, 0}));
    CHECK_FALSE(p.contains({2, 2, 0}));
    // The material frame is anchored at the point the plane was given, so patterns move with it.
    CHECK(length(p.local_point({1, 0, 0})) <= T(1e-6));
    // Local coordinates: the third is the signed height above the plane.
    CHECK(p.local_point({2, 2, 5}).z == Approx(p.signed_distance({2, 2, 5})));
    CHECK_FALSE(p.bounds().has_value());
}

TEMPLATE_TEST_CASE("an axis-aligned plane's refined hit points lie at local height exactly 0", "[plane]", WHITTED_TEST_SCALARS) {
    // What lets a procedural material on a floor or wall evaluate 2-D noise (the lookups on a
    // lattice plane skip its far corners, material/noise.hpp): refine() puts the hit on the
    // plane exactly, at any offset, from any ray.
    using T = TestType;
    test::Rng rng(21);
    const Vec3<T> axes[] = {{0, 0, 1}, {0, 0, -1}, {1, 0, 0}, {0, -1, 0}};
    for (const Vec3<T>& n : axes)
        for (const T offset : {T(0), T(-1), T(0.37), T(1000), T(-12345.6), T(1e6)}) {
            const Vec3<T> anchor = n * offset;
            const Plane<T> plane(n, anchor);
            int hits = 0;
            for (int i = 0; i < 2000; ++i) {
                const Ray<T> ray{anchor + n * T(5) + rng.in_box<T>(10), rng.unit_vector<T>()};
                const ShapeHit<T> h = plane.intersect(ray, infinity<T>());
                if (!(h.t < infinity<T>())) continue;
                ++hits;
                CHECK(plane.local_point(plane.refine(ray.at(h.t)).point).z == T(0));
            }
            CHECK(hits > 500);
        }
}

TEMPLATE_TEST_CASE("a plane with a zero normal is rejected", "[plane]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    CHECK_THROWS_WITH(Plane<T>({0, 0, 0}, {0, 0, 0}), Catch::Contains("normal"));
    CHECK_THROWS(Plane<T>({0, 0, std::numeric_limits<T>::infinity()}, {0, 0, 0}));
}
