#pragma once
// Which lanes a build of a program renders with, for --version and the tests that compare builds.

#include <string>

#include <whitted/math/lanes.hpp>

namespace whitted::cli {

/// The x86-64 level the program was built for (a package's builds, chosen at start-up by the
/// launcher), "native" (-march=native) or "default" (the compiler's own target), then the lane
/// backend and the width of a float packet: "x86-64-v3 (std::experimental::simd, 8 float lanes)".
inline std::string lanes_description() {
#if defined(WHITTED_PROGRAM_LANES)
    std::string level = WHITTED_PROGRAM_LANES;
#else
    std::string level = "default";
#endif
    return level + " (" + lane_backend_name + ", " + std::to_string(Lanes<Packet<float>>::size) + " float lanes)";
}

}  // namespace whitted::cli
