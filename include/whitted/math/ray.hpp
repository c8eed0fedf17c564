#pragma once
// A ray o + t·d. The direction need not be unit length: shapes solve for t in the ray's own
// parametrisation, so a transformed ray keeps its t values.

#include "vec3.hpp"

namespace whitted {

template <class T>
struct Ray {
    Vec3<T> origin;
    Vec3<T> direction;

    constexpr Vec3<T> at(T t) const { return origin + direction * t; }
};

/// A ray that a query can answer: finite origin and direction, and a direction long enough that
/// its squared length does not underflow. Queries on any other ray answer "no hit".
template <class T>
bool is_valid(const Ray<T>& ray) {
    return is_finite(ray.origin) && is_finite(ray.direction) &&
           length_squared(ray.direction) >
               ScalarTraits<T>::min_direction_length * ScalarTraits<T>::min_direction_length;
}

}  // namespace whitted
