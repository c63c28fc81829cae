/// \file sensor_noise.h
/// \brief Sensor noise that is a pure function of (seed, sensor, channel, sample index): white
/// Gaussian noise plus a bias that drifts as a random walk (DESIGN.md §2: every random process
/// is a deterministic function of sim time and seed).
///
/// Counter-based: the standard normal number of (seed, sensor, channel, kind, n) comes from a
/// fresh SeededRandom (splitmix64) whose stream is a hash of (sensor, channel, kind, n), turned
/// Gaussian by Box-Muller. So sample n has the same noise whatever was drawn before, at any
/// real-time factor and with any sample skipped. n is the sample index round(t rate) of a
/// sensor sampled at `rate` [Hz].
///
/// Noise of sample n in one channel [unit]:
///   e(n) = white_std * g_w(n) + b(n),  b(0) = 0,  b(k) = b(k-1) + bias_walk * sqrt(dt) * g_b(k)
/// with dt = 1 / rate [s], so that Var b(n) = bias_walk^2 * n dt (a random walk of
/// bias_walk [unit / sqrt(s)], the "rate random walk" of an IMU data sheet; IEEE Std 952).
#pragma once

#include <cstdint>

namespace catamaran_sim {
namespace model {

/// \brief A standard normal number, a pure function of (seed, stream) (Box-Muller on two
/// uniforms of SeededRandom(seed, stream)).
double gaussianAt(uint64_t seed, uint64_t stream);

/// \brief The stream of one draw: a hash of the sensor id, the channel, the kind (0 white,
/// 1 bias increment) and the sample index n (0 <= n < 2^46).
uint64_t noiseStream(uint32_t sensor, uint32_t channel, uint32_t kind, uint64_t n);

/// \brief The noise parameters of one channel.
struct NoiseParams {
  double white_std = 0.0;  ///< standard deviation of the white part [unit]
  double bias_walk = 0.0;  ///< random-walk intensity of the bias [unit / sqrt(s)]
};

/// \brief One noisy channel of one sensor. Sample indices may come in any order: the bias is
/// carried forward from the last index asked for (a jump ahead adds the skipped increments;
/// going back recomputes from 0), so e(n) never depends on the history of calls.
class NoiseChannel {
 public:
  NoiseChannel() = default;
  /// \param rate sample rate [Hz] (> 0): the bias increment of a sample is over 1 / rate.
  NoiseChannel(uint64_t seed, uint32_t sensor, uint32_t channel, const NoiseParams& p, double rate);
  /// \brief e(n) [unit].
  double sample(uint64_t n);
  /// \brief b(n) [unit].
  double bias(uint64_t n);
  const NoiseParams& params() const { return p_; }

 private:
  uint64_t seed_ = 0;
  uint32_t sensor_ = 0, channel_ = 0;
  NoiseParams p_;
  double step_std_ = 0.0;  ///< bias_walk * sqrt(1 / rate)
  uint64_t n_ = 0;         ///< index of bias_
  double bias_ = 0.0;      ///< b(n_)
};

}  // namespace model
}  // namespace catamaran_sim
