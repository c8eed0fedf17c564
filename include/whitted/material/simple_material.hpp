#pragma once
// Uniform Phong material: the same properties everywhere.

#include "material.hpp"

namespace whitted {

template <class T>
class SimpleMaterial {
public:
    using Scalar = T;

    explicit SimpleMaterial(const LightingProperties<T>& properties) : properties_(properties) {
        validate(properties_, "whitted::SimpleMaterial");
    }

    LightingProperties<T> properties(const SurfacePoint<T>&, const MaterialOptions&) const { return properties_; }

private:
    LightingProperties<T> properties_;
};

}  // namespace whitted
