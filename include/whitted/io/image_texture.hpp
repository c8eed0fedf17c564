#pragma once
// Image textures through OpenImageIO's TextureSystem (target whitted::image_io): an image read
// once, turned linear, MIP-mapped, and looked up filtered over each sample's footprint (the ray
// cone's width on the surface's map: TextureCoordinates' du and dv become the lookup's
// derivatives). An ImageTexture is a ColourTexture, for the Textured material.
//
// The TextureSystem filters texels as they are stored. An sRGB file (an 8-bit PNG or JPEG)
// would be averaged in its encoding, darker than the light it stands for, so the image is
// decoded to linear float here, its MIP levels are made here (2:1 box filter), and the
// TextureSystem reads them from memory through an ImageInput of this header's, as it would read
// a tiled, MIP-mapped file. Nothing is written to disk.

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imagecache.h>
#include <OpenImageIO/imageio.h>
#include <OpenImageIO/texture.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "../material/textured.hpp"
#include "../render/srgb.hpp"

namespace whitted {

namespace image_texture_detail {

/// An image as linear RGB float, with its MIP levels (level 0 the image, each next one half as
/// wide and high, rounded down, to 1 × 1).
struct MipChain {
    struct Level {
        int width = 0, height = 0;
        std::vector<float> rgb;  ///< rows from the top, 3 floats a texel
    };
    std::vector<Level> levels;
};

inline constexpr int tile_size = 64;

inline OIIO::ImageSpec spec_of(const MipChain::Level& level) {
    OIIO::ImageSpec spec(level.width, level.height, 3, OIIO::TypeDesc::FLOAT);
    spec.tile_width = tile_size;
    spec.tile_height = tile_size;
    spec.tile_depth = 1;
    spec.attribute("oiio:ColorSpace", "Linear");
    spec.attribute("textureformat", "Plain Texture");
    return spec;
}

/// The chains the TextureSystem may open, by name; one private TextureSystem and its cache for
/// every ImageTexture of the process (shared by threads: lookups are thread-safe).
class Library {
public:
    static Library& instance() {
        // Never destroyed: a texture held by a static object may outlive every other static.
        static Library* const library = new Library;
        return *library;
    }
    Library(const Library&) = delete;
    Library& operator=(const Library&) = delete;

    /// A new name for `chain` (unique in the process), known to the cache.
    std::string add(std::shared_ptr<const MipChain> chain, std::string_view label);
    std::shared_ptr<const MipChain> find(const std::string& name) const {
        const std::lock_guard<std::mutex> lock(mutex_);
        const auto it = chains_.find(name);
        return it == chains_.end() ? nullptr : it->second;
    }
    void remove(const std::string& name) {
        system_->invalidate(OIIO::ustring(name), true);
        const std::lock_guard<std::mutex> lock(mutex_);
        chains_.erase(name);
    }
    OIIO::TextureSystem& system() const { return *system_; }

private:
    Library()
        : cache_(OIIO::ImageCache::create(false), [](OIIO::ImageCache* c) { OIIO::ImageCache::destroy(c); }),
          system_(OIIO::TextureSystem::create(false, cache_.get()), [](OIIO::TextureSystem* t) { OIIO::TextureSystem::destroy(t); }) {
        // Only our chains are opened: none of the cache's own file handling (autotile, automip,
        // forced float) applies; the default cache size (1 GB) holds what a scene uses.
        cache_->attribute("forcefloat", 1);
    }
    // The system after the cache: destroyed first.
    std::unique_ptr<OIIO::ImageCache, void (*)(OIIO::ImageCache*)> cache_;
    std::unique_ptr<OIIO::TextureSystem, void (*)(OIIO::TextureSystem*)> system_;
    mutable std::mutex mutex_;
    std::map<std::string, std::shared_ptr<const MipChain>> chains_;
    std::atomic<unsigned long long> next_{0};
};

/// Reads a chain of the library as a tiled, MIP-mapped float file.
class MemoryInput final : public OIIO::ImageInput {
public:
    const char* format_name() const override { return "whitted-memory"; }
    int supports(OIIO::string_view feature) const override { return feature == "multiimage" || feature == "mipmap"; }
    bool open(const std::string& name, OIIO::ImageSpec& newspec) override {
        chain_ = Library::instance().find(name);
        if (!chain_) {
            errorfmt("whitted: no texture image named '{}'", name);
            return false;
        }
        level_ = 0;
        m_spec = spec_of(chain_->levels[0]);
        newspec = m_spec;
        return true;
    }
    bool close() override {
        chain_.reset();
        return true;
    }
    int current_miplevel() const override { return level_; }
    bool seek_subimage(int subimage, int miplevel) override {
        if (!chain_ || subimage != 0 || miplevel < 0 || std::size_t(miplevel) >= chain_->levels.size()) return false;
        level_ = miplevel;
        m_spec = spec_of(chain_->levels[std::size_t(level_)]);
        return true;
    }
    bool read_native_scanline(int subimage, int miplevel, int y, int, void* data) override {
        const MipChain::Level* level = level_at(subimage, miplevel);
        if (!level || y < 0 || y >= level->height) return false;
        std::copy_n(level->rgb.data() + std::size_t(y) * std::size_t(level->width) * 3, std::size_t(level->width) * 3, static_cast<float*>(data));
        return true;
    }
    bool read_native_tile(int subimage, int miplevel, int x, int y, int, void* data) override {
        const MipChain::Level* level = level_at(subimage, miplevel);
        if (!level || x < 0 || y < 0 || x >= level->width || y >= level->height) return false;
        float* out = static_cast<float*>(data);
        std::fill_n(out, std::size_t(tile_size) * tile_size * 3, 0.0f);  // beyond the image's edge
        const int w = std::min(tile_size, level->width - x), h = std::min(tile_size, level->height - y);
        for (int row = 0; row < h; ++row)
            std::copy_n(level->rgb.data() + (std::size_t(y + row) * std::size_t(level->width) + std::size_t(x)) * 3, std::size_t(w) * 3,
                        out + std::size_t(row) * tile_size * 3);
        return true;
    }

private:
    const MipChain::Level* level_at(int subimage, int miplevel) const {
        if (!chain_ || subimage != 0 || miplevel < 0 || std::size_t(miplevel) >= chain_->levels.size()) return nullptr;
        return &chain_->levels[std::size_t(miplevel)];
    }

    std::shared_ptr<const MipChain> chain_;
    int level_ = 0;
};

inline OIIO::ImageInput* create_memory_input() { return new MemoryInput; }

inline std::string Library::add(std::shared_ptr<const MipChain> chain, std::string_view label) {
    std::string name = "whitted-texture-" + std::to_string(next_++) + "-" + std::string(label);
    {
        const std::lock_guard<std::mutex> lock(mutex_);
        chains_.emplace(name, std::move(chain));
    }
    cache_->add_file(OIIO::ustring(name), &create_memory_input);
    return name;
}

/// Level 0 and its MIP levels: each texel of a level the mean of the 2 × 2 (or, at an odd edge,
/// fewer) texels of the one above it that it covers.
inline MipChain::Level half_of(const MipChain::Level& from) {
    MipChain::Level to;
    to.width = std::max(1, from.width / 2);
    to.height = std::max(1, from.height / 2);
    to.rgb.assign(std::size_t(to.width) * std::size_t(to.height) * 3, 0.0f);
    // A level of odd size folds its last row or column into the texels before it: each texel
    // of the next level covers from.width / to.width of them.
    for (int y = 0; y < to.height; ++y) {
        const int y0 = y * from.height / to.height, y1 = (y + 1) * from.height / to.height;
        for (int x = 0; x < to.width; ++x) {
            const int x0 = x * from.width / to.width, x1 = (x + 1) * from.width / to.width;
            double sum[3] = {0, 0, 0};
            for (int yy = y0; yy < y1; ++yy)
                for (int xx = x0; xx < x1; ++xx)
                    for (int c = 0; c < 3; ++c) sum[c] += double(from.rgb[(std::size_t(yy) * std::size_t(from.width) + std::size_t(xx)) * 3 + std::size_t(c)]);
            const double n = double((y1 - y0) * (x1 - x0));
            for (int c = 0; c < 3; ++c) to.rgb[(std::size_t(y) * std::size_t(to.width) + std::size_t(x)) * 3 + std::size_t(c)] = float(sum[c] / n);
        }
    }
    return to;
}

inline std::shared_ptr<const MipChain> mip_chain(MipChain::Level top) {
    auto chain = std::make_shared<MipChain>();
    chain->levels.push_back(std::move(top));
    while (chain->levels.back().width > 1 || chain->levels.back().height > 1) chain->levels.push_back(half_of(chain->levels.back()));
    return chain;
}

inline OIIO::TextureOpt::Wrap oiio_wrap(TextureWrap wrap) {
    switch (wrap) {
        case TextureWrap::clamp: return OIIO::TextureOpt::WrapClamp;
        case TextureWrap::black: return OIIO::TextureOpt::WrapBlack;
        case TextureWrap::mirror: return OIIO::TextureOpt::WrapMirror;
        case TextureWrap::periodic: break;
    }
    return OIIO::TextureOpt::WrapPeriodic;
}

}  // namespace image_texture_detail

class ImageTexture final : public ColourTexture {
public:
    /// The longest footprint filtered along its length, in widths; a longer one is blurred
    /// across too. A floor seen towards the horizon against a 64-sample point-sampled reference
    /// (320×240, 2-core AMD EPYC, Zen 5): RMS 0.150 point-sampled in 7 ms; filtered with at
    /// most 1, 2, 4, 8 or 32:1, RMS 0.063, 0.044, 0.031, 0.035, 0.035 in 14, 16, 22, 28, 41 ms.
    static constexpr int max_anisotropy = 4;

    /// The most texels an image may have (2^28: 3 GB of linear float with its MIP levels).
    static constexpr std::size_t max_texels = std::size_t(1) << 28;

    /// Reads an image file (any format OpenImageIO knows). Grey images are grey in every
    /// channel; an alpha channel is ignored. Throws TextureImageError, naming the file.
    static std::shared_ptr<const ImageTexture> read(const std::filesystem::path& path, TextureEncoding encoding = TextureEncoding::automatic,
                                                    TextureWrap wrap = TextureWrap::periodic) {
        const auto fail = [&](const std::string& why) -> TextureImageError {
            return TextureImageError("cannot read texture '" + path.string() + "': " + why);
        };
        std::error_code ec;
        if (!std::filesystem::exists(path, ec)) throw fail("no such file");
        if (std::filesystem::is_directory(path, ec)) throw fail("is a directory");
        auto input = OIIO::ImageInput::open(path.string());
        if (!input) throw fail(one_line_error(OIIO::geterror()));
        const OIIO::ImageSpec spec = input->spec();
        if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0) throw fail("no pixels");
        if (spec.depth > 1) throw fail("a volume image (" + std::to_string(spec.depth) + " deep), not a flat one");
        if (std::size_t(spec.width) * std::size_t(spec.height) > max_texels)
            throw fail(std::to_string(spec.width) + " × " + std::to_string(spec.height) + " texels, more than " + std::to_string(max_texels));
        std::vector<float> pixels(std::size_t(spec.width) * std::size_t(spec.height) * std::size_t(spec.nchannels));
        if (!input->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pixels.data()))
            throw fail(one_line_error(input->geterror()));
        input->close();

        bool srgb = encoding == TextureEncoding::srgb;
        if (encoding == TextureEncoding::automatic) {
            const std::string space = spec.get_string_attribute("oiio:ColorSpace");
            if (!space.empty()) srgb = OIIO::Strutil::iequals(space, "sRGB");
            else srgb = !spec.format.is_floating_point();
        }
        image_texture_detail::MipChain::Level top;
        top.width = spec.width;
        top.height = spec.height;
        top.rgb.resize(std::size_t(spec.width) * std::size_t(spec.height) * 3);
        const std::size_t channels = std::size_t(spec.nchannels);
        // Grey (and grey + alpha) fills every channel; a colour image gives its first three.
        const bool grey = channels < 3;
        for (std::size_t i = 0; i < std::size_t(spec.width) * std::size_t(spec.height); ++i)
            for (std::size_t c = 0; c < 3; ++c) {
                const float value = pixels[i * channels + (grey ? 0 : c)];
                if (!std::isfinite(value))
                    throw fail("texel (" + std::to_string(i % std::size_t(spec.width)) + ", " + std::to_string(i / std::size_t(spec.width)) +
                               ") is not finite");
                top.rgb[i * 3 + c] = srgb ? srgb_to_linear(value) : value;
            }
        return from_linear(std::move(top.rgb), top.width, top.height, path.filename().string(), wrap);
    }

    /// An image from linear RGB texels (3 floats each, rows from the top). Throws
    /// std::invalid_argument for a size that does not match, or a texel that is not finite.
    static std::shared_ptr<const ImageTexture> from_linear(std::vector<float> rgb, int width, int height, std::string_view label = "pixels",
                                                           TextureWrap wrap = TextureWrap::periodic) {
        if (width <= 0 || height <= 0 || std::size_t(width) * std::size_t(height) > max_texels)
            throw std::invalid_argument("whitted::ImageTexture: " + std::to_string(width) + " × " + std::to_string(height) + " texels");
        if (rgb.size() != std::size_t(width) * std::size_t(height) * 3)
            throw std::invalid_argument("whitted::ImageTexture: " + std::to_string(rgb.size()) + " floats for " + std::to_string(width) + " × " +
                                        std::to_string(height) + " RGB texels");
        for (const float v : rgb)
            if (!std::isfinite(v)) throw std::invalid_argument("whitted::ImageTexture: a texel is not finite");
        image_texture_detail::MipChain::Level top{width, height, std::move(rgb)};
        return std::shared_ptr<const ImageTexture>(new ImageTexture(image_texture_detail::mip_chain(std::move(top)), label, wrap));
    }

    ImageTexture(const ImageTexture&) = delete;
    ImageTexture& operator=(const ImageTexture&) = delete;
    ~ImageTexture() override { image_texture_detail::Library::instance().remove(name_); }

    int width() const { return chain_->levels.front().width; }
    int height() const { return chain_->levels.front().height; }
    std::size_t mip_levels() const { return chain_->levels.size(); }
    /// The image's mean colour (its last MIP level).
    Rgb<float> mean() const {
        const std::vector<float>& m = chain_->levels.back().rgb;
        return {m[0], m[1], m[2]};
    }

    /// The colour at `at` (u across the image from its left, v up from its bottom), filtered over
    /// the footprint's ellipse when `filter` (anisotropically, up to max_anisotropy); bilinear between the
    /// four nearest texels of the image itself otherwise. A lookup that fails (it cannot, short of running out of memory)
    /// gives black.
    Rgb<float> colour(const TextureCoordinates<double>& at, bool filter) const override {
        // A point or a footprint that is not finite (a degenerate hit) gets the image's mean,
        // what a footprint over all of it would: never a NaN pixel.
        if (!std::isfinite(at.u) || !std::isfinite(at.v) || !std::isfinite(at.du_dx) || !std::isfinite(at.dv_dx) || !std::isfinite(at.du_dy) ||
            !std::isfinite(at.dv_dy))
            return mean();
        auto& system = image_texture_detail::Library::instance().system();
        OIIO::TextureOpt options;
        options.swrap = options.twrap = image_texture_detail::oiio_wrap(wrap_);
        options.interpmode = OIIO::TextureOpt::InterpBilinear;
        options.anisotropic = max_anisotropy;
        options.mipmode = filter ? OIIO::TextureOpt::MipModeAniso : OIIO::TextureOpt::MipModeNoMIP;
        // Periodic coordinates are wrapped in double first: far along a plane, float would
        // have lost the position within the image.
        double s = at.u, t = 1.0 - at.v;
        if (wrap_ == TextureWrap::periodic) {
            s -= std::floor(s);
            t -= std::floor(t);
        }
        // t runs down the image where v runs up: its derivatives change sign.
        const float k = filter ? 1.0f : 0.0f;
        float rgb[3] = {0, 0, 0};
        if (!system.texture(handle_, nullptr, options, float(s), float(t), k * float(at.du_dx), -k * float(at.dv_dx), k * float(at.du_dy),
                            -k * float(at.dv_dy), 3, rgb))
            return Rgb<float>(0.0f);
        return {rgb[0], rgb[1], rgb[2]};
    }

private:
    ImageTexture(std::shared_ptr<const image_texture_detail::MipChain> chain, std::string_view label, TextureWrap wrap)
        : chain_(std::move(chain)), wrap_(wrap) {
        auto& library = image_texture_detail::Library::instance();
        name_ = library.add(chain_, label);
        handle_ = library.system().get_texture_handle(OIIO::ustring(name_));
        if (!handle_) {
            library.remove(name_);
            throw TextureImageError("whitted::ImageTexture: the texture system refused '" + std::string(label) + "'");
        }
    }

    static std::string one_line_error(std::string message) {
        std::replace(message.begin(), message.end(), '\n', ' ');
        while (!message.empty() && message.back() == ' ') message.pop_back();
        return message.empty() ? "unreadable (no reason given)" : message;
    }

    std::shared_ptr<const image_texture_detail::MipChain> chain_;
    TextureWrap wrap_;
    std::string name_;
    OIIO::TextureSystem::TextureHandle* handle_ = nullptr;
};

/// ImageTexture::read as a TextureReader (what scene files' `image` materials read files with).
inline std::shared_ptr<const ColourTexture> read_image_texture(const std::filesystem::path& path, TextureEncoding encoding, TextureWrap wrap) {
    return ImageTexture::read(path, encoding, wrap);
}

}  // namespace whitted
