#pragma once
// Image files through OpenImageIO (target whitted::image_io): every format it knows, EXR and PNG
// through OpenEXR and libpng as io/image_file.hpp writes them (linear float for EXR, HDR and
// TIFF; 8-bit sRGB for the rest), and reading any of them back.

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "../render/image.hpp"
#include "../render/provenance.hpp"
#include "../render/srgb.hpp"
#include "atomic_file.hpp"
#include "image_file.hpp"
#include "image_format.hpp"

namespace whitted {

namespace image_io_detail {

using atomic_file_detail::fail;  // "cannot write 'PATH': WHY", as an ImageIoError

/// OpenImageIO's writer for the path's extension, if it can encode into memory (every common
/// format can: PNG, EXR, JPEG, TIFF, BMP, GIF, WebP, HDR, TGA, PNM, DPX, JPEG 2000).
inline std::unique_ptr<OIIO::ImageOutput> writer_for(const std::filesystem::path& path) {
    if (!path.has_filename()) fail(path, "no file name");
    if (!path.has_extension()) fail(path, "no extension to choose the format by (.exr, .png, ...)");
    auto output = OIIO::ImageOutput::create(path.string());
    if (!output) fail(path, "no image format for extension '" + path.extension().string() + "'");
    if (!output->supports("ioproxy"))
        fail(path, std::string("format '") + output->format_name() + "' cannot be written safely (use .exr or .png)");
    return output;
}

/// The provenance as the file's attributes: OpenEXR's own names where it has them (Software,
/// worldToCamera, worldToNDC as matrices), whitted:* for the rest; formats without typed
/// attributes (PNG's text chunks) get every value as text.
inline void record(OIIO::ImageSpec& spec, const Provenance& p, bool typed) {
    if (!typed) {
        for (const auto& [name, value] : image_format::all_as_text(p)) spec.attribute(name, value);
        return;
    }
    for (const auto& [name, value] : image_format::text_attributes(p)) spec.attribute(name, value);
    for (const auto& [name, value] : image_format::number_attributes(p)) spec.attribute(name, float(value));
    if (p.has_camera) {
        {
            std::array<float, 16> to_camera{}, to_ndc{};
            for (std::size_t i = 0; i < 16; ++i) {
                to_camera[i] = float(p.world_to_camera[i]);
                to_ndc[i] = float(p.world_to_ndc[i]);
            }
            spec.attribute("worldToCamera", OIIO::TypeMatrix44, to_camera.data());
            spec.attribute("worldToNDC", OIIO::TypeMatrix44, to_ndc.data());
        }
    }
}

/// OpenImageIO's answer to image_format_has_windows (TIFF has an origin but no display window).
inline bool openimageio_has_windows(const std::filesystem::path& path) {
    const auto output = writer_for(path);
    return output->supports("displaywindow") && output->supports("origin");
}

/// Rows per band: the encoding is handed to OpenImageIO a band of about 65 536 pixels at a time
/// (64 rows at most), so that a cancel is seen within one band and an 8-bit format needs one
/// band of 8-bit pixels, not a copy of the image. The slowest band measured, float noise to
/// TIFF at 16384 pixels wide, took 0.15 s (2-core AMD EPYC, beside a build).
inline int rows_per_band(int width) { return std::clamp(65536 / std::max(width, 1), 1, 64); }

/// A format other than EXR and PNG, through OpenImageIO. Throws WriteCancelled when `cancel` is
/// raised between bands. Four of OpenImageIO's writers encode the whole image in one call and
/// see a cancel only before it: WebP and JPEG 2000 when given the last row, GIF and IFF when
/// closed (a program's last resort for them: abandon_files_in_flight).
inline std::vector<std::byte> openimageio_encode(const Image& image, const std::filesystem::path& path, const PictureWindow& window,
                                                 const Provenance* provenance, const std::atomic<bool>* cancel) {
    if (image.width() <= 0 || image.height() <= 0) fail(path, "the image is empty");
    // The sink before the writer: the writer, destroyed first, closes into a live sink on every
    // way out (an error, a cancel).
    std::vector<unsigned char> bytes;
    OIIO::Filesystem::IOVecOutput memory(bytes);
    auto output = writer_for(path);

    const bool linear_float = image_format::is_float_format(path);
    const OIIO::TypeDesc type = linear_float ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8;
    OIIO::ImageSpec spec(image.width(), image.height(), 3, type);
    if (!window.whole()) {
        if (!output->supports("displaywindow") || !output->supports("origin"))
            fail(path, std::string("format '") + output->format_name() + "' has no data window for a region (use .exr)");
        spec.x = window.x;
        spec.y = window.y;
        spec.full_x = 0;
        spec.full_y = 0;
        spec.full_width = window.full_width;
        spec.full_height = window.full_height;
    }
    if (!linear_float) spec.attribute("oiio:ColorSpace", "sRGB");
    if (provenance) image_io_detail::record(spec, *provenance, output->supports("displaywindow"));
    spec.attribute("tiff:write_exif", 0);  // OpenImageIO 2.4 cannot write TIFF's Exif block to memory

    if (!output->set_ioproxy(&memory)) fail(path, "the format cannot be encoded in memory");
    if (!output->open(path.string(), spec)) fail(path, output->geterror());
    const auto failure = [&] {
        const std::string why = output->geterror();
        return why.empty() ? std::string("encoding failed") : why;
    };

    const std::size_t width = std::size_t(image.width());
    const Image::Pixels& pixels = image.pixels();
    const int band_rows = rows_per_band(image.width());
    std::vector<std::uint8_t> band;
    if (!linear_float) band.resize(width * std::size_t(std::min(band_rows, image.height())) * 3);
    for (int y = 0; y < image.height(); y += band_rows) {
        atomic_file_detail::throw_if_cancelled(cancel, path);
        const int rows = std::min(band_rows, image.height() - y);
        const Rgb<float>* first = pixels.data() + std::size_t(y) * width;
        const void* data = first;
        if (!linear_float) {
            image_format::to_srgb8(first, width * std::size_t(rows), band.data());
            data = band.data();
        }
        if (!output->write_scanlines(spec.y + y, spec.y + y + rows, 0, type, data)) fail(path, failure());
    }
    const bool closed = output->close();
    if (!closed || output->has_error()) fail(path, failure());
    if (bytes.empty()) fail(path, "the encoder produced no data");
    const auto* first = reinterpret_cast<const std::byte*>(bytes.data());
    return std::vector<std::byte>(first, first + bytes.size());
}

}  // namespace image_io_detail

/// Every format OpenImageIO writes into memory, for ImageFile and encode_image_file.
inline ImageFormats openimageio_formats() { return {&image_io_detail::openimageio_encode, &image_io_detail::openimageio_has_windows}; }

/// Whether files of `path`'s format record where their pixels lie in a larger picture; throws
/// ImageIoError, naming the file, unless this build can write the format.
inline bool format_has_windows(const std::filesystem::path& path) { return image_format_has_windows(path, openimageio_formats()); }

/// Throws ImageIoError, naming the file, unless `path`'s extension names a format this build
/// can write (what ImageFile checks before a render).
inline void check_image_format(const std::filesystem::path& path) { format_has_windows(path); }

/// The image file's bytes in `path`'s format (chosen by its extension), in memory (see
/// encode_image_file).
inline std::vector<std::byte> encode_image(const Image& image, const std::filesystem::path& path, const PictureWindow& window = {},
                                           const Provenance* provenance = nullptr) {
    return encode_image_file(image, path, window, provenance, openimageio_formats());
}

/// Writes `image` to `path`, choosing the format by the extension. Throws ImageIoError.
inline void write_image(const Image& image, const std::filesystem::path& path) {
    ImageFile(path, openimageio_formats()).write(image);
}

/// Reads an image as linear float RGB (8-bit files are taken as sRGB and decoded).
inline Image read_image(const std::filesystem::path& path) {
    auto input = OIIO::ImageInput::open(path.string());
    if (!input) throw ImageIoError("cannot read '" + path.string() + "': " + OIIO::geterror());
    const OIIO::ImageSpec& spec = input->spec();
    if (spec.nchannels < 3) throw ImageIoError("cannot read '" + path.string() + "': fewer than 3 channels");
    Image image(spec.width, spec.height);
    std::vector<float> data(std::size_t(spec.width) * std::size_t(spec.height) * 3);
    if (!input->read_image(0, 0, 0, 3, OIIO::TypeDesc::FLOAT, data.data()))
        throw ImageIoError("cannot read '" + path.string() + "': " + input->geterror());
    const bool encoded = spec.format == OIIO::TypeDesc::UINT8 || spec.format == OIIO::TypeDesc::UINT16;
    Image::Pixels& pixels = image.pixels();
    for (std::size_t i = 0; i < pixels.size(); ++i) {
        Rgb<float> c{data[3 * i], data[3 * i + 1], data[3 * i + 2]};
        if (encoded) c = {srgb_to_linear(c.r), srgb_to_linear(c.g), srgb_to_linear(c.b)};
        pixels[i] = c;
    }
    return image;
}

}  // namespace whitted
