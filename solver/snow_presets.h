#pragma once
// Named snows a study may start from (`snow: {"preset": ...}`): each fills
// every SnowParams field, and the study's own snow keys then override them.
// Their figures against the measured penetration hardness: docs/validation.md.
#include "scenario.h"

#include <span>
#include <string_view>

namespace snowdem::solver {

/// One named snow.
struct SnowPreset {
    std::string_view name;  ///< the JSON value of snow.preset
    SnowParams snow;        ///< every field
};

/// powder (unbonded: SnowParams' defaults), soft_groomed, hard_groomed.
std::span<const SnowPreset> snow_presets();

/// The preset of that name, or nullptr.
const SnowParams* find_snow_preset(std::string_view name);

}  // namespace snowdem::solver
