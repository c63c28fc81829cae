/// \file hull_windage.h
/// \brief Wind on the hull's above-water body: seed 001 eqs 3.40-3.44 with the coefficients of
/// Blendermann (1994), "Parameter identification of wind loads on ships", J. Wind Eng. Ind.
/// Aerodyn. 51, 339-351 (as restated in Fossen 2021 §10.1.2), q = rho_a V_rw^2 / 2:
///   X = q C_X A_F,  Y = q C_Y A_L,  K = q C_K A_L H_m,  N = q C_N A_L L_oa,  Z = M = 0
///   C_X = -CD_l,AF cos(g) / den,  C_Y = CD_t sin(g) / den,  den = 1 - d/2 (1 - CD_l/CD_t) sin^2(2g)
///   CD_l = CD_l,AF A_F / A_L,  C_K = kappa (s_H / H_m) C_Y,  H_m = A_L / L_oa,
///   C_N = (s_L / L_oa - 0.18 (|g| - pi/2)) C_Y
/// with the relative wind of seed eqs 3.41-3.44 in the horizontal plane (psi only):
///   u_rw = u - u_w, v_rw = v - v_w, g = -atan2(v_rw, u_rw), V_rw^2 = u_rw^2 + v_rw^2
/// (g = 0: wind from ahead; g = -pi/2: wind from starboard). The seed's eq 3.38 omits q.
/// With include_still_air false the wrench of the motion alone (u, v in still air) is taken
/// off, for hulls whose damping already holds it.
#pragma once

#include "catamaran_sim/model/types.h"
#include "catamaran_sim/model/vessel_params.h"

namespace catamaran_sim {
namespace model {

class HullWindage {
 public:
  HullWindage(const WindageParams& p, double rho_air);
  /// \brief Wrench at the CO, body FRD [N, N m], for body velocity nu (u, v used), heading
  /// psi and the true wind `wind_ned` (air velocity, NED) at the lateral centroid height.
  Vec6 wrench(const Vec6& nu, double psi, const Vec3& wind_ned) const;
  /// \brief The coefficients C_X, C_Y, C_K, C_N at relative wind angle g [rad].
  Eigen::Vector4d coefficients(double gamma) const;
  /// \brief The wrench of relative air velocity (u_rw, v_rw) in body axes [N, N m].
  Vec6 relativeWindWrench(double u_rw, double v_rw) const;
  const WindageParams& params() const { return p_; }

 private:
  WindageParams p_;
  double rho_air_;
  double mean_height_;  ///< H_m = A_L / L_oa [m]
};

}  // namespace model
}  // namespace catamaran_sim
