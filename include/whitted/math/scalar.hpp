#pragma once
// Scalar helpers shared by every numeric variant (float, double, and SIMD packets of either).
//
// Branch-light code calls `select(mask, a, b)` instead of `mask ? a : b`, so that the same
// template body can be instantiated with a packet type whose comparisons return lane masks.

#include <cmath>
#include <concepts>
#include <cstdint>
#include <limits>

namespace whitted {

template <class T>
constexpr T select(bool mask, T if_true, T if_false) {
    return mask ? if_true : if_false;
}

template <class T>
constexpr T infinity() {
    return std::numeric_limits<T>::infinity();
}

template <class T>
constexpr T clamp01(T x) {
    return x < T(0) ? T(0) : (x > T(1) ? T(1) : x);
}

template <class T>
constexpr T lerp(T a, T b, T weight) {
    return a + (b - a) * weight;
}

/// Precision-dependent constants, one specialisation per scalar type, so that no tolerance is
/// a bare literal at a call site.
template <class T>
struct ScalarTraits;

template <>
struct ScalarTraits<float> {
    /// Relative offset of a spawned ray's origin from the surface it leaves, scaled by the
    /// magnitude of the hit point (see `offset_ray_origin`).
    static constexpr float relative_ray_offset = 1e-4f;
    /// Absolute floor of that offset for hit points near the origin.
    static constexpr float absolute_ray_offset = 1e-5f;
};

template <>
struct ScalarTraits<double> {
    static constexpr double relative_ray_offset = 1e-9;
    static constexpr double absolute_ray_offset = 1e-10;
};

}  // namespace whitted
