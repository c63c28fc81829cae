#include "catamaran_sim/model/wave_field.h"

#include <algorithm>
#include <cmath>

#include "catamaran_sim/model/fast_trig.h"
#include "catamaran_sim/model/harmonic_process.h"
#include "catamaran_sim/model/spectra.h"

namespace catamaran_sim {
namespace model {

namespace {
constexpr uint64_t kWaveStream = 11;
constexpr int kSpreadingTable = 1024;

/// Inverse of the cumulative cos^n(theta) spreading over [-pi/2, pi/2], tabulated.
class SpreadingSampler {
 public:
  explicit SpreadingSampler(double n) : cdf_(kSpreadingTable + 1) {
    cdf_[0] = 0.0;
    for (int i = 1; i <= kSpreadingTable; ++i) {  // midpoint rule per cell
      const double th = theta(i - 0.5);
      cdf_[i] = cdf_[i - 1] + std::pow(std::cos(th), n);
    }
    for (double& c : cdf_) c /= cdf_.back();
  }
  double draw(double u) const {
    const auto it = std::upper_bound(cdf_.begin(), cdf_.end(), u);
    const int i = std::clamp(static_cast<int>(it - cdf_.begin()), 1, kSpreadingTable);
    const double f = (u - cdf_[i - 1]) / std::max(cdf_[i] - cdf_[i - 1], 1e-300);
    return theta(i - 1 + f);
  }

 private:
  static double theta(double cell) { return -M_PI / 2 + cell * M_PI / kSpreadingTable; }
  std::vector<double> cdf_;
};
}  // namespace

WaveField::WaveField(const WaveParams& p, double g) : p_(p), omega_p_(2.0 * M_PI / p.peak_period) {
  if (p.calm()) return;
  const double lo = p.min_frequency_ratio * omega_p_, hi = p.max_frequency_ratio * omega_p_;
  const double d_omega = (hi - lo) / p.components;
  const double mean_to = p.direction_from_deg * M_PI / 180.0 + M_PI;
  const bool spread = p.spreading_exponent > 0.0;
  const SpreadingSampler spreading(spread ? p.spreading_exponent : 1.0);
  SeededRandom random(p.seed, kWaveStream);
  components_.reserve(p.components);
  for (int i = 0; i < p.components; ++i) {
    const double omega = lo + (i + random.uniform()) * d_omega;  // jittered inside the bin
    const double phase = 2.0 * M_PI * random.uniform();
    const double u = random.uniform();
    const double chi = mean_to + (spread ? spreading.draw(u) : 0.0);
    WaveComponent c;
    // The component carries its bin's variance (harmonic_process.h).
    const double bin_lo = lo + i * d_omega;
    const double energy = integrate([this](double w) { return spectrum(w); }, bin_lo, bin_lo + d_omega, 16);
    c.amplitude = std::sqrt(2.0 * energy);
    c.omega = omega;
    c.wave_number = omega * omega / g;  // deep water
    c.direction_to = chi;
    c.phase = phase;
    c.cos_chi = std::cos(chi);
    c.sin_chi = std::sin(chi);
    components_.push_back(c);
    amplitude_.push_back(c.amplitude);
    omega_.push_back(c.omega);
    k_cos_.push_back(c.wave_number * c.cos_chi);
    k_sin_.push_back(c.wave_number * c.sin_chi);
    phase_.push_back(c.phase);
    slope_amplitude_.push_back(c.amplitude * c.wave_number);
    cos_chi_.push_back(c.cos_chi);
    sin_chi_.push_back(c.sin_chi);
  }
}

double WaveField::spectrum(double omega) const {
  const double hs = p_.significant_height, tp = p_.peak_period;
  return p_.spectrum == WaveSpectrum::kJonswap ? jonswap(omega, hs, tp, p_.gamma)
                                               : piersonMoskowitz(omega, hs, tp);
}

double WaveField::elevation(double north, double east, double t) const {
  double zeta = 0.0;
  forEachSinCos(
      static_cast<int>(components_.size()),
      [&](int j) { return omega_[j] * t - (north * k_cos_[j] + east * k_sin_[j]) + phase_[j]; },
      [&](int j, double, double cos_theta) { zeta += amplitude_[j] * cos_theta; });
  return zeta;
}

double WaveField::variance() const {
  double v = 0.0;
  for (const WaveComponent& c : components_) v += 0.5 * c.amplitude * c.amplitude;
  return v;
}

double encounterFrequency(double omega, double wave_number, double speed, double beta) {
  return omega - wave_number * speed * std::cos(beta);
}

WaveLoads::WaveLoads(double rho, double g, double length, double beam, double draft)
    : force_gain_(rho * g * beam * length * draft),
      yaw_gain_(rho * g * beam * length * (length * length - beam * beam) / 24.0) {}

Vec6 WaveLoads::wrench(const WaveField& w, double north, double east, double psi, double t,
                       double* elevation) const {
  const double cpsi = std::cos(psi), spsi = std::sin(psi);
  double x = 0.0, y = 0.0, n = 0.0, zeta = 0.0;
  forEachSinCos(
      static_cast<int>(w.components_.size()),
      [&](int j) { return w.omega_[j] * t - (north * w.k_cos_[j] + east * w.k_sin_[j]) + w.phase_[j]; },
      [&](int j, double sin_theta, double cos_theta) {
        const double slope = w.slope_amplitude_[j] * sin_theta;  // d zeta / d(travel direction)
        const double cos_b = w.cos_chi_[j] * cpsi + w.sin_chi_[j] * spsi;  // beta = chi - psi
        const double sin_b = w.sin_chi_[j] * cpsi - w.cos_chi_[j] * spsi;
        x += cos_b * slope;
        y += sin_b * slope;
        n += 2.0 * sin_b * cos_b * slope * slope;
        zeta += w.amplitude_[j] * cos_theta;
      });
  if (elevation) *elevation = zeta;
  Vec6 tau = Vec6::Zero();
  tau(0) = -force_gain_ * x;
  tau(1) = -force_gain_ * y;
  tau(5) = -yaw_gain_ * n;
  return tau;
}

}  // namespace model
}  // namespace catamaran_sim
