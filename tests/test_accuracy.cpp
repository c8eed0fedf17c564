// Numerical stability at the extremes: hit-distance error against long double over magnitude
// sweeps, re-intersection from hit points, scale invariance of rendering, degenerate and bad
// input.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include <whitted/whitted.hpp>

#include "test_main_helpers.hpp"

using namespace whitted;
using test::Reference;

namespace {

/// First-order bound on the error of a root t of a·t² + 2h·t + c computed in T from exact
/// inputs: every coefficient carries a few roundings of the sum of the absolute values of its
/// terms (A, H, C), and a perturbation δf of f moves the root by δf / |f′(t)|.
Reference root_error_bound(Reference A, Reference H, Reference C, Reference t, Reference slope, Reference u) {
    return 16 * u * (A * t * t + 2 * H * std::fabs(t) + C) / std::fabs(slope);
}

struct ErrorStats {
    std::vector<double> ratios;  ///< measured error / claimed bound
    void add(Reference error, Reference bound) { ratios.push_back(double(error / bound)); }
    double quantile(double q) {
        std::sort(ratios.begin(), ratios.end());
        return ratios.empty() ? 0.0 : ratios[std::size_t(q * double(ratios.size() - 1))];
    }
};

template <class T>
Ray<T> aimed_ray(test::Rng& rng, const Vec3<T>& target, T distance, T direction_length) {
    const Vec3<T> from = target + rng.unit_vector<T>() * distance;
    return {from, normalize(target - from) * direction_length};
}

}  // namespace

TEMPLATE_TEST_CASE("sphere hit distances stay within the claimed error bound over magnitude sweeps", "[accuracy]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const Reference u = Reference(unit_roundoff<T>());
    test::Rng rng(61);
    ErrorStats stats;
    int undecidable = 0;
    for (double radius : {1e-4, 1e-2, 1.0, 1e2, 1e4})
        for (double distance : {1e-6, 1e-3, 1.0, 1e3, 1e7}) {
            for (int i = 0; i < 300; ++i) {
                const Vec3<T> centre = rng.in_box<T>(1e3 * radius);
                const Sphere<T> s(centre, T(radius));
                // Aim inside the silhouette (impact parameter below 0.95 r): well-conditioned hits.
                const Vec3<T> target = centre + rng.unit_vector<T>() * T(radius * rng.uniform(0, 0.95));
                const Ray<T> ray = aimed_ray(rng, target, T(radius + distance * radius), T(std::ldexp(1.0, int(rng.uniform(-20, 20)))));
                const ShapeHit<T> h = s.intersect(ray, infinity<T>());
                // Reference: the same rounded inputs in long double.
                const Sphere<Reference> ref(test::widen(centre), Reference(T(radius)));
                const Ray<Reference> wide{test::widen(ray.origin), test::widen(ray.direction)};
                const ShapeHit<Reference> hr = ref.intersect(wide, infinity<Reference>());
                if (!hr.hit()) continue;  // the rounded ray aimed from afar really misses
                const Vec3<Reference> f = wide.origin - ref.center();
                const Reference A = dot(wide.direction, wide.direction);
                const Reference H = std::fabs(f.x * wide.direction.x) + std::fabs(f.y * wide.direction.y) + std::fabs(f.z * wide.direction.z);
                const Reference C = dot(f, f) + ref.radius() * ref.radius();
                const Reference slope = 2 * (A * hr.t + dot(f, wide.direction));
                const Reference bound = root_error_bound(A, H, C, hr.t, slope, u);
                // Where the bound exceeds half the chord, this precision cannot tell a hit from a
                // miss (a float origin 1e7 radii away): only there may they disagree.
                const Reference half_chord = std::fabs(slope) / (2 * A);
                if (bound >= half_chord) {
                    ++undecidable;
                    continue;
                }
                REQUIRE(h.hit());
                const Reference error = std::fabs(Reference(h.t) - hr.t);
                CHECK(error <= bound);
                stats.add(error, bound);
            }
        }
    INFO("error / bound: median " << stats.quantile(0.5) << ", 99th " << stats.quantile(0.99) << ", max "
                                   << stats.quantile(1.0) << "; undecidable at this precision: " << undecidable);
    CHECK(stats.quantile(1.0) <= 1.0);
    // The bound decides most of the sweep (in float not the origins 1e3 radii and more away).
    CHECK(stats.ratios.size() > 4000u);
}

TEMPLATE_TEST_CASE("plane hit distances stay within the claimed error bound over magnitude sweeps", "[accuracy]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const Reference u = Reference(unit_roundoff<T>());
    test::Rng rng(62);
    ErrorStats stats;
    for (double offset : {1e-4, 1.0, 1e4})
        for (double distance : {1e-6, 1e-3, 1.0, 1e3, 1e7})
            for (int i = 0; i < 300; ++i) {
                const Vec3<T> n = rng.unit_vector<T>();
                const Plane<T> plane(n, n * T(offset));
                // Incidence no shallower than about 6° from the plane.
                Vec3<T> d = rng.unit_vector<T>();
                if (std::fabs(dot(d, plane.unit_normal())) < T(0.1)) continue;
                const Vec3<T> foot = plane.unit_normal() * plane.offset() + rng.in_box<T>(offset);
                const Ray<T> ray{foot - d * T(distance), d};
                const ShapeHit<T> h = plane.intersect(ray, infinity<T>());
                if (!h.hit()) continue;
                // t = (d − n·o)/(n·d): numerator and denominator carry a few roundings of their
                // absolute terms.
                const Vec3<Reference> N = test::widen(plane.unit_normal()), O = test::widen(ray.origin), D = test::widen(ray.direction);
                const Reference num = Reference(plane.offset()) - dot(N, O), den = dot(N, D);
                const Reference t = num / den;
                const Reference abs_num = std::fabs(Reference(plane.offset())) + std::fabs(N.x * O.x) + std::fabs(N.y * O.y) + std::fabs(N.z * O.z);
                const Reference abs_den = std::fabs(N.x * D.x) + std::fabs(N.y * D.y) + std::fabs(N.z * D.z);
                const Reference bound = 8 * u * (abs_num + std::fabs(t) * abs_den) / std::fabs(den);
                CHECK(std::fabs(Reference(h.t) - t) <= bound);
                stats.add(std::fabs(Reference(h.t) - t), bound);
            }
    INFO("plane error / bound: median " << stats.quantile(0.5) << ", 99th " << stats.quantile(0.99) << ", max " << stats.quantile(1.0));
    CHECK(stats.ratios.size() > 3000u);
    WARN("plane");
}

TEMPLATE_TEST_CASE("cone hit distances stay within the claimed error bound over magnitude sweeps", "[accuracy][cone]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const Reference u = Reference(unit_roundoff<T>());
    test::Rng rng(63);
    const Cone<T> cone;
    int checked = 0;
    ErrorStats stats;
    for (double scale : {1e-4, 1.0, 1e4})
        for (double distance : {1e-3, 1.0, 1e3, 1e6})
            for (int i = 0; i < 300; ++i) {
                // A point inside the cone's upper half, a ray aimed at it from afar.
                const double z = scale * rng.uniform(0.1, 1.0);
                const Vec3<T> target{T(z * rng.uniform(-0.7, 0.7)), T(z * rng.uniform(-0.7, 0.7)), T(z)};
                const Ray<T> ray = aimed_ray(rng, target, T(distance * scale), T(1));
                const ShapeHit<T> h = cone.intersect(ray, infinity<T>());
                const Cone<Reference> ref;
                const Ray<Reference> wide{test::widen(ray.origin), test::widen(ray.direction)};
                const ShapeHit<Reference> hr = ref.intersect(wide, infinity<Reference>());
                if (!h.hit() || !hr.hit()) continue;
                const Vec3<Reference>& o = wide.origin;
                const Vec3<Reference>& d = wide.direction;
                const Reference a = d.x * d.x + d.y * d.y - d.z * d.z, hh = o.x * d.x + o.y * d.y - o.z * d.z;
                const Reference slope = 2 * (a * hr.t + hh);
                // Grazing hits (|f′| tiny) are the tangent case, tested separately.
                if (std::fabs(slope) < 1e-3L * (std::fabs(hr.t) + dot(o, o) / std::sqrt(dot(o, o) + 1e-300L))) continue;
                const Reference A = dot(d, d);
                const Reference H = std::fabs(o.x * d.x) + std::fabs(o.y * d.y) + std::fabs(o.z * d.z);
                const Reference C = dot(o, o);
                const Reference bound = root_error_bound(A, H, C, hr.t, slope, u);
                CHECK(std::fabs(Reference(h.t) - hr.t) <= bound);
                stats.add(std::fabs(Reference(h.t) - hr.t), bound);
                ++checked;
            }
    CHECK(checked > 1500);
    INFO("cone error / bound: median " << stats.quantile(0.5) << ", 99th " << stats.quantile(0.99) << ", max " << stats.quantile(1.0));
    WARN("cone");
}

namespace {

/// From many hit points on `shape`, spawn rays into the outside half-space of the normal (and,
/// for closed solids, into the inside one). Failures: an outgoing ray that finds the surface it
/// left again at once (convex shapes: any re-hit closer than 1e-3 of the size), a spawned origin
/// on the wrong side of the solid by its own inside test, an inward ray that misses the solid
/// (tunnels through it).
template <class S>
std::pair<int, int> reintersection_failures(const S& shape, const Vec3<typename S::Scalar>& centre, double size, bool closed,
                                            int rays, unsigned seed, bool convex = true) {
    using T = typename S::Scalar;
    test::Rng rng(seed);
    int self_hits = 0, tunnels = 0, spawned = 0;
    while (spawned < rays) {
        const Ray<T> probe = aimed_ray(rng, centre + rng.in_box<T>(0.6 * size), T(3 * size), T(1));
        const ShapeHit<T> h = shape.intersect(probe, infinity<T>());
        if (!h.hit()) continue;
        const SurfacePosition<T> at = shape.refine(probe.at(h.t), h.surface);
        const Vec3<T> n = shape.normal(at.point, h.surface);
        for (int k = 0; k < 10; ++k, ++spawned) {
            Vec3<T> d = rng.unit_vector<T>();
            const bool outward = dot(d, n) > T(0);
            if (!outward && !closed) d = -d;
            const Ray<T> spawned_ray{offset_ray_origin(at, n, d), d};
            const ShapeHit<T> again = shape.intersect(spawned_ray, infinity<T>());
            const bool leaving = dot(d, n) > T(0);
            if (closed && shape.contains(spawned_ray.origin) == leaving) ++self_hits;
            if (leaving) {
                // A concave surface may legitimately be met again close by (grazing rays).
                if (convex && again.hit() && again.t < T(1e-3 * size)) ++self_hits;
            } else if (!again.hit()) {
                ++tunnels;
            }
        }
    }
    return {self_hits, tunnels};
}

}  // namespace

TEMPLATE_TEST_CASE("rays spawned from hit points never find the surface they left, nor tunnel", "[accuracy]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const int rays = 100000;
    for (double scale : {1e-3, 1.0, 1e4}) {
        INFO("scale " << scale);
        const Vec3<T> far{T(3 * scale), T(-2 * scale), T(5 * scale)};
        const Sphere<T> sphere(far, T(scale));
        CHECK(reintersection_failures(sphere, far, scale, true, rays, 71) == std::pair{0, 0});
        const Plane<T> plane(normalize(Vec3<T>{1, 2, 3}), far);
        CHECK(reintersection_failures(plane, far, scale, false, rays, 72) == std::pair{0, 0});
        const Transformed<FiniteCone<T>> cone(finite_cone<T>(),
                                              Transform<T>::translation(far) * Transform<T>::rotation({1, 1, 0}, T(0.7)) * Transform<T>::scale(T(scale)));
        CHECK(reintersection_failures(cone, far + Vec3<T>{0, 0, T(0.5 * scale)}, scale, true, rays, 73) == std::pair{0, 0});
        const Difference<Sphere<T>, Sphere<T>> bitten(Sphere<T>(far, T(scale)), Sphere<T>(far + Vec3<T>{T(scale), 0, 0}, T(0.5 * scale)));
        const auto [self_hits, tunnels] = reintersection_failures(bitten, far, scale, true, rays, 74, false);
        CHECK(self_hits == 0);
        CHECK(tunnels == 0);
    }
}

namespace {
using test::Ball;
using test::Ground;

/// Two reflective balls on a reflective floor, every length multiplied by `scale`.
template <class T>
Image render_scaled(T scale, RayOffset strategy) {
    Scene<T, Ball<T>, Ground<T>> scene;
    LightingProperties<T> shiny;
    shiny.reflectivity = T(0.5);
    scene.add(Ball<T>{Sphere<T>(Vec3<T>{0, 0, 1} * scale, scale), SimpleMaterial<T>(shiny), "a"});
    scene.add(Ball<T>{Sphere<T>(Vec3<T>{T(2.2), T(0.5), T(0.8)} * scale, T(0.8) * scale), SimpleMaterial<T>(shiny), "b"});
    scene.add(Ground<T>{Plane<T>({0, 0, 1}, {0, 0, 0}), SimpleMaterial<T>(shiny), "floor"});
    scene.add(PointLight<T>{Vec3<T>{3, -4, 6} * scale});
    Settings settings;
    settings.ray_offset = strategy;
    Image image(48, 36);
    render(scene, Camera<T>(Vec3<T>{4, -6, 3} * scale, Vec3<T>{1, 0, 1} * scale, T(0.7), T(4) / T(3)), settings, image);
    return image;
}

}  // namespace

TEMPLATE_TEST_CASE("with error-bound offsets a scene renders the same at 1e-3 and at 1e6", "[accuracy]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const Image unit = render_scaled<T>(T(1), RayOffset::error_bound);
    // Powers of two scale every coordinate exactly, so any difference is the offsets' doing.
    CHECK(difference(unit, render_scaled<T>(T(0x1p-10), RayOffset::error_bound)).max <= 1e-5);
    CHECK(difference(unit, render_scaled<T>(T(0x1p20), RayOffset::error_bound)).max <= 1e-5);
    // The fixed strategy's absolute floor is larger than a 2⁻¹⁰-sized scene's features allow:
    // it pushes secondary rays visibly off (that is what the knob trades).
    if constexpr (std::is_same_v<T, float>)
        CHECK(difference(unit, render_scaled<T>(T(0x1p-10), RayOffset::fixed_epsilon)).max > 1e-3);
}

TEMPLATE_TEST_CASE("degenerate rays: parallel, grazing, on the surface, tiny and huge directions", "[accuracy]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const Sphere<T> s({0, 0, 0}, 1);
    // Direction lengths from 1e-10 to 1e10 reach the same point.
    for (double len : {1e-10, 1e-5, 1.0, 1e5, 1e10}) {
        const ShapeHit<T> h = s.intersect({{0, 0, -3}, {0, 0, T(len)}}, infinity<T>());
        REQUIRE(h.hit());
        CHECK(Reference(h.t) * Reference(len) == Approx(2.0).epsilon(1e-5));
    }
    // A grazing ray at 1 − 1e-3 of the radius hits twice, close together and symmetric.
    const auto graze = s.spans({{T(0.999), 0, -3}, {0, 0, 1}});
    REQUIRE(graze.count == 1);
    CHECK(graze.spans[0].enter.t + graze.spans[0].exit.t == Approx(6.0));
    // Rays in a plane: no hit, no NaN.
    const Plane<T> p({0, 0, 1}, {0, 0, 0});
    CHECK_FALSE(p.intersect({{0, 0, 0}, {1, 0, 0}}, infinity<T>()).hit());
    CHECK_FALSE(p.intersect({{0, 0, T(1e-30)}, {1, 0, 0}}, infinity<T>()).hit());
    // Along a cone generator through the apex, and parallel to one just outside.
    const Cone<T> cone;
    CHECK(cone.intersect({{-2, 0, -2}, {1, 0, 1}}, infinity<T>()).t == Approx(2.0));
    CHECK_FALSE(cone.intersect({{T(0.5), 0, 0}, {1, 0, 1}}, infinity<T>()).hit());
}

TEMPLATE_TEST_CASE("refraction exactly at and one ulp either side of the critical angle", "[accuracy][refraction]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    for (T eta1 : {T(1.0001), T(1.5), T(4), T(1000)}) {
        const T eta2 = T(1);
        // sin θc = η2/η1, the incident direction with that sine and unit length.
        const T sin_c = eta2 / eta1;
        const Vec3<T> n{0, 0, 1};
        for (int ulps : {-1, 0, 1}) {
            const T s = ulps == 0 ? sin_c : std::nextafter(sin_c, ulps > 0 ? T(2) : T(0));
            const Vec3<T> incident{s, 0, -std::sqrt((T(1) - s) * (T(1) + s))};
            const Refracted<T> r = refract(incident, n, eta1, eta2);
            // Exactly on or beyond: no real transmitted ray; below: a grazing one. Either way
            // finite, and the split of energy is exact (F = 1 under total internal reflection).
            if (ulps > 0) CHECK(r.total_internal);
            if (!r.total_internal) {
                CHECK(is_finite(r.direction));
                CHECK(r.cos_transmitted >= T(0));
                CHECK(r.cos_transmitted < T(0.01));
            }
            CHECK(fresnel_reflectance(FresnelModel::exact, r, eta1, eta2) <= T(1));
        }
    }
    // Indices very close to 1 barely bend; very large ones bend towards the normal.
    const Vec3<T> in = normalize(Vec3<T>{1, 0, -1});
    const Refracted<T> almost = refract(in, Vec3<T>{0, 0, 1}, T(1), T(1) + T(16) * std::numeric_limits<T>::epsilon());
    CHECK(length(almost.direction - in) <= T(1e-5));
    const Refracted<T> dense = refract(in, Vec3<T>{0, 0, 1}, T(1), T(1000));
    CHECK(-dense.direction.z == Approx(1.0).epsilon(1e-6));
}

TEMPLATE_TEST_CASE("bad values: rays with NaN or infinite parts answer no hit; constructors reject bad shapes", "[accuracy]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
    const Sphere<T> sphere({0, 0, 0}, 1);
    const Plane<T> plane({0, 0, 1}, {0, 0, 0});
    const Transformed<FiniteCone<T>> cone(finite_cone<T>(), Transform<T>::translation({0, 0, -0.5}));
    const Difference<Sphere<T>, Sphere<T>> bitten(sphere, Sphere<T>({1, 0, 0}, T(0.5)));
    for (const Ray<T>& bad : {Ray<T>{{nan, 0, -5}, {0, 0, 1}}, Ray<T>{{0, 0, -5}, {0, nan, 1}}, Ray<T>{{0, 0, -inf}, {0, 0, 1}},
                              Ray<T>{{0, 0, -5}, {0, 0, inf}}, Ray<T>{{0, 0, -5}, {0, 0, 0}}}) {
        CHECK_FALSE(sphere.intersect(bad, infinity<T>()).hit());
        CHECK_FALSE(plane.intersect(bad, infinity<T>()).hit());
        CHECK_FALSE(cone.intersect(bad, infinity<T>()).hit());
        CHECK_FALSE(bitten.intersect(bad, infinity<T>()).hit());
    }
    CHECK_THROWS_WITH(Sphere<T>({0, 0, 0}, T(-2)), Catch::Contains("radius"));
    CHECK_THROWS_WITH(Plane<T>({0, 0, 0}, {1, 1, 1}), Catch::Contains("normal"));
    CHECK_THROWS_WITH(Transform<T>::scale(T(0)), Catch::Contains("singular"));
    LightingProperties<T> bad;
    bad.shininess = nan;
    CHECK_THROWS_WITH(SimpleMaterial<T>(bad), Catch::Contains("shininess"));
}

namespace {

/// The bound for a hit on a sphere operand `s` (world space).
template <class T>
Reference sphere_bound(const Sphere<Reference>& s, const Ray<Reference>& ray, Reference t) {
    const Vec3<Reference> f = ray.origin - s.center();
    const Vec3<Reference>& d = ray.direction;
    const Reference A = dot(d, d);
    const Reference H = std::fabs(f.x * d.x) + std::fabs(f.y * d.y) + std::fabs(f.z * d.z);
    const Reference C = dot(f, f) + s.radius() * s.radius();
    return root_error_bound(A, H, C, t, 2 * (A * t + dot(f, d)), Reference(unit_roundoff<T>()));
}

/// The bound for a hit on a placed cone: the quadric bound in the cone's frame, plus what
/// carrying the ray into that frame in T perturbs: each local component of the origin and the
/// direction is off by a few roundings of the transform's magnitudes, which moves f at the hit
/// by at most |∇f|·(δo + |t|·δd).
template <class T>
Reference placed_cone_bound(const Transform<Reference>& xf, const Ray<Reference>& world, Reference t) {
    const Reference u = Reference(unit_roundoff<T>());
    const Ray<Reference> local = xf.ray_to_local(world);
    const Vec3<Reference>& o = local.origin;
    const Vec3<Reference>& d = local.direction;
    const Reference a = d.x * d.x + d.y * d.y - d.z * d.z, h = o.x * d.x + o.y * d.y - o.z * d.z;
    const Reference A = dot(d, d);
    const Reference H = std::fabs(o.x * d.x) + std::fabs(o.y * d.y) + std::fabs(o.z * d.z);
    const Reference C = dot(o, o);
    // Inverse norm: how far local coordinates move per unit of world coordinates.
    Reference inverse_norm = 0;
    for (const Vec3<Reference>& axis : {Vec3<Reference>{1, 0, 0}, Vec3<Reference>{0, 1, 0}, Vec3<Reference>{0, 0, 1}})
        inverse_norm += max_abs(xf.vector_to_local(axis));
    const Reference delta_o = 8 * u * inverse_norm * (max_abs(world.origin) + max_abs(xf.translation_part()));
    const Reference delta_d = 8 * u * inverse_norm * max_abs(world.direction);
    const Vec3<Reference> p = local.at(t);
    const Reference gradient = 2 * length(p);
    const Reference slope = std::fabs(2 * (a * t + h));
    return root_error_bound(A, H, C, t, slope, u) + gradient * std::sqrt(Reference(3)) * (delta_o + std::fabs(t) * delta_d) / slope;
}

}  // namespace

TEMPLATE_TEST_CASE("placed cones and CSG solids: hit distances within their claimed bounds", "[accuracy][csg]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    test::Rng rng(81);
    ErrorStats cone_stats, lens_stats, bite_stats;
    for (double size : {1e-4, 1e-2, 1.0, 1e2, 1e4})
        for (double distance : {1e-3, 1.0, 1e2, 1e4})
            for (int i = 0; i < 150; ++i) {
                const Vec3<double> centre = rng.in_box<double>(10 * size);
                const Vec3<double> axis = rng.unit_vector<double>();
                const double angle = rng.uniform(0, 6.283);
                const Vec3<T> target = Vec3<T>(centre) + rng.in_box<T>(0.3 * size);
                const Vec3<T> from = target + rng.unit_vector<T>() * T(size * (1 + distance));
                const Ray<T> ray{from, normalize(target - from)};
                const Ray<Reference> wide{test::widen(ray.origin), test::widen(ray.direction)};

                // A cone placed by a random rotation, translation and non-uniform scale.
                auto place = [&]<class U>() {
                    return Transform<U>::translation(Vec3<U>(centre)) * Transform<U>::rotation(Vec3<U>(axis), U(angle)) *
                           Transform<U>::scale(Vec3<U>{U(size * 0.7), U(size * 0.7), U(size)});
                };
                const Transformed<Cone<T>> cone(Cone<T>{}, place.template operator()<T>());
                const Transform<Reference> xf_ref = place.template operator()<Reference>();
                const Transformed<Cone<Reference>> cone_ref(Cone<Reference>{}, xf_ref);
                const ShapeHit<T> hc = cone.intersect(ray, infinity<T>());
                const ShapeHit<Reference> hcr = cone_ref.intersect(wide, infinity<Reference>());
                if (hc.hit() && hcr.hit()) {
                    const Reference bound = placed_cone_bound<T>(xf_ref, wide, hcr.t);
                    const Reference error = std::fabs(Reference(hc.t) - hcr.t);
                    if (bound < hcr.t) {  // decidable at this precision
                        CHECK(error <= bound);
                        cone_stats.add(error, bound);
                    }
                }

                // A lens and a bitten sphere: the hit is a root of the operand it lies on.
                const Sphere<T> s1(Vec3<T>(centre - axis * (0.5 * size)), T(size)), s2(Vec3<T>(centre + axis * (0.5 * size)), T(size));
                const Sphere<Reference> r1(test::widen(s1.center()), Reference(s1.radius())), r2(test::widen(s2.center()), Reference(s2.radius()));
                const Sphere<T> bite(Vec3<T>(centre + axis * size), T(0.6 * size));
                const Sphere<Reference> bite_ref(test::widen(bite.center()), Reference(bite.radius()));
                auto check_csg = [&](const auto& solid, const auto& solid_ref, const Sphere<Reference>& first,
                                     const Sphere<Reference>& second, ErrorStats& stats) {
                    const ShapeHit<T> h = solid.intersect(ray, infinity<T>());
                    const ShapeHit<Reference> hr = solid_ref.intersect(wide, infinity<Reference>());
                    if (!h.hit() || !hr.hit() || h.surface != hr.surface) return;  // a crease: either side is right
                    const Reference bound = sphere_bound<T>(hr.surface == 0 ? first : second, wide, hr.t);
                    if (!(bound < hr.t)) return;
                    const Reference error = std::fabs(Reference(h.t) - hr.t);
                    CHECK(error <= bound);
                    stats.add(error, bound);
                };
                check_csg(Intersection<Sphere<T>, Sphere<T>>(s1, s2), Intersection<Sphere<Reference>, Sphere<Reference>>(r1, r2), r1,
                          r2, lens_stats);
                check_csg(Difference<Sphere<T>, Sphere<T>>(s1, bite), Difference<Sphere<Reference>, Sphere<Reference>>(r1, bite_ref),
                          r1, bite_ref, bite_stats);
            }
    for (auto [name, stats] : {std::pair{"placed cone", &cone_stats}, {"lens", &lens_stats}, {"bitten sphere", &bite_stats}}) {
        INFO(name << ": error / bound median " << stats->quantile(0.5) << ", 99th " << stats->quantile(0.99) << ", max "
                  << stats->quantile(1.0) << " over " << stats->ratios.size() << " hits");
        CHECK(stats->ratios.size() > 300u);
        CHECK(stats->quantile(1.0) <= 1.0);
        WARN(name);  // the distribution, for docs/accuracy.md (run with -s)
    }
}
