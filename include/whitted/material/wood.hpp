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
// Filtered (a footprint given), the sawtooth is averaged over the footprint's span of s — exact
// for a box filter, from the sawtooth's integral — and the grain's octaves fade at its limit.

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
    V ring_coordinate(const Vec3<V>& local, int octaves, const V& footprint = V(T(0))) const {
        return ring(local, octaves, footprint).s;
    }

    /// The sawtooth blend b in [0, 1): 0 is dark wood, towards 1 light wood; with a footprint,
    /// its mean over the footprint.
    template <class V = T>
    V blend_weight(const Vec3<V>& local, int octaves, const V& footprint = V(T(0))) const {
        const Ring<V> at = ring(local, octaves, footprint);
        const V point = at.s - lane_floor(at.s);
        if (all(at.span < T(min_filtered_span))) return point;
        // ∫₀ˢ frac = (⌊s⌋ + frac(s)²) / 2: the box average over [s − span/2, s + span/2].
        auto integral = [](const V& s) {
            const V whole = lane_floor(s), part = s - whole;
            return T(0.5) * (whole + part * part);
        };
        const V half = T(0.5) * at.span;
        const V mean = (integral(at.s + half) - integral(at.s - half)) / select(at.span > T(0), at.span, V(T(1)));
        return select(at.span < T(min_filtered_span), point, mean);
    }

    template <class V = T>
    LightingProperties<V> properties(const SurfacePoint<V>& p, const MaterialOptions& o) const {
        const V footprint = o.texture_filter ? p.footprint : V(T(0));
        return blend(splat<V>(dark_), splat<V>(light_), blend_weight(p.local, o.noise_octaves, footprint));
    }

    const WoodParameters<T>& parameters() const { return params_; }

private:
    /// Below this span of s (a twentieth of a ring) the sawtooth is point-sampled.
    static constexpr T min_filtered_span = T(0.05);

    template <class V>
    struct Ring {
        V s;     ///< the ring coordinate
        V span;  ///< how much s changes across the footprint (0 for a point)
    };

    template <class V>
    Ring<V> ring(const Vec3<V>& local, int octaves, const V& footprint) const {
        V r = lane_sqrt(local.x * local.x + local.y * local.y);
        if (params_.grain_amplitude > T(0)) {
            const Fractal<T> fractal{octaves, T(2), T(0.5)};
            const Vec3<V> grain_point = local * params_.grain_frequency;
            r += params_.grain_amplitude * turbulence(noise_, grain_point, fractal, footprint * params_.grain_frequency);
        }
        const V r_to_p = lane_pow(r, V(params_.ring_exponent));
        const V base = params_.ring_constant * r_to_p;
        // ds/dr = c·p·r^(p−1) (the jitter's slope is below 1 and left out), so the footprint
        // spans |ds/dr|·footprint of s.
        const V slope = params_.ring_constant * params_.ring_exponent * r_to_p / select(r > T(0), r, V(T(1)));
        return {base + params_.year_jitter * noise_(base + T(0.5)), select(r > T(0), slope * footprint, V(T(0)))};
    }

    LightingProperties<T> dark_, light_;
    WoodParameters<T> params_;
    PerlinNoise<T> noise_;
};

}  // namespace whitted
