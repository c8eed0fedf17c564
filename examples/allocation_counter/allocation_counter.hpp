#pragma once
// A count of the program's heap allocations through operator new, for the tests and the viewer
// that show a frame allocates nothing. Linking `whitted_allocation_counter` replaces the global
// operator new (so it is left out of sanitizer builds, which replace it themselves).

#include <cstdint>

namespace whitted::diagnostics {

/// Calls of any global operator new since the program started.
std::uint64_t heap_allocations();

}  // namespace whitted::diagnostics
