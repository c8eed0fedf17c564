// One kernel shaped like the lab's frame, written once against a small adaptor, and run with the
// packets of whitted's lane vocabulary (whichever backend lanes.hpp picks; -DWHITTED_LANES_PORTABLE
// forces the portable one), of xsimd (-DLANES_XSIMD) or of Highway (-DLANES_HIGHWAY, static
// dispatch: the compiler's target flags choose). bench/lane_libraries.sh builds each and runs them
// interleaved, to decide whether one of the two libraries should be the portable backend.
//
// Per packet of primary rays through a 640×480 pinhole: the nearest of two spheres (quadratic,
// square root, selects) and a floor plane, then at the hit point a trilinear value noise (floor,
// conversion to integers, integer hashing, eight lattice values, lerps), summed over the frame.
// Prints the frame's median time over the repeats, in ms, and the sum (the builds must agree).

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <vector>

#if defined(LANES_XSIMD)
#include <xsimd/xsimd.hpp>
#elif defined(LANES_HIGHWAY)
#include <hwy/highway.h>
#else
#include <whitted/math/lanes.hpp>
#endif

namespace {

#if defined(LANES_XSIMD)
struct Ops {
    using V = xsimd::batch<float>;
    using U = xsimd::batch<std::uint32_t>;
    using M = V::batch_bool_type;
    static constexpr int width = int(V::size);
    static constexpr const char* name = "xsimd 8.1";
    static V splat(float x) { return V(x); }
    static U splat(std::uint32_t x) { return U(x); }
    static V iota() {
        alignas(64) std::array<float, width> lanes{};
        for (int i = 0; i < width; ++i) lanes[i] = float(i);
        return V::load_aligned(lanes.data());
    }
    static V select(const M& m, const V& a, const V& b) { return xsimd::select(m, a, b); }
    static V sqrt(const V& x) { return xsimd::sqrt(x); }
    static V floor(const V& x) { return xsimd::floor(x); }
    static V max(const V& a, const V& b) { return xsimd::max(a, b); }
    static U to_unsigned(const V& x) { return xsimd::bitwise_cast<U>(xsimd::batch_cast<std::int32_t>(x)); }
    static V to_real(const U& u) { return xsimd::batch_cast<float>(xsimd::bitwise_cast<xsimd::batch<std::int32_t>>(u)); }
    static U shift_right(const U& u, int n) { return u >> n; }
    static U mask_low(const U& u) { return u & splat(0xffffu); }
    static M both(const M& a, const M& b) { return a && b; }
    static float sum(const V& x) { return xsimd::hadd(x); }
};
#elif defined(LANES_HIGHWAY)
namespace hn = hwy::HWY_NAMESPACE;
struct Ops {
    using D = hn::ScalableTag<float>;
    using DU = hn::RebindToUnsigned<D>;
    using DI = hn::RebindToSigned<D>;
    using V = hn::Vec<D>;
    using U = hn::Vec<DU>;
    using M = hn::Mask<D>;
    static inline const int width = int(hn::Lanes(D{}));
    static constexpr const char* name = "Highway 1.0";
    static V splat(float x) { return hn::Set(D{}, x); }
    static U splat(std::uint32_t x) { return hn::Set(DU{}, x); }
    static V iota() { return hn::Iota(D{}, 0.0f); }
    static V select(const M& m, const V& a, const V& b) { return hn::IfThenElse(m, a, b); }
    static V sqrt(const V& x) { return hn::Sqrt(x); }
    static V floor(const V& x) { return hn::Floor(x); }
    static V max(const V& a, const V& b) { return hn::Max(a, b); }
    static U to_unsigned(const V& x) { return hn::BitCast(DU{}, hn::ConvertTo(DI{}, x)); }
    static V to_real(const U& u) { return hn::ConvertTo(D{}, hn::BitCast(DI{}, u)); }
    static U shift_right(const U& u, int n) { return hn::ShiftRightSame(u, n); }
    static U mask_low(const U& u) { return hn::And(u, hn::Set(DU{}, 0xffffu)); }
    static M both(const M& a, const M& b) { return hn::And(a, b); }
    static float sum(const V& x) { return hn::GetLane(hn::SumOfLanes(D{}, x)); }
};
#else
struct Ops {
    using V = whitted::Packet<float>;
    using U = whitted::Lanes<V>::UInt;
    using M = whitted::MaskOf<V>;
    static constexpr int width = int(V::size());
    static constexpr const char* name = whitted::lane_backend_name;
    static V splat(float x) { return V(x); }
    static U splat(std::uint32_t x) { return U(x); }
    static V iota() {
        return V([](auto i) { return float(i); });
    }
    static V select(const M& m, const V& a, const V& b) { return whitted::select(m, a, b); }
    static V sqrt(const V& x) { return whitted::lane_sqrt(x); }
    static V floor(const V& x) { return whitted::lane_floor(x); }
    static V max(const V& a, const V& b) { return whitted::lane_max(a, b); }
    static U to_unsigned(const V& x) { return whitted::to_unsigned<V>(whitted::to_int(x)); }
    static V to_real(const U& u) { return whitted::to_real<V>(whitted::to_signed<V>(u)); }
    static U shift_right(const U& u, int n) { return u >> n; }
    static U mask_low(const U& u) { return u & splat(0xffffu); }
    static M both(const M& a, const M& b) { return a && b; }
    static float sum(const V& x) {
        float s = 0.0f;
        for (int i = 0; i < width; ++i) s += x[i];
        return s;
    }
};
#endif

using V = Ops::V;
using U = Ops::U;

V lerp(const V& a, const V& b, const V& t) { return a + (b - a) * t; }

/// A value in [0, 1] per lattice point: integer hashing of the three coordinates.
V lattice_value(const U& x, const U& y, const U& z) {
    U h = x * Ops::splat(73856093u) ^ y * Ops::splat(19349663u) ^ z * Ops::splat(83492791u);
    h = h ^ Ops::shift_right(h, 13);
    h = h * Ops::splat(0x5bd1e995u);
    h = h ^ Ops::shift_right(h, 15);
    return Ops::to_real(Ops::mask_low(h)) * Ops::splat(1.0f / 65535.0f);
}

V value_noise(const V& x, const V& y, const V& z) {
    const V fx = Ops::floor(x), fy = Ops::floor(y), fz = Ops::floor(z);
    const V tx = x - fx, ty = y - fy, tz = z - fz;
    const U ix = Ops::to_unsigned(fx), iy = Ops::to_unsigned(fy), iz = Ops::to_unsigned(fz);
    const U one = Ops::splat(1u);
    const V c00 = lerp(lattice_value(ix, iy, iz), lattice_value(ix + one, iy, iz), tx);
    const V c10 = lerp(lattice_value(ix, iy + one, iz), lattice_value(ix + one, iy + one, iz), tx);
    const V c01 = lerp(lattice_value(ix, iy, iz + one), lattice_value(ix + one, iy, iz + one), tx);
    const V c11 = lerp(lattice_value(ix, iy + one, iz + one), lattice_value(ix + one, iy + one, iz + one), tx);
    return lerp(lerp(c00, c10, ty), lerp(c01, c11, ty), tz);
}

struct Sphere {
    float x, y, z, radius;
};

// Not const: a frame that reads nothing from memory is one GCC may compute outside the clock's
// two readings.
std::array<Sphere, 2> spheres{{{-0.6f, 0.0f, 3.0f, 0.5f}, {0.7f, -0.2f, 2.5f, 0.4f}}};

float render_frame(int width, int height) {
    const float infinity = std::numeric_limits<float>::infinity();
    const V lane = Ops::iota();
    float total = 0.0f;
    for (int py = 0; py < height; ++py) {
        const V dy = Ops::splat(1.0f - 2.0f * (float(py) + 0.5f) / float(height));
        for (int px = 0; px < width; px += Ops::width) {
            V dx = (Ops::splat(float(px) + 0.5f) + lane) * Ops::splat(2.0f / float(height)) -
                   Ops::splat(float(width) / float(height));
            const V dz = Ops::splat(1.0f);
            const V inverse_length = Ops::splat(1.0f) / Ops::sqrt(dx * dx + dy * dy + dz * dz);
            const V ux = dx * inverse_length, uy = dy * inverse_length, uz = dz * inverse_length;
            V nearest = Ops::splat(infinity);
            for (const Sphere& s : spheres) {
                // Origin at 0: oc = -centre.
                const V b = Ops::splat(0.0f) - (ux * Ops::splat(s.x) + uy * Ops::splat(s.y) + uz * Ops::splat(s.z));
                const float c = s.x * s.x + s.y * s.y + s.z * s.z - s.radius * s.radius;
                const V discriminant = b * b - Ops::splat(c);
                const V t = Ops::splat(0.0f) - b - Ops::sqrt(Ops::max(discriminant, Ops::splat(0.0f)));
                const auto hit = Ops::both(discriminant > Ops::splat(0.0f),
                                           Ops::both(t > Ops::splat(1e-4f), t < nearest));
                nearest = Ops::select(hit, t, nearest);
            }
            const V t_floor = Ops::splat(-0.6f) / uy;
            nearest = Ops::select(Ops::both(t_floor > Ops::splat(1e-4f), t_floor < nearest), t_floor, nearest);
            const auto found = nearest < Ops::splat(infinity);
            const V t = Ops::select(found, nearest, Ops::splat(0.0f));
            const V noise = value_noise(ux * t * Ops::splat(4.0f) + Ops::splat(64.0f),
                                        uy * t * Ops::splat(4.0f) + Ops::splat(64.0f),
                                        uz * t * Ops::splat(4.0f) + Ops::splat(64.0f));
            total += Ops::sum(Ops::select(found, noise, Ops::splat(0.0f)));
        }
    }
    return total;
}

}  // namespace

int main(int argc, char** argv) {
    const int repeats = argc > 1 ? std::atoi(argv[1]) : 15;
        std::vector<double> ms;
    float total = 0.0f;
    for (int r = 0; r < repeats; ++r) {
        const auto start = std::chrono::steady_clock::now();
        total = render_frame(640, 480);
        ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    }
    std::sort(ms.begin(), ms.end());
    std::printf("%s, %d float lanes: %.3f ms (median of %d), sum %.6g\n", Ops::name, Ops::width,
                ms[ms.size() / 2], repeats, double(total));
}
