#pragma once
// What the integrator asks a scene, for a lane type V: one ray (V = float or double) or a
// packet of rays (V = Packet<T>, one ray per lane, `active` saying which lanes carry one).
//
// At width 1 the answers are the scene's own queries (Scene and EmbreeScene: QueryRay's validity
// rule and rescaling, the tie rule, Embree's traversal). Packets loop over a brute-force scene's
// typed object arrays, every shape answering for all lanes at once where it has packet code
// (simd/packet_shapes.hpp), with the same tie rule; a scene with packet queries of its own
// (EmbreeScene) answers them. This is the one place the integrator's lane type meets a scene.

#include <concepts>
#include <cstdint>

#include "../material/lighting_properties.hpp"
#include "../material/material.hpp"
#include "../simd/packet_shapes.hpp"
#include "scene.hpp"

namespace whitted {

/// What a scene must offer to be traced in packets: typed object arrays to loop over.
template <class SceneT>
concept PacketTraceable = requires(const SceneT& s) {
    SceneT::for_each_type([]<std::size_t>() {});
    s.template objects<0>();
    s.lights();
    s.background;
    s.ambient_light;
};

/// Scenes that answer packets of rays themselves (EmbreeScene: Embree's packet traversal).
template <class SceneT, class V>
concept AnswersPackets = requires(const SceneT& s, const Ray<V>& r, const MaskOf<V>& m, const MaterialOptions& o) {
    s.template intersect_lanes<V>(r, m);
    s.template occluded_lanes<V>(r, m);
    s.template transmittance_lanes<V>(r, m, o);
};

/// Scenes the integrator can trace in packets.
template <class SceneT>
concept PacketScene = PacketTraceable<SceneT> || AnswersPackets<SceneT, Packet<typename SceneT::Scalar>>;

/// Which object of a scene each lane hit: as exact reals in packets (so that they share the ray
/// lanes' masks), as integers in a single ray.
template <class V>
using ObjectIndexLanes = std::conditional_t<is_packet_v<V>, V, std::uint32_t>;

/// Nearest hits of the active lanes: `t` is +∞ where a lane hit nothing (or is inactive).
template <class V>
struct LaneHits {
    V t;
    ObjectIndexLanes<V> type, index;
    V surface;  ///< the SurfaceId, as an exact real

    /// Lane i's hit as the scene names it (for visit and object_id).
    template <class T>
    SceneHit<T> scene_hit(int i) const {
        return {T(lane_value(t, i)), std::uint32_t(lane_value(type, i)), std::uint32_t(lane_value(index, i)),
                SurfaceId(T(lane_value(surface, i)))};
    }
};

/// The nearest hit of each active lane's ray (t = +∞ where it meets nothing, and on inactive
/// lanes). Inlined into the walk, as occluded_lanes is: out of line the fixed scenes' frames
/// are up to 3 % slower (docs/performance.md).
template <class SceneT, class V>
WHITTED_LANE_INLINE LaneHits<V> nearest_hits(const SceneT& scene, const Ray<V>& ray, const MaskOf<V>& active) {
    using T = typename SceneT::Scalar;
    if constexpr (!is_packet_v<V>) {
        if (!active) return {infinity<T>(), 0, 0, T(0)};
        const SceneHit<T> h = scene.intersect(ray);
        return {h.t, h.type_index, h.object_index, T(h.surface)};
    } else if constexpr (AnswersPackets<SceneT, V>) {
        return scene.template intersect_lanes<V>(ray, active);
    } else {
        const V inf(infinity<T>());
        LaneHits<V> best{select(active, inf, V(-infinity<T>())), V(T(0)), V(T(0)), V(T(0))};
        SceneT::for_each_type([&]<std::size_t I>() {
            const auto& list = scene.template objects<I>();
            for (std::size_t k = 0; k < list.size(); ++k) {
                const PacketHit<V> h = intersect_packet(list[k].shape, ray, best.t, active);
                const MaskOf<V> closer = h.t < inf && h.t <= best.t;  // ties: the later object
                if (none(closer)) continue;
                best.t = select(closer, h.t, best.t);
                best.type = select(closer, V(T(I)), best.type);
                best.index = select(closer, V(T(k)), best.index);
                best.surface = select(closer, h.surface, best.surface);
            }
        });
        best.t = select(active, best.t, inf);
        return best;
    }
}

/// Lanes whose ray meets something with 0 < t <= 1 (shadow rays end at the light).
template <class SceneT, class V>
WHITTED_LANE_INLINE MaskOf<V> occluded_lanes(const SceneT& scene, const Ray<V>& ray, const MaskOf<V>& active) {
    using T = typename SceneT::Scalar;
    if constexpr (!is_packet_v<V>) {
        return active && scene.occluded(ray, T(1));
    } else if constexpr (AnswersPackets<SceneT, V>) {
        return scene.template occluded_lanes<V>(ray, active);
    } else {
        MaskOf<V> blocked(false);
        const V tmax = select(active, V(T(1)), V(-infinity<T>()));
        SceneT::for_each_type([&]<std::size_t I>() {
            for (const auto& object : scene.template objects<I>()) {
                if (all(blocked || !active)) return;
                blocked = blocked || intersect_packet(object.shape, ray, tmax, active && !blocked).t < infinity<T>();
            }
        });
        return blocked && active;
    }
}

/// A material's properties at the active lanes' points: its packet version where it has one,
/// otherwise lane by lane through its scalar interface.
template <class M, class V>
LightingProperties<V> properties_at(const M& material, const SurfacePoint<V>& p, const MaterialOptions& options,
                                    const MaskOf<V>& active) {
    using T = ScalarOf<V>;
    if constexpr (!is_packet_v<V>) {
        return material.properties(p, options);
    } else if constexpr (requires {
                             { material.template properties<V>(p, options) } -> std::same_as<LightingProperties<V>>;
                         }) {
        return material.template properties<V>(p, options);
    } else {
        LightingProperties<V> props;
        const auto lanes = lane_flags(active);
        for (int i = 0; i < Lanes<V>::size; ++i) {
            if (!lanes[std::size_t(i)]) continue;
            set_lane(props, i, material.properties(SurfacePoint<T>{lane(p.world, i), lane(p.local, i), lane(p.normal, i), lane(p.footprint, i)}, options));
        }
        return props;
    }
}

/// Where the active lanes' rays meet `shape` at `t` on `surface`: the hit points (reprojected
/// when `refine_point`, for the error-bound offsets), outward normals and points in the shape's
/// own frame.
template <class S, class V>
PacketSurface<V> surface_at(const S& shape, const Ray<V>& ray, const V& t, const V& surface, bool refine_point,
                            const MaskOf<V>& active) {
    using T = ScalarOf<V>;
    if constexpr (!is_packet_v<V>) {
        const SurfaceId id = SurfaceId(surface);
        const Vec3<T> raw = ray.at(t);
        PacketSurface<V> s;
        s.at = refine_point ? shape.refine(raw, id) : SurfacePosition<T>{raw, T(0)};
        s.outward = shape.normal(s.at.point, id);
        s.local = shape.local_point(s.at.point);
        return s;
    } else {
        return surface_packet(shape, ray, PacketHit<V>{t, surface}, refine_point, active);
    }
}

/// Light let through each active lane's shadow ray for 0 < t <= 1: the product of the
/// transparencies of the objects on it, each counted once, evaluated where the ray first meets
/// it; zero where an opaque object is in the way (Scene::transmittance, over lanes).
template <class SceneT, class V>
Rgb<V> transmittance_lanes(const SceneT& scene, const Ray<V>& ray, const MaskOf<V>& active,
                           const MaterialOptions& options) {
    using T = typename SceneT::Scalar;
    if constexpr (!is_packet_v<V>) {
        return active ? scene.transmittance(ray, T(1), options) : Rgb<T>{T(0)};
    } else if constexpr (AnswersPackets<SceneT, V>) {
        return scene.template transmittance_lanes<V>(ray, active, options);
    } else {
        Rgb<V> through(V(T(1)));
        MaskOf<V> opaque = !active;
        const V tmax = select(active, V(T(1)), V(-infinity<T>()));
        SceneT::for_each_type([&]<std::size_t I>() {
            using O = typename SceneT::template ObjectType<I>;
            for (const O& object : scene.template objects<I>()) {
                if (all(opaque)) return;
                const PacketHit<V> h = intersect_packet(object.shape, ray, tmax, !opaque);
                const MaskOf<V> met = !opaque && h.t < infinity<T>();
                if (none(met)) continue;
                if constexpr (material_may_transmit<typename O::MaterialType>()) {
                    const PacketSurface<V> s = surface_packet(object.shape, ray, h, false, met);
                    const LightingProperties<V> props =
                        properties_at(object.material, SurfacePoint<V>{s.at.point, s.local, s.outward}, options, met);
                    through = select(met, through * props.transparency, through);
                    opaque = opaque || (met && !(max_channel(through) > T(0)));
                } else {
                    opaque = opaque || met;
                }
            }
        });
        return select(opaque, Rgb<V>(V(T(0))), through);
    }
}

}  // namespace whitted
