#include "catamaran_sim/model/nomoto.h"

#include <algorithm>
#include <cmath>

#include "catamaran_sim/model/integrator.h"

namespace catamaran_sim {
namespace model {

double nomotoResponse(const NomotoModel& m, double delta, double r0, double t) {
  const double r_ss = m.K * delta;
  return r_ss + (r0 - r_ss) * std::exp(-t / m.T);
}

namespace {
/// \brief y_T of T y' + y = delta(t), y(0) = 0, at the samples.
void firstOrder(const std::vector<double>& t, const std::vector<double>& delta, double T,
                std::vector<double>* y) {
  y->assign(t.size(), 0.0);
  for (size_t i = 1; i < t.size(); ++i) {
    const double e = std::exp(-(t[i] - t[i - 1]) / T);
    const double d = 0.5 * (delta[i] + delta[i - 1]);
    (*y)[i] = d + ((*y)[i - 1] - d) * e;
  }
}

/// \brief For fixed T: K of least squares of r_i - r0 e_i = K y_i, e_i = exp(-t_i/T);
/// returns the sum of squared residuals.
double fitK(const std::vector<double>& t, const std::vector<double>& r,
            const std::vector<double>& delta, double T, double* K) {
  std::vector<double> y;
  firstOrder(t, delta, T, &y);
  const double r0 = r.front();
  double num = 0.0, den = 0.0;
  for (size_t i = 0; i < t.size(); ++i) {
    num += y[i] * (r[i] - r0 * std::exp(-t[i] / T));
    den += y[i] * y[i];
  }
  *K = den > 0.0 ? num / den : 0.0;
  double sse = 0.0;
  for (size_t i = 0; i < t.size(); ++i) {
    const double res = *K * y[i] + r0 * std::exp(-t[i] / T) - r[i];
    sse += res * res;
  }
  return sse;
}
}  // namespace

std::vector<double> nomotoSimulate(const NomotoModel& m, const std::vector<double>& t,
                                   const std::vector<double>& delta, double r0) {
  std::vector<double> y;
  firstOrder(t, delta, m.T, &y);
  for (size_t i = 0; i < t.size(); ++i) y[i] = m.K * y[i] + r0 * std::exp(-t[i] / m.T);
  return y;
}

NomotoModel fitNomoto(const std::vector<double>& t, const std::vector<double>& r,
                      double delta) {
  return fitNomoto(t, r, std::vector<double>(t.size(), delta));
}

NomotoModel fitNomoto(const std::vector<double>& t, const std::vector<double>& r,
                      const std::vector<double>& delta) {
  NomotoModel m;
  bool any = false;
  for (double d : delta) any = any || d != 0.0;
  if (t.size() < 3 || t.size() != r.size() || t.size() != delta.size() || !any) return m;
  // Coarse scan of log T, then golden section around the best grid point.
  const double lo = std::log(0.01), hi = std::log(1000.0);
  const int n = 60;
  double best = lo, best_sse = INFINITY, K;
  for (int i = 0; i <= n; ++i) {
    const double s = lo + (hi - lo) * i / n;
    const double sse = fitK(t, r, delta, std::exp(s), &K);
    if (sse < best_sse) best_sse = sse, best = s;
  }
  double a = std::max(lo, best - (hi - lo) / n), b = std::min(hi, best + (hi - lo) / n);
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double c = b - g * (b - a), d = a + g * (b - a);
  double fc = fitK(t, r, delta, std::exp(c), &K), fd = fitK(t, r, delta, std::exp(d), &K);
  for (int it = 0; it < 100 && b - a > 1e-10; ++it) {
    if (fc < fd) {
      b = d, d = c, fd = fc;
      c = b - g * (b - a);
      fc = fitK(t, r, delta, std::exp(c), &K);
    } else {
      a = c, c = d, fc = fd;
      d = a + g * (b - a);
      fd = fitK(t, r, delta, std::exp(d), &K);
    }
  }
  m.T = std::exp(0.5 * (a + b));
  const double sse = fitK(t, r, delta, m.T, &m.K);
  m.rms_error = std::sqrt(sse / t.size());
  const std::vector<double> fit = nomotoSimulate(m, t, delta, r.front());
  for (size_t i = 0; i < t.size(); ++i) m.max_error = std::max(m.max_error, std::abs(fit[i] - r[i]));
  return m;
}

namespace {
StateVector restState(const VesselModel& model, Attitude attitude) {
  const double trim = model.params().ballast.model == BallastModel::kTrimMoment
                          ? model.params().ballast.trim_initial
                          : 0.0;
  return makeState(Vec6::Zero(), Vec6::Zero(), Vec2::Zero(), trim, attitude);
}

/// \brief Straight running from rest for `settle` s at propeller speed n; the final state.
StateVector runStraight(const VesselModel& model, double n, double settle, double h,
                        Attitude attitude) {
  StateVector x = restState(model, attitude);
  Inputs in;
  in.n_cmd = Vec2(n, n);
  const long steps = std::lround(settle / h);
  for (long k = 0; k < steps; ++k) step(model, Integrator::kRk4, attitude, in, h, x);
  return x;
}
}  // namespace

double propellerSpeedFor(const VesselModel& model, double speed, double settle, double h,
                         Attitude attitude) {
  double lo = 0.0, hi = model.propellers().maxSpeed();
  if (runStraight(model, hi, settle, h, attitude)(kNu) < speed) return -1.0;
  for (int it = 0; it < 40 && hi - lo > 1e-6; ++it) {
    const double mid = 0.5 * (lo + hi);
    (runStraight(model, mid, settle, h, attitude)(kNu) < speed ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

TurningResponse runTurningTest(const VesselModel& model, const TurningTest& test) {
  TurningResponse out;
  out.n = propellerSpeedFor(model, test.speed, test.settle, test.step, test.attitude);
  if (out.n < 0.0) return out;
  StateVector x = runStraight(model, out.n, test.settle, test.step, test.attitude);
  out.u0 = x(kNu);
  Inputs in;
  in.n_cmd = Vec2(out.n, out.n);
  if (test.input == SteeringInput::kRudder) in.rudder_cmd = test.delta;
  else in.n_cmd += Vec2(test.delta, -test.delta);  // port faster: turns to starboard, r > 0
  const long steps = std::lround(test.duration / test.step);
  const auto steering = [&](const StateVector& s) {
    if (test.input == SteeringInput::kRudder) return s(kRudder);
    const Vec2 n = model.saturatedPropellers(s);
    return 0.5 * (n(0) - n(1));
  };
  const double steering0 = test.input == SteeringInput::kRudder ? 0.0 : steering(x);
  out.t.push_back(0.0);
  out.r.push_back(x(kNu + 5));
  out.delta.push_back(steering(x) - steering0);
  for (long k = 1; k <= steps; ++k) {
    step(model, Integrator::kRk4, test.attitude, in, test.step, x);
    out.t.push_back(k * test.step);
    out.r.push_back(x(kNu + 5));
    out.delta.push_back(steering(x) - steering0);
  }
  return out;
}

}  // namespace model
}  // namespace catamaran_sim
