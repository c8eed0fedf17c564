#include <catch2/catch.hpp>

#include <numbers>

#include <whitted/math/transform.hpp>

#include "test_main_helpers.hpp"

using namespace whitted;

TEMPLATE_TEST_CASE("cross product is orthogonal to both operands and follows the right hand", "[vec]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const Vec3<T> x{1, 0, 0}, y{0, 1, 0};
    CHECK(cross(x, y) == Vec3<T>{0, 0, 1});
    test::Rng rng(1);
    for (int i = 0; i < 100; ++i) {
        const Vec3<T> a = rng.unit_vector<T>(), b = rng.unit_vector<T>();
        const Vec3<T> c = cross(a, b);
        CHECK(std::abs(dot(c, a)) <= T(1e-5));
        CHECK(std::abs(dot(c, b)) <= T(1e-5));
    }
}

TEMPLATE_TEST_CASE("reflection keeps the tangential part and negates the normal part", "[vec]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const Vec3<T> n{0, 0, 1};
    const Vec3<T> r = reflect(Vec3<T>{1, 2, -3}, n);
    CHECK(r == Vec3<T>{1, 2, 3});
}

TEMPLATE_TEST_CASE("a transform and its inverse round-trip points and keep ray parameters", "[transform]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    test::Rng rng(2);
    for (int i = 0; i < 50; ++i) {
        const Transform<T> xf = Transform<T>::translation(rng.in_box<T>(10)) *
                                Transform<T>::rotation(rng.unit_vector<T>(), T(rng.uniform(0, 6))) *
                                Transform<T>::scale(Vec3<T>{T(rng.uniform(0.5, 2)), T(rng.uniform(0.5, 2)), T(rng.uniform(0.5, 2))});
        const Vec3<T> p = rng.in_box<T>(5);
        const Vec3<T> back = xf.point_to_local(xf.point_to_world(p));
        CHECK(length(back - p) <= T(1e-4) * (T(1) + length(p)));

        const Ray<T> world{rng.in_box<T>(5), rng.unit_vector<T>()};
        const Ray<T> local = xf.ray_to_local(world);
        const T t = T(rng.uniform(0, 10));
        CHECK(length(xf.point_to_world(local.at(t)) - world.at(t)) <= T(1e-4) * (T(1) + length(world.at(t))));
    }
}

TEMPLATE_TEST_CASE("normals transform by the inverse transpose and stay perpendicular to surfaces", "[transform]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const Transform<T> xf = Transform<T>::rotation({1, 1, 0}, T(0.7)) * Transform<T>::scale(Vec3<T>{3, 1, T(0.5)});
    const Vec3<T> tangent{1, -1, 2}, normal = normalize(cross(tangent, Vec3<T>{0, 1, 1}));
    CHECK(std::abs(dot(normalize(xf.vector_to_world(tangent)), normalize(xf.normal_to_world(normal)))) <= T(1e-5));
}

TEST_CASE("a singular transform is rejected with a clear error", "[transform]") {
    CHECK_THROWS_WITH(Transform<double>::scale(Vec3<double>{1, 0, 1}), Catch::Contains("singular"));
}
