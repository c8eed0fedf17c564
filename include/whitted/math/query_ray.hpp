#pragma once
// The ray a scene query works on, for one ray (V = T) or a packet of rays (V = Packet<T>).
//
// Shapes square the direction (a = d·d), so a very long or very short one would overflow or
// underflow, and Embree rejects directions beyond about 1.8e18. A direction whose largest
// component lies outside [2⁻¹⁶, 2¹⁶] is therefore scaled by a power of two into [1, 2), and
// distances are scaled back: both scalings are exact, and every shape's arithmetic is
// homogeneous in d, so a direction inside the range gives bit for bit the answer it gave before,
// and one outside it gives the answer its rescaled twin gives. Such directions are rare (no
// camera, reflected or refracted ray has one), so a packet rescales only the lanes that need it,
// one at a time, by the same scalar arithmetic.

#include <array>
#include <cmath>
#include <memory>

#include "lanes.hpp"
#include "ray.hpp"
#include "vec3_lanes.hpp"

namespace whitted {

template <class V>
class QueryRay {
    using T = ScalarOf<V>;
    static constexpr int width = Lanes<V>::size;

public:
    /// The query of the caller's ray, on the lanes `active` of a packet. The caller's ray must
    /// outlive the query (the query refers to it unless a lane was rescaled).
    WHITTED_LANE_INLINE explicit QueryRay(const Ray<V>& caller, const MaskOf<V>& active = MaskOf<V>(true))
        : caller_(&caller), valid_(active && valid_lanes(caller)) {
        const V largest = max_abs(caller.direction);  // the same as valid_lanes's, computed once after inlining
        const MaskOf<V> out_of_range = valid_ && (largest < T(0x1p-16) || largest > T(0x1p16));
        if (any(out_of_range)) rescale(out_of_range, largest);
    }
    QueryRay(Ray<V>&&, const MaskOf<V>& = MaskOf<V>(true)) = delete;  // it would refer to a temporary
    QueryRay(const QueryRay&) = delete;  // may refer to its own copy of the ray
    QueryRay& operator=(const QueryRay&) = delete;

    /// Which lanes hold a valid ray (the scalar: whether it is valid).
    const MaskOf<V>& valid() const { return valid_; }
    const Ray<V>& ray() const { return rescaled_ ? scaled_ : *caller_; }

    /// A caller's distance in the query ray's parameter (+∞ stays +∞; overflow gives +∞, which
    /// only widens a bound that `to_caller` checks again).
    V to_query(const V& t) const { return rescaled_ ? each_lane(t, 1) : t; }
    /// A query distance as the caller's; +∞ (no hit) where it does not survive the scaling
    /// within (0, tmax].
    V to_caller(const V& t, const V& tmax) const {
        const V back = rescaled_ ? each_lane(t, -1) : t;
        return select(back > T(0) && back <= tmax, back, V(infinity<T>()));
    }
    /// Whether `to_caller` can turn a distance the query found into +∞ (only when a lane was
    /// rescaled: otherwise the query's distances are the caller's).
    bool rescaled() const { return rescaled_; }

private:
    /// The rare case, out of the way of the common one.
    WHITTED_NOINLINE void rescale(const MaskOf<V>& lanes_to_scale, const V& largest) {
        rescaled_ = true;
        std::construct_at(&scaled_, *caller_);
        exponent_.fill(0);
        const auto lanes = lane_flags(lanes_to_scale);
        for (int i = 0; i < width; ++i) {
            if (!lanes[std::size_t(i)]) continue;
            const int e = std::ilogb(T(lane_value(largest, i)));
            exponent_[std::size_t(i)] = e;
            if constexpr (is_packet_v<V>) set_lane(scaled_.direction, i, scaled(lane(caller_->direction, i), -e));
            else scaled_.direction = scaled(caller_->direction, -e);
        }
    }
    static Vec3<T> scaled(const Vec3<T>& v, int e) { return {std::ldexp(v.x, e), std::ldexp(v.y, e), std::ldexp(v.z, e)}; }
    /// t with each lane scaled by 2^(sign·exponent).
    V each_lane(V t, int sign) const {
        for (int i = 0; i < width; ++i) {
            const int e = exponent_[std::size_t(i)];
            if (e != 0) set_lane_value(t, i, std::ldexp(T(lane_value(t, i)), sign * e));
        }
        return t;
    }

    const Ray<V>* caller_;
    MaskOf<V> valid_ = MaskOf<V>(false);
    bool rescaled_ = false;
    // Written only when a lane is rescaled (left uninitialised otherwise: nothing reads them).
    union {
        Ray<V> scaled_;
    };
    std::array<int, std::size_t(width)> exponent_;
};

}  // namespace whitted
