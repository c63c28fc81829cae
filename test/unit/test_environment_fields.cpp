// Wind, current and waves as fields (environment_fields.h, wave_field.h, hull_windage.h):
// determinism in time and seed, the gust and wave spectra of long series, the wave loads'
// dependence on direction and the encounter frequency, and Blendermann's coefficients.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <algorithm>
#include <cstdio>
#include <vector>

#include "catamaran_sim/model/environment.h"
#include "catamaran_sim/model/fast_trig.h"
#include "catamaran_sim/model/spectra.h"
#include "test_support.h"

using namespace catamaran_sim::model;

namespace {

EnvironmentParams stormyParams(uint64_t seed) {
  EnvironmentParams e;
  e.wind.speed = 8.0;
  e.wind.direction_from_deg = 45.0;
  e.wind.gusts = true;
  e.wind.seed = seed;
  e.current.speed = 0.4;
  e.current.direction_to_deg = 200.0;
  e.current.speed_std = 0.1;
  e.current.direction_std_deg = 10.0;
  e.current.time_constant = 120.0;
  e.current.seed = seed;
  e.waves.significant_height = 0.5;
  e.waves.peak_period = 3.5;
  e.waves.direction_from_deg = 30.0;
  e.waves.spreading_exponent = 2.0;
  e.waves.seed = seed;
  return e;
}

/// Radix-2 FFT in place (n a power of two).
void fft(std::vector<std::complex<double>>& a) {
  const size_t n = a.size();
  for (size_t i = 1, j = 0; i < n; ++i) {
    size_t bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(a[i], a[j]);
  }
  for (size_t len = 2; len <= n; len <<= 1) {
    const std::complex<double> w = std::polar(1.0, -2.0 * M_PI / len);
    for (size_t i = 0; i < n; i += len) {
      std::complex<double> wk = 1.0;
      for (size_t k = 0; k < len / 2; ++k, wk *= w) {
        const auto u = a[i + k], v = a[i + k + len / 2] * wk;
        a[i + k] = u + v;
        a[i + k + len / 2] = u - v;
      }
    }
  }
}

double meanOf(const std::vector<double>& x) {
  double s = 0;
  for (double v : x) s += v;
  return s / x.size();
}

double varianceOf(const std::vector<double>& x) {
  const double m = meanOf(x);
  double s = 0;
  for (double v : x) s += (v - m) * (v - m);
  return s / x.size();
}

}  // namespace

TEST(EnvironmentFields, SameSeedSameValuesAtAnyStepSize) {
  const auto model = test_support::otterModel();
  const Environment a(stormyParams(7), *model), b(stormyParams(7), *model);
  const Environment other(stormyParams(8), *model);
  const Vec6 nu = (Vec6() << 1.0, 0.1, 0, 0, 0, 0.05).finished();
  double worst = 0.0, differs = 0.0;
  // The times of steps of 0.01 s and of 0.001 s (t_k = k h, as the integrators count them).
  for (long k = 0; k <= 60000; k += 7) {
    const double t1 = k * 0.01, t2 = (10 * k) * 0.001;
    const EnvironmentSample s1 = a.sample(t1, 3.0, -2.0, 0.3, nu);
    const EnvironmentSample s2 = b.sample(t2, 3.0, -2.0, 0.3, nu);
    worst = std::max({worst, (s1.wind_ned - s2.wind_ned).cwiseAbs().maxCoeff(),
                      (s1.current_ned - s2.current_ned).cwiseAbs().maxCoeff(),
                      std::abs(s1.elevation - s2.elevation),
                      (s1.disturbance() - s2.disturbance()).cwiseAbs().maxCoeff() * 1e-3});
    const double e1 = a.waves().elevation(-5.0, 12.0, t1), e2 = b.waves().elevation(-5.0, 12.0, t2);
    worst = std::max(worst, std::abs(e1 - e2));
    differs = std::max(differs, (other.sample(t1, 3.0, -2.0, 0.3, nu).wind_ned - s1.wind_ned).norm());
  }
  std::printf("[ measured ] same seed, steps 0.01 vs 0.001 s: max difference %.3g\n", worst);
  EXPECT_LE(worst, 1e-12);
  EXPECT_GT(differs, 0.1) << "another seed must give another wind";
}

TEST(EnvironmentFields, WindAndCurrentDependOnTimeAlone) {
  // The environment node sends fluids(t) one lockstep exchange ahead of the odometry of t: it
  // must be what sample() gives at t for any state, bit for bit, and without loads.
  const auto model = test_support::otterModel();
  const Environment env(stormyParams(5), *model);
  const Vec6 slow = (Vec6() << 0.5, 0.0, 0, 0, 0, 0.0).finished();
  const Vec6 fast = (Vec6() << 4.0, -0.7, 0.1, 0.02, -0.03, 0.3).finished();
  size_t distinct = 0;
  Vec3 previous = Vec3::Zero();
  for (long k = 0; k <= 20000; k += 13) {
    const double t = k * 0.01;
    const EnvironmentSample f = env.fluids(t);
    for (const auto& s : {env.sample(t, 3.0, -2.0, 0.3, slow), env.sample(t, -150.0, 80.0, -2.5, fast)}) {
      ASSERT_EQ(f.wind_ned, s.wind_ned) << t;
      ASSERT_EQ(f.wind_hull_ned, s.wind_hull_ned) << t;
      ASSERT_EQ(f.current_ned, s.current_ned) << t;
    }
    EXPECT_EQ(f.wind_on_hull, Vec6::Zero());
    EXPECT_EQ(f.waves, Vec6::Zero());
    distinct += f.wind_ned != previous;
    previous = f.wind_ned;
  }
  EXPECT_GT(distinct, 1000u) << "gusts are on: the wind must vary";
}

TEST(EnvironmentFields, GustSeriesHasTheNorsokSpectrum) {
  WindParams w;
  w.speed = 10.0;
  w.gusts = true;
  w.direction_std_deg = 0.0;
  w.seed = 3;
  const WindField field(w);
  // 2^18 samples at 0.2 s: 14.6 h, well beyond the 1 h period of the lowest harmonic, and a
  // Nyquist frequency of 2.5 Hz above the highest harmonic (2 Hz), so that none aliases.
  const size_t n = 1 << 18;
  const double dt = 0.2;
  std::vector<double> u(n);
  for (size_t i = 0; i < n; ++i) u[i] = field.referenceSpeed(i * dt) - w.speed;
  const double var = varianceOf(u);
  const double band = field.gustBandVariance();
  const double total = integrate([&](double x) { return norsokWindSpectrumHz(std::exp(x), 10.0, 10.0) * std::exp(x); },
                                 std::log(1e-7), std::log(1e3), 20000);
  std::printf("[ measured ] gust variance %.4f (m/s)^2, NORSOK over the band [1/3600, 2] Hz %.4f "
              "(%.1f %% of its whole integral %.4f), harmonics %.4f\n",
              var, band, 100 * band / total, total, field.gustVariance());
  EXPECT_NEAR(var / band, 1.0, 0.05);
  // Shape: the periodogram summed over bands of 4 of the generator's log-spaced bins (each band
  // 0.8 octave wide, holding 4 harmonics wherever their jittered frequencies fall) against the
  // spectrum integrated over the same band. Each harmonic carries its bin's energy, so what
  // remains is the periodogram's leakage: a harmonic whose jittered frequency lies within a
  // few periodogram bins of a band edge leaks part of its energy (a quarter of the band's,
  // at most) to the next band. 15 % bounds that; most bands agree to 1 %.
  std::vector<std::complex<double>> a(n);
  const double m = meanOf(u);
  for (size_t i = 0; i < n; ++i) a[i] = u[i] - m;
  fft(a);
  const double df = 1.0 / (n * dt);
  const double ratio_per_bin = std::pow(w.gust_max_frequency / w.gust_min_frequency, 1.0 / w.gust_components);
  int bands = 0, within_1_percent = 0;
  double worst = 0;
  for (int j = 0; 4 * (j + 1) <= w.gust_components; ++j) {
    const double f_lo = w.gust_min_frequency * std::pow(ratio_per_bin, 4 * j);
    const double f_hi = f_lo * std::pow(ratio_per_bin, 4);
    double measured = 0;
    int bins = 0;
    for (size_t k = 1; k < n / 2; ++k) {
      const double f = k * df;
      if (f < f_lo || f >= f_hi) continue;
      measured += 2.0 * std::norm(a[k]) * dt / n * df;  // one-sided PSD x df [(m/s)^2]
      ++bins;
    }
    const double target = integrate([](double f) { return norsokWindSpectrumHz(f, 10.0, 10.0); }, f_lo, f_hi, 200);
    const double ratio = measured / target;
    std::printf("[ measured ] band [%.5f, %.5f) Hz: %d bins, periodogram / NORSOK = %.3f\n", f_lo, f_hi,
                bins, ratio);
    EXPECT_NEAR(ratio, 1.0, 0.15) << "band from " << f_lo << " Hz";
    if (std::abs(ratio - 1.0) < 0.01) ++within_1_percent;
    worst = std::max(worst, std::abs(ratio - 1.0));
    ++bands;
  }
  std::printf("[ measured ] %d bands: largest deviation from the NORSOK shape %.1f %%, %d within 1 %%\n",
              bands, 100 * worst, within_1_percent);
  EXPECT_EQ(bands, 16);
  EXPECT_GE(within_1_percent, bands / 2);
}

TEST(EnvironmentFields, WaveElevationVarianceIsHsSquaredOver16) {
  for (WaveSpectrum spectrum : {WaveSpectrum::kPiersonMoskowitz, WaveSpectrum::kJonswap}) {
    for (double spreading : {0.0, 2.0}) {
      WaveParams p;
      p.significant_height = 0.8;
      p.peak_period = 4.0;
      p.spectrum = spectrum;
      p.spreading_exponent = spreading;
      p.seed = 11;
      ASSERT_TRUE([&] { Problems q; p.validate(q, ""); return q.empty(); }());
      const WaveField waves(p, 9.81);
      std::vector<double> zeta;
      for (double t = 0; t < 4 * 3600.0; t += 0.2) zeta.push_back(waves.elevation(10.0, -4.0, t));
      const double target = p.significant_height * p.significant_height / 16.0;
      std::printf("[ measured ] %s, spreading %g: elevation variance %.5f m^2, Hs^2/16 = %.5f (%.2f %%)\n",
                  spectrum == WaveSpectrum::kJonswap ? "JONSWAP" : "Pierson-Moskowitz", spreading,
                  varianceOf(zeta), target, 100 * (varianceOf(zeta) / target - 1));
      EXPECT_NEAR(varianceOf(zeta) / target, 1.0, 0.05);
    }
  }
}

TEST(EnvironmentFields, WaveYawMomentVanishesInHeadAndBeamSeasAndPeaksQuartering) {
  WaveParams p;
  p.significant_height = 0.5;
  p.peak_period = 3.0;
  p.direction_from_deg = 0.0;  // from north: travelling south
  p.seed = 5;
  const WaveField waves(p, 9.81);
  const WaveLoads loads(1025.0, 9.81, 2.0, 0.5, 0.13);
  // Mean |N| over a minute for each heading; beta = chi - psi = pi - psi.
  const auto meanAbs = [&](double psi, int dof) {
    double s = 0;
    int n = 0;
    for (double t = 0; t < 60.0; t += 0.05, ++n) s += std::abs(loads.wrench(waves, 0, 0, psi, t)(dof));
    return s / n;
  };
  const double head = meanAbs(0.0, 5), beam = meanAbs(M_PI / 2, 5), following = meanAbs(M_PI, 5);
  double peak = 0, peak_beta = 0;
  for (int deg = 0; deg <= 180; deg += 5) {
    const double beta = deg * M_PI / 180.0;
    const double n = meanAbs(M_PI - beta, 5);
    if (n > peak) {
      peak = n;
      peak_beta = deg;
    }
  }
  std::printf("[ measured ] mean |N|: head %.3g, beam %.3g, following %.3g, peak %.3f N m at beta %g deg\n",
              head, beam, following, peak, peak_beta);
  EXPECT_LE(head, 1e-9 * peak);
  EXPECT_LE(beam, 1e-9 * peak);
  EXPECT_LE(following, 1e-9 * peak);
  EXPECT_TRUE(peak_beta == 45 || peak_beta == 135) << peak_beta;
  EXPECT_GT(peak, 0.0);
  // Surge only in head seas, sway only in beam seas.
  EXPECT_LE(meanAbs(0.0, 1), 1e-9 * meanAbs(M_PI / 2, 1));
  EXPECT_LE(meanAbs(M_PI / 2, 0), 1e-9 * meanAbs(0.0, 0));
  // The Froude-Krylov force of a gentle slope on the box: rho g V s, V = L B T.
  EXPECT_NEAR(loads.forceGain(), 1025.0 * 9.81 * 2.0 * 0.5 * 0.13, 1e-9);
}

TEST(EnvironmentFields, MovingBoatMeetsTheWavesAtTheEncounterFrequency) {
  WaveParams p;
  p.significant_height = 0.3;
  p.peak_period = 3.0;
  p.components = 1;
  p.min_frequency_ratio = 0.99;
  p.max_frequency_ratio = 1.01;
  p.direction_from_deg = 0.0;
  const WaveField waves(p, 9.81);
  const WaveComponent& c = waves.components().front();
  for (double heading_deg : {0.0, 60.0, 120.0, 180.0}) {  // head sea ... following sea
    const double psi = heading_deg * M_PI / 180.0, speed = 1.5;
    const double beta = c.direction_to - psi;
    const double we = encounterFrequency(c.omega, c.wave_number, speed, beta);
    // Zero crossings of the elevation met at the CO over 10 minutes.
    int crossings = 0;
    double last = waves.elevation(0, 0, 0), first_t = -1, last_t = 0;
    for (double t = 0.001; t < 600.0; t += 0.001) {
      const double z = waves.elevation(speed * t * std::cos(psi), speed * t * std::sin(psi), t);
      if ((z > 0) != (last > 0)) {
        if (first_t < 0) first_t = t; else ++crossings;
        last_t = t;
      }
      last = z;
    }
    const double measured = M_PI * crossings / (last_t - first_t);
    std::printf("[ measured ] heading %g deg, wave omega %.4f: encounter %.4f rad/s, from zero crossings %.4f\n",
                heading_deg, c.omega, std::abs(we), measured);
    EXPECT_NEAR(measured, std::abs(we), 0.005 * c.omega);
  }
}

TEST(EnvironmentFields, CurrentVariesSlowlyAroundItsMean) {
  CurrentParams p;
  p.speed = 0.5;
  p.direction_to_deg = 90.0;
  p.speed_std = 0.05;
  p.direction_std_deg = 5.0;
  p.time_constant = 300.0;
  p.seed = 2;
  const CurrentField current(p);
  std::vector<double> speed, dir;
  double max_rate = 0;
  for (double t = 0; t < 48 * 3600.0; t += 5.0) {
    speed.push_back(current.speed(t));
    dir.push_back(current.directionTo(t) * 180 / M_PI);
    if (t > 0) max_rate = std::max(max_rate, std::abs(speed.back() - speed[speed.size() - 2]) / 5.0);
  }
  std::printf("[ measured ] current speed mean %.4f std %.4f m/s, direction mean %.3f std %.3f deg, "
              "max |dV/dt| %.2e m/s^2\n", meanOf(speed), std::sqrt(varianceOf(speed)), meanOf(dir),
              std::sqrt(varianceOf(dir)), max_rate);
  EXPECT_NEAR(meanOf(speed), 0.5, 0.01);
  EXPECT_NEAR(std::sqrt(varianceOf(speed)), 0.05, 0.05 * 0.1);
  EXPECT_NEAR(meanOf(dir), 90.0, 1.0);
  EXPECT_NEAR(std::sqrt(varianceOf(dir)), 5.0, 0.5);
  // Slowly: the harmonics up to 100 / tau give dV/dt a standard deviation of
  // sigma / tau sqrt(200 / pi) = 1.3e-3 m/s^2; the largest of 35,000 samples stays within 5 of it.
  EXPECT_LT(max_rate, 5.0 * 0.05 / 300.0 * std::sqrt(200.0 / M_PI));
}

TEST(EnvironmentFields, WindProfileIsLogarithmicThroughTheReferenceHeight) {
  WindParams w;
  w.speed = 6.0;
  w.direction_from_deg = 90.0;  // from the east: the air moves west
  const WindField field(w);
  EXPECT_NEAR(field.profileFactor(10.0), 1.0, 1e-15);
  EXPECT_NEAR(field.profileFactor(1.55), std::log(1.55 / 2e-4) / std::log(10.0 / 2e-4), 1e-15);
  const Vec3 v = field.velocityNed(12.3, 10.0);
  EXPECT_NEAR(v(0), 0.0, 1e-12);
  EXPECT_NEAR(v(1), -6.0, 1e-12);
  EXPECT_EQ(v(2), 0.0);
}

TEST(HullWindage, BlendermannCoefficientsHaveTheirSignsAndSymmetry) {
  WindageParams p = test_support::otterParams().windage;
  p.include_still_air = true;
  const HullWindage w(p, 1.225);
  // From ahead: drag aft, no side force; from starboard (gamma = -pi/2): pushed to port.
  EXPECT_NEAR(w.coefficients(0.0)(0), -p.longitudinal_drag_bow, 1e-12);
  EXPECT_NEAR(w.coefficients(M_PI)(0), p.longitudinal_drag_stern, 1e-12);
  EXPECT_NEAR(w.coefficients(-M_PI / 2)(1), -p.transverse_drag, 1e-12);
  for (double g = 0.05; g < M_PI; g += 0.1) {
    const auto a = w.coefficients(g), b = w.coefficients(-g);
    EXPECT_NEAR(a(0), b(0), 1e-12);
    EXPECT_NEAR(a(1), -b(1), 1e-12);
    EXPECT_NEAR(a(2), -b(2), 1e-12);
    EXPECT_NEAR(a(3), -b(3), 1e-12);
  }
  // A boat at rest heading north, wind 10 m/s from the east (air moving west = -east):
  // pushed to port (-y), heeled to port (K < 0), X = N = 0; q = rho V^2 / 2.
  const Vec6 tau = w.wrench(Vec6::Zero(), 0.0, Vec3(0.0, -10.0, 0.0));
  const double q = 0.5 * 1.225 * 100.0;
  EXPECT_NEAR(tau(1), -q * p.transverse_drag * p.lateral_area, 1e-9);
  EXPECT_NEAR(tau(0), 0.0, 1e-9);
  EXPECT_LT(tau(3), 0.0);
  EXPECT_NEAR(tau(3), p.roll_moment_factor * p.lateral_centroid_height * tau(1), 1e-9);
  EXPECT_NEAR(tau(5), 0.0, 1e-9);
  EXPECT_EQ(tau(2), 0.0);
  EXPECT_EQ(tau(4), 0.0);
  // Moving ahead at 3 m/s in still air: a 3 m/s head wind.
  const Vec6 ahead = w.wrench((Vec6() << 3, 0, 0, 0, 0, 0).finished(), 1.0, Vec3::Zero());
  EXPECT_NEAR(ahead(0), -0.5 * 1.225 * 9.0 * p.longitudinal_drag_bow * p.frontal_area, 1e-9);
  // Without the still-air part (the Otter's setting): nothing in still air, and in wind the
  // difference of the two.
  p.include_still_air = false;
  const HullWindage no_still(p, 1.225);
  const Vec6 nu = (Vec6() << 3, 0.2, 0, 0, 0, 0).finished();
  EXPECT_EQ(no_still.wrench(nu, 1.0, Vec3::Zero()), Vec6::Zero());
  const Vec3 wind(-4.0, 2.0, 0.0);
  const Vec6 diff = w.wrench(nu, 1.0, wind) - w.wrench(nu, 1.0, Vec3::Zero());
  EXPECT_LE((no_still.wrench(nu, 1.0, wind) - diff).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(FastTrig, FastSinCosMatchesTheLibrary) {
  // Every angle the harmonic sums meet in a long run (|w t| up to 1e6 rad: 8 rad/s for 35 h).
  std::vector<double> x;
  for (double v = -1e6; v < 1e6; v += 0.3337) x.push_back(v);
  for (double v = -7.0; v < 7.0; v += 1e-4) x.push_back(v);  // every quadrant boundary
  for (int k = -64; k <= 64; ++k) x.push_back(k * M_PI / 4);
  std::vector<double> s(x.size()), c(x.size());
  sinCosArray(x.data(), s.data(), c.data(), static_cast<int>(x.size()));
  double worst = 0;
  for (size_t i = 0; i < x.size(); ++i)
    worst = std::max({worst, std::abs(s[i] - std::sin(x[i])), std::abs(c[i] - std::cos(x[i]))});
  std::printf("[ measured ] fast sin/cos vs std over %zu angles: max abs difference %.3g\n", x.size(), worst);
  EXPECT_LE(worst, 1e-15);
  double one = 0, two = 0;
  sinCos(0.5, &one, &two);
  EXPECT_NEAR(one, std::sin(0.5), 1e-16);
  EXPECT_NEAR(two, std::cos(0.5), 1e-16);
}
