#pragma once
// A hit point with a bound on its rounding error: what robust secondary rays need.
//
// p = o + t·d computed in floating point inherits the error of t, which depends on how well the
// intersection was conditioned (grazing rays, far origins). Every shape therefore *reprojects*
// the computed point onto its surface (`refine`): exactly for the sphere and the plane, by one
// Newton step of the implicit function for the cone. The error of the refined point depends
// only on the magnitudes of the point and of the shape, not on the ray, and is bounded per
// component by `error` (pbrt's approach, tested against long double in tests/test_accuracy.cpp).

#include <cmath>
#include <limits>

#include "../math/vec3.hpp"

namespace whitted {

template <class T>
struct SurfacePosition {
    Vec3<T> point;
    T error = 0;  ///< per-component bound on |point − the true surface point nearest it|
};

/// Unit roundoff u = ε/2, and the classic γ(n) = n·u / (1 − n·u) bound of n rounded operations.
template <class T>
constexpr T unit_roundoff() {
    return std::numeric_limits<T>::epsilon() / T(2);
}
template <class T>
constexpr T gamma(int n) {
    return T(n) * unit_roundoff<T>() / (T(1) - T(n) * unit_roundoff<T>());
}

}  // namespace whitted
