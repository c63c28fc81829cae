/// \file autopilot_guidance.h
/// \brief The example autopilot's guidance, free of ROS: a course of marks, and the heading to
/// steer toward the current mark given the true wind, beating to windward in tacks when the
/// mark lies in the no-go zone (tack at the layline, with hysteresis) and gybing downwind when
/// it lies within the dead-run angle. World ENU [m], ROS yaw (CCW from east) [rad].
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace catamaran_sim {
namespace model {

struct GuidanceParams {
  double no_go_angle = 0.785;      ///< close-hauled true wind angle, best upwind VMG [rad]
  double dead_run_angle = 0.0;     ///< broad-reach angle off dead downwind; 0 = run straight [rad]
  double hysteresis = 0.17;        ///< past the layline before a tack or gybe [rad]
  double mark_radius = 5.0;        ///< a mark is rounded within this distance [m]
  double min_tack_interval = 10.0; ///< no tack or gybe sooner than this after the last [s]
};

/// \brief How the boat sails toward the mark.
enum class LegMode { kDirect, kBeat, kRun };
const char* legModeName(LegMode m);

/// \brief One guidance decision.
struct GuidanceOutput {
  double heading = 0.0;   ///< heading setpoint, ROS yaw [rad]
  LegMode mode = LegMode::kDirect;
  int side = 0;           ///< kBeat/kRun: +1 wind on the port side (port tack), -1 starboard
  bool tacked = false, gybed = false;  ///< the setpoint crossed the wind in this update
  bool rounded = false;   ///< a mark was rounded in this update (mark() is the next one)
  bool finished = false;  ///< every mark rounded
};

class Guidance {
 public:
  explicit Guidance(const GuidanceParams& p = GuidanceParams()) : p_(p) {}
  /// \brief Replaces the course (marks in world ENU [m]) and starts at its first mark.
  void setCourse(const std::vector<Eigen::Vector2d>& marks);
  /// \param t time [s]; \param position world ENU [m]; \param wind_from direction the true wind
  /// comes FROM, ROS yaw [rad], NaN if unknown (then straight at the mark); \param yaw current
  /// heading [rad]. With no course (or the course done) the heading is held at `hold`.
  GuidanceOutput update(double t, const Eigen::Vector2d& position, double wind_from, double yaw);
  /// \brief Heading to hold when there is no mark to sail to [rad].
  void setHold(double yaw) { hold_ = yaw; }

  std::size_t mark() const { return index_; }             ///< index of the mark sailed to
  std::size_t marks() const { return marks_.size(); }
  bool finished() const { return !marks_.empty() && index_ >= marks_.size(); }
  int tacks() const { return tacks_; }
  int gybes() const { return gybes_; }
  const GuidanceParams& params() const { return p_; }

 private:
  GuidanceParams p_;
  std::vector<Eigen::Vector2d> marks_;
  std::size_t index_ = 0;
  LegMode mode_ = LegMode::kDirect;
  int side_ = 0;
  double hold_ = 0.0;
  bool have_setpoint_ = false;
  double last_setpoint_ = 0.0;
  double last_turn_ = -1e300;  ///< time of the last tack or gybe [s]
  int tacks_ = 0, gybes_ = 0;
};

}  // namespace model
}  // namespace catamaran_sim
