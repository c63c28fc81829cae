#include "catamaran_sim/model/environment_fields.h"

#include <algorithm>
#include <cmath>

#include "catamaran_sim/model/spectra.h"

namespace catamaran_sim {
namespace model {

namespace {
constexpr double kRad = M_PI / 180.0;  // [rad/deg]
// Streams of one seed, one per process, so that switching one process on does not change
// the others.
enum Stream : uint64_t { kGustStream = 1, kWindDirectionStream, kCurrentSpeedStream,
                         kCurrentDirectionStream };
constexpr int kGaussMarkovComponents = 32;

/// Unit-variance first-order Gauss-Markov process with time constant tau [s] over
/// [0.01, 100] / tau, where (2/pi)(atan 100 - atan 0.01) = 98.7 % of its variance lies; the
/// harmonics are scaled to variance 1 so that sigma is the variation's standard deviation.
HarmonicProcess unitGaussMarkov(double tau, uint64_t seed, uint64_t stream) {
  SeededRandom random(seed, stream);
  HarmonicProcess p = HarmonicProcess::fromSpectrum(
      [tau](double w) { return gaussMarkovSpectrum(w, 1.0, tau); }, 0.01 / tau, 100.0 / tau,
      kGaussMarkovComponents, Spacing::kLogarithmic, random);
  p.scale(1.0 / std::sqrt(p.variance()));
  return p;
}
}  // namespace

WindField::WindField(const WindParams& p)
    : p_(p), log_ref_(std::log(p.reference_height / p.roughness_length)) {
  if (!p.gusts || !(p.speed > 0.0)) return;
  // NORSOK is written for the 1-hour mean at 10 m and the spectrum at height z: take U10 from
  // the profile and the spectrum at the reference height.
  const double u10 = p.speed * std::log(10.0 / p.roughness_length) / log_ref_;
  const double z = p.reference_height;
  const auto s_omega = [u10, z](double w) {
    return norsokWindSpectrumHz(w / (2.0 * M_PI), u10, z) / (2.0 * M_PI);
  };
  SeededRandom random(p.seed, kGustStream);
  gust_ = HarmonicProcess::fromSpectrum(s_omega, 2.0 * M_PI * p.gust_min_frequency,
                                        2.0 * M_PI * p.gust_max_frequency, p.gust_components,
                                        Spacing::kLogarithmic, random);
  // The spectrum's variance over the same band, integrated in log f.
  band_variance_ = integrate(
      [u10, z](double x) { return norsokWindSpectrumHz(std::exp(x), u10, z) * std::exp(x); },
      std::log(p.gust_min_frequency), std::log(p.gust_max_frequency), 20000);
  if (p.direction_std_deg > 0.0) {
    direction_ = unitGaussMarkov(p.direction_time_constant, p.seed, kWindDirectionStream);
    direction_.scale(p.direction_std_deg * kRad);
  }
}

double WindField::referenceSpeed(double t) const {
  return std::max(0.0, p_.speed + gust_.value(t));
}

double WindField::directionFrom(double t) const {
  return p_.direction_from_deg * kRad + direction_.value(t);
}

double WindField::profileFactor(double height) const {
  return std::log(std::max(height, 0.1) / p_.roughness_length) / log_ref_;
}

Vec3 WindField::velocityNed(double t, double height) const {
  const double speed = referenceSpeed(t) * profileFactor(height);
  const double from = directionFrom(t);
  return -speed * Vec3(std::cos(from), std::sin(from), 0.0);
}

CurrentField::CurrentField(const CurrentParams& p) : p_(p) {
  if (p.speed_std > 0.0) {
    speed_ = unitGaussMarkov(p.time_constant, p.seed, kCurrentSpeedStream);
    speed_.scale(p.speed_std);
  }
  if (p.direction_std_deg > 0.0) {
    direction_ = unitGaussMarkov(p.time_constant, p.seed, kCurrentDirectionStream);
    direction_.scale(p.direction_std_deg * kRad);
  }
}

double CurrentField::speed(double t) const { return std::max(0.0, p_.speed + speed_.value(t)); }

double CurrentField::directionTo(double t) const {
  return p_.direction_to_deg * kRad + direction_.value(t);
}

Vec2 CurrentField::velocityNed(double t) const {
  const double beta = directionTo(t);
  return speed(t) * Vec2(std::cos(beta), std::sin(beta));
}

}  // namespace model
}  // namespace catamaran_sim
