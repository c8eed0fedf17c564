#pragma once
// The Whitted integrator. At each hit:
//   colour = ambient + Σ_lights (diffuse + specular)·(light let through to the point)
//          + r·trace(reflected) + t·trace(transmitted)
// with the reflected and transmitted weights r and t split from the material's reflectivity and
// transparency by the Fresnel model (the lab's model: r = reflectivity, t = transparency, except
// under total internal reflection, where the transmitted weight joins the reflected ray).
// A secondary ray is cast only while its weight — the product of the weights along the path to
// the pixel, per channel — is at least `min_contribution` in some channel and the depth is below
// `max_depth`: rays that could change the pixel by less than that are not traced.
//
// Transparency is decided at compile time: for a scene none of whose material types can
// transmit (`SceneT::may_transmit`), the refraction path and tinted shadows are not compiled.

#include <cmath>

#include "../scene/scene.hpp"
#include "media.hpp"
#include "ray_offset.hpp"
#include "recorder.hpp"
#include "refraction.hpp"
#include "settings.hpp"

namespace whitted {

namespace integrator_detail {

template <class T>
bool any_weight_at_least(const Rgb<T>& weight, double threshold) {
    return max_channel(weight) >= T(threshold);
}

template <class SceneT, class Recorder, bool Transmission>
struct Tracer {
    using T = typename SceneT::Scalar;
    using Media = MediumStack<T>;

    const SceneT& scene;
    const Settings& settings;
    Recorder& recorder;

    /// Light reaching `point` from a light at `light_position`: white if unblocked, black if an
    /// opaque object is in the way, tinted by transparent ones.
    /// Origin of a secondary ray leaving the hit `at` in `direction`, by the chosen strategy.
    Vec3<T> spawn(const SurfacePosition<T>& at, const Vec3<T>& normal, const Vec3<T>& direction) const {
        if (settings.ray_offset == RayOffset::error_bound) return offset_ray_origin(at, normal, direction);
        return offset_ray_origin(at.point, normal, direction);
    }

    Rgb<T> light_through(const SurfacePosition<T>& at, const Vec3<T>& normal, const Vec3<T>& light_position) {
        if (!settings.shadows) return Rgb<T>{T(1)};
        const Vec3<T> origin = spawn(at, normal, light_position - at.point);
        // The light sits at t = 1 along the unnormalised direction; anything at t < 1 blocks it.
        const Ray<T> shadow{origin, light_position - origin};
        recorder.shadow_ray(shadow);
        Rgb<T> through{T(1)};
        if constexpr (Transmission) {
            if (settings.tinted_shadows) through = scene.transmittance(shadow, T(1), settings.material);
            else through = scene.occluded(shadow, T(1)) ? Rgb<T>{T(0)} : Rgb<T>{T(1)};
        } else {
            through = scene.occluded(shadow, T(1)) ? Rgb<T>{T(0)} : Rgb<T>{T(1)};
        }
        // Only a recorder that explains pixels asks what is in the way; others pay nothing.
        if constexpr (requires { recorder.shadow_blocker(std::string_view{}); }) {
            const SceneHit<T> blocker = scene.intersect(shadow, T(1));
            if (blocker.hit())
                recorder.shadow_blocker(scene.visit(blocker, [](const auto& o) { return std::string_view(o.name); }));
        }
        return through;
    }

    Rgb<T> trace(const Ray<T>& ray, RayKind kind, int depth, const Rgb<T>& weight, const Media& media) {
        recorder.begin_ray(kind, ray, depth, weight);
        const SceneHit<T> hit = scene.intersect(ray);
        if (!hit.hit()) {
            recorder.end_ray(scene.background);
            return scene.background;
        }
        const Rgb<T> color = scene.visit(hit, [&](const auto& object) { return shade(ray, hit, object, depth, weight, media); });
        recorder.end_ray(color);
        return color;
    }

    template <class O>
    Rgb<T> shade(const Ray<T>& ray, const SceneHit<T>& hit, const O& object, int depth, const Rgb<T>& weight,
                 const Media& media) {
        // Geometry at the hit: the shading normal faces the incoming ray, so a surface seen
        // from inside (or a plane seen from below) is lit on the side the ray arrives from.
        const SurfacePosition<T> at = settings.ray_offset == RayOffset::error_bound
                                          ? object.shape.refine(ray.at(hit.t), hit.surface)
                                          : SurfacePosition<T>{ray.at(hit.t), T(0)};
        const Vec3<T>& point = at.point;
        const Vec3<T> outward = object.shape.normal(point, hit.surface);
        const Vec3<T> view = normalize(ray.direction);
        const bool entering = dot(outward, view) < T(0);
        const Vec3<T> normal = select(entering, outward, -outward);

        const LightingProperties<T> props =
            object.material.properties(SurfacePoint<T>{point, object.shape.local_point(point), outward}, settings.material);
        recorder.surface(SurfaceRecord<T>{object.name, hit.t, point, normal, props}, object);

        // Local illumination: ambient, then diffuse and specular per light that gets through.
        Rgb<T> result = props.ambient * scene.ambient_light;
        const auto& lights = scene.lights();
        for (std::size_t i = 0; i < lights.size(); ++i) {
            const Vec3<T> light_dir = normalize(lights[i].position - point);
            const T n_dot_l = dot(normal, light_dir);
            if (!(n_dot_l > T(0))) continue;  // the light is behind the surface
            const Rgb<T> through = light_through(at, normal, lights[i].position);
            Rgb<T> contribution{T(0)};
            if (max_channel(through) > T(0)) {
                using std::pow;
                const T r_dot_v = dot(reflect(-light_dir, normal), -view);
                const T specular = r_dot_v > T(0) ? pow(r_dot_v, props.shininess) : T(0);
                contribution = (props.diffuse * n_dot_l + props.specular * specular) * lights[i].color * through;
            }
            recorder.light(int(i), through, contribution);
            result += contribution;
        }

        const bool can_recurse = depth < settings.max_depth;
        Rgb<T> reflected_weight{props.reflectivity};

        // Transmission: Snell's law with the indices on either side taken from the media the
        // ray is in; under total internal reflection the transmitted weight is reflected.
        if constexpr (Transmission) {
            if (settings.refraction && max_channel(props.transparency) > T(0)) {
                const std::uint64_t id = SceneT::object_id(hit);
                Media after = media;
                T eta_from, eta_to;
                if (entering) {
                    eta_from = media.current();
                    eta_to = props.index_of_refraction;
                    after.enter(id, props.index_of_refraction);
                } else if (media.contains(id)) {
                    eta_from = media.current();
                    after.leave(id);
                    eta_to = after.current();
                } else {  // the ray started inside this object
                    eta_from = props.index_of_refraction;
                    eta_to = media.current();
                }
                const Refracted<T> refracted = refract(view, normal, eta_from, eta_to);
                const T reflectance = fresnel_reflectance(settings.fresnel, refracted, eta_from, eta_to);
                recorder.refraction(eta_from, eta_to, refracted.total_internal);
                reflected_weight += props.transparency * reflectance;
                const Rgb<T> transmitted_weight = props.transparency * (T(1) - reflectance);
                const Rgb<T> path_weight = weight * transmitted_weight;
                if (!refracted.total_internal && can_recurse && any_weight_at_least(path_weight, settings.min_contribution)) {
                    const Ray<T> transmitted{spawn(at, normal, refracted.direction), refracted.direction};
                    result += transmitted_weight * trace(transmitted, RayKind::transmission, depth + 1, path_weight, after);
                }
            }
        }

        // Mirror reflection while it can still matter to the pixel.
        const Rgb<T> path_weight = weight * reflected_weight;
        if (settings.reflections && can_recurse && max_channel(reflected_weight) > T(0) &&
            any_weight_at_least(path_weight, settings.min_contribution)) {
            const Vec3<T> direction = reflect(view, normal);
            const Ray<T> reflected{spawn(at, normal, direction), direction};
            result += reflected_weight * trace(reflected, RayKind::reflection, depth + 1, path_weight, media);
        }
        return result;
    }
};

}  // namespace integrator_detail

/// Colour seen along a camera ray. `Transmission` may be forced on to measure what compiling the
/// refraction path costs a scene that does not need it.
template <class SceneT, class Recorder = NoRecorder, bool Transmission = SceneT::may_transmit>
Rgb<typename SceneT::Scalar> trace(const SceneT& scene, const Ray<typename SceneT::Scalar>& ray,
                                   const Settings& settings, Recorder& recorder) {
    using T = typename SceneT::Scalar;
    integrator_detail::Tracer<SceneT, Recorder, Transmission> tracer{scene, settings, recorder};
    return tracer.trace(ray, RayKind::primary, 0, Rgb<T>{T(1)}, MediumStack<T>{});
}

template <class SceneT>
Rgb<typename SceneT::Scalar> trace(const SceneT& scene, const Ray<typename SceneT::Scalar>& ray,
                                   const Settings& settings) {
    NoRecorder recorder;
    return trace(scene, ray, settings, recorder);
}

}  // namespace whitted
