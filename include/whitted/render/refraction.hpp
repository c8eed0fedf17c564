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

template <class T>
struct Refracted {
    Vec3<T> direction{};     ///< unit transmitted direction (undefined under total internal reflection)
    T cos_incident = 0;      ///< cos θ1
    T cos_transmitted = 0;   ///< cos θ2
    bool total_internal = false;
};

/// `incident` and `facing_normal` unit length, facing_normal·incident <= 0.
template <class T>
Refracted<T> refract(const Vec3<T>& incident, const Vec3<T>& facing_normal, T eta_from, T eta_to) {
    using std::fma;
    using std::sqrt;
    Refracted<T> r;
    const T eta = eta_from / eta_to;
    const T cos_i = std::fmin(T(1), -dot(facing_normal, incident));
    r.cos_incident = cos_i;
    // sin² θ1 from the cross product rather than 1 − cos²: near normal incidence 1 − cos θ1
    // cancels, and that is where the critical angle of a dense medium lies (0.057° for η = 1000).
    const T sin2_i = std::fmin(T(1), length_squared(cross(facing_normal, incident)));
    const T k = fma(-eta * eta, sin2_i, T(1));
    if (!(k >= T(0))) {
        r.total_internal = true;
        return r;
    }
    const T cos_t = sqrt(k);
    r.cos_transmitted = cos_t;
    r.direction = normalize(incident * eta + facing_normal * (eta * cos_i - cos_t));
    return r;
}

/// Fraction of the light that a boundary reflects (1 under total internal reflection).
template <class T>
T fresnel_reflectance(FresnelModel model, const Refracted<T>& r, T eta_from, T eta_to) {
    if (r.total_internal) return T(1);
    switch (model) {
        case FresnelModel::none: return T(0);
        case FresnelModel::schlick: {
            const T r0 = (eta_from - eta_to) / (eta_from + eta_to);
            // Use the angle on the optically thinner side, so the approximation has no kink at
            // the critical angle.
            const T c = T(1) - (eta_from <= eta_to ? r.cos_incident : r.cos_transmitted);
            const T c2 = c * c;
            return r0 * r0 + (T(1) - r0 * r0) * c2 * c2 * c;
        }
        case FresnelModel::exact: {
            const T ci = r.cos_incident, ct = r.cos_transmitted;
            const T rs = (eta_from * ci - eta_to * ct) / (eta_from * ci + eta_to * ct);
            const T rp = (eta_from * ct - eta_to * ci) / (eta_from * ct + eta_to * ci);
            return (rs * rs + rp * rp) / T(2);
        }
    }
    return T(0);
}

}  // namespace whitted
