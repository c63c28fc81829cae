#include "catamaran_sim/model/environment_params.h"

#include <cmath>

#include "catamaran_sim/model/harmonic_process.h"
#include "catamaran_sim/model/spectra.h"

namespace catamaran_sim {
namespace model {

void WindParams::validate(Problems& p, const std::string& k) const {
  p.requireRange(k + "speed", speed, 0.0, 60.0, "m/s");
  p.requireRange(k + "direction_from_deg", direction_from_deg, -360.0, 360.0, "deg");
  p.requireRange(k + "reference_height", reference_height, 0.5, 100.0, "m");
  p.requireRange(k + "roughness_length", roughness_length, 1e-6, 0.1, "m");
  // Checked with gusts false too: a value out of range is a mistake even where it has no effect.
  p.requireRange(k + "gust_components", gust_components, 1, 4096, "harmonics");
  p.requireRange(k + "direction_std_deg", direction_std_deg, 0.0, 90.0, "deg");
  p.requireRange(k + "direction_time_constant", direction_time_constant, 1.0, 1e5, "s");
  if (gusts && speed == 0.0)
    p.add(k + "gusts", "true",
          "the gust spectrum scales with the mean speed and has no energy at wind.speed = 0: "
          "set a speed > 0 [m/s] or gusts false");
}

void CurrentParams::validate(Problems& p, const std::string& k) const {
  p.requireRange(k + "speed", speed, 0.0, 10.0, "m/s");
  p.requireRange(k + "direction_to_deg", direction_to_deg, -360.0, 360.0, "deg");
  p.requireRange(k + "speed_std", speed_std, 0.0, 5.0, "m/s");
  p.requireRange(k + "direction_std_deg", direction_std_deg, 0.0, 90.0, "deg");
  p.requireRange(k + "time_constant", time_constant, 1.0, 1e6, "s");
}

namespace {
/// Limit of the significant steepness 2 pi Hs / (g Tp^2) (DNV-RP-C205 (2010) §3.5.5.4):
/// 1/15 for Tp <= 8 s, 1/25 for Tp >= 15 s, linear in between.
double steepnessLimit(double tp) {
  if (tp <= 8.0) return 1.0 / 15.0;
  if (tp >= 15.0) return 1.0 / 25.0;
  return 1.0 / 15.0 + (tp - 8.0) / 7.0 * (1.0 / 25.0 - 1.0 / 15.0);
}
}  // namespace

void WaveParams::validate(Problems& p, const std::string& k) const {
  p.requireRange(k + "significant_height", significant_height, 0.0, 20.0, "m");
  p.requireRange(k + "peak_period", peak_period, 0.0, 30.0, "s", true);
  p.requireRange(k + "direction_from_deg", direction_from_deg, -360.0, 360.0, "deg");
  p.requireRange(k + "gamma", gamma, 1.0, 10.0, "-");
  if (spreading_exponent != 0.0)
    p.requireRange(k + "spreading_exponent", spreading_exponent, 1.0, 100.0,
                   "- (or 0 for long-crested waves)");
  p.requireRange(k + "components", components, 1, 4096, "harmonics");
  p.requireRange(k + "min_frequency_ratio", min_frequency_ratio, 0.0, 1.0, "x omega_p", true, true);
  p.requireRange(k + "max_frequency_ratio", max_frequency_ratio, 1.0, 20.0, "x omega_p", true);
  if (!p.empty() || significant_height == 0.0) return;
  const double g = 9.81;
  const double steepness = 2.0 * M_PI * significant_height / (g * peak_period * peak_period);
  const double limit = steepnessLimit(peak_period);
  if (steepness > limit)
    p.add(k + "significant_height", formatNumber(significant_height),
          "<= " + formatNumber(limit * g * peak_period * peak_period / (2.0 * M_PI)) +
              " [m] at peak_period " + formatNumber(peak_period) +
              " s: steeper seas break (DNV-RP-C205 3.5.5.4, steepness <= " +
              formatNumber(limit) + ")");
  // The band must hold the sea's energy (Hs = 4 sqrt(m0)).
  const double wp = 2.0 * M_PI / peak_period;
  const auto s = [&](double w) {
    return spectrum == WaveSpectrum::kJonswap ? jonswap(w, significant_height, peak_period, gamma)
                                              : piersonMoskowitz(w, significant_height, peak_period);
  };
  const double m0 = significant_height * significant_height / 16.0;
  const double in_band = integrate(s, min_frequency_ratio * wp, max_frequency_ratio * wp, 2000);
  if (!(in_band >= 0.9 * m0))
    p.add(k + "min_frequency_ratio, max_frequency_ratio",
          formatNumber(min_frequency_ratio) + ", " + formatNumber(max_frequency_ratio),
          "a band that holds >= 90 % of the spectrum's energy (it holds " +
              formatNumber(std::round(1000.0 * in_band / m0) / 10.0) + " %)");
}

Problems EnvironmentParams::validate(const std::string& prefix) const {
  Problems p;
  wind.validate(p, prefix + "wind.");
  current.validate(p, prefix + "current.");
  waves.validate(p, prefix + "waves.");
  return p;
}

}  // namespace model
}  // namespace catamaran_sim
