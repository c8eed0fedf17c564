#pragma once
// Ken Perlin's improved gradient noise (SIGGRAPH 2002) in 1, 2 and 3 dimensions, and the two
// fractal sums built from it.
//
// Determinism: the permutation is shuffled by a fixed integer hash of the seed (SplitMix64 and
// Fisher–Yates written out here), so a seed gives the same pattern on every platform and
// standard library.
//
// Far from the origin: the lattice has period 256 in every axis, so each coordinate is first
// reduced with fmod(x, 256), which is exact in IEEE arithmetic. No integer conversion ever sees
// a large value (no overflow at 1e9 or 1e300) and the reduced coordinate carries all the
// fractional information the input had. What is lost is lost in the input itself: a float at
// 1e7 has a spacing of 1, so every float coordinate beyond 2^24 is a lattice point and the
// noise there is exactly 0 (docs/materials.md shows the pattern dissolve). Non-finite input
// gives 0, never NaN.

#include <array>
#include <cmath>
#include <cstdint>

#include "../math/vec3.hpp"

namespace whitted {

template <class T>
class PerlinNoise {
public:
    explicit PerlinNoise(std::uint64_t seed = 0) {
        std::array<std::uint8_t, 256> p{};
        for (int i = 0; i < 256; ++i) p[std::size_t(i)] = std::uint8_t(i);
        std::uint64_t state = seed;
        for (int i = 255; i > 0; --i) {
            const auto j = std::size_t(splitmix64(state) % std::uint64_t(i + 1));
            std::swap(p[std::size_t(i)], p[j]);
        }
        for (std::size_t i = 0; i < 512; ++i) perm_[i] = p[i & 255];
    }

    /// 1-D noise in about [−0.5, 0.5]; zero at integers.
    T operator()(T x) const {
        using std::isfinite;
        if (!isfinite(x)) return T(0);
        const Cell cx = cell(x);
        const T u = fade(cx.frac);
        return lerp(grad1(perm_[cx.index], cx.frac), grad1(perm_[cx.index + 1], cx.frac - T(1)), u);
    }

    /// 2-D noise in about [−1, 1]; zero at lattice points.
    T operator()(T x, T y) const {
        using std::isfinite;
        if (!isfinite(x) || !isfinite(y)) return T(0);
        const Cell cx = cell(x), cy = cell(y);
        const T u = fade(cx.frac), v = fade(cy.frac);
        const int a = perm_[cx.index] + cy.index, b = perm_[cx.index + 1] + cy.index;
        const T fx = cx.frac, fy = cy.frac;
        return lerp(lerp(grad2(perm_[a], fx, fy), grad2(perm_[b], fx - 1, fy), u),
                    lerp(grad2(perm_[a + 1], fx, fy - 1), grad2(perm_[b + 1], fx - 1, fy - 1), u), v);
    }

    /// 3-D noise in about [−1, 1]; zero at lattice points.
    T operator()(T x, T y, T z) const {
        using std::isfinite;
        if (!isfinite(x) || !isfinite(y) || !isfinite(z)) return T(0);
        const Cell cx = cell(x), cy = cell(y), cz = cell(z);
        const T u = fade(cx.frac), v = fade(cy.frac), w = fade(cz.frac);
        const T fx = cx.frac, fy = cy.frac, fz = cz.frac;
        // Hash the eight corners of the cell, as in Perlin's reference implementation.
        const int a = perm_[cx.index] + cy.index, aa = perm_[a] + cz.index, ab = perm_[a + 1] + cz.index;
        const int b = perm_[cx.index + 1] + cy.index, ba = perm_[b] + cz.index, bb = perm_[b + 1] + cz.index;
        return lerp(lerp(lerp(grad3(perm_[aa], fx, fy, fz), grad3(perm_[ba], fx - 1, fy, fz), u),
                         lerp(grad3(perm_[ab], fx, fy - 1, fz), grad3(perm_[bb], fx - 1, fy - 1, fz), u), v),
                    lerp(lerp(grad3(perm_[aa + 1], fx, fy, fz - 1), grad3(perm_[ba + 1], fx - 1, fy, fz - 1), u),
                         lerp(grad3(perm_[ab + 1], fx, fy - 1, fz - 1), grad3(perm_[bb + 1], fx - 1, fy - 1, fz - 1), u),
                         v),
                    w);
    }

    T operator()(const Vec3<T>& p) const { return (*this)(p.x, p.y, p.z); }

private:
    struct Cell {
        int index;  ///< lattice cell in [0, 255]
        T frac;     ///< position inside the cell, in [0, 1]
    };

    static Cell cell(T x) {
        using std::fabs;
        using std::floor;
        using std::fmod;
        // Near the origin floor() fits an int and the fractional part x − ⌊x⌋ is exact. Beyond
        // 2^30 the coordinate is first reduced modulo the period (exact, but slow).
        if (!(fabs(x) < T(1 << 30))) {
            x = fmod(x, T(256));  // in (−256, 256)
            if (x < T(0)) x += T(256);
        }
        const T base = floor(x);
        return {int(base) & 255, x - base};
    }

    static constexpr T fade(T t) { return t * t * t * (t * (t * T(6) - T(15)) + T(10)); }

    static constexpr T grad1(int hash, T x) {
        // Sixteen gradients evenly spread over [−1, 1], none zero.
        return (T(hash & 15) - T(7.5)) / T(7.5) * x;
    }
    // Gradients are looked up in small tables rather than chosen by branches: the corner hashes
    // of random sample points are unpredictable, and a mispredicted branch per corner costs
    // several times the arithmetic (measured: 208 ns per 3-D sample with branches, see
    // docs/materials.md for the table version).
    static constexpr T grad2(int hash, T x, T y) {
        // Eight directions: the axes and the diagonals, all of unit length.
        constexpr T d = T(0.70710678118654752);
        constexpr T gx[8] = {1, -1, 0, 0, d, d, -d, -d};
        constexpr T gy[8] = {0, 0, 1, -1, d, -d, d, -d};
        return gx[hash & 7] * x + gy[hash & 7] * y;
    }
    static constexpr T grad3(int hash, T x, T y, T z) {
        // Perlin's twelve cube-edge directions, four of them repeated to fill sixteen.
        constexpr T gx[16] = {1, -1, 1, -1, 1, -1, 1, -1, 0, 0, 0, 0, 1, 0, -1, 0};
        constexpr T gy[16] = {1, 1, -1, -1, 0, 0, 0, 0, 1, -1, 1, -1, 1, -1, 1, -1};
        constexpr T gz[16] = {0, 0, 0, 0, 1, 1, -1, -1, 1, 1, -1, -1, 0, 1, 0, -1};
        const int h = hash & 15;
        return gx[h] * x + gy[h] * y + gz[h] * z;
    }

    static std::uint64_t splitmix64(std::uint64_t& state) {
        std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }

    std::array<std::uint8_t, 512> perm_{};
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

/// Fractal Brownian motion: Σ gain^k · noise(lacunarity^k · p).
template <class T>
T fractal_sum(const PerlinNoise<T>& noise, const Vec3<T>& p, const Fractal<T>& f) {
    T sum = 0, amplitude = 1, frequency = 1;
    for (int k = 0; k < f.octaves; ++k) {
        sum += amplitude * noise(p * frequency);
        amplitude *= f.gain;
        frequency *= f.lacunarity;
    }
    return sum;
}

/// Perlin's turbulence: Σ gain^k · |noise(lacunarity^k · p)|, creased where the noise is 0.
template <class T>
T turbulence(const PerlinNoise<T>& noise, const Vec3<T>& p, const Fractal<T>& f) {
    using std::fabs;
    T sum = 0, amplitude = 1, frequency = 1;
    for (int k = 0; k < f.octaves; ++k) {
        sum += amplitude * fabs(noise(p * frequency));
        amplitude *= f.gain;
        frequency *= f.lacunarity;
    }
    return sum;
}

}  // namespace whitted
