#pragma once
// Any material behind one type: what lets a scene file name a material the library does not
// know, a user's own. The material is held once, immutable and shared, and asked through its
// scalar interface (the Material concept); packets are answered lane by lane.

#include <memory>
#include <string>
#include <type_traits>
#include <utility>

#include "material.hpp"

namespace whitted {

template <class T>
class ErasedMaterial {
public:
    using Scalar = T;
    static std::string type_name() { return "erased material"; }

    template <Material M>
        requires(!std::is_same_v<std::remove_cvref_t<M>, ErasedMaterial>)
    explicit ErasedMaterial(M material) : held_(std::make_shared<const Model<M>>(std::move(material))) {
        static_assert(std::is_same_v<typename M::Scalar, T>, "an erased material holds a material of its own scalar type");
    }

    /// The held material's own name (type_name is the erased type's).
    std::string name() const { return held_->name(); }
    /// Whether the held material may let light through (its material_may_transmit).
    bool may_transmit() const { return held_->may_transmit(); }
    /// Whether the held material reads texture coordinates (material_reads_texture_coordinates).
    bool reads_texture_coordinates() const { return held_->reads_texture_coordinates(); }

    LightingProperties<T> properties(const SurfacePoint<T>& p, const MaterialOptions& o) const { return held_->properties(p, o); }
    /// The lanes in `active` of a packet of points (V), one at a time.
    template <class V>
        requires is_packet_v<V>
    LightingProperties<V> properties(const SurfacePoint<V>& p, const MaterialOptions& o, const MaskOf<V>& active) const {
        return properties_lane_by_lane(*this, p, o, active);
    }

private:
    struct Concept {
        virtual ~Concept() = default;
        virtual std::string name() const = 0;
        virtual bool may_transmit() const = 0;
        virtual bool reads_texture_coordinates() const = 0;
        virtual LightingProperties<T> properties(const SurfacePoint<T>& p, const MaterialOptions& o) const = 0;
    };
    template <class M>
    struct Model final : Concept {
        explicit Model(M m) : material(std::move(m)) {}
        std::string name() const override { return M::type_name(); }
        bool may_transmit() const override { return material_may_transmit<M>(); }
        bool reads_texture_coordinates() const override { return material_reads_texture_coordinates(material); }
        LightingProperties<T> properties(const SurfacePoint<T>& p, const MaterialOptions& o) const override {
            return material.properties(p, o);
        }
        M material;
    };

    std::shared_ptr<const Concept> held_;
};

}  // namespace whitted
