#include "catamaran_sim/model/hull_windage.h"

#include <cmath>

namespace catamaran_sim {
namespace model {

HullWindage::HullWindage(const WindageParams& p, double rho_air)
    : p_(p), rho_air_(rho_air), mean_height_(p.lateral_area / p.length_overall) {}

Eigen::Vector4d HullWindage::coefficients(double gamma) const {
  const double g = std::abs(gamma);
  const double cd_l_af = g <= M_PI / 2 ? p_.longitudinal_drag_bow : p_.longitudinal_drag_stern;
  const double cd_l = cd_l_af * p_.frontal_area / p_.lateral_area;
  const double s2g = std::sin(2.0 * gamma);
  const double den = 1.0 - 0.5 * p_.cross_force * (1.0 - cd_l / p_.transverse_drag) * s2g * s2g;
  const double cx = -cd_l_af * std::cos(gamma) / den;
  const double cy = p_.transverse_drag * std::sin(gamma) / den;
  const double ck = p_.roll_moment_factor * (p_.lateral_centroid_height / mean_height_) * cy;
  const double cn = (p_.lateral_centroid_x / p_.length_overall - 0.18 * (g - M_PI / 2)) * cy;
  return {cx, cy, ck, cn};
}

Vec6 HullWindage::relativeWindWrench(double u_rw, double v_rw) const {
  const double v2 = u_rw * u_rw + v_rw * v_rw;
  Vec6 tau = Vec6::Zero();
  if (!(v2 > 0.0)) return tau;
  const Eigen::Vector4d k = coefficients(-std::atan2(v_rw, u_rw));  // eq 3.42
  const double q = 0.5 * rho_air_ * v2;
  tau(0) = q * k(0) * p_.frontal_area;
  tau(1) = q * k(1) * p_.lateral_area;
  tau(3) = q * k(2) * p_.lateral_area * mean_height_;
  tau(5) = q * k(3) * p_.lateral_area * p_.length_overall;
  return tau;
}

Vec6 HullWindage::wrench(const Vec6& nu, double psi, const Vec3& wind_ned) const {
  // Seed 001 eqs 3.43-3.44: the air velocity in the horizontal body axes (psi only).
  // Without wind, what the wind adds is nothing (the two terms below would cancel exactly).
  if (!p_.include_still_air && wind_ned(0) == 0.0 && wind_ned(1) == 0.0) return Vec6::Zero();
  const double c = std::cos(psi), s = std::sin(psi);
  const double u_w = c * wind_ned(0) + s * wind_ned(1);
  const double v_w = -s * wind_ned(0) + c * wind_ned(1);
  Vec6 tau = relativeWindWrench(nu(0) - u_w, nu(1) - v_w);
  if (!p_.include_still_air) tau -= relativeWindWrench(nu(0), nu(1));
  return tau;
}

}  // namespace model
}  // namespace catamaran_sim
