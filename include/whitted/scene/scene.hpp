#pragma once
// A scene whose object types are known at compile time.
//
// Objects of each type sit in one contiguous array; queries loop over the arrays with a fold
// expression, so each intersection call is a direct (inlinable) call: no virtual dispatch and
// no variant visit per object. A hit records which array and which element it came from, and
// `visit` resolves that back to the typed object once per hit.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "../material/rgb.hpp"
#include "../math/ray.hpp"
#include "hit_collector.hpp"
#include "light.hpp"
#include "object.hpp"

namespace whitted {

template <class T, class... Objects>
class Scene {
    static_assert(sizeof...(Objects) > 0, "a scene needs at least one object type");
    static_assert((std::is_same_v<T, typename Objects::Scalar> && ...),
                  "every object of a scene must use the scene's scalar type");

public:
    using Scalar = T;
    static constexpr std::size_t type_count = sizeof...(Objects);
    /// Whether any object type's material can let light through: only then does the integrator
    /// compile the refraction path and tinted shadows for this scene.
    static constexpr bool may_transmit = (material_may_transmit<typename Objects::MaterialType>() || ...);
    template <std::size_t I>
    using ObjectType = std::tuple_element_t<I, std::tuple<Objects...>>;

    Rgb<T> background{T(0)};
    Rgb<T> ambient_light{T(1)};

    /// Whether O is one of the scene's object types (Objects...).
    template <class O>
    static constexpr bool holds = (std::is_same_v<O, Objects> || ...);

    template <class O>
    void add(O object) {
        static_assert(holds<O>, "Scene::add: the object's type (O, in the note below) is not one of this Scene's object "
                                "types (Objects...): list it in the Scene's template arguments");
        if constexpr (holds<O>) {  // one error, not two
            if (material_reads_texture_coordinates(object.material) && !has_texture_coordinates(object.shape))
                throw std::invalid_argument("whitted::Scene: object '" + object.name + "': its material reads texture coordinates, and its shape (" +
                                            O::ShapeType::type_name() + ") has no texture map");
            std::get<std::vector<O>>(objects_).push_back(std::move(object));
        }
    }
    template <class O>
    void reserve(std::size_t count) {
        static_assert(holds<O>, "Scene::reserve: O is not one of this Scene's object types (Objects...)");
        if constexpr (holds<O>) std::get<std::vector<O>>(objects_).reserve(count);
    }
    void add(const PointLight<T>& light) {
        if (!is_finite(light.position) || !is_finite(light.color))
            throw std::invalid_argument("whitted::Scene: light with non-finite position or colour");
        if (!(light.color.r >= T(0) && light.color.g >= T(0) && light.color.b >= T(0)))
            throw std::invalid_argument("whitted::Scene: light with a negative colour");
        lights_.push_back(light);
    }

    template <class O>
    const std::vector<O>& objects() const { return std::get<std::vector<O>>(objects_); }
    template <std::size_t I>
    const std::vector<ObjectType<I>>& objects() const { return std::get<I>(objects_); }
    /// Object i of type O, to change it in place between frames (an animation moves a shape
    /// this way without allocating). Throws std::out_of_range for a bad index.
    template <class O>
    O& object(std::size_t i) { return std::get<std::vector<O>>(objects_).at(i); }
    const std::vector<PointLight<T>>& lights() const { return lights_; }
    std::size_t object_count() const { return (std::get<std::vector<Objects>>(objects_).size() + ...); }
    /// Whether an object type is a triangle mesh (is_triangle_mesh).
    static constexpr bool has_mesh_type = (is_triangle_mesh<typename Objects::ShapeType> || ...);
    /// The triangle meshes among the objects: only a BVH such as Embree's traverses one well.
    std::size_t mesh_count() const {
        return ((is_triangle_mesh<typename Objects::ShapeType> ? std::get<std::vector<Objects>>(objects_).size() : 0) + ...);
    }

    // Every query goes through a HitCollector (hit_collector.hpp): the caller's ray checked and
    // rescaled by QueryRay, and the rules for nearest, any and transmitted light, shared with
    // the packet loop and EmbreeScene. The queries here only offer it every object in turn.

    /// Nearest hit with 0 < t <= tmax.
    SceneHit<T> intersect(const Ray<T>& ray, T tmax = infinity<T>()) const {
        const QueryRay<T> query(ray);
        HitCollector<T> hits(QueryMode::nearest, query, tmax);
        collect<QueryMode::nearest>(hits);
        const LaneHits<T> nearest = hits.nearest();
        return nearest.t < infinity<T>() ? nearest.template scene_hit<T>(0) : SceneHit<T>{};
    }

    /// Whether anything lies on the ray with 0 < t <= tmax (shadow rays).
    bool occluded(const Ray<T>& ray, T tmax) const {
        const QueryRay<T> query(ray);
        HitCollector<T> hits(QueryMode::any, query, tmax);
        collect<QueryMode::any>(hits);
        return hits.blocked();
    }

    /// Light let through along the ray for 0 < t <= tmax (HitCollector's transmit rule).
    Rgb<T> transmittance(const Ray<T>& ray, T tmax, const MaterialOptions& options) const {
        const QueryRay<T> query(ray);
        HitCollector<T> hits(QueryMode::transmit, query, tmax, &options);
        collect<QueryMode::transmit>(hits);
        return hits.transmitted();
    }

    /// Offers every object, in the scene's order, to the collector of one ray or of a packet of
    /// rays (V), of mode M (its rules inlined into the loop), until its answer is settled.
    template <QueryMode M, class V>
    WHITTED_LANE_INLINE void collect(HitCollector<V>& hits) const {
        if (hits.settled()) return;  // no valid ray
        const Ray<V> ray = hits.ray();
        collect_from<M, 0>(hits, ray);
    }

    /// A number that names one object of the scene (its type and its index).
    static constexpr std::uint64_t object_id(const SceneHit<T>& hit) {
        return (std::uint64_t(hit.type_index) << 32) | hit.object_index;
    }

    /// Calls f(object) with the typed object a hit refers to, and returns what f returns.
    template <class F>
    decltype(auto) visit(const SceneHit<T>& hit, F&& f) const {
        return visit_impl<0>(hit, f);
    }

    /// Calls f.template operator()<I>() for each object type I, in order (the fold every query
    /// above loops with; the packet tracer loops the same way).
    template <class F>
    static constexpr void for_each_type(F&& f) {
        [&]<std::size_t... I>(std::index_sequence<I...>) {
            (f.template operator()<I>(), ...);
        }(std::index_sequence_for<Objects...>{});
    }

private:
    /// The objects of type I and after offered in turn (a recursion, not a fold over lambdas,
    /// so that the whole loop inlines into its query).
    template <QueryMode M, std::size_t I, class V>
    WHITTED_LANE_INLINE void collect_from(HitCollector<V>& hits, const Ray<V>& ray) const {
        if constexpr (I < type_count) {
            const auto& list = std::get<I>(objects_);
            for (std::size_t k = 0; k < list.size(); ++k) {
                if constexpr (M != QueryMode::nearest) {
                    if (hits.settled()) return;
                }
                const LaneHit<V> h = intersect_on_lanes(list[k].shape, ray, hits.template limit_as<M>(), hits.open());
                hits.template offer_as<M, CandidateOrder::scene>(std::uint32_t(I), std::uint32_t(k), list[k], h);
            }
            collect_from<M, I + 1>(hits, ray);
        }
    }

    template <std::size_t I, class F>
    decltype(auto) visit_impl(const SceneHit<T>& hit, F& f) const {
        if constexpr (I + 1 == type_count) {
            return f(std::get<I>(objects_)[hit.object_index]);
        } else {
            if (hit.type_index == I) return f(std::get<I>(objects_)[hit.object_index]);
            return visit_impl<I + 1>(hit, f);
        }
    }

    std::tuple<std::vector<Objects>...> objects_;
    std::vector<PointLight<T>> lights_;
};

}  // namespace whitted
