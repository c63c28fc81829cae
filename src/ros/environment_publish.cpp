// environment_node output: wind, current, disturbance_wrench (and parts), waves, markers,
// diagnostics.
#include <catamaran_sim/SeaState.h>
#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/Vector3Stamped.h>
#include <geometry_msgs/WrenchStamped.h>
#include <visualization_msgs/MarkerArray.h>

#include <cmath>

#include "catamaran_sim/model/environment_config.h"
#include "catamaran_sim/ros/frame_conversions.h"
#include "catamaran_sim/ros/msg_conversions.h"
#include "environment_node.h"

namespace catamaran_sim {
namespace ros_glue {

namespace {
constexpr double kWindArrowScale = 0.5;     // [m per m/s] length of the wind arrow
constexpr double kCurrentArrowScale = 2.0;  // [m per m/s] length of the current arrow
constexpr int kPatchCells = 20;             // sea-surface patch: cells per side
constexpr double kPatchSize = 20.0;         // [m] side of the patch, centred on the boat

/// \brief Angle in (-pi, pi] [rad].
double wrap(double a) { return std::atan2(std::sin(a), std::cos(a)); }

geometry_msgs::Point point(double x, double y, double z) {
  geometry_msgs::Point p;
  p.x = x;
  p.y = y;
  p.z = z;
  return p;
}

visualization_msgs::Marker arrow(const std_msgs::Header& h, int id, const Eigen::Vector3d& from,
                                 const Eigen::Vector3d& to, float r, float g, float b) {
  visualization_msgs::Marker m;
  m.header = h;
  m.ns = "environment";
  m.id = id;
  m.pose.orientation.w = 1.0;
  if ((to - from).norm() < 1e-6) {
    m.action = visualization_msgs::Marker::DELETE;  // no wind or no current: no arrow
    return m;
  }
  m.type = visualization_msgs::Marker::ARROW;
  m.action = visualization_msgs::Marker::ADD;
  m.points = {point(from.x(), from.y(), from.z()), point(to.x(), to.y(), to.z())};
  m.scale.x = 0.08;  // shaft diameter [m]
  m.scale.y = 0.2;   // head diameter [m]
  m.scale.z = 0.3;   // head length [m]
  m.color.r = r;
  m.color.g = g;
  m.color.b = b;
  m.color.a = 1.0f;
  return m;
}
}  // namespace

void EnvironmentNode::publishFluids(const ros::Time& stamp, const model::EnvironmentSample& s) {
  geometry_msgs::Vector3Stamped v;
  v.header.stamp = stamp;
  v.header.frame_id = world_frame_;
  v.vector = toMsg(frames::nedToEnu(Eigen::Vector3d(s.current_ned.x(), s.current_ned.y(), 0.0)));
  publishShared(current_pub_, v);
  v.vector = toMsg(frames::nedToEnu(s.wind_ned));
  publishShared(wind_pub_, v);
}

void EnvironmentNode::publish(const ros::Time& stamp, const BoatState& b, const model::EnvironmentSample& s,
                              bool fluids) {
  // The lockstep inputs of the dynamics node first, then the actuator node's wind.
  geometry_msgs::WrenchStamped w;
  w.header.stamp = stamp;
  w.header.frame_id = base_frame_;
  w.wrench = wrenchFrdToMsg(s.disturbance());
  publishShared(wrench_pub_, w);
  if (fluids) publishFluids(stamp, s);

  w.wrench = wrenchFrdToMsg(s.wind_on_hull);
  publishShared(wind_hull_pub_, w);
  w.wrench = wrenchFrdToMsg(s.waves);
  publishShared(waves_wrench_pub_, w);

  const model::WaveParams& wp = env_->waves().params();
  catamaran_sim::SeaState sea;
  sea.header.stamp = stamp;
  sea.header.frame_id = world_frame_;
  sea.significant_height = wp.significant_height;
  sea.peak_period = wp.peak_period;
  // Travels TO chi = from + pi (NED, clockwise from north); ENU yaw = pi/2 - chi.
  const double chi = wp.direction_from_deg * model::kDegree + M_PI;
  sea.direction = wrap(frames::psiToRosYaw(chi));
  sea.spreading_exponent = wp.spreading_exponent;
  sea.components = static_cast<uint32_t>(env_->waves().components().size());
  sea.elevation = s.elevation;
  if (!env_->waves().calm()) {
    const double omega = env_->waves().peakFrequency();
    const double k = omega * omega / model_->params().constants.g;  // deep water
    sea.peak_encounter_frequency =
        model::encounterFrequency(omega, k, std::hypot(b.nu(0), b.nu(1)), wrap(chi - b.psi));
  }
  publishShared(sea_pub_, sea);
}

void EnvironmentNode::publishMarkers(const ros::Time& stamp, const BoatState& b, const model::EnvironmentSample& s) {
  std_msgs::Header h;
  h.stamp = stamp;
  h.frame_id = world_frame_;
  const Eigen::Vector3d boat(b.east, b.north, 0.0);  // ENU
  visualization_msgs::MarkerArray arr;
  const Eigen::Vector3d wind_from = boat + Eigen::Vector3d(0, 0, env_->windHeight());
  arr.markers.push_back(arrow(h, 0, wind_from, wind_from + kWindArrowScale * frames::nedToEnu(s.wind_ned),
                              0.2f, 0.6f, 1.0f));
  const Eigen::Vector3d current_from = boat + Eigen::Vector3d(0, 0, 0.05);
  const Eigen::Vector3d current_enu(s.current_ned.y(), s.current_ned.x(), 0.0);
  arr.markers.push_back(arrow(h, 1, current_from, current_from + kCurrentArrowScale * current_enu,
                              0.1f, 0.9f, 0.3f));

  visualization_msgs::Marker sea;
  sea.header = h;
  sea.ns = "environment";
  sea.id = 2;
  sea.pose.orientation.w = 1.0;
  if (env_->waves().calm()) {
    sea.action = visualization_msgs::Marker::DELETE;  // calm: no patch
  } else {
    sea.type = visualization_msgs::Marker::TRIANGLE_LIST;
    sea.action = visualization_msgs::Marker::ADD;
    sea.scale.x = sea.scale.y = sea.scale.z = 1.0;
    sea.color.r = 0.1f;
    sea.color.g = 0.35f;
    sea.color.b = 0.8f;
    sea.color.a = 0.6f;
    const int n = kPatchCells + 1;
    const double d = kPatchSize / kPatchCells;
    std::vector<geometry_msgs::Point> grid(n * n);
    const double t = stamp.toSec();
    for (int i = 0; i < n; ++i)      // east
      for (int j = 0; j < n; ++j) {  // north
        const double e = b.east + (i - kPatchCells / 2) * d, nn = b.north + (j - kPatchCells / 2) * d;
        grid[i * n + j] = point(e, nn, env_->waves().elevation(nn, e, t));
      }
    for (int i = 0; i + 1 < n; ++i)
      for (int j = 0; j + 1 < n; ++j) {
        const auto& a = grid[i * n + j];
        const auto& bq = grid[(i + 1) * n + j];
        const auto& c = grid[(i + 1) * n + j + 1];
        const auto& dq = grid[i * n + j + 1];
        sea.points.insert(sea.points.end(), {a, bq, c, a, c, dq});
      }
  }
  arr.markers.push_back(sea);
  publishShared(markers_pub_, arr);
}

void EnvironmentNode::publishDiagnostics() {
  diagnostic_msgs::DiagnosticArray arr;
  arr.header.stamp = odom_time_;
  diagnostic_msgs::DiagnosticStatus s;
  s.name = name_ + ": environment";
  s.hardware_id = "catamaran_sim";
  if (odom_rejected_ || reconfigure_refused_) {
    s.level = diagnostic_msgs::DiagnosticStatus::WARN;
    s.message = odom_rejected_ ? "odometry rejected" : "reconfigure refused";
  } else {
    s.level = diagnostic_msgs::DiagnosticStatus::OK;
    s.message = have_odom_ ? "running" : "waiting for odometry";
  }
  const model::EnvironmentParams& p = params_;
  addValue(s, "sim_time [s]", std::to_string(odom_time_.toSec()));
  addValue(s, "odometry answered", std::to_string(answered_));
  addValue(s, "wind and current sent ahead", std::to_string(sent_ahead_));
  addValue(s, "odom rejected", std::to_string(odom_rejected_));
  addValue(s, "reconfigure refused", std::to_string(reconfigure_refused_));
  addValue(s, "mean wind speed [m/s]", std::to_string(p.wind.speed));
  addValue(s, "wind from [deg]", std::to_string(p.wind.direction_from_deg));
  addValue(s, "gusts", p.wind.gusts ? "true" : "false");
  addValue(s, "wind speed now [m/s]", std::to_string(last_.wind_ned.norm()));
  addValue(s, "wind height [m]", std::to_string(env_->windHeight()));
  addValue(s, "current speed now [m/s]", std::to_string(last_.current_ned.norm()));
  addValue(s, "current to [deg]", std::to_string(p.current.direction_to_deg));
  addValue(s, "significant wave height [m]", std::to_string(p.waves.significant_height));
  addValue(s, "peak period [s]", std::to_string(p.waves.peak_period));
  addValue(s, "wave elevation [m]", std::to_string(last_.elevation));
  addValue(s, "windage", env_->windage() ? "yes" : "none in the vessel file");
  addValue(s, "last problem", last_problem_.empty() ? "none" : last_problem_);
  arr.status.push_back(s);
  publishShared(diag_pub_, arr);
}

}  // namespace ros_glue
}  // namespace catamaran_sim
