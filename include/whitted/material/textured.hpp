#pragma once
// A Phong material whose colours follow textures over the surface's texture map: the diffuse
// colour (and the ambient one, which is light reflected diffusely too) scaled by one texture,
// the specular colour optionally by another. A texture is anything that answers a colour at
// texture coordinates, filtered over their footprint when asked to (ColourTexture): an image
// through OpenImageIO (io/image_texture.hpp), or a user's own procedural one.

#include <cmath>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

#include "../shape/texture_coordinates.hpp"
#include "material.hpp"

namespace whitted {

/// A colour over a texture map. `at` is in the texture's own coordinates ((0, 0) to (1, 1)
/// once over the image, v up; what lies outside is the texture's wrap mode's affair), with the
/// footprint's axes in them; `filter` false asks for the colour at the point alone.
class ColourTexture {
public:
    virtual ~ColourTexture() = default;
    virtual Rgb<float> colour(const TextureCoordinates<double>& at, bool filter) const = 0;
};

/// An image that cannot be a texture: unreadable, empty, too large, or pixels that are not
/// finite. The message names the file.
class TextureImageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// How a file's values encode light: `automatic` trusts the file (OpenImageIO's
/// oiio:ColorSpace; without one, 8- and 16-bit integer images are sRGB, floating-point ones
/// linear).
enum class TextureEncoding { automatic, srgb, linear };

/// What lies beyond the image, in u and in v alike.
enum class TextureWrap { periodic, clamp, black, mirror };

/// Reads an image file as a texture (read_image_texture in io/image_texture.hpp, through
/// OpenImageIO). Throws TextureImageError.
using TextureReader = std::shared_ptr<const ColourTexture> (*)(const std::filesystem::path& path, TextureEncoding encoding, TextureWrap wrap);

/// How a material places a texture on a surface's map: the map's (u, v) times `scale`, plus
/// `offset` (a scale of 4 repeats the image four times over one unit of the map).
struct TexturePlacement {
    double scale_u = 1, scale_v = 1;
    double offset_u = 0, offset_v = 0;

    /// Throws std::invalid_argument for a scale that is zero or not finite, or an offset that
    /// is not finite.
    void validate(const std::string& who) const {
        const auto finite_nonzero = [](double x) { return std::isfinite(x) && x != 0; };
        if (!finite_nonzero(scale_u) || !finite_nonzero(scale_v))
            throw std::invalid_argument(who + ": a texture's scale must be finite and not zero");
        if (!std::isfinite(offset_u) || !std::isfinite(offset_v)) throw std::invalid_argument(who + ": a texture's offset must be finite");
    }

    template <class T>
    TextureCoordinates<double> place(const TextureCoordinates<T>& c) const {
        return {double(c.u) * scale_u + offset_u, double(c.v) * scale_v + offset_v, double(c.du_dx) * scale_u,
                double(c.dv_dx) * scale_v,        double(c.du_dy) * scale_u,         double(c.dv_dy) * scale_v};
    }
};

template <class T>
class Textured {
public:
    using Scalar = T;
    static constexpr bool reads_texture_coordinates = true;
    static std::string type_name() { return "Textured"; }

    /// `base`: the Phong set whose diffuse (and ambient) colour `diffuse` scales and whose
    /// specular colour `specular` scales; either texture may be null (that colour is the
    /// base's). Opaque: a texture does not make a surface transparent.
    Textured(const LightingProperties<T>& base, std::shared_ptr<const ColourTexture> diffuse, std::shared_ptr<const ColourTexture> specular = nullptr,
             const TexturePlacement& placement = {})
        : base_(base), diffuse_(std::move(diffuse)), specular_(std::move(specular)), placement_(placement) {
        validate(base_, "whitted::Textured", false);
        placement_.validate("whitted::Textured");
        if (!diffuse_ && !specular_) throw std::invalid_argument("whitted::Textured: no texture (a diffuse or a specular one is needed)");
    }

    /// Packets are answered lane by lane (properties_at): a texture answers one point at a time.
    LightingProperties<T> properties(const SurfacePoint<T>& p, const MaterialOptions& o) const {
        LightingProperties<T> props = base_;
        const TextureCoordinates<double> at = placement_.place(p.texture);
        if (diffuse_) {
            const Rgb<T> d(diffuse_->colour(at, o.texture_filter));
            props.diffuse = props.diffuse * d;
            props.ambient = props.ambient * d;
        }
        if (specular_) props.specular = props.specular * Rgb<T>(specular_->colour(at, o.texture_filter));
        return props;
    }
    const LightingProperties<T>& base() const { return base_; }
    const TexturePlacement& placement() const { return placement_; }

private:
    LightingProperties<T> base_;
    std::shared_ptr<const ColourTexture> diffuse_, specular_;
    TexturePlacement placement_;
};

}  // namespace whitted
