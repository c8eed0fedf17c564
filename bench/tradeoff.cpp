// whitted-tradeoff: the speed/accuracy study. For each lab scene it renders a high-accuracy
// reference, then sweeps the knobs that trade speed for accuracy one at a time around the
// defaults (and a few joint settings), and records for each configuration the median frame time
// over repeats (with min and max), the error against the reference (RMSE, PSNR and maximum
// absolute error in linear RGB) and the rays cast by kind. Each configuration's image is saved
// as PNG so that bench/tradeoff.py can add NVIDIA's FLIP and draw the Pareto fronts.
//
//   whitted-tradeoff OUT_DIR [--width W --height H --repeats N --scenes a,b,...]

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <whitted/io/image_io.hpp>
#include <whitted/whitted.hpp>

#include "common/options.hpp"
#include "scenes/lab_scenes.hpp"

namespace {
using namespace whitted;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct Config {
    std::string knob;   ///< which knob this row varies ("default", "joint" for several)
    std::string value;  ///< its value, readable
    bool double_precision = false;
    Settings settings;
};

struct Row {
    std::string scene;
    Config config;
    double median_ms, min_ms, max_ms;
    double rmse, psnr, max_error;
    RayCounter rays;
    std::string image;
};

/// Knob `name` of the settings table set to `value` (a knob the table does not have throws).
void set_knob(Settings& s, std::string_view name, double value) { setting(name).set(s, value); }

std::vector<Config> configurations() {
    std::vector<Config> list;
    const Settings base;
    auto add = [&](std::string knob, std::string value, auto change) {
        Config c{std::move(knob), std::move(value), false, base};
        change(c);
        list.push_back(c);
    };
    // One axis per knob, named and spelt as the settings table names and spells it.
    auto axis = [&](std::string_view knob, std::initializer_list<double> values) {
        const SettingRow& row = setting(knob);
        for (const double v : values) add(std::string(knob), row.text(v), [&row, v](Config& c) { row.set(c.settings, v); });
    };
    add("default", "default", [](Config&) {});
    add("precision", "double", [](Config& c) { c.double_precision = true; });
    axis("max_depth", {1, 2, 3, 4, 6, 8});
    axis("min_contribution", {0.1, 0.03, 0.003, 0.001});
    axis("noise_octaves", {1, 2, 8});
    axis("samples_per_pixel", {4, 16});
    axis("ray_offset", {double(RayOffset::fixed_epsilon)});
    axis("fresnel", {double(FresnelModel::schlick), double(FresnelModel::exact)});
    axis("texture_filter", {0});
    // Joint settings around the most promising single knobs.
    auto joint = [&](std::string label, std::initializer_list<std::pair<std::string_view, double>> knobs) {
        add("joint", std::move(label), [knobs = std::vector(knobs)](Config& c) {
            for (const auto& [name, value] : knobs) set_knob(c.settings, name, value);
        });
    };
    joint("spp4+filter-off", {{"samples_per_pixel", 4}, {"texture_filter", 0}});
    joint("depth3+min0.03+oct2", {{"max_depth", 3}, {"min_contribution", 0.03}, {"noise_octaves", 2}});
    // Around the realtime preset (min contribution 0.1).
    joint("min0.1+depth2", {{"min_contribution", 0.1}, {"max_depth", 2}});
    joint("min0.1+depth3", {{"min_contribution", 0.1}, {"max_depth", 3}});
    joint("min0.1+oct2", {{"min_contribution", 0.1}, {"noise_octaves", 2}});
    joint("spp4+depth4", {{"samples_per_pixel", 4}, {"max_depth", 4}});
    joint("spp4+exact", {{"samples_per_pixel", 4}, {"fresnel", double(FresnelModel::exact)}});
    joint("spp16+depth8+min0.001+exact",
          {{"samples_per_pixel", 16}, {"max_depth", 8}, {"min_contribution", 0.001}, {"fresnel", double(FresnelModel::exact)}});
    return list;
}

struct Errors {
    double rmse, psnr, max_error;
};

Errors compare(const Image& a, const Image& reference) {
    const ImageDifference d = difference(a, reference);
    return {d.rms, d.psnr(), d.max};
}

template <class T, class Lab>
Image render_timed(const Lab& lab, const Settings& settings, int width, int height, int repeats, std::vector<double>& ms,
                   RayCounter& rays) {
    Image image(width, height);
    const Camera<T> camera = lab.rig.camera(T(width) / T(height));
    std::vector<RayCounter> counters;
    for (int r = 0; r < repeats; ++r) {
        const auto start = Clock::now();
        render(lab.scene, camera, settings, image, {}, &counters);
        ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
    }
    rays = {};
    for (const auto& c : counters) rays += c;
    return image;
}

template <class T>
Image render_scene(const std::string& name, const Settings& settings, int width, int height, int repeats, std::vector<double>& ms,
                   RayCounter& rays) {
    return scenes::with_lab_scene<T>(name, 0.35, [&](const auto& lab) {
        return render_timed<T>(lab, settings, width, height, repeats, ms, rays);
    });
}

bool scene_has_glass(const std::string& name) { return scenes::lab_description(name)->transmits(); }

}  // namespace

int main(int argc, char** argv) {
    return cli::guarded_main("whitted-tradeoff", [&] {
        if (argc < 2) throw cli::UsageError("usage: whitted-tradeoff OUT_DIR [--width W --height H --repeats N --scenes a,b]");
        const fs::path out = argv[1];
        int width = 160, height = 120, repeats = 5;
        // The lab's four scenes of the registry (csg is a gallery of solids, not the lab's picture).
        std::vector<std::string> scene_names;
        for (const std::string_view name : scenes::fixed_scene_names())
            if (name != "csg") scene_names.emplace_back(name);
        for (int i = 2; i + 1 < argc; i += 2) {
            const std::string_view flag = argv[i], value = argv[i + 1];
            if (flag == "--width") width = cli::parse_number<int>(flag, value);
            else if (flag == "--height") height = cli::parse_number<int>(flag, value);
            else if (flag == "--repeats") repeats = cli::parse_number<int>(flag, value);
            else if (flag == "--scenes") {
                scene_names.clear();
                std::string list(value);
                for (std::size_t start = 0; start <= list.size();) {
                    const std::size_t comma = std::min(list.find(',', start), list.size());
                    scene_names.push_back(list.substr(start, comma - start));
                    start = comma + 1;
                }
            } else throw cli::UsageError("unknown flag '" + std::string(flag) + "'");
        }
        fs::create_directories(out / "images");
        std::vector<Row> rows;
        for (const std::string& scene : scene_names) {
            // The reference: double, error-bound offsets, exact Fresnel where there is glass, deep
            // recursion, no contribution cut-off, 64 stratified samples per pixel, the textures
            // point-sampled (the supersampled truth that filtering approximates).
            Settings reference_settings;
            reference_settings.material.texture_filter = false;
            reference_settings.max_depth = 32;
            reference_settings.min_contribution = 0;
            reference_settings.samples_per_pixel = 64;
            reference_settings.material.noise_octaves = 8;
            if (scene_has_glass(scene)) reference_settings.fresnel = FresnelModel::exact;
            std::vector<double> ms;
            RayCounter rays;
            const Image reference = render_scene<double>(scene, reference_settings, width, height, 1, ms, rays);
            write_image(reference, out / "images" / (scene + "-reference.png"));
            write_image(reference, out / "images" / (scene + "-reference.exr"));
            std::printf("%s: reference in %.0f ms\n", scene.c_str(), ms[0]);
            for (const Config& c : configurations()) {
                std::vector<double> times;
                RayCounter counted;
                const Image image = c.double_precision ? render_scene<double>(scene, c.settings, width, height, repeats, times, counted)
                                                       : render_scene<float>(scene, c.settings, width, height, repeats, times, counted);
                std::sort(times.begin(), times.end());
                const Errors e = compare(image, reference);
                const std::string file = scene + "-" + c.knob + "-" + c.value + ".png";
                write_image(image, out / "images" / file);
                rows.push_back({scene, c, times[times.size() / 2], times.front(), times.back(), e.rmse, e.psnr, e.max_error, counted, file});
                std::printf("  %-18s %-28s %8.2f ms  rmse %.5f  psnr %6.2f  max %.4f\n", c.knob.c_str(), c.value.c_str(),
                            times[times.size() / 2], e.rmse, e.psnr, e.max_error);
                std::fflush(stdout);
            }
        }
        // CSV and JSON of every row.
        std::ofstream csv(out / "tradeoff.csv");
        csv << "scene,knob,value,median_ms,min_ms,max_ms,rmse,psnr,max_error,primary,reflection,transmission,shadow,image\n";
        std::ofstream json(out / "tradeoff.json");
        json << "[\n";
        for (std::size_t i = 0; i < rows.size(); ++i) {
            const Row& r = rows[i];
            char line[512];
            std::snprintf(line, sizeof line, "%s,%s,%s,%.4f,%.4f,%.4f,%.6g,%.4f,%.6g,%llu,%llu,%llu,%llu,%s\n", r.scene.c_str(),
                          r.config.knob.c_str(), r.config.value.c_str(), r.median_ms, r.min_ms, r.max_ms, r.rmse, r.psnr, r.max_error,
                          (unsigned long long)r.rays.primary, (unsigned long long)r.rays.reflection,
                          (unsigned long long)r.rays.transmission, (unsigned long long)r.rays.shadow, r.image.c_str());
            csv << line;
            std::snprintf(line, sizeof line,
                          "  {\"scene\": \"%s\", \"knob\": \"%s\", \"value\": \"%s\", \"median_ms\": %.4f, \"min_ms\": %.4f, "
                          "\"max_ms\": %.4f, \"rmse\": %.6g, \"psnr\": %.4f, \"max_error\": %.6g, \"rays\": {\"primary\": %llu, "
                          "\"reflection\": %llu, \"transmission\": %llu, \"shadow\": %llu}, \"image\": \"%s\"}%s\n",
                          r.scene.c_str(), r.config.knob.c_str(), r.config.value.c_str(), r.median_ms, r.min_ms, r.max_ms, r.rmse,
                          r.psnr, r.max_error, (unsigned long long)r.rays.primary, (unsigned long long)r.rays.reflection,
                          (unsigned long long)r.rays.transmission, (unsigned long long)r.rays.shadow, r.image.c_str(),
                          i + 1 < rows.size() ? "," : "");
            json << line;
        }
        json << "]\n";
        std::printf("wrote %s and %s\n", (out / "tradeoff.csv").string().c_str(), (out / "tradeoff.json").string().c_str());
        return 0;
    });
}
