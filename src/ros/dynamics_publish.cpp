// dynamics_node output: static frames, odometry, tf, acceleration, forces, /clock, diagnostics.
#include <catamaran_sim/ForceBreakdown.h>
#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/AccelStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>

#include <cstdio>

#include "catamaran_sim/model/kinematics.h"
#include "catamaran_sim/ros/frame_conversions.h"
#include "catamaran_sim/ros/msg_conversions.h"
#include "dynamics_node.h"

namespace catamaran_sim {
namespace ros_glue {

namespace {
geometry_msgs::TransformStamped makeTransform(const std::string& parent, const std::string& child,
                                          const Eigen::Vector3d& p, const Eigen::Quaterniond& q,
                                          const ros::Time& stamp) {
  geometry_msgs::TransformStamped t;
  t.header.stamp = stamp;
  t.header.frame_id = parent;
  t.child_frame_id = child;
  t.transform.translation = toMsg(p);
  t.transform.rotation.w = q.w();
  t.transform.rotation.x = q.x();
  t.transform.rotation.y = q.y();
  t.transform.rotation.z = q.z();
  return t;
}
}  // namespace

Eigen::Quaterniond DynamicsNode::attitudeNedFrd() const {
  if (attitude_ == model::Attitude::kQuaternion) {
    const model::Vec4 q = x_.segment<4>(model::kAtt);
    return Eigen::Quaterniond(q(0), q(1), q(2), q(3)).normalized();
  }
  const model::Vec4 q = model::quaternionFromEuler(x_(model::kAtt), x_(model::kAtt + 1), x_(model::kAtt + 2));
  return Eigen::Quaterniond(q(0), q(1), q(2), q(3));
}

void DynamicsNode::publishStaticFrames() {
  const ros::Time t0;
  static_tf_.sendTransform(std::vector<geometry_msgs::TransformStamped>{
      makeTransform(world_frame_, world_ned_frame_, Eigen::Vector3d::Zero(), frames::enuFromNed(), t0),
      makeTransform(base_frame_, base_frd_frame_, Eigen::Vector3d::Zero(), frames::frdFromFlu(), t0)});
}

void DynamicsNode::publishClock(ClockSend when) {
  if (!publish_clock_) return;
  if (when != ClockSend::kIfBehind) clock_due_ = simTime();
  const ros::Time t = clock_due_;
  const ros::WallTime now = ros::WallTime::now();
  const bool shown = clock_sent_ > 0 && clock_out_ == t;
  if (when != ClockSend::kAlways && shown) return;
  if (when == ClockSend::kIfDue && clock_sent_ > 0 && (now - clock_out_wall_).toSec() < clock_min_interval_) return;
  rosgraph_msgs::Clock c;
  c.clock = t;
  publishShared(clock_pub_, c);
  clock_out_ = t;
  clock_out_wall_ = now;
  ++clock_sent_;
}

void DynamicsNode::publishState() {
  const ros::Time stamp = simTime();
  published_k_ = k_;
  publishClock(ClockSend::kIfDue);
  const Eigen::Vector3d p_ned = x_.segment<3>(model::kPos);
  const model::Vec6 nu = x_.segment<6>(model::kNu);
  nav_msgs::Odometry odom;
  odom.header.stamp = stamp;
  odom.header.frame_id = world_frame_;
  odom.child_frame_id = base_frame_;
  odom.pose.pose = poseToMsg(p_ned, attitudeNedFrd());
  odom.twist.twist = twistToMsg(nu);
  publishShared(odom_pub_, odom);
  geometry_msgs::TransformStamped tf;
  tf.header = odom.header;
  tf.child_frame_id = base_frame_;
  tf.transform.translation.x = odom.pose.pose.position.x;
  tf.transform.translation.y = odom.pose.pose.position.y;
  tf.transform.translation.z = odom.pose.pose.position.z;
  tf.transform.rotation = odom.pose.pose.orientation;
  tf_.sendTransform(tf);

  bool forces_wanted = forces_pub_.getNumSubscribers() > 0;
  for (const auto& p : part_pubs_) forces_wanted = forces_wanted || p.getNumSubscribers() > 0;
  const bool forces_due = forces_wanted && k_ % forces_every_ == 0;
  const bool accel_due = accel_pub_.getNumSubscribers() > 0;
  if (!forces_due && !accel_due) return;
  model::HullForces f;
  const model::StateVector dx = model_->derivative(x_, currentInputs(), attitude_, &f);
  // A finite state can still have a non-finite derivative (it is about to blow up): then
  // neither the acceleration nor the forces are published.
  bool finite = dx.allFinite();
  for (const model::Vec6* v : {&f.restoring, &f.ballast, &f.damping, &f.crossflow, &f.coriolis, &f.keel,
                               &f.propellers, &f.external})
    finite = finite && v->allFinite();
  if (!finite) {
    last_problem_ = "non-finite forces at t = " + std::to_string(stamp.toSec()) + " s: accel and forces not published";
    return;
  }
  if (accel_due) {
    // Acceleration of the CO relative to the world, in body axes: nu1_dot + w x nu1 [m/s^2];
    // angular acceleration w_dot [rad/s^2]. FRD -> FLU.
    const Eigen::Vector3d v = nu.head<3>(), w = nu.tail<3>();
    geometry_msgs::AccelStamped a;
    a.header.stamp = stamp;
    a.header.frame_id = base_frame_;
    a.accel.linear = toMsg(frames::frdToFlu(Eigen::Vector3d(dx.segment<3>(model::kNu) + w.cross(v))));
    a.accel.angular = toMsg(frames::frdToFlu(Eigen::Vector3d(dx.segment<3>(model::kNu + 3))));
    publishShared(accel_pub_, a);
  }
  if (forces_due) publishForces(f, stamp);
}

void DynamicsNode::publishForces(const model::HullForces& f, const ros::Time& stamp) {
  catamaran_sim::ForceBreakdown b;
  b.header.stamp = stamp;
  b.header.frame_id = base_frame_;
  const model::Vec6 hull_total = f.restoring + f.ballast + f.damping + f.crossflow + f.coriolis + f.keel;
  b.restoring = wrenchFrdToMsg(f.restoring);
  b.payload = wrenchFrdToMsg(f.ballast);
  b.damping = wrenchFrdToMsg(f.damping);
  b.crossflow = wrenchFrdToMsg(f.crossflow);
  b.coriolis = wrenchFrdToMsg(f.coriolis);
  b.keel = wrenchFrdToMsg(f.keel);
  b.propellers = wrenchFrdToMsg(f.propellers);
  b.actuators = wrenchFrdToMsg(actuator_.value);
  b.disturbances = wrenchFrdToMsg(disturbance_.value);
  b.total = wrenchFrdToMsg(hull_total + f.propellers + f.external);
  publishShared(forces_pub_, b);
  const geometry_msgs::Wrench* parts[] = {&b.restoring, &b.payload, &b.damping, &b.crossflow, &b.coriolis,
                                          &b.keel, &b.actuators, &b.disturbances, &b.total};
  for (size_t i = 0; i < part_pubs_.size(); ++i) {
    if (part_pubs_[i].getNumSubscribers() == 0) continue;
    geometry_msgs::WrenchStamped w;
    w.header = b.header;
    w.wrench = *parts[i];
    publishShared(part_pubs_[i], w);
  }
}

std::string DynamicsNode::pacingSummary() const {
  if (!publish_clock_ || !(rtf_ > 0.0) || pacing_.count() == 0) return "";
  char text[400];
  const std::string poll = poll_priority_.state();
  std::snprintf(text, sizeof text, ", pacing: stepping thread %s%s%s, published steps late by median %.3f ms, "
                "99th percentile %.3f ms, max %.3f ms", scheduling_.c_str(), poll.empty() ? "" : ", poll thread ",
                poll.c_str(), pacing_.quantile(0.5) * 1e3,
                pacing_.quantile(0.99) * 1e3, pacing_.max() * 1e3);
  return text;
}

void DynamicsNode::publishDiagnostics(bool force) {
  const ros::WallTime now = ros::WallTime::now();
  const double dt = (now - stats_wall_).toSec();
  if (!force && dt < 1.0) return;
  if (dt > 0) {
    achieved_rate_ = (k_ - stats_k_) / dt;
    achieved_rtf_ = achieved_rate_ * step_;
  }
  stats_wall_ = now;
  stats_k_ = k_;
  diagnostic_msgs::DiagnosticArray arr;
  arr.header.stamp = simTime();
  diagnostic_msgs::DiagnosticStatus s;
  s.name = name_ + ": simulation";
  s.hardware_id = "catamaran_sim";
  unsigned long rejected = 0, timeouts = 0;
  std::string absent;
  for (const HeldInput* in : inputs_) {
    rejected += in->rejected;
    timeouts += in->timeouts;
    if (in->required_in_lockstep && in->absent) absent += (absent.empty() ? "" : ", ") + in->name;
  }
  if (failed_) {
    s.level = diagnostic_msgs::DiagnosticStatus::ERROR;
    s.message = "integration stopped: non-finite state";
  } else if (!absent.empty()) {
    s.level = diagnostic_msgs::DiagnosticStatus::WARN;
    s.message = "lockstep inputs absent (last values held): " + absent;
  } else if (capsize_.capsized()) {
    s.level = diagnostic_msgs::DiagnosticStatus::WARN;
    s.message = "capsized";
  } else if (rejected || timeouts) {
    s.level = diagnostic_msgs::DiagnosticStatus::WARN;
    s.message = "inputs rejected or late";
  } else {
    s.level = diagnostic_msgs::DiagnosticStatus::OK;
    s.message = paused_ ? "paused" : "running";
  }
  addValue(s, "sim_time [s]", std::to_string(simTime().toSec()));
  addValue(s, "steps per second", std::to_string(achieved_rate_));
  addValue(s, "clock messages", std::to_string(clock_sent_));
  addValue(s, "real-time factor", std::to_string(achieved_rtf_));
  addValue(s, "paused", paused_ ? "true" : "false");
  addValue(s, "stepping thread", scheduling_.empty() ? "not started" : scheduling_);
  if (step_on_arrival_) addValue(s, "exchanges stepped on the poll thread", std::to_string(exchanges_on_arrival_));
  if (realtime_priority_ > 0) addValue(s, "poll thread", poll_priority_.state().empty() ? "not yet" : poll_priority_.state());
  if (publish_clock_ && rtf_ > 0.0) {  // how late the published steps' wake-ups came (paced runs)
    addValue(s, "pacing lateness p99 [ms]", std::to_string(pacing_.quantile(0.99) * 1e3));
    addValue(s, "pacing lateness max [ms]", std::to_string(pacing_.max() * 1e3));
  }
  for (const HeldInput* in : inputs_) {
    addValue(s, in->name + " rejected", std::to_string(in->rejected));
    addValue(s, in->name + " lockstep timeouts", std::to_string(in->timeouts));
    if (!in->required_in_lockstep) continue;
    addValue(s, in->name + " absent", in->absent ? "true" : "false");
    addValue(s, in->name + " outages", std::to_string(in->outages));
    addValue(s, in->name + " returns", std::to_string(in->returns));
    addValue(s, in->name + " odometry not waited for", std::to_string(in->not_waited));
  }
  addValue(s, "capsized", capsize_.capsized() ? "true" : "false");
  addValue(s, "capsizes", std::to_string(capsize_.count()));
  addValue(s, "last capsize at [s]", capsize_.count() ? std::to_string(capsize_.lastCapsizeTime()) : "never");
  addValue(s, "largest heel [deg]", std::to_string(capsize_.maxHeel() * 180.0 / M_PI));
  addValue(s, "last problem", last_problem_.empty() ? "none" : last_problem_);
  arr.status.push_back(s);
  publishShared(diag_pub_, arr);
}

}  // namespace ros_glue
}  // namespace catamaran_sim
