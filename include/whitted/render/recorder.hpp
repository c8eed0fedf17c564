#pragma once
// Observers of the integrator. `trace` reports each ray it casts to a recorder; the default
// `NoRecorder` has empty inline members, so a normal render pays nothing for the hooks. The
// viewer's click-to-explain and the ray counters of the benchmarks are recorders.

#include <cstdint>
#include <string_view>

#include "../material/lighting_properties.hpp"
#include "../material/rgb.hpp"
#include "../math/ray.hpp"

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
    LightingProperties<T> properties;
};

struct NoRecorder {
    template <class T> void begin_ray(RayKind, const Ray<T>&, int /*depth*/, const Rgb<T>& /*weight*/) {}
    template <class T, class O> void surface(const SurfaceRecord<T>&, const O& /*object*/) {}
    template <class T> void shadow_ray(const Ray<T>&) {}
    /// `through` is the light's colour let through to the point (0 if blocked).
    template <class T> void light(int /*index*/, const Rgb<T>& /*through*/, const Rgb<T>& /*contribution*/) {}
    template <class T> void refraction(T /*eta_from*/, T /*eta_to*/, bool /*total_internal*/) {}
    template <class T> void end_ray(const Rgb<T>&) {}
};

/// Counts rays by kind; cheap enough to leave on in benchmarks.
struct alignas(64) RayCounter {  // one cache line per thread: no false sharing
    std::uint64_t primary = 0, reflection = 0, transmission = 0, shadow = 0;
    /// Packets traced by kind (the packet path only): rays / (packets · width) is the lane
    /// occupancy of that kind.
    std::uint64_t primary_packets = 0, reflection_packets = 0, transmission_packets = 0, shadow_packets = 0;

    template <class T> void begin_ray(RayKind kind, const Ray<T>&, int, const Rgb<T>&) {
        if (kind == RayKind::primary) ++primary;
        else if (kind == RayKind::reflection) ++reflection;
        else ++transmission;
    }
    template <class T, class O> void surface(const SurfaceRecord<T>&, const O&) {}
    template <class T> void shadow_ray(const Ray<T>&) { ++shadow; }
    template <class T> void light(int, const Rgb<T>&, const Rgb<T>&) {}
    template <class T> void refraction(T, T, bool) {}
    template <class T> void end_ray(const Rgb<T>&) {}
    /// `n` rays of one kind at once (the packet path counts a packet's live lanes).
    void count(RayKind kind, std::uint64_t n) {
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

}  // namespace whitted
