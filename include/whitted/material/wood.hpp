#pragma once
// Wood: growth rings around the object's own z axis.
//
// With r = sqrt(x² + y²) in the object's frame, the ring coordinate is
//   s = c·r^p + jitter·noise1(c·r^p + ½)          (p < 1: rings narrow towards the pith)
// and the colour blend is the sawtooth b = s − ⌊s⌋: properties (1 − b)·dark + b·light. Each ring
// starts dark (early wood), grows smoothly lighter and drops sharply back to dark at the next
// ring. The 1-D noise term makes some years wide and others narrow; it is kept small enough
// (|jitter·noise1′| < 1) that s stays increasing in r, so the blend inside a ring always rises.
// Optional grain perturbs r itself by turbulence, so the rings wobble as in real boards.

#include <cmath>
#include <stdexcept>
#include <string>

#include "material.hpp"
#include "../math/lane_pow.hpp"
#include "noise.hpp"

namespace whitted {

template <class T>
struct WoodParameters {
    T ring_constant = T(10);      ///< c: rings per unit of r^p
    T ring_exponent = T(0.8);     ///< p: 1 gives equal rings, below 1 narrower rings inside
    T year_jitter = T(0.25);      ///< amplitude of the year-to-year width fluctuation
    T grain_amplitude = T(0.02);  ///< radial wobble from turbulence (0: perfect circles)
    T grain_frequency = T(3);     ///< turbulence frequency in the object's frame
    std::uint64_t seed = 7;

    /// Largest jitter for which the ring coordinate still increases with r. The 1-D noise has
    /// slope at most max over t of |1 − u − u′t| + |u + u′(t − 1)| ≈ 1.347 (u the fade,
    /// gradients at most 1 in magnitude; the maximum is near t = 0.2), and 0.7 · 1.347 < 1.
    static constexpr T max_year_jitter = T(0.7);
};

template <class T>
class Wood {
public:
    using Scalar = T;
    static std::string type_name() { return "Wood"; }

    Wood(const LightingProperties<T>& dark, const LightingProperties<T>& light, const WoodParameters<T>& params = {})
        : dark_(dark), light_(light), params_(params), noise_(params.seed) {
        validate(dark_, "whitted::Wood dark wood");
        validate(light_, "whitted::Wood light wood");
        using std::isfinite;
        auto check = [](bool ok, const char* what) {
            if (!ok) throw std::invalid_argument(std::string("whitted::Wood: ") + what);
        };
        check(params.ring_constant > T(0) && isfinite(params.ring_constant), "ring_constant must be positive");
        check(params.ring_exponent > T(0) && params.ring_exponent <= T(4), "ring_exponent must lie in (0, 4]");
        check(params.year_jitter >= T(0) && params.year_jitter <= WoodParameters<T>::max_year_jitter,
              "year_jitter must lie in [0, 0.7] so that rings stay ordered");
        check(params.grain_amplitude >= T(0) && isfinite(params.grain_amplitude), "grain_amplitude must be >= 0");
        check(params.grain_frequency > T(0) && isfinite(params.grain_frequency), "grain_frequency must be positive");
    }

    // V is T, or a packet of T for a packet of points.

    /// The ring coordinate s at a point of the object's frame; ⌊s⌋ counts the rings.
    template <class V = T>
    V ring_coordinate(const Vec3<V>& local, int octaves) const {
        V r = lane_sqrt(local.x * local.x + local.y * local.y);
        if (params_.grain_amplitude > T(0)) {
            const Fractal<T> fractal{octaves, T(2), T(0.5)};
            r += params_.grain_amplitude * turbulence(noise_, local * params_.grain_frequency, fractal);
        }
        const V base = params_.ring_constant * lane_pow(r, V(params_.ring_exponent));
        return base + params_.year_jitter * noise_(base + T(0.5));
    }

    /// The sawtooth blend b in [0, 1): 0 is dark wood, towards 1 light wood.
    template <class V = T>
    V blend_weight(const Vec3<V>& local, int octaves) const {
        const V s = ring_coordinate(local, octaves);
        return s - lane_floor(s);
    }

    template <class V = T>
    LightingProperties<V> properties(const SurfacePoint<V>& p, const MaterialOptions& o) const {
        return blend(splat<V>(dark_), splat<V>(light_), blend_weight(p.local, o.noise_octaves));
    }

    const WoodParameters<T>& parameters() const { return params_; }

private:
    LightingProperties<T> dark_, light_;
    WoodParameters<T> params_;
    PerlinNoise<T> noise_;
};

}  // namespace whitted
