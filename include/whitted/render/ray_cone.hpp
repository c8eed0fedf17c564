#pragma once
// A ray's footprint as a cone (Akenine-Möller et al., "Texture Level of Detail Strategies for
// Real-Time Ray Tracing", Ray Tracing Gems, ch. 20): the width of the beam a ray stands for at
// its origin and the angle it spreads by, per lane. A camera ray starts at width 0 with the
// spread of a pixel (divided among the pixel's samples); the width grows by spread × distance;
// a curved mirror or lens bends the spread by the surface's curvature (paraxial optics):
//   reflection   γ' = γ + 2κw                       (a convex mirror, κ > 0, spreads the beam)
//   refraction   γ' = (η₁γ − (η₂ − η₁)κw) / η₂      (a convex boundary into denser glass focuses it)
// with κ the mean curvature seen from the side the ray arrives from and w the width at the hit.
// Beyond a focus the width is negative; the footprint is its magnitude. Materials filter their
// patterns over the footprint a hit gets: the width stretched by the grazing angle.

#include "../math/lanes.hpp"

namespace whitted {

template <class V>
struct RayCone {
    using T = typename Lanes<V>::Scalar;
    V width = V(T(0));   ///< at the ray's origin (signed: negative past a focus)
    V spread = V(T(0));  ///< full angle, radians

    V width_at(const V& distance) const { return width + spread * distance; }

    /// The cone of the mirror-reflected ray leaving a hit at `distance`, on a surface of
    /// curvature `curvature` as seen from the ray's side.
    RayCone reflected(const V& distance, const V& curvature) const {
        const V w = width_at(distance);
        return {w, spread + T(2) * curvature * w};
    }
    /// The cone of the transmitted ray, crossing from index `eta_from` into `eta_to`.
    RayCone refracted(const V& distance, const V& curvature, const V& eta_from, const V& eta_to) const {
        const V w = width_at(distance);
        return {w, (eta_from * spread - (eta_to - eta_from) * curvature * w) / eta_to};
    }
};

/// Spread of a camera ray: the angle a pixel of a picture `height` pixels tall subtends in a
/// vertical field of view `vertical_fov`, shared among `samples` samples per pixel (each sample
/// stands for 1/samples of the pixel's area).
template <class T>
T pixel_spread(T vertical_fov, int height, int samples) {
    using std::sqrt;
    using std::tan;
    return T(2) * tan(vertical_fov / T(2)) / T(height) / sqrt(T(samples));
}

/// Width of the surface a cone of width `width` covers where it meets a surface at cos θ =
/// `cos_incidence` to the normal: stretched along the grazing direction, up to a limit.
template <class V>
V surface_footprint(const V& width, const V& cos_incidence) {
    using T = typename Lanes<V>::Scalar;
    constexpr T min_cos = T(0.02);  // beyond ~89°: the footprint is 50 widths, and all is averaged
    const V c = lane_abs(cos_incidence);
    return lane_abs(width) / lane_sqrt(select(c > min_cos, c, V(min_cos)));
}

}  // namespace whitted
