#include <catch2/catch.hpp>

#include <cmath>

#include <whitted/shape/cone.hpp>
#include <whitted/shape/csg.hpp>
#include <whitted/shape/sphere.hpp>

#include "test_main_helpers.hpp"

using namespace whitted;
using test::Reference;

namespace {

/// A random tree of one kind, built for scalar type U from fixed parameters so that the T
/// tree and its long double twin describe the same solid (parameters rounded to T first).
struct TreeParameters {
    Vec3<double> c1, c2, c3, cone_at, plane_normal;
    double r1, r2, r3, plane_offset;

    static TreeParameters random(test::Rng& rng) {
        TreeParameters p;
        p.c1 = rng.in_box<double>(1);
        p.c2 = p.c1 + rng.unit_vector<double>() * rng.uniform(0.3, 1.5);
        p.c3 = rng.in_box<double>(1);
        p.cone_at = rng.in_box<double>(1) - Vec3<double>{0, 0, 1};
        p.plane_normal = rng.unit_vector<double>();
        p.r1 = rng.uniform(0.5, 1.5);
        p.r2 = rng.uniform(0.5, 1.5);
        p.r3 = rng.uniform(0.5, 1.5);
        p.plane_offset = rng.uniform(-0.5, 0.5);
        return p;
    }
    template <class T>
    TreeParameters rounded_to() const {
        auto r = [](double x) { return double(T(x)); };
        auto rv = [&](const Vec3<double>& v) { return Vec3<double>{r(v.x), r(v.y), r(v.z)}; };
        return {rv(c1), rv(c2), rv(c3), rv(cone_at), rv(plane_normal), r(r1), r(r2), r(r3), r(plane_offset)};
    }
};

template <class U>
Sphere<U> sphere(const Vec3<double>& c, double r) { return Sphere<U>(Vec3<U>(c), U(r)); }

template <class U>
auto make_intersection(const TreeParameters& p) { return Intersection<Sphere<U>, Sphere<U>>(sphere<U>(p.c1, p.r1), sphere<U>(p.c2, p.r2)); }
template <class U>
auto make_union(const TreeParameters& p) { return Union<Sphere<U>, Sphere<U>>(sphere<U>(p.c1, p.r1), sphere<U>(p.c2, p.r2)); }
template <class U>
auto make_difference(const TreeParameters& p) { return Difference<Sphere<U>, Sphere<U>>(sphere<U>(p.c1, p.r1), sphere<U>(p.c2, p.r2)); }
template <class U>
auto make_cone_cut(const TreeParameters& p) {
    // A finite cone placed off-centre minus a sphere.
    return Difference<Transformed<FiniteCone<U>>, Sphere<U>>(
        Transformed<FiniteCone<U>>(finite_cone<U>(U(2)), Transform<U>::translation(Vec3<U>(p.cone_at))),
        sphere<U>(p.c3, p.r3 * 0.6));
}
template <class U>
auto make_nested(const TreeParameters& p) {
    // Three levels: (S1 ∪ S2) − (S3 ∩ H).
    using Cut = Intersection<Sphere<U>, HalfSpace<U>>;
    return Difference<Union<Sphere<U>, Sphere<U>>, Cut>(
        Union<Sphere<U>, Sphere<U>>(sphere<U>(p.c1, p.r1), sphere<U>(p.c2, p.r2)),
        Cut(sphere<U>(p.c3, p.r3), HalfSpace<U>(Vec3<U>(p.plane_normal), Vec3<U>(p.plane_normal * p.plane_offset))));
}

/// First parameter t > 0 where the membership of the point o + t·d changes, by dense
/// sampling and bisection in long double; +∞ if it never changes up to t_end.
template <class Solid>
Reference first_membership_change(const Solid& solid, const Ray<Reference>& ray, Reference t_end, Reference step) {
    const bool start = solid.contains(ray.at(step * Reference(1e-6)));
    Reference previous = 0;
    for (Reference t = step; t <= t_end; t += step) {
        if (solid.contains(ray.at(t)) != start) {
            Reference lo = previous, hi = t;
            for (int i = 0; i < 80; ++i) {
                const Reference mid = (lo + hi) / 2;
                (solid.contains(ray.at(mid)) == start ? lo : hi) = mid;
            }
            return hi;
        }
        previous = t;
    }
    return std::numeric_limits<Reference>::infinity();
}

enum class Origins { anywhere, inside };

template <class T, class Make>
void check_against_sampling(Make make, unsigned seed, Origins origins = Origins::anywhere, int rays = 600) {
    test::Rng rng(seed);
    const Reference step = 2e-3L;
    const Reference tolerance = std::is_same_v<T, float> ? 2e-4L : 1e-9L;
    int hits = 0, boundaries_sampling_skipped = 0;
    for (int i = 0; i < rays; ++i) {
        const TreeParameters params = TreeParameters::random(rng).rounded_to<T>();
        const auto solid = make.template operator()<T>(params);
        const auto reference = make.template operator()<Reference>(params);
        // Origins inside and outside the operands, aimed near the first one so most rays meet
        // the solid; or origins inside the solid, in any direction. Unit directions.
        Vec3<T> origin = rng.in_box<T>(2.5);
        Vec3<T> aim = Vec3<T>(params.c1) + rng.in_box<T>(1);
        if (origins == Origins::inside) {
            int tries = 0;
            while (!reference.contains(test::widen(origin)) && ++tries < 1000) origin = rng.in_box<T>(2.5);
            if (tries == 1000) continue;  // an empty solid (an intersection of disjoint balls)
            aim = origin + rng.unit_vector<T>();
        }
        const Ray<T> ray{origin, normalize(aim - origin)};
        const Ray<Reference> wide{test::widen(ray.origin), test::widen(ray.direction)};
        const ShapeHit<T> got = solid.intersect(ray, infinity<T>());
        const Reference want = first_membership_change(reference, wide, 12, step);
        if (got.hit()) ++hits;
        if (got.hit() && std::fabs(Reference(got.t) - want) <= tolerance * (1 + want)) continue;
        if (!got.hit() && want == std::numeric_limits<Reference>::infinity()) continue;
        // Only a boundary pair closer than one sampling step may be missed by the sampling;
        // then the hit must still be a real change of membership.
        if (got.hit() && Reference(got.t) < want) {
            const Reference t = Reference(got.t), eps = 1e-6L;
            const bool before = reference.contains(wide.at(t - eps)), after = reference.contains(wide.at(t + eps));
            const bool thin = first_membership_change(reference, Ray<Reference>{wide.at(t + eps), wide.direction}, step, step * 1e-3L) <= step;
            if (before != after || thin) {
                ++boundaries_sampling_skipped;
                continue;
            }
        }
        FAIL("ray " << i << ": CSG hit t = " << double(got.t) << " (hit " << got.hit() << "), sampled first change at "
                    << double(want));
    }
    CHECK(hits > 200);
    CHECK(boundaries_sampling_skipped < 10);
}

}  // namespace

TEMPLATE_TEST_CASE("CSG hits equal the first membership change found by dense sampling", "[csg]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    SECTION("intersection") { check_against_sampling<T>([]<class U>(const TreeParameters& p) { return make_intersection<U>(p); }, 31); }
    SECTION("union") { check_against_sampling<T>([]<class U>(const TreeParameters& p) { return make_union<U>(p); }, 32); }
    SECTION("difference") { check_against_sampling<T>([]<class U>(const TreeParameters& p) { return make_difference<U>(p); }, 33); }
    SECTION("finite cone minus sphere") { check_against_sampling<T>([]<class U>(const TreeParameters& p) { return make_cone_cut<U>(p); }, 34); }
    SECTION("three-level nesting") { check_against_sampling<T>([]<class U>(const TreeParameters& p) { return make_nested<U>(p); }, 35); }
}

TEMPLATE_TEST_CASE("a ray starting inside a CSG solid leaves it where membership first changes", "[csg]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    constexpr auto inside = Origins::inside;
    constexpr int rays = 5000;  // cheap: most rays leave within a few hundred samples
    SECTION("intersection") { check_against_sampling<T>([]<class U>(const TreeParameters& p) { return make_intersection<U>(p); }, 41, inside, rays); }
    SECTION("union") { check_against_sampling<T>([]<class U>(const TreeParameters& p) { return make_union<U>(p); }, 42, inside, rays); }
    SECTION("difference") { check_against_sampling<T>([]<class U>(const TreeParameters& p) { return make_difference<U>(p); }, 43, inside, rays); }
    SECTION("finite cone minus sphere") { check_against_sampling<T>([]<class U>(const TreeParameters& p) { return make_cone_cut<U>(p); }, 44, inside, rays); }
    SECTION("three-level nesting") { check_against_sampling<T>([]<class U>(const TreeParameters& p) { return make_nested<U>(p); }, 45, inside, rays); }
}

TEMPLATE_TEST_CASE("CSG laws: A − A is empty, A ∩ A is A, A ∪ B is B ∪ A", "[csg]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    test::Rng rng(36);
    for (int i = 0; i < 2000; ++i) {
        const Sphere<T> a(rng.in_box<T>(1), T(rng.uniform(0.5, 1.5)));
        const Sphere<T> b(rng.in_box<T>(1), T(rng.uniform(0.5, 1.5)));
        const Ray<T> ray{rng.in_box<T>(3), rng.unit_vector<T>()};
        CHECK_FALSE(Difference<Sphere<T>, Sphere<T>>(a, a).intersect(ray, infinity<T>()).hit());
        const ShapeHit<T> self = Intersection<Sphere<T>, Sphere<T>>(a, a).intersect(ray, infinity<T>());
        const ShapeHit<T> alone = a.intersect(ray, infinity<T>());
        CHECK(self.hit() == alone.hit());
        if (alone.hit()) CHECK(self.t == alone.t);
        const ShapeHit<T> ab = Union<Sphere<T>, Sphere<T>>(a, b).intersect(ray, infinity<T>());
        const ShapeHit<T> ba = Union<Sphere<T>, Sphere<T>>(b, a).intersect(ray, infinity<T>());
        CHECK(ab.t == ba.t);
    }
}

TEMPLATE_TEST_CASE("the normal of a subtracted operand is flipped", "[csg]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    // A unit sphere with a bite of radius ½ taken out at +x.
    const Difference<Sphere<T>, Sphere<T>> bitten(Sphere<T>({0, 0, 0}, 1), Sphere<T>({1, 0, 0}, T(0.5)));
    const Ray<T> ray{{5, 0, 0}, {-1, 0, 0}};
    const ShapeHit<T> h = bitten.intersect(ray, infinity<T>());
    REQUIRE(h.hit());
    CHECK(h.t == Approx(4.5));  // the bite's inner wall at x = ½
    CHECK(h.surface == 1);
    // Outward of the solid at (½, 0, 0) is towards the bite's centre, +x.
    CHECK(bitten.normal(ray.at(h.t), h.surface).x == Approx(1.0));
    CHECK(bitten.contains({T(0.2), 0, 0}));
    CHECK_FALSE(bitten.contains({T(0.8), 0, 0}));
}

TEMPLATE_TEST_CASE("a lens is the intersection of two spheres", "[csg]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const Intersection<Sphere<T>, Sphere<T>> lens(Sphere<T>({0, 0, T(-0.6)}, 1), Sphere<T>({0, 0, T(0.6)}, 1));
    // Along the axis it spans z in [−0.4, 0.4].
    const auto spans = lens.spans({{0, 0, -3}, {0, 0, 1}});
    REQUIRE(spans.count == 1);
    CHECK(spans.spans[0].enter.t == Approx(2.6));
    CHECK(spans.spans[0].exit.t == Approx(3.4));
    // Entering through the surface of the upper sphere (surface 1), normal pointing down.
    CHECK(spans.spans[0].enter.surface == 1);
    CHECK(lens.normal({0, 0, T(-0.4)}, 1).z == Approx(-1.0));
    // Bounds are the overlap of the two boxes.
    REQUIRE(lens.bounds());
    CHECK(lens.bounds()->lower.z == Approx(-0.4));
    CHECK(lens.bounds()->upper.z == Approx(0.4));
}

TEMPLATE_TEST_CASE("a union of disjoint spheres has two spans and bounds around both", "[csg]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const Union<Sphere<T>, Sphere<T>> pair(Sphere<T>({0, 0, 0}, 1), Sphere<T>({4, 0, 0}, 1));
    const auto spans = pair.spans({{-3, 0, 0}, {1, 0, 0}});
    REQUIRE(spans.count == 2);
    CHECK(spans.spans[1].enter.t == Approx(6.0));
    // Starting inside the first sphere, the first hit is its far side.
    CHECK(pair.intersect({{0, 0, 0}, {1, 0, 0}}, infinity<T>()).t == Approx(1.0));
    REQUIRE(pair.bounds());
    CHECK(pair.bounds()->upper.x == Approx(5.0));
    // Touching spheres merge into one span: no surface where they meet.
    const Union<Sphere<T>, Sphere<T>> touching(Sphere<T>({0, 0, 0}, 1), Sphere<T>({2, 0, 0}, 1));
    CHECK(touching.spans({{-3, 0, 0}, {1, 0, 0}}).count == 1);
}

TEMPLATE_TEST_CASE("A minus a copy of A computed another way never hits, and A ∩ A′ is still A", "[csg]", WHITTED_TEST_SCALARS) {
    // A′ is A rotated about its own centre: the same solid, whose spans differ from A's by
    // rounding only. The slivers between them are no thicker than the error bounds of their ends.
    using T = TestType;
    test::Rng rng(141);
    for (double scale : {1e-3, 1.0, 1e3}) {
        const Vec3<T> c(rng.in_box<T>(scale));
        const Sphere<T> a(c, T(scale));
        const Transform<T> about_centre = Transform<T>::translation(c) * Transform<T>::rotation({T(0.3), T(0.5), T(0.8)}, T(0.7)) *
                                          Transform<T>::translation(-c);
        const Transformed<Sphere<T>> a_rotated(a, about_centre);
        const Difference<Sphere<T>, Transformed<Sphere<T>>> nothing(a, a_rotated);
        const Intersection<Sphere<T>, Transformed<Sphere<T>>> same(a, a_rotated);
        int hits = 0, kept = 0;
        for (int i = 0; i < 4000; ++i) {
            const Vec3<T> origin = c + rng.in_box<T>(3 * scale);
            const Vec3<T> aim = c + rng.unit_vector<T>() * T(scale * rng.uniform(0, 1.05));
            const Ray<T> ray{origin, aim - origin};
            hits += nothing.intersect(ray, infinity<T>()).hit();
            const ShapeHit<T> alone = a.intersect(ray, infinity<T>());
            const ShapeHit<T> both = same.intersect(ray, infinity<T>());
            // Only grazing rays (tangent within rounding) may lose their hit.
            if (alone.hit() && !both.hit()) {
                const Vec3<T> p = ray.at(alone.t);
                const T cosine = std::fabs(dot(normalize(p - c), normalize(ray.direction)));
                CHECK(cosine < T(1e-2));
            }
            kept += both.hit();
        }
        INFO("scale " << scale);
        CHECK(hits == 0);
        CHECK(kept > 1000);
    }
}

TEMPLATE_TEST_CASE("a thin but real shell is not taken for a sliver", "[csg]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    // A shell of thickness 1e-3 (far above rounding) between two concentric spheres.
    const T thickness = T(1e-3);
    const Difference<Sphere<T>, Sphere<T>> shell(Sphere<T>({0, 0, 0}, 1), Sphere<T>({0, 0, 0}, T(1) - thickness));
    test::Rng rng(142);
    for (int i = 0; i < 2000; ++i) {
        const Vec3<T> aim = rng.unit_vector<T>() * T(rng.uniform(0, 0.99));
        const Vec3<T> origin = rng.unit_vector<T>() * T(4);
        const ShapeHit<T> h = shell.intersect({origin, aim - origin}, infinity<T>());
        REQUIRE(h.hit());
        CHECK(length(Ray<T>{origin, aim - origin}.at(h.t)) == Approx(1.0).margin(1e-4));
    }
}
