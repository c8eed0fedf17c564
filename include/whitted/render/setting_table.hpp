#pragma once
// Every knob of Settings, one row each: its name, what it does, its range or its choices, its
// value in each preset, and how it is read and written. Settings::validate and `preset` are
// this table; the programs' flags (--name, '_' spelt '-'), the scene files' `settings` keys, the
// trade-off study's axes and docs/scene-format.md's table are made from it or checked against
// it. A new knob is a member of Settings and one row here.

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "settings.hpp"

namespace whitted {

enum class SettingKind : std::uint8_t {
    integer,  ///< a whole number in [low, high]
    number,   ///< a finite real in [low, high]
    toggle,   ///< on or off (true or false in a scene file)
    choice,   ///< one of the named values 0, 1, … (an enum)
};

/// The presets, in the order of SettingRow::presets.
inline constexpr std::array<std::string_view, 3> preset_names{"realtime", "balanced", "reference"};

struct SettingRow {
    std::string_view name;  ///< the scene-file key; the flag is --name with '-' for '_'
    std::string_view help;
    SettingKind kind;
    double low = 0, high = 0;                   ///< integer, number: the range, ends included
    std::array<std::string_view, 3> choices{};  ///< choice: the names of values 0, 1, … (unused ones empty)
    std::array<std::string_view, 2> aliases{};  ///< older flags still accepted ("--spp")
    std::string_view off_flag{};                ///< toggle: a flag that turns it off ("--no-shadows")
    std::array<double, preset_names.size()> presets{};  ///< its value in each preset
    double (*get)(const Settings&) = nullptr;
    void (*set)(Settings&, double) = nullptr;

    /// The programs' flag: --name, '-' for '_' (--max-depth).
    std::string flag() const {
        std::string out = "--";
        for (const char c : name) out += c == '_' ? '-' : c;
        return out;
    }
    constexpr std::size_t choice_count() const {
        std::size_t n = 0;
        while (n < choices.size() && !choices[n].empty()) ++n;
        return n;
    }
    /// choice: the value named `text`; toggle: on/true and off/false.
    std::optional<double> value_named(std::string_view text) const {
        if (kind == SettingKind::toggle) {
            if (text == "on" || text == "true") return 1.0;
            if (text == "off" || text == "false") return 0.0;
            return std::nullopt;
        }
        for (std::size_t i = 0; i < choice_count(); ++i)
            if (choices[i] == text) return double(i);
        return std::nullopt;
    }
    /// Whether `value` is one this knob can take.
    bool admits(double value) const {
        switch (kind) {
        case SettingKind::integer: return value >= low && value <= high && std::floor(value) == value;
        case SettingKind::number: return value >= low && value <= high;  // false for NaN
        case SettingKind::toggle: return value == 0 || value == 1;
        case SettingKind::choice: return value >= 0 && value < double(choice_count()) && std::floor(value) == value;
        }
        return false;
    }
    /// The value as the programs and files spell it: 5, 0.01, on/off, exact.
    std::string text(double value) const {
        switch (kind) {
        case SettingKind::integer: return std::to_string(static_cast<long long>(value));
        case SettingKind::number: {
            char buffer[32];
            std::snprintf(buffer, sizeof buffer, "%g", value);
            return buffer;
        }
        case SettingKind::toggle: return value != 0 ? "on" : "off";
        case SettingKind::choice:
            if (admits(value)) return std::string(choices[std::size_t(value)]);
            return std::to_string(static_cast<long long>(value));
        }
        return {};
    }
    /// What it may be: "[0, 64]", "on, off", "none, schlick, exact".
    std::string values() const {
        switch (kind) {
        case SettingKind::integer:
        case SettingKind::number: {
            std::string range = "[";  // appended, not "[" + …: GCC 12 warns falsely of overlapping copies there
            range += text(low);
            range += ", ";
            range += text(high);
            range += "]";
            return range;
        }
        case SettingKind::toggle: return "on, off";
        case SettingKind::choice: {
            std::string all;
            for (std::size_t i = 0; i < choice_count(); ++i) {
                if (i > 0) all += ", ";
                all += choices[i];
            }
            return all;
        }
        }
        return {};
    }
};

// The rows. Their preset columns are realtime, balanced, reference (settings.hpp says why).
inline constexpr std::array<SettingRow, 12> setting_rows{{
    {"max_depth", "reflection and transmission bounces after the primary ray", SettingKind::integer, 0,
     Settings::max_depth_limit, {}, {}, {}, {5, 5, 24},
     [](const Settings& s) { return double(s.max_depth); }, [](Settings& s, double v) { s.max_depth = int(v); }},
    {"min_contribution", "smallest weight of a secondary ray", SettingKind::number, 0, 1, {}, {}, {}, {0.1, 0.01, 1e-5},
     [](const Settings& s) { return s.min_contribution; }, [](Settings& s, double v) { s.min_contribution = v; }},
    {"ray_budget", "most rays in one camera ray's tree: min_contribution is raised to keep within it", SettingKind::integer, 1,
     1e15, {}, {}, {}, {1000, 10000, 10000000},
     [](const Settings& s) { return double(s.ray_budget); }, [](Settings& s, double v) { s.ray_budget = std::int64_t(v); }},
    {"samples_per_pixel", "stratified samples per pixel, averaged", SettingKind::integer, 1, 1024, {}, {"--spp"}, {}, {1, 4, 64},
     [](const Settings& s) { return double(s.samples_per_pixel); }, [](Settings& s, double v) { s.samples_per_pixel = int(v); }},
    {"noise_octaves", "noise octaves of procedural materials", SettingKind::integer, 1, 16, {}, {"--octaves"}, {}, {4, 4, 8},
     [](const Settings& s) { return double(s.material.noise_octaves); },
     [](Settings& s, double v) { s.material.noise_octaves = int(v); }},
    {"texture_filter", "filter textures, procedural and image, over each sample's ray footprint (off: point samples)",
     SettingKind::toggle, 0, 0, {}, {}, {}, {1, 1, 1},
     [](const Settings& s) { return s.material.texture_filter ? 1.0 : 0.0; },
     [](Settings& s, double v) { s.material.texture_filter = v != 0; }},
    {"shadows", "shadow rays (off: every point lit as if unblocked)", SettingKind::toggle, 0, 0, {}, {}, "--no-shadows",
     {1, 1, 1}, [](const Settings& s) { return s.shadows ? 1.0 : 0.0; }, [](Settings& s, double v) { s.shadows = v != 0; }},
    {"reflections", "reflected rays", SettingKind::toggle, 0, 0, {}, {}, "--no-reflections", {1, 1, 1},
     [](const Settings& s) { return s.reflections ? 1.0 : 0.0; }, [](Settings& s, double v) { s.reflections = v != 0; }},
    {"refraction", "transmitted rays through transparent objects", SettingKind::toggle, 0, 0, {}, {}, "--no-refraction",
     {1, 1, 1}, [](const Settings& s) { return s.refraction ? 1.0 : 0.0; }, [](Settings& s, double v) { s.refraction = v != 0; }},
    {"tinted_shadows", "shadows of transparent objects let their colour through (off: black)", SettingKind::toggle, 0, 0, {},
     {}, "--opaque-shadows", {1, 1, 1}, [](const Settings& s) { return s.tinted_shadows ? 1.0 : 0.0; },
     [](Settings& s, double v) { s.tinted_shadows = v != 0; }},
    {"fresnel", "split of reflected and transmitted light", SettingKind::choice, 0, 0, {"none", "schlick", "exact"}, {}, {},
     {0, 2, 2}, [](const Settings& s) { return double(s.fresnel); }, [](Settings& s, double v) { s.fresnel = FresnelModel(int(v)); }},
    {"ray_offset", "where secondary rays start", SettingKind::choice, 0, 0, {"error-bound", "fixed"}, {"--offset"}, {},
     {0, 0, 0}, [](const Settings& s) { return double(s.ray_offset); }, [](Settings& s, double v) { s.ray_offset = RayOffset(int(v)); }},
}};

/// The row named `name` (a scene-file key), or null.
inline const SettingRow* find_setting(std::string_view name) {
    for (const SettingRow& row : setting_rows)
        if (row.name == name) return &row;
    return nullptr;
}

/// The row, or std::invalid_argument naming the unknown knob.
inline const SettingRow& setting(std::string_view name) {
    if (const SettingRow* row = find_setting(name)) return *row;
    std::string message = "unknown setting '";
    message += name;
    message += "'";
    throw std::invalid_argument(message);
}

inline void Settings::validate() const {
    for (const SettingRow& row : setting_rows) {
        const double value = row.get(*this);
        if (row.admits(value)) continue;
        std::string message = "settings: ";  // appended: see values()
        message += row.name;
        message += " must lie in ";
        message += row.values();
        message += " (is ";
        message += row.text(value);
        message += ")";
        throw std::invalid_argument(message);
    }
}

inline Settings preset(std::string_view name) {
    for (std::size_t p = 0; p < preset_names.size(); ++p) {
        if (preset_names[p] != name) continue;
        Settings s;
        for (const SettingRow& row : setting_rows) row.set(s, row.presets[p]);
        return s;
    }
    std::string message = "unknown preset '";
    message += name;
    message += "' (known: realtime, balanced, reference)";
    throw std::invalid_argument(message);
}

/// Every knob of the settings table as name=value, space-separated, in the table's order.
inline std::string settings_text(const Settings& s) {
    std::string text;
    for (const SettingRow& row : setting_rows) {
        if (!text.empty()) text += ' ';
        text += row.name;
        text += '=';
        text += row.text(row.get(s));
    }
    return text;
}

}  // namespace whitted
