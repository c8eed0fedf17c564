#pragma once
// Embree traverses in float; whitted's queries are in T (float or double). What crosses from one
// to the other is rounded so that Embree can only cull less, never more: boxes outward, prune
// distances up, and a double ray moved to where it enters the scene before it is rounded (so
// that its float copy errs by the scene's magnitude times 2⁻²⁴, not the origin's).
// docs/embree.md gives the argument.

#include <cmath>
#include <limits>
#include <utility>

#include "../math/bounds.hpp"
#include "../math/ray.hpp"
#include "device.hpp"

namespace whitted::embree_detail {

/// A float no larger than x.
template <class T>
float round_down(T x) {
    float f = float(x);
    if (T(f) > x) f = std::nextafter(f, -std::numeric_limits<float>::infinity());
    return f;
}
/// A float no smaller than x.
template <class T>
float round_up(T x) {
    float f = float(x);
    if (T(f) < x) f = std::nextafter(f, std::numeric_limits<float>::infinity());
    return f;
}

/// The box in Embree's floats, holding `box`.
template <class T>
RTCBounds float_bounds(const Bounds3<T>& box) {
    RTCBounds out{};
    out.lower_x = round_down(box.lower.x);
    out.lower_y = round_down(box.lower.y);
    out.lower_z = round_down(box.lower.z);
    out.upper_x = round_up(box.upper.x);
    out.upper_y = round_up(box.upper.y);
    out.upper_z = round_up(box.upper.z);
    return out;
}

/// Where the ray enters and leaves `box` (in its own parameter), or an empty interval.
template <class T>
std::pair<T, T> clip(const Ray<T>& ray, const Bounds3<T>& box) {
    T enter = -infinity<T>(), exit = infinity<T>();
    for (int axis = 0; axis < 3; ++axis) {
        const T o = ray.origin[axis], d = ray.direction[axis];
        const T lo = box.lower[axis], hi = box.upper[axis];
        if (d == T(0)) {
            if (o < lo || o > hi) return {infinity<T>(), -infinity<T>()};
            continue;
        }
        const T t0 = (lo - o) / d, t1 = (hi - o) / d;
        enter = std::fmax(enter, std::fmin(t0, t1));
        exit = std::fmin(exit, std::fmax(t0, t1));
    }
    return {enter, exit};
}

/// Embree's float ray for a query: origin, direction and prune distance.
struct FloatRay {
    float org[3], dir[3], tfar;
};

}  // namespace whitted::embree_detail
