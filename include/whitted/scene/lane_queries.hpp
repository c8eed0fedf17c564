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

#include "hit_collector.hpp"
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
        const QueryRay<V> query(ray, active);
        HitCollector<V> hits(QueryMode::nearest, query, V(infinity<T>()));
        scene.template collect<QueryMode::nearest>(hits);
        return hits.nearest();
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
        const QueryRay<V> query(ray, active);
        HitCollector<V> hits(QueryMode::any, query, V(T(1)));
        scene.template collect<QueryMode::any>(hits);
        return hits.blocked();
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
        const QueryRay<V> query(ray, active);
        HitCollector<V> hits(QueryMode::transmit, query, V(T(1)), &options);
        scene.template collect<QueryMode::transmit>(hits);
        return select(active, hits.transmitted(), Rgb<V>(V(T(0))));
    }
}

}  // namespace whitted
