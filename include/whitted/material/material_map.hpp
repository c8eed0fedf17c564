#pragma once
// A scalar field over the object's frame mapped through a piecewise-linear map onto lighting
// properties. The marble floor is one instance: a sine of one coordinate, perturbed by
// turbulence, mapped onto white stone and dark veins.

#include <algorithm>
#include <cmath>
#include <numbers>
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
        for (std::size_t i = 1; i < knots_.size(); ++i) flat_.push_back(knots_[i - 1].properties == knots_[i].properties);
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
            // A segment between equal knots (the marble's white stone) blends to its knot exactly
            // (a + (a − a)·w = a): nothing to blend.
            if (flat_[i - 1]) {
                result = select(inside, splat<V>(lo.properties), result);
                continue;
            }
            const V weight = (v - lo.value) / (hi.value - lo.value);
            result = select(inside, blend(splat<V>(lo.properties), splat<V>(hi.properties), weight), result);
        }
        return select(!(v < knots_.back().value) && (v == v), splat<V>(knots_.back().properties), result);
    }

    const std::vector<Knot>& knots() const { return knots_; }

private:
    std::vector<Knot> knots_;
    std::vector<bool> flat_;  ///< segment i (knots i and i + 1) joins equal properties
};

template <class T>
struct MarbleField;

template <class F, class T>
concept ScalarField = requires(const F& f, const SurfacePoint<T>& p, const MaterialOptions& o) {
    { f(p, o) } -> std::convertible_to<T>;
};

/// What a filtered field knows of its value over a footprint: the value at the point and the
/// share of the point's deviation from the field's average that survives (1 unfiltered, 0 when
/// the footprint spans so many bands that only their average remains).
template <class V>
struct FilteredValue {
    V value;
    V detail;
};

/// A field that filters itself over the footprint and can average a map over its own bands
/// (the map's properties averaged over the field's distribution of values, not the map of the
/// average value: the map is not linear, and a marble floor's far average is greyer than white).
template <class F, class T>
concept BandFilteredField = ScalarField<F, T> && requires(const F& f, const SurfacePoint<T>& p, const MaterialOptions& o,
                                                         const PiecewiseLinearMap<T>& map) {
    { f.filtered(p, o) } -> std::same_as<FilteredValue<T>>;
    { f.band_average(map) } -> std::same_as<LightingProperties<T>>;
};

template <class T, ScalarField<T> Field>
class MaterialMap {
public:
    using Scalar = T;
    static std::string type_name() {
        if constexpr (std::is_same_v<Field, MarbleField<T>>) return "Marble";
        else return "MaterialMap";
    }

    MaterialMap(Field field, PiecewiseLinearMap<T> map) : field_(std::move(field)), map_(std::move(map)) {
        if constexpr (BandFilteredField<Field, T>) band_average_ = field_.band_average(map_);
    }

    /// V is T or a packet of T (when the field can evaluate one).
    template <class V>
        requires(std::is_same_v<V, T> || (is_packet_v<V> && requires(const Field& f, const SurfacePoint<V>& p, const MaterialOptions& o) {
                                              { f(p, o) } -> std::same_as<V>;
                                          }))
    LightingProperties<V> properties(const SurfacePoint<V>& p, const MaterialOptions& o) const {
        if constexpr (BandFilteredField<Field, T>) {
            if (o.texture_filter) {
                const FilteredValue<V> f = field_.filtered(p, o);
                return faded_to_average(f.value, f.detail);
            }
        }
        return map_(V(field_(p, o)));
    }

    const Field& field() const { return field_; }
    const PiecewiseLinearMap<T>& map() const { return map_; }

private:
    /// The map at the lanes' values, blended towards the band average where detail < 1; full
    /// detail is the point sample exactly (a blend with weight 1 may round). One named result,
    /// returned in place: a conditional between it and a blend copied its 480 bytes out on
    /// every call.
    template <class V>
    LightingProperties<V> faded_to_average(const V& value, const V& detail) const {
        LightingProperties<V> point = map_(value);
        const auto faded = detail < T(1);
        if (any(faded)) point = select(faded, blend(splat<V>(band_average_), point, detail), point);
        return point;
    }

    Field field_;
    PiecewiseLinearMap<T> map_;
    LightingProperties<T> band_average_{};
};

/// Marble veins: 0.5 + 0.5·sin(frequency·(p·direction) + distortion·turbulence(p·scale)),
/// a value in [0, 1] whose level lines are bands along `direction` bent by turbulence. Filtered,
/// the turbulence fades its octaves at the footprint's limit, and the bands' detail fades to
/// the map's average over a band as their phase changes by more than about π across the
/// footprint.
template <class T>
struct MarbleField {
    Vec3<T> direction{1, 0, 0};
    T frequency = T(1.6);      ///< radians per unit along `direction`: band spacing 2π/frequency
    T distortion = T(3);       ///< how far turbulence bends the bands
    T noise_scale = T(0.45);   ///< noise frequency in the object's frame
    T gain = T(0.5);
    PerlinNoise<T> noise{1};

    /// The bands keep their full detail while their phase changes by less than this across the
    /// footprint, and are averaged away from band_fade_end on.
    static constexpr T band_fade_start = T(1), band_fade_end = T(4);

    /// The point sample. V is T or a packet of T.
    template <class V>
    V operator()(const SurfacePoint<V>& p, const MaterialOptions& o) const {
        const Fractal<T> fractal{o.noise_octaves, T(2), gain};
        const V turb = turbulence(noise, p.local * noise_scale, fractal);
        return T(0.5) + T(0.5) * lane_sin(frequency * dot(p.local, Vec3<V>(direction)) + distortion * turb);
    }

    /// The value with the turbulence filtered over the footprint, and the bands' surviving detail.
    template <class V>
    FilteredValue<V> filtered(const SurfacePoint<V>& p, const MaterialOptions& o) const {
        const Fractal<T> fractal{o.noise_octaves, T(2), gain};
        const V turb = turbulence(noise, p.local * noise_scale, fractal, p.footprint * noise_scale);
        // The phase's rate: the bands' own, plus the turbulence's first octave bending them.
        const V phase_change = p.footprint * (frequency + distortion * noise_scale);
        const V detail = T(1) - lane_clamp01((phase_change - T(band_fade_start)) * T(1 / (band_fade_end - band_fade_start)));
        return {T(0.5) + T(0.5) * lane_sin(frequency * dot(p.local, Vec3<V>(direction)) + distortion * turb), detail};
    }

    /// The map averaged over a band: over a uniformly spread phase θ, of map(½ + ½ sin θ).
    LightingProperties<T> band_average(const PiecewiseLinearMap<T>& map) const {
        constexpr int steps = 4096;  // midpoint rule over the period; the map is piecewise linear
        LightingProperties<double> mean{Rgb<double>(0), Rgb<double>(0), Rgb<double>(0), 0, 0, Rgb<double>(0), 0};
        for (int i = 0; i < steps; ++i) {
            const double theta = 2 * std::numbers::pi * (i + 0.5) / steps;
            const LightingProperties<double> v = splat<double>(map(T(0.5 + 0.5 * std::sin(theta))));
            constexpr double w = 1.0 / steps;
            mean.ambient += v.ambient * w;
            mean.diffuse += v.diffuse * w;
            mean.specular += v.specular * w;
            mean.shininess += v.shininess * w;
            mean.reflectivity += v.reflectivity * w;
            mean.transparency += v.transparency * w;
            mean.index_of_refraction += v.index_of_refraction * w;
        }
        return splat<T>(mean);
    }
};

template <class T>
using Marble = MaterialMap<T, MarbleField<T>>;

}  // namespace whitted
