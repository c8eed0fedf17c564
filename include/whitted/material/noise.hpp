#pragma once
// Ken Perlin's improved gradient noise (SIGGRAPH 2002) in 1, 2 and 3 dimensions, and the two
// fractal sums built from it.
//
// Corner gradients: Perlin picks a corner's gradient through a permutation table. Here the
// corner's lattice coordinates are hashed instead (a multiply per axis and Wellons' lowbias32
// finaliser): the same twelve cube-edge gradients, spread as evenly, but computable in SIMD
// lanes without gathers, so a packet of sample points costs little more than one. The code is
// written once for any lane type (math/lanes.hpp): float, double and packets share it, and a
// packet's lanes equal the scalar values (tests/test_noise.cpp).
//
// Determinism: the hash depends only on the corner and the seed, so a seed gives the same
// pattern on every platform and standard library.
//
// Far from the origin: the lattice has period 256 in every axis, so each coordinate is first
// reduced with fmod(x, 256), which is exact in IEEE arithmetic. No integer conversion ever sees
// a large value (no overflow at 1e9 or 1e300) and the reduced coordinate carries all the
// fractional information the input had. What is lost is lost in the input itself: a float at
// 1e7 has a spacing of 1, so every float coordinate beyond 2^24 is a lattice point and the
// noise there is exactly 0 (docs/materials.md shows the pattern dissolve). Non-finite input
// gives 0, never NaN.

#include <cmath>
#include <cstdint>
#include <limits>

#include "../math/lanes.hpp"
#include "../math/vec3.hpp"

namespace whitted {

template <class T>
class PerlinNoise {
public:
    explicit PerlinNoise(std::uint64_t seed = 0) {
        std::uint64_t state = seed;
        seed_ = std::uint32_t(splitmix64(state) >> 32);
    }

    /// 1-D noise in about [−0.5, 0.5]; zero at integers.
    T operator()(T x) const {
        using std::isfinite;
        if (!isfinite(x)) return T(0);
        return lattice1(reduce(x));
    }

    /// 2-D noise in about [−1, 1]; zero at lattice points.
    T operator()(T x, T y) const {
        using std::isfinite;
        if (!isfinite(x) || !isfinite(y)) return T(0);
        return lattice2(reduce(x), reduce(y));
    }

    /// 3-D noise in about [−1, 1]; zero at lattice points.
    T operator()(T x, T y, T z) const {
        using std::isfinite;
        if (!isfinite(x) || !isfinite(y) || !isfinite(z)) return T(0);
        return lattice3(reduce(x), reduce(y), reduce(z));
    }

    /// 3-D noise of a packet of points. Lanes beyond 2^30 or not finite (rare: they need the
    /// period reduction) are evaluated one by one.
    template <class V>
        requires(is_packet_v<V> && std::is_same_v<typename Lanes<V>::Scalar, T>)
    WHITTED_LANE_INLINE V operator()(const V& x, const V& y, const V& z) const {
        const V limit = V(T(direct_limit));  // false for NaN and ±∞ as well
        if (all((lane_abs(x) < limit) && (lane_abs(y) < limit) && (lane_abs(z) < limit))) return lattice3(x, y, z);
        V result;
        for (int i = 0; i < Lanes<V>::size; ++i) result[i] = (*this)(T(x[i]), T(y[i]), T(z[i]));
        return result;
    }

    /// 1-D noise of a packet of values (lanes needing the period reduction one by one).
    template <class V>
        requires(is_packet_v<V> && std::is_same_v<typename Lanes<V>::Scalar, T>)
    V operator()(const V& x) const {
        if (all(lane_abs(x) < T(direct_limit))) return lattice1(x);
        V result;
        for (int i = 0; i < Lanes<V>::size; ++i) result[i] = (*this)(T(x[i]));
        return result;
    }

    template <class V>
    V operator()(const Vec3<V>& p) const {
        return (*this)(p.x, p.y, p.z);
    }

private:
    /// Coordinates below this magnitude go straight to the lattice (their floor fits the int32
    /// lattice arithmetic); larger ones are first reduced modulo the 256-cell period.
    static constexpr std::int32_t direct_limit = std::int32_t(1) << 30;
    // Odd multipliers that spread the 256 lattice indices of each axis over all 32 bits.
    static constexpr std::uint32_t step_x = 0x9E3779B1u, step_y = 0x85EBCA77u, step_z = 0xC2B2AE3Du;

    /// x reduced into [0, 256) when beyond 2^30 (exact, but slow); unchanged otherwise.
    static T reduce(T x) {
        using std::fabs;
        using std::fmod;
        if (fabs(x) < T(direct_limit)) return x;
        x = fmod(x, T(256));  // in (−256, 256)
        return x < T(0) ? x + T(256) : x;
    }

    /// Lattice cell of x (|x| < 2^30): its corner index in [0, 255] times the axis step, the next
    /// corner's, and the position inside the cell in [0, 1].
    template <class V>
    struct Cell {
        typename Lanes<V>::UInt lo, hi;
        V frac;
    };
    template <class V>
    WHITTED_LANE_INLINE static Cell<V> cell(const V& x, std::uint32_t step) {
        // floor() fits an int here and x − ⌊x⌋ is exact. A NaN (a masked-off lane's point)
        // takes cell 0 rather than an undefined conversion to int; its value stays NaN.
        const V base = lane_floor(select(x == x, x, V(0)));
        const auto index = to_int(base) & 255;
        return {to_unsigned<V>(index) * step, to_unsigned<V>((index + 1) & 255) * step, x - base};
    }

    /// Wellons' lowbias32, whose every input bit affects every output bit, less its last step
    /// (h ^= h >> 16), which changes only the low 16 bits: the gradients read only the top four.
    template <class U>
    WHITTED_LANE_INLINE static U mix(U h) {
        h ^= h >> 16;
        h *= 0x7feb352du;
        h ^= h >> 15;
        h *= 0x846ca68bu;
        return h;
    }

    template <class V>
    WHITTED_LANE_INLINE static V fade(const V& t) {
        return t * t * t * lane_fma(t, lane_fma(t, V(T(6)), V(T(-15))), V(T(10)));
    }
    /// a + (b − a)·w, fused: the noise's seven interpolations per lookup.
    template <class V>
    WHITTED_LANE_INLINE static V mix_lerp(const V& a, const V& b, const V& w) { return lane_fma(b - a, w, a); }

    template <class V>
    V lattice1(const V& x) const {
        const Cell<V> cx = cell(x, step_x);
        return mix_lerp(grad1(mix(cx.lo + seed_), cx.frac), grad1(mix(cx.hi + seed_), cx.frac - T(1)), fade(cx.frac));
    }

    template <class V>
    V lattice2(const V& x, const V& y) const {
        const Cell<V> cx = cell(x, step_x), cy = cell(y, step_y);
        const V u = fade(cx.frac), v = fade(cy.frac);
        const V fx = cx.frac, fy = cy.frac;
        auto corner = [&](const auto& hx, const auto& hy, const V& dx, const V& dy) {
            return grad2(mix(hx + hy + seed_), dx, dy);
        };
        return mix_lerp(mix_lerp(corner(cx.lo, cy.lo, fx, fy), corner(cx.hi, cy.lo, fx - T(1), fy), u),
                    mix_lerp(corner(cx.lo, cy.hi, fx, fy - T(1)), corner(cx.hi, cy.hi, fx - T(1), fy - T(1)), u), v);
    }

    template <class V>
    V lattice3(const V& x, const V& y, const V& z) const {
        const Cell<V> cx = cell(x, step_x), cy = cell(y, step_y), cz = cell(z, step_z);
        const V u = fade(cx.frac), v = fade(cy.frac), w = fade(cz.frac);
        const V x0 = cx.frac, y0 = cy.frac, z0 = cz.frac;
        const V x1 = x0 - T(1), y1 = y0 - T(1), z1 = z0 - T(1);
        // The y and z parts of the corner hashes, shared by the x pairs.
        const auto yz00 = cy.lo + cz.lo + seed_, yz10 = cy.hi + cz.lo + seed_;
        const V near = mix_lerp(mix_lerp(corner3(cx.lo, yz00, x0, y0, z0), corner3(cx.hi, yz00, x1, y0, z0), u),
                                mix_lerp(corner3(cx.lo, yz10, x0, y1, z0), corner3(cx.hi, yz10, x1, y1, z0), u), v);
        // Points on a lattice plane z = k weigh the far corners by exactly 0 (fma(b − a, 0, a)
        // is a): skipped, the value unchanged. An axis-aligned plane's refined hit points (the
        // default, error-bound offsets) are at height exactly 0 in its own frame
        // (tests/test_plane.cpp), so a marble floor's noise is 2-D.
        if (all(w == T(0))) return near;
        const auto yz01 = cy.lo + cz.hi + seed_, yz11 = cy.hi + cz.hi + seed_;
        return mix_lerp(near,
                        mix_lerp(mix_lerp(corner3(cx.lo, yz01, x0, y0, z1), corner3(cx.hi, yz01, x1, y0, z1), u),
                                 mix_lerp(corner3(cx.lo, yz11, x0, y1, z1), corner3(cx.hi, yz11, x1, y1, z1), u), v),
                        w);
    }

    /// One corner's term: its gradient (from the hash of its x part and its y, z and seed part)
    /// dotted with the offset from the corner.
    template <class U, class V>
    WHITTED_LANE_INLINE static V corner3(const U& hx, const U& hyz, const V& dx, const V& dy, const V& dz) {
        return grad3(mix(hx + hyz), dx, dy, dz);
    }

    template <class V>
    static V grad1(const typename Lanes<V>::UInt& hash, const V& x) {
        // Sixteen gradients evenly spread over [−1, 1], none zero.
        return (to_real<V>(to_signed<V>(hash >> 28)) - T(7.5)) / T(7.5) * x;
    }

    template <class V>
    static V grad2(const typename Lanes<V>::UInt& hash, const V& x, const V& y) {
        // Eight directions: the axes and the diagonals, all of unit length.
        constexpr T d = T(0.70710678118654752);
        constexpr T gx[8] = {1, -1, 0, 0, d, d, -d, -d};
        constexpr T gy[8] = {0, 0, 1, -1, d, -d, d, -d};
        if constexpr (is_packet_v<V>) {
            V r;
            for (int i = 0; i < Lanes<V>::size; ++i) {
                const std::uint32_t h = hash[i] >> 29;
                r[i] = gx[h] * x[i] + gy[h] * y[i];
            }
            return r;
        } else {
            const std::uint32_t h = hash >> 29;
            return gx[h] * x + gy[h] * y;
        }
    }

    /// Perlin's twelve cube-edge directions, four of them repeated to fill sixteen.
    template <class V>
    WHITTED_LANE_INLINE static V grad3(const typename Lanes<V>::UInt& hash, const V& x, const V& y, const V& z) {
        if constexpr (is_packet_v<V> && sizeof(T) == sizeof(std::int32_t)) {
            // Branch-free over lanes: the gradient is ±u ± v with u, v two of x, y, z, chosen by
            // the code's bits b3 b2 b1 b0 (the hash's top four: u = x for codes 0–7, v = y for
            // 0–3 and x for 12 and 14, b0 and b1 the signs). Each bit is read where a select
            // and a sign flip look, in the sign bit: shifted there, not extracted and compared.
            using Int = typename Lanes<V>::Int;
            const Int b3 = to_signed<V>(hash), b2 = b3 << 1, b1 = b3 << 2, b0 = b3 << 3;
            auto sign_set = [](const Int& sign_bit) { return mask_as<V>(sign_bit < 0); };
            const Int sign_only(std::numeric_limits<std::int32_t>::min());
            auto signed_by = [&](const V& a, const Int& sign_bit) {
                return lane_bit_cast<V>(lane_bit_cast<Int>(a) ^ (sign_bit & sign_only));
            };
            const V u = select(sign_set(b3), y, x);
            const V v = select(sign_set(b3 & b2 & ~b0), x, select(sign_set(b3 | b2), z, y));
            return signed_by(u, b0) + signed_by(v, b1);
        } else if constexpr (is_packet_v<V>) {
            const auto h = to_signed<V>(hash >> 28);
            const V code = to_real<V>(h);
            const V u = select(code < T(8), x, y);
            const V v = select(code < T(4), y, select(either(code == T(12), code == T(14)), x, z));
            return (T(1) - T(2) * to_real<V>(h & 1)) * u + (T(1) - to_real<V>(h & 2)) * v;
        } else {
            // One scalar: small tables beat the branches (the corner hashes of random points are
            // unpredictable; a branch per corner cost 5.6x, docs/materials.md).
            constexpr T gx[16] = {1, -1, 1, -1, 1, -1, 1, -1, 0, 0, 0, 0, 1, 0, -1, 0};
            constexpr T gy[16] = {1, 1, -1, -1, 0, 0, 0, 0, 1, -1, 1, -1, 1, -1, 1, -1};
            constexpr T gz[16] = {0, 0, 0, 0, 1, 1, -1, -1, 1, 1, -1, -1, 0, 1, 0, -1};
            const std::uint32_t h = hash >> 28;
            return gx[h] * x + gy[h] * y + gz[h] * z;
        }
    }

    static std::uint64_t splitmix64(std::uint64_t& state) {
        std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }

    std::uint32_t seed_ = 0;
};

/// How octaves of noise are summed: frequency × lacunarity and amplitude × gain per octave.
template <class T>
struct Fractal {
    int octaves = 4;
    T lacunarity = T(2);
    T gain = T(0.5);

    /// Largest |sum| for noise bounded by 1: Σ gain^k.
    T amplitude_bound() const {
        T sum = 0, a = 1;
        for (int k = 0; k < octaves; ++k, a *= gain) sum += a;
        return sum;
    }
};

// --- filtering: octaves faded out at the footprint's limit -------------------------------------
//
// A surface point stands for a pixel's footprint there: a disc `footprint` wide in the noise's
// own units. An octave whose lattice frequency f has f · footprint beyond `fade_end` would only
// alias (its features are smaller than the footprint): it is replaced by its mean over the
// footprint — 0 for the noise, `mean_abs_noise` for its absolute value — and octaves in between
// blend smoothly from the value to the mean (Perlin and Worley's clamping, "Texturing and
// Modeling", ch. 2). Octaves past the end are not evaluated, so far and grazing surfaces cost
// less. A footprint of 0 gives the point-sampled sum exactly.

/// An octave of frequency f is faded out completely once f · footprint reaches this.
inline constexpr double octave_fade_end = 0.6;

/// Mean of |noise| for the 3-D noise over the lattice: what a turbulence octave averages to
/// (0.2201–0.2204 over 2·10^6 points for three seeds; pinned by tests/test_noise.cpp).
inline constexpr double mean_abs_noise = 0.2203;

/// How many octaves past the count turbulence looks at for their faded means (beyond, all are
/// as faded as the last: 2^-6 of the first octave's amplitude at gain 1/2).
inline constexpr int max_tail_octaves = 6;

/// How much of an octave is faded out, from its frequency · footprint in units of
/// octave_fade_end: 0 (a point sample) rising smoothly (smoothstep) to 1 (only its mean is left).
/// The two ends are exact, so a blend by it returns the point sample or the mean unrounded.
template <class V>
WHITTED_LANE_INLINE V octave_faded_share(const V& frequency_times_footprint_over_end) {
    using T = typename Lanes<V>::Scalar;
    const V u = lane_clamp01(frequency_times_footprint_over_end);
    return u * u * (T(3) - T(2) * u);
}

/// Σ gain^k · g(noise(lacunarity^k · p)), point-sampled: fBm (g the identity) and turbulence
/// (g = |·|) without a footprint.
template <class T, class V, class OctaveValue>
V point_sampled_sum(const PerlinNoise<T>& noise, const Vec3<V>& p, const Fractal<T>& f, const OctaveValue& g) {
    V sum(T(0));
    T amplitude = 1, frequency = 1;
    for (int k = 0; k < f.octaves; ++k) {
        sum = lane_fma(V(amplitude), g(noise(p * frequency)), sum);
        amplitude *= f.gain;
        frequency *= f.lacunarity;
    }
    return sum;
}

/// Fractal Brownian motion, point-sampled: Σ gain^k · noise(lacunarity^k · p).
template <class T, class V>
V fractal_sum(const PerlinNoise<T>& noise, const Vec3<V>& p, const Fractal<T>& f) {
    return point_sampled_sum(noise, p, f, [](const V& n) { return n; });
}

/// Fractal Brownian motion with each octave faded out as its frequency passes the footprint's
/// limit (its mean over the footprint is 0). A footprint of 0 gives the point-sampled sum exactly.
template <class T, class V>
V fractal_sum(const PerlinNoise<T>& noise, const Vec3<V>& p, const Fractal<T>& f, const V& footprint) {
    if (none(footprint > T(0))) return fractal_sum(noise, p, f);  // as turbulence below
    const V scaled_footprint = footprint * T(1 / octave_fade_end);
    V sum(T(0));
    T amplitude = 1, frequency = 1;
    for (int k = 0; k < f.octaves; ++k) {
        const V kept = T(1) - octave_faded_share(scaled_footprint * frequency);
        if (none(kept > T(0))) break;  // this octave and every finer one average to 0
        sum = lane_fma(V(amplitude), kept * noise(p * frequency), sum);
        amplitude *= f.gain;
        frequency *= f.lacunarity;
    }
    return sum;
}

/// Perlin's turbulence, point-sampled: Σ gain^k · |noise(lacunarity^k · p)|, creased where the
/// noise is 0.
template <class T, class V>
V turbulence(const PerlinNoise<T>& noise, const Vec3<V>& p, const Fractal<T>& f) {
    return point_sampled_sum(noise, p, f, [](const V& n) { return lane_abs(n); });
}

/// Turbulence filtered over a footprint: octaves beyond the footprint's limit count with their
/// mean. A footprint of 0 gives the point-sampled sum exactly, and a lane's sum never depends on
/// its packet's other lanes (work is skipped only where it would add exact zeros).
template <class T, class V>
V turbulence(const PerlinNoise<T>& noise, const Vec3<V>& p, const Fractal<T>& f, const V& footprint) {
    // No lane with a footprint (filtering off, or a point seen from nowhere): the same sum,
    // without the fade weights.
    if (none(footprint > T(0))) return turbulence(noise, p, f);
    const V scaled_footprint = footprint * T(1 / octave_fade_end);
    const V mean = V(T(mean_abs_noise));
    V sum(T(0));
    T amplitude = 1, frequency = 1;
    for (int k = 0; k < f.octaves; ++k) {
        const V faded = octave_faded_share(scaled_footprint * frequency);
        const V kept = T(1) - faded;
        // Where every lane's octave is faded out, its mean is all there is to add: the noise is
        // not evaluated. (kept·|noise| + faded·mean is exactly |noise| or the mean at the ends.)
        const V term = any(kept > T(0)) ? lane_fma(kept, lane_abs(noise(p * frequency)), faded * mean) : mean;
        sum = lane_fma(V(amplitude), term, sum);
        amplitude *= f.gain;
        frequency *= f.lacunarity;
    }
    // Octaves beyond the count are not evaluated, but where the footprint would have faded
    // them they add their mean: the part of them a filter keeps. It vanishes with the
    // footprint (the point-sampled sum again) and tends to Σ_{k>=octaves} gain^k · mean as it
    // grows, whatever the count — fewer octaves then cost detail, not brightness.
    if (any(footprint > T(0)) && f.gain < T(1)) {
        // Counted as the tail's whole amplitude less the part each octave keeps: octaves
        // keeping nothing subtract exact zeros, so the loop ends once every lane's keep nothing
        // (finer octaves keep less, while the lacunarity is at least 1). The rest, past the
        // last octave looked at, is as faded as that one.
        T tail_amplitude[max_tail_octaves + 1];
        T whole_amplitude = 0;
        for (int j = 0; j <= max_tail_octaves; ++j, amplitude *= f.gain) {
            tail_amplitude[j] = j < max_tail_octaves ? amplitude : amplitude / (T(1) - f.gain);
            whole_amplitude += tail_amplitude[j];
        }
        V kept_amplitude(T(0));
        for (int j = 0; j <= max_tail_octaves; ++j) {
            const V kept = T(1) - octave_faded_share(scaled_footprint * frequency);
            if (f.lacunarity >= T(1) && none(kept > T(0))) break;
            kept_amplitude = lane_fma(V(tail_amplitude[j]), kept, kept_amplitude);
            frequency *= f.lacunarity;
        }
        const V faded_amplitude = select(footprint > T(0), whole_amplitude - kept_amplitude, V(T(0)));
        sum = lane_fma(faded_amplitude, mean, sum);
    }
    return sum;
}

}  // namespace whitted
