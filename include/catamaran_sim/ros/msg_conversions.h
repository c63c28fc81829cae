/// \file msg_conversions.h
/// \brief Core state and wrenches (NED/FRD, Eigen) to and from ROS messages (ENU/FLU), using
/// frame_conversions.h only.
#pragma once

#include <diagnostic_msgs/DiagnosticStatus.h>
#include <geometry_msgs/Accel.h>
#include <geometry_msgs/Point.h>
#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Twist.h>
#include <geometry_msgs/TwistStamped.h>
#include <geometry_msgs/Vector3.h>
#include <geometry_msgs/Vector3Stamped.h>
#include <geometry_msgs/Wrench.h>
#include <geometry_msgs/WrenchStamped.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/NavSatFix.h>
#include <ros/publisher.h>

#include <boost/make_shared.hpp>

#include <string>

#include "catamaran_sim/model/input_limits.h"
#include "catamaran_sim/model/problems.h"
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

// The limits of the values accepted on an input topic (model/input_limits.h).
using model::kMaxAcceleration;
using model::kMaxAngularAcceleration;
using model::kMaxAttitude;
using model::kMaxCurrentSpeed;
using model::kMaxForce;
using model::kMaxPosition;
using model::kMaxRate;
using model::kMaxSpeed;
using model::kMaxTorque;
using model::kMaxWindSpeed;
using model::kUnitQuaternionTolerance;

// Checks of received messages. Each returns "" if the message can be used, else one
// "field = value: allowed [unit]" per problem, joined by "; " (model::Problem's form, as the
// parameters are reported), e.g. "vector.x = nan: must be in [-200, 200] [m/s]".

/// \brief The problems as one text, "; " between them ("" if there are none).
std::string problemText(const model::Problems& p);
/// \brief Two problem texts as one ("" if both are "").
std::string joinProblems(const std::string& a, const std::string& b);
/// \brief Each component finite and within [-limit, limit] [unit]; `field` names the vector.
std::string vectorProblem(const geometry_msgs::Vector3& v, const std::string& field, double limit,
                          const std::string& unit);
/// \brief A Vector3Stamped: `vector` as above, frame_id `frame` (or empty).
std::string vectorProblem(const geometry_msgs::Vector3Stamped& m, const std::string& frame, double limit,
                          const std::string& unit);
/// \brief A point: each coordinate finite and within [-limit, limit] [unit].
std::string pointProblem(const geometry_msgs::Point& p, const std::string& field, double limit,
                         const std::string& unit);
/// \brief A TwistStamped: linear within kMaxSpeed, angular within kMaxRate, frame_id `frame`.
std::string twistProblem(const geometry_msgs::TwistStamped& m, const std::string& frame);
/// \brief Force within kMaxForce, torque within kMaxTorque (fields wrench.force.x, ...).
std::string wrenchProblem(const geometry_msgs::Wrench& w);
/// \brief A WrenchStamped: the wrench as above, frame_id `frame` (or empty).
std::string wrenchProblem(const geometry_msgs::WrenchStamped& m, const std::string& frame);
/// \brief Linear within kMaxAcceleration, angular within kMaxAngularAcceleration.
std::string accelProblem(const geometry_msgs::Accel& a);
/// \brief A frame_id must be `expected` or empty (empty means `expected`).
std::string frameProblem(const std::string& frame_id, const std::string& expected,
                         const std::string& field = "header.frame_id");
/// \brief Finite components whose norm is 1 within kUnitQuaternionTolerance.
std::string quaternionProblem(const geometry_msgs::Quaternion& q, const std::string& field);
/// \brief Odometry: position within kMaxPosition, a unit orientation, twist within kMaxSpeed
/// and kMaxRate; frame_id `world_frame` and child_frame_id `base_frame` (or empty).
/// Covariances are not used and not checked.
std::string odometryProblem(const nav_msgs::Odometry& m, const std::string& world_frame,
                            const std::string& base_frame);
/// \brief Imu: a unit orientation, angular velocity within kMaxRate, linear acceleration
/// (specific force) within kMaxAcceleration, frame_id `frame` (or empty). Covariances unused.
std::string imuProblem(const sensor_msgs::Imu& m, const std::string& frame);
/// \brief NavSatFix: latitude in [-90, 90], longitude in [-180, 180] [deg], altitude in
/// [-1e4, 1e5] [m], frame_id `frame` (or empty). A fix without a fix (status < STATUS_FIX) is
/// not a problem of the message: the caller ignores it.
std::string navSatFixProblem(const sensor_msgs::NavSatFix& m, const std::string& frame);

/// \brief Publishes a copy of `msg` held by a shared pointer: subscribers in the same process
/// (nodelets) receive that pointer, never a serialised copy; others get it serialised as usual.
/// Nothing is copied when no one subscribes.
template <class M>
void publishShared(const ros::Publisher& pub, const M& msg) {
  if (pub.getNumSubscribers() > 0) pub.publish(boost::make_shared<M>(msg));
}

}  // namespace ros_glue
}  // namespace catamaran_sim
