/// \file environment_params.h
/// \brief The parameters of wind, current and waves, as a scenario's `environment:` block and
/// the environment node's parameters give them. Directions are clockwise from north (NED); they
/// are kept in degrees, as the `_deg` keys of the files give them, so that a problem names the
/// value the user wrote, and turned into radians where the fields are built.
#pragma once

#include <cstdint>
#include <string>

#include "catamaran_sim/model/problems.h"

namespace catamaran_sim {
namespace model {

/// \brief True wind: a mean speed at a reference height, a logarithmic height profile, optional
/// NORSOK gusts in speed and a slower Gauss-Markov variation of direction.
struct WindParams {
  double speed = 0.0;              ///< mean speed at reference_height [m/s], [0, 60]
  double direction_from_deg = 0.0; ///< where it blows FROM, clockwise from north [deg], [-360, 360]
  double reference_height = 10.0;  ///< height of `speed` above the water [m], [0.5, 100]
  double roughness_length = 2e-4;  ///< z0 of the log profile; open sea 1e-4..1e-2 (DNV-RP-C205 table 2-1) [m]
  bool gusts = false;              ///< NORSOK speed spectrum and direction variation on
  int gust_components = 64;        ///< harmonics of the speed gusts [-], [1, 4096]
  double gust_min_frequency = 1.0 / 3600.0;  ///< band of the gusts [Hz]: NORSOK is for 1 h means
  double gust_max_frequency = 2.0;           ///< [Hz]
  double direction_std_deg = 5.0;  ///< gusts only: sigma of the direction [deg], [0, 90]
  double direction_time_constant = 60.0;      ///< gusts only: Gauss-Markov tau of direction [s]
  uint64_t seed = 1;
  void validate(Problems& p, const std::string& prefix) const;
};

/// \brief Ocean current: horizontal, irrotational, uniform in space; optionally slowly varying
/// in speed and direction (first-order Gauss-Markov, Fossen 2011 §8.3, as harmonics).
struct CurrentParams {
  double speed = 0.0;             ///< mean speed [m/s], [0, 10]
  double direction_to_deg = 0.0;  ///< where it sets TO, clockwise from north [deg], [-360, 360]
  double speed_std = 0.0;         ///< sigma of the speed variation [m/s], [0, 5]
  double direction_std_deg = 0.0; ///< sigma of the direction variation [deg], [0, 90]
  double time_constant = 300.0;   ///< Gauss-Markov tau [s], [1, 1e6]
  uint64_t seed = 1;
  bool varies() const { return speed_std > 0.0 || direction_std_deg > 0.0; }
  void validate(Problems& p, const std::string& prefix) const;
};

enum class WaveSpectrum { kPiersonMoskowitz, kJonswap };

/// \brief Irregular long- or short-crested waves from a parametric spectrum.
struct WaveParams {
  double significant_height = 0.0;  ///< Hs [m], [0, 20]; 0 = calm
  double peak_period = 3.0;         ///< Tp [s], (0, 30]; Hs is limited by the steepness
  double direction_from_deg = 0.0;  ///< mean direction the waves come FROM, clockwise from north [deg]
  WaveSpectrum spectrum = WaveSpectrum::kJonswap;
  double gamma = 3.3;               ///< JONSWAP peak enhancement [-], [1, 10]
  /// cos^n spreading about the mean direction, |theta| <= pi/2 (DNV-RP-C205 eq. 3.5.8.4);
  /// 0 = long-crested [-], 0 or [1, 100]
  double spreading_exponent = 0.0;
  int components = 100;             ///< N harmonics [-], [1, 4096]
  double min_frequency_ratio = 0.5; ///< band [ratio_lo, ratio_hi] x omega_p [-]
  double max_frequency_ratio = 4.0;
  uint64_t seed = 1;
  bool calm() const { return significant_height == 0.0; }
  void validate(Problems& p, const std::string& prefix) const;
};

struct EnvironmentParams {
  WindParams wind;
  CurrentParams current;
  WaveParams waves;
  /// \brief Every problem, keys as in the scenario file ("wind.speed", ...), prefixed.
  Problems validate(const std::string& prefix = "") const;
};

}  // namespace model
}  // namespace catamaran_sim
