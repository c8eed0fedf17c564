// Image textures (io/image_texture.hpp) through OpenImageIO's TextureSystem: texels looked up
// exactly at their centres, MIP levels that keep the image's mean, sRGB files decoded to
// linear light before anything is averaged, bad files refused by name; and, rendered, a
// filtered texture nearer a 64-sample point-sampled reference than one point sample, and still
// from frame to frame at grazing angles where point samples shimmer. The scene files' `image`
// materials (scene_file/image_material.hpp) read through the same reader.

#include <catch2/catch.hpp>

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <whitted/io/image_texture.hpp>
#include <whitted/scene_file/image_material.hpp>
#include <whitted/scene_file/scene_file.hpp>
#include <whitted/whitted.hpp>

#include "scratch_directory.hpp"

using namespace whitted;
using test::scratch;
namespace fs = std::filesystem;

namespace {

/// Random linear texels, 3 a texel.
std::vector<float> random_texels(int width, int height, unsigned seed) {
    std::mt19937 engine(seed);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::vector<float> rgb(std::size_t(width) * std::size_t(height) * 3);
    for (float& v : rgb) v = unit(engine);
    return rgb;
}

/// The mean of one channel (0 red, 1 green, 2 blue) of linear texels, in double.
double channel_mean(const std::vector<float>& rgb, std::size_t channel) {
    double sum = 0;
    for (std::size_t i = channel; i < rgb.size(); i += 3) sum += double(rgb[i]);
    return sum / double(rgb.size() / 3);
}

/// An 8-bit image file written by OpenImageIO (`channels` of each texel from `value`).
void write_8bit(const fs::path& path, int width, int height, int channels, const std::function<std::uint8_t(int, int, int)>& value) {
    std::vector<std::uint8_t> pixels(std::size_t(width) * std::size_t(height) * std::size_t(channels));
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            for (int c = 0; c < channels; ++c) pixels[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * std::size_t(channels) + std::size_t(c)] = value(x, y, c);
    auto out = OIIO::ImageOutput::create(path.string());
    REQUIRE(out);
    REQUIRE(out->open(path.string(), OIIO::ImageSpec(width, height, channels, OIIO::TypeDesc::UINT8)));
    REQUIRE(out->write_image(OIIO::TypeDesc::UINT8, pixels.data()));
    REQUIRE(out->close());
}

/// The sRGB transfer function's inverse, from its definition (IEC 61966-2-1), in double.
double srgb_decoded(double encoded) { return encoded <= 0.04045 ? encoded / 12.92 : std::pow((encoded + 0.055) / 1.055, 2.4); }

}  // namespace

TEST_CASE("without a footprint, a lookup at a texel's centre is that texel (u from the left, v from the bottom)", "[texture]") {
    const int w = 16, h = 8;
    const std::vector<float> rgb = random_texels(w, h, 3);
    const auto texture = ImageTexture::from_linear(rgb, w, h);
    CHECK(texture->width() == w);
    CHECK(texture->height() == h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (const bool filter : {false, true}) {
                const Rgb<float> c = texture->colour({(x + 0.5) / w, 1.0 - (y + 0.5) / h, 0, 0}, filter);
                const std::size_t i = (std::size_t(y) * w + std::size_t(x)) * 3;
                CHECK(c.r == Approx(rgb[i]).margin(1e-5));
                CHECK(c.g == Approx(rgb[i + 1]).margin(1e-5));
                CHECK(c.b == Approx(rgb[i + 2]).margin(1e-5));
            }
    // Periodic by default: a whole turn further along, the same texel, far out as in near.
    const Rgb<float> near = texture->colour({2.5 / w, 0.3, 0, 0}, false);
    const Rgb<float> far = texture->colour({2.5 / w + 1e6, 0.3 - 3e5, 0, 0}, false);
    CHECK(far.r == Approx(near.r).margin(1e-4));
}

TEST_CASE("MIP levels halve to one texel and keep the mean, which a footprint wider than the image sees", "[texture]") {
    const int n = 64;
    const std::vector<float> rgb = random_texels(n, n, 5);
    const double mean = channel_mean(rgb, 0);
    const auto texture = ImageTexture::from_linear(rgb, n, n);
    CHECK(texture->mip_levels() == 7);  // 64, 32, ..., 1
    CHECK(double(texture->mean().r) == Approx(mean).margin(1e-6));  // the last level, 2 × 2 means of 2 × 2 means
    CHECK(ImageTexture::from_linear(random_texels(37, 20, 1), 37, 20)->mip_levels() == 6);  // 37×20, 18×10, 9×5, 4×2, 2×1, 1×1
    for (const double u : {0.1, 0.45, 0.8}) {
        const Rgb<float> wide = texture->colour({u, 0.6, 2.0, 0, 0, 2.0}, true);
        CHECK(double(wide.r) == Approx(mean).margin(2e-3));
    }
    // A footprint a few texels wide averages them: the variance across lookups falls.
    const auto spread_of = [&](double width) {
        double sum = 0, squares = 0;
        const int k = 200;
        for (int i = 0; i < k; ++i) {
            const double v = double(texture->colour({(i * 0.6180339887) - std::floor(i * 0.6180339887), 0.37, width, 0, 0, width}, true).r);
            sum += v;
            squares += v * v;
        }
        return std::sqrt(std::max(0.0, squares / k - (sum / k) * (sum / k)));
    };
    CHECK(spread_of(4.0 / n) < 0.5 * spread_of(0.0));
}

TEST_CASE("a lookup at a point or with a footprint that is not finite gives the image's mean, never a NaN", "[texture][errors]") {
    const int n = 16;
    const std::vector<float> rgb = random_texels(n, n, 9);
    const double mean = channel_mean(rgb, 1);
    const auto texture = ImageTexture::from_linear(rgb, n, n);
    const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
    for (const TextureCoordinates<double> at : {TextureCoordinates<double>{nan, 0.5}, TextureCoordinates<double>{0.5, inf},
                                                TextureCoordinates<double>{0.5, 0.5, inf, 0, 0, 0.1}, TextureCoordinates<double>{0.5, 0.5, 0, nan, 0.1, 0}})
        for (const bool filter : {true, false}) {
            const Rgb<float> c = texture->colour(at, filter);
            CHECK(std::isfinite(c.r));
            CHECK(double(c.g) == Approx(mean).margin(1e-5));
        }
}

TEST_CASE("an 8-bit sRGB file is decoded to linear light before it is filtered; encoding: linear keeps its values", "[texture]") {
    const fs::path checker = scratch("checker.png");
    // Black and white texels in a checkerboard: light averages to a half, its encoding to 0.5
    // encoded, which is 0.214 of the light.
    write_8bit(checker, 32, 32, 3, [](int x, int y, int) { return std::uint8_t((x + y) % 2 ? 255 : 0); });
    const auto light = ImageTexture::read(checker);
    CHECK(double(light->colour({0.3, 0.3, 1.0, 0, 0, 1.0}, true).g) == Approx(0.5).margin(0.01));
    const fs::path grey = scratch("grey.png");
    write_8bit(grey, 4, 4, 1, [](int, int, int) { return std::uint8_t(128); });
    CHECK(double(ImageTexture::read(grey)->colour({0.5, 0.5, 0, 0}, false).b) == Approx(srgb_decoded(128.0 / 255.0)).epsilon(1e-5));
    CHECK(double(ImageTexture::read(grey, TextureEncoding::linear)->colour({0.5, 0.5, 0, 0}, false).r) == Approx(128.0 / 255.0).epsilon(1e-5));
    CHECK(double(ImageTexture::read(grey, TextureEncoding::srgb)->colour({0.5, 0.5, 0, 0}, false).r) == Approx(srgb_decoded(128.0 / 255.0)).epsilon(1e-5));
}

TEST_CASE("a file that cannot be a texture is refused, naming it and what is wrong", "[texture][errors]") {
    CHECK_THROWS_WITH(ImageTexture::read(scratch("absent.png")), Catch::Contains("absent.png': no such file"));
    CHECK_THROWS_WITH(ImageTexture::read(scratch()), Catch::Contains("is a directory"));
    const fs::path text = scratch("not-an-image.png");
    std::ofstream(text) << "this is text\n";
    CHECK_THROWS_WITH(ImageTexture::read(text), Catch::StartsWith("cannot read texture '" + text.string() + "': "));
    // A float image with a NaN texel.
    const fs::path nan = scratch("nan.exr");
    {
        std::vector<float> pixels(4 * 2 * 3, 0.5f);
        pixels[(1 * 4 + 2) * 3 + 1] = std::nanf("");
        auto out = OIIO::ImageOutput::create(nan.string());
        REQUIRE(out);
        REQUIRE(out->open(nan.string(), OIIO::ImageSpec(4, 2, 3, OIIO::TypeDesc::FLOAT)));
        REQUIRE(out->write_image(OIIO::TypeDesc::FLOAT, pixels.data()));
        REQUIRE(out->close());
    }
    CHECK_THROWS_WITH(ImageTexture::read(nan), Catch::Contains("texel (2, 1) is not finite"));
    CHECK_THROWS_AS(ImageTexture::from_linear({0.5f, 0.5f}, 1, 1), std::invalid_argument);
}

namespace {

/// A floor under a low camera looking towards the horizon, textured with fine noise (4 texels
/// to a unit, repeated): near the horizon each pixel covers many texels. Ambient light alone,
/// so that a pixel is the texture's colour at its hit.
struct GrazingFloor {
    using Floor = Object<Plane<float>, Textured<float>>;
    Scene<float, Floor> scene;
    explicit GrazingFloor(std::shared_ptr<const ImageTexture> texture) {
        LightingProperties<float> base;
        base.ambient = Rgb<float>(1.0f);
        base.diffuse = Rgb<float>(0.0f);
        base.specular = Rgb<float>(0.0f);
        TexturePlacement placement;
        placement.scale_u = placement.scale_v = 1.0 / 16.0;  // the 64-texel image over 16 units
        scene.add(Floor{Plane<float>({0, 0, 1}, {0, 0, 0}), Textured<float>(base, std::move(texture), nullptr, placement), "floor"});
    }
    Image render_at(float x, int samples, bool filter, int width = 64, int height = 32) const {
        const Camera<float> camera({x, 0, 0.6f}, {x, 10, 0.1f}, 0.5f, float(width) / float(height));
        Settings settings;
        settings.shadows = false;
        settings.reflections = false;
        settings.samples_per_pixel = samples;
        settings.material.texture_filter = filter;
        Image image(width, height);
        REQUIRE(render(scene, camera, settings, image));
        return image;
    }
};

std::shared_ptr<const ImageTexture> noise_texture() {
    const int n = 64;
    return ImageTexture::from_linear(random_texels(n, n, 11), n, n, "noise");
}

/// Shimmer: how much a render's error against the converged picture changes from one frame to
/// the next, mean over pixels and frames (the picture itself may move; its error should not
/// jump about).
double shimmer(const std::vector<Image>& frames, const std::vector<Image>& converged) {
    double sum = 0;
    std::size_t count = 0;
    for (std::size_t k = 0; k + 1 < frames.size(); ++k) {
        for (int y = 0; y < frames[k].height(); ++y)
            for (int x = 0; x < frames[k].width(); ++x) {
                const double e0 = double(frames[k].at(x, y).g) - double(converged[k].at(x, y).g);
                const double e1 = double(frames[k + 1].at(x, y).g) - double(converged[k + 1].at(x, y).g);
                sum += std::fabs(e1 - e0);
                ++count;
            }
    }
    return sum / double(count);
}

}  // namespace

TEST_CASE("a filtered texture is nearer a 64-sample point-sampled reference than one point sample is", "[texture][render][filter]") {
    const GrazingFloor floor(noise_texture());
    const Image reference = floor.render_at(0.0f, 64, false);
    const double point = difference(floor.render_at(0.0f, 1, false), reference).rms;
    const double filtered = difference(floor.render_at(0.0f, 1, true), reference).rms;
    INFO("RMS against the reference: point-sampled " << point << ", filtered " << filtered);
    CHECK(point > 0.05);  // the noise aliases: the test can tell
    CHECK(filtered < 0.6 * point);
}

TEST_CASE("a filtered texture seen at grazing angles does not shimmer from frame to frame as point samples do", "[texture][render][filter]") {
    const GrazingFloor floor(noise_texture());
    // The camera slides sideways by a fifth of a texel a frame.
    std::vector<Image> point, filtered, reference;
    for (int k = 0; k < 6; ++k) {
        const float x = 0.05f * float(k);
        point.push_back(floor.render_at(x, 1, false));
        filtered.push_back(floor.render_at(x, 1, true));
        reference.push_back(floor.render_at(x, 64, false));
    }
    const double still_point = shimmer(point, reference), still_filtered = shimmer(filtered, reference);
    INFO("mean change of the error a frame: point-sampled " << still_point << ", filtered " << still_filtered);
    CHECK(still_point > 0.01);  // point samples shimmer: the test can tell
    CHECK(still_filtered < 0.5 * still_point);
}

TEST_CASE("scene files' image materials read their files relative to the scene file, and name a bad one at its key", "[texture][scene_file]") {
    scene_file::texture_reader() = &read_image_texture;
    const fs::path dir = scratch("scene");
    fs::create_directories(dir / "maps");
    write_8bit(dir / "maps" / "wood.png", 8, 8, 3, [](int x, int, int c) { return std::uint8_t(c == 0 ? 30 * x : 200); });
    const auto scene_text = [](const std::string& material) {
        return "materials:\n  textured:\n    image: " + material +
               "\nobjects:\n  - {shape: {sphere: {centre: [0, 0, 1], radius: 1}}, material: textured}\n"
               "  - {shape: {plane: {normal: [0, 0, 1]}}, material: textured}\n";
    };
    const std::string file = (dir / "scene.yaml").string();
    const scene_file::LoadedScene loaded =
        scene_file::parse(scene_text("{file: maps/wood.png, base: {phong: {specular: 0.5}}, scale: [2, 1], wrap: clamp}"), file);
    REQUIRE(loaded.scene.objects.size() == 2);
    // The material the description holds, asked at texel (3, 4)'s centre: the image's red there
    // (30 · 3 of 255, sRGB) times the base's diffuse (a phong set's default, 0.7), scaled
    // twice along u.
    const MaterialDescription& described = loaded.scene.materials.at(loaded.scene.objects[0].material);
    const auto* custom = std::get_if<std::shared_ptr<const CustomMaterialDescription>>(&described.model);
    REQUIRE(custom);
    const ErasedMaterial<float> material = (*custom)->material(std::type_identity<float>{});
    CHECK(material.reads_texture_coordinates());
    SurfacePoint<float> p;
    p.texture = {float(3.5 / 8 / 2), float(1 - 4.5 / 8)};
    const LightingProperties<float> props = material.properties(p, MaterialOptions{});
    CHECK(double(props.diffuse.r) == Approx(0.7 * srgb_decoded(90.0 / 255.0)).epsilon(1e-4));
    CHECK(double(props.specular.r) == Approx(0.5));

    const auto error_of = [&](const std::string& entry) {
        try {
            scene_file::parse(scene_text(entry), file);
        } catch (const scene_file::SceneFileError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    CHECK_THAT(error_of("{file: maps/absent.png}"), Catch::Contains("scene.yaml:3:") && Catch::Contains("absent.png': no such file"));
    CHECK_THAT(error_of("{file: maps/wood.png, wrap: around}"), Catch::Contains("must be periodic, clamp, black or mirror, not 'around'"));
    CHECK_THAT(error_of("{file: maps/wood.png, scale: 0}"), Catch::Contains("must not be zero"));
    CHECK_THAT(error_of("{base: {phong: {diffuse: [1, 1, 1]}}}"), Catch::Contains("needs a file"));
    scene_file::texture_reader() = nullptr;
    CHECK_THAT(error_of("{file: maps/wood.png}"), Catch::Contains("cannot read images as textures"));
    scene_file::texture_reader() = &read_image_texture;
}
