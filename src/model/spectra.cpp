#include "catamaran_sim/model/spectra.h"

#include <cmath>

namespace catamaran_sim {
namespace model {

double norsokWindSpectrumHz(double f_hz, double u10, double z) {
  constexpr double n = 0.468;
  const double x = 172.0 * f_hz * std::pow(z / 10.0, 2.0 / 3.0) * std::pow(u10 / 10.0, -0.75);
  return 320.0 * (u10 / 10.0) * (u10 / 10.0) * std::pow(z / 10.0, 0.45) /
         std::pow(1.0 + std::pow(x, n), 5.0 / (3.0 * n));
}

double piersonMoskowitz(double omega, double hs, double tp) {
  if (!(omega > 0.0)) return 0.0;
  const double wp = 2.0 * M_PI / tp;
  const double r4 = std::pow(wp / omega, 4);
  return 5.0 / 16.0 * hs * hs * r4 / omega * std::exp(-1.25 * r4);
}

double jonswap(double omega, double hs, double tp, double gamma) {
  if (!(omega > 0.0)) return 0.0;
  const double wp = 2.0 * M_PI / tp;
  const double sigma = omega <= wp ? 0.07 : 0.09;
  const double d = (omega - wp) / (sigma * wp);
  return (1.0 - 0.287 * std::log(gamma)) * piersonMoskowitz(omega, hs, tp) *
         std::pow(gamma, std::exp(-0.5 * d * d));
}

double gaussMarkovSpectrum(double omega, double sigma, double tau) {
  const double wt = omega * tau;
  return 2.0 * sigma * sigma * tau / M_PI / (1.0 + wt * wt);
}

}  // namespace model
}  // namespace catamaran_sim
