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

/// The one validity rule of every scene query, for one ray or each ray of a packet: a finite
/// origin and a finite, non-zero direction. Queries on any other ray answer "no hit". (How long
/// the direction is does not matter: see QueryRay.) x − x is 0 exactly when x is finite (∞ and
/// NaN give NaN), so one comparison of a sum of such differences tests all six components; the
/// largest magnitude of a finite direction is positive exactly when it is not zero.
template <class V>
WHITTED_LANE_INLINE MaskOf<V> valid_lanes(const Ray<V>& ray) {
    using T = ScalarOf<V>;
    const Vec3<V>& o = ray.origin;
    const Vec3<V>& d = ray.direction;
    const V differences = ((o.x - o.x) + (o.y - o.y)) + ((o.z - o.z) + ((d.x - d.x) + (d.y - d.y) + (d.z - d.z)));
    return differences == T(0) && max_abs(d) > T(0);
}

/// valid_lanes for one ray.
template <class T>
bool is_valid(const Ray<T>& ray) {
    return valid_lanes(ray);
}

}  // namespace whitted
