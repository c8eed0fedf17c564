#include <catch2/catch.hpp>

#include <cmath>

#include <whitted/shape/cone.hpp>
#include <whitted/shape/sphere.hpp>
#include <whitted/shape/transformed.hpp>

#include "test_main_helpers.hpp"

using namespace whitted;

namespace {
template <class T>
ShapeHit<T> hit(const Cone<T>& cone, Vec3<T> o, Vec3<T> d) {
    return cone.intersect({o, d}, infinity<T>());
}
template <class T>
T f(const Vec3<T>& p) { return p.x * p.x + p.y * p.y - p.z * p.z; }
}  // namespace

TEMPLATE_TEST_CASE("rays along the cone's axis meet it at the apex", "[cone]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const Cone<T> cone;
    // From inside, downwards: the only boundary ahead is the apex.
    CHECK(hit<T>(cone, {0, 0, 5}, {0, 0, -1}).t == Approx(5.0));
    // From below through the lower nappe, which does not exist: enters at the apex.
    const ShapeHit<T> up = hit<T>(cone, {0, 0, -5}, {0, 0, 1});
    REQUIRE(up.hit());
    CHECK(up.t == Approx(5.0));
    // The normal at the apex is defined and finite.
    const Vec3<T> n = cone.normal({0, 0, 0});
    CHECK(n == Vec3<T>{0, 0, -1});
}

TEMPLATE_TEST_CASE("oblique rays hit the cone at the hand-derived roots", "[cone]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const Cone<T> cone;
    // Horizontal at z = 2 from x = −5: the cone spans |x| <= 2, so t = 3 and t = 7.
    const auto spans = cone.spans({{-5, 0, 2}, {1, 0, 0}});
    REQUIRE(spans.count == 1);
    CHECK(spans.spans[0].enter.t == Approx(3.0));
    CHECK(spans.spans[0].exit.t == Approx(7.0));
    // o = (0, −3, 1), d = (0, 1, ½): ¾t² − 7t + 8 = 0, t = (7 ± 5)/1.5.
    const auto tilted = cone.spans({{0, -3, 1}, {0, 1, T(0.5)}});
    REQUIRE(tilted.count == 1);
    CHECK(tilted.spans[0].enter.t == Approx(4.0 / 3.0));
    CHECK(tilted.spans[0].exit.t == Approx(8.0));
    CHECK(hit<T>(cone, {0, -3, 1}, {0, 1, T(0.5)}).t == Approx(4.0 / 3.0));
}

TEMPLATE_TEST_CASE("rays parallel to a generator line take the linear case", "[cone]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const Cone<T> cone;
    // From outside: (−3 + t, 0, t) has f = 9 − 6t, entering at t = 1.5.
    CHECK(hit<T>(cone, {-3, 0, 0}, {1, 0, 1}).t == Approx(1.5));
    // From inside, along the generator's direction: f = −1 − 2t stays negative, no exit.
    CHECK_FALSE(hit<T>(cone, {0, 0, 1}, {1, 0, 1}).hit());
    // From inside, against it: (−t, 0, 1 − t) has f = 2t − 1, leaving at t = ½.
    CHECK(hit<T>(cone, {0, 0, 1}, {-1, 0, -1}).t == Approx(0.5));
}

TEMPLATE_TEST_CASE("rays through the apex enter the upper nappe there", "[cone]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const Cone<T> cone;
    // Steeper than the cone, through the apex at t = 1: f = −3(t − 1)² <= 0 everywhere,
    // but only t >= 1 has z >= 0.
    CHECK(hit<T>(cone, {-1, 0, -2}, {1, 0, 2}).t == Approx(1.0));
    // Along a generator line through the apex: the line lies in the surface.
    CHECK(hit<T>(cone, {-1, 0, -1}, {1, 0, 1}).t == Approx(1.0));
    // Shallower than the cone, through the apex: touches the solid only at the apex.
    const auto touch = cone.spans({{-2, 0, -1}, {2, 0, 1}});
    if (!touch.empty()) CHECK(touch.spans[0].exit.t - touch.spans[0].enter.t <= T(1e-3));
}

TEMPLATE_TEST_CASE("tangent rays touch the cone along a generator, rays beside it miss", "[cone]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const Cone<T> cone;
    // In the tangent plane x = z, crossing the generator (s, 0, s) at (2, 0, 2): f = y².
    const ShapeHit<T> touch = hit<T>(cone, {2, -3, 2}, {0, 1, 0});
    REQUIRE(touch.hit());
    CHECK(touch.t == Approx(3.0));
    CHECK_FALSE(hit<T>(cone, {T(2.01), -3, 2}, {0, 1, 0}).hit());
    CHECK(hit<T>(cone, {T(1.99), -3, 2}, {0, 1, 0}).hit());
}

TEMPLATE_TEST_CASE("rays that only meet the lower nappe miss", "[cone]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const Cone<T> cone;
    CHECK_FALSE(hit<T>(cone, {-5, 0, -2}, {1, 0, 0}).hit());
    CHECK_FALSE(hit<T>(cone, {-5, 1, -3}, {1, 0, T(0.2)}).hit());
    CHECK(cone.spans({{-5, 0, -2}, {1, 0, 0}}).empty());
}

TEMPLATE_TEST_CASE("rays starting inside the cone hit it on the way out", "[cone]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const Cone<T> cone;
    CHECK(hit<T>(cone, {0, 0, 2}, {1, 0, 0}).t == Approx(2.0));
    CHECK(hit<T>(cone, {0, 0, 2}, {0, 0, 1}).hit() == false);  // up the axis: inside forever
}

TEMPLATE_TEST_CASE("cone normals match the numerical gradient of f", "[cone]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const Cone<T> cone;
    test::Rng rng(21);
    for (int i = 0; i < 2000; ++i) {
        // A point on the surface: (z cos φ, z sin φ, z).
        const double z = rng.uniform(0.01, 10), phi = rng.uniform(0, 6.283185307179586);
        const Vec3<double> p{z * std::cos(phi), z * std::sin(phi), z};
        const double h = 1e-6 * z;
        const Vec3<double> grad{(f(p + Vec3<double>{h, 0, 0}) - f(p - Vec3<double>{h, 0, 0})) / (2 * h),
                                (f(p + Vec3<double>{0, h, 0}) - f(p - Vec3<double>{0, h, 0})) / (2 * h),
                                (f(p + Vec3<double>{0, 0, h}) - f(p - Vec3<double>{0, 0, h})) / (2 * h)};
        const Vec3<T> n = cone.normal(Vec3<T>(p));
        CHECK(length(n) == Approx(1.0));
        CHECK(dot(Vec3<double>(n), normalize(grad)) == Approx(1.0).epsilon(1e-5));
    }
}

TEMPLATE_TEST_CASE("the cone's inside test is the sign of f on the upper half", "[cone]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const Cone<T> cone;
    test::Rng rng(22);
    for (int i = 0; i < 5000; ++i) {
        const Vec3<T> p = rng.in_box<T>(5);
        CHECK(cone.contains(p) == (f(p) <= T(0) && p.z >= T(0)));
    }
    CHECK_FALSE(cone.contains({0, 0, -1}));  // inside the mirror nappe: not in the solid
}

TEMPLATE_TEST_CASE("random hits on a placed cone lie on its surface", "[cone]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    test::Rng rng(23);
    int hits = 0;
    for (int i = 0; i < 3000; ++i) {
        const Transform<T> place = Transform<T>::translation(rng.in_box<T>(3)) *
                                   Transform<T>::rotation(rng.unit_vector<T>(), T(rng.uniform(0, 3))) *
                                   Transform<T>::scale(Vec3<T>{T(0.5), T(0.5), T(1)});  // half-angle atan(½)
        const Transformed<Cone<T>> cone(Cone<T>{}, place);
        const Ray<T> ray{rng.in_box<T>(8), rng.unit_vector<T>()};
        const ShapeHit<T> h = cone.intersect(ray, infinity<T>());
        if (!h.hit()) continue;
        ++hits;
        const Vec3<T> local = place.point_to_local(ray.at(h.t));
        const T scale = T(1) + length(local);
        CHECK(std::fabs(f(local)) <= T(2e3) * std::numeric_limits<T>::epsilon() * scale * scale);
        CHECK(local.z >= -T(1e3) * std::numeric_limits<T>::epsilon() * scale);
    }
    CHECK(hits > 300);
}

TEMPLATE_TEST_CASE("the finite cone is bounded by its base, the infinite one is not", "[cone][csg]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    CHECK_FALSE(Cone<T>{}.bounds().has_value());
    const FiniteCone<T> finite = finite_cone<T>(T(2));
    const auto box = finite.bounds();
    REQUIRE(box.has_value());
    CHECK(box->lower.x == Approx(-2.0));
    CHECK(box->upper.z == Approx(2.0));
    CHECK(box->lower.z == Approx(0.0));
    // A half-space tilted beyond the cone's 45° does not cap it.
    const Intersection<Cone<T>, HalfSpace<T>> open(Cone<T>{}, HalfSpace<T>({1, 0, T(0.5)}, {0, 0, 1}));
    CHECK_FALSE(open.bounds().has_value());
    // Placed and tilted, the bounds still hold every hit point.
    const Transform<T> place = Transform<T>::translation({1, 2, 3}) * Transform<T>::rotation({1, 0, 0}, T(2.5));
    const Transformed<FiniteCone<T>> placed(finite, place);
    const auto placed_box = placed.bounds();
    REQUIRE(placed_box.has_value());
    test::Rng rng(24);
    for (int i = 0; i < 2000; ++i) {
        const Ray<T> ray{rng.in_box<T>(6) + Vec3<T>{1, 2, 3}, rng.unit_vector<T>()};
        const ShapeHit<T> h = placed.intersect(ray, infinity<T>());
        if (h.hit()) {
            Bounds3<T> grown = *placed_box;
            grown.lower -= Vec3<T>(T(1e-4));
            grown.upper += Vec3<T>(T(1e-4));
            CHECK(grown.contains(ray.at(h.t)));
        }
    }
}

TEMPLATE_TEST_CASE("the finite cone's base is hit from below with the downward normal", "[cone][csg]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const FiniteCone<T> cone = finite_cone<T>();
    // From above, down the axis: the base cap at z = 1 first.
    const ShapeHit<T> h = cone.intersect({{T(0.3), 0, 5}, {0, 0, -1}}, infinity<T>());
    REQUIRE(h.hit());
    CHECK(h.t == Approx(4.0));
    CHECK(cone.normal({T(0.3), 0, 1}, h.surface) == Vec3<T>{0, 0, 1});
    // From the side at z = 0.5: the slanted surface at |x| = 0.5.
    const ShapeHit<T> side = cone.intersect({{-3, 0, T(0.5)}, {1, 0, 0}}, infinity<T>());
    REQUIRE(side.hit());
    CHECK(side.t == Approx(2.5));
    CHECK(side.surface == 0);
    // Above the cap at z = 1.5 the infinite cone would be hit; the finite one is not.
    CHECK_FALSE(cone.intersect({{-3, 0, T(1.5)}, {1, 0, 0}}, infinity<T>()).hit());
}

TEMPLATE_TEST_CASE("a NaN or infinite ray meets neither the cone nor the finite cone", "[cone]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const T nan = std::numeric_limits<T>::quiet_NaN(), inf = infinity<T>();
    const Cone<T> cone;
    const FiniteCone<T> finite = finite_cone<T>();
    for (const Ray<T>& bad : {Ray<T>{{nan, 0, 3}, {0, 0, -1}}, Ray<T>{{0, 0, 3}, {0, nan, -1}}, Ray<T>{{0, 0, 3}, {0, 0, nan}},
                              Ray<T>{{inf, 0, 3}, {0, 0, -1}}, Ray<T>{{0, 0, 3}, {0, 0, -inf}}, Ray<T>{{0, 0, 3}, {0, 0, 0}}}) {
        CHECK_FALSE(cone.intersect(bad, inf).hit());
        CHECK(cone.spans(bad).empty());
        CHECK_FALSE(finite.intersect(bad, inf).hit());
        CHECK(finite.spans(bad).empty());
    }
}

TEMPLATE_TEST_CASE("a finite cone needs a positive finite height", "[cone][csg]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    CHECK_THROWS_WITH(finite_cone<T>(T(0)), Catch::Contains("height"));
    CHECK_THROWS_WITH(finite_cone<T>(T(-1)), Catch::Contains("height"));
    CHECK_THROWS_WITH(finite_cone<T>(std::numeric_limits<T>::quiet_NaN()), Catch::Contains("height"));
    CHECK_THROWS_WITH(finite_cone<T>(infinity<T>()), Catch::Contains("height"));
    CHECK_NOTHROW(finite_cone<T>(T(1e-3)));
}

TEMPLATE_TEST_CASE("a placed cone hit from 1e7 away lands on its surface", "[cone]", WHITTED_TEST_SCALARS) {
    // The quadratic solved at the far origin would put the hit ~0.6 units off in double; the
    // placed shape moves the ray up to its bounds first.
    using T = TestType;
    const Transform<T> place = Transform<T>::translation({T(0.3), T(-0.2), T(0.1)}) *
                               Transform<T>::rotation({T(1), T(2), T(3)}, T(0.9)) * Transform<T>::scale(T(0.05));
    const Transformed<FiniteCone<T>> cone(finite_cone<T>(), place);
    test::Rng rng(143);
    int hits = 0;
    for (int i = 0; i < 2000; ++i) {
        const Vec3<T> aim = place.point_to_world(Vec3<T>{T(rng.uniform(-0.5, 0.5)), T(rng.uniform(-0.5, 0.5)), T(rng.uniform(0.2, 1))});
        const Vec3<T> origin = rng.unit_vector<T>() * T(1e7);
        const Ray<T> ray{origin, aim - origin};
        const ShapeHit<T> h = cone.intersect(ray, infinity<T>());
        if (!h.hit()) continue;
        ++hits;
        const Vec3<T> local = place.point_to_local(ray.at(h.t));
        // Distance to the cone's surface or its base, in world units (scale 0.05).
        const T side = std::fabs(std::sqrt(local.x * local.x + local.y * local.y) - local.z) / std::sqrt(T(2));
        const T base = std::fabs(local.z - T(1));
        // The ray's own float position at 1e7 is known to ~1 unit; in double to ~1e-9.
        const T tolerance = std::is_same_v<T, float> ? T(4) : T(1e-6);
        CHECK(std::fmin(side, base) * T(0.05) <= tolerance);
    }
    CHECK(hits > (std::is_same_v<T, float> ? 100 : 500));  // a float ray aimed from 1e7 strays by ~1
}

TEMPLATE_TEST_CASE("a placed shape's bounding-ball test drops only rays that miss it", "[cone][transform]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    // Transformed tells rays that pass the ball around its bounds (or leave it behind) they
    // miss, before the shape's own test. The truth: the inner shape asked about the ray carried
    // into its frame, with nothing skipped. From within 8 bounding radii (no far-ray shift) the
    // two must agree bit for bit, whatever the ray.
    test::Rng rng(25);
    int hits = 0, misses = 0;
    auto check = [&](const auto& inner, const Transform<T>& place) {
        const Transformed placed(inner, place);
        const auto box = placed.bounds();
        REQUIRE(box.has_value());
        const Vec3<T> centre = (box->lower + box->upper) * T(0.5);
        const T radius = length(box->upper - box->lower) * T(0.5);
        for (int i = 0; i < 1500; ++i) {
            const Vec3<T> origin = centre + rng.unit_vector<T>() * T(rng.uniform(0, 7.9) * double(radius));
            // Aimed at the bounds (grazing the shape's silhouettes) or anywhere.
            const Vec3<T> aim = centre + rng.in_box<T>(double(radius) * 0.8);
            const Ray<T> ray{origin, i % 3 == 0 ? rng.unit_vector<T>() : aim - origin};
            const ShapeHit<T> truth = inner.intersect(place.ray_to_local(ray), infinity<T>());
            const ShapeHit<T> h = placed.intersect(ray, infinity<T>());
            INFO("ray " << i);
            REQUIRE(h.hit() == truth.hit());
            if (truth.hit()) {
                CHECK(h.t == truth.t);
                CHECK(h.surface == truth.surface);
            }
            (truth.hit() ? hits : misses)++;
        }
    };
    for (int k = 0; k < 4; ++k) {
        const Transform<T> place = Transform<T>::translation(rng.in_box<T>(5)) *
                                   Transform<T>::rotation(rng.unit_vector<T>(), T(rng.uniform(0, 3))) *
                                   Transform<T>::scale(Vec3<T>{T(rng.uniform(0.3, 2)), T(rng.uniform(0.3, 2)), T(rng.uniform(0.3, 2))});
        check(finite_cone<T>(), place);
        check(Sphere<T>(Vec3<T>{T(0.2), T(-0.1), T(0.3)}, T(0.9)), place);
    }
    // Both kinds of ray occur often enough to matter.
    CHECK(hits > 2000);
    CHECK(misses > 2000);
}
