/// \file capsize.h
/// \brief Capsize detection with hysteresis, shared by `simulate` and dynamics_node.
///
/// The heel is the angle between the body's down axis (FRD z) and the world's down (NED z):
/// acos(cos phi cos theta) for zyx Euler angles, in [0, pi]. At zero pitch it is |phi|; it
/// exceeds 90 deg exactly when |phi| > 90 deg (theta is within +-90 deg), i.e. the deck faces
/// the water. A capsize is reported once, when the heel first exceeds `capsize_angle`; the
/// detector re-arms only when the boat is back within `upright_angle` of upright, so a boat
/// rolling about 90 deg, or lying inverted, is not reported again and again.
/// The comparisons are on cos(heel): no trigonometry per step.
#pragma once

#include <cmath>

#include "catamaran_sim/model/vessel_state.h"

namespace catamaran_sim {
namespace model {

/// \brief cos(heel) of a state: the (3,3) element of R_NED<-FRD, cos(phi) cos(theta).
double cosHeel(const StateVector& x, Attitude attitude);

class CapsizeDetector {
 public:
  enum class Event { kNone, kCapsized, kUpright };
  static constexpr double kDefaultCapsizeAngle = M_PI / 2;  ///< [rad] 90 deg
  static constexpr double kDefaultUprightAngle = M_PI / 6;  ///< [rad] 30 deg: well upright again
  static constexpr double kDefaultUprightDwell = 3.0;       ///< [s] upright that long to re-arm

  /// \brief Angles [rad] with 0 < upright_angle < capsize_angle <= pi; dwell [s] >= 0.
  explicit CapsizeDetector(double capsize_angle = kDefaultCapsizeAngle,
                           double upright_angle = kDefaultUprightAngle,
                           double upright_dwell = kDefaultUprightDwell);

  /// \brief Feeds the state's cos(heel) at time t [s] (non-decreasing); kCapsized once per
  /// capsize, kUpright once when a capsized boat has been within upright_angle for
  /// upright_dwell (the detector is re-armed).
  Event update(double t, double cos_heel);
  Event update(double t, const StateVector& x, Attitude attitude) { return update(t, cosHeel(x, attitude)); }

  bool capsized() const { return capsized_; }
  unsigned long count() const { return count_; }        ///< capsizes reported
  double lastCapsizeTime() const { return last_time_; }  ///< [s]; NaN before the first
  double maxHeel() const;                                ///< [rad], of all states fed
  double capsizeAngle() const { return capsize_angle_; }
  double uprightAngle() const { return upright_angle_; }
  double uprightDwell() const { return upright_dwell_; }
  /// \brief Back to the initial (armed, nothing seen) state.
  void reset();

 private:
  double capsize_angle_, upright_angle_, upright_dwell_;
  double cos_capsize_, cos_upright_;
  bool capsized_ = false;
  unsigned long count_ = 0;
  double last_time_ = NAN;
  double upright_since_ = NAN;  ///< capsized: when the heel last came within upright_angle
  double min_cos_ = 1.0;
};

}  // namespace model
}  // namespace catamaran_sim
