// The lab's fixed scenes rendered by the core alone, as 8-bit sRGB PPM files: the same program
// built by different toolchains (GCC for x86-64, Clang with libc++, GCC for AArch64) must draw
// the same pictures, within 2/255 per channel (libm's last bits and the lanes' fused operations
// differ between targets; see docs/portability.md).
//
//   whitted-lab-pictures render DIR       writes DIR/<scene>.ppm for every fixed scene
//   whitted-lab-pictures compare DIR DIR  the largest channel difference of each pair; exit 1
//                                         if one exceeds 2/255
//   whitted-lab-pictures time FRAMES      the median time of FRAMES 640×480 frames of each
//                                         scene (bench/lane_backends.sh compares toolchains)
#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include <common/lanes_description.hpp>
#include <scenes/lab_scenes.hpp>
#include <whitted/render/srgb.hpp>

namespace {

constexpr int width = 160, height = 120;
constexpr int tolerance = 2;  // of 255

void write_ppm(const whitted::Image& image, const std::string& path) {
    std::ofstream out(path, std::ios::binary);
    out << "P6\n" << image.width() << ' ' << image.height() << "\n255\n";
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const whitted::Rgb<float> c = image.at(x, y);
            const char rgb[3] = {char(whitted::linear_to_srgb8(c.r)), char(whitted::linear_to_srgb8(c.g)),
                                 char(whitted::linear_to_srgb8(c.b))};
            out.write(rgb, 3);
        }
    if (!out) throw std::runtime_error("cannot write " + path);
}

std::vector<unsigned char> read_ppm_pixels(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::string magic;
    int w = 0, h = 0, max = 0;
    in >> magic >> w >> h >> max;
    in.get();
    if (!in || magic != "P6" || w != width || h != height || max != 255)
        throw std::runtime_error(path + ": not a " + std::to_string(width) + "x" + std::to_string(height) + " PPM");
    std::vector<unsigned char> pixels(std::size_t(w) * std::size_t(h) * 3);
    in.read(reinterpret_cast<char*>(pixels.data()), std::streamsize(pixels.size()));
    if (!in) throw std::runtime_error(path + ": truncated");
    return pixels;
}

/// For each fixed scene at w×h: f(name, image, draw), where draw() renders the scene into image.
/// Names the lanes first.
template <class F>
void for_each_scene_frame(int w, int h, F&& f) {
    std::cout << "lanes: " << whitted::cli::lanes_description() << '\n';
    for (const std::string_view name : whitted::scenes::fixed_scene_names()) {
        whitted::scenes::with_fixed_lab_scene<float>(name, 0.35, [&](const auto& lab) {
            whitted::Image image(w, h);
            const auto camera = lab.rig.camera(float(w) / float(h));
            f(std::string(name), image, [&] { whitted::render(lab.scene, camera, whitted::Settings{}, image); });
        });
    }
}

int render_all(const std::string& dir) {
    for_each_scene_frame(width, height, [&](const std::string& name, const whitted::Image& image, auto draw) {
        draw();
        write_ppm(image, dir + "/" + name + ".ppm");
    });
    return 0;
}

int compare_all(const std::string& a, const std::string& b) {
    int worst = 0;
    for (const std::string_view scene : whitted::scenes::fixed_scene_names()) {
        const std::string name = std::string(scene) + ".ppm";
        const std::vector<unsigned char> pa = read_ppm_pixels(a + "/" + name), pb = read_ppm_pixels(b + "/" + name);
        int largest = 0;
        std::size_t differing = 0;
        for (std::size_t i = 0; i < pa.size(); ++i) {
            const int d = std::abs(int(pa[i]) - int(pb[i]));
            largest = std::max(largest, d);
            differing += d != 0 ? 1 : 0;
        }
        std::cout << scene << ": largest channel difference " << largest << "/255, " << differing << " of "
                  << pa.size() << " channels differ\n";
        worst = std::max(worst, largest);
    }
    return worst <= tolerance ? 0 : 1;
}

int time_all(int frames) {
    if (frames < 1) throw std::runtime_error("time: FRAMES must be a positive count");
    for_each_scene_frame(640, 480, [&](const std::string& name, const whitted::Image&, auto draw) {
        std::vector<double> ms;
        for (int f = 0; f < frames; ++f) {
            const auto start = std::chrono::steady_clock::now();
            draw();
            ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
        }
        std::nth_element(ms.begin(), ms.begin() + std::ptrdiff_t(ms.size() / 2), ms.end());
        std::cout << name << ": " << ms[ms.size() / 2] << " ms\n";
    });
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        const std::string mode = argc > 1 ? argv[1] : "";
        if (mode == "render" && argc == 3) return render_all(argv[2]);
        if (mode == "compare" && argc == 4) return compare_all(argv[2], argv[3]);
        if (mode == "time" && argc == 3) return time_all(std::atoi(argv[2]));
        std::cerr << "usage: whitted-lab-pictures render DIR | compare DIR DIR | time FRAMES\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "whitted-lab-pictures: " << e.what() << '\n';
        return 2;
    }
}
