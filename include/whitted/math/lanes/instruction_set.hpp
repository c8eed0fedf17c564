#pragma once
// The instruction set this target's packets can call directly, as one namespace, `isa`: x86.hpp's
// on x86, neon.hpp's on AArch64 (x86.hpp's elsewhere, where it has no register and so no
// operation). The lane backends ask here whether an operation exists for the register that holds
// a packet's lanes, call it where it does, and fall back to portable code where not.
//
// Each instruction-set header declares a deleted template for every operation, which the
// overloads for the registers it has take precedence over: an operation that resolves to the
// deleted form does not exist here.

#include <cstddef>

#include "neon.hpp"
#include "x86.hpp"

namespace whitted {

#if WHITTED_NEON
namespace isa = neon;
#else
namespace isa = x86;
#endif

namespace lane_registers {

/// The bytes of a packet's lanes (the size of the register that would hold them).
template <class P>
inline constexpr std::size_t bytes_of = sizeof(typename P::value_type) * std::size_t(P::size());

/// The register of `Bytes` bytes of T; `exists` false if the target has none.
template <class T, std::size_t Bytes>
using RegisterOf = isa::RegisterOf<T, Bytes>;

/// Whether `operation` (a generic lambda whose return type names the call, so that a deleted or
/// missing overload removes it) takes RegisterOf's register, if there is one.
template <class Register, class Operation>
constexpr bool supports(Operation operation) {
    // A requires-expression, not std::is_invocable: GCC drops a register type's attributes
    // (may_alias) from a template argument, with a warning.
    if constexpr (!Register::exists) return false;
    else return requires(typename Register::type r) { operation(r); };
}

/// Whether a fused multiply-add, a square root, a floor, the gathering of sign bits into an
/// integer, or any/all of a mask's lanes is one instruction for `Bytes` bytes of T.
template <class T, std::size_t Bytes>
inline constexpr bool has_fma =
    supports<RegisterOf<T, Bytes>>([](auto r) -> decltype(isa::fma(r, r, r)) { return isa::fma(r, r, r); });
template <class T, std::size_t Bytes>
inline constexpr bool has_sqrt = supports<RegisterOf<T, Bytes>>([](auto r) -> decltype(isa::sqrt(r)) { return isa::sqrt(r); });
template <class T, std::size_t Bytes>
inline constexpr bool has_floor = supports<RegisterOf<T, Bytes>>([](auto r) -> decltype(isa::floor(r)) { return isa::floor(r); });
template <class T, std::size_t Bytes>
inline constexpr bool has_sign_bits =
    supports<RegisterOf<T, Bytes>>([](auto r) -> decltype(isa::sign_bits(r)) { return isa::sign_bits(r); });
template <class T, std::size_t Bytes>
inline constexpr bool has_mask_reduction = supports<RegisterOf<T, Bytes>>(
    [](auto r) -> decltype(isa::any_set(r) && isa::all_set(r)) { return isa::any_set(r) && isa::all_set(r); });

}  // namespace lane_registers
}  // namespace whitted
