#pragma once
// Where a secondary ray starts. A hit point carries rounding error, so a ray spawned exactly
// there can find the surface it leaves at t ≈ 0 ("shadow acne"), or slip through a surface it
// should enter. The origin is pushed along the normal, to the side the new ray leaves by.
//
// - Error bound (the default): the hit was reprojected onto its surface (`Shape::refine`), and
//   its per-component error e is known; the true surface is within √3·e of it, so the origin is
//   pushed by twice that, plus the rounding of the push itself. The offset scales with the
//   hit's own magnitude and the shape's: a scene behaves the same at 1e-3 and at 1e6.
// - Fixed epsilon: the raw hit pushed by `absolute + relative·|p|` from ScalarTraits. Its
//   absolute floor makes it scale-dependent; it is kept for the speed/accuracy study.

#include <cmath>
#include <numbers>

#include "../math/lanes.hpp"
#include "../math/vec3.hpp"
#include "../shape/surface_position.hpp"

namespace whitted {

template <class T>
WHITTED_LANE_INLINE Vec3<T> push_along_normal(const Vec3<T>& point, const Vec3<T>& normal, const Vec3<T>& direction, T offset) {
    return point + normal * select(dot(normal, direction) >= typename Lanes<T>::Scalar(0), offset, T(-offset));
}

/// Fixed-epsilon strategy.
// T is a scalar or a packet; the constants are those of its scalar type.
template <class T>
WHITTED_LANE_INLINE Vec3<T> offset_ray_origin(const Vec3<T>& point, const Vec3<T>& normal, const Vec3<T>& direction) {
    using Traits = ScalarTraits<typename Lanes<T>::Scalar>;
    const T magnitude = max_component(abs(point));
    return push_along_normal(point, normal, direction, Traits::absolute_ray_offset + Traits::relative_ray_offset * magnitude);
}

/// Error-bound strategy.
template <class T>
WHITTED_LANE_INLINE Vec3<T> offset_ray_origin(const SurfacePosition<T>& hit, const Vec3<T>& normal, const Vec3<T>& direction) {
    using S = typename Lanes<T>::Scalar;
    const T offset = S(2) * std::numbers::sqrt3_v<S> * hit.error + gamma<S>(3) * max_abs(hit.point);
    return push_along_normal(hit.point, normal, direction, offset);
}

}  // namespace whitted
