#pragma once
// What whitted-render renders beyond one whole image: a range of animation frames written to a
// numbered file pattern, a region of the picture (a render farm's share), one pixel explained.

#include <charconv>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include <whitted/render/image.hpp>

#include "options.hpp"

namespace whitted::cli {

/// Frames first, first + step, ... up to last, both ends included (as POV-Ray's and Blender's
/// ranges); frame k is the scene at time k / fps.
struct FrameRange {
    int first = 0, last = 0, step = 1;

    std::vector<int> frames() const {
        std::vector<int> all;
        for (long k = first; k <= last; k += step) all.push_back(int(k));
        return all;
    }
};

namespace frames_detail {

inline std::vector<std::string_view> split(std::string_view text, char separator) {
    std::vector<std::string_view> parts;
    for (std::size_t start = 0;;) {
        const std::size_t end = text.find(separator, start);
        parts.push_back(text.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start));
        if (end == std::string_view::npos) return parts;
        start = end + 1;
    }
}

}  // namespace frames_detail

/// "A:B" or "A:B:STEP" with A <= B, STEP >= 1, frames in [0, 10^7].
inline FrameRange parse_frame_range(std::string_view text) {
    const auto parts = frames_detail::split(text, ':');
    if (parts.size() < 2 || parts.size() > 3)
        throw UsageError("--frame-range: '" + std::string(text) + "' is not A:B or A:B:STEP");
    FrameRange range;
    range.first = parse_number<int>("--frame-range", parts[0]);
    range.last = parse_number<int>("--frame-range", parts[1]);
    if (parts.size() == 3) range.step = parse_number<int>("--frame-range", parts[2]);
    if (range.first < 0 || range.last > 10'000'000 || range.first > range.last)
        throw UsageError("--frame-range: need 0 <= A <= B <= 10000000, got '" + std::string(text) + "'");
    if (range.step < 1) throw UsageError("--frame-range: STEP must be at least 1");
    return range;
}

/// The file of frame `frame` for a pattern with one printf-style integer field: %d or %0Nd
/// (N in 1..9); %% is a literal %. Throws UsageError for any other use of %.
inline std::string frame_path(std::string_view pattern, int frame) {
    std::string path;
    int fields = 0;
    for (std::size_t i = 0; i < pattern.size(); ++i) {
        if (pattern[i] != '%') {
            path += pattern[i];
            continue;
        }
        if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
            path += '%';
            ++i;
            continue;
        }
        int width = 0;
        std::size_t j = i + 1;
        if (j < pattern.size() && pattern[j] == '0') {
            ++j;
            if (j < pattern.size() && pattern[j] >= '1' && pattern[j] <= '9') width = pattern[j++] - '0';
        }
        if (j >= pattern.size() || pattern[j] != 'd' || ++fields > 1)
            throw UsageError("--out: with --frame-range the file name needs exactly one frame number field, "
                             "%d or %0Nd (e.g. frame-%04d.exr), got '" + std::string(pattern) + "'");
        char digits[16];
        std::snprintf(digits, sizeof digits, "%0*d", width, frame);
        path += digits;
        i = j;
    }
    if (fields != 1)
        throw UsageError("--out: with --frame-range the file name needs a frame number field, %d or %0Nd "
                         "(e.g. frame-%04d.exr), got '" + std::string(pattern) + "'");
    return path;
}

/// A W × H part of the picture: the image to render and where it lies.
struct Region {
    int width = 0, height = 0;
    PictureWindow window;
};

/// "X,Y,W,H": W × H pixels from (X, Y), the top-left corner, inside a width × height picture.
inline Region parse_region(std::string_view text, int width, int height) {
    const auto parts = frames_detail::split(text, ',');
    if (parts.size() != 4) throw UsageError("--region: '" + std::string(text) + "' is not X,Y,W,H");
    const int x = parse_number<int>("--region", parts[0]), y = parse_number<int>("--region", parts[1]);
    const int w = parse_number<int>("--region", parts[2]), h = parse_number<int>("--region", parts[3]);
    if (x < 0 || y < 0 || w < 1 || h < 1 || long(x) + w > width || long(y) + h > height)
        throw UsageError("--region: " + std::string(text) + " does not lie inside the " + std::to_string(width) + "x" +
                         std::to_string(height) + " image");
    return {w, h, PictureWindow{x, y, width, height}};
}

/// A pixel of the picture, from (0, 0) at the top left.
struct Pixel {
    int x = 0, y = 0;
};

/// "X,Y" inside a width × height picture; `flag` names the option in errors.
inline Pixel parse_pixel(std::string_view flag, std::string_view text, int width, int height) {
    const auto parts = frames_detail::split(text, ',');
    if (parts.size() != 2) throw UsageError(std::string(flag) + ": '" + std::string(text) + "' is not X,Y");
    const Pixel p{parse_number<int>(flag, parts[0]), parse_number<int>(flag, parts[1])};
    if (p.x < 0 || p.y < 0 || p.x >= width || p.y >= height)
        throw UsageError(std::string(flag) + ": pixel " + std::string(text) + " does not lie inside the " + std::to_string(width) +
                         "x" + std::to_string(height) + " image");
    return p;
}

}  // namespace whitted::cli
