#pragma once
// The Whitted integrator, written once over the lane type V: one ray (V = float or double) or a
// packet of W rays, one per SIMD lane (V = Packet<T>: W neighbouring pixels). At each hit:
//   colour = ambient + Σ_lights (diffuse + specular)·(light let through to the point)
//          + r·trace(reflected) + t·trace(transmitted)
// with the reflected and transmitted weights r and t split from the material's reflectivity and
// transparency by the Fresnel model (the lab's model: r = reflectivity, t = transparency, except
// under total internal reflection, where the transmitted weight joins the reflected ray).
// A secondary ray is cast only while its weight — the product of the weights along the path to
// the pixel, per channel — is at least `min_contribution` in some channel and the depth is below
// `max_depth`: rays that could change the pixel by less than that are not traced. The ray budget
// may raise that cut-off so that no tree holds more than `ray_budget` rays (settings.hpp).
//
// `shade` is the body: one hit's local colour and the rays it spawns, for every active lane. Two
// walks of the ray tree drive it:
// - one ray: recursion, colour = local + r·colour(reflected) + t·colour(transmitted), each ray
//   reported to the recorder as it begins and ends (the viewer's explained pixel, ray counters);
// - packets: depth first from a fixed-size stack of pending packets. Lane i is the same pixel in
//   every packet of the tree, so the pixel is the sum over the tree of path weight × local
//   colour, whatever order the packets come in. A packet is shaded where it lies on the stack
//   and its reflected rays take its place (nothing of it is read once they are written); the
//   transmitted rays go above it and are traced first. Each level thus leaves one entry below
//   the packet being traced — the reflected sibling, or a spent packet whose only child was
//   transmitted — so max_depth + 2 entries suffice and nothing is allocated or copied whole.
// The two differ only in the order of the sums and in `pow` over float lanes (polynomials,
// math/lane_pow.hpp); tests/test_packet.cpp holds them to the same image.
//
// Transparency is decided at compile time: for a scene none of whose material types can
// transmit (`SceneT::may_transmit`), the refraction path and tinted shadows are not compiled.

#include <array>
#include <cstdint>
#include <new>
#include <string_view>
#include <type_traits>
#include <utility>

#include "../math/lane_pow.hpp"
#include "../scene/lane_queries.hpp"
#include "media.hpp"
#include "ray_cone.hpp"
#include "ray_offset.hpp"
#include "recorder.hpp"
#include "refraction.hpp"
#include "settings.hpp"

namespace whitted {

/// Recorders the packet walk can feed: none, or one that counts rays by kind and depth.
/// Recorders that explain single rays (the ray tree) are driven one ray at a time.
template <class Recorder>
concept PacketRecorder = std::same_as<Recorder, NoRecorder> || requires(Recorder& r) {
    r.count(RayKind::primary, 0, std::uint64_t{1});
};

template <class SceneT, class V, class Recorder = NoRecorder, bool Transmission = SceneT::may_transmit>
class Integrator {
public:
    using T = typename SceneT::Scalar;
    using Mask = MaskOf<V>;
    static constexpr int width = Lanes<V>::size;
    static constexpr bool packets = is_packet_v<V>;
    static_assert(std::is_same_v<ScalarOf<V>, T>, "the lane type must hold the scene's scalar");
    /// Whether an object type of the scene shades with normals of its own (SmoothSurface: a
    /// mesh's vertex normals); only then is the shading normal computed and followed.
    static constexpr bool smooth_shading = [] {
        if constexpr (requires { SceneT::type_count; })
            return []<std::size_t... I>(std::index_sequence<I...>) {
                return (SmoothSurface<typename SceneT::template ObjectType<I>::ShapeType> || ...);
            }(std::make_index_sequence<SceneT::type_count>{});
        else return false;
    }();
    static_assert(!packets || (PacketScene<SceneT> && PacketRecorder<Recorder>),
                  "packets need a scene with packet queries and a recorder that only counts");

    Integrator(const SceneT& scene, const Settings& settings, Recorder& recorder)
        : scene_(scene),
          settings_(settings),
          recorder_(recorder),
          filter_(settings.material.texture_filter),
          error_bound_(settings.ray_offset == RayOffset::error_bound),
          min_contribution_(T(effective_min_contribution(settings))) {}
    Integrator(const Integrator&) = delete;
    Integrator& operator=(const Integrator&) = delete;

    /// Colour seen along each active lane's camera ray; `pixel_spread` the angle the ray's
    /// sample stands for (render/ray_cone.hpp: 0 samples materials at points).
    Rgb<V> trace(const Ray<V>& camera_ray, const Mask& lanes = Mask(true), T pixel_spread = T(0)) {
        if constexpr (packets) {
            Stack& stack = stack_storage();
            Rgb<V> color(V(T(0)));
            std::size_t pending = 0;
            start(stack[pending++], camera_ray, lanes, pixel_spread);
            while (pending > 0) {
                const std::size_t top = pending - 1;
                Branch& branch = stack[top];
                if (branch.spent) {  // its transmitted rays are done
                    pending = top;
                    continue;
                }
                const Rgb<V> weight = branch.weight;  // the reflected rays may overwrite it
                StackSink sink{stack, top};
                color += weight * shade(branch, sink);
                pending = sink.finish();
            }
            return color;
        } else {
            Branch root;
            start(root, camera_ray, lanes, pixel_spread);
            return trace_one(root);
        }
    }

private:
    struct Empty {};
    using Media = std::conditional_t<Transmission, std::array<MediumStack<T>, std::size_t(width)>, Empty>;

    /// Rays of one kind at one depth, waiting to be traced, and what their lanes carry.
    struct Branch {
        Ray<V> ray;
        Rgb<V> weight;  ///< per lane: the product of the weights along the path to the pixel
        /// This ray's weight in its parent's colour: the recursion at width 1 needs it; the
        /// packet walk sums path weights instead.
        [[no_unique_address]] std::conditional_t<packets, Empty, Rgb<V>> factor;
        Mask active;
        int depth;
        RayKind kind;
        bool spent;  ///< the packet walk's: shaded, with its place kept for its transmitted rays
        RayCone<V> cone;  ///< the rays' footprints (followed while materials filter)
        [[no_unique_address]] Media media;
    };

    static void start(Branch& b, const Ray<V>& ray, const Mask& lanes, T pixel_spread) {
        b.ray.origin = ray.origin;  // as in shade: member by member, not by a libc call
        b.ray.direction = ray.direction;
        b.cone = {V(T(0)), V(pixel_spread)};
        b.weight = Rgb<V>(V(T(1)));
        if constexpr (!packets) b.factor = b.weight;
        b.active = lanes;
        b.depth = 0;
        b.kind = RayKind::primary;
        b.spent = false;
        if constexpr (Transmission) {
            for (MediumStack<T>& m : b.media) m.clear();
        }
    }

    /// Where `shade` puts the rays it spawns (`slot`: filled in place, kept by `keep`), the
    /// transmitted ones first. The reflected rays' slot may be the shaded branch itself.
    struct StackSink;
    struct LocalSink {
        std::array<Branch, 2> children;
        int count = 0;
        Branch& slot(RayKind) { return children[std::size_t(count)]; }
        void keep(RayKind) { ++count; }
    };

    /// One ray: its local colour, then its children's colours weighted into it (transmitted
    /// first, as they were spawned), each ray reported to the recorder.
    Rgb<T> trace_one(const Branch& b) {
        recorder_.begin_ray(b.kind, b.ray, b.depth, b.weight, b.factor);
        LocalSink sink;
        const Rgb<T> local = shade(b, sink);
        Rgb<T> color = local;
        for (int i = 0; i < sink.count; ++i) {
            const Branch& child = sink.children[std::size_t(i)];
            color += child.factor * trace_one(child);
        }
        recorder_.end_ray(local, color);
        return color;
    }

    /// The active lanes' local colour at what `b`'s rays hit (the background where they miss),
    /// not yet weighted by the path; the reflected and transmitted rays go to `sink`.
    template <class Sink>
    WHITTED_FORCE_INLINE Rgb<V> shade(const Branch& b, Sink& sink) {
        const Ray<V>& ray = b.ray;
        if constexpr (packets) count(b.kind, b.depth, b.active);
        const LaneHits<V> hit = nearest_hits(scene_, ray, b.active);
        const Mask active = b.active && hit.t < infinity<T>();
        const Rgb<V> zero(V(T(0)));
        const Rgb<V> missed = select(b.active && !active, Rgb<V>(scene_.background), zero);
        if (none(active)) return missed;

        // Geometry and material of each object the rays hit, for the lanes that hit it: a
        // coherent packet usually hit one object, and then nothing needs merging.
        // (Value-initialised: lanes that hit nothing then hold zeros, not indeterminate values.)
        // Filtering materials get each hit's footprint: the cone's width there (directions are
        // unit, so t is the distance), stretched by the angle of incidence.
        const Vec3<V> view = normalize(ray.direction);
        const V cone_width = filter_ ? b.cone.width_at(hit.t) : V(T(0));
        PacketSurface<V> surface{};
        LightingProperties<V> props{};
        V curvature(T(0));
        [[maybe_unused]] Vec3<V> shading{};  // smooth_shading: the normal to shade with, outward
        for (Mask remaining = active; any(remaining);) {
            const int first = first_lane(remaining);
            const auto type = lane_value(hit.type, first);
            const auto index = lane_value(hit.index, first);
            const Mask same = remaining && hit.type == type && hit.index == index;
            const bool whole = all(same == active);
            remaining = remaining && !same;
            scene_.visit(hit.template scene_hit<T>(first), [&](const auto& object) {
                if (whole) {
                    shade_object(object, ray, hit, same, cone_width, view, surface, props, curvature);
                    if constexpr (smooth_shading) shading = shading_normal_on(object.shape, surface.at.point, hit.surface, surface.outward, same);
                    return;
                }
                PacketSurface<V> s;
                LightingProperties<V> p;
                V k;
                shade_object(object, ray, hit, same, cone_width, view, s, p, k);
                if constexpr (smooth_shading)
                    shading = select(same, shading_normal_on(object.shape, s.at.point, hit.surface, s.outward, same), shading);
                merge(same, s, surface);
                props = select(same, p, props);
                curvature = select(same, k, curvature);
            });
        }

        // The shading normal faces the incoming ray, so a surface seen from inside (or a plane
        // seen from below) is lit on the side the ray arrives from.
        const Mask entering = dot(surface.outward, view) < T(0);
        const V facing_curvature = select(entering, curvature, V(-curvature));
        const Vec3<V> normal = select(entering, surface.outward, -surface.outward);
        const Vec3<V>& point = surface.at.point;
        // The normal lighting, reflection and refraction follow: the outward normal, or a smooth
        // surface's own, facing the ray as the outward one does (where it would face away from
        // the ray, near a silhouette, the outward normal).
        Vec3<V> facing = normal;
        if constexpr (smooth_shading) {
            const Vec3<V> smooth = select(entering, shading, -shading);
            facing = select(dot(smooth, view) < T(0), smooth, normal);
        }

        // Local illumination: ambient, then diffuse and specular per light that gets through.
        Rgb<V> local = props.ambient * Rgb<V>(scene_.ambient_light);
        const auto& lights = scene_.lights();
        for (std::size_t i = 0; i < lights.size(); ++i) {
            const Vec3<V> light_position(lights[i].position);
            const Vec3<V> light_dir = normalize(light_position - point);
            const V n_dot_l = dot(facing, light_dir);
            Mask lit = active && n_dot_l > T(0);
            if (none(lit)) {  // the light is behind the surface
                if constexpr (!packets) recorder_.light(LightRecord<T>{int(i), lights[i].position, lights[i].color, n_dot_l, false, zero, zero, zero});
                continue;
            }
            const Rgb<V> through = light_through(surface.at, normal, light_position, lit, b.depth);
            lit = lit && max_channel(through) > T(0);
            Rgb<V> contribution = zero;
            V specular(T(0));
            if (any(lit)) {
                const V r_dot_v = dot(reflect(-light_dir, facing), -view);
                const Mask facing_viewer = r_dot_v > T(0);
                if (any(facing_viewer))  // pow is 7 % of a lab-demo frame: not for packets it adds nothing to
                    specular = select(facing_viewer, lane_pow(select(facing_viewer, r_dot_v, V(T(0))), props.shininess), V(T(0)));
                contribution = select(lit, (props.diffuse * n_dot_l + props.specular * specular) * Rgb<V>(lights[i].color) * through, zero);
            }
            if constexpr (!packets) {
                // The two terms apart, for the explanation only (the colour sums them as above).
                const Rgb<T> arriving = lit ? lights[i].color * through : zero;
                recorder_.light(LightRecord<T>{int(i), lights[i].position, lights[i].color, n_dot_l, settings_.shadows, through,
                                               props.diffuse * n_dot_l * arriving, props.specular * specular * arriving});
            }
            local += contribution;
        }

        const bool can_recurse = b.depth < settings_.max_depth;
        Rgb<V> reflected_weight(props.reflectivity);

        // Transmission: Snell's law with the indices on either side taken from each lane's
        // media; under total internal reflection the transmitted weight is reflected.
        if constexpr (Transmission) {
            const Mask transmits = active && max_channel(props.transparency) > T(0);
            if (settings_.refraction && any(transmits)) {
                Branch& child = sink.slot(RayKind::transmission);  // filled in place; kept only if a lane goes on
                copy_media(b.media, child.media);
                V eta_from(T(1)), eta_to(T(1));
                const auto transmitting = lane_flags(transmits), entering_lane = lane_flags(entering);
                for (int i = 0; i < width; ++i) {
                    if (!transmitting[std::size_t(i)]) continue;
                    const Crossing<T> crossing =
                        cross_boundary(b.media[std::size_t(i)], child.media[std::size_t(i)],
                                       SceneT::object_id(hit.template scene_hit<T>(i)),
                                       T(lane_value(props.index_of_refraction, i)), entering_lane[std::size_t(i)]);
                    set_lane_value(eta_from, i, crossing.eta_from);
                    set_lane_value(eta_to, i, crossing.eta_to);
                }
                Refracted<V> refracted = refract(view, facing, eta_from, eta_to);
                if constexpr (smooth_shading) {
                    // A direction the shading normal bends back out of the surface: the outward
                    // normal's instead, so the ray enters the medium the stack says it does.
                    const Mask back_out = !refracted.total_internal && dot(refracted.direction, normal) >= T(0);
                    if (any(back_out)) {
                        const Refracted<V> flat = refract(view, normal, eta_from, eta_to);
                        refracted.direction = select(back_out, flat.direction, refracted.direction);
                        refracted.cos_incident = select(back_out, flat.cos_incident, refracted.cos_incident);
                        refracted.cos_transmitted = select(back_out, flat.cos_transmitted, refracted.cos_transmitted);
                        refracted.total_internal = (back_out && flat.total_internal) || (!back_out && refracted.total_internal);
                    }
                }
                const V reflectance = select(transmits, fresnel_reflectance(settings_.fresnel, refracted, eta_from, eta_to), V(T(0)));
                if constexpr (!packets) recorder_.refraction(BoundaryRecord<T>{eta_from, eta_to, refracted.total_internal, reflectance});
                reflected_weight += props.transparency * reflectance;
                const Rgb<V> transmitted_weight = props.transparency * (V(T(1)) - reflectance);
                const Rgb<V> path_weight = b.weight * transmitted_weight;
                const Mask goes_on = transmits && !refracted.total_internal && max_channel(path_weight) >= min_contribution_;
                if (can_recurse && any(goes_on)) {
                    child.ray = Ray<V>{spawn(surface.at, normal, refracted.direction), refracted.direction};
                    child.weight = path_weight;
                    if constexpr (!packets) child.factor = transmitted_weight;
                    child.active = goes_on;
                    child.depth = b.depth + 1;
                    child.kind = RayKind::transmission;
                    if (filter_) child.cone = b.cone.refracted(hit.t, facing_curvature, eta_from, eta_to);
                    child.spent = false;
                    sink.keep(RayKind::transmission);
                }
            }
        }

        // Mirror reflection while it can still matter to the pixel. The last use of b: the
        // reflected rays may be written over it (each field from values already taken from b).
        if (settings_.reflections && can_recurse) {
            const Rgb<V> path_weight = b.weight * reflected_weight;
            const Mask goes_on = active && max_channel(reflected_weight) > T(0) && max_channel(path_weight) >= min_contribution_;
            if (any(goes_on)) {
                Vec3<V> direction = reflect(view, facing);
                if constexpr (smooth_shading)  // one the shading normal sends into the surface: the outward normal's
                    direction = select(dot(direction, normal) > T(0), direction, reflect(view, normal));
                const Ray<V> ray_out{spawn(surface.at, normal, direction), direction};
                const RayCone<V> cone_out = filter_ ? b.cone.reflected(hit.t, facing_curvature) : b.cone;
                const int depth_out = b.depth + 1;
                Branch& child = sink.slot(RayKind::reflection);
                if constexpr (Transmission) {
                    if (&child != &b) copy_media(b.media, child.media);  // in place, the media are b's already
                }
                // Member by member: a whole Ray<V> (192 bytes of float packets) is copied by a
                // libc call.
                child.ray.origin = ray_out.origin;
                child.ray.direction = ray_out.direction;
                child.weight = path_weight;
                if constexpr (!packets) child.factor = reflected_weight;
                child.active = goes_on;
                child.depth = depth_out;
                child.kind = RayKind::reflection;
                child.cone = cone_out;
                child.spent = false;
                sink.keep(RayKind::reflection);
            }
        }
        return select(active, local, missed);
    }

    /// Light reaching the lit lanes' points from a light at `light_position`: white if unblocked,
    /// black if an opaque object is in the way, tinted by transparent ones.
    WHITTED_FORCE_INLINE Rgb<V> light_through(const SurfacePosition<V>& at, const Vec3<V>& normal, const Vec3<V>& light_position, const Mask& lit,
                         int depth) {
        const Rgb<V> white(V(T(1)));
        if (!settings_.shadows) return white;
        const Vec3<V> origin = spawn(at, normal, light_position - at.point);
        // The light sits at t = 1 along the unnormalised direction; anything at t < 1 blocks it.
        const Ray<V> shadow{origin, light_position - origin};
        if constexpr (packets) count(RayKind::shadow, depth, lit);
        else recorder_.shadow_ray(shadow);
        Rgb<V> through = white;
        if constexpr (Transmission) {
            if (settings_.tinted_shadows) through = transmittance_lanes(scene_, shadow, lit, settings_.material);
            else through = select(occluded_lanes(scene_, shadow, lit), Rgb<V>(V(T(0))), white);
        } else {
            through = select(occluded_lanes(scene_, shadow, lit), Rgb<V>(V(T(0))), white);
        }
        // Only a recorder that explains pixels asks what is in the way; others pay nothing.
        if constexpr (requires { recorder_.shadow_blocker(std::string_view{}); }) {
            const SceneHit<T> blocker = scene_.intersect(shadow, T(1));
            if (blocker.hit())
                recorder_.shadow_blocker(scene_.visit(blocker, [](const auto& o) { return std::string_view(o.name); }));
        }
        return through;
    }

    /// Geometry, material and curvature of `object` where the `lanes` of `hit` met it, and the
    /// recorder told of the surface. The results are constructed in the caller's variables
    /// (placement new from the calls' results, so no copy is made: GCC copies a 320- or 480-byte
    /// result assigned to a variable the callee might see with a libc call, 4-6 % of a frame).
    template <class O>
    WHITTED_FORCE_INLINE void shade_object(const O& object, const Ray<V>& ray, const LaneHits<V>& hit, const Mask& lanes,
                                             const V& cone_width, const Vec3<V>& view, PacketSurface<V>& surface,
                                             LightingProperties<V>& props, V& curvature) {
        ::new (static_cast<void*>(&surface))
            PacketSurface<V>(surface_at(object.shape, ray, hit.t, hit.surface, error_bound_, lanes));
        const V footprint =
            filter_ ? surface_footprint(cone_width, dot(surface.outward, view)) * local_length_scale(object.shape) : V(T(0));
        SurfacePoint<V> point{surface.at.point, surface.local, surface.outward, footprint};
        if constexpr (MappedSurface<typename O::ShapeType>)
            if (material_reads_texture_coordinates(object.material))
                point.texture = texture_coordinates_on(object.shape, surface.at.point, hit.surface, surface.outward, view,
                                                       filter_ ? cone_width : V(T(0)), lanes);
        ::new (static_cast<void*>(&props)) LightingProperties<V>(properties_at(object.material, point, settings_.material, lanes));
        curvature = filter_ ? curvature_on(object.shape, surface.at.point, hit.surface) : V(T(0));
        if constexpr (!packets) {
            const bool entering = dot(surface.outward, ray.direction) < T(0);
            recorder_.surface(SurfaceRecord<T>{object.name, hit.t, surface.at.point, entering ? surface.outward : -surface.outward,
                                               entering, props, props.ambient * scene_.ambient_light, footprint},
                              object);
        }
    }

    static void copy_media(const Media& from, Media& to) {
        for (int i = 0; i < width; ++i) to[std::size_t(i)].assign(from[std::size_t(i)]);
    }

    static void merge(const Mask& m, const PacketSurface<V>& from, PacketSurface<V>& into) {
        into.at.point = select(m, from.at.point, into.at.point);
        into.at.error = select(m, from.at.error, into.at.error);
        into.outward = select(m, from.outward, into.outward);
        into.local = select(m, from.local, into.local);
    }

    /// Origin of a secondary ray leaving the hit `at` in `direction`, by the chosen strategy.
    Vec3<V> spawn(const SurfacePosition<V>& at, const Vec3<V>& normal, const Vec3<V>& direction) const {
        if (error_bound_) return offset_ray_origin(at, normal, direction);
        return offset_ray_origin(at.point, normal, direction);
    }

    void count(RayKind kind, int depth, const Mask& lanes) {
        if constexpr (!std::same_as<Recorder, NoRecorder>) recorder_.count(kind, depth, std::uint64_t(lane_count(lanes)));
    }

    // Each level of the tree leaves at most one sibling waiting: max_depth + 2 entries.
    // With their media that is tens of KiB: one stack per thread, made once, never allocated.
    using Stack = std::array<Branch, Settings::max_depth_limit + 2>;
    static Stack& stack_storage() {
        thread_local Stack stack;
        return stack;
    }

    const SceneT& scene_;
    const Settings& settings_;
    Recorder& recorder_;
    const bool filter_;       ///< materials filter over footprints: ray cones are followed
    const bool error_bound_;  ///< secondary rays start by the error bound (else fixed epsilons)
    const T min_contribution_;  ///< the cut-off the ray budget allows (effective_min_contribution)
};

/// The packet walk's sink: the shaded branch is stack[top]; its reflected rays take its place,
/// its transmitted rays the entry above.
template <class SceneT, class V, class Recorder, bool Transmission>
struct Integrator<SceneT, V, Recorder, Transmission>::StackSink {
    Stack& stack;
    std::size_t top;
    bool transmitted = false, reflected = false;
    Branch& slot(RayKind kind) { return kind == RayKind::reflection ? stack[top] : stack[top + 1]; }
    void keep(RayKind kind) { (kind == RayKind::reflection ? reflected : transmitted) = true; }
    /// How many entries are pending now.
    std::size_t finish() {
        if (transmitted) {
            if (!reflected) stack[top].spent = true;
            return top + 2;
        }
        return reflected ? top + 1 : top;
    }
};

/// Colour seen along a camera ray. `Transmission` may be forced on to measure what compiling the
/// refraction path costs a scene that does not need it.
template <class SceneT, class Recorder = NoRecorder, bool Transmission = SceneT::may_transmit>
Rgb<typename SceneT::Scalar> trace(const SceneT& scene, const Ray<typename SceneT::Scalar>& ray,
                                   const Settings& settings, Recorder& recorder) {
    Integrator<SceneT, typename SceneT::Scalar, Recorder, Transmission> integrator(scene, settings, recorder);
    return integrator.trace(ray);
}

template <class SceneT>
Rgb<typename SceneT::Scalar> trace(const SceneT& scene, const Ray<typename SceneT::Scalar>& ray,
                                   const Settings& settings) {
    NoRecorder recorder;
    return trace(scene, ray, settings, recorder);
}

}  // namespace whitted
