#pragma once
// 8-bit sRGB PNG through libpng (target whitted::image_files), encoded in memory, with the
// sRGB chunk and the provenance as text chunks (Software, whitted:*).

#include <png.h>

#include <algorithm>
#include <atomic>
#include <csetjmp>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "../render/image.hpp"
#include "../render/provenance.hpp"
#include "atomic_file.hpp"
#include "image_format.hpp"

namespace whitted {

namespace png_detail {

struct Output {
    std::vector<std::byte> bytes;
    std::string error;
    const std::atomic<bool>* cancel = nullptr;  ///< checked between bands of rows
    bool cancelled = false;
};

/// Rows per band: a cancel is seen within one band's encoding (milliseconds).
inline constexpr png_uint_32 rows_per_band = 64;

inline void append(png_structp png, png_bytep data, png_size_t size) {
    auto* out = static_cast<Output*>(png_get_io_ptr(png));
    const auto* first = reinterpret_cast<const std::byte*>(data);
    out->bytes.insert(out->bytes.end(), first, first + size);
}
inline void flush(png_structp) {}
/// libpng's errors end in a longjmp back to encode_png; the message is kept for it.
[[noreturn]] inline void error(png_structp png, png_const_charp message) {
    static_cast<Output*>(png_get_error_ptr(png))->error = message ? message : "libpng failed";
    png_longjmp(png, 1);
}
inline void warning(png_structp, png_const_charp) {}

/// The libpng calls, alone in a function with no C++ object of its own: libpng's error handler
/// longjmps to the setjmp here, and nothing it skips needs destroying. False on an error (its
/// message in out->error).
inline bool write(Output* out, png_uint_32 width, png_uint_32 height, png_bytep* rows, png_text* texts, int text_count) {
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, out, error, warning);
    if (!png) return false;
    png_infop info = png_create_info_struct(png);
    if (!info) {
        png_destroy_write_struct(&png, nullptr);
        return false;
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        return false;
    }
    png_set_write_fn(png, out, append, flush);
    png_set_IHDR(png, info, width, height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    png_set_sRGB(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
    // zlib level 3 with the Sub filter: a lab picture 5 % larger than level 6 with every filter
    // tried, in a quarter of the time (10 against 36 ms at 640 × 480).
    png_set_compression_level(png, 3);
    png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
    if (text_count > 0) png_set_text(png, info, texts, text_count);
    png_write_info(png, info);
    for (png_uint_32 y = 0; y < height; y += rows_per_band) {
        if (out->cancel && out->cancel->load(std::memory_order_relaxed)) {
            out->cancelled = true;
            png_destroy_write_struct(&png, &info);
            return false;
        }
        png_write_rows(png, rows + y, std::min(rows_per_band, height - y));
    }
    png_write_end(png, info);
    png_destroy_write_struct(&png, &info);
    return true;
}

}  // namespace png_detail

/// The PNG file's bytes for `image` (sRGB-encoded from its linear values). Throws IoError
/// naming `path` (the file it will be written to), or WriteCancelled when `cancel` is raised
/// before the bytes are complete (it is checked between bands of rows).
inline std::vector<std::byte> encode_png(const Image& image, const std::filesystem::path& path, const Provenance* provenance = nullptr,
                                         const std::atomic<bool>* cancel = nullptr) {
    if (image.width() <= 0 || image.height() <= 0) atomic_file_detail::fail(path, "the image is empty");
    const std::size_t row_bytes = std::size_t(image.width()) * 3;
    std::vector<std::uint8_t> encoded(row_bytes * std::size_t(image.height()));
    const Image::Pixels& pixels = image.pixels();
    for (std::size_t y = 0; y < std::size_t(image.height()); ++y) {
        if (y % png_detail::rows_per_band == 0) atomic_file_detail::throw_if_cancelled(cancel, path);
        image_format::to_srgb8(pixels.data() + y * std::size_t(image.width()), std::size_t(image.width()), encoded.data() + y * row_bytes);
    }
    std::vector<png_bytep> rows(std::size_t(image.height()));
    for (std::size_t y = 0; y < rows.size(); ++y) rows[y] = encoded.data() + y * row_bytes;
    const std::vector<std::pair<std::string, std::string>> attributes =
        provenance ? image_format::all_as_text(*provenance) : std::vector<std::pair<std::string, std::string>>{};
    std::vector<png_text> texts(attributes.size());
    for (std::size_t i = 0; i < attributes.size(); ++i) {
        texts[i] = {};
        texts[i].compression = attributes[i].second.size() > 1000 ? PNG_TEXT_COMPRESSION_zTXt : PNG_TEXT_COMPRESSION_NONE;
        texts[i].key = const_cast<char*>(attributes[i].first.c_str());
        texts[i].text = const_cast<char*>(attributes[i].second.c_str());
        texts[i].text_length = attributes[i].second.size();
    }
    png_detail::Output out;
    out.cancel = cancel;
    if (!png_detail::write(&out, png_uint_32(image.width()), png_uint_32(image.height()), rows.data(), texts.data(), int(texts.size()))) {
        if (out.cancelled) atomic_file_detail::throw_if_cancelled(cancel, path);
        atomic_file_detail::fail(path, "libpng: " + (out.error.empty() ? std::string("out of memory") : out.error));
    }
    return std::move(out.bytes);
}

}  // namespace whitted
