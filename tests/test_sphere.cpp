#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include <whitted/shape/sphere.hpp>

#include "test_main_helpers.hpp"

using namespace whitted;

TEMPLATE_TEST_CASE("a ray from outside hits a sphere at the analytic distance", "[sphere]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const Sphere<T> s({0, 0, 0}, 2);
    const ShapeHit<T> h = s.intersect({{0, 0, -5}, {0, 0, 1}}, infinity<T>());
    REQUIRE(h.hit());
    CHECK(h.t == Approx(3.0));
    // A direction of length 4 reaches the same point at a quarter of the parameter.
    CHECK(s.intersect({{0, 0, -5}, {0, 0, 4}}, infinity<T>()).t == Approx(0.75));
    // Off-axis: o = (1, 0, -5), d = z: the chord starts at z = −sqrt(4 − 1).
    CHECK(s.intersect({{1, 0, -5}, {0, 0, 1}}, infinity<T>()).t == Approx(5.0 - std::sqrt(3.0)));
}

TEMPLATE_TEST_CASE("a ray from inside a sphere hits it on the way out", "[sphere]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const Sphere<T> s({1, 2, 3}, 2);
    CHECK(s.intersect({{1, 2, 3}, {1, 0, 0}}, infinity<T>()).t == Approx(2.0));
    CHECK(s.intersect({{1, 2, 4}, {0, 0, -1}}, infinity<T>()).t == Approx(3.0));
}

TEMPLATE_TEST_CASE("a ray starting on a sphere finds only the far side", "[sphere]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const Sphere<T> s({0, 0, 0}, 2);
    // Inward: the root at t = 0 is not in (0, tmax]; the far side is 4 away.
    CHECK(s.intersect({{0, 0, -2}, {0, 0, 1}}, infinity<T>()).t == Approx(4.0));
    // Outward: nothing.
    CHECK_FALSE(s.intersect({{0, 0, -2}, {0, 0, -1}}, infinity<T>()).hit());
}

TEMPLATE_TEST_CASE("tangent rays touch a sphere, rays just outside miss it", "[sphere]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const Sphere<T> s({0, 0, 0}, 2);
    const ShapeHit<T> touch = s.intersect({{2, 0, -5}, {0, 0, 1}}, infinity<T>());
    REQUIRE(touch.hit());
    CHECK(touch.t == Approx(5.0));
    CHECK_FALSE(s.intersect({{T(2.001), 0, -5}, {0, 0, 1}}, infinity<T>()).hit());
    CHECK(s.intersect({{T(1.999), 0, -5}, {0, 0, 1}}, infinity<T>()).hit());
}

TEMPLATE_TEST_CASE("spheres behind the ray or beyond tmax are not hit", "[sphere]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const Sphere<T> s({0, 0, 0}, 1);
    CHECK_FALSE(s.intersect({{0, 0, 5}, {0, 0, 1}}, infinity<T>()).hit());
    CHECK_FALSE(s.intersect({{0, 0, -5}, {0, 0, 1}}, T(3.9)).hit());
    CHECK(s.intersect({{0, 0, -5}, {0, 0, 1}}, T(4)).hit());
    CHECK_FALSE(s.intersect({{5, 0, -5}, {0, 0, 1}}, infinity<T>()).hit());
}

TEMPLATE_TEST_CASE("random hits lie on the sphere and normals are radial unit vectors", "[sphere]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    using test::Reference;
    test::Rng rng(4);
    const T tolerance = T(64) * std::numeric_limits<T>::epsilon();
    int hits = 0;
    for (int i = 0; i < 5000; ++i) {
        const Sphere<T> s(rng.in_box<T>(10), T(rng.uniform(0.1, 5)));
        // Aim near the sphere so that most rays hit (some graze, some miss).
        const Vec3<T> origin = rng.in_box<T>(20);
        const Vec3<T> aim = s.center() + rng.unit_vector<T>() * (s.radius() * T(rng.uniform(0, 1.2)));
        const Ray<T> ray{origin, normalize(aim - origin) * T(rng.uniform(0.1, 10))};
        const ShapeHit<T> h = s.intersect(ray, infinity<T>());
        if (!h.hit()) continue;
        ++hits;
        const Vec3<T> p = ray.at(h.t);
        const Reference distance = length(test::widen(p) - test::widen(s.center()));
        CHECK(std::fabs(distance - Reference(s.radius())) <=
              Reference(tolerance) * (Reference(s.radius()) + Reference(length(ray.origin - s.center()))));
        const Vec3<T> n = s.normal(p);
        CHECK(length(n) == Approx(1.0).epsilon(1e-5));
        CHECK(dot(n, normalize(p - s.center())) == Approx(1.0).epsilon(1e-5));
    }
    CHECK(hits > 3000);
}

TEMPLATE_TEST_CASE("a distant small sphere is hit at the right distance", "[sphere]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const Sphere<T> s({0, 0, T(1e4)}, T(1));
    const ShapeHit<T> h = s.intersect({{0, 0, 0}, {0, 0, 1}}, infinity<T>());
    REQUIRE(h.hit());
    CHECK(h.t == Approx(1e4 - 1).epsilon(1e-6));
    // Off-centre by 0.6: chord starts at 1e4 − 0.8.
    const ShapeHit<T> off = s.intersect({{T(0.6), 0, 0}, {0, 0, 1}}, infinity<T>());
    REQUIRE(off.hit());
    CHECK(off.t == Approx(1e4 - 0.8).epsilon(1e-6));
}

TEMPLATE_TEST_CASE("the inside test agrees with the distance to the centre", "[sphere]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const Sphere<T> s({1, 1, 1}, 1);
    CHECK(s.contains({1, 1, 1}));
    CHECK(s.contains({1, 1, T(1.99)}));
    CHECK_FALSE(s.contains({1, 1, T(2.01)}));
    REQUIRE(s.bounds());
    // c ± r rounded outward: the exact box and at most an ulp more.
    const T below_zero = -std::numeric_limits<T>::denorm_min(), above_two = std::nextafter(T(2), T(3));
    for (int axis = 0; axis < 3; ++axis) {
        CHECK(s.bounds()->lower[axis] <= T(0));
        CHECK(s.bounds()->lower[axis] >= below_zero);
        CHECK(s.bounds()->upper[axis] >= T(2));
        CHECK(s.bounds()->upper[axis] <= above_two);
    }
}

TEMPLATE_TEST_CASE("sphere bounds hold the exact sphere at every magnitude", "[sphere]", WHITTED_TEST_SCALARS) {
    // c ± r rounded to nearest can cut a sliver off the sphere (a float sphere of
    // radius 0.33 at 1e6 lost its cap); the box is checked against long double arithmetic.
    using T = TestType;
    test::Rng rng(140);
    for (int i = 0; i < 20000; ++i) {
        const long double magnitude = std::pow(10.0L, rng.uniform(-4, 7));
        const Vec3<T> c = rng.in_box<T>(double(magnitude));
        const T r = T(double(magnitude) * std::pow(10.0, rng.uniform(-9, 0)));
        const Sphere<T> s(c, r);
        const Bounds3<T> b = *s.bounds();
        for (int axis = 0; axis < 3; ++axis) {
            CHECK((long double)b.lower[axis] <= (long double)c[axis] - (long double)r);
            CHECK((long double)b.upper[axis] >= (long double)c[axis] + (long double)r);
        }
    }
}

TEMPLATE_TEST_CASE("invalid spheres are rejected and invalid rays miss", "[sphere]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    CHECK_THROWS_WITH(Sphere<T>({0, 0, 0}, T(-1)), Catch::Contains("radius"));
    CHECK_THROWS_WITH(Sphere<T>({0, 0, 0}, T(0)), Catch::Contains("radius"));
    CHECK_THROWS(Sphere<T>({std::numeric_limits<T>::quiet_NaN(), 0, 0}, T(1)));
    const Sphere<T> s({0, 0, 0}, 1);
    const T nan = std::numeric_limits<T>::quiet_NaN();
    CHECK_FALSE(s.intersect({{0, 0, -5}, {0, 0, 0}}, infinity<T>()).hit());
    CHECK_FALSE(s.intersect({{0, 0, nan}, {0, 0, 1}}, infinity<T>()).hit());
    CHECK_FALSE(s.intersect({{0, 0, -5}, {nan, 0, 1}}, infinity<T>()).hit());
}
