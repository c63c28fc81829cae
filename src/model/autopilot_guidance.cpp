/// \file autopilot_guidance.cpp
/// \brief Marks, the no-go zone, tacks at the layline and gybes (autopilot_guidance.h).
#include "catamaran_sim/model/autopilot_guidance.h"

#include <cmath>

#include "catamaran_sim/model/autopilot.h"

namespace catamaran_sim {
namespace model {

const char* legModeName(LegMode m) {
  switch (m) {
    case LegMode::kBeat: return "beat";
    case LegMode::kRun: return "run";
    default: return "direct";
  }
}

void Guidance::setCourse(const std::vector<Eigen::Vector2d>& marks) {
  marks_ = marks;
  index_ = 0;
  mode_ = LegMode::kDirect;
  side_ = 0;
}

GuidanceOutput Guidance::update(double t, const Eigen::Vector2d& position, double wind_from, double yaw) {
  GuidanceOutput out;
  while (index_ < marks_.size() && (marks_[index_] - position).norm() <= p_.mark_radius) {
    ++index_;
    out.rounded = true;
    mode_ = LegMode::kDirect;
  }
  out.finished = finished();
  if (index_ >= marks_.size()) {
    if (out.rounded || !have_setpoint_) hold_ = have_setpoint_ ? last_setpoint_ : hold_;
    out.heading = hold_;
    have_setpoint_ = true;
    last_setpoint_ = out.heading;
    return out;
  }
  const Eigen::Vector2d d = marks_[index_] - position;
  const double bearing = std::atan2(d.y(), d.x());
  double heading = bearing;
  if (std::isfinite(wind_from)) {
    const double rel = wrapAngle(bearing - wind_from);  // 0: the mark dead upwind
    const double ng = p_.no_go_angle, run = M_PI - p_.dead_run_angle, h = p_.hysteresis;
    const bool may_turn = t - last_turn_ >= p_.min_tack_interval;
    // The side the wind is on now (+1 port), and the one whose heading is nearer the mark.
    const double off = wrapAngle(wind_from - yaw);
    const int mark_side = rel > 0 ? -1 : 1;
    const int now_side = std::abs(off) > 0.05 && std::abs(off) < M_PI - 0.05 ? (off > 0 ? 1 : -1) : mark_side;
    switch (mode_) {
      case LegMode::kDirect:
        if (std::abs(rel) < ng) mode_ = LegMode::kBeat;
        else if (p_.dead_run_angle > 0.0 && std::abs(rel) > run) mode_ = LegMode::kRun;
        if (mode_ != LegMode::kDirect) side_ = now_side;
        break;
      case LegMode::kBeat:  // to the layline: the mark abaft the other tack's close-hauled heading
        if (std::abs(rel) > ng + h && (may_turn || rel * side_ < 0)) mode_ = LegMode::kDirect;
        // The boat is on the other tack (it fell back from a tack, or out of irons): sail it.
        else if (may_turn && now_side != side_ && std::abs(off) > h) side_ = now_side;
        break;
      case LegMode::kRun:
        if (std::abs(rel) < run - h && (may_turn || rel * side_ < 0)) mode_ = LegMode::kDirect;
        break;
    }
    out.side = mode_ == LegMode::kDirect ? 0 : side_;
    if (mode_ == LegMode::kBeat) heading = wind_from - side_ * ng;
    if (mode_ == LegMode::kRun) heading = wind_from - side_ * run;
    heading = wrapAngle(heading);
    // A tack or gybe: the setpoint moved to the other side of the wind.
    if (have_setpoint_) {
      const double a0 = wrapAngle(wind_from - last_setpoint_), a1 = wrapAngle(wind_from - heading);
      if ((a0 > 0) != (a1 > 0) && std::abs(wrapAngle(heading - last_setpoint_)) > 0.2) {
        const bool through_wind = std::abs(a0) + std::abs(a1) < M_PI;  // across the bow
        if (through_wind) { ++tacks_; out.tacked = true; }
        else { ++gybes_; out.gybed = true; }
        last_turn_ = t;
      }
    }
  }
  out.mode = mode_;
  out.heading = heading;
  have_setpoint_ = true;
  last_setpoint_ = heading;
  return out;
}

}  // namespace model
}  // namespace catamaran_sim
