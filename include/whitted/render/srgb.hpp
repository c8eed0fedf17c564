#pragma once
// Linear RGB to display-referred 8-bit sRGB (IEC 61966-2-1), for PNG output and the viewer.

#include <cmath>
#include <cstdint>

namespace whitted {

/// sRGB transfer function of a linear value, clamped to [0, 1]; NaN maps to 0.
inline float linear_to_srgb(float linear) {
    if (!(linear > 0.0f)) return 0.0f;
    if (linear >= 1.0f) return 1.0f;
    return linear <= 0.0031308f ? 12.92f * linear : 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
}

inline float srgb_to_linear(float encoded) {
    return encoded <= 0.04045f ? encoded / 12.92f : std::pow((encoded + 0.055f) / 1.055f, 2.4f);
}

inline std::uint8_t linear_to_srgb8(float linear) {
    return std::uint8_t(std::lround(linear_to_srgb(linear) * 255.0f));
}

}  // namespace whitted
