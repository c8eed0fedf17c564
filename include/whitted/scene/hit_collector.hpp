#pragma once
// The hit rules, written once for one ray (V = T) or a packet of rays (V = Packet<T>, one ray
// per lane). A scene query is a loop that finds candidates — an object whose shape the ray meets
// — and offers each to a HitCollector, which alone decides what the query answers:
//
// - nearest: the closest hit with 0 < t <= tmax; of hits at the same distance the object last in
//   the scene's order (type, then index; within one object, the higher surface), whatever order
//   they are offered in. (Last, not first: where two touching media share a face, the one the
//   ray enters is usually the one added after the one it leaves.)
// - any: whether anything lies on the ray (shadow rays); the first candidate settles it.
// - transmit: the light let through, the product of the transparencies of the objects on the
//   ray, each evaluated where the ray first meets it (shadows are not refracted) and each
//   counted once however often the line crosses it; zero once an opaque object is in the way.
//
// Scene's loop over its arrays, the brute-force packet loop and EmbreeScene's callbacks are the
// feeders; the query ray (QueryRay: validity, rescaling) is the collector's too, so every path
// checks and rescales alike.

#include <cstdint>
#include <type_traits>

#include "../material/lighting_properties.hpp"
#include "../material/material.hpp"
#include "../math/query_ray.hpp"
#include "../simd/packet_shapes.hpp"

namespace whitted {

/// One object's hit as a scene names it: which object type (its position in the scene's type
/// list), which object of that type, where and on which of its surfaces.
template <class T>
struct SceneHit {
    T t = infinity<T>();
    std::uint32_t type_index = 0;
    std::uint32_t object_index = 0;
    SurfaceId surface = no_surface;

    constexpr bool hit() const { return t < infinity<T>(); }
};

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

/// A material's properties at the active lanes' points: its packet version where it has one,
/// otherwise lane by lane through its scalar interface.
template <class M, class V>
LightingProperties<V> properties_at(const M& material, const SurfacePoint<V>& p, const MaterialOptions& options,
                                    const MaskOf<V>& active) {
    if constexpr (!is_packet_v<V>) {
        return material.properties(p, options);
    } else if constexpr (requires {
                             { material.template properties<V>(p, options, active) } -> std::same_as<LightingProperties<V>>;
                         }) {
        return material.template properties<V>(p, options, active);  // a material that may fall back lane by lane
    } else if constexpr (requires {
                             { material.template properties<V>(p, options) } -> std::same_as<LightingProperties<V>>;
                         }) {
        return material.template properties<V>(p, options);
    } else {
        return properties_lane_by_lane(material, p, options, active);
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

enum class QueryMode : std::uint8_t { nearest, any, transmit };

/// The order candidates come in: the scene's own (type, then index, rising: a brute-force loop),
/// in which a tie goes to the newcomer without comparing objects, or any order (Embree's).
enum class CandidateOrder : std::uint8_t { scene, any };

template <class V>
class HitCollector {
    using T = ScalarOf<V>;
    using Mask = MaskOf<V>;
    using Index = ObjectIndexLanes<V>;

public:
    /// A query of `mode` along `ray` for 0 < t <= caller_tmax (the caller's parameter);
    /// transmit needs the material options.
    HitCollector(QueryMode mode, const QueryRay<V>& ray, const V& caller_tmax, const MaterialOptions* options = nullptr)
        : ray_(&ray), mode_(mode), options_(options), caller_tmax_(caller_tmax),
          open_(ray.valid()) {
        tmax_ = select(open_, ray.to_query(caller_tmax), V(-infinity<T>()));
        best_t_ = tmax_;
    }

    QueryMode mode() const { return mode_; }
    /// The ray the candidates are tested on (the query ray: its direction in range).
    const Ray<V>& ray() const { return ray_->ray(); }
    /// Lanes whose answer may still change (valid, not stopped).
    const Mask& open() const { return open_; }
    /// Whether no lane's answer can change any more: the loop may stop.
    bool settled() const { return none(open_); }

    /// The farthest t (the query ray's parameter) a candidate may lie at and still change the
    /// answer: the nearest hit so far, or tmax (−∞ where the ray is not valid). Lanes stopped by
    /// any or transmit keep tmax: what they are offered no longer counts.
    V limit() const { return mode_ == QueryMode::nearest ? limit_as<QueryMode::nearest>() : limit_as<QueryMode::any>(); }
    template <QueryMode M>
    WHITTED_LANE_INLINE V limit_as() const {
        if constexpr (M == QueryMode::nearest) return best_t_;
        else return tmax_;
    }

    /// Offers object `index` of type `type` (`object`, the scene's) whose shape the ray meets at
    /// h (t = +∞ where it does not) within limit(). Returns the lanes whose answer it changed:
    /// nearest, a new best; any and transmit, stopped.
    template <CandidateOrder order = CandidateOrder::any, class Object>
    Mask offer(std::uint32_t type, std::uint32_t index, const Object& object, const LaneHit<V>& h) {
        switch (mode_) {
        case QueryMode::nearest: return offer_as<QueryMode::nearest, order>(type, index, object, h);
        case QueryMode::any: return offer_as<QueryMode::any, order>(type, index, object, h);
        case QueryMode::transmit: return offer_as<QueryMode::transmit, order>(type, index, object, h);
        }
        return Mask(false);
    }

    /// offer for a query known to be of mode M.
    template <QueryMode M, CandidateOrder order = CandidateOrder::any, class Object>
    WHITTED_LANE_INLINE Mask offer_as(std::uint32_t type, std::uint32_t index, const Object& object, const LaneHit<V>& h) {
        if constexpr (M == QueryMode::nearest) {
            // Lanes that are not valid have best_t_ = −∞, which no hit is closer than.
            Mask closer;
            if constexpr (order == CandidateOrder::scene) {
                closer = h.t < infinity<T>() && h.t <= best_t_;
            } else {
                const V type_lanes = V(T(type)), index_lanes = V(T(index));
                const V best_type = index_as_real(best_type_), best_index = index_as_real(best_index_);
                // Within one object, the higher surface (a mesh's later triangle, as the mesh's
                // own loop keeps it).
                const Mask same_object = best_type == type_lanes && best_index == index_lanes;
                const Mask later = !found_ || best_type < type_lanes || (best_type == type_lanes && best_index < index_lanes) ||
                                   (same_object && best_surface_ < h.surface);
                closer = h.t < infinity<T>() && (h.t < best_t_ || (h.t == best_t_ && later));
            }
            if (ray_->rescaled()) closer = closer && in_caller_range(h.t);
            if (none(closer)) return closer;
            best_t_ = select(closer, h.t, best_t_);
            best_surface_ = select(closer, h.surface, best_surface_);
            if constexpr (is_packet_v<V>) {
                best_type_ = select(closer, V(T(type)), best_type_);
                best_index_ = select(closer, V(T(index)), best_index_);
            } else {
                best_type_ = type;
                best_index_ = index;
            }
            found_ = found_ || closer;
            return closer;
        } else {
            Mask met = open_ && h.t < infinity<T>();
            if (ray_->rescaled()) met = met && in_caller_range(h.t);
            Mask stops = met;
            if constexpr (M == QueryMode::transmit && material_may_transmit<typename Object::MaterialType>()) {
                if (none(met)) return met;
                const PacketSurface<V> s = surface_at(object.shape, ray(), h.t, h.surface, false, met);
                const LightingProperties<V> props =
                    properties_at(object.material, SurfacePoint<V>{s.at.point, s.local, s.outward}, *options_, met);
                through_ = select(met, through_ * props.transparency, through_);
                stops = met && !(max_channel(through_) > T(0));
            }
            stopped_ = stopped_ || stops;
            open_ = open_ && !stops;
            return stops;
        }
    }

    // --- answers, in the caller's parameter ----------------------------------------------

    /// nearest: each lane's hit (t = +∞ where none, or the lane was not valid).
    LaneHits<V> nearest() const {
        const V t = select(found_, ray_->to_caller(best_t_, caller_tmax_), V(infinity<T>()));
        return {t, best_type_, best_index_, best_surface_};
    }
    /// any: the lanes something blocks.
    const Mask& blocked() const { return stopped_; }
    /// transmit: the light let through on each valid lane (one on lanes with an invalid ray).
    Rgb<V> transmitted() const { return select(stopped_, Rgb<V>(V(T(0))), through_); }

private:
    static V index_as_real(const Index& i) {
        if constexpr (is_packet_v<V>) return i;
        else return T(i);
    }
    /// Whether a query distance survives the scaling back into the caller's (0, tmax].
    Mask in_caller_range(const V& t) const { return ray_->to_caller(t, caller_tmax_) < infinity<T>(); }

    const QueryRay<V>* ray_;
    QueryMode mode_;
    const MaterialOptions* options_;
    V caller_tmax_, tmax_;
    Mask open_;
    Mask found_ = Mask(false), stopped_ = Mask(false);
    V best_t_;
    Index best_type_{}, best_index_{};
    V best_surface_ = V(T(0));
    Rgb<V> through_ = Rgb<V>(V(T(1)));
};

}  // namespace whitted
