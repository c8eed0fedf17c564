#pragma once
// Linear float RGB framebuffer, row-major, top row first.

#include <cstddef>
#include <stdexcept>
#include <vector>

#include "../material/rgb.hpp"

namespace whitted {

class Image {
public:
    Image() = default;
    Image(int width, int height) { resize(width, height); }

    void resize(int width, int height) {
        if (width <= 0 || height <= 0 || width > 1 << 15 || height > 1 << 15)
            throw std::invalid_argument("whitted::Image: size must lie in [1, 32768] x [1, 32768]");
        width_ = width;
        height_ = height;
        pixels_.assign(std::size_t(width) * std::size_t(height), Rgb<float>{});
    }

    int width() const { return width_; }
    int height() const { return height_; }
    Rgb<float>& at(int x, int y) { return pixels_[std::size_t(y) * std::size_t(width_) + std::size_t(x)]; }
    const Rgb<float>& at(int x, int y) const { return pixels_[std::size_t(y) * std::size_t(width_) + std::size_t(x)]; }
    const std::vector<Rgb<float>>& pixels() const { return pixels_; }
    std::vector<Rgb<float>>& pixels() { return pixels_; }

private:
    int width_ = 0;
    int height_ = 0;
    std::vector<Rgb<float>> pixels_;
};

}  // namespace whitted
