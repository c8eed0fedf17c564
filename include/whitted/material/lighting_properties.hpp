#pragma once
// What a material says about one surface point: the Phong coefficients the integrator needs.

#include <cmath>
#include <stdexcept>
#include <string>

#include "../math/lanes.hpp"
#include "rgb.hpp"

namespace whitted {

/// T is a scalar, or a packet of one value per lane.
template <class T>
struct LightingProperties {
    using S = typename Lanes<T>::Scalar;
    Rgb<T> ambient{T(S(0.1))};
    Rgb<T> diffuse{T(S(0.7))};
    Rgb<T> specular{T(S(0.3))};
    T shininess = T(32);     ///< Phong exponent
    T reflectivity = T(0);   ///< weight of the mirror-reflected ray
    Rgb<T> transparency{T(0)};  ///< per-channel weight of the transmitted ray (tinted glass)
    T index_of_refraction = T(1);

    friend bool operator==(const LightingProperties&, const LightingProperties&) = default;
};

/// The property set `weight` of the way from `a` to `b` (weight 0 gives a, 1 gives b).
/// Every coefficient blends linearly, the Phong exponent included, so a blend of two glossy
/// surfaces stays between them.
template <class T>
WHITTED_LANE_INLINE constexpr LightingProperties<T> blend(const LightingProperties<T>& a, const LightingProperties<T>& b, T weight) {
    return {lerp(a.ambient, b.ambient, weight), lerp(a.diffuse, b.diffuse, weight),
            lerp(a.specular, b.specular, weight), lerp(a.shininess, b.shininess, weight),
            lerp(a.reflectivity, b.reflectivity, weight), lerp(a.transparency, b.transparency, weight),
            lerp(a.index_of_refraction, b.index_of_refraction, weight)};
}

/// The same properties as another scalar type, or in every lane of a packet (V).
template <class V, class T>
WHITTED_LANE_INLINE LightingProperties<V> splat(const LightingProperties<T>& p) {
    return {Rgb<V>(p.ambient), Rgb<V>(p.diffuse), Rgb<V>(p.specular), V(p.shininess),
            V(p.reflectivity), Rgb<V>(p.transparency), V(p.index_of_refraction)};
}

/// One lane of packet properties set from scalar ones (materials without a packet version).
template <class P>
void set_lane(LightingProperties<P>& p, int i, const LightingProperties<ScalarOf<P>>& s) {
    set_lane(p.ambient, i, s.ambient);
    set_lane(p.diffuse, i, s.diffuse);
    set_lane(p.specular, i, s.specular);
    p.shininess[i] = s.shininess;
    p.reflectivity[i] = s.reflectivity;
    set_lane(p.transparency, i, s.transparency);
    p.index_of_refraction[i] = s.index_of_refraction;
}

/// Lane-wise m ? a : b.
template <class P>
WHITTED_LANE_INLINE LightingProperties<P> select(const MaskOf<P>& m, const LightingProperties<P>& a, const LightingProperties<P>& b)
    requires is_packet_v<P>
{
    return {select(m, a.ambient, b.ambient),
            select(m, a.diffuse, b.diffuse),
            select(m, a.specular, b.specular),
            select(m, a.shininess, b.shininess),
            select(m, a.reflectivity, b.reflectivity),
            select(m, a.transparency, b.transparency),
            select(m, a.index_of_refraction, b.index_of_refraction)};
}

/// Throws std::invalid_argument naming the first bad coefficient; `who` names the material.
/// A material type that cannot transmit light must not be given a non-zero transparency: the
/// integrator compiles its transmission path out for such types.
template <class T>
void validate(const LightingProperties<T>& p, const char* who, bool may_transmit = false) {
    auto fail = [&](const char* what) {
        throw std::invalid_argument(std::string(who) + ": " + what);
    };
    auto colour_ok = [](const Rgb<T>& c) { return is_finite(c) && c.r >= 0 && c.g >= 0 && c.b >= 0; };
    using std::isfinite;
    if (!colour_ok(p.ambient)) fail("ambient colour must be finite and non-negative");
    if (!colour_ok(p.diffuse)) fail("diffuse colour must be finite and non-negative");
    if (!colour_ok(p.specular)) fail("specular colour must be finite and non-negative");
    if (!(p.shininess >= T(0)) || !isfinite(p.shininess)) fail("shininess must be finite and non-negative");
    if (!(p.reflectivity >= T(0) && p.reflectivity <= T(1))) fail("reflectivity must lie in [0, 1]");
    auto unit = [](T x) { return x >= T(0) && x <= T(1); };
    if (!(unit(p.transparency.r) && unit(p.transparency.g) && unit(p.transparency.b)))
        fail("transparency must lie in [0, 1] per channel");
    // The reflected and transmitted weights split reflectivity + transparency (the Fresnel
    // models move weight between them, never add any); above 1 a ray trapped by total internal
    // reflection would gain energy at every bounce.
    if (!(p.reflectivity + max_channel(p.transparency) <= T(1)))
        fail("reflectivity + transparency must not exceed 1 in any channel");
    if (!may_transmit && max_channel(p.transparency) > T(0))
        fail("transparency is non-zero but this material type is opaque (use a transmissive type, e.g. GlassMaterial)");
    if (!(p.index_of_refraction >= T(1e-3)) || !isfinite(p.index_of_refraction))
        fail("index_of_refraction must be positive and finite");
}

}  // namespace whitted
