#pragma once
// Fixed-size vectors of N lanes as plain arrays, with the operators of GCC's and Clang's vector
// extensions: what the portable lane backend builds on where the compiler has no vector
// extensions (MSVC), or everywhere when WHITTED_LANES_ARRAY_VECTORS is defined. Every operation
// is a loop over the lanes, left to the optimiser's vectoriser.

#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "attributes.hpp"

namespace whitted::lane_backend {

template <class T, int N>
struct ArrayVector {
    using value_type = T;
    using Signed = std::conditional_t<sizeof(T) == 8, std::int64_t,
                                      std::conditional_t<sizeof(T) == 4, std::int32_t, std::int16_t>>;
    using Comparison = ArrayVector<Signed, N>;

    alignas(sizeof(T) * N) T lanes[N];

    WHITTED_LANE_INLINE T operator[](int i) const { return lanes[i]; }
    WHITTED_LANE_INLINE T& operator[](int i) { return lanes[i]; }

    template <class F>
    WHITTED_LANE_INLINE static ArrayVector of(F&& value_of_lane) {
        ArrayVector v;
        for (int i = 0; i < N; ++i) v.lanes[i] = T(value_of_lane(i));
        return v;
    }
    WHITTED_LANE_INLINE static ArrayVector splat(T x) {
        return of([&](int) { return x; });
    }

    WHITTED_LANE_INLINE ArrayVector operator-() const { return of([&](int i) { return -lanes[i]; }); }
    WHITTED_LANE_INLINE ArrayVector operator~() const { return of([&](int i) { return ~lanes[i]; }); }
#define WHITTED_ARRAY_VECTOR_BINARY(op)                                                              \
    WHITTED_LANE_INLINE friend ArrayVector operator op(const ArrayVector& a, const ArrayVector& b) { \
        return of([&](int i) { return a.lanes[i] op b.lanes[i]; });                                  \
    }
    WHITTED_ARRAY_VECTOR_BINARY(+)
    WHITTED_ARRAY_VECTOR_BINARY(-)
    WHITTED_ARRAY_VECTOR_BINARY(*)
    WHITTED_ARRAY_VECTOR_BINARY(/)
    WHITTED_ARRAY_VECTOR_BINARY(&)
    WHITTED_ARRAY_VECTOR_BINARY(|)
    WHITTED_ARRAY_VECTOR_BINARY(^)
#undef WHITTED_ARRAY_VECTOR_BINARY
    WHITTED_LANE_INLINE friend ArrayVector operator<<(const ArrayVector& a, int count) {
        return of([&](int i) { return a.lanes[i] << count; });
    }
    WHITTED_LANE_INLINE friend ArrayVector operator>>(const ArrayVector& a, int count) {
        return of([&](int i) { return a.lanes[i] >> count; });
    }
    /// All bits set in the lanes where the comparison holds, as the vector extensions give.
#define WHITTED_ARRAY_VECTOR_COMPARISON(op)                                                              \
    WHITTED_LANE_INLINE friend Comparison operator op(const ArrayVector& a, const ArrayVector& b) {      \
        return Comparison::of([&](int i) { return a.lanes[i] op b.lanes[i] ? Signed(-1) : Signed(0); }); \
    }
    WHITTED_ARRAY_VECTOR_COMPARISON(<)
    WHITTED_ARRAY_VECTOR_COMPARISON(<=)
    WHITTED_ARRAY_VECTOR_COMPARISON(>)
    WHITTED_ARRAY_VECTOR_COMPARISON(>=)
    WHITTED_ARRAY_VECTOR_COMPARISON(==)
    WHITTED_ARRAY_VECTOR_COMPARISON(!=)
#undef WHITTED_ARRAY_VECTOR_COMPARISON
};

}  // namespace whitted::lane_backend
