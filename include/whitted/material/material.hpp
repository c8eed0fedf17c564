#pragma once
// The Material concept and what a material is asked about.

#include <concepts>
#include <string>

#include "../math/vec3.hpp"
#include "../math/vec3_lanes.hpp"
#include "../shape/texture_coordinates.hpp"
#include "lighting_properties.hpp"

namespace whitted {

/// A surface point as a material sees it.
template <class T>
struct SurfacePoint {
    Vec3<T> world;   ///< position in the world
    Vec3<T> local;   ///< position in the object's own frame: patterns follow the object
    Vec3<T> normal;  ///< unit outward normal in the world
    /// Width of the surface a sample stands for (its ray footprint), in the object's frame: the
    /// material averages what varies faster (render/ray_cone.hpp). 0: a point.
    T footprint{};
    /// Where the point lies on the surface's map; set only for a material that reads it
    /// (material_reads_texture_coordinates), (0, 0) otherwise.
    TextureCoordinates<T> texture{};
};

/// Quality knobs that materials honour.
struct MaterialOptions {
    int noise_octaves = 4;  ///< fractal noise octaves (fewer is faster and smoother)
    /// Average procedural patterns over each sample's footprint (octaves faded out at the
    /// footprint's limit, bands and rings filtered) instead of point-sampling them.
    bool texture_filter = true;
};

/// Whether a material type can ever return a non-zero transparency (false unless it says so).
template <class M>
constexpr bool material_may_transmit() {
    if constexpr (requires { M::may_transmit; }) return M::may_transmit;
    else return false;
}

/// Whether a material reads SurfacePoint::texture (only then is it computed for its hits). A
/// material type that does says `static constexpr bool reads_texture_coordinates = true`; one
/// that holds materials of several types (erased, described) answers for the one it holds.
template <class M>
bool material_reads_texture_coordinates(const M& material) {
    if constexpr (requires { { material.reads_texture_coordinates() } -> std::convertible_to<bool>; })
        return material.reads_texture_coordinates();
    else if constexpr (requires { { M::reads_texture_coordinates } -> std::convertible_to<bool>; })
        return M::reads_texture_coordinates;
    else
        return false;
}

template <class M>
concept Material = requires(const M& m, const SurfacePoint<typename M::Scalar>& p, const MaterialOptions& o) {
    typename M::Scalar;
    { M::type_name() } -> std::convertible_to<std::string>;
    { m.properties(p, o) } -> std::same_as<LightingProperties<typename M::Scalar>>;
};

/// A material's properties at the lanes in `active` of a packet of points (V), asked lane by
/// lane through its scalar interface (a material without packet code); other lanes keep the
/// defaults.
template <class M, class V>
LightingProperties<V> properties_lane_by_lane(const M& material, const SurfacePoint<V>& p, const MaterialOptions& options,
                                              const MaskOf<V>& active) {
    using T = ScalarOf<V>;
    LightingProperties<V> props;
    for_each_lane(active, [&](int i) {
        const TextureCoordinates<T> texture{T(lane_value(p.texture.u, i)),     T(lane_value(p.texture.v, i)),
                                            T(lane_value(p.texture.du_dx, i)), T(lane_value(p.texture.dv_dx, i)),
                                            T(lane_value(p.texture.du_dy, i)), T(lane_value(p.texture.dv_dy, i))};
        set_lane(props, i,
                 material.properties(SurfacePoint<T>{lane(p.world, i), lane(p.local, i), lane(p.normal, i), T(lane_value(p.footprint, i)), texture},
                                     options));
    });
    return props;
}

}  // namespace whitted
