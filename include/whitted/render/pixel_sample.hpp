#pragma once
// Where a pixel's samples lie.

#include <utility>

namespace whitted {

/// Position of sample i of n inside a pixel: x = (i + ½)/n and y the base-2 radical inverse of
/// i, shifted by ½/n. Every horizontal and every vertical stratum of width 1/n holds exactly one
/// sample when n is a power of two (a (0, 2)-sequence), the pattern is deterministic, and one
/// sample sits at the pixel centre.
inline std::pair<double, double> pixel_sample(unsigned i, unsigned n) {
    unsigned bits = i;
    bits = (bits << 16u) | (bits >> 16u);
    bits = ((bits & 0x00ff00ffu) << 8u) | ((bits & 0xff00ff00u) >> 8u);
    bits = ((bits & 0x0f0f0f0fu) << 4u) | ((bits & 0xf0f0f0f0u) >> 4u);
    bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xccccccccu) >> 2u);
    bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xaaaaaaaau) >> 1u);
    const double radical_inverse = double(bits) * 0x1p-32;
    const double y = radical_inverse + 0.5 / double(n);
    return {(double(i) + 0.5) / double(n), y < 1.0 ? y : y - 1.0};
}

}  // namespace whitted
