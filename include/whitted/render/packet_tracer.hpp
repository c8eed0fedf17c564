#pragma once
// The Whitted integrator over packets of rays: one ray per SIMD lane, W = 8 (AVX2) or 16
// (AVX-512) neighbouring pixels at once, for opaque scenes.
//
// It computes what `trace` (integrator.hpp) computes, lane by lane — the same shape, material
// and offset code instantiated for packets — and differs only in the order of the sums (the
// reflection chain is a loop: pixel = Σ weight_k · local_k instead of nested products) and in
// `pow`, evaluated by polynomials (math/lane_pow.hpp). tests/test_packet.cpp holds the two paths
// to the same image.
//
// Lanes drop out as their rays miss, as their weight falls below `min_contribution`, or at
// `max_depth`; a packet is traced while any lane is alive. Each distinct object a packet hits is
// shaded once, for the lanes that hit it (masks), so a coherent packet costs about one shading
// evaluation of W lanes.
//
// Transmission: at a transparent surface the packet splits into a reflected and a transmitted
// packet (Snell's law, total internal reflection, the Fresnel split and the medium stack per
// lane, as in integrator.hpp). The tree is walked depth first from a fixed-size stack of pending
// packets — each level leaves at most one sibling waiting, so max_depth + 2 entries suffice and
// nothing is allocated — and since lane i is the same pixel in every packet, the pixel is the sum
// over the tree of weight × local colour, whatever order the packets come in. Tinted shadows
// multiply the transparencies of what a shadow packet passes through, each object once.
//
// Recorders that explain single rays stay on the scalar path.

#include <array>
#include <bit>
#include <cstdint>
#include <type_traits>

#include "../scene/scene.hpp"
#include "../simd/packet_shapes.hpp"
#include "camera.hpp"
#include "image.hpp"
#include "media.hpp"
#include "refraction.hpp"
#include "ray_offset.hpp"
#include "recorder.hpp"
#include "settings.hpp"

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

/// Recorders the packet path can feed: none, or one that counts rays by kind.
template <class Recorder>
concept PacketRecorder = std::same_as<Recorder, NoRecorder> || requires(Recorder& r) {
    r.count(RayKind::primary, std::uint64_t{1});
};

/// Lane by lane through the scalar interface when a material has no packet version.
template <class M, class P>
LightingProperties<P> properties_packet(const M& material, const SurfacePoint<P>& p, const MaterialOptions& options,
                                        const MaskOf<P>& active) {
    using T = ScalarOf<P>;
    if constexpr (requires {
                      { material.template properties<P>(p, options) } -> std::same_as<LightingProperties<P>>;
                  }) {
        return material.template properties<P>(p, options);
    } else {
        LightingProperties<P> props;
        for (int i = 0; i < Lanes<P>::size; ++i) {
            if (!active[i]) continue;
            set_lane(props, i, material.properties(SurfacePoint<T>{lane(p.world, i), lane(p.local, i), lane(p.normal, i)}, options));
        }
        return props;
    }
}

template <class SceneT, class Recorder = NoRecorder, bool Transmission = SceneT::may_transmit>
    requires PacketTraceable<SceneT> && PacketRecorder<Recorder>
class PacketTracer {
public:
    using T = typename SceneT::Scalar;
    using P = Packet<T>;
    using Mask = MaskOf<P>;
    static constexpr int width = Lanes<P>::size;

    PacketTracer(const SceneT& scene, const Settings& settings, Recorder& recorder)
        : scene_(scene), settings_(settings), recorder_(recorder), stack_(stack_storage()) {}
    PacketTracer(const PacketTracer&) = delete;
    PacketTracer& operator=(const PacketTracer&) = delete;

    /// Nearest hits among all objects; `type` and `index` say which object (as exact reals).
    struct Hits {
        P t, type, index, surface;
    };

    Hits intersect(const Ray<P>& ray, const Mask& active) const {
        const P inf(infinity<T>());
        Hits best{select(active, inf, P(-infinity<T>())), P(T(0)), P(T(0)), P(T(0))};
        SceneT::for_each_type([&]<std::size_t I>() {
            const auto& list = scene_.template objects<I>();
            for (std::size_t k = 0; k < list.size(); ++k) {
                const PacketHit<P> h = intersect_packet(list[k].shape, ray, best.t, active);
                const Mask closer = h.t < inf && h.t <= best.t;
                if (none(closer)) continue;
                best.t = select(closer, h.t, best.t);
                best.type = select(closer, P(T(I)), best.type);
                best.index = select(closer, P(T(k)), best.index);
                best.surface = select(closer, h.surface, best.surface);
            }
        });
        where(!active, best.t) = inf;
        return best;
    }

    /// Lanes whose ray meets something with 0 < t <= 1 (shadow rays end at the light).
    Mask occluded(const Ray<P>& ray, const Mask& active) const {
        Mask blocked(false);
        const P tmax = select(active, P(T(1)), P(-infinity<T>()));
        SceneT::for_each_type([&]<std::size_t I>() {
            for (const auto& object : scene_.template objects<I>()) {
                if (all(blocked || !active)) return;
                blocked = blocked || intersect_packet(object.shape, ray, tmax, active && !blocked).t < infinity<T>();
            }
        });
        return blocked && active;
    }

    /// Light let through each active lane's shadow ray for 0 < t <= 1: the product of the
    /// transparencies of the objects on it, each counted once, evaluated where the ray first
    /// meets it; zero where an opaque object is in the way (Scene::transmittance over lanes).
    Rgb<P> transmittance(const Ray<P>& ray, const Mask& active) const {
        Rgb<P> through(P(T(1)));
        Mask opaque = !active;
        const P tmax = select(active, P(T(1)), P(-infinity<T>()));
        SceneT::for_each_type([&]<std::size_t I>() {
            using O = typename SceneT::template ObjectType<I>;
            for (const O& object : scene_.template objects<I>()) {
                if (all(opaque)) return;
                const PacketHit<P> h = intersect_packet(object.shape, ray, tmax, !opaque);
                const Mask met = !opaque && h.t < infinity<T>();
                if (none(met)) continue;
                if constexpr (material_may_transmit<typename O::MaterialType>()) {
                    const PacketSurface<P> s = surface_packet(object.shape, ray, h, false, met);
                    const LightingProperties<P> props = properties_packet(
                        object.material, SurfacePoint<P>{s.at.point, s.local, s.outward}, settings_.material, met);
                    through = select(met, through * props.transparency, through);
                    opaque = opaque || (met && !(max_channel(through) > T(0)));
                } else {
                    opaque = opaque || met;
                }
            }
        });
        return select(opaque, Rgb<P>(P(T(0))), through);
    }

    /// Colour seen along each active lane's camera ray.
    Rgb<P> trace(const Ray<P>& camera_ray, const Mask& camera_lanes) {
        Rgb<P> color(P(T(0)));
        std::size_t pending = 0;
        Branch& root = stack_[pending++];
        root.ray = camera_ray;
        root.weight = Rgb<P>(P(T(1)));
        root.active = camera_lanes;
        root.depth = 0;
        root.kind = RayKind::primary;
        if constexpr (Transmission) root.media = {};
        while (pending > 0) {
            // Take the top packet; its children go where it was (the transmitted one, if any,
            // waits below the reflected one, which is traced next).
            Branch branch = stack_[--pending];
            trace_branch(branch, color, pending);
        }
        return color;
    }

private:
    /// A packet of rays of one kind at one depth, waiting to be traced, and what its lanes carry.
    struct Empty {};
    struct Branch {
        Ray<P> ray;
        Rgb<P> weight;  ///< per lane: the product of the weights along the path to the pixel
        Mask active;
        int depth;
        RayKind kind;
        [[no_unique_address]] std::conditional_t<Transmission, std::array<MediumStack<T>, width>, Empty> media;
    };

    /// Traces one packet: local colour into `color`, children pushed onto the stack.
    void trace_branch(Branch& b, Rgb<P>& color, std::size_t& pending) {
        const bool error_bound = settings_.ray_offset == RayOffset::error_bound;
        const Ray<P>& ray = b.ray;
        count(b.kind, b.active);
        const Hits hit = intersect(ray, b.active);
        const Mask found = b.active && hit.t < infinity<T>();
        color += select(b.active && !found, b.weight * Rgb<P>(scene_.background), Rgb<P>(P(T(0))));
        const Mask active = found;
        if (none(active)) return;

        // Geometry and material of each object the packet hit, for the lanes that hit it.
        PacketSurface<P> surface;
        LightingProperties<P> props;
        for (Mask remaining = active; any(remaining);) {
            const int first = stdx::find_first_set(remaining);
            const T type = hit.type[first], index = hit.index[first];
            const Mask same = remaining && hit.type == type && hit.index == index;
            // A coherent packet usually hit one object: then nothing needs merging.
            const bool whole = all(same == active);
            remaining = remaining && !same;
            const SceneHit<T> which{T(hit.t[first]), std::uint32_t(type), std::uint32_t(index), 0};
            scene_.visit(which, [&](const auto& object) {
                const PacketSurface<P> s = surface_packet(object.shape, ray, hit_of(hit), error_bound, same);
                const LightingProperties<P> pr =
                    properties_packet(object.material, SurfacePoint<P>{s.at.point, s.local, s.outward}, settings_.material, same);
                if (whole) {
                    surface = s;
                    props = pr;
                } else {
                    merge(same, s, surface);
                    props = select(same, pr, props);
                }
            });
        }

        // Shading normal towards the incoming ray, as the scalar integrator.
        const Vec3<P> view = normalize(ray.direction);
        const Mask entering = dot(surface.outward, view) < T(0);
        const Vec3<P> normal = select(entering, surface.outward, -surface.outward);
        const Vec3<P>& point = surface.at.point;

        Rgb<P> local = props.ambient * Rgb<P>(scene_.ambient_light);
        for (const PointLight<T>& light : scene_.lights()) {
            const Vec3<P> light_position(light.position);
            const Vec3<P> light_dir = normalize(light_position - point);
            const P n_dot_l = dot(normal, light_dir);
            Mask lit = active && n_dot_l > T(0);
            if (none(lit)) continue;
            Rgb<P> through(P(T(1)));
            if (settings_.shadows) {
                const Vec3<P> origin = spawn(surface.at, normal, light_position - point, error_bound);
                const Ray<P> shadow{origin, light_position - origin};
                count(RayKind::shadow, lit);
                if constexpr (Transmission) {
                    if (settings_.tinted_shadows) {
                        through = transmittance(shadow, lit);
                        lit = lit && max_channel(through) > T(0);
                    } else {
                        lit = lit && !occluded(shadow, lit);
                    }
                } else {
                    lit = lit && !occluded(shadow, lit);
                }
                if (none(lit)) continue;
            }
            const P r_dot_v = dot(reflect(-light_dir, normal), -view);
            const P specular = select(r_dot_v > T(0), pow_packet(select(r_dot_v > T(0), r_dot_v, P(T(0))), props.shininess), P(T(0)));
            const Rgb<P> contribution = (props.diffuse * n_dot_l + props.specular * specular) * Rgb<P>(light.color) * through;
            local += select(lit, contribution, Rgb<P>(P(T(0))));
        }
        color += select(active, b.weight * local, Rgb<P>(P(T(0))));

        const bool can_recurse = b.depth < settings_.max_depth;
        Rgb<P> reflected_weight(props.reflectivity);

        // Transmission: Snell's law with the indices on either side taken from each lane's
        // media; under total internal reflection the transmitted weight is reflected.
        if constexpr (Transmission) {
            const Mask transmits = active && max_channel(props.transparency) > T(0);
            if (settings_.refraction && any(transmits)) {
                Branch& child = stack_[pending];  // filled in place; kept only if a lane goes on
                child.media = b.media;
                P eta_from(T(1)), eta_to(T(1));
                for (int i = 0; i < width; ++i) {
                    if (!transmits[i]) continue;
                    const SceneHit<T> lane_hit{T(0), std::uint32_t(hit.type[i]), std::uint32_t(hit.index[i]), 0};
                    const std::uint64_t id = SceneT::object_id(lane_hit);
                    const T ior = props.index_of_refraction[i];
                    MediumStack<T>& after = child.media[std::size_t(i)];
                    const MediumStack<T>& before = b.media[std::size_t(i)];
                    if (entering[i]) {
                        eta_from[i] = before.current();
                        eta_to[i] = ior;
                        after.enter(id, ior);
                    } else if (before.contains(id)) {
                        eta_from[i] = before.current();
                        after.leave(id);
                        eta_to[i] = after.current();
                    } else {  // the ray started inside this object
                        eta_from[i] = ior;
                        eta_to[i] = before.current();
                    }
                }
                const Refracted<P> refracted = refract(view, normal, eta_from, eta_to);
                const P reflectance = select(transmits, fresnel_reflectance(settings_.fresnel, refracted, eta_from, eta_to), P(T(0)));
                reflected_weight += props.transparency * reflectance;
                const Rgb<P> transmitted_weight = props.transparency * (P(T(1)) - reflectance);
                const Rgb<P> path_weight = b.weight * transmitted_weight;
                const Mask goes_on = transmits && !refracted.total_internal && max_channel(path_weight) >= T(settings_.min_contribution);
                if (can_recurse && any(goes_on)) {
                    child.ray = Ray<P>{spawn(surface.at, normal, refracted.direction, error_bound), refracted.direction};
                    child.weight = path_weight;
                    child.active = goes_on;
                    child.depth = b.depth + 1;
                    child.kind = RayKind::transmission;
                    ++pending;
                }
            }
        }

        // Mirror reflection while it can still matter to the pixel.
        if (!settings_.reflections || !can_recurse) return;
        const Rgb<P> path_weight = b.weight * reflected_weight;
        const Mask goes_on = active && max_channel(reflected_weight) > T(0) && max_channel(path_weight) >= T(settings_.min_contribution);
        if (none(goes_on)) return;
        Branch& child = stack_[pending++];
        const Vec3<P> direction = reflect(view, normal);
        child.ray = Ray<P>{spawn(surface.at, normal, direction, error_bound), direction};
        child.weight = path_weight;
        child.active = goes_on;
        child.depth = b.depth + 1;
        child.kind = RayKind::reflection;
        if constexpr (Transmission) child.media = b.media;
    }

    static PacketHit<P> hit_of(const Hits& h) { return {h.t, h.surface}; }

    static void merge(const Mask& m, const PacketSurface<P>& from, PacketSurface<P>& into) {
        into.at.point = select(m, from.at.point, into.at.point);
        into.at.error = select(m, from.at.error, into.at.error);
        into.outward = select(m, from.outward, into.outward);
        into.local = select(m, from.local, into.local);
    }

    static Vec3<P> spawn(const SurfacePosition<P>& at, const Vec3<P>& normal, const Vec3<P>& direction, bool error_bound) {
        if (error_bound) return offset_ray_origin(at, normal, direction);
        return offset_ray_origin(at.point, normal, direction);
    }

    void count(RayKind kind, const Mask& lanes) {
        if constexpr (!std::same_as<Recorder, NoRecorder>) recorder_.count(kind, std::uint64_t(stdx::popcount(lanes)));
    }

    // Each level of the tree leaves at most one sibling waiting: max_depth (<= 64) + 2 entries.
    // With their media that is tens of KiB: one stack per thread, made once, never allocated.
    using Stack = std::array<Branch, 66>;
    static Stack& stack_storage() {
        thread_local Stack stack;
        return stack;
    }

    const SceneT& scene_;
    const Settings& settings_;
    Recorder& recorder_;
    Stack& stack_;
};

/// Pixels of a packet: a block `packet_block_width` wide and width / packet_block_width tall,
/// so that neighbouring rays share a packet in both directions.
inline constexpr int packet_block_width = 4;

/// Renders the tile [x0, x1) × [y0, y1) in packets: the packet counterpart of the pixel loop
/// in render.hpp (the same sample positions, sample_position(s) for s < spp, averaged the
/// same way).
template <class SceneT, class Recorder, bool Transmission = SceneT::may_transmit, class SamplePosition>
void render_tile_packets(const SceneT& scene, const Camera<typename SceneT::Scalar>& camera, const Settings& settings,
                         Image& image, int x0, int y0, int x1, int y1, Recorder& recorder, SamplePosition&& sample_position) {
    using Tracer = PacketTracer<SceneT, Recorder, Transmission>;
    using T = typename Tracer::T;
    using P = typename Tracer::P;
    constexpr int width = Tracer::width;
    constexpr int block_w = width < packet_block_width ? width : packet_block_width;
    constexpr int block_h = width / block_w;
    const P lane_x([](int i) { return T(i % block_w); });
    const P lane_y([](int i) { return T(i / block_w); });
    const unsigned spp = unsigned(settings.samples_per_pixel);
    const T inv_w = T(1) / T(image.width());
    const T inv_h = T(1) / T(image.height());
    Tracer tracer(scene, settings, recorder);
    for (int by = y0; by < y1; by += block_h)
        for (int bx = x0; bx < x1; bx += block_w) {
            const P px = P(T(bx)) + lane_x, py = P(T(by)) + lane_y;
            const typename Tracer::Mask inside = px < T(x1) && py < T(y1);
            Rgb<P> sum(P(T(0)));
            for (unsigned s = 0; s < spp; ++s) {
                const auto [dx, dy] = sample_position(s);
                sum += tracer.trace(camera.ray((px + T(dx)) * inv_w, (py + T(dy)) * inv_h), inside);
            }
            const Rgb<P> mean = sum * P(T(1) / T(spp));
            // Channels out through memory: cheaper than pulling 3·W lanes out of registers.
            alignas(64) T r[width], g[width], b[width];
            mean.r.copy_to(r, stdx::vector_aligned);
            mean.g.copy_to(g, stdx::vector_aligned);
            mean.b.copy_to(b, stdx::vector_aligned);
            for (int i = 0; i < width; ++i)
                if (inside[i]) image.at(bx + i % block_w, by + i / block_w) = Rgb<float>(Rgb<T>(r[i], g[i], b[i]));
        }
}

}  // namespace whitted
