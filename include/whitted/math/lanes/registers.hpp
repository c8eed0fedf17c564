#pragma once
// What the instruction-set headers (x86.hpp, neon.hpp) share: whether one of their operations
// exists for the register that holds `Bytes` bytes of T on this target. Each header declares a
// deleted template for every operation, which the overloads for the registers it has take
// precedence over; an operation that resolves to the deleted form does not exist here.

namespace whitted::lane_registers {

/// Whether `operation` (a generic lambda whose return type names the call, so that a deleted or
/// missing overload removes it) takes RegisterOf's register, if there is one.
template <class RegisterOf, class Operation>
constexpr bool supports(Operation operation) {
    // A requires-expression, not std::is_invocable: GCC drops a register type's attributes
    // (may_alias) from a template argument, with a warning.
    if constexpr (!RegisterOf::exists) return false;
    else return requires(typename RegisterOf::type r) { operation(r); };
}

}  // namespace whitted::lane_registers
