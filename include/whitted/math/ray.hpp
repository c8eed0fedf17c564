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

}  // namespace whitted
