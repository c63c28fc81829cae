/// \file hydrostatics.h
/// \brief Restoring of the twin-pontoon hull, moved from the centre of flotation to the CO
/// with H([LCF, 0, 0]) (seed 000 §6 eqs 22-31; notes §5): linear in z, phi, theta (Fossen's,
/// the Euler option), or the same stiffnesses applied at any attitude (the quaternion option).
#pragma once

#include "catamaran_sim/model/types.h"
#include "catamaran_sim/model/vessel_params.h"

namespace catamaran_sim {
namespace model {

class Hydrostatics {
 public:
  /// \param m_t total mass [kg]; z_g vertical CG of hull plus payload, FRD [m]
  Hydrostatics(const PhysicalConstants& c, const RigidBodyParams& rb,
               const HydrostaticsParams& hs, double m_t, double z_g);

  double volume() const { return volume_; }      ///< displaced volume [m^3]
  double draft() const { return draft_; }        ///< T [m]
  double gmTransverse() const { return gm_t_; }  ///< GM_T [m]
  double gmLongitudinal() const { return gm_l_; }///< GM_L [m]
  double weight() const { return weight_; }      ///< rho g V [N]
  /// \brief Largest righting moment in roll, W y_pont cos(h) - W BG sin(h) at the heel h where
  /// it meets G44 sin(h) (the windward pontoon lifts) [N m], and that heel [rad].
  double rollMomentLimit(double* heel) const;
  const Vec6& stiffnessAtCf() const { return G_cf_; }  ///< diag of G_CF [N/m, N m/rad]
  const Mat6& stiffness() const { return G_; }   ///< G about the CO

  /// \brief Restoring wrench -G eta (only z, phi, theta columns are non-zero) [N, N m].
  Vec6 restoring(double z, double phi, double theta) const;
  /// \brief The restoring at any attitude, R body -> NED, z the CO's depth [m]: the heave
  /// force -rho g A_w z_cf along NED down (z_cf the depth change of the CF; near upright its
  /// horizontal components weighted by 1 - cos(heel)), the roll righting moment -G44 cos(theta)
  /// sin(phi) up to the one-pontoon moment W (y_pont cos(heel) - BG sin(heel)), the pitch one
  /// -G55 sin(theta), both moved to the CO. Below the heel at which a pontoon lifts it differs
  /// from restoring(z, phi, theta) by terms of third order in z and the angles; it is bounded,
  /// continuous through every attitude, and lets a boat capsize; it lifts a boat that lies deep
  /// on its side, bow or back (the linear heave force, fixed in body axes, drives it down).
  /// \return wrench at the CO, body FRD [N, N m]
  Vec6 restoringAtAttitude(double z, const Mat3& R) const;

 private:
  double volume_, draft_, gm_t_, gm_l_, lcf_;  ///< [m^3, m, m, m, m]
  double bg_, weight_, pontoon_offset_;        ///< G above B [m], rho g V [N], y_pont [m]
  Vec6 G_cf_;
  Mat6 G_;
};

}  // namespace model
}  // namespace catamaran_sim
