// Sensor noise (include/catamaran_sim/model/sensor_noise.h): statistics of the white part and
// of the bias random walk, and determinism in (seed, sensor, channel, sample index).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "catamaran_sim/model/sensor_noise.h"

namespace cm = catamaran_sim::model;

namespace {

struct Moments {
  double mean = 0.0, std = 0.0;
};

Moments moments(const std::vector<double>& x) {
  double s = 0.0, s2 = 0.0;
  for (double v : x) s += v;
  const double m = s / x.size();
  for (double v : x) s2 += (v - m) * (v - m);
  return {m, std::sqrt(s2 / (x.size() - 1))};
}

}  // namespace

// N = 1e6 samples of white noise (no bias): the standard error of the mean is sigma / 1000 and
// that of the sample std sigma / sqrt(2 N) = 0.07 % of sigma. The bounds below (0.5 % of sigma
// for the mean, 0.5 % for the std: 5 and 7 standard errors) are far inside the 5 %.
TEST(SensorNoise, WhiteNoiseHasTheParametersMeanAndStd) {
  const double sigma = 0.02;
  cm::NoiseChannel c(7, 1, 3, {sigma, 0.0}, 50.0);
  std::vector<double> x(1000000);
  for (size_t n = 0; n < x.size(); ++n) x[n] = c.sample(n);
  const Moments m = moments(x);
  EXPECT_LT(std::abs(m.mean), 0.005 * sigma) << "mean " << m.mean;
  EXPECT_NEAR(m.std / sigma, 1.0, 0.005) << "std " << m.std;
  // Gaussian: 68.27 % within one sigma, 95.45 % within two (standard errors 5e-4 and 2e-4).
  size_t in1 = 0, in2 = 0;
  for (double v : x) {
    in1 += std::abs(v) < sigma;
    in2 += std::abs(v) < 2 * sigma;
  }
  EXPECT_NEAR(in1 / 1e6, 0.682689, 0.003);
  EXPECT_NEAR(in2 / 1e6, 0.954500, 0.002);
  // No correlation between neighbouring samples (standard error 1 / sqrt(N) = 1e-3).
  double lag1 = 0.0;
  for (size_t n = 1; n < x.size(); ++n) lag1 += x[n] * x[n - 1];
  EXPECT_LT(std::abs(lag1 / (x.size() - 1) / (sigma * sigma)), 0.005);
}

// M = 2000 independent walks (seeds 1..2000), bias_walk 0.1 unit/sqrt(s) at 10 Hz. The
// variance over the walks of b(n) should be bias_walk^2 * n dt; its estimator from M Gaussian
// values has a relative standard error sqrt(2 / M) = 3.2 %, so a 15 % bound is 4.7 standard
// errors. The increment b(1000) - b(500) has the variance of 500 steps (independent increments).
TEST(SensorNoise, BiasRandomWalkVarianceGrowsAsSigmaSquaredTimesT) {
  const double walk = 0.1, rate = 10.0, dt = 1.0 / rate;
  const int walks = 2000;
  const std::vector<uint64_t> at = {100, 400, 1000};
  std::vector<double> sum2(at.size(), 0.0), sum(at.size(), 0.0);
  double inc2 = 0.0;
  for (int s = 1; s <= walks; ++s) {
    cm::NoiseChannel c(s, 2, 0, {0.0, walk}, rate);
    const double b500 = c.bias(500);
    for (size_t i = 0; i < at.size(); ++i) {
      const double b = c.bias(at[i]);
      sum[i] += b;
      sum2[i] += b * b;
    }
    inc2 += std::pow(c.bias(1000) - b500, 2);
  }
  for (size_t i = 0; i < at.size(); ++i) {
    const double t = at[i] * dt, expected = walk * walk * t;
    EXPECT_NEAR(sum2[i] / walks / expected, 1.0, 0.15) << "n = " << at[i];
    // Mean zero: standard error sqrt(expected / M); bound 5 of them.
    EXPECT_LT(std::abs(sum[i] / walks), 5.0 * std::sqrt(expected / walks)) << "n = " << at[i];
  }
  EXPECT_NEAR(inc2 / walks / (walk * walk * 500 * dt), 1.0, 0.15);
}

TEST(SensorNoise, BiasStartsAtZeroAndAddsToTheWhiteNoise) {
  cm::NoiseChannel both(3, 1, 0, {0.5, 0.2}, 5.0), white(3, 1, 0, {0.5, 0.0}, 5.0);
  EXPECT_EQ(both.bias(0), 0.0);
  for (uint64_t n : {0u, 1u, 17u, 400u}) EXPECT_DOUBLE_EQ(both.sample(n), white.sample(n) + both.bias(n));
  cm::NoiseChannel none(3, 1, 0, {0.0, 0.0}, 5.0);
  for (uint64_t n = 0; n < 100; ++n) EXPECT_EQ(none.sample(n), 0.0);
}

TEST(SensorNoise, SameSeedSameSequenceInAnyOrderOfCalls) {
  const cm::NoiseParams p{0.3, 0.05};
  cm::NoiseChannel a(42, 3, 1, p, 10.0), b(42, 3, 1, p, 10.0);
  std::vector<double> forward;
  for (uint64_t n = 0; n < 2000; ++n) forward.push_back(a.sample(n));
  // b is asked every 7th sample only, then backwards: the same bits (a skipped sample's bias
  // increments are still added; going back recomputes from 0 in the same order).
  for (uint64_t n = 0; n < 2000; n += 7) EXPECT_EQ(b.sample(n), forward[n]) << n;
  for (int64_t n = 1999; n >= 0; n -= 97) EXPECT_EQ(b.sample(n), forward[n]) << n;
}

TEST(SensorNoise, DifferentSeedsSensorsAndChannelsDiffer) {
  const cm::NoiseParams p{1.0, 0.0};
  const size_t N = 100000;
  cm::NoiseChannel ref(42, 1, 0, p, 50.0);
  cm::NoiseChannel others[] = {cm::NoiseChannel(43, 1, 0, p, 50.0), cm::NoiseChannel(42, 2, 0, p, 50.0),
                               cm::NoiseChannel(42, 1, 1, p, 50.0)};
  for (cm::NoiseChannel& o : others) {
    // Uncorrelated: |correlation| below 5 / sqrt(N) = 0.016; and not one sample equal.
    double c = 0.0;
    size_t equal = 0;
    for (size_t n = 0; n < N; ++n) {
      const double x = ref.sample(n), y = o.sample(n);
      c += x * y;
      equal += x == y;
    }
    EXPECT_LT(std::abs(c / N), 5.0 / std::sqrt(double(N)));
    EXPECT_EQ(equal, 0u);
  }
}

TEST(SensorNoise, GaussianIsAPureFunctionOfSeedAndStream) {
  EXPECT_EQ(cm::gaussianAt(1, cm::noiseStream(1, 2, 0, 5)), cm::gaussianAt(1, cm::noiseStream(1, 2, 0, 5)));
  EXPECT_NE(cm::gaussianAt(1, cm::noiseStream(1, 2, 0, 5)), cm::gaussianAt(1, cm::noiseStream(1, 2, 0, 6)));
  EXPECT_NE(cm::noiseStream(1, 2, 0, 5), cm::noiseStream(1, 2, 1, 5));
  EXPECT_NE(cm::noiseStream(1, 2, 0, 5), cm::noiseStream(2, 2, 0, 5));
  EXPECT_NE(cm::noiseStream(1, 2, 0, 5), cm::noiseStream(1, 3, 0, 5));
}
