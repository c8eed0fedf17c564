#pragma once
// The `image` material kind of scene files: a Phong set whose colours follow image textures over
// the surface's texture map (material/textured.hpp). A program that includes this header knows
// the kind; the files are read by the reader it gives `texture_reader()` (OpenImageIO's, in
// io/image_texture.hpp: `scene_file::texture_reader() = &whitted::read_image_texture;`), so
// that this header needs no image library:
//
//   materials:
//     globe:
//       image:
//         file: earth.png             # the diffuse (and ambient) colour's texture
//         specular_file: shine.png    # optional: the specular colour's
//         base: {phong: {specular: [0.3, 0.3, 0.3], shininess: 40}}   # or a phong material's name
//         scale: [2, 1]               # or one number: the image repeats so often over the map
//         offset: [0.25, 0]
//         wrap: periodic              # clamp, black, mirror
//         encoding: auto              # srgb, linear
//
// Files are read, decoded and MIP-mapped while the scene file is read; a file that cannot be a
// texture is an error at its key.

#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <utility>

#include "../material/textured.hpp"
#include "registry.hpp"

namespace whitted::scene_file {

/// What `image` materials read their files with; none until a program gives one.
inline TextureReader& texture_reader() {
    static TextureReader reader = nullptr;
    return reader;
}

struct ImageMaterialKind {
    static constexpr std::string_view name = "image";
    LightingProperties<double> base;
    std::shared_ptr<const ColourTexture> diffuse, specular;
    TexturePlacement placement;

    static ImageMaterialKind read(const Value& body, const PhongReader& phong) {
        body.expect_map();
        body.expect_keys({"file", "specular_file", "base", "scale", "offset", "wrap", "encoding"});
        ImageMaterialKind k;
        // The Phong set the textures scale; without one, the image's own colours, as a phong
        // material's defaults otherwise.
        k.base.diffuse = Rgb<double>(1.0);
        if (body.has("base")) k.base = phong(body["base"]);
        if (body.has("scale")) {
            const auto [u, v] = pair_of(body["scale"], 1e-9);
            k.placement.scale_u = u;
            k.placement.scale_v = v;
        }
        if (body.has("offset")) {
            const auto [u, v] = pair_of(body["offset"], 0);
            k.placement.offset_u = u;
            k.placement.offset_v = v;
        }
        const TextureWrap wrap = body.has("wrap") ? wrap_of(body["wrap"]) : TextureWrap::periodic;
        const TextureEncoding encoding = body.has("encoding") ? encoding_of(body["encoding"]) : TextureEncoding::automatic;
        if (!body.has("file") && !body.has("specular_file")) body.fail("needs a file (the diffuse colour's texture) or a specular_file");
        if (body.has("file")) k.diffuse = texture(body["file"], encoding, wrap);
        if (body.has("specular_file")) k.specular = texture(body["specular_file"], encoding, wrap);
        return k;
    }
    template <class T>
    Textured<T> material() const {
        return Textured<T>(splat<T>(base), diffuse, specular, placement);
    }

private:
    /// A number (the same for u and v) or a list of two; scales are non-zero (`least` their
    /// magnitude), offsets any finite number.
    static std::pair<double, double> pair_of(const Value& v, double least) {
        const auto one = [&](const Value& x) {
            const double d = x.number(-1e9, 1e9);
            if (std::fabs(d) < least) x.fail("must not be zero");
            return d;
        };
        if (!v.is_sequence()) {
            const double d = one(v);
            return {d, d};
        }
        if (v.size() != 2) v.fail("must be a number or a list of two (u, v)");
        return {one(v.at(0)), one(v.at(1))};
    }
    static TextureWrap wrap_of(const Value& v) {
        const std::string s = v.string();
        if (s == "periodic") return TextureWrap::periodic;
        if (s == "clamp") return TextureWrap::clamp;
        if (s == "black") return TextureWrap::black;
        if (s == "mirror") return TextureWrap::mirror;
        v.fail("must be periodic, clamp, black or mirror, not '" + s + "'");
    }
    static TextureEncoding encoding_of(const Value& v) {
        const std::string s = v.string();
        if (s == "auto") return TextureEncoding::automatic;
        if (s == "srgb") return TextureEncoding::srgb;
        if (s == "linear") return TextureEncoding::linear;
        v.fail("must be auto, srgb or linear, not '" + s + "'");
    }
    static std::shared_ptr<const ColourTexture> texture(const Value& v, TextureEncoding encoding, TextureWrap wrap) {
        const std::string file_name = v.string();
        if (file_name.empty()) v.fail("must name an image file");
        if (!texture_reader()) v.fail("names an image, and this program cannot read images as textures (it has no texture reader)");
        const std::filesystem::path path = (std::filesystem::path(v.file()).parent_path() / file_name).lexically_normal();
        try {
            return texture_reader()(path, encoding, wrap);
        } catch (const TextureImageError& e) {
            v.fail(e.what());
        }
    }
};

inline const RegisterMaterial<ImageMaterialKind> register_image_material;

}  // namespace whitted::scene_file
