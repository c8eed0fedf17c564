#pragma once
// The flags whitted-render and whitted-viewer share, as one table of CLI11 options: each
// program adds its own, and the help is generated from the table (defaults shown are the
// values the program starts from). Every option takes effect when it is parsed, in command-line
// order, so `--preset` sets all settings and flags after it adjust them; a flag given twice
// takes its last value. Bad input is a UsageError or a CLI11 parse error naming the flag, one
// line, exit 2 (run_program).

#include <CLI/CLI.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <future>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <whitted/version.hpp>
#include <whitted/render/provenance.hpp>
#include <whitted/scene_file/image_material.hpp>
#include <whitted/scene_file/scene_file.hpp>

#include "image_formats.hpp"
#include "lanes_description.hpp"
#include "options.hpp"

namespace whitted::cli {

/// The names of an enum flag's values: the one list its parsing, validation and help use.
template <class E, std::size_t N>
struct Choices {
    std::array<std::pair<std::string_view, E>, N> entries;

    std::vector<std::string> names() const {
        std::vector<std::string> all;
        for (const auto& [name, value] : entries) all.emplace_back(name);
        return all;
    }
    E value_of(std::string_view name) const {
        for (const auto& [n, value] : entries)
            if (n == name) return value;
        throw UsageError("'" + std::string(name) + "' is not a choice");  // IsMember checked it first
    }
    std::string name_of(E value) const {
        for (const auto& [name, v] : entries)
            if (v == value) return std::string(name);
        return {};
    }
};

inline constexpr Choices<Accel, 3> accel_choices{
    {{{"auto", Accel::automatic}, {"brute", Accel::brute}, {"embree", Accel::embree}}}};
inline constexpr Choices<bool, 2> precision_choices{{{{"float", false}, {"double", true}}}};

/// Rejects NaN and infinities (CLI11 converts "nan" and "inf" like any other number).
inline const CLI::Validator finite_number{[](std::string& text) -> std::string {
                                              const double value = std::strtod(text.c_str(), nullptr);
                                              return std::isfinite(value) ? std::string() : "'" + text + "' is not a finite number";
                                          },
                                          "FINITE"};

/// Takes a whole number in decimal only: CLI11 also reads 0x10, 0o20 and 0b10000 (as 16), and
/// 1e3 and 16.0, which no one means as an image size or a sample count.
inline const CLI::Validator decimal_integer{[](std::string& text) -> std::string {
                                                std::size_t i = !text.empty() && (text[0] == '-' || text[0] == '+') ? 1 : 0;
                                                const bool digits = i < text.size() &&
                                                                    text.find_first_not_of("0123456789", i) == std::string::npos;
                                                return digits ? std::string() : "'" + text + "' is not a whole number in decimal";
                                            },
                                            ""};  // nothing added to the help's INT

/// Sets up `app` so that every option added afterwards takes the last of repeated values; the
/// help flag and the layout of the help. (run_program makes every option take effect as parsed.)
inline void configure(CLI::App& app) {
    app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
    app.set_help_flag("-h,--help", "this text");
    app.get_formatter()->column_width(34);
}

/// An enum flag: parsed and checked against its own list of names, shown with its default.
template <class E, std::size_t N>
CLI::Option* add_choice(CLI::App& app, const std::string& flag, E& target, const Choices<E, N>& choices,
                        const std::string& what) {
    return app
        .add_option_function<std::string>(flag, [&target, &choices](const std::string& name) { target = choices.value_of(name); },
                                          what)
        ->check(CLI::IsMember(choices.names()))
        ->default_str(choices.name_of(target));
}

/// The flag of a knob: --name with '-' for '_', then its older spellings.
inline std::string setting_flags(const SettingRow& row) {
    std::string flags = row.flag();
    for (std::string_view alias : row.aliases)
        if (!alias.empty()) flags += "," + std::string(alias);
    return flags;
}

/// One flag per row of the settings table (render/setting_table.hpp), writing into `s`, its
/// default shown as s holds it now: choices are checked as parsed, ranges by Settings::validate
/// once every flag is in (`validate` in options.hpp). A toggle takes on or off, and its off
/// flag (--no-shadows) stays as a shorthand.
inline void add_setting_flags(CLI::App& app, Settings& s) {
    for (const SettingRow& row : setting_rows) {
        const std::string flags = setting_flags(row);
        const std::string help(row.help);
        const std::string shown = row.text(row.get(s));
        CLI::Option* option = nullptr;
        switch (row.kind) {
        case SettingKind::integer:
            option = app.add_option_function<long long>(flags, [&s, &row](long long v) { row.set(s, double(v)); }, help)
                         ->check(decimal_integer);
            break;
        case SettingKind::number:
            option = app.add_option_function<double>(flags, [&s, &row](double v) { row.set(s, v); }, help)->check(finite_number);
            break;
        case SettingKind::toggle:
        case SettingKind::choice: {
            std::vector<std::string> names;
            if (row.kind == SettingKind::toggle) names = {"on", "off"};
            else
                for (std::size_t i = 0; i < row.choice_count(); ++i) names.emplace_back(row.choices[i]);
            option = app.add_option_function<std::string>(flags, [&s, &row](const std::string& v) { row.set(s, *row.value_named(v)); },
                                                          help)
                         ->check(CLI::IsMember(names));
            if (!row.off_flag.empty())
                app.add_flag_callback(std::string(row.off_flag), [&s, &row] { row.set(s, 0); },
                                      "the same as " + row.flag() + " off");
            break;
        }
        }
        option->default_str(shown);
    }
}

/// Sets the limit `NAME=N` names; an empty string if it did, else what is wrong.
inline std::string set_scene_limit(std::string_view text, scene_file::LoadLimits& limits) {
    std::string names;
    for (const auto& e : scene_file::LoadLimits::entries) names += (names.empty() ? "" : ", ") + std::string(e.name);
    const std::size_t eq = text.find('=');
    if (eq == std::string_view::npos) return "'" + std::string(text.substr(0, 64)) + "' is not NAME=N (names: " + names + ")";
    const std::string_view name = text.substr(0, eq), number = text.substr(eq + 1);
    std::uint64_t value = 0;
    const auto [end, ec] = std::from_chars(number.data(), number.data() + number.size(), value);
    if (ec != std::errc{} || end != number.data() + number.size() || number.empty())
        return "'" + std::string(number.substr(0, 64)) + "' is not a whole number";
    if (!limits.set(name, value)) return "'" + std::string(name.substr(0, 64)) + "' names no limit (names: " + names + ")";
    return "";
}

/// The shared flags, writing into `o`; the defaults shown are o's values now.
inline void add_common_flags(CLI::App& app, CommonOptions& o) {
    Settings& s = o.settings;
    app.add_option("--scene", o.scene, "a scene of the list below, or a scene file (PATH.yaml, docs/scene-format.md)")
        ->capture_default_str();
    app.add_option_function<std::string>("--preset", [&s](const std::string& name) { s = preset(name); },
                                         "realtime, balanced or reference settings; flags after it adjust them")
        ->check(CLI::IsMember(std::vector<std::string>(preset_names.begin(), preset_names.end())));
    app.add_option("--width", o.width, "image width in pixels")->check(decimal_integer)->capture_default_str();
    app.add_option("--height", o.height, "image height in pixels")->check(decimal_integer)->capture_default_str();
    app.add_option("--time", o.time, "animation time in seconds")->check(finite_number)->capture_default_str();
    add_setting_flags(app, s);
    add_choice(app, "--precision", o.double_precision, precision_choices, "scalar type of the tracer");
    app.add_option("--threads", o.threads, "worker threads (0: all cores)")->check(decimal_integer)->capture_default_str();
    add_choice(app, "--accel", o.accel, accel_choices,
               "traversal: Embree's BVH or a loop over objects (auto: Embree from " +
                   std::to_string(embree_crossover_objects) + " objects on)");
    app.add_option_function<double>("--yaw", [&o](double v) { o.yaw = v; }, "camera orbit around the scene's target (radians)")
        ->check(finite_number);
    app.add_option_function<double>("--pitch", [&o](double v) { o.pitch = v; }, "camera elevation (radians)")
        ->check(finite_number);
    app.add_option_function<double>("--distance", [&o](double v) { o.distance = v; }, "camera distance to the target")
        ->check(finite_number);
    // Read before the others with the scene file (read_scene_file); here for --help and checking.
    std::string limits_help = "raise or lower a limit of what a scene file may ask (repeatable):";
    for (const auto& e : scene_file::LoadLimits::entries)
        limits_help += " " + std::string(e.name) + " (" + std::string(e.what) + ", default " +
                       std::to_string(scene_file::LoadLimits{}.*e.value) + ")";
    app.add_option_function<std::vector<std::string>>("--scene-limit", [](const std::vector<std::string>&) {}, limits_help)
        ->type_name("NAME=N")
        ->check([](const std::string& v) {
            scene_file::LoadLimits probe;
            return set_scene_limit(v, probe);
        });
}

/// The scene list, for a help text's footer.
inline std::string scene_list() {
    std::string text = "scenes:\n";
    for (const auto& info : scenes::lab_scene_list()) {
        char line[256];
        std::snprintf(line, sizeof line, "  %-22.*s  %.*s\n", int(info.name.size()), info.name.data(),
                      int(info.summary.size()), info.summary.data());
        text += line;
    }
    return text;
}

/// When the command line's (last) --scene names a scene file: reads it, and makes its settings
/// the ones the flags then adjust, wherever --scene stands among them. A bad file is a usage
/// error naming file, line and column; what the file holds and the scene does not draw is
/// said on stderr.
inline void read_scene_file(int argc, char** argv, CommonOptions& o) {
    std::string name;
    for (int i = 1; i < argc; ++i) {
        const std::string_view arg = argv[i];
        if (arg == "--scene" && i + 1 < argc) name = argv[++i];
        else if (arg.substr(0, 8) == "--scene=") name = std::string(arg.substr(8));
        else if ((arg == "--scene-limit" && i + 1 < argc) || arg.substr(0, 14) == "--scene-limit=") {
            const std::string_view limit = arg == "--scene-limit" ? std::string_view(argv[++i]) : arg.substr(14);
            if (const std::string problem = set_scene_limit(limit, o.scene_limits); !problem.empty())
                throw UsageError("--scene-limit: " + problem);
        }
    }
    if (name.empty() || !(name.ends_with(".yaml") || name.ends_with(".yml"))) return;
    if (!scene_file::texture_reader()) scene_file::texture_reader() = texture_reader();
    try {
        scene_file::LoadedScene loaded;
        {
            const scene_file::MappedFile file = scene_file::detail::map_text(name, o.scene_limits.file_bytes);
            const std::string_view text = scene_file::detail::as_text(file);
            // The digest on the other core while the text is parsed (0.15 s for a 150 MB file).
            auto digest = std::async(std::launch::async, [text] { return whitted::scene_digest(text); });
            loaded = scene_file::parse(text, name, scene_file::detail::includes_from_disk(o.scene_limits.file_bytes),
                                       scene_file::detail::data_from_disk, o.scene_limits);
            o.scene_digest = digest.get();
        }
        const std::string who = std::filesystem::path(argv[0]).filename().string();
        for (const std::string& warning : loaded.warnings) std::fprintf(stderr, "%s: warning: %s\n", who.c_str(), warning.c_str());
        if (loaded.has_settings) o.settings = loaded.settings_over(o.settings);
        o.described = std::make_shared<const SceneDescription>(std::move(loaded.scene));
    } catch (const scene_file::SceneFileError& e) {
        const std::string message = e.what();
        const bool limit = message.find("(the scene-file limit '") != std::string::npos;
        throw UsageError(limit ? message + "; --scene-limit NAME=N changes it" : message);
    } catch (const std::invalid_argument& e) {
        throw UsageError(name + ": " + e.what());
    }
}

/// The first of the arguments CLI11 left over that looks like a flag, with the closest flag app
/// has ("--widht is not a flag (did you mean --width?)"); empty when none looks like one.
inline std::string unknown_flag(const CLI::App& app, const std::vector<std::string>& left_over) {
    std::vector<std::string> known;
    for (const CLI::Option* option : app.get_options()) {
        for (const std::string& name : option->get_lnames()) known.push_back("--" + name);
        for (const std::string& name : option->get_snames()) known.push_back("-" + name);
    }
    std::vector<std::string_view> names(known.begin(), known.end());
    for (const std::string& argument : left_over) {
        std::string_view arg = argument;
        const bool long_flag = arg.size() > 2 && arg.substr(0, 2) == "--" && std::isalpha((unsigned char)arg[2]);
        const bool short_flag = arg.size() > 1 && arg[0] == '-' && arg[1] != '-' && std::isalpha((unsigned char)arg[1]);
        if (!long_flag && !short_flag) continue;
        if (const auto eq = arg.find('='); eq != std::string_view::npos) arg = arg.substr(0, eq);
        if (std::find(names.begin(), names.end(), arg) != names.end()) continue;
        return std::string(arg) + " is not a flag (did you mean " + scene_file::detail::closest(arg, names) + "?)";
    }
    return {};
}

/// Parses the command line into the options app's table writes, then runs body() and returns
/// its exit status; --help prints the generated help and --version "PROGRAM VERSION" and the
/// lanes line (exit 0),
/// bad usage is one line (exit 2), a failure at run time one line (exit 1).
template <class Body>
int run_program(const char* program, CLI::App& app, int argc, char** argv, CommonOptions& common, Body&& body) {
    return guarded_main(program, [&] {
        read_scene_file(argc, argv, common);
        // In command-line order, not the table's: --preset replaces the settings it finds.
        app.set_version_flag("--version", std::string(program) + " " + WHITTED_VERSION_STRING + "\nlanes: " + lanes_description(),
                             "the version, and the lanes this build renders with");
        for (CLI::Option* option : app.get_options()) option->trigger_on_parse();
        try {
            app.parse(argc, argv);
        } catch (const CLI::CallForHelp&) {
            std::fputs(app.help().c_str(), stdout);
            return 0;
        } catch (const CLI::CallForVersion& version) {
            std::puts(version.what());
            return 0;
        } catch (const CLI::ExtrasError& e) {
            if (const std::string unknown = unknown_flag(app, app.remaining()); !unknown.empty()) throw UsageError(unknown);
            throw UsageError(std::string(e.what()) + " (see --help)");
        } catch (const CLI::ParseError& e) {
            throw UsageError(std::string(e.what()) + " (see --help)");
        }
        return body();
    });
}

}  // namespace whitted::cli
