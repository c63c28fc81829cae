#include "catamaran_sim/model/capsize.h"

#include <algorithm>

namespace catamaran_sim {
namespace model {

double cosHeel(const StateVector& x, Attitude attitude) {
  if (attitude == Attitude::kEuler) return std::cos(x(kAtt)) * std::cos(x(kAtt + 1));
  // R(2,2) of the unit quaternion [w x y z] = 1 - 2 (x^2 + y^2) (normalised: the integrator
  // renormalises it each step, and the division keeps it exact for any norm).
  const double w = x(kAtt), qx = x(kAtt + 1), qy = x(kAtt + 2), qz = x(kAtt + 3);
  const double n2 = w * w + qx * qx + qy * qy + qz * qz;
  return n2 > 0.0 ? 1.0 - 2.0 * (qx * qx + qy * qy) / n2 : 1.0;
}

CapsizeDetector::CapsizeDetector(double capsize_angle, double upright_angle, double upright_dwell)
    : capsize_angle_(capsize_angle),
      upright_angle_(upright_angle),
      upright_dwell_(upright_dwell),
      cos_capsize_(std::cos(capsize_angle)),
      cos_upright_(std::cos(upright_angle)) {}

CapsizeDetector::Event CapsizeDetector::update(double t, double cos_heel) {
  if (!std::isfinite(cos_heel)) return Event::kNone;
  min_cos_ = std::min(min_cos_, cos_heel);
  if (!capsized_) {
    if (!(cos_heel < cos_capsize_)) return Event::kNone;  // heel within capsize_angle
    capsized_ = true;
    ++count_;
    last_time_ = t;
    upright_since_ = NAN;
    return Event::kCapsized;
  }
  if (!(cos_heel > cos_upright_)) {  // not (yet, or no longer) within upright_angle
    upright_since_ = NAN;
    return Event::kNone;
  }
  if (std::isnan(upright_since_)) upright_since_ = t;
  if (t - upright_since_ < upright_dwell_) return Event::kNone;
  capsized_ = false;  // re-armed
  return Event::kUpright;
}

double CapsizeDetector::maxHeel() const { return std::acos(std::clamp(min_cos_, -1.0, 1.0)); }

void CapsizeDetector::reset() {
  capsized_ = false;
  count_ = 0;
  last_time_ = NAN;
  upright_since_ = NAN;
  min_cos_ = 1.0;
}

}  // namespace model
}  // namespace catamaran_sim
