#pragma once
// Uniform Phong material: the same properties everywhere. `Transmissive` says at compile time
// whether the material may let light through; only scenes containing a transmissive material
// type compile the refraction path and tinted shadows.

#include <string>

#include "material.hpp"

namespace whitted {

template <class T, bool Transmissive = false>
class SimpleMaterial {
public:
    using Scalar = T;
    static constexpr bool may_transmit = Transmissive;
    static std::string type_name() { return Transmissive ? "GlassMaterial" : "SimpleMaterial"; }

    explicit SimpleMaterial(const LightingProperties<T>& properties) : properties_(properties) {
        validate(properties_, Transmissive ? "whitted::GlassMaterial" : "whitted::SimpleMaterial", Transmissive);
    }

    LightingProperties<T> properties(const SurfacePoint<T>&, const MaterialOptions&) const { return properties_; }
    /// The same for a packet of points (V): the properties in every lane.
    template <class V>
    LightingProperties<V> properties(const SurfacePoint<V>&, const MaterialOptions&) const {
        return splat<V>(properties_);
    }

private:
    LightingProperties<T> properties_;
};

/// Uniform Phong material that may be transparent and refractive.
template <class T>
using GlassMaterial = SimpleMaterial<T, true>;

}  // namespace whitted
