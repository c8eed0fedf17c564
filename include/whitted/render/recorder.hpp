#pragma once
// Observers of the integrator. `trace` reports each ray it casts to a recorder; the default
// `NoRecorder` has empty inline members, so a normal render pays nothing for the hooks. The
// viewer's click-to-explain and the ray counters of the benchmarks are recorders.

#include <algorithm>
#include <array>
#include <cstdint>
#include <numeric>
#include <string_view>

#include "../material/lighting_properties.hpp"
#include "../material/rgb.hpp"
#include "../math/ray.hpp"
#include "settings.hpp"

namespace whitted {

enum class RayKind : std::uint8_t { primary, reflection, transmission, shadow };

constexpr std::string_view to_string(RayKind kind) {
    switch (kind) {
        case RayKind::primary: return "primary";
        case RayKind::reflection: return "reflection";
        case RayKind::transmission: return "transmission";
        case RayKind::shadow: return "shadow";
    }
    return "?";
}

/// What the integrator found where a ray hit.
template <class T>
struct SurfaceRecord {
    std::string_view object_name;
    T distance;
    Vec3<T> point;
    Vec3<T> normal;  ///< shading normal, facing the incoming ray
    bool entering;   ///< the ray arrives from the outward side of the surface
    LightingProperties<T> properties;
    Rgb<T> ambient;  ///< the ambient term: the material's ambient times the scene's ambient light
    T footprint;     ///< width of surface the ray's cone covers there (0: materials point-sampled)
};

/// What one light gives a hit point (`light(...)` reports it for every light, skipped or not).
template <class T>
struct LightRecord {
    int index;
    Vec3<T> position;
    Rgb<T> color;
    T n_dot_l;             ///< <= 0: the light is behind the surface, and no shadow ray is cast
    bool shadow_ray_cast;  ///< false: behind the surface, or shadows are off
    Rgb<T> through;        ///< light let through to the point (0: blocked, tinted: transparent blockers)
    Rgb<T> diffuse;        ///< diffuse term: diffuse · N·L · colour · through
    Rgb<T> specular;       ///< specular term: specular · (R·V)^shininess · colour · through
};

/// Where a transmitting material's boundary was crossed.
template <class T>
struct BoundaryRecord {
    T eta_from, eta_to;  ///< indices of refraction on the incoming and the far side
    bool total_internal;
    T reflectance;       ///< the Fresnel model's share of the transparency that is reflected
};

/// The hooks, all empty. A recorder derives from it and hides the hooks it needs.
/// `begin_ray`'s `path_weight` is the product of the weights from the pixel to this ray;
/// `weight` is this ray's factor in its parent's colour (1 for a camera ray), so that
///     colour = local + Σ_children weight · colour(child)
/// where `local` (given to `end_ray`) is the ambient term plus every light's diffuse and specular.
struct NoRecorder {
    template <class T> void begin_ray(RayKind, const Ray<T>&, int /*depth*/, const Rgb<T>& /*path_weight*/, const Rgb<T>& /*weight*/) {}
    template <class T, class O> void surface(const SurfaceRecord<T>&, const O& /*object*/) {}
    template <class T> void shadow_ray(const Ray<T>&) {}
    template <class T> void light(const LightRecord<T>&) {}
    template <class T> void refraction(const BoundaryRecord<T>&) {}
    template <class T> void end_ray(const Rgb<T>& /*local*/, const Rgb<T>& /*color*/) {}
};

/// Counts rays by kind; cheap enough to leave on in benchmarks.
struct alignas(64) RayCounter : NoRecorder {  // one cache line per thread: no false sharing
    std::uint64_t primary = 0, reflection = 0, transmission = 0, shadow = 0;
    /// Packets traced by kind (the packet path only): rays / (packets · width) is the lane
    /// occupancy of that kind.
    std::uint64_t primary_packets = 0, reflection_packets = 0, transmission_packets = 0, shadow_packets = 0;

    template <class T> void begin_ray(RayKind kind, const Ray<T>&, int, const Rgb<T>&, const Rgb<T>&) {
        if (kind == RayKind::primary) ++primary;
        else if (kind == RayKind::reflection) ++reflection;
        else ++transmission;
    }
    template <class T> void shadow_ray(const Ray<T>&) { ++shadow; }
    /// `n` rays of one kind at once (the packet path counts a packet's live lanes; `depth` is the
    /// tree depth of the rays, or of the surface shadow rays leave).
    void count(RayKind kind, int /*depth*/, std::uint64_t n) {
        if (kind == RayKind::primary) { primary += n; ++primary_packets; }
        else if (kind == RayKind::reflection) { reflection += n; ++reflection_packets; }
        else if (kind == RayKind::shadow) { shadow += n; ++shadow_packets; }
        else { transmission += n; ++transmission_packets; }
    }

    std::uint64_t total() const { return primary + reflection + transmission + shadow; }
    RayCounter& operator+=(const RayCounter& o) {
        primary += o.primary; reflection += o.reflection; transmission += o.transmission; shadow += o.shadow;
        primary_packets += o.primary_packets; reflection_packets += o.reflection_packets;
        transmission_packets += o.transmission_packets; shadow_packets += o.shadow_packets;
        return *this;
    }
};

/// Lane occupancy of the packet path by ray kind and tree depth: rays and packets traced at each
/// (kind, depth), so that rays / (packets · width) tells where in the ray tree packets thin out
/// (after refraction lanes go separate ways, and deep in the tree few stay alive). Only the
/// packet walk counts (one ray at a time a packet is one ray).
struct alignas(64) LaneOccupancy : NoRecorder {
    static constexpr int kinds = 4;
    static constexpr int depths = Settings::max_depth_limit + 1;
    std::array<std::array<std::uint64_t, depths>, kinds> rays{}, packets{};

    void count(RayKind kind, int depth, std::uint64_t n) {
        rays[std::size_t(kind)][std::size_t(depth)] += n;
        ++packets[std::size_t(kind)][std::size_t(depth)];
    }
    std::uint64_t rays_of(RayKind kind) const { return total(rays[std::size_t(kind)]); }
    std::uint64_t packets_of(RayKind kind) const { return total(packets[std::size_t(kind)]); }
    /// Mean share of a packet's lanes alive, for packets `width` lanes wide (0 if none was traced).
    double occupancy(RayKind kind, int depth, int width) const {
        const std::uint64_t p = packets[std::size_t(kind)][std::size_t(depth)];
        return p ? double(rays[std::size_t(kind)][std::size_t(depth)]) / (double(p) * double(width)) : 0.0;
    }
    /// The deepest level any ray of any kind reached (-1: nothing traced).
    int deepest() const {
        int d = -1;
        for (const auto& by_depth : packets)
            for (int k = 0; k < depths; ++k)
                if (by_depth[std::size_t(k)]) d = std::max(d, k);
        return d;
    }
    LaneOccupancy& operator+=(const LaneOccupancy& o) {
        for (std::size_t k = 0; k < std::size_t(kinds); ++k)
            for (std::size_t d = 0; d < std::size_t(depths); ++d) {
                rays[k][d] += o.rays[k][d];
                packets[k][d] += o.packets[k][d];
            }
        return *this;
    }

private:
    static std::uint64_t total(const std::array<std::uint64_t, depths>& by_depth) {
        return std::accumulate(by_depth.begin(), by_depth.end(), std::uint64_t{0});
    }
};

}  // namespace whitted
