#pragma once
// A scalar field over the object's frame mapped through a piecewise-linear map onto lighting
// properties. The marble floor is one instance: a sine of one coordinate, perturbed by
// turbulence, mapped onto white stone and dark veins.

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "material.hpp"
#include "noise.hpp"

namespace whitted {

/// Knots (value, properties) with increasing values; between two knots the properties blend
/// linearly, outside the first and last knot they are held constant.
template <class T>
class PiecewiseLinearMap {
public:
    struct Knot {
        T value;
        LightingProperties<T> properties;
    };

    explicit PiecewiseLinearMap(std::vector<Knot> knots) : knots_(std::move(knots)) {
        if (knots_.empty()) throw std::invalid_argument("whitted::PiecewiseLinearMap: needs at least one knot");
        for (std::size_t i = 0; i < knots_.size(); ++i) {
            using std::isfinite;
            if (!isfinite(knots_[i].value))
                throw std::invalid_argument("whitted::PiecewiseLinearMap: knot value is not finite");
            if (i > 0 && !(knots_[i].value > knots_[i - 1].value))
                throw std::invalid_argument("whitted::PiecewiseLinearMap: knot values must increase strictly");
            validate(knots_[i].properties, "whitted::PiecewiseLinearMap knot");
        }
    }

    LightingProperties<T> operator()(T v) const {
        if (!(v > knots_.front().value)) return knots_.front().properties;  // NaN lands here too
        if (!(v < knots_.back().value)) return knots_.back().properties;
        std::size_t i = 1;
        while (knots_[i].value < v) ++i;  // few knots: a linear scan beats a binary search
        const Knot& lo = knots_[i - 1];
        const Knot& hi = knots_[i];
        return blend(lo.properties, hi.properties, (v - lo.value) / (hi.value - lo.value));
    }

    /// The same map over a packet of values: every segment is blended and the one each lane
    /// falls in kept, which gives the scalar result lane for lane.
    template <class V>
        requires is_packet_v<V>
    LightingProperties<V> operator()(const V& v) const {
        LightingProperties<V> result = splat<V>(knots_.front().properties);
        for (std::size_t i = 1; i < knots_.size(); ++i) {
            const Knot& lo = knots_[i - 1];
            const Knot& hi = knots_[i];
            const auto inside = v > lo.value;
            if (none(inside)) break;  // knots increase: no lane lies further on
            // Lanes beyond this segment are set by a later one: skip it when none is in it.
            if (none(inside && !(v > hi.value))) continue;
            const V weight = (v - lo.value) / (hi.value - lo.value);
            result = select(inside, blend(splat<V>(lo.properties), splat<V>(hi.properties), weight), result);
        }
        return select(!(v < knots_.back().value) && (v == v), splat<V>(knots_.back().properties), result);
    }

    const std::vector<Knot>& knots() const { return knots_; }

private:
    std::vector<Knot> knots_;
};

template <class T>
struct MarbleField;

template <class F, class T>
concept ScalarField = requires(const F& f, const SurfacePoint<T>& p, const MaterialOptions& o) {
    { f(p, o) } -> std::convertible_to<T>;
};

template <class T, ScalarField<T> Field>
class MaterialMap {
public:
    using Scalar = T;
    static std::string type_name() {
        if constexpr (std::is_same_v<Field, MarbleField<T>>) return "Marble";
        else return "MaterialMap";
    }

    MaterialMap(Field field, PiecewiseLinearMap<T> map) : field_(std::move(field)), map_(std::move(map)) {}

    LightingProperties<T> properties(const SurfacePoint<T>& p, const MaterialOptions& o) const {
        return map_(T(field_(p, o)));
    }
    /// The same for a packet of points (V), when the field can evaluate one.
    template <class V>
        requires(is_packet_v<V> && requires(const Field& f, const SurfacePoint<V>& p, const MaterialOptions& o) {
                    { f(p, o) } -> std::same_as<V>;
                })
    LightingProperties<V> properties(const SurfacePoint<V>& p, const MaterialOptions& o) const {
        return map_(field_(p, o));
    }

    const Field& field() const { return field_; }
    const PiecewiseLinearMap<T>& map() const { return map_; }

private:
    Field field_;
    PiecewiseLinearMap<T> map_;
};

/// Marble veins: 0.5 + 0.5·sin(frequency·(p·direction) + distortion·turbulence(p·scale)),
/// a value in [0, 1] whose level lines are bands along `direction` bent by turbulence. Filtered,
/// the turbulence fades its octaves at the footprint's limit and the sine's swing shrinks
/// towards its mean 0.5 as the bands' phase changes by more than about π across the footprint.
template <class T>
struct MarbleField {
    Vec3<T> direction{1, 0, 0};
    T frequency = T(1.6);      ///< radians per unit along `direction`: band spacing 2π/frequency
    T distortion = T(3);       ///< how far turbulence bends the bands
    T noise_scale = T(0.45);   ///< noise frequency in the object's frame
    T gain = T(0.5);
    PerlinNoise<T> noise{1};

    /// The bands keep their full swing while their phase changes by less than this across the
    /// footprint, and are averaged away (to 0.5) from band_fade_end on.
    static constexpr T band_fade_start = T(1.5), band_fade_end = T(7);

    /// V is T or a packet of T.
    template <class V>
    V operator()(const SurfacePoint<V>& p, const MaterialOptions& o) const {
        const Fractal<T> fractal{o.noise_octaves, T(2), gain};
        if (!o.texture_filter) {
            const V turb = turbulence(noise, p.local * noise_scale, fractal);
            return T(0.5) + T(0.5) * lane_sin(frequency * dot(p.local, Vec3<V>(direction)) + distortion * turb);
        }
        const V turb = turbulence(noise, p.local * noise_scale, fractal, p.footprint * noise_scale);
        // The phase's rate: the bands' own, plus the turbulence's first octave bending them.
        const V phase_change = p.footprint * (frequency + distortion * noise_scale);
        const V swing = T(1) - lane_clamp01((phase_change - T(band_fade_start)) * T(1 / (band_fade_end - band_fade_start)));
        return T(0.5) + T(0.5) * swing * lane_sin(frequency * dot(p.local, Vec3<V>(direction)) + distortion * turb);
    }
};

template <class T>
using Marble = MaterialMap<T, MarbleField<T>>;

}  // namespace whitted
