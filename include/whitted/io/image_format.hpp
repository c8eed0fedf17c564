#pragma once
// What every image encoder shares: which formats hold linear floats, and the provenance as the
// attributes a file records (io/exr_file.hpp, io/png_file.hpp, io/image_io.hpp).

#include <cctype>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "../render/image.hpp"
#include "../render/provenance.hpp"
#include "../render/srgb.hpp"

namespace whitted::image_format {

/// The extension in lower case, with its dot (".exr"), or empty.
inline std::string extension(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

/// Formats written as linear float; every other format is written as 8-bit sRGB.
inline bool is_float_format(const std::filesystem::path& path) {
    const std::string ext = extension(path);
    return ext == ".exr" || ext == ".hdr" || ext == ".tif" || ext == ".tiff";
}

/// `count` linear pixels as 8-bit sRGB, three bytes each, into `out`: what the 8-bit formats store.
inline void to_srgb8(const Rgb<float>* pixels, std::size_t count, std::uint8_t* out) {
    for (std::size_t i = 0; i < count; ++i) {
        out[3 * i + 0] = linear_to_srgb8(pixels[i].r);
        out[3 * i + 1] = linear_to_srgb8(pixels[i].g);
        out[3 * i + 2] = linear_to_srgb8(pixels[i].b);
    }
}

/// A matrix as text: 16 numbers, row by row.
inline std::string matrix_text(const Matrix44& m) {
    std::string text;
    for (const double x : m) {
        char number[32];
        std::snprintf(number, sizeof number, "%.9g", x);
        if (!text.empty()) text += ' ';
        text += number;
    }
    return text;
}

/// The provenance's values that are text in every format, by attribute name: Software and
/// whitted:* (OpenEXR's own names where it has them).
inline std::vector<std::pair<std::string, std::string>> text_attributes(const Provenance& p) {
    std::vector<std::pair<std::string, std::string>> out;
    if (!p.software.empty()) out.emplace_back("Software", p.software);
    if (!p.scene.empty()) out.emplace_back("whitted:scene", p.scene);
    if (!p.scene_digest.empty()) out.emplace_back("whitted:sceneDigest", p.scene_digest);
    if (!p.settings.empty()) out.emplace_back("whitted:settings", p.settings);
    if (!p.limits.empty()) out.emplace_back("whitted:limits", p.limits);
    return out;
}

/// The provenance's numbers, by attribute name (typed in EXR, text elsewhere).
inline std::vector<std::pair<std::string, double>> number_attributes(const Provenance& p) {
    std::vector<std::pair<std::string, double>> out;
    if (!p.scene.empty()) out.emplace_back("whitted:sceneTime", p.scene_time);
    if (p.render_seconds >= 0) out.emplace_back("whitted:renderSeconds", p.render_seconds);
    return out;
}

/// Every value as text, for formats without typed attributes (PNG's text chunks): the camera's
/// matrices as whitted:worldToCamera and whitted:worldToNDC.
inline std::vector<std::pair<std::string, std::string>> all_as_text(const Provenance& p) {
    std::vector<std::pair<std::string, std::string>> out = text_attributes(p);
    for (const auto& [name, value] : number_attributes(p)) out.emplace_back(name, std::to_string(value));
    if (p.has_camera) {
        out.emplace_back("whitted:worldToCamera", matrix_text(p.world_to_camera));
        out.emplace_back("whitted:worldToNDC", matrix_text(p.world_to_ndc));
    }
    return out;
}

}  // namespace whitted::image_format
