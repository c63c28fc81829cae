#include "catamaran_sim/model/harmonic_process.h"

#include <cmath>

#include "catamaran_sim/model/fast_trig.h"

namespace catamaran_sim {
namespace model {

namespace {
uint64_t splitmix64(uint64_t& state) {
  uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}
}  // namespace

SeededRandom::SeededRandom(uint64_t seed, uint64_t stream) : state_(seed) {
  // Mix the stream in, so that streams of one seed are unrelated.
  uint64_t s = stream * 0xD1B54A32D192ED03ull + 1;
  state_ ^= splitmix64(s);
}

double SeededRandom::uniform() { return (splitmix64(state_) >> 11) * 0x1.0p-53; }

HarmonicProcess HarmonicProcess::fromSpectrum(const std::function<double(double)>& spectrum,
                                              double omega_lo, double omega_hi, int n,
                                              Spacing spacing, SeededRandom& random) {
  HarmonicProcess p;
  if (n < 1 || !(omega_hi > omega_lo) || !(omega_lo > 0.0 || spacing == Spacing::kLinear))
    return p;
  const bool log = spacing == Spacing::kLogarithmic;
  const double a = log ? std::log(omega_lo) : omega_lo;
  const double b = log ? std::log(omega_hi) : omega_hi;
  const double width = (b - a) / n;
  for (int i = 0; i < n; ++i) {
    const double lo = a + i * width, hi = lo + width;
    const double x = lo + random.uniform() * width;  // jittered inside the bin
    const double omega = log ? std::exp(x) : x;
    const double phase = 2.0 * M_PI * random.uniform();
    // The harmonic carries its whole bin's variance, so that the sum keeps the spectrum's
    // energy band by band wherever the jittered frequency falls.
    const double energy = log ? integrate([&](double y) { return spectrum(std::exp(y)) * std::exp(y); }, lo, hi, 16)
                              : integrate(spectrum, lo, hi, 16);
    p.push({std::sqrt(2.0 * std::max(energy, 0.0)), omega, phase});
  }
  return p;
}

void HarmonicProcess::push(const Harmonic& h) {
  amplitudes_.push_back(h.amplitude);
  omegas_.push_back(h.omega);
  phases_.push_back(h.phase);
}

double HarmonicProcess::value(double t) const {
  double x = 0.0;
  forEachSinCos(
      static_cast<int>(amplitudes_.size()), [&](int i) { return omegas_[i] * t + phases_[i]; },
      [&](int i, double, double c) { x += amplitudes_[i] * c; });
  return x;
}

double HarmonicProcess::rate(double t) const {
  double x = 0.0;
  forEachSinCos(
      static_cast<int>(amplitudes_.size()), [&](int i) { return omegas_[i] * t + phases_[i]; },
      [&](int i, double s, double) { x -= amplitudes_[i] * omegas_[i] * s; });
  return x;
}

double HarmonicProcess::variance() const {
  double v = 0.0;
  for (double a : amplitudes_) v += 0.5 * a * a;
  return v;
}

void HarmonicProcess::scale(double factor) {
  for (double& a : amplitudes_) a *= factor;
}

double integrate(const std::function<double(double)>& f, double a, double b, int n) {
  if (n % 2) ++n;
  const double h = (b - a) / n;
  double s = f(a) + f(b);
  for (int i = 1; i < n; ++i) s += (i % 2 ? 4.0 : 2.0) * f(a + i * h);
  return s * h / 3.0;
}

}  // namespace model
}  // namespace catamaran_sim
