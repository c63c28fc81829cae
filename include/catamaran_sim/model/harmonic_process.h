/// \file harmonic_process.h
/// \brief Stationary Gaussian processes as sums of harmonics with seeded phases (the spectral
/// representation method: Shinozuka & Deodatis 1991, Appl. Mech. Rev. 44(4), eq. 45):
///   x(t) = sum_i a_i cos(omega_i t + phi_i),  a_i^2 / 2 = integral of S over bin i
/// (S(omega_i) d_omega_i for a narrow bin) with S the one-sided spectrum in [unit^2 s/rad].
/// Each omega_i is drawn uniformly inside its bin, so the sum does not repeat with the period
/// 2 pi / d_omega. x is a pure function of t:
/// the same seed gives the same value at any step size and any real-time factor.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

namespace catamaran_sim {
namespace model {

/// \brief A portable, seeded stream of uniform numbers (splitmix64; Steele, Lea & Flood 2014):
/// the same (seed, stream) gives the same numbers on every platform and compiler, which the
/// distributions of <random> do not promise.
class SeededRandom {
 public:
  SeededRandom(uint64_t seed, uint64_t stream);
  /// \brief Uniform in [0, 1), 53 bits.
  double uniform();

 private:
  uint64_t state_;
};

/// \brief One harmonic a cos(omega t + phi).
struct Harmonic {
  double amplitude;  ///< a [unit]
  double omega;      ///< [rad/s]
  double phase;      ///< phi [rad]
};

enum class Spacing { kLinear, kLogarithmic };

class HarmonicProcess {
 public:
  /// \brief The zero process.
  HarmonicProcess() = default;
  /// \brief n harmonics over [omega_lo, omega_hi] (bins of equal width in omega, or in
  /// log omega) of the one-sided spectrum S(omega) [unit^2 s/rad].
  static HarmonicProcess fromSpectrum(const std::function<double(double)>& spectrum,
                                      double omega_lo, double omega_hi, int n, Spacing spacing,
                                      SeededRandom& random);
  /// \brief x(t) [unit].
  double value(double t) const;
  /// \brief dx/dt [unit/s].
  double rate(double t) const;
  /// \brief sum a_i^2 / 2: the variance of x over a long time [unit^2].
  double variance() const;
  /// \brief Scales every amplitude by `factor`.
  void scale(double factor);
  bool empty() const { return amplitudes_.empty(); }

 private:
  void push(const Harmonic& h);
  std::vector<double> amplitudes_, omegas_, phases_;  ///< one array each (fast_trig.h) [unit, rad/s, rad]
};

/// \brief Integral of f over [a, b] by composite Simpson with n (even) intervals.
double integrate(const std::function<double(double)>& f, double a, double b, int n);

}  // namespace model
}  // namespace catamaran_sim
