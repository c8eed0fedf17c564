#pragma once
// Lanes read as their bits, shared by lanes.hpp and the backends.

#include <cstring>

#include "attributes.hpp"

namespace whitted::lane_backend {

/// The bits of one value (a packet, a vector, a register) read as another of the same size.
/// std::memcpy rather than std::bit_cast, which wants trivially copyable types, which
/// std::experimental's fixed-size packets are not; the optimiser makes either a register move.
template <class To, class From>
WHITTED_LANE_INLINE To bits_as(const From& from) {
    static_assert(sizeof(To) == sizeof(From));
    To to;
    std::memcpy(static_cast<void*>(&to), static_cast<const void*>(&from), sizeof(To));
    return to;
}

/// `magnitude` with the sign bit of `sign`, lane by lane, through Bits, the packet of unsigned
/// integers of the lanes' size.
template <class Bits, class V>
WHITTED_LANE_INLINE V copysign_by_bits(const V& magnitude, const V& sign) {
    using Word = typename Bits::value_type;
    const Bits sign_bit(Word(Word(1) << (8 * sizeof(Word) - 1)));
    return bits_as<V>((bits_as<Bits>(magnitude) & ~sign_bit) | (bits_as<Bits>(sign) & sign_bit));
}

}  // namespace whitted::lane_backend
