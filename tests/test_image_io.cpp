#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <random>

#include <whitted/io/image_io.hpp>

using namespace whitted;
namespace fs = std::filesystem;

namespace {
fs::path scratch(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / ("whitted-io-tests-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    return dir / name;
}

Image random_image(int w, int h, unsigned seed, float hi) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(0.0f, hi);
    Image image(w, h);
    for (auto& p : image.pixels()) p = {u(rng), u(rng), u(rng)};
    return image;
}
}  // namespace

TEST_CASE("an EXR round-trips linear float pixels exactly", "[io]") {
    const Image image = random_image(37, 23, 1, 8.0f);
    const fs::path path = scratch("roundtrip.exr");
    write_image(image, path);
    const Image back = read_image(path);
    REQUIRE(back.width() == 37);
    REQUIRE(back.height() == 23);
    CHECK(back.pixels() == image.pixels());
}

TEST_CASE("a PNG round-trips within 8-bit sRGB quantisation", "[io]") {
    const Image image = random_image(31, 17, 2, 1.0f);
    const fs::path path = scratch("roundtrip.png");
    write_image(image, path);
    const Image back = read_image(path);
    REQUIRE(back.width() == 31);
    for (std::size_t i = 0; i < image.pixels().size(); ++i) {
        const Rgb<float> a = image.pixels()[i], b = back.pixels()[i];
        // In the encoded domain the error is at most half a step.
        for (auto [x, y] : {std::pair{a.r, b.r}, {a.g, b.g}, {a.b, b.b}})
            REQUIRE(std::fabs(linear_to_srgb(x) - linear_to_srgb(y)) <= 0.5f / 255.0f + 1e-6f);
    }
}

TEST_CASE("values outside [0, 1] and NaN are clamped in 8-bit output", "[io]") {
    Image image(3, 1);
    image.at(0, 0) = {-1.0f, 2.0f, std::nanf("")};
    const fs::path path = scratch("clamped.png");
    write_image(image, path);
    const Image back = read_image(path);
    CHECK(back.at(0, 0).r == 0.0f);
    CHECK(back.at(0, 0).g == Approx(1.0f));
    CHECK(back.at(0, 0).b == 0.0f);
}

TEST_CASE("a failed write names the file and leaves nothing behind", "[io]") {
    const Image image(4, 4);
    CHECK_THROWS_WITH(write_image(image, "/nonexistent-dir/out.png"), Catch::Contains("/nonexistent-dir/out.png"));
    CHECK_THROWS_WITH(write_image(image, scratch("out.notaformat")), Catch::Contains("no image format"));

    // The target is a directory: the data is written, the rename fails, the partial file goes.
    const fs::path blocker = scratch("blocked.png");
    fs::create_directories(blocker);
    CHECK_THROWS_AS(write_image(image, blocker), ImageIoError);
    CHECK(fs::is_directory(blocker));
    CHECK_FALSE(fs::exists(fs::path(blocker).concat(".partial")));
}

TEST_CASE("a failed write keeps the previous file intact", "[io]") {
    const fs::path path = scratch("keep.exr");
    const Image first = random_image(5, 5, 3, 1.0f);
    write_image(first, path);
    // An image of zero size cannot be written; the old file must survive untouched.
    CHECK_THROWS(write_image(Image{}, path));
    CHECK(read_image(path).pixels() == first.pixels());
}

TEST_CASE("reading a missing file is a clear error", "[io]") {
    CHECK_THROWS_WITH(read_image("/nonexistent-dir/in.exr"), Catch::Contains("cannot read"));
}

TEST_CASE("sRGB encoding inverts its decoding", "[io]") {
    for (int i = 0; i <= 255; ++i) {
        const float encoded = float(i) / 255.0f;
        CHECK(linear_to_srgb8(srgb_to_linear(encoded)) == i);
    }
}
