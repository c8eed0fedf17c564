#pragma once
// Snell's law and the Fresnel terms.
//
// With N the unit normal facing the incoming ray, V1 the unit incoming direction and
// η = η1/η2 the ratio of the indices on the incoming and the outgoing side:
//   cos θ1 = N·(−V1),  cos θ2 = sqrt(1 − η²(1 − cos²θ1)),
//   V2 = η·V1 + (η·cos θ1 − cos θ2)·N.
// With N facing the ray, entering and leaving an object are the same formula. When the radicand
// is negative there is no transmitted ray: total internal reflection.

#include <cmath>
#include <cstdint>
#include <string_view>

#include "../math/lanes.hpp"
#include "../math/vec3.hpp"

namespace whitted {

/// How reflected and transmitted weights are split at a dielectric boundary.
enum class FresnelModel : std::uint8_t {
    none,     ///< the lab's model: fixed reflectivity and transparency weights
    schlick,  ///< Schlick's approximation of the unpolarised reflectance
    exact,    ///< the dielectric Fresnel equations, mean of s and p polarisations
};

constexpr std::string_view to_string(FresnelModel m) {
    switch (m) {
        case FresnelModel::none: return "none";
        case FresnelModel::schlick: return "schlick";
        case FresnelModel::exact: return "exact";
    }
    return "?";
}

/// T is a scalar or a packet of one ray per lane; `total_internal` is then a lane mask.
template <class T>
struct Refracted {
    Vec3<T> direction{};       ///< unit transmitted direction (undefined under total internal reflection)
    T cos_incident = T(0);     ///< cos θ1
    T cos_transmitted = T(0);  ///< cos θ2
    MaskOf<T> total_internal = MaskOf<T>(false);
};

/// `incident` and `facing_normal` unit length, facing_normal·incident <= 0; for one ray or a
/// packet of rays (the same arithmetic in every lane).
template <class T>
WHITTED_LANE_INLINE Refracted<T> refract(const Vec3<T>& incident, const Vec3<T>& facing_normal, T eta_from, T eta_to) {
    using std::fma;
    Refracted<T> r;
    const T one(1);
    const T eta = eta_from / eta_to;
    const T cos_i = -dot(facing_normal, incident);
    r.cos_incident = select(cos_i < one, cos_i, one);
    // sin² θ1 from the cross product rather than 1 − cos²: near normal incidence 1 − cos θ1
    // cancels, and that is where the critical angle of a dense medium lies (0.057° for η = 1000).
    const T cross2 = length_squared(cross(facing_normal, incident));
    const T sin2_i = select(cross2 < one, cross2, one);
    const T k = fma(-eta * eta, sin2_i, one);
    r.total_internal = !(k >= T(0));
    if (all(r.total_internal)) return r;
    const T cos_t = lane_sqrt(select(r.total_internal, T(0), k));
    r.cos_transmitted = cos_t;
    r.direction = normalize(incident * eta + facing_normal * (eta * r.cos_incident - cos_t));
    return r;
}

/// Fraction of the light that a boundary reflects (1 under total internal reflection), per lane.
template <class T>
WHITTED_LANE_INLINE T fresnel_reflectance(FresnelModel model, const Refracted<T>& r, T eta_from, T eta_to) {
    T f(0);
    switch (model) {
        case FresnelModel::none: break;
        case FresnelModel::schlick: {
            const T r0 = (eta_from - eta_to) / (eta_from + eta_to);
            // Use the angle on the optically thinner side, so the approximation has no kink at
            // the critical angle.
            const T c = T(1) - select(eta_from <= eta_to, r.cos_incident, r.cos_transmitted);
            const T c2 = c * c;
            f = r0 * r0 + (T(1) - r0 * r0) * c2 * c2 * c;
            break;
        }
        case FresnelModel::exact: {
            const T ci = r.cos_incident, ct = r.cos_transmitted;
            const T rs = (eta_from * ci - eta_to * ct) / (eta_from * ci + eta_to * ct);
            const T rp = (eta_from * ct - eta_to * ci) / (eta_from * ct + eta_to * ci);
            f = (rs * rs + rp * rp) / T(2);
            break;
        }
    }
    return select(r.total_internal, T(1), f);
}

}  // namespace whitted
