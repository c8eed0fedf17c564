#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>
#include <algorithm>

#include <whitted/material/noise.hpp>

#include "test_main_helpers.hpp"

using namespace whitted;

TEMPLATE_TEST_CASE("noise is zero at every lattice point", "[noise]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const PerlinNoise<T> noise(42);
    for (int x = -300; x <= 300; x += 7)
        for (int y = -20; y <= 20; y += 3) {
            CHECK(noise(T(x)) == T(0));
            CHECK(noise(T(x), T(y)) == T(0));
            CHECK(noise(T(x), T(y), T(x + y)) == T(0));
        }
}

TEMPLATE_TEST_CASE("noise stays within its stated range and uses most of it", "[noise]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const PerlinNoise<T> noise(3);
    test::Rng rng(7);
    T lo1 = 0, hi1 = 0, lo3 = 0, hi3 = 0;
    for (int i = 0; i < 200000; ++i) {
        const Vec3<T> p = rng.in_box<T>(50);
        const T n1 = noise(p.x), n3 = noise(p);
        lo1 = std::min(lo1, n1); hi1 = std::max(hi1, n1);
        lo3 = std::min(lo3, n3); hi3 = std::max(hi3, n3);
    }
    // 1-D: |g| <= 1, so |n| <= max over t of the fade-blend of g0·t and g1·(t−1) <= 0.5.
    CHECK(lo1 >= T(-0.5));
    CHECK(hi1 <= T(0.5));
    // 3-D: the eight corner terms |g·d| <= 2 are blended with weights summing to 1; in practice
    // improved noise stays within about ±1.04.
    CHECK(lo3 >= T(-1.1));
    CHECK(hi3 <= T(1.1));
    CHECK(hi3 > T(0.7));
    CHECK(lo3 < T(-0.7));
}

/// Whether two noise values a distance h apart differ by no more than the noise's Lipschitz
/// bound allows (with room for rounding). Each corner term is bounded by 2 and has gradient norm
/// <= 2·sqrt(2); the fade weights have slope <= 15/8 in each axis: 12 is a safe bound for the
/// 3-D gradient norm.
template <class T>
bool within_lipschitz_bound(T a, T b, T h) {
    return std::fabs(a - b) <= T(12) * h * T(1.01) + T(1e-5);
}

TEMPLATE_TEST_CASE("noise is Lipschitz-continuous, across cells and across the period", "[noise]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const PerlinNoise<T> noise(5);
    test::Rng rng(8);
    const T h = std::is_same_v<T, float> ? T(1e-2) : T(1e-4);
    for (int i = 0; i < 20000; ++i) {
        // Include points straddling lattice planes, negative coordinates and the wrap at 256.
        Vec3<T> p = rng.in_box<T>(300);
        if (i % 3 == 0) p.x = T(std::round(p.x)) - h / T(2);
        if (i % 5 == 0) p.y = T(256) - h / T(2);
        const Vec3<T> step = rng.unit_vector<T>() * h;
        CHECK(within_lipschitz_bound(noise(p + step), noise(p), h));
    }
}

TEMPLATE_TEST_CASE("on a lattice plane z = k the noise is the limit of the noise beside it", "[noise]", WHITTED_TEST_SCALARS) {
    // Exactly on the plane the far corners are not evaluated (their weight is 0): the value
    // must be the one continuity gives from either side.
    using T = TestType;
    const PerlinNoise<T> noise(9);
    test::Rng rng(10);
    const T h = std::is_same_v<T, float> ? T(1e-3) : T(1e-5);
    std::size_t not_zero = 0;
    for (int i = 0; i < 20000; ++i) {
        const Vec3<T> q = rng.in_box<T>(300);
        const T k = std::round(q.z);
        const T on = noise(q.x, q.y, k);
        CHECK(within_lipschitz_bound(noise(q.x, q.y, k + h), on, h));
        CHECK(within_lipschitz_bound(noise(q.x, q.y, k - h), on, h));
        // k − h lies in the cell below, evaluated with all eight corners at weight near 1.
        not_zero += std::fabs(on) > T(1e-3);
    }
    CHECK(not_zero > 15000);  // the plane's noise is not trivially 0 (a wrong skip could make it so)
}

TEMPLATE_TEST_CASE("the 1-D noise slope is at most 1.35, which bounds the wood jitter", "[noise]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const PerlinNoise<T> noise(7);  // the wood's default seed
    double max_slope = 0;
    const double h = 1e-3;
    for (int i = 0; i < 256 * 200; ++i) {
        const double x = i / 200.0;
        max_slope = std::max(max_slope, std::fabs(double(noise(T(x + h))) - double(noise(T(x)))) / h);
    }
    // max over t of |1 − u − u′t| + |u + u′(t − 1)| for the quintic fade u is 1.3473; float
    // differences add rounding noise of order eps/h.
    CHECK(max_slope <= (std::is_same_v<T, float> ? 1.37 : 1.3474));
    CHECK(max_slope > 0.5);
}

TEMPLATE_TEST_CASE("noise is deterministic for a seed and differs between seeds", "[noise]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const PerlinNoise<T> a(11), b(11), c(12);
    int differ = 0;
    test::Rng rng(9);
    for (int i = 0; i < 1000; ++i) {
        const Vec3<T> p = rng.in_box<T>(20);
        CHECK(a(p) == b(p));
        differ += a(p) != c(p);
    }
    CHECK(differ > 900);
}

TEMPLATE_TEST_CASE("noise has mean near zero", "[noise]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const PerlinNoise<T> noise(13);
    test::Rng rng(10);
    double sum = 0, sum_sq = 0;
    const int n = 100000;
    for (int i = 0; i < n; ++i) {
        const double v = double(noise(rng.in_box<T>(100)));
        sum += v;
        sum_sq += v * v;
    }
    const double mean = sum / n, sd = std::sqrt(sum_sq / n - mean * mean);
    // Samples over 200³ cells are close to independent: the mean is within a few standard errors.
    CHECK(std::fabs(mean) < 5 * sd / std::sqrt(double(n)));
    CHECK(sd > 0.1);
}

TEMPLATE_TEST_CASE("noise is finite everywhere, with no overflow far from the origin", "[noise]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const PerlinNoise<T> noise(17);
    const T inf = std::numeric_limits<T>::infinity(), nan = std::numeric_limits<T>::quiet_NaN();
    for (T x : {T(1e9), T(-1e9), T(3e9 + 0.5), T(1e18), T(-1e30), std::numeric_limits<T>::max(),
                std::numeric_limits<T>::lowest(), std::numeric_limits<T>::denorm_min()}) {
        CHECK(std::isfinite(noise(x, x * T(0.5), -x)));
        CHECK(std::isfinite(noise(x)));
    }
    CHECK(noise(inf, 0, 0) == T(0));
    CHECK(noise(nan, 1, 2) == T(0));
    CHECK(noise(T(0.5), nan) == T(0));
}

TEST_CASE("far from the origin double keeps the pattern that float loses", "[noise]") {
    // Noise is periodic with period 256: at 1e9 + f the value equals the value at (1e9 mod 256) + f.
    const PerlinNoise<double> nd(19);
    const PerlinNoise<float> nf(19);
    const double base = 1e9, reduced = std::fmod(base, 256.0);
    for (double f : {0.125, 0.3, 0.77}) {
        CHECK(nd(base + f, 0.4, 0.6) == Approx(nd(reduced + f, 0.4, 0.6)).margin(1e-6));
    }
    // In float, 1e9 + f rounds to a multiple of 64: every sample is a lattice point, noise 0.
    for (float f : {0.125f, 0.3f, 0.77f}) CHECK(nf(1e9f + f, 0.0f, 0.0f) == 0.0f);
}

TEMPLATE_TEST_CASE("fractal sums are bounded by the sum of their amplitudes", "[noise]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const PerlinNoise<T> noise(23);
    test::Rng rng(11);
    for (int octaves : {1, 2, 4, 8}) {
        const Fractal<T> f{octaves, T(2), T(0.5)};
        for (int i = 0; i < 2000; ++i) {
            const Vec3<T> p = rng.in_box<T>(10);
            CHECK(std::fabs(fractal_sum(noise, p, f)) <= T(1.1) * f.amplitude_bound());
            const T t = turbulence(noise, p, f);
            CHECK(t >= T(0));
            CHECK(t <= T(1.1) * f.amplitude_bound());
        }
    }
    // One octave of turbulence is |noise|.
    const Vec3<T> p{T(0.3), T(1.7), T(-2.2)};
    CHECK(turbulence(noise, p, Fractal<T>{1}) == std::fabs(noise(p)));
}

TEST_CASE("the mean of |noise| is the constant filtered turbulence replaces faded octaves with", "[noise][filter]") {
    test::Rng rng(91);
    for (std::uint64_t seed : {1u, 4u}) {
        const PerlinNoise<double> noise(seed);
        double sum = 0;
        const int n = 400000;
        for (int i = 0; i < n; ++i) sum += std::fabs(noise(rng.in_box<double>(200)));
        INFO("seed " << seed);
        CHECK(sum / n == Approx(mean_abs_noise).epsilon(0.01));
    }
}

TEMPLATE_TEST_CASE("a filtered octave sum converges to the point-sampled one as the footprint shrinks", "[noise][filter]",
                   WHITTED_TEST_SCALARS) {
    using T = TestType;
    const PerlinNoise<T> noise(3);
    const Fractal<T> fractal{6, T(2), T(0.5)};
    test::Rng rng(92);
    std::vector<Vec3<T>> points;
    for (int i = 0; i < 300; ++i) points.push_back(rng.in_box<T>(20));
    for (const Vec3<T>& p : points) {  // no footprint: the point sample, exactly
        CHECK(fractal_sum(noise, p, fractal, T(0)) == fractal_sum(noise, p, fractal));
        CHECK(turbulence(noise, p, fractal, T(0)) == turbulence(noise, p, fractal));
    }
    // The largest gap over the points shrinks with the footprint, at least in proportion to it
    // (each octave fades as a smoothstep from weight 1 at f·footprint = 0, quadratically; the
    // faded means of the octaves past the count add up to a term linear in the footprint).
    double previous_fbm = 1e9, previous_turb = 1e9;
    for (const T footprint : {T(0.3), T(0.03), T(0.003), T(3e-4), T(3e-5)}) {
        double fbm_gap = 0, turb_gap = 0;
        for (const Vec3<T>& p : points) {
            fbm_gap = std::max(fbm_gap, std::fabs(double(fractal_sum(noise, p, fractal, footprint) - fractal_sum(noise, p, fractal))));
            turb_gap = std::max(turb_gap, std::fabs(double(turbulence(noise, p, fractal, footprint) - turbulence(noise, p, fractal))));
        }
        INFO("footprint " << footprint << ": largest gap fbm " << fbm_gap << ", turbulence " << turb_gap);
        CHECK(fbm_gap < previous_fbm);
        CHECK(turb_gap < previous_turb);
        if (footprint <= T(0.003)) {
            CHECK(fbm_gap < 0.2 * previous_fbm + 1e-6);
            CHECK(turb_gap <= 3 * double(footprint) + 1e-6);
        }
        previous_fbm = fbm_gap;
        previous_turb = turb_gap;
    }
    CHECK(previous_fbm < 1e-5);
    CHECK(previous_turb < 1e-4);
}

TEMPLATE_TEST_CASE("filtered turbulence varies less over a pixel-sized patch as the footprint grows", "[noise][filter]",
                   WHITTED_TEST_SCALARS) {
    using T = TestType;
    const PerlinNoise<T> noise(5);
    const Fractal<T> fractal{8, T(2), T(0.5)};
    test::Rng rng(93);
    std::vector<Vec3<T>> centres;
    for (int j = 0; j < 60; ++j) centres.push_back(rng.in_box<T>(50));
    double previous = 1e9;
    for (const T footprint : {T(0), T(0.05), T(0.2), T(0.5), T(2), T(8)}) {
        // The variance of the values over a patch one unit wide (a pixel), mean over patches.
        double variance = 0;
        const int samples = 40;
        test::Rng offsets(94);
        for (const Vec3<T>& centre : centres) {
            double sum = 0, squares = 0;
            for (int i = 0; i < samples; ++i) {
                const Vec3<T> p = centre + Vec3<T>{T(offsets.uniform(-0.5, 0.5)), T(offsets.uniform(-0.5, 0.5)), T(0)};
                const double v = double(turbulence(noise, p, fractal, footprint));
                sum += v;
                squares += v * v;
            }
            variance += (squares - sum * sum / samples) / (samples - 1) / double(centres.size());
        }
        INFO("footprint " << footprint << ": variance within a patch " << variance);
        if (footprint < T(8)) CHECK(variance < previous);
        else CHECK(variance < 1e-9);  // 8 widths of the first octave: everything averaged away
        previous = variance;
    }
}
