// The packet path against the scalar path it must agree with.

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <string_view>
#include <type_traits>
#include <vector>

#include <whitted/shape/csg_tree.hpp>
#include <whitted/whitted.hpp>

#include "scenes/lab_scenes.hpp"
#include "test_main_helpers.hpp"
#include "tested_scenes.hpp"

using namespace whitted;
namespace scenes = whitted::scenes;

namespace {

template <class P>
P packet_of(const std::vector<typename Lanes<P>::Scalar>& values, std::size_t first) {
    return P([&](auto i) { return values[first + std::size_t(i)]; });
}

}  // namespace

TEST_CASE("packet pow is as accurate as float evaluation of y·log2 x allows", "[packet]") {
    using P = Packet<float>;
    test::Rng rng(31);
    double worst = 0;
    for (int n = 0; n < 20000; ++n) {
        std::vector<float> xs, ys;
        for (int i = 0; i < Lanes<P>::size; ++i) {
            xs.push_back(float(n % 3 == 0 ? rng.uniform(0.95, 1.0) : rng.uniform(1e-6, 1.0)));
            ys.push_back(float(rng.uniform(0, 400)));
        }
        const P r = pow_packet(packet_of<P>(xs, 0), packet_of<P>(ys, 0));
        for (int i = 0; i < Lanes<P>::size; ++i) {
            const double exact = std::pow(double(xs[std::size_t(i)]), double(ys[std::size_t(i)]));
            if (exact < 1e-30) {
                CHECK(double(r[i]) <= 1e-30);  // flushed where float would be subnormal
                continue;
            }
            // y·log2 x is rounded to float: its absolute error, |log2 x^y|·2^-24, becomes the
            // relative error of the result. Measured against that law:
            const double allowed = 2e-7 * (1.0 + std::fabs(std::log2(exact)));
            worst = std::max(worst, std::fabs(double(r[i]) - exact) / exact / allowed);
        }
    }
    // The series are accurate to ~1e-9; what remains is the rounding of y·log2 x.
    INFO("worst error relative to the allowed one " << worst);
    CHECK(worst <= 1.0);
    const P zero(0.0f), one(1.0f);
    CHECK(all(pow_packet(zero, P(5.0f)) == zero));
    CHECK(all(pow_packet(zero, zero) == one));
    CHECK(all(pow_packet(P(0.3f), zero) == one));
    CHECK(all(pow_packet(one, P(120.0f)) == one));
}

TEMPLATE_TEST_CASE("packet copysign is std::copysign lane for lane, signed zeros, infinities and NaNs too", "[packet]",
                   WHITTED_TEST_SCALARS) {
    using T = TestType;
    using P = Packet<T>;
    const T inf = std::numeric_limits<T>::infinity(), nan = std::numeric_limits<T>::quiet_NaN();
    const std::vector<T> specials = {T(0), -T(0), T(1), T(-1), T(2.5), T(-1e-30), std::numeric_limits<T>::denorm_min(),
                                     -std::numeric_limits<T>::max(), inf, -inf, nan, -nan};
    auto bits = [](T x) { return std::bit_cast<std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>>(x); };
    // Every magnitude with every sign, the pairs packed lane after lane: 144 fill whole packets
    // of 2, 4, 8 or 16 lanes.
    std::vector<T> magnitudes, signs;
    for (T m : specials)
        for (T sign : specials) magnitudes.push_back(m), signs.push_back(sign);
    REQUIRE(magnitudes.size() % std::size_t(Lanes<P>::size) == 0);
    for (std::size_t first = 0; first < magnitudes.size(); first += std::size_t(Lanes<P>::size)) {
        const P r = lane_copysign(packet_of<P>(magnitudes, first), packet_of<P>(signs, first));
        for (int i = 0; i < Lanes<P>::size; ++i) {
            const std::size_t k = first + std::size_t(i);
            INFO("copysign(" << magnitudes[k] << ", " << signs[k] << ")");
            CHECK(bits(T(r[i])) == bits(std::copysign(magnitudes[k], signs[k])));
            CHECK(bits(lane_copysign(magnitudes[k], signs[k])) == bits(std::copysign(magnitudes[k], signs[k])));
        }
    }
}

// The backends reach for an instruction only where these traits find it; a trait that finds
// nothing sends every packet operation down the lane-by-lane fallback, correct but slow, so the
// traits are pinned to what the compiler's target macros promise.
TEST_CASE("the instruction-set headers find the square roots, floors, FMAs and mask reductions the target has", "[packet]") {
    using namespace lane_registers;
#if WHITTED_X86
    STATIC_REQUIRE(has_sqrt<float, 16> && has_sqrt<double, 16>);
    STATIC_REQUIRE(has_sign_bits<float, 16> && has_sign_bits<double, 16>);
    STATIC_REQUIRE(!has_mask_reduction<float, 16>);  // x86 answers any and all by its sign bits
    STATIC_REQUIRE(has_fma<float, 16> == bool(WHITTED_X86_FMA));
#if defined(__SSE4_1__)
    STATIC_REQUIRE(has_floor<float, 16>);
#endif
#if defined(__AVX__)
    STATIC_REQUIRE(has_sqrt<float, 32> && has_floor<double, 32> && has_sign_bits<float, 32>);
#else
    STATIC_REQUIRE(!has_sqrt<float, 32>);
#endif
#if defined(__AVX512F__)
    STATIC_REQUIRE(has_fma<float, 64> && has_sqrt<double, 64> && has_sign_bits<float, 64>);
#endif
    STATIC_REQUIRE(!has_sqrt<float, 8>);  // no register holds two floats
    STATIC_REQUIRE(!neon::RegisterOf<float, 16>::exists);
#endif
#if WHITTED_NEON
    STATIC_REQUIRE(has_fma<float, 16> && has_sqrt<double, 16> && has_floor<float, 16>);
    STATIC_REQUIRE(has_mask_reduction<float, 16> && has_mask_reduction<double, 16>);
    STATIC_REQUIRE(!has_sign_bits<float, 16>);
    STATIC_REQUIRE(!has_sqrt<float, 32>);
    STATIC_REQUIRE(!x86::RegisterOf<float, 16>::exists);
#endif
    SUCCEED("checked at compile time");
}

TEMPLATE_TEST_CASE("the lane vocabulary gives each packet lane the scalar form's answer, whatever the backend", "[packet]",
                   WHITTED_TEST_SCALARS) {
    using T = TestType;
    using P = Packet<T>;
    using Int = typename Lanes<P>::Int;
    constexpr int W = Lanes<P>::size;
    const T inf = std::numeric_limits<T>::infinity(), nan = std::numeric_limits<T>::quiet_NaN();
    const std::vector<T> specials = {T(0), -T(0), T(0.5), T(-0.5), T(1), T(-1.5), T(2.75), T(-3.25), T(1e6), T(-1e-20),
                                     std::numeric_limits<T>::denorm_min(), T(7), inf, -inf, nan, T(100.5)};
    auto bits = [](T x) { return std::bit_cast<std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>>(x); };
    auto same = [&](T a, T b) { return (a != a && b != b) || bits(a) == bits(b); };
    // Every pair of specials, packed lane after lane (256 pairs fill whole packets).
    std::vector<T> as, bs;
    for (T a : specials)
        for (T b : specials) as.push_back(a), bs.push_back(b);
    REQUIRE(as.size() % std::size_t(W) == 0);
    for (std::size_t first = 0; first < as.size(); first += std::size_t(W)) {
        const P a = packet_of<P>(as, first), b = packet_of<P>(bs, first);
        const MaskOf<P> less = a < b;
        const P min = lane_min(a, b), max = lane_max(a, b), abs = lane_abs(a), chosen = select(less, a, b);
        const P root = lane_sqrt(lane_abs(a)), floor = lane_floor(a), fused = exact_fma(a, b, a);
        // Truncation is defined only within int's range: the lanes that hold such a value.
        const P small = select(lane_abs(a) < T(1e9), a, P(T(0)));
        const Int truncated = to_int(small);
        alignas(64) T stored[64];
        store_lanes(a, stored);
        const P loaded = load_lanes<P>(stored);
        const auto flags = lane_flags(less);
        const MaskOf<P> from_ints = mask_as<P>(truncated < 0);
        int set = 0, first_set = W;
        for (int i = 0; i < W; ++i) {
            const std::size_t k = first + std::size_t(i);
            const T x = as[k], y = bs[k];
            INFO("lane " << i << ": a = " << x << ", b = " << y);
            CHECK(same(T(min[i]), lane_min(x, y)));
            CHECK(same(T(max[i]), lane_max(x, y)));
            CHECK(same(T(abs[i]), lane_abs(x)));
            CHECK(same(T(chosen[i]), select(x < y, x, y)));
            CHECK(same(T(root[i]), std::sqrt(std::fabs(x))));
            CHECK(same(T(floor[i]), std::floor(x)));
            CHECK(same(T(fused[i]), std::fma(x, y, x)));
            CHECK(same(T(loaded[i]), x));
            CHECK(same(T(P(x)[i]), x));  // a broadcast keeps −0 and NaN
            CHECK(flags[std::size_t(i)] == (x < y));
            CHECK(bool(less[i]) == (x < y));
            const T s = std::fabs(x) < T(1e9) ? x : T(0);
            CHECK(std::int32_t(truncated[i]) == std::int32_t(s));
            CHECK(bool(from_ints[i]) == (std::int32_t(s) < 0));
            if (x < y) {
                ++set;
                first_set = std::min(first_set, i);
            }
        }
        CHECK(lane_count(less) == set);
        CHECK(any(less) == (set > 0));
        CHECK(all(less) == (set == W));
        CHECK(none(less) == (set == 0));
        if (set > 0) CHECK(first_lane(less) == first_set);
    }
}

TEMPLATE_TEST_CASE("packet noise equals scalar noise lane for lane, far and non-finite lanes too", "[packet][noise]",
                   WHITTED_TEST_SCALARS) {
    using T = TestType;
    using P = Packet<T>;
    const PerlinNoise<T> noise(3);
    test::Rng rng(5);
    const T inf = std::numeric_limits<T>::infinity(), nan = std::numeric_limits<T>::quiet_NaN();
    std::size_t exact = 0, total = 0;
    for (int n = 0; n < 3000; ++n) {
        std::vector<T> xs, ys, zs;
        for (int i = 0; i < Lanes<P>::size; ++i) {
            const Vec3<T> p = rng.in_box<T>(300);
            xs.push_back(p.x);
            ys.push_back(p.y);
            zs.push_back(p.z);
        }
        // Packets may be as narrow as 2 lanes (double without AVX): lane indices wrap.
        constexpr std::size_t width = std::size_t(Lanes<P>::size);
        if (n % 50 == 0) xs[1 % width] = T(3e9 + 0.25);  // needs the period reduction
        if (n % 70 == 0) ys[2 % width] = nan;
        if (n % 90 == 0) zs[0] = -inf;
        // On a lattice plane z = k (every lane: the far corners skipped; one lane: the packet
        // evaluates them at weight 0 where the scalar skips them; both must agree).
        if (n % 4 == 1) for (T& z : zs) z = std::round(z);
        if (n % 4 == 2) zs[0] = std::round(zs[0]);
        const P v = noise(packet_of<P>(xs, 0), packet_of<P>(ys, 0), packet_of<P>(zs, 0));
        for (int i = 0; i < Lanes<P>::size; ++i) {
            const auto k = std::size_t(i);
            const T s = noise(xs[k], ys[k], zs[k]);
            CHECK(std::fabs(double(v[i]) - double(s)) <= 4 * double(std::numeric_limits<T>::epsilon()));
            exact += T(v[i]) == s;
            ++total;
        }
    }
    // The same operations in the same order: nearly all lanes agree to the bit.
    CHECK(exact >= total * 99 / 100);
}

TEMPLATE_TEST_CASE("packet ray tests find the scalar hits for spheres, planes and transformed spheres", "[packet]",
                   WHITTED_TEST_SCALARS) {
    using T = TestType;
    using P = Packet<T>;
    const Sphere<T> sphere({T(0.5), T(-0.2), T(0.3)}, T(1.2));
    const Plane<T> plane({T(0.2), T(0.1), T(1)}, {T(0), T(0), T(-0.4)});
    const Transformed<Sphere<T>> moved(Sphere<T>({}, T(0.7)), Transform<T>::translation({T(1), T(0), T(0)}) *
                                                               Transform<T>::rotation({T(0), T(1), T(1)}, T(0.7)) *
                                                               Transform<T>::scale({T(1), T(2), T(0.5)}));
    test::Rng rng(17);
    auto check_shape = [&](const auto& shape) {
        for (int n = 0; n < 500; ++n) {
            std::vector<Ray<T>> rays;
            for (int i = 0; i < Lanes<P>::size; ++i) rays.push_back(Ray<T>{rng.in_box<T>(3), rng.unit_vector<T>()});
            // Gathered whole (lane-by-lane stores into a default packet trip GCC 12's
            // -Wmaybe-uninitialized with AVX2 double packets).
            const Ray<P> packet = gather_ray<P>([&](int i) { return rays[std::size_t(i)]; });
            const PacketHit<P> hits = intersect_packet(shape, packet, P(infinity<T>()), MaskOf<P>(true));
            for (int i = 0; i < Lanes<P>::size; ++i) {
                const ShapeHit<T> h = shape.intersect(rays[std::size_t(i)], infinity<T>());
                REQUIRE(h.hit() == (T(hits.t[i]) < infinity<T>()));
                if (!h.hit()) continue;
                // Grazing rays make t ill-conditioned, and the two paths may contract different
                // products into FMAs: what must hold is that the packet's hit lies on the
                // surface as closely as rounding allows, and near the scalar one.
                const Vec3<T> p = rays[std::size_t(i)].at(T(hits.t[i]));
                const SurfacePosition<T> on = shape.refine(p, SurfaceId(T(hits.surface[i])));
                CHECK(max_abs(p - on.point) <= T(64) * std::numeric_limits<T>::epsilon() * (max_abs(p) + T(4)) + on.error);
                CHECK(T(hits.t[i]) == Approx(h.t).epsilon(1e-3));
            }
        }
    };
    check_shape(sphere);
    check_shape(plane);
    check_shape(moved);
    // The lab's finite cone standing on its base: lane by lane through the scalar code.
    check_shape(Transformed<FiniteCone<T>>(finite_cone<T>(T(1)), Transform<T>::translation({T(0), T(0), T(1)}) *
                                                                  Transform<T>::rotation({T(1), T(0), T(0)}, std::numbers::pi_v<T>)));
}

TEMPLATE_TEST_CASE("packet queries check and rescale each lane's ray as the scalar queries do", "[packet]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    using P = Packet<T>;
    constexpr int W = Lanes<P>::size;
    const auto lab = scenes::lab_scene<T, true>("lab-full", 0.3);
    const auto& scene = lab.scene;
    // Direction lengths far outside [2⁻¹⁶, 2¹⁶]: unscaled, d·d would underflow or overflow.
    const int e = std::is_same_v<T, float> ? 70 : 600;
    const std::array<int, 5> exponents{-e, -e / 2, 0, e / 2, e};
    const MaterialOptions options;
    test::Rng rng(29);
    int rescaled_hits = 0, blocked_count = 0, invalid = 0;
    for (int n = 0; n < 300; ++n) {
        std::vector<Ray<T>> rays;
        for (int i = 0; i < W; ++i) {
            const int k = n * W + i;
            Ray<T> r{rng.in_box<T>(3) + Vec3<T>{T(0), T(0), T(1.5)}, rng.unit_vector<T>() * std::ldexp(T(1), exponents[std::size_t(k % 5)])};
            if (k % 23 == 0) r.direction = {};                                          // invalid
            if (k % 29 == 0) r.origin.x = std::numeric_limits<T>::quiet_NaN();          // invalid
            rays.push_back(r);
        }
        const Ray<P> packet = gather_ray<P>([&](int i) { return rays[std::size_t(i)]; });
        const MaskOf<P> active(true);
        const LaneHits<P> nearest = nearest_hits(scene, packet, active);
        const MaskOf<P> blocked = occluded_lanes(scene, packet, active);
        const Rgb<P> through = transmittance_lanes(scene, packet, active, options);
        for (int i = 0; i < W; ++i) {
            const Ray<T>& r = rays[std::size_t(i)];
            INFO("ray " << n << " lane " << i << ": direction length 2^" << exponents[std::size_t((n * W + i) % 5)]);
            const SceneHit<T> h = scene.intersect(r);
            REQUIRE(h.hit() == (T(nearest.t[i]) < infinity<T>()));
            if (h.hit()) {
                const SceneHit<T> got = nearest.template scene_hit<T>(i);
                CHECK(got.type_index == h.type_index);
                CHECK(got.object_index == h.object_index);
                CHECK(got.t == Approx(h.t).epsilon(1e-4));
                if ((n * W + i) % 5 != 2) ++rescaled_hits;
            }
            if (!is_valid(r)) {
                ++invalid;
                CHECK_FALSE(h.hit());
            }
            CHECK(bool(blocked[i]) == scene.occluded(r, T(1)));
            blocked_count += scene.occluded(r, T(1)) ? 1 : 0;
            const Rgb<T> want = scene.transmittance(r, T(1), options);
            CHECK(T(through.r[i]) == Approx(want.r).margin(1e-4));
            CHECK(T(through.g[i]) == Approx(want.g).margin(1e-4));
            CHECK(T(through.b[i]) == Approx(want.b).margin(1e-4));
        }
    }
    CHECK(rescaled_hits > 100);
    CHECK(blocked_count > 50);
    CHECK(invalid > 20);
}

TEMPLATE_TEST_CASE("packets render the scalar path's image of every lab scene, glass included", "[packet][render]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    // Otherwise render() would quietly take the scalar path twice and this test could not fail.
    static_assert(PacketTraceable<DescribedScene<T, false>> && PacketTraceable<DescribedScene<T, true>> &&
                  PacketTraceable<scenes::SpheresScene<T>>);
    auto check = [&](const char* name, const auto& lab, const Settings& settings, const char* what) {
        const Camera<T> camera = lab.rig.camera(T(160) / T(120));
        Image scalar(160, 120), packets(160, 120);
        RenderOptions options;
        options.packets = false;
        render(lab.scene, camera, settings, scalar, options);
        options.packets = true;
        render(lab.scene, camera, settings, packets, options);
        const ImageDifference d = difference(scalar, packets, 1e-3);
        INFO(name << " " << what << ": max difference " << d.max << ", mean " << d.mean << ", " << d.above << " pixels above 1e-3");
        // Same arithmetic, but the packet's sin and pow are polynomials and the tree's colours
        // are summed in another order: colours agree to ~1e-6, and a ray grazing a silhouette
        // may land on the other side of it in a pixel or two.
        CHECK(d.mean < 2e-5);
        CHECK(d.above <= scalar.pixels().size() / 2000);
    };
    // With the realtime preset the glass ball's reflectivity (0.06) is below the cut-off (0.1):
    // its packets spawn transmitted rays only, so the walk's spent entries are exercised too.
    const auto check_scene = [&](const std::string& name, const auto& lab) {
        for (RayOffset offset : {RayOffset::error_bound, RayOffset::fixed_epsilon}) {
            Settings settings = preset("realtime");
            settings.ray_offset = offset;
            check(name.c_str(), lab, settings, offset == RayOffset::error_bound ? "error-bound offsets" : "fixed offsets");
        }
        if constexpr (std::remove_cvref_t<decltype(lab.scene)>::may_transmit) {
            // Every Fresnel model, opaque shadows, and the reference's deep, barely cut tree.
            for (FresnelModel model : {FresnelModel::schlick, FresnelModel::exact}) {
                Settings settings = preset("realtime");
                settings.fresnel = model;
                check(name.c_str(), lab, settings, to_string(model).data());
            }
            Settings opaque = preset("realtime");
            opaque.tinted_shadows = false;
            check(name.c_str(), lab, opaque, "opaque shadows");
            Settings deep = preset("realtime");
            deep.max_depth = 24;
            deep.min_contribution = 1e-5;
            check(name.c_str(), lab, deep, "depth 24, min 1e-5");
        }
    };
    // Every scene of the registry (tests/tested_scenes.hpp), and spheres:N with N = 40.
    test::for_each_tested_scene<T>(0.35, [&](std::string_view name, const auto& lab) { check_scene(std::string(name), lab); });
    check_scene("spheres:40", scenes::make_spheres<T>(40));
}

namespace {

/// Rays that exercise every case of the shapes' span code: from inside and outside, aimed at
/// the shape (grazing ones included), along the cone's axis and parallel to its generators
/// (a = 0), in the plane z = 0 (d.z = 0), and from 1e4 away (the far-ray shifts).
template <class T>
std::vector<Ray<T>> probing_rays(test::Rng& rng, int count) {
    std::vector<Ray<T>> rays;
    for (int n = 0; n < count; ++n) {
        const Vec3<T> aim = rng.in_box<T>(1.2);
        switch (n % 6) {
            case 0: rays.push_back({rng.in_box<T>(3), rng.unit_vector<T>()}); break;
            case 1: {
                const Vec3<T> o = rng.in_box<T>(3);
                rays.push_back({o, aim - o});
                break;
            }
            case 2:  // parallel to a generator line of the unit cone, or along its axis
                rays.push_back({rng.in_box<T>(2), n % 12 == 2 ? Vec3<T>{T(1), T(0), T(1)} : Vec3<T>{T(0), T(0), T(-1)}});
                break;
            case 3: rays.push_back({rng.in_box<T>(2), {T(rng.uniform(-1, 1)), T(rng.uniform(-1, 1)), T(0)}}); break;
            case 4: {
                const Vec3<T> o = rng.unit_vector<T>() * T(1e4);
                rays.push_back({o, aim - o});
                break;
            }
            default: rays.push_back({aim, rng.unit_vector<T>()}); break;  // from inside, mostly
        }
    }
    return rays;
}

/// Bit equality, with NaN equal to NaN.
template <class T>
bool same_bits(T a, T b) {
    return a == b || (a != a && b != b);
}

/// Whether intersect_packet answers a shape over lanes: its own intersect_lanes or convex span,
/// or, for a placed shape, the placed one's.
template <class S, class P>
constexpr bool answers_over_lanes() {
    if constexpr (requires(const S& s) { s.shape(); s.to_world(); }) return answers_over_lanes<std::remove_cvref_t<decltype(std::declval<const S&>().shape())>, P>();
    else return ConvexLaneSpan<S, P> || requires(const S& s, const Ray<P>& r, const P& t) { s.template intersect_lanes<P>(r, t); };
}

}  // namespace

TEMPLATE_TEST_CASE("cones, placed shapes and CSG solids answer packets with the scalar hits, bit for bit", "[packet][csg][cone]",
                   WHITTED_TEST_SCALARS) {
    using T = TestType;
    using P = Packet<T>;
    using Sph = Sphere<T>;
    const Transform<T> place = Transform<T>::translation({T(0.3), T(-0.2), T(-0.5)}) *
                               Transform<T>::rotation({T(1), T(0.2), T(0)}, T(0.4)) * Transform<T>::scale({T(0.8), T(0.8), T(1.3)});
    const Sph a({T(-0.3), T(0), T(0)}, T(0.8)), b({T(0.35), T(0.1), T(0)}, T(0.7));
    const Transform<T> about_a = Transform<T>::translation(a.center()) * Transform<T>::rotation({T(0.3), T(0.5), T(0.8)}, T(0.7)) *
                                 Transform<T>::translation(-a.center());
    test::Rng rng(23);
    auto check_shape = [&](const char* name, const auto& shape, bool lane_code, int min_hits = 50) {
        using S = std::remove_cvref_t<decltype(shape)>;
        // The shapes named as having packet code must not quietly fall back to lane by lane.
        bool has_lane_code = LaneSpanned<S, P> && answers_over_lanes<S, P>();  // a placed shape only if what it places is
        if constexpr (requires { shape.traced_over_lanes(); }) has_lane_code = shape.traced_over_lanes();
        CHECK(has_lane_code == lane_code);
        const std::vector<Ray<T>> rays = probing_rays<T>(rng, 1200);  // whole packets at 2, 4, 8 or 16 lanes
        int hits = 0;
        for (std::size_t first = 0; first + std::size_t(Lanes<P>::size) <= rays.size(); first += std::size_t(Lanes<P>::size)) {
            const Ray<P> packet = gather_ray<P>([&](int i) { return rays[first + std::size_t(i)]; });
            const P tmax([](int i) { return i % 4 == 3 ? T(2) : infinity<T>(); });  // some lanes bounded
            const PacketHit<P> h = intersect_packet(shape, packet, tmax, MaskOf<P>(true));
            const MaskOf<P> found = h.t < infinity<T>();
            const PacketSurface<P> s = surface_packet(shape, packet, h, true, found);
            for (int i = 0; i < Lanes<P>::size; ++i) {
                const Ray<T>& ray = rays[first + std::size_t(i)];
                const ShapeHit<T> scalar = shape.intersect(ray, T(tmax[i]));
                INFO(name << ": ray " << first + std::size_t(i) << " packet t " << T(h.t[i]) << " scalar t " << scalar.t);
                REQUIRE(same_bits(T(h.t[i]), scalar.t));
                if (!scalar.hit()) continue;
                ++hits;
                REQUIRE(SurfaceId(T(h.surface[i])) == scalar.surface);
                const SurfacePosition<T> at = shape.refine(ray.at(scalar.t), scalar.surface);
                CHECK(same_bits(T(s.at.point.x[i]), at.point.x));
                CHECK(same_bits(T(s.at.point.z[i]), at.point.z));
                CHECK(same_bits(T(s.at.error[i]), at.error));
                const Vec3<T> n = shape.normal(at.point, scalar.surface);
                CHECK(same_bits(T(s.outward.x[i]), n.x));
                CHECK(same_bits(T(s.outward.y[i]), n.y));
                CHECK(same_bits(T(s.local.z[i]), shape.local_point(at.point).z));
            }
        }
        INFO(name);
        CHECK(hits >= min_hits);  // the rays do meet the shape
    };
    check_shape("sphere", a, true);
    check_shape("cone", Cone<T>{}, true);
    check_shape("finite cone", finite_cone<T>(), true);
    check_shape("placed finite cone", Transformed<FiniteCone<T>>(finite_cone<T>(), place), true);
    check_shape("lens", Intersection<Sph, Sph>(a, b), true);
    check_shape("bitten sphere", Difference<Sph, Sph>(a, b), true);
    check_shape("cone minus a ball", Difference<FiniteCone<T>, Sph>(finite_cone<T>(), Sph({0, 0, T(1)}, T(0.5))), true);
    check_shape("lens minus a half-space", Difference<Intersection<Sph, Sph>, Plane<T>>(Intersection<Sph, Sph>(a, b), Plane<T>({0, 1, 0}, {})), true);
    check_shape("A minus A rotated (slivers only: no hit)", Difference<Sph, Transformed<Sph>>(a, Transformed<Sph>(a, about_a)), true, 0);
    check_shape("placed lens", Transformed<Intersection<Sph, Sph>>(Intersection<Sph, Sph>(a, b), place), true);
    // A union has no packet code (its spans merge data-dependently): lane by lane, same answers.
    check_shape("union", Union<Sph, Sph>(a, b), false);

    // Run-time trees of the same solids: over lanes where the compile-time types are, with the
    // same arithmetic, so the packet answers are the scalar tree's bit for bit.
    using Tree = CsgTree<T>;
    const auto leaf = [](typename Tree::Primitive p) { return Tree(std::move(p)); };
    const Tree tree_cone = Tree::intersect(leaf(Transformed<Cone<T>>(Cone<T>{}, place)),
                                           leaf(Transformed<HalfSpace<T>>(HalfSpace<T>({0, 0, 1}, {0, 0, 1}), place)));
    check_shape("tree: placed finite cone", tree_cone, true);
    check_shape("tree: lens", Tree::intersect(leaf(a), leaf(b)), true);
    check_shape("tree: bitten sphere", Tree::subtract(leaf(a), leaf(b)), true);
    check_shape("tree: placed cone minus a ball", Tree::subtract(tree_cone, leaf(Sph({T(0.3), T(-0.2), T(0.3)}, T(0.5)))), true);
    check_shape("tree: bitten twice", Tree::subtract(Tree::subtract(leaf(a), leaf(b)), leaf(Sph({T(-0.6), T(0.3), T(0.2)}, T(0.4)))),
                true);
    check_shape("tree: lens minus a capped ball",
                Tree::subtract(Tree::intersect(leaf(a), leaf(b)), Tree::intersect(leaf(Sph({0, T(0.5), 0}, T(0.5))), leaf(HalfSpace<T>({0, 0, 1}, {})))),
                true);
    check_shape("tree: A minus A rotated (slivers only: no hit)", Tree::subtract(leaf(a), leaf(Transformed<Sph>(a, about_a))), true, 0);
    check_shape("tree: union", Tree::unite(leaf(a), leaf(b)), false);
    check_shape("tree: union minus a ball", Tree::subtract(Tree::unite(leaf(a), leaf(b)), leaf(Sph({0, 0, T(0.4)}, T(0.4)))), false);
}

TEST_CASE("lane occupancy by kind and depth adds up to the packet path's ray counts", "[packet][render]") {
    // lab-glass: reflections, refraction and tinted shadows down to the depth limit.
    const auto lab = scenes::lab_scene<float, true>("lab-glass", 0.35);
    const Camera<float> camera = lab.rig.camera(4.0f / 3.0f);
    constexpr int width = 64, height = 48;
    constexpr int lanes = Lanes<Packet<float>>::size;
    Image image(width, height);
    std::vector<RayCounter> counters;
    std::vector<LaneOccupancy> occupancies;
    render(lab.scene, camera, Settings{}, image, {.threads = 2}, &counters);
    render(lab.scene, camera, Settings{}, image, {.threads = 2}, &occupancies);
    RayCounter rays;
    for (const auto& c : counters) rays += c;
    LaneOccupancy occupancy;
    for (const auto& o : occupancies) occupancy += o;

    const std::pair<RayKind, std::array<std::uint64_t, 2>> by_kind[] = {
        {RayKind::primary, {rays.primary, rays.primary_packets}},
        {RayKind::reflection, {rays.reflection, rays.reflection_packets}},
        {RayKind::transmission, {rays.transmission, rays.transmission_packets}},
        {RayKind::shadow, {rays.shadow, rays.shadow_packets}}};
    for (const auto& [kind, counted] : by_kind) {
        INFO(to_string(kind));
        CHECK(occupancy.rays_of(kind) == counted[0]);
        CHECK(occupancy.packets_of(kind) == counted[1]);
        CHECK(counted[0] > 0u);
        for (int d = 0; d < LaneOccupancy::depths; ++d) {
            INFO("depth " << d);
            const std::uint64_t n = occupancy.rays[std::size_t(kind)][std::size_t(d)];
            const std::uint64_t p = occupancy.packets[std::size_t(kind)][std::size_t(d)];
            CHECK(n <= p * std::uint64_t(lanes));  // no packet holds more rays than lanes
            CHECK(n >= p);                         // nor is a packet traced with none alive
        }
    }
    // Camera rays fill their packets and are the only rays at depth 0 but the shadow rays of
    // what they hit. A ray at one depth has at most one reflected and one transmitted child at
    // the next, and a shadow ray per light; the tree ends at the depth limit.
    CHECK(occupancy.occupancy(RayKind::primary, 0, lanes) == 1.0);
    CHECK(occupancy.rays_of(RayKind::primary) == std::uint64_t(width * height));
    CHECK(occupancy.rays[std::size_t(RayKind::reflection)][0] == 0u);
    CHECK(occupancy.rays[std::size_t(RayKind::transmission)][0] == 0u);
    CHECK(occupancy.rays[std::size_t(RayKind::transmission)][1] > 0u);
    CHECK(occupancy.deepest() <= Settings{}.max_depth);
    const auto at = [&](RayKind kind, int d) { return occupancy.rays[std::size_t(kind)][std::size_t(d)]; };
    for (int d = 0; d + 1 < LaneOccupancy::depths; ++d) {
        INFO("depth " << d);
        const std::uint64_t parents = at(RayKind::primary, d) + at(RayKind::reflection, d) + at(RayKind::transmission, d);
        CHECK(at(RayKind::reflection, d + 1) <= parents);
        CHECK(at(RayKind::transmission, d + 1) <= parents);
        CHECK(at(RayKind::shadow, d) <= parents * lab.scene.lights().size());
    }
}

TEST_CASE("a glass ball filling the view keeps every lane of its transmitted packets", "[packet][render][refraction]") {
    // Every camera ray enters the ball and leaves it again (no total internal reflection at a
    // sphere's far side: the ray meets it at the angle it was refracted to), so the transmitted
    // packets inside the ball (depth 1) and out of it (depth 2) are full.
    using Ball = Object<Sphere<float>, GlassMaterial<float>>;
    Scene<float, Ball> scene;
    LightingProperties<float> glass;
    glass.ambient = glass.diffuse = glass.specular = Rgb<float>(0.0f);
    glass.reflectivity = 0.0f;
    glass.transparency = Rgb<float>(1.0f);
    glass.index_of_refraction = 1.5f;
    scene.add(Ball{Sphere<float>({0, 0, 0}, 2), GlassMaterial<float>(glass), "ball"});
    const Camera<float> camera({0, 0, -5}, {0, 0, 0}, 0.17f, 4.0f / 3.0f);  // 10°: the view's corners 0.7 off axis at the ball
    constexpr int width = 64, height = 48;
    constexpr int lanes = Lanes<Packet<float>>::size;
    Image image(width, height);
    std::vector<LaneOccupancy> occupancies;
    render(scene, camera, Settings{}, image, {.threads = 1}, &occupancies);
    const LaneOccupancy& occupancy = occupancies.front();
    const auto& transmitted = occupancy.rays[std::size_t(RayKind::transmission)];
    for (const int d : {1, 2}) {
        INFO("depth " << d);
        CHECK(transmitted[std::size_t(d)] == std::uint64_t(width * height));
        CHECK(occupancy.occupancy(RayKind::transmission, d, lanes) == 1.0);
    }
}
