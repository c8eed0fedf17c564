#pragma once
// The integrator's knobs. Each trades speed for accuracy and is measured in bench/; each is one
// row of setting_table.hpp, which the programs, the scene files and the docs read.

#include <cstdint>
#include <string_view>

#include "../material/material.hpp"
#include "refraction.hpp"

namespace whitted {

/// Where secondary rays start (see ray_offset.hpp).
enum class RayOffset : std::uint8_t {
    error_bound,    ///< the hit is reprojected onto its surface and pushed out by its error bound
    fixed_epsilon,  ///< the raw hit pushed out by fixed relative and absolute epsilons
};

constexpr std::string_view to_string(RayOffset r) { return r == RayOffset::error_bound ? "error-bound" : "fixed"; }

struct Settings {
    /// The deepest ray tree a render may ask for (the packet walk's stack is sized by it).
    static constexpr int max_depth_limit = 64;

    int max_depth = 5;              ///< reflection bounces after the primary ray
    double min_contribution = 0.01; ///< a secondary ray is cast only if its weight is at least this
    bool shadows = true;
    bool reflections = true;
    bool refraction = true;         ///< cast transmitted rays through transparent objects
    bool tinted_shadows = true;     ///< shadows of transparent objects let their colour through
    FresnelModel fresnel = FresnelModel::none;  ///< the lab's model by default
    RayOffset ray_offset = RayOffset::error_bound;
    int samples_per_pixel = 1;      ///< stratified samples averaged per pixel (anti-aliasing)
    /// The most rays one camera ray's tree may hold (see effective_min_contribution).
    std::int64_t ray_budget = 10000;
    MaterialOptions material{};

    /// Throws std::invalid_argument naming the first knob out of its range (setting_table.hpp).
    inline void validate() const;
};

/// Named settings chosen from the measured speed/accuracy front (docs/tradeoff.md: the project's
/// 2-core machine, 160×120, against a 64-sample double reference, FLIP as the error):
/// - realtime: the defaults (one sample, 4 octaves, depth 5, filtered textures) with min
///   contribution 0.1: of the settings with FLIP <= 0.080 on every lab scene, one of the three
///   faster than the defaults in every run (4–12 % over the four scenes) — with depth 2, or depth
///   2 alone, are as fast within the machine's drift — and the most accurate of them (worst FLIP
///   0.056). Before textures were filtered the defaults themselves were the fastest (min 0.03
///   then reached 0.0802). The viewer's setting and the frame benchmarks'.
/// - balanced: 4 stratified samples and exact Fresnel, otherwise the defaults (min contribution
///   0.01): the most accurate setting within a budget of 5× realtime's frame time on every lab
///   scene; the renderer's default.
/// - reference: what the study compares against: 64 samples, 8 octaves, exact Fresnel, depth 24
///   and min contribution 1e-5. Without a cut-off (the first reference: depth 32, 0) nested glass
///   grows the ray tree 1.62× per level and lab-full at 640×480 took over 120 s; with it a ray
///   tree holds at most 1 + 3·depth/min_contribution rays (the weights of the rays at one depth
///   add up to at most 1 per channel), and measured against depth 40 / 1e-8 no pixel of
///   lab-full or lab-glass moves by more than 0.002 (half an 8-bit step) — tests/test_integrator.cpp.
/// Each knob's value in each preset is a column of setting_table.hpp.
inline Settings preset(std::string_view name);

/// The smallest weight a secondary ray is traced with: min_contribution, raised where needed so
/// that no camera ray's tree holds more than ray_budget rays, whatever max_depth and
/// min_contribution ask. At each depth the traced rays' weights add up to at most 1 per channel
/// (a material's reflectivity + transparency is at most 1, and the Fresnel split moves weight,
/// never adds it), and each traced ray weighs at least m in some channel, so a depth holds at
/// most 3 / m rays and a tree at most 1 + 3·max_depth / m. The floor 3·max_depth / (budget − 1)
/// keeps that under the budget. Raising the cut-off, rather than stopping a tree when it has
/// spent its rays, drops the lightest rays of every tree alike: the picture does not depend on
/// the order rays are traced in, and packets and single rays agree. The presets' budgets are
/// above their own bounds (realtime 151 rays, balanced 1 501, reference 7.2 million), so only
/// a depth or cut-off beyond them meets the floor.
constexpr double effective_min_contribution(const Settings& s) {
    if (s.max_depth <= 0) return s.min_contribution;  // no secondary rays: one ray per tree
    if (s.ray_budget <= 1) return 2.0;                 // above any weight: the camera ray alone
    const double floor = 3.0 * double(s.max_depth) / double(s.ray_budget - 1);
    return s.min_contribution >= floor ? s.min_contribution : floor;
}

/// Whether the ray budget raises min_contribution (what a render reports when it does).
constexpr bool ray_budget_binds(const Settings& s) { return effective_min_contribution(s) > s.min_contribution; }

}  // namespace whitted

// The table of knobs, which defines validate() and preset().
#include "setting_table.hpp"
