#pragma once
// Point light: radiant intensity per channel, no fall-off (the lab's model).

#include "../material/rgb.hpp"
#include "../math/vec3.hpp"

namespace whitted {

template <class T>
struct PointLight {
    Vec3<T> position;
    Rgb<T> color{T(1)};
};

}  // namespace whitted
