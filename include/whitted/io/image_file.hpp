#pragma once
// Image files that are complete or absent (target whitted::image_files): linear float EXR
// through OpenEXR and 8-bit sRGB PNG through libpng, encoded in memory and written through an
// AtomicFile, so that the destination is replaced only by a complete, fsync'ed file and a failed
// or cancelled write leaves nothing behind (io/atomic_file.hpp). Other formats are written by an
// ImageFormats given to the file: OpenImageIO's (io/image_io.hpp), or one a program loads when
// it needs it, so that a program which writes EXR and PNG never loads OpenImageIO.

#include <atomic>
#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "../render/image.hpp"
#include "../render/provenance.hpp"
#include "atomic_file.hpp"
#include "exr_file.hpp"
#include "image_format.hpp"
#include "png_file.hpp"

namespace whitted {

/// An image file could not be read or written (IoError: the message names the file).
using ImageIoError = IoError;

/// How formats other than EXR and PNG are written. Both functions throw ImageIoError, naming
/// the file, for a format they cannot write; null functions write no other format. encode()
/// throws WriteCancelled when `cancel` (if given) is raised before the bytes are complete.
struct ImageFormats {
    std::vector<std::byte> (*encode)(const Image& image, const std::filesystem::path& path, const PictureWindow& window,
                                     const Provenance* provenance, const std::atomic<bool>* cancel) = nullptr;
    /// Whether the format records a data window inside a display window (a region).
    bool (*has_windows)(const std::filesystem::path& path) = nullptr;
};

namespace image_file_detail {

enum class Format { exr, png, other };

inline Format format_of(const std::filesystem::path& path, const ImageFormats& others) {
    if (!path.has_filename()) atomic_file_detail::fail(path, "no file name");
    if (!path.has_extension()) atomic_file_detail::fail(path, "no extension to choose the format by (.exr, .png, ...)");
    const std::string ext = image_format::extension(path);
    if (ext == ".exr") return Format::exr;
    if (ext == ".png") return Format::png;
    if (!others.has_windows)
        atomic_file_detail::fail(path, "no image format for extension '" + path.extension().string() + "' (this program writes .exr and .png)");
    return Format::other;
}

}  // namespace image_file_detail

/// Whether files of `path`'s format record where their pixels lie in a larger picture (a data
/// window inside a display window: OpenEXR). Throws ImageIoError for a format it cannot write.
inline bool image_format_has_windows(const std::filesystem::path& path, const ImageFormats& others = {}) {
    using image_file_detail::Format;
    const Format f = image_file_detail::format_of(path, others);
    return f == Format::exr || (f == Format::other && others.has_windows(path));
}

/// The image file's bytes in `path`'s format (chosen by its extension), in memory. An image that
/// is a window of a larger picture is written as that data window inside the picture's display
/// window (formats with windows only).
inline std::vector<std::byte> encode_image_file(const Image& image, const std::filesystem::path& path, const PictureWindow& window = {},
                                                const Provenance* provenance = nullptr, const ImageFormats& others = {},
                                                const std::atomic<bool>* cancel = nullptr) {
    using image_file_detail::Format;
    switch (image_file_detail::format_of(path, others)) {
    case Format::exr: return encode_exr(image, path, window, provenance, cancel);
    case Format::png:
        if (!window.whole()) atomic_file_detail::fail(path, "format 'png' has no data window for a region (use .exr)");
        return encode_png(image, path, provenance, cancel);
    case Format::other: break;
    }
    return others.encode(image, path, window, provenance, cancel);
}

/// An image file to be written, opened before the image exists: constructing it checks the
/// format (by extension) and that the destination can be written, so that a program learns of
/// a bad path before it renders. write() encodes and commits; an ImageFile never written (an
/// error, a cancel) leaves the destination untouched and no temporary file.
class ImageFile {
public:
    explicit ImageFile(const std::filesystem::path& path, const ImageFormats& others = {})
        : path_(checked_format(path, others)), others_(others), file_(path) {}

    /// Writes `image` (the `window` of a larger picture, if given) and replaces the destination
    /// with it. Throws ImageIoError, or WriteCancelled when `cancel` is raised before the file
    /// is complete.
    void write(const Image& image, const std::atomic<bool>* cancel = nullptr, const PictureWindow& window = {},
               const Provenance* provenance = nullptr) {
        std::vector<std::byte> bytes;
        try {
            bytes = encode_image_file(image, path_, window, provenance, others_, cancel);
        } catch (...) {
            file_.discard();  // a failed or cancelled encoding leaves no temporary behind, now
            throw;
        }
        file_.write(std::span<const std::byte>(bytes), cancel);
        file_.commit(cancel);
    }

    const std::filesystem::path& path() const { return path_; }

private:
    static const std::filesystem::path& checked_format(const std::filesystem::path& path, const ImageFormats& others) {
        image_format_has_windows(path, others);  // throws for an unknown or unsafe format
        return path;
    }

    std::filesystem::path path_;
    ImageFormats others_;
    AtomicFile file_;
};

}  // namespace whitted
