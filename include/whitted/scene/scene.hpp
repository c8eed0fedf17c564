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
#include "light.hpp"
#include "object.hpp"

namespace whitted {

template <class T>
struct SceneHit {
    T t = infinity<T>();
    std::uint32_t type_index = 0;    ///< which object type (position in the scene's type list)
    std::uint32_t object_index = 0;  ///< which object of that type
    SurfaceId surface = no_surface;

    constexpr bool hit() const { return t < infinity<T>(); }
};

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

    template <class O>
    void add(O object) {
        std::get<std::vector<O>>(objects_).push_back(std::move(object));
    }
    template <class O>
    void reserve(std::size_t count) {
        std::get<std::vector<O>>(objects_).reserve(count);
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

    // Every query takes the caller's ray through QueryRay: one validity rule (finite, non-zero
    // direction) and one rescaling of extreme directions, shared with EmbreeScene.

    /// Nearest hit with 0 < t <= tmax.
    SceneHit<T> intersect(const Ray<T>& caller_ray, T tmax = infinity<T>()) const {
        const QueryRay<T> query(caller_ray);
        if (!query.valid()) return {};
        SceneHit<T> best = intersect_query(query.ray(), query.to_query(tmax));
        best.t = query.to_caller(best.t, tmax);
        return best.hit() ? best : SceneHit<T>{};
    }

    /// Whether anything lies on the ray with 0 < t <= tmax (shadow rays).
    bool occluded(const Ray<T>& caller_ray, T tmax) const {
        const QueryRay<T> query(caller_ray);
        if (!query.valid()) return false;
        const Ray<T>& ray = query.ray();
        const T limit = query.to_query(tmax);
        bool blocked = false;
        for_each_type([&]<std::size_t I>() {
            if (blocked) return;
            for (const auto& object : std::get<I>(objects_)) {
                const ShapeHit<T> h = object.shape.intersect(ray, limit);
                if (h.hit() && query.to_caller(h.t, tmax) < infinity<T>()) {
                    blocked = true;
                    return;
                }
            }
        });
        return blocked;
    }

    /// The nearest hit on a ray already in query form (valid, direction in range), in its own
    /// parameter. Of hits at the same distance the object last in the scene's order wins (type,
    /// then index), whatever order they are found in: EmbreeScene breaks ties the same way. (Last,
    /// not first: where two touching media share a face, the one the ray enters is usually the
    /// one added after the one it leaves.)
    SceneHit<T> intersect_query(const Ray<T>& ray, T tmax) const {
        SceneHit<T> best;
        best.t = tmax;
        bool found = false;
        for_each_type([&]<std::size_t I>() {
            const auto& list = std::get<I>(objects_);
            for (std::size_t k = 0; k < list.size(); ++k) {
                const ShapeHit<T> h = list[k].shape.intersect(ray, best.t);
                if (h.hit() && h.t <= best.t) {
                    best = {h.t, std::uint32_t(I), std::uint32_t(k), h.surface};
                    found = true;
                }
            }
        });
        return found ? best : SceneHit<T>{};
    }

    /// Light let through along the ray for 0 < t <= tmax: the product of the transparencies of
    /// the objects on it, each counted once however often the line crosses it, evaluated where
    /// the ray first meets it (shadows are not refracted). Zero as soon as an opaque object is on
    /// the way.
    Rgb<T> transmittance(const Ray<T>& caller_ray, T caller_tmax, const MaterialOptions& options) const {
        const QueryRay<T> query(caller_ray);
        if (!query.valid()) return Rgb<T>{T(1)};
        const Ray<T>& ray = query.ray();
        const T tmax = query.to_query(caller_tmax);
        Rgb<T> through{T(1)};
        bool opaque = false;
        for_each_type([&]<std::size_t I>() {
            using O = ObjectType<I>;
            if (opaque) return;
            for (const O& object : std::get<I>(objects_)) {
                const ShapeHit<T> h = object.shape.intersect(ray, tmax);
                if (!h.hit() || !(query.to_caller(h.t, caller_tmax) < infinity<T>())) continue;
                if constexpr (material_may_transmit<typename O::MaterialType>()) {
                    const Vec3<T> p = ray.at(h.t);
                    const SurfacePoint<T> sp{p, object.shape.local_point(p), object.shape.normal(p, h.surface)};
                    through *= object.material.properties(sp, options).transparency;
                    if (max_channel(through) > T(0)) continue;
                }
                opaque = true;
                through = Rgb<T>{T(0)};
                return;
            }
        });
        return through;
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
