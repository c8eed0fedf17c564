#include <catch2/catch.hpp>

#include <cmath>
#include <variant>

#include <whitted/whitted.hpp>

#include "scenes/lab_scenes.hpp"
#include "test_main_helpers.hpp"

using namespace whitted;

namespace {
/// The lab's materials, as its scene files give them.
const WoodDescription& lab_wood_description() {
    static const auto d = scenes::lab_description("lab-demo");
    return std::get<WoodDescription>(d->materials[d->material_index("wood")].model);
}

/// The lab's wood with its own ring parameters, or with `params`.
template <class T>
Wood<T> lab_wood() {
    return to_wood<T>(lab_wood_description());
}
template <class T>
Wood<T> lab_wood(const WoodParameters<T>& params) {
    return Wood<T>(splat<T>(lab_wood_description().dark), splat<T>(lab_wood_description().light), params);
}

/// The lab's marble floor.
template <class T>
Marble<T> lab_marble() {
    const auto room = scenes::lab_room();
    return to_marble<T>(std::get<MarbleDescription>(room->materials[room->material_index("marble")].model));
}

template <class T>
LightingProperties<T> props(T grey, T shininess, T reflectivity) {
    LightingProperties<T> p;
    p.ambient = Rgb<T>(grey * T(0.1));
    p.diffuse = Rgb<T>(grey);
    p.specular = Rgb<T>(T(1) - grey);
    p.shininess = shininess;
    p.reflectivity = reflectivity;
    return p;
}

template <class T>
WoodParameters<T> clean_rings(T c = T(4)) {
    WoodParameters<T> w;
    w.ring_constant = c;
    w.year_jitter = 0;
    w.grain_amplitude = 0;
    return w;
}
}  // namespace

TEMPLATE_TEST_CASE("blending lighting properties interpolates every coefficient", "[materials]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const auto a = props<T>(T(0.2), T(10), T(0));
    const auto b = props<T>(T(0.8), T(50), T(0.5));
    CHECK(blend(a, b, T(0)) == a);
    CHECK(blend(a, b, T(1)) == b);
    const auto mid = blend(a, b, T(0.25));
    CHECK(mid.diffuse.r == Approx(0.35));
    CHECK(mid.shininess == Approx(20.0));
    CHECK(mid.reflectivity == Approx(0.125));
}

TEMPLATE_TEST_CASE("the piecewise-linear map is exact at its knots and linear between them", "[materials]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    using Knot = typename PiecewiseLinearMap<T>::Knot;
    const auto k0 = props<T>(T(0.1), T(5), T(0)), k1 = props<T>(T(0.5), T(20), T(0.2)), k2 = props<T>(T(0.9), T(80), T(0.4));
    const PiecewiseLinearMap<T> map({Knot{T(0), k0}, Knot{T(0.4), k1}, Knot{T(1), k2}});
    CHECK(map(T(0)) == k0);
    CHECK(map(T(0.4)) == k1);
    CHECK(map(T(1)) == k2);
    // Clamped outside, NaN takes the first knot.
    CHECK(map(T(-3)) == k0);
    CHECK(map(T(7)) == k2);
    CHECK(map(std::numeric_limits<T>::quiet_NaN()) == k0);
    // Linear between knots: the midpoint of a segment is the mean of its ends.
    for (T v : {T(0.1), T(0.2), T(0.3), T(0.55), T(0.7), T(0.9)}) {
        const auto got = map(v);
        const bool first = v < T(0.4);
        const T w = first ? v / T(0.4) : (v - T(0.4)) / T(0.6);
        const auto& lo = first ? k0 : k1;
        const auto& hi = first ? k1 : k2;
        CHECK(got.diffuse.g == Approx(lo.diffuse.g + (hi.diffuse.g - lo.diffuse.g) * w));
        CHECK(got.shininess == Approx(lo.shininess + (hi.shininess - lo.shininess) * w));
    }
}

TEST_CASE("a map with unordered knots or bad properties is rejected", "[materials]") {
    using Knot = PiecewiseLinearMap<double>::Knot;
    const LightingProperties<double> p{};
    CHECK_THROWS_WITH(PiecewiseLinearMap<double>({Knot{0.5, p}, Knot{0.5, p}}), Catch::Contains("increase"));
    CHECK_THROWS_WITH(PiecewiseLinearMap<double>(std::vector<Knot>{}), Catch::Contains("at least one"));
    LightingProperties<double> bad{};
    bad.reflectivity = std::nan("");
    CHECK_THROWS_WITH(PiecewiseLinearMap<double>({Knot{0, bad}}), Catch::Contains("reflectivity"));
    bad = {};
    bad.diffuse.g = -1;
    CHECK_THROWS_WITH(SimpleMaterial<double>(bad), Catch::Contains("diffuse"));
}

TEMPLATE_TEST_CASE("the marble field lies in [0, 1] and its octaves setting changes it", "[materials]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const MarbleField<T> field;
    test::Rng rng(12);
    int changed = 0;
    for (int i = 0; i < 5000; ++i) {
        SurfacePoint<T> p;
        p.local = rng.in_box<T>(30);
        const T v4 = field(p, MaterialOptions{4});
        const T v1 = field(p, MaterialOptions{1});
        CHECK(v4 >= T(0));
        CHECK(v4 <= T(1));
        changed += std::fabs(v4 - v1) > T(1e-3);
    }
    CHECK(changed > 2500);
}

TEMPLATE_TEST_CASE("the wood blend rises inside a ring and drops at ring boundaries", "[materials][wood]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    for (T jitter : {T(0), T(0.25), T(0.7)}) {
        WoodParameters<T> params = clean_rings<T>();
        params.year_jitter = jitter;
        const Wood<T> wood = lab_wood<T>(params);
        // March outward along a radius: s increases, so b rises until it wraps from ~1 to ~0.
        int drops = 0;
        T previous_s = wood.ring_coordinate({0, 0, 0}, 4);
        T previous_b = wood.blend_weight({0, 0, 0}, 4);
        const T dr = T(1e-4);
        for (T r = dr; r < T(2); r += dr) {
            const Vec3<T> p{r * T(0.6), r * T(0.8), T(0.3)};
            const T s = wood.ring_coordinate(p, 4);
            const T b = wood.blend_weight(p, 4);
            // Rings stay ordered even with the maximum jitter (up to rounding of s itself).
            REQUIRE(s >= previous_s - T(8) * std::numeric_limits<T>::epsilon() * s);
            if (b < previous_b) {
                ++drops;
                CHECK(previous_b > T(0.95));  // a sharp drop from light wood...
                CHECK(b < T(0.05));           // ...back to dark
            }
            previous_s = s;
            previous_b = b;
        }
        // As many drops as whole rings crossed.
        CHECK(drops == int(std::floor(wood.ring_coordinate({T(1.2), T(1.6), 0}, 4))));
    }
}

TEMPLATE_TEST_CASE("ring boundaries follow the profile c·r^p, narrower towards the pith", "[materials][wood]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    WoodParameters<T> params = clean_rings<T>(T(6));
    params.ring_exponent = T(0.7);
    const Wood<T> wood = lab_wood<T>(params);
    // Without jitter and grain, ring k ends where c·r^p = k + ½ − ½ ... find b's drops by bisection.
    std::vector<T> boundaries;
    T previous = wood.blend_weight({T(1e-6), 0, 0}, 4);
    for (T r = T(1e-3); r < T(3); r += T(1e-3)) {
        const T b = wood.blend_weight({r, 0, 0}, 4);
        if (b < previous) boundaries.push_back(r);
        previous = b;
    }
    REQUIRE(boundaries.size() >= 5);
    // With jitter 0 the ring coordinate is exactly c·r^p (noise1(k + ½) is not involved), so
    // boundary k sits at r_k = (k / c)^(1/p).
    for (std::size_t k = 0; k < boundaries.size(); ++k) {
        const double expected = std::pow(double(k + 1) / 6.0, 1.0 / 0.7);
        CHECK(double(boundaries[k]) == Approx(expected).margin(1.5e-3));
    }
    // p < 1: each ring is wider than the one inside it.
    for (std::size_t k = 1; k + 1 < boundaries.size(); ++k)
        CHECK(boundaries[k + 1] - boundaries[k] > boundaries[k] - boundaries[k - 1]);
}

TEMPLATE_TEST_CASE("year jitter makes ring widths vary around the profile", "[materials][wood]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    WoodParameters<T> params = clean_rings<T>(T(8));
    params.ring_exponent = T(1);  // equal rings of width 1/8 without jitter
    params.year_jitter = T(0.4);
    const Wood<T> wood = lab_wood<T>(params);
    std::vector<T> boundaries;
    T previous = wood.blend_weight({T(1e-6), 0, 0}, 4);
    for (T r = T(1e-4); r < T(6); r += T(1e-4)) {
        const T b = wood.blend_weight({0, r, 0}, 4);
        if (b < previous) boundaries.push_back(r);
        previous = b;
    }
    REQUIRE(boundaries.size() > 30);
    T narrowest = 1, widest = 0;
    for (std::size_t k = 1; k < boundaries.size(); ++k) {
        const T width = boundaries[k] - boundaries[k - 1];
        narrowest = std::min(narrowest, width);
        widest = std::max(widest, width);
        // ds/dr = c·(1 + jitter·noise1′), and |noise1′| <= 1.35, so widths stay within these bounds.
        CHECK(width >= T(1) / (T(8) * (T(1) + T(0.54))) - T(2e-4));
        CHECK(width <= T(1) / (T(8) * (T(1) - T(0.54))) + T(2e-4));
    }
    CHECK(widest > T(1.15) * narrowest);  // the jitter is visible
}

TEMPLATE_TEST_CASE("wood rings follow the object when it is moved and rotated", "[materials][wood]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const Wood<T> wood = lab_wood<T>();
    const Transform<T> place = Transform<T>::translation({5, -2, 1}) * Transform<T>::rotation({1, 2, 3}, T(0.9));
    const Transformed<Sphere<T>> placed(Sphere<T>({}, T(1)), place);
    const Sphere<T> unplaced({}, T(1));
    test::Rng rng(13);
    for (int i = 0; i < 500; ++i) {
        const Vec3<T> local = rng.unit_vector<T>();
        const Vec3<T> world = place.point_to_world(local);
        const SurfacePoint<T> a{world, placed.local_point(world), placed.normal(world, 0)};
        const SurfacePoint<T> b{local, unplaced.local_point(local), unplaced.normal(local, 0)};
        const T wa = wood.blend_weight(a.local, 4), wb = wood.blend_weight(b.local, 4);
        // Equal up to rounding of the round trip, except right at a ring boundary.
        CHECK((std::fabs(wa - wb) < T(2e-3) || std::fabs(std::fabs(wa - wb) - T(1)) < T(2e-3)));
    }
}

TEMPLATE_TEST_CASE("the sawtooth holds for negative coordinates", "[materials][wood]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const Wood<T> wood = lab_wood<T>(clean_rings<T>());
    test::Rng rng(14);
    for (int i = 0; i < 1000; ++i) {
        const Vec3<T> p = rng.in_box<T>(5);
        const T b = wood.blend_weight(p, 4);
        CHECK(b >= T(0));
        CHECK(b < T(1));
        // Mirror symmetry of r: (−x, −y) is on the same ring.
        CHECK(wood.blend_weight({-p.x, -p.y, -p.z}, 4) == b);
    }
}

TEST_CASE("invalid wood parameters are rejected", "[materials][wood]") {
    WoodParameters<double> p;
    p.year_jitter = 1.5;
    CHECK_THROWS_WITH(lab_wood<double>(p), Catch::Contains("year_jitter"));
    p = {};
    p.ring_constant = -1;
    CHECK_THROWS_WITH(lab_wood<double>(p), Catch::Contains("ring_constant"));
}

TEMPLATE_TEST_CASE("filtered wood is the box average of the point-sampled rings over the footprint", "[materials][filter]",
                   WHITTED_TEST_SCALARS) {
    using T = TestType;
    WoodParameters<T> params;
    params.grain_amplitude = T(0);  // rings alone: the footprint's span of s is then exact
    params.year_jitter = T(0);
    const Wood<T> wood = lab_wood<T>(params);
    test::Rng rng(94);
    for (int i = 0; i < 100; ++i) {
        const T r = T(rng.uniform(0.3, 1.0)), footprint = T(rng.uniform(0.01, 0.1));
        const Vec3<T> p{r, T(0), T(0)};
        // The footprint along r: the average of the sawtooth over [r − f/2, r + f/2].
        double average = 0;
        const int n = 4000;
        for (int k = 0; k < n; ++k) {
            const T rk = r + footprint * (T(k) + T(0.5)) / T(n) - footprint / T(2);
            average += double(wood.blend_weight(Vec3<T>{rk, T(0), T(0)}, 1)) / n;
        }
        // The filter takes s linear across the footprint (its slope at r): exact to second order.
        CHECK(double(wood.blend_weight(p, 1, footprint)) == Approx(average).margin(0.02));
        CHECK(wood.blend_weight(p, 1, T(0)) == wood.blend_weight(p, 1));
    }
}

TEMPLATE_TEST_CASE("filtered marble fades to the spatial average of its point-sampled properties, not to the colour of the mean value",
                   "[materials][filter]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const Marble<T> marble = lab_marble<T>();
    const MaterialOptions filtered{4}, point{4, false};
    REQUIRE(filtered.texture_filter);
    // The independent truth: the mean diffuse colour of the point-sampled floor over a patch of
    // hundreds of bands (turbulence bends them, so their phase is spread over every value).
    test::Rng rng(31);
    Rgb<double> spatial(0);
    const int n = 200000;
    for (int i = 0; i < n; ++i) {
        SurfacePoint<T> p;
        p.local = Vec3<T>{T(rng.uniform(-400, 400)), T(rng.uniform(-400, 400)), T(0)};
        const Rgb<T> d = marble.properties(p, point).diffuse;
        spatial += Rgb<double>(double(d.r), double(d.g), double(d.b)) * (1.0 / n);
    }
    // A footprint many bands wide: only the average is left, whatever the point.
    for (int i = 0; i < 20; ++i) {
        SurfacePoint<T> p;
        p.local = Vec3<T>{T(rng.uniform(-50, 50)), T(rng.uniform(-50, 50)), T(0)};
        p.footprint = T(50);
        const Rgb<T> d = marble.properties(p, filtered).diffuse;
        CHECK(double(d.r) == Approx(spatial.r).margin(0.005));
        CHECK(double(d.b) == Approx(spatial.b).margin(0.005));
    }
    // The colour of the mean value 0.5 is the white stone: far off the average.
    const Rgb<T> stone = marble.map()(T(0.5)).diffuse;
    CHECK(std::fabs(double(stone.r) - spatial.r) > 0.05);
    // No footprint: the point sample, exactly; a footprint below the bands' scale changes little.
    for (int i = 0; i < 200; ++i) {
        SurfacePoint<T> p;
        p.local = Vec3<T>{T(rng.uniform(-20, 20)), T(rng.uniform(-20, 20)), T(0)};
        CHECK(marble.properties(p, filtered) == marble.properties(p, point));
        p.footprint = T(1e-3);
        CHECK(double(marble.properties(p, filtered).diffuse.g) == Approx(double(marble.properties(p, point).diffuse.g)).margin(0.01));
    }
}
