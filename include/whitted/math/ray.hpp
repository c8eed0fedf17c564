#pragma once
// A ray o + t·d. The direction need not be unit length: shapes solve for t in the ray's own
// parametrisation, so a transformed ray keeps its t values.

#include <cmath>

#include "vec3.hpp"

namespace whitted {

template <class T>
struct Ray {
    Vec3<T> origin;
    Vec3<T> direction;

    constexpr Vec3<T> at(T t) const { return origin + direction * t; }
};

/// The one validity rule of every scene query: a finite origin and a finite, non-zero direction.
/// Queries on any other ray answer "no hit". (How long the direction is does not matter: see
/// QueryRay.)
template <class T>
bool is_valid(const Ray<T>& ray) {
    const Vec3<T>& d = ray.direction;
    return is_finite(ray.origin) && is_finite(d) && (d.x != T(0) || d.y != T(0) || d.z != T(0));
}

/// is_valid for each lane of a ray or a packet of rays (NaN compares false: not valid).
template <class V>
WHITTED_LANE_INLINE MaskOf<V> valid_lanes(const Ray<V>& ray) {
    if constexpr (!is_packet_v<V>) {
        return is_valid(ray);
    } else {
        using T = ScalarOf<V>;
        const V inf(infinity<T>());
        const Vec3<V> o = abs(ray.origin), d = abs(ray.direction);
        const MaskOf<V> finite = o.x < inf && o.y < inf && o.z < inf && d.x < inf && d.y < inf && d.z < inf;
        return finite && (d.x != T(0) || d.y != T(0) || d.z != T(0));
    }
}

/// The ray a scene query works on. Shapes square the direction (a = d·d), so a very long or very
/// short one would overflow or underflow, and Embree rejects directions beyond about 1.8e18. A
/// direction whose largest component lies outside [2⁻¹⁶, 2¹⁶] is therefore scaled by a power of
/// two into [1, 2), and distances are scaled back: both scalings are exact, and every shape's
/// arithmetic is homogeneous in d, so a direction inside the range gives bit for bit the answer
/// it gave before, and one outside it gives the answer its rescaled twin gives.
template <class T>
class QueryRay {
public:
    explicit QueryRay(const Ray<T>& caller) : ray_(caller), valid_(is_valid(caller)) {
        if (!valid_) return;
        const T largest = max_abs(caller.direction);
        if (largest < T(0x1p-16) || largest > T(0x1p16)) {
            exponent_ = std::ilogb(largest);
            ray_.direction = {std::ldexp(caller.direction.x, -exponent_), std::ldexp(caller.direction.y, -exponent_),
                              std::ldexp(caller.direction.z, -exponent_)};
        }
    }

    bool valid() const { return valid_; }
    const Ray<T>& ray() const { return ray_; }
    /// A caller's distance in the query ray's parameter (+∞ stays +∞; overflow gives +∞, which
    /// only widens a bound that `to_caller` checks again).
    T to_query(T t) const { return exponent_ == 0 ? t : std::ldexp(t, exponent_); }
    /// A query distance as the caller's; +∞ (no hit) if it does not survive the scaling within
    /// (0, tmax].
    T to_caller(T t, T tmax) const {
        const T back = exponent_ == 0 ? t : std::ldexp(t, -exponent_);
        return back > T(0) && back <= tmax ? back : infinity<T>();
    }

private:
    Ray<T> ray_;
    int exponent_ = 0;
    bool valid_;
};

}  // namespace whitted
