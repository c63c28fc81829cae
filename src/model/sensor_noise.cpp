#include "catamaran_sim/model/sensor_noise.h"

#include <cmath>

#include "catamaran_sim/model/harmonic_process.h"

namespace catamaran_sim {
namespace model {

namespace {
constexpr uint64_t kIndexBits = 46;
constexpr uint64_t kSalt = 0x53454E534F52ull;  // "SENSOR": keeps sensor streams apart from others
}  // namespace

double gaussianAt(uint64_t seed, uint64_t stream) {
  SeededRandom r(seed, stream);
  const double u1 = 1.0 - r.uniform();  // (0, 1]: the logarithm stays finite
  const double u2 = r.uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

uint64_t noiseStream(uint32_t sensor, uint32_t channel, uint32_t kind, uint64_t n) {
  // 8 bits of sensor, 8 of channel, 2 of kind, 46 of index; SeededRandom mixes the result.
  const uint64_t key = (static_cast<uint64_t>(sensor & 0xFF) << 56) |
                       (static_cast<uint64_t>(channel & 0xFF) << 48) |
                       (static_cast<uint64_t>(kind & 0x3) << kIndexBits) |
                       (n & ((1ull << kIndexBits) - 1));
  return key ^ (kSalt * 0x9E3779B97F4A7C15ull);
}

NoiseChannel::NoiseChannel(uint64_t seed, uint32_t sensor, uint32_t channel, const NoiseParams& p,
                           double rate)
    : seed_(seed), sensor_(sensor), channel_(channel), p_(p),
      step_std_(p.bias_walk * std::sqrt(1.0 / rate)) {}

double NoiseChannel::bias(uint64_t n) {
  if (step_std_ == 0.0) return 0.0;
  if (n < n_) {  // back in time: start again from b(0) = 0
    n_ = 0;
    bias_ = 0.0;
  }
  for (; n_ < n; ++n_) bias_ += step_std_ * gaussianAt(seed_, noiseStream(sensor_, channel_, 1, n_ + 1));
  return bias_;
}

double NoiseChannel::sample(uint64_t n) {
  const double white = p_.white_std == 0.0 ? 0.0 : p_.white_std * gaussianAt(seed_, noiseStream(sensor_, channel_, 0, n));
  return white + bias(n);
}

}  // namespace model
}  // namespace catamaran_sim
