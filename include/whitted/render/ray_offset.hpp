#pragma once
// Where a secondary ray starts. A hit point carries rounding error, so a ray spawned exactly
// there can find the surface it leaves at t ≈ 0 ("shadow acne"). The origin is pushed along the
// normal, to the side the new ray leaves by, by an offset proportional to the point's magnitude
// (its rounding error grows with it) plus a floor for points near the origin.

#include <cmath>

#include "../math/vec3.hpp"

namespace whitted {

template <class T>
Vec3<T> offset_ray_origin(const Vec3<T>& point, const Vec3<T>& normal, const Vec3<T>& direction) {
    using Traits = ScalarTraits<T>;
    const T magnitude = max_component(abs(point));
    const T offset = Traits::absolute_ray_offset + Traits::relative_ray_offset * magnitude;
    return point + normal * select(dot(normal, direction) >= T(0), offset, -offset);
}

}  // namespace whitted
