#include <catch2/catch.hpp>

#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <system_error>
#include <vector>

#include <whitted/io/image_io.hpp>

#include "scratch_directory.hpp"

using namespace whitted;
namespace fs = std::filesystem;

namespace {
using test::scratch;

Image random_image(int w, int h, unsigned seed, float hi) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(0.0f, hi);
    Image image(w, h);
    for (auto& p : image.pixels()) p = {u(rng), u(rng), u(rng)};
    return image;
}

/// The writers' temporary files in `dir` (".NAME.whitted-HOST-PID.XXXXXX") and the old fixed name (NAME.partial).
std::vector<fs::path> temporaries_in(const fs::path& dir) {
    std::vector<fs::path> found;
    for (const auto& entry : fs::directory_iterator(dir)) {
        const std::string name = entry.path().filename().string();
        if ((name.size() > 8 && name[0] == '.' && name[name.size() - 7] == '.') || entry.path().extension() == ".partial")
            found.push_back(entry.path());
    }
    return found;
}

/// `image` as it reads back from a file of `path`'s format (8-bit quantisation included).
Image read_image_via(const Image& image, const fs::path& path) {
    write_image(image, path);
    return read_image(path);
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

    CHECK_THROWS_WITH(write_image(image, scratch("no-extension")), Catch::Contains("no extension"));
    CHECK_THROWS_WITH(write_image(image, scratch("x.sgi")), Catch::Contains("cannot be written safely"));

    // The target is a directory: refused before anything is written.
    const fs::path blocker = scratch("blocked.png");
    fs::create_directories(blocker);
    CHECK_THROWS_WITH(write_image(image, blocker), Catch::Contains("it is a directory"));
    CHECK(fs::is_directory(blocker));
    CHECK(temporaries_in(blocker.parent_path()).empty());
}

TEST_CASE("an image file is checked when it is opened, before the image exists", "[io]") {
    CHECK_THROWS_WITH(ImageFile("/nonexistent-dir/later.exr"), Catch::Contains("directory '/nonexistent-dir' does not exist"));
    CHECK_THROWS_WITH(ImageFile(scratch("later.bogus")), Catch::Contains("no image format for extension '.bogus'"));
    // Opened but never written (the program failed in between): nothing is left.
    const fs::path dir = scratch("opened-only");
    fs::create_directories(dir);
    { const ImageFile unused(dir / "later.png"); }
    CHECK(fs::is_empty(dir));
}

TEST_CASE("a cancelled write leaves the previous file and no temporary", "[io]") {
    const fs::path dir = scratch("cancelled");
    fs::create_directories(dir);
    const fs::path path = dir / "image.exr";
    const Image first = random_image(6, 4, 4, 1.0f);
    write_image(first, path);
    const std::atomic<bool> cancel{true};
    ImageFile file(path);
    CHECK_THROWS_AS(file.write(random_image(6, 4, 5, 1.0f), &cancel), WriteCancelled);
    CHECK(read_image(path).pixels() == first.pixels());
    CHECK(temporaries_in(dir).empty());
}

TEST_CASE("encoders stop at a raised cancel flag, and encode whole in bands when it stays down", "[io]") {
    // Taller than several bands of either encoder, so a band loop that lost rows shows.
    const Image image = random_image(40, 1000, 9, 1.0f);
    const std::atomic<bool> raised{true}, down{false};
    CHECK_THROWS_AS(encode_exr(image, scratch("c.exr"), {}, nullptr, &raised), WriteCancelled);
    CHECK_THROWS_AS(encode_png(image, scratch("c.png"), nullptr, &raised), WriteCancelled);
    CHECK(encode_exr(image, scratch("c.exr"), {}, nullptr, &down) == encode_exr(image, scratch("c.exr")));
    CHECK(encode_png(image, scratch("c.png"), nullptr, &down) == encode_png(image, scratch("c.png")));
    for (const char* name : {"c.tif", "c.jpg", "c.hdr"}) {  // through OpenImageIO, float and 8-bit
        INFO(name);
        const fs::path other = scratch(name);
        CHECK_THROWS_AS(encode_image_file(image, other, {}, nullptr, openimageio_formats(), &raised), WriteCancelled);
        // Decoded, not byte for byte: OpenImageIO stamps a TIFF with the second it is written,
        // and two encodings may straddle one (a sanitizer build takes seconds for each).
        const auto decoded = [&](const std::vector<std::byte>& bytes, const char* copy) {
            const fs::path at = scratch(std::string(copy) + name);
            std::ofstream(at, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
            return read_image(at).pixels();
        };
        CHECK(decoded(encode_image_file(image, other, {}, nullptr, openimageio_formats(), &down), "banded-") ==
              decoded(encode_image(image, other), "whole-"));
    }
    const fs::path path = scratch("banded.exr");
    write_image(image, path);
    CHECK(read_image(path).pixels() == image.pixels());
}

TEST_CASE("writers of one destination use distinct temporaries, and the last commit wins whole", "[io]") {
    const fs::path dir = scratch("concurrent");
    fs::create_directories(dir);
    const fs::path path = dir / "shared.png";
    ImageFile a(path), b(path);
    CHECK(temporaries_in(dir).size() == 2);
    const Image image_a = random_image(8, 8, 6, 1.0f), image_b = random_image(8, 8, 7, 1.0f);
    a.write(image_a);
    b.write(image_b);
    const Image back = read_image(path);
    CHECK(back.pixels() == read_image_via(image_b, dir / "expected-b.png").pixels());
    CHECK(temporaries_in(dir).empty());
}

TEST_CASE("a new file gets the mode the umask gives, a replaced file keeps its own", "[io]") {
    const fs::path dir = scratch("modes");
    fs::create_directories(dir);
    const mode_t saved = ::umask(027);
    write_image(Image(2, 2), dir / "new.png");
    ::umask(saved);
    CHECK((fs::status(dir / "new.png").permissions() & fs::perms::all) ==
          (fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read));
    fs::permissions(dir / "new.png", fs::perms::owner_read | fs::perms::owner_write | fs::perms::others_read);
    write_image(Image(3, 3), dir / "new.png");
    CHECK((fs::status(dir / "new.png").permissions() & fs::perms::all) ==
          (fs::perms::owner_read | fs::perms::owner_write | fs::perms::others_read));
}

TEST_CASE("a write through a symbolic link replaces the link's target and keeps the link", "[io]") {
    const fs::path dir = scratch("linked");
    fs::remove_all(dir);
    fs::create_directories(dir / "real");
    fs::create_directories(dir / "links");
    fs::create_symlink("../real/image.exr", dir / "links" / "image.exr");
    const Image image = random_image(3, 3, 8, 2.0f);
    write_image(image, dir / "links" / "image.exr");
    CHECK(fs::is_symlink(dir / "links" / "image.exr"));
    CHECK(read_image(dir / "real" / "image.exr").pixels() == image.pixels());
}

TEST_CASE("a destination that is a device, a FIFO or a socket is refused, directly or through a link", "[io]") {
    const fs::path dir = scratch("special");
    fs::remove_all(dir);
    fs::create_directories(dir);
    const fs::path fifo = dir / "pipe.png";
    REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
    const fs::path socket_path = dir / "socket.png";
    const int socket_fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
    REQUIRE(socket_fd >= 0);
    sockaddr_un address{};
    address.sun_family = AF_UNIX;
    REQUIRE(socket_path.native().size() < sizeof address.sun_path);
    std::copy(socket_path.native().begin(), socket_path.native().end(), address.sun_path);
    REQUIRE(::bind(socket_fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) == 0);
    fs::create_symlink("/dev/null", dir / "null.exr");
    fs::create_symlink("pipe.png", dir / "to-pipe.png");

    const Image image = random_image(2, 2, 3, 1.0f);
    CHECK_THROWS_WITH(AtomicFile("/dev/null"), Catch::Contains("cannot write '/dev/null': it is a character device, not a regular file"));
    CHECK_THROWS_AS(ImageFile(dir / "null.exr"), NotARegularFile);
    CHECK_THROWS_WITH(ImageFile(dir / "null.exr"), Catch::Contains("it is a character device ('/dev/null'), not a regular file"));
    CHECK_THROWS_WITH(ImageFile(fifo), Catch::EndsWith("it is a FIFO, not a regular file"));
    CHECK_THROWS_WITH(ImageFile(dir / "to-pipe.png"), Catch::Contains("it is a FIFO"));
    CHECK_THROWS_WITH(ImageFile(socket_path), Catch::EndsWith("it is a socket, not a regular file"));
    CHECK_THROWS_AS(write_image(image, fifo), NotARegularFile);
    ::close(socket_fd);
    // Nothing was replaced and nothing is left beside them.
    CHECK(fs::is_character_file("/dev/null"));
    CHECK(fs::is_fifo(fifo));
    CHECK(fs::is_socket(socket_path));
    CHECK(fs::is_symlink(dir / "null.exr"));
    CHECK(temporaries_in(dir).empty());
}

TEST_CASE("abandoning the files in flight removes their temporaries, names them, and lets none commit", "[io]") {
    const fs::path dir = scratch("abandoned");
    fs::remove_all(dir);
    fs::create_directories(dir);
    const Image old = random_image(3, 3, 8, 1.0f);
    write_image(old, dir / "kept.png");
    // In a child: abandoning is for a process about to end, and no later write in it commits.
    const pid_t child = ::fork();
    REQUIRE(child >= 0);
    if (child == 0) {
        int failures = 0;
        ImageFile a(dir / "kept.png"), b(dir / "new.exr");
        failures += temporaries_in(dir).size() != 2;
        std::vector<fs::path> lost = abandon_files_in_flight();
        std::sort(lost.begin(), lost.end());
        failures += lost != std::vector<fs::path>{dir / "kept.png", dir / "new.exr"};
        failures += !temporaries_in(dir).empty();
        try {
            a.write(random_image(3, 3, 9, 1.0f));
            ++failures;  // it must not replace kept.png
        } catch (const WriteCancelled&) {
        }
        failures += !abandon_files_in_flight().empty();  // nothing is in flight any more
        ::_exit(failures);
    }
    int status = 0;
    REQUIRE(::waitpid(child, &status, 0) == child);
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 0);
    CHECK(read_image(dir / "kept.png").pixels() == read_image_via(old, dir / "expected.png").pixels());
    CHECK_FALSE(fs::exists(dir / "new.exr"));
    CHECK(temporaries_in(dir).empty());
}

TEST_CASE("a killed writer's temporary is removed by the next writer of that file; a live process's is not", "[io]") {
    const fs::path dir = scratch("stale");
    fs::remove_all(dir);
    fs::create_directories(dir);
    // A pid that has ended: a child that exits at once, waited for.
    const pid_t child = ::fork();
    REQUIRE(child >= 0);
    if (child == 0) ::_exit(0);
    REQUIRE(::waitpid(child, nullptr, 0) == child);
    const std::string host = atomic_file_detail::host_tag();
    const auto temporary = [&](const std::string& name, const std::string& owner_host, long pid) {
        const fs::path path = dir / ("." + name + ".whitted-" + owner_host + "-" + std::to_string(pid) + ".AbC123");
        std::ofstream(path) << "half an image";
        return path;
    };
    const fs::path dead = temporary("frame.png", host, child);
    const fs::path live = temporary("frame.png", host, ::getppid());
    const fs::path other_host = temporary("frame.png", host + "x", child);
    const fs::path other_name = temporary("other.png", host, child);
    const fs::path users = dir / ".frame.png.whitted-notes";
    std::ofstream(users) << "the user's own file";

    write_image(random_image(2, 2, 4, 1.0f), dir / "frame.png");
    CHECK_FALSE(fs::exists(dead));
    CHECK(fs::exists(live));
    CHECK(fs::exists(other_host));
    CHECK(fs::exists(other_name));
    CHECK(fs::exists(users));
    CHECK(fs::exists(dir / "frame.png"));
}

TEST_CASE("every common format is written whole and reads back as the image", "[io]") {
    // A smooth image: lossy encoders keep it close (random noise they would not). Taller than
    // two bands of rows, the last one partial, so a band written twice or lost shows.
    constexpr int height = 150;
    Image image(13, height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < 13; ++x) image.at(x, y) = {float(x) / 12.0f, float(y) / float(height - 1), 0.5f};
    for (const char* ext : {".png", ".exr", ".jpg", ".bmp", ".tif", ".tga", ".ppm", ".webp", ".hdr"}) {
        INFO(ext);
        const fs::path path = scratch(std::string("format") + ext);
        write_image(image, path);
        const Image back = read_image(path);
        REQUIRE(back.width() == 13);
        REQUIRE(back.height() == height);
        // Lossy formats (JPEG, WebP) stay near on average; the others within 8-bit sRGB steps
        // (HDR: its shared exponent, 8 bits of mantissa).
        const bool lossy = std::string(ext) == ".jpg" || std::string(ext) == ".webp";
        double max_error = 0, sum_error = 0;
        for (std::size_t i = 0; i < image.pixels().size(); ++i) {
            const Rgb<float> a = image.pixels()[i], b = back.pixels()[i];
            for (const float e : {std::fabs(a.r - b.r), std::fabs(a.g - b.g), std::fabs(a.b - b.b)}) {
                max_error = std::max(max_error, double(e));
                sum_error += double(e);
            }
        }
        const double mean_error = sum_error / double(3 * image.pixels().size());
        if (lossy) CHECK(mean_error <= 0.08);  // chroma subsampling of a narrow image; a black or grey one is 0.3 off
        else CHECK(max_error <= 0.01);
    }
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

TEST_CASE("an image records how it was made: software, scene, settings, time and camera", "[io][provenance]") {
    Image image(8, 6);
    Provenance p;
    p.software = "whitted test";
    p.scene = "lab-demo";
    p.scene_digest = scene_digest("objects: []\n");
    p.settings = settings_text(Settings{});
    p.scene_time = 0.25;
    p.render_seconds = 1.5;
    set_camera(p, Camera<double>({0, -5, 1}, {0, 0, 1}, 0.8, 8.0 / 6.0));
    CHECK(p.scene_digest.rfind("fnv1a64:", 0) == 0);
    CHECK(p.scene_digest.size() == 8 + 16);
    CHECK(scene_digest("a") != scene_digest("b"));
    for (const char* name : {"picture.exr", "picture.png"}) {
        INFO(name);
        const fs::path path = scratch(name);
        ImageFile(path).write(image, nullptr, {}, &p);
        auto input = OIIO::ImageInput::open(path.string());
        REQUIRE(input);
        const OIIO::ImageSpec& spec = input->spec();
        CHECK(spec.get_string_attribute("Software") == "whitted test");
        CHECK(spec.get_string_attribute("whitted:scene") == "lab-demo");
        CHECK(spec.get_string_attribute("whitted:sceneDigest") == p.scene_digest);
        CHECK(spec.get_string_attribute("whitted:settings") == p.settings);
        if (std::string(name).ends_with(".exr")) {
            CHECK(spec.get_float_attribute("whitted:renderSeconds") == 1.5f);
            CHECK(spec.get_float_attribute("whitted:sceneTime") == 0.25f);
            const OIIO::ParamValue* m = spec.find_attribute("worldToNDC", OIIO::TypeMatrix44);
            REQUIRE(m);
            const float* f = static_cast<const float*>(m->data());
            for (std::size_t i = 0; i < 16; ++i) CHECK(f[i] == Approx(p.world_to_ndc[i]).margin(1e-6));
            REQUIRE(spec.find_attribute("worldToCamera", OIIO::TypeMatrix44));
        } else {
            CHECK(std::stod(spec.get_string_attribute("whitted:renderSeconds")) == 1.5);
            CHECK_FALSE(spec.get_string_attribute("whitted:worldToNDC").empty());
        }
    }
}

TEST_CASE("EXR and PNG are written without OpenImageIO; other formats need the formats they are given", "[io]") {
    Image image(5, 3);
    image.at(2, 1) = {0.25f, 2.0f, 0.5f};
    const fs::path dir = scratch("direct");
    fs::create_directories(dir);
    ImageFile(dir / "direct.exr").write(image);  // no ImageFormats: OpenEXR and libpng alone
    ImageFile(dir / "direct.png").write(image);
    const Image exr = read_image(dir / "direct.exr");
    CHECK(exr.at(2, 1).g == 2.0f);
    CHECK(read_image(dir / "direct.png").at(2, 1).r == Approx(srgb_to_linear(linear_to_srgb8(0.25f) / 255.0f)));
    CHECK_THROWS_WITH(ImageFile(dir / "direct.jpg"), Catch::Contains("no image format for extension '.jpg' (this program writes .exr and .png)"));
    CHECK_NOTHROW(ImageFile(dir / "through-oiio.jpg", openimageio_formats()));
    CHECK_THROWS_WITH(encode_image_file(image, dir / "region.png", PictureWindow{1, 1, 10, 10}),
                      Catch::Contains("has no data window for a region"));
}
