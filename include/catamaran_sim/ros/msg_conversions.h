/// \file msg_conversions.h
/// \brief Core state and wrenches (NED/FRD, Eigen) to and from ROS messages (ENU/FLU), using
/// frame_conversions.h only.
#pragma once

#include <diagnostic_msgs/DiagnosticStatus.h>
#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Twist.h>
#include <geometry_msgs/Vector3.h>
#include <geometry_msgs/Wrench.h>
#include <nav_msgs/Odometry.h>
#include <ros/publisher.h>

#include <boost/make_shared.hpp>

#include <string>

#include "catamaran_sim/model/types.h"
#include "catamaran_sim/ros/frame_conversions.h"

namespace catamaran_sim {
namespace ros_glue {

geometry_msgs::Vector3 toMsg(const Eigen::Vector3d& v);
Eigen::Vector3d fromMsg(const geometry_msgs::Vector3& v);

/// \brief A body wrench [N, N m] FRD -> geometry_msgs/Wrench in FLU.
geometry_msgs::Wrench wrenchFrdToMsg(const model::Vec6& tau_frd);
/// \brief geometry_msgs/Wrench in FLU -> body wrench FRD [N, N m].
model::Vec6 wrenchMsgToFrd(const geometry_msgs::Wrench& w);

/// \brief Pose of the CO in world (ENU) from the NED position and the FRD attitude in NED.
geometry_msgs::Pose poseToMsg(const Eigen::Vector3d& p_ned, const Eigen::Quaterniond& q_ned_frd);
/// \brief Body twist nu (FRD) -> Twist in base_link (FLU).
geometry_msgs::Twist twistToMsg(const model::Vec6& nu_frd);

/// \brief Appends a key-value pair to a diagnostics status.
void addValue(diagnostic_msgs::DiagnosticStatus& status, const std::string& key,
              const std::string& value);

/// \brief True if every field is finite.
bool allFinite(const geometry_msgs::Wrench& w);
bool allFinite(const geometry_msgs::Vector3& v);
/// \brief Why an odometry message cannot be used ("" if it can): a NaN or Inf in the pose or
/// twist, an orientation that is not a unit quaternion (to 1e-3), or a frame_id or
/// child_frame_id (when set) other than `world_frame` and `base_frame`.
std::string odometryProblem(const nav_msgs::Odometry& m, const std::string& world_frame,
                            const std::string& base_frame);

/// \brief Publishes a copy of `msg` held by a shared pointer: subscribers in the same process
/// (nodelets) receive that pointer, never a serialised copy; others get it serialised as usual.
/// Nothing is copied when no one subscribes.
template <class M>
void publishShared(const ros::Publisher& pub, const M& msg) {
  if (pub.getNumSubscribers() > 0) pub.publish(boost::make_shared<M>(msg));
}

}  // namespace ros_glue
}  // namespace catamaran_sim
