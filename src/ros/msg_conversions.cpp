#include "catamaran_sim/ros/msg_conversions.h"

#include <cmath>

namespace catamaran_sim {
namespace ros_glue {

geometry_msgs::Vector3 toMsg(const Eigen::Vector3d& v) {
  geometry_msgs::Vector3 m;
  m.x = v.x();
  m.y = v.y();
  m.z = v.z();
  return m;
}

Eigen::Vector3d fromMsg(const geometry_msgs::Vector3& v) { return {v.x, v.y, v.z}; }

geometry_msgs::Wrench wrenchFrdToMsg(const model::Vec6& tau) {
  geometry_msgs::Wrench w;
  w.force = toMsg(frames::frdToFlu(Eigen::Vector3d(tau.head<3>())));
  w.torque = toMsg(frames::frdToFlu(Eigen::Vector3d(tau.tail<3>())));
  return w;
}

model::Vec6 wrenchMsgToFrd(const geometry_msgs::Wrench& w) {
  model::Vec6 t;
  t << frames::fluToFrd(fromMsg(w.force)), frames::fluToFrd(fromMsg(w.torque));
  return t;
}

geometry_msgs::Pose poseToMsg(const Eigen::Vector3d& p_ned, const Eigen::Quaterniond& q_ned_frd) {
  geometry_msgs::Pose pose;
  const Eigen::Vector3d p = frames::nedToEnu(p_ned);
  pose.position.x = p.x();
  pose.position.y = p.y();
  pose.position.z = p.z();
  const Eigen::Quaterniond q = frames::nedFrdToEnuFlu(q_ned_frd);
  pose.orientation.w = q.w();
  pose.orientation.x = q.x();
  pose.orientation.y = q.y();
  pose.orientation.z = q.z();
  return pose;
}

geometry_msgs::Twist twistToMsg(const model::Vec6& nu) {
  geometry_msgs::Twist t;
  t.linear = toMsg(frames::frdToFlu(Eigen::Vector3d(nu.head<3>())));
  t.angular = toMsg(frames::frdToFlu(Eigen::Vector3d(nu.tail<3>())));
  return t;
}

void addValue(diagnostic_msgs::DiagnosticStatus& status, const std::string& key,
              const std::string& value) {
  diagnostic_msgs::KeyValue kv;
  kv.key = key;
  kv.value = value;
  status.values.push_back(kv);
}

bool allFinite(const geometry_msgs::Vector3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

bool allFinite(const geometry_msgs::Wrench& w) { return allFinite(w.force) && allFinite(w.torque); }

std::string odometryProblem(const nav_msgs::Odometry& m, const std::string& world_frame,
                            const std::string& base_frame) {
  const auto& p = m.pose.pose.position;
  const auto& o = m.pose.pose.orientation;
  const Eigen::Quaterniond q(o.w, o.x, o.y, o.z);
  if (!(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) && q.coeffs().allFinite() &&
        allFinite(m.twist.twist.linear) && allFinite(m.twist.twist.angular)))
    return "a NaN or Inf in the pose or twist";
  if (std::abs(q.norm() - 1.0) > 1e-3) return "orientation not a unit quaternion";
  const std::string& frame = m.header.frame_id;
  const std::string& child = m.child_frame_id;
  if (!frame.empty() && frame != world_frame) return "frame_id '" + frame + "' is not '" + world_frame + "'";
  if (!child.empty() && child != base_frame)
    return "child_frame_id '" + child + "' is not '" + base_frame + "'";
  return "";
}

}  // namespace ros_glue
}  // namespace catamaran_sim
