#pragma once
// Linear float RGB EXR through OpenEXR itself (target whitted::image_files), encoded in memory:
// ZIP-compressed scanlines, a region as its data window inside the picture's display window,
// and the provenance as attributes (Software, worldToCamera, worldToNDC, whitted:*).

#include <ImfChannelList.h>
#include <ImfFloatAttribute.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfIO.h>
#include <ImfMatrixAttribute.h>
#include <ImfOutputFile.h>
#include <ImfStringAttribute.h>
#include <ImfThreading.h>

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <exception>
#include <filesystem>
#include <thread>
#include <vector>

#include "../render/image.hpp"
#include "../render/provenance.hpp"
#include "atomic_file.hpp"
#include "image_format.hpp"

namespace whitted {

namespace exr_detail {

/// OpenEXR's output stream into memory; it seeks back to write the line offsets.
class MemoryStream : public Imf::OStream {
public:
    MemoryStream() : Imf::OStream("memory") {}
    void write(const char c[], int n) override {
        const std::size_t end = position_ + std::size_t(n);
        if (end > bytes_.size()) bytes_.resize(end);
        std::memcpy(bytes_.data() + position_, c, std::size_t(n));
        position_ = end;
    }
    std::uint64_t tellp() override { return position_; }
    void seekp(std::uint64_t pos) override { position_ = std::size_t(pos); }
    std::vector<std::byte>& bytes() { return bytes_; }

private:
    std::vector<std::byte> bytes_;
    std::size_t position_ = 0;
};

inline Imath::M44f matrix(const Matrix44& m) {
    Imath::M44f out;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) out[i][j] = float(m[std::size_t(4 * i + j)]);
    return out;
}

}  // namespace exr_detail

/// The EXR file's bytes for `image`, the `window` of a larger picture if given. Throws IoError
/// naming `path` (the file it will be written to), or WriteCancelled when `cancel` is raised
/// before the bytes are complete (it is checked between bands of scan lines).
inline std::vector<std::byte> encode_exr(const Image& image, const std::filesystem::path& path, const PictureWindow& window = {},
                                         const Provenance* provenance = nullptr, const std::atomic<bool>* cancel = nullptr) {
    if (image.width() <= 0 || image.height() <= 0) atomic_file_detail::fail(path, "the image is empty");
    const PictureWindow w = window.of(image.width(), image.height());
    const Imath::Box2i display({0, 0}, {w.full_width - 1, w.full_height - 1});
    const Imath::Box2i data({w.x, w.y}, {w.x + image.width() - 1, w.y + image.height() - 1});
    try {
        Imf::Header header(display, data, 1, Imath::V2f(0, 0), 1, Imf::INCREASING_Y, Imf::ZIP_COMPRESSION);
        for (const char* channel : {"R", "G", "B"}) header.channels().insert(channel, Imf::Channel(Imf::FLOAT));
        if (provenance) {
            for (const auto& [name, value] : image_format::text_attributes(*provenance))
                header.insert(name, Imf::StringAttribute(value));
            for (const auto& [name, value] : image_format::number_attributes(*provenance))
                header.insert(name, Imf::FloatAttribute(float(value)));
            if (provenance->has_camera) {
                header.insert("worldToCamera", Imf::M44fAttribute(exr_detail::matrix(provenance->world_to_camera)));
                header.insert("worldToNDC", Imf::M44fAttribute(exr_detail::matrix(provenance->world_to_ndc)));
            }
        }
        // OpenEXR compresses on its global thread pool, which has no threads unless a program
        // gives it some: then one per core (half the time of one thread on two cores).
        if (Imf::globalThreadCount() == 0) Imf::setGlobalThreadCount(int(std::clamp(std::thread::hardware_concurrency(), 1u, 16u)));
        exr_detail::MemoryStream stream;
        {
            Imf::OutputFile file(stream, header, Imf::globalThreadCount());
            // The slices address pixel (x, y) of the data window: the base is shifted by its origin.
            const std::size_t x_stride = sizeof(Rgb<float>), y_stride = x_stride * std::size_t(image.width());
            const char* origin = reinterpret_cast<const char*>(image.pixels().data());
            const char* base = origin - std::ptrdiff_t(w.x) * std::ptrdiff_t(x_stride) - std::ptrdiff_t(w.y) * std::ptrdiff_t(y_stride);
            Imf::FrameBuffer frame;
            const char* names[] = {"R", "G", "B"};
            for (std::size_t c = 0; c < 3; ++c)
                frame.insert(names[c], Imf::Slice(Imf::FLOAT, const_cast<char*>(base + c * sizeof(float)), x_stride, y_stride));
            file.setFrameBuffer(frame);
            // In bands of 32 scan lines (two of ZIP's 16-line blocks, one per core of a 2-core
            // machine): a cancel is answered within one band (0.37 s at 16384 wide, 2-core AMD EPYC).
            constexpr int band = 32;
            for (int y = 0; y < image.height(); y += band) {
                atomic_file_detail::throw_if_cancelled(cancel, path);
                file.writePixels(std::min(band, image.height() - y));
            }
        }
        return std::move(stream.bytes());
    } catch (const IoError&) {
        throw;
    } catch (const std::exception& e) {
        atomic_file_detail::fail(path, std::string("OpenEXR: ") + e.what());
    }
}

}  // namespace whitted
