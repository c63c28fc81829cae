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

namespace {
template <class Xyz>
void requireXyz(model::Problems& p, const std::string& field, const Xyz& v, double limit,
                const std::string& unit) {
  p.requireRange(field + ".x", v.x, -limit, limit, unit);
  p.requireRange(field + ".y", v.y, -limit, limit, unit);
  p.requireRange(field + ".z", v.z, -limit, limit, unit);
}

void requireUnit(model::Problems& p, const std::string& field, const geometry_msgs::Quaternion& o) {
  const double c[] = {o.w, o.x, o.y, o.z};
  const char* name[] = {".w", ".x", ".y", ".z"};
  bool finite = true;
  for (int i = 0; i < 4; ++i) {
    p.requireFinite(field + name[i], c[i], "-");
    finite = finite && std::isfinite(c[i]);
  }
  const double norm = std::hypot(std::hypot(o.w, o.x), std::hypot(o.y, o.z));  // no overflow
  if (finite && !(std::abs(norm - 1.0) <= kUnitQuaternionTolerance))
    p.add(field, "(norm " + model::formatNumber(norm) + ")",
          "must be a unit quaternion (norm within " + model::formatNumber(kUnitQuaternionTolerance) + " of 1)");
}

void requireFrame(model::Problems& p, const std::string& field, const std::string& frame_id,
                  const std::string& expected) {
  if (!frame_id.empty() && frame_id != expected)
    p.add(field, "'" + frame_id + "'", "must be '" + expected + "' (or empty)");
}

}  // namespace

std::string problemText(const model::Problems& p) {
  std::string s;
  for (const auto& q : p.list()) s += (s.empty() ? "" : "; ") + q.str();
  return s;
}

std::string joinProblems(const std::string& a, const std::string& b) {
  return a.empty() ? b : b.empty() ? a : a + "; " + b;
}

std::string vectorProblem(const geometry_msgs::Vector3& v, const std::string& field, double limit,
                          const std::string& unit) {
  model::Problems p;
  requireXyz(p, field, v, limit, unit);
  return problemText(p);
}

std::string vectorProblem(const geometry_msgs::Vector3Stamped& m, const std::string& frame, double limit,
                          const std::string& unit) {
  return joinProblems(vectorProblem(m.vector, "vector", limit, unit), frameProblem(m.header.frame_id, frame));
}

std::string pointProblem(const geometry_msgs::Point& p, const std::string& field, double limit,
                         const std::string& unit) {
  model::Problems problems;
  requireXyz(problems, field, p, limit, unit);
  return problemText(problems);
}

std::string twistProblem(const geometry_msgs::TwistStamped& m, const std::string& frame) {
  model::Problems p;
  requireXyz(p, "twist.linear", m.twist.linear, kMaxSpeed, "m/s");
  requireXyz(p, "twist.angular", m.twist.angular, kMaxRate, "rad/s");
  requireFrame(p, "header.frame_id", m.header.frame_id, frame);
  return problemText(p);
}

std::string wrenchProblem(const geometry_msgs::WrenchStamped& m, const std::string& frame) {
  return joinProblems(wrenchProblem(m.wrench), frameProblem(m.header.frame_id, frame));
}

std::string wrenchProblem(const geometry_msgs::Wrench& w) {
  model::Problems p;
  requireXyz(p, "wrench.force", w.force, kMaxForce, "N");
  requireXyz(p, "wrench.torque", w.torque, kMaxTorque, "N m");
  return problemText(p);
}

std::string accelProblem(const geometry_msgs::Accel& a) {
  model::Problems p;
  requireXyz(p, "accel.linear", a.linear, kMaxAcceleration, "m/s^2");
  requireXyz(p, "accel.angular", a.angular, kMaxAngularAcceleration, "rad/s^2");
  return problemText(p);
}

std::string frameProblem(const std::string& frame_id, const std::string& expected, const std::string& field) {
  model::Problems p;
  requireFrame(p, field, frame_id, expected);
  return problemText(p);
}

std::string quaternionProblem(const geometry_msgs::Quaternion& q, const std::string& field) {
  model::Problems p;
  requireUnit(p, field, q);
  return problemText(p);
}

std::string odometryProblem(const nav_msgs::Odometry& m, const std::string& world_frame,
                            const std::string& base_frame) {
  model::Problems p;
  requireXyz(p, "pose.pose.position", m.pose.pose.position, kMaxPosition, "m");
  requireUnit(p, "pose.pose.orientation", m.pose.pose.orientation);
  requireXyz(p, "twist.twist.linear", m.twist.twist.linear, kMaxSpeed, "m/s");
  requireXyz(p, "twist.twist.angular", m.twist.twist.angular, kMaxRate, "rad/s");
  requireFrame(p, "header.frame_id", m.header.frame_id, world_frame);
  requireFrame(p, "child_frame_id", m.child_frame_id, base_frame);
  return problemText(p);
}

std::string imuProblem(const sensor_msgs::Imu& m, const std::string& frame) {
  model::Problems p;
  requireUnit(p, "orientation", m.orientation);
  requireXyz(p, "angular_velocity", m.angular_velocity, kMaxRate, "rad/s");
  requireXyz(p, "linear_acceleration", m.linear_acceleration, kMaxAcceleration, "m/s^2");
  requireFrame(p, "header.frame_id", m.header.frame_id, frame);
  return problemText(p);
}

std::string navSatFixProblem(const sensor_msgs::NavSatFix& m, const std::string& frame) {
  model::Problems p;
  p.requireRange("latitude", m.latitude, -90.0, 90.0, "deg");
  p.requireRange("longitude", m.longitude, -180.0, 180.0, "deg");
  p.requireRange("altitude", m.altitude, -1e4, 1e5, "m");
  requireFrame(p, "header.frame_id", m.header.frame_id, frame);
  return problemText(p);
}

}  // namespace ros_glue
}  // namespace catamaran_sim
