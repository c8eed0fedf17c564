#pragma once
// The integrator's knobs. Each trades speed for accuracy and is measured in bench/.

#include <stdexcept>

#include "../material/material.hpp"
#include "refraction.hpp"

namespace whitted {

struct Settings {
    int max_depth = 5;              ///< reflection bounces after the primary ray
    double min_contribution = 0.01; ///< a secondary ray is cast only if its weight is at least this
    bool shadows = true;
    bool reflections = true;
    bool refraction = true;         ///< cast transmitted rays through transparent objects
    bool tinted_shadows = true;     ///< shadows of transparent objects let their colour through
    FresnelModel fresnel = FresnelModel::none;  ///< the lab's model by default
    MaterialOptions material{};

    void validate() const {
        if (max_depth < 0 || max_depth > 64) throw std::invalid_argument("settings: max_depth must lie in [0, 64]");
        if (!(min_contribution >= 0.0 && min_contribution <= 1.0))
            throw std::invalid_argument("settings: min_contribution must lie in [0, 1]");
        if (material.noise_octaves < 1 || material.noise_octaves > 16)
            throw std::invalid_argument("settings: noise octaves must lie in [1, 16]");
    }
};

}  // namespace whitted
