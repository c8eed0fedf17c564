#pragma once
// Real roots of a·t² + 2·h·t + c = 0 (the "half-b" form, which saves a factor 2 everywhere a
// ray meets a quadric).
//
// Two sources of error are removed:
// - the discriminant h² − a·c is evaluated with an FMA-compensated product (Kahan), so tangent
//   rays, where h² ≈ a·c, keep their significant digits;
// - the roots are paired as q = −(h + sign(h)·√disc), t = q/a and t = c/q, so neither root is a
//   difference of nearly equal numbers (the textbook formula loses the small root).
// When a = 0 (a ray parallel to a cone's generator line) the equation is linear; q/a would be
// infinite and c/q is exactly the one root, which is what the pairing returns.

#include <cmath>

#include "lanes.hpp"
#include "scalar.hpp"

namespace whitted {

/// T is a scalar or a packet (then `real` is a lane mask).
template <class T>
struct QuadraticRoots {
    T near = T(infinity<typename Lanes<T>::Scalar>());  ///< smaller root (−∞ or +∞ when linear)
    T far = T(infinity<typename Lanes<T>::Scalar>());   ///< larger root
    MaskOf<T> real = MaskOf<T>(false);  ///< false when the discriminant is negative or no root
};

/// h² − a·c with the rounding error of the products compensated.
template <class T>
WHITTED_LANE_INLINE T discriminant(T a, T h, T c) {
    const T ac = a * c;
    const T ac_error = exact_fma(a, c, T(-ac));  // exact: a·c = ac + ac_error
    return exact_fma(h, h, T(-ac)) - ac_error;
}

/// For scalars and packets alike: every case is computed and the lane's own selected, so a
/// packet's lanes get exactly the scalar answer.
template <class T>
WHITTED_LANE_INLINE QuadraticRoots<T> solve_quadratic(T a, T h, T c) {
    using S = typename Lanes<T>::Scalar;
    const T disc = discriminant(a, h, c);
    const T inf(infinity<S>());
    // Linear (a = 0): 2·h·t + c = 0. The lone root is returned twice so callers need no branch
    // to read it; `real` is false when h = 0 (no root, or every t when c = 0 as well).
    const MaskOf<T> linear = a == S(0);
    const T t_linear = -c / (S(2) * h);
    const MaskOf<T> two_roots = disc >= S(0);
    const T q = -(h + lane_copysign(lane_sqrt(select(two_roots, disc, T(S(0)))), h));
    // q = 0 means h = 0 and disc = 0, so c = 0: a double root at zero.
    const MaskOf<T> double_zero = q == S(0);
    const T t0 = q / a;
    const T t1 = c / q;
    const T lo = select(double_zero, T(S(0)), select(t0 < t1, t0, t1));
    const T hi = select(double_zero, T(S(0)), select(t0 < t1, t1, t0));
    QuadraticRoots<T> roots;
    roots.real = (linear && h != S(0)) || (!linear && two_roots);
    roots.near = select(linear, t_linear, select(two_roots, lo, inf));
    roots.far = select(linear, t_linear, select(two_roots, hi, inf));
    return roots;
}

}  // namespace whitted
