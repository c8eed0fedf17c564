#pragma once
// A surface (a shape, or a triangle mesh) with a material and a name (the name is what the
// viewer reports for a clicked ray).

#include <string>

#include "../material/material.hpp"
#include "../shape/shape.hpp"

namespace whitted {

template <Surface S, Material M>
struct Object {
    static_assert(std::is_same_v<typename S::Scalar, typename M::Scalar>,
                  "an object's shape and material must share a scalar type");
    using Scalar = typename S::Scalar;
    using ShapeType = S;
    using MaterialType = M;

    S shape;
    M material;
    std::string name;
};

}  // namespace whitted
