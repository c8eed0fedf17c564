#pragma once
// What a ray query on a shape returns.
//
// Every shape describes where a line is inside it as a sorted list of closed parameter
// intervals (spans). CSG combines those lists (Roth's ray casting), and the nearest hit is the
// first span boundary in (0, tmax]. Each boundary remembers which of the solid's surfaces it
// lies on, so the normal is computed once, for the hit that wins, from that surface alone.

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "../math/lanes.hpp"
#include "../math/scalar.hpp"

namespace whitted {

/// Index of one surface of a (possibly composite) shape: CSG numbers the surfaces of its first
/// operand first; a triangle mesh's surfaces are its triangles.
using SurfaceId = std::uint32_t;

/// The boundary at ±∞ of an unbounded span lies on no surface. Packets hold surfaces as exact
/// reals, so every id, this one included, stays below 2^24 (float's exact integers).
inline constexpr SurfaceId no_surface = (SurfaceId(1) << 24) - 1;

template <class T>
struct Boundary {
    T t;
    SurfaceId surface;
};

template <class T>
struct Span {
    Boundary<T> enter;
    Boundary<T> exit;
};

/// At most N spans, sorted and disjoint. N is known from the shape's type, so no query
/// allocates.
template <class T, std::size_t N>
struct SpanList {
    std::array<Span<T>, N> spans{};
    std::size_t count = 0;

    constexpr void push(const Span<T>& s) { spans[count++] = s; }
    constexpr bool empty() const { return count == 0; }
    constexpr const Span<T>* begin() const { return spans.data(); }
    constexpr const Span<T>* end() const { return spans.data() + count; }
};

/// One span of a ray (V = float, double) or of each lane of a packet (V = Packet<T>): the closed
/// interval [enter, exit], the surfaces of its ends as exact reals (no_surface at ±∞). A lane
/// with no span holds enter = +∞, exit = −∞, so that !(enter <= exit) says "empty" and min/max
/// combinations need no special case. Convex shapes (one span at most) describe themselves this
/// way once, for both widths.
template <class V>
struct LaneSpan {
    V enter, exit;
    V enter_surface, exit_surface;
};

template <class V>
constexpr LaneSpan<V> empty_lane_span() {
    using T = ScalarOf<V>;
    return {V(infinity<T>()), V(-infinity<T>()), V(T(no_surface)), V(T(no_surface))};
}

/// A scalar lane span as the span list the CSG code combines.
template <class T>
constexpr SpanList<T, 1> to_span_list(const LaneSpan<T>& s) {
    SpanList<T, 1> list;
    if (s.enter <= s.exit) list.push({{s.enter, SurfaceId(s.enter_surface)}, {s.exit, SurfaceId(s.exit_surface)}});
    return list;
}

/// The nearest ray–surface hit: `t` is +∞ when there is none.
template <class T>
struct ShapeHit {
    T t = infinity<T>();
    SurfaceId surface = no_surface;

    constexpr bool hit() const { return t < infinity<T>(); }
};

/// The nearest hit along each lane's ray: `t` = +∞ where there is none; the surface is a SurfaceId
/// held as an exact real, so that it shares the ray lanes' masks.
template <class V>
struct LaneHit {
    V t;
    V surface;
};

/// One ray's LaneHit as a ShapeHit (no surface where nothing was hit): the scalar interface of
/// a shape whose ray test is written once, for every lane type.
template <class T>
constexpr ShapeHit<T> to_shape_hit(const LaneHit<T>& h) {
    return h.t < infinity<T>() ? ShapeHit<T>{h.t, SurfaceId(h.surface)} : ShapeHit<T>{};
}

/// First boundary with 0 < t <= tmax. NaN boundaries compare false and are never returned.
template <class T, std::size_t N>
constexpr ShapeHit<T> first_hit(const SpanList<T, N>& list, T tmax) {
    for (const Span<T>& s : list) {
        if (s.enter.t > T(0) && s.enter.t <= tmax) return {s.enter.t, s.enter.surface};
        if (s.exit.t > T(0) && s.exit.t <= tmax) return {s.exit.t, s.exit.surface};
        if (s.exit.t > tmax) break;
    }
    return {};
}

}  // namespace whitted
