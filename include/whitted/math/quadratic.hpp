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
T discriminant(T a, T h, T c) {
    using std::fma;
    const T ac = a * c;
    const T ac_error = fma(a, c, -ac);  // exact: a·c = ac + ac_error
    return fma(h, h, -ac) - ac_error;
}

template <class T>
QuadraticRoots<T> solve_quadratic(T a, T h, T c) {
    using std::copysign;
    using std::sqrt;
    const T disc = discriminant(a, h, c);
    QuadraticRoots<T> roots;
    if (a == T(0)) {
        // Linear: 2·h·t + c = 0. The lone root is returned twice so callers need no branch to
        // read it; `real` is false when h = 0 (no root, or every t when c = 0 as well).
        const T t = -c / (T(2) * h);
        roots.near = t;
        roots.far = t;
        roots.real = h != T(0);
        return roots;
    }
    if (!(disc >= T(0))) return roots;
    const T q = -(h + copysign(sqrt(disc), h));
    if (q == T(0)) {  // h = 0 and disc = 0, so c = 0: a double root at zero
        roots.near = roots.far = T(0);
        roots.real = true;
        return roots;
    }
    const T t0 = q / a;
    const T t1 = c / q;
    roots.near = t0 < t1 ? t0 : t1;
    roots.far = t0 < t1 ? t1 : t0;
    roots.real = true;
    return roots;
}

}  // namespace whitted
