#include "catamaran_sim/model/hydrostatics.h"

#include <algorithm>
#include <cmath>

namespace catamaran_sim {
namespace model {

Hydrostatics::Hydrostatics(const PhysicalConstants& c, const RigidBodyParams& rb,
                           const HydrostaticsParams& hs, double m_t, double z_g) {
  const double L = rb.length, Bp = hs.pontoon_beam, Cw = hs.waterplane_coefficient;
  const double A_w = Cw * L * Bp;                          // one pontoon [m^2], seed eq 1
  volume_ = m_t / c.rho;                                   // seed eq 22
  draft_ = volume_ / (2.0 * hs.block_coefficient * Bp * L);  // seed eq 23
  // Transverse and longitudinal waterplane moments of both pontoons, seed eqs 25-26 [m^4].
  const double I_T = 2.0 * (1.0 / 12.0) * L * Bp * Bp * Bp *
                         (6.0 * Cw * Cw * Cw / ((1.0 + Cw) * (1.0 + 2.0 * Cw))) +
                     2.0 * A_w * hs.pontoon_offset * hs.pontoon_offset;
  const double I_L = hs.longitudinal_inertia_factor * 2.0 * (1.0 / 12.0) * Bp * L * L * L;
  const double KB = (1.0 / 3.0) * (5.0 * draft_ / 2.0 - volume_ / (2.0 * L * Bp));  // eq 24
  const double KG = draft_ - z_g;
  gm_t_ = KB + I_T / volume_ - KG;  // eq 27
  bg_ = KG - KB;
  weight_ = c.rho * c.g * volume_;
  pontoon_offset_ = hs.pontoon_offset;
  gm_l_ = KB + I_L / volume_ - KG;  // eq 28
  const double rho_g = c.rho * c.g;
  G_cf_ << 0.0, 0.0, rho_g * 2.0 * A_w, rho_g * volume_ * gm_t_, rho_g * volume_ * gm_l_, 0.0;
  lcf_ = hs.lcf;
  const Mat6 H = systemTransform(Vec3(hs.lcf, 0.0, 0.0));  // H(LCF), not H(r_g): notes §5
  G_ = H.transpose() * Mat6(G_cf_.asDiagonal()) * H;
}

Vec6 Hydrostatics::restoring(double z, double phi, double theta) const {
  return -(G_.col(2) * z + G_.col(3) * phi + G_.col(4) * theta);
}

double Hydrostatics::rollMomentLimit(double* heel) const {
  // G44 sin(h) = W (y_pont cos(h) - BG sin(h))  <=>  tan(h) = W y_pont / (G44 + W BG).
  const double h = std::atan2(weight_ * pontoon_offset_, G_cf_(3) + weight_ * bg_);
  if (heel) *heel = h;
  return G_cf_(3) * std::sin(h);
}

Vec6 Hydrostatics::restoringAtAttitude(double z, const Mat3& R) const {
  // Row 2 of R: the NED down components of the body axes, [-s(theta), c(theta) s(phi), c(theta) c(phi)].
  const Vec3 down = R.row(2).transpose();
  const Vec3 r_cf(lcf_, 0.0, 0.0);                       // CF from the CO, body [m]
  const double z_cf = z + down.dot(r_cf);                 // depth change of the CF [m]
  // Heave: -rho g A_w z_cf along NED down. Near upright its body-x and -y components are
  // weighted by 1 - cos(heel) (second order), as the linear model has none: without the
  // weight the Otter's payload equilibrium (z = 3 cm) would gain a surge force of first order
  // in pitch, and the quaternion option would leave Fossen's model. From 90 deg on it is the
  // whole vertical force, which holds up a boat that stands on its bow or lies inverted.
  const double w = std::min(1.0, 1.0 - down(2));
  const Vec3 f = -G_cf_(2) * z_cf * Vec3(w * down(0), w * down(1), down(2));  // [N]
  // Roll: the metacentric G44 sin(heel), but never more than the displacement acting at the
  // leeward pontoon alone once the windward one has left the water, W (y_pont cos(heel) -
  // BG sin(heel)) (the multihull's largest righting moment, as in ISO 12217-2's capsize
  // criteria); no righting beyond the angle where that reaches zero. Pitch: G55 sin(theta).
  const double s_roll = down(1), c_heel = down(2);
  const double flying = weight_ * std::max(0.0, pontoon_offset_ * c_heel - bg_ * std::abs(s_roll));
  const double K = -std::copysign(std::min(G_cf_(3) * std::abs(s_roll), flying), s_roll);
  const Vec3 m_cf(K, G_cf_(4) * down(0), 0.0);           // righting [N m]
  Vec6 tau;
  tau << f, m_cf + r_cf.cross(f);                         // H^T: moved to the CO
  return tau;
}

}  // namespace model
}  // namespace catamaran_sim
