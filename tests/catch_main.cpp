// Catch2's main, compiled by this build's toolchain: Debian's Catch2WithMain library is built for
// the host's libstdc++ and links neither with libc++ nor for another architecture.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
