#pragma once
// The Whitted integrator: at each hit, ambient plus Phong diffuse and specular from every
// point light that a shadow ray finds unblocked, plus the mirror-reflected ray weighted by the
// surface's reflectivity. A reflected ray is cast only while its weight (the product of the
// reflectivities along the path to the pixel) is at least `min_contribution` and the depth is
// below `max_depth`: rays that could change the pixel by less than that are not traced.

#include <cmath>

#include "../scene/scene.hpp"
#include "ray_offset.hpp"
#include "recorder.hpp"
#include "settings.hpp"

namespace whitted {

namespace integrator_detail {

/// The shadow test: does anything block the segment from `point` to the light?
template <class SceneT, class T>
bool shadowed(const SceneT& scene, const Vec3<T>& origin, const Vec3<T>& to_light) {
    // The light sits at t = 1 along `to_light`; anything at t < 1 blocks it.
    return scene.occluded(Ray<T>{origin, to_light}, T(1));
}

}  // namespace integrator_detail

template <class SceneT, class Recorder = NoRecorder>
Rgb<typename SceneT::Scalar> trace(const SceneT& scene, const Ray<typename SceneT::Scalar>& ray,
                                   const Settings& settings, Recorder& recorder, int depth = 0,
                                   typename SceneT::Scalar weight = 1) {
    using T = typename SceneT::Scalar;
    recorder.begin_ray(depth == 0 ? RayKind::primary : RayKind::reflection, ray, depth, weight);

    const SceneHit<T> hit = scene.intersect(ray);
    if (!hit.hit()) {
        recorder.end_ray(scene.background);
        return scene.background;
    }

    const Rgb<T> color = scene.visit(hit, [&](const auto& object) {
        // Geometry at the hit: the shading normal faces the incoming ray, so a surface seen
        // from inside (or a plane seen from below) is lit on the side the camera sees.
        const Vec3<T> point = ray.at(hit.t);
        const Vec3<T> outward = object.shape.normal(point, hit.surface);
        const Vec3<T> view = normalize(ray.direction);
        const Vec3<T> normal = select(dot(outward, view) > T(0), -outward, outward);

        const LightingProperties<T> props =
            object.material.properties(SurfacePoint<T>{point, object.shape.local_point(point), outward}, settings.material);
        recorder.surface(SurfaceRecord<T>{object.name, hit.t, point, normal, props});

        // Local illumination: ambient, then diffuse and specular per unshadowed light.
        Rgb<T> result = props.ambient * scene.ambient_light;
        const auto& lights = scene.lights();
        for (std::size_t i = 0; i < lights.size(); ++i) {
            const Vec3<T> to_light = lights[i].position - point;
            const T distance = length(to_light);
            const Vec3<T> light_dir = to_light / distance;
            const T n_dot_l = dot(normal, light_dir);
            if (!(n_dot_l > T(0))) continue;  // the light is behind the surface
            bool blocked = false;
            if (settings.shadows) {
                const Vec3<T> origin = offset_ray_origin(point, normal, light_dir);
                blocked = integrator_detail::shadowed(scene, origin, lights[i].position - origin);
            }
            Rgb<T> contribution{T(0)};
            if (!blocked) {
                using std::pow;
                const T r_dot_v = dot(reflect(-light_dir, normal), -view);
                const T specular = r_dot_v > T(0) ? pow(r_dot_v, props.shininess) : T(0);
                contribution = (props.diffuse * n_dot_l + props.specular * specular) * lights[i].color;
            }
            recorder.light(int(i), blocked, std::string_view{}, contribution);
            result += contribution;
        }

        // Mirror reflection while it can still matter to the pixel.
        const T reflected_weight = weight * props.reflectivity;
        if (settings.reflections && depth < settings.max_depth && props.reflectivity > T(0) &&
            reflected_weight >= T(settings.min_contribution)) {
            const Vec3<T> direction = reflect(view, normal);
            const Ray<T> reflected{offset_ray_origin(point, normal, direction), direction};
            result += trace(scene, reflected, settings, recorder, depth + 1, reflected_weight) * props.reflectivity;
        }
        return result;
    });
    recorder.end_ray(color);
    return color;
}

template <class SceneT>
Rgb<typename SceneT::Scalar> trace(const SceneT& scene, const Ray<typename SceneT::Scalar>& ray,
                                   const Settings& settings) {
    NoRecorder recorder;
    return trace(scene, ray, settings, recorder);
}

}  // namespace whitted
