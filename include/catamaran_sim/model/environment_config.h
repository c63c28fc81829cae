/// \file environment_config.h
/// \brief Reads an `environment:` mapping (a scenario's, or an environment file's) into
/// EnvironmentParams. Keys, with degrees only in `_deg` keys:
///   wind:    {speed, direction_from_deg, reference_height, roughness_length, gusts,
///             gust_components, direction_std_deg, direction_time_constant, seed}
///   current: {speed, direction_to_deg, speed_std, direction_std_deg, time_constant, seed}
///   waves:   {significant_height, peak_period, direction_from_deg, spectrum (jonswap |
///             pierson_moskowitz), gamma, spreading_exponent, components,
///             min_frequency_ratio, max_frequency_ratio, seed}
#pragma once

#include "catamaran_sim/model/environment_params.h"
#include "catamaran_sim/model/yaml_reader.h"

namespace catamaran_sim {
namespace model {

/// \brief Reads `env` (all keys optional, defaults of environment_params.h), records unknown
/// keys and wrong types in the reader's problems, then appends env.validate() with the
/// reader's prefix.
void readEnvironment(YamlReader env, EnvironmentParams* out, Problems* problems);

constexpr double kDegree = 3.14159265358979323846 / 180.0;  ///< [rad/deg]

}  // namespace model
}  // namespace catamaran_sim
