#pragma once
// Linear float RGB framebuffer, row-major, top row first.

#include <cstddef>
#include <new>
#include <stdexcept>
#include <vector>

#include "../material/rgb.hpp"

namespace whitted {

/// Storage aligned to cache lines. Render workers write neighbouring tiles at the same time; with
/// the rows starting on a line (and a tile row 16 · 12 = 192 bytes, three lines) no two threads
/// write into one cache line.
template <class T>
struct CacheAlignedAllocator {
    using value_type = T;
    static constexpr std::align_val_t alignment{64};
    CacheAlignedAllocator() = default;
    template <class U>
    constexpr CacheAlignedAllocator(const CacheAlignedAllocator<U>&) noexcept {}
    T* allocate(std::size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), alignment)); }
    void deallocate(T* p, std::size_t) noexcept { ::operator delete(p, alignment); }
    template <class U>
    friend constexpr bool operator==(const CacheAlignedAllocator&, const CacheAlignedAllocator<U>&) noexcept {
        return true;
    }
};

/// Where an image lies in a larger picture: image pixel (i, j) is pixel (x + i, y + j) of a
/// full_width × full_height picture, traced with the same rays and samples as in a render of
/// the whole (a region of a render farm). Zero sizes: the image is the whole picture.
struct PictureWindow {
    int x = 0, y = 0;
    int full_width = 0, full_height = 0;

    bool whole() const { return full_width == 0 && full_height == 0; }

    /// This window with the whole picture's size filled in for an image of width × height;
    /// throws std::invalid_argument when that image does not lie inside the picture.
    PictureWindow of(int width, int height) const {
        PictureWindow w = whole() ? PictureWindow{0, 0, width, height} : *this;
        if (w.x < 0 || w.y < 0 || w.full_width < 1 || w.full_height < 1 || w.x + width > w.full_width ||
            w.y + height > w.full_height)
            throw std::invalid_argument("whitted::render: the image does not lie inside its picture window");
        return w;
    }
};

class Image {
public:
    /// The largest width or height: 32768² pixels are 12 GiB of RGB floats.
    static constexpr int max_side = 1 << 15;

    Image() = default;
    Image(int width, int height) { resize(width, height); }

    void resize(int width, int height) {
        if (width <= 0 || height <= 0 || width > max_side || height > max_side)
            throw std::invalid_argument("whitted::Image: size must lie in [1, 32768] x [1, 32768]");
        width_ = width;
        height_ = height;
        pixels_.assign(std::size_t(width) * std::size_t(height), Rgb<float>{});
    }

    int width() const { return width_; }
    int height() const { return height_; }
    Rgb<float>& at(int x, int y) { return pixels_[std::size_t(y) * std::size_t(width_) + std::size_t(x)]; }
    const Rgb<float>& at(int x, int y) const { return pixels_[std::size_t(y) * std::size_t(width_) + std::size_t(x)]; }
    using Pixels = std::vector<Rgb<float>, CacheAlignedAllocator<Rgb<float>>>;
    const Pixels& pixels() const { return pixels_; }
    Pixels& pixels() { return pixels_; }

private:
    int width_ = 0;
    int height_ = 0;
    Pixels pixels_;
};

}  // namespace whitted
