#pragma once
// Image files through OpenImageIO (target whitted::image_io): linear float EXR, and 8-bit sRGB
// for every other format (PNG, ...). A write goes to a temporary file beside the target that is
// renamed over it only once complete, so a failed write never leaves a partial image behind.

#include <OpenImageIO/imageio.h>

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "../render/image.hpp"
#include "../render/srgb.hpp"

namespace whitted {

class ImageIoError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

namespace image_io_detail {

inline bool is_float_format(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext == ".exr" || ext == ".hdr" || ext == ".tif" || ext == ".tiff";
}

[[noreturn]] inline void fail(const std::filesystem::path& path, const std::string& why) {
    throw ImageIoError("cannot write '" + path.string() + "': " + why);
}

}  // namespace image_io_detail

/// Writes `image` to `path`, choosing the format by the extension. Throws ImageIoError.
inline void write_image(const Image& image, const std::filesystem::path& path) {
    namespace fs = std::filesystem;
    using namespace image_io_detail;
    if (image.width() <= 0 || image.height() <= 0) fail(path, "the image is empty");
    if (path.filename().empty()) fail(path, "no file name");

    auto output = OIIO::ImageOutput::create(path.string());
    if (!output) fail(path, "no image format for extension '" + path.extension().string() + "'");

    const bool linear_float = is_float_format(path);
    const OIIO::TypeDesc type = linear_float ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8;
    OIIO::ImageSpec spec(image.width(), image.height(), 3, type);
    if (!linear_float) spec.attribute("oiio:ColorSpace", "sRGB");

    const Image::Pixels& pixels = image.pixels();
    std::vector<std::uint8_t> encoded;
    const void* data = pixels.data();
    if (!linear_float) {
        encoded.resize(pixels.size() * 3);
        for (std::size_t i = 0; i < pixels.size(); ++i) {
            encoded[3 * i + 0] = linear_to_srgb8(pixels[i].r);
            encoded[3 * i + 1] = linear_to_srgb8(pixels[i].g);
            encoded[3 * i + 2] = linear_to_srgb8(pixels[i].b);
        }
        data = encoded.data();
    }

    const fs::path partial = fs::path(path).concat(".partial");
    if (!output->open(partial.string(), spec)) fail(path, output->geterror());
    const bool written = output->write_image(type, data);
    const bool closed = output->close();
    if (!written || !closed) {
        const std::string why = output->geterror();
        std::error_code ignored;
        fs::remove(partial, ignored);
        fail(path, why.empty() ? "write failed" : why);
    }
    std::error_code ec;
    fs::rename(partial, path, ec);
    if (ec) {
        std::error_code ignored;
        fs::remove(partial, ignored);
        fail(path, ec.message());
    }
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
