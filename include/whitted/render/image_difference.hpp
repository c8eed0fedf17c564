#pragma once
// How far one image is from another: the largest, mean and root-mean-square per-channel
// difference, and how many pixels differ by more than a threshold. Tests compare renders with
// it, the trade-off study scores settings with it.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>

#include "image.hpp"

namespace whitted {

struct ImageDifference {
    double max = 0;    ///< largest difference of a channel
    double mean = 0;   ///< mean over pixels of a pixel's largest channel difference
    double rms = 0;    ///< root mean square over every channel of every pixel
    std::size_t above = 0;  ///< pixels with a channel differing by more than the threshold

    /// Peak signal-to-noise ratio in dB for values in [0, 1] (999 for identical images).
    double psnr() const { return rms > 0 ? 20 * std::log10(1.0 / rms) : 999.0; }
};

/// `a` against `b`, pixel by pixel; `threshold` for `above` (0: every pixel that differs at all).
/// Throws std::invalid_argument for images of different sizes.
inline ImageDifference difference(const Image& a, const Image& b, double threshold = 0.0) {
    if (a.width() != b.width() || a.height() != b.height())
        throw std::invalid_argument("image difference: a " + std::to_string(a.width()) + "x" + std::to_string(a.height()) +
                                    " image against a " + std::to_string(b.width()) + "x" + std::to_string(b.height()) + " one");
    ImageDifference d;
    double squares = 0;
    const std::size_t n = a.pixels().size();
    for (std::size_t i = 0; i < n; ++i) {
        const Rgb<float> x = a.pixels()[i], y = b.pixels()[i];
        const double dr = double(x.r) - double(y.r), dg = double(x.g) - double(y.g), db = double(x.b) - double(y.b);
        const double e = std::max({std::fabs(dr), std::fabs(dg), std::fabs(db)});
        d.max = std::max(d.max, e);
        d.mean += e;
        squares += dr * dr + dg * dg + db * db;
        d.above += e > threshold;
    }
    if (n > 0) {
        d.mean /= double(n);
        d.rms = std::sqrt(squares / double(3 * n));
    }
    return d;
}

}  // namespace whitted
