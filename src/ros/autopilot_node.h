/// \file autopilot_node.h
/// \brief autopilot_node: the example client (DESIGN.md §3). From the sensor topics only (imu,
/// gps/fix, gps/vel, wind_sensor) it steers a course of marks (~marks, or a `goal`), holding a
/// heading with a PID on the rudder, trimming the wing to an angle of attack, beating to
/// windward in tacks and gybing downwind (model/autopilot*.h), and publishes `cmd` every
/// ~control_period of sim time, stamped with the control tick t_c = k * control_period.
/// A tick is triggered by the imu message stamped t_c. With ~lockstep it waits until it holds,
/// for gps/fix, gps/vel and wind_sensor, the newest sample scheduled at or before t_c (the
/// sensors sample at n / rate: ~gps_rate, ~wind_sensor_rate), and uses only samples stamped
/// <= t_c, so that a lockstep run is the same at any real-time factor.
#pragma once

#include <ros/ros.h>
#include <geometry_msgs/PointStamped.h>
#include <geometry_msgs/TwistStamped.h>
#include <geometry_msgs/Vector3Stamped.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/NavSatFix.h>
#include <std_msgs/Float64.h>

#include <GeographicLib/LocalCartesian.hpp>

#include <deque>
#include <map>
#include <string>
#include <vector>

#include "catamaran_sim/model/autopilot.h"
#include "catamaran_sim/model/autopilot_guidance.h"
#include "catamaran_sim/ros/msg_conversions.h"

namespace catamaran_sim {
namespace ros_glue {

class AutopilotNode {
 public:
  AutopilotNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);
  /// \brief Reads and checks every parameter; false (after ROS_FATAL per problem) if any is bad.
  bool init();
  /// \brief Spins until shutdown (or the course is done with ~exit_when_done); exit code.
  int run();

 private:
  // set-up and inputs (autopilot_node.cpp)
  bool readParams();
  void setupRos();
  void onImu(const sensor_msgs::Imu::ConstPtr& msg);
  void onGoal(const geometry_msgs::PointStamped::ConstPtr& msg);
  void onHeadingSetpoint(const std_msgs::Float64::ConstPtr& msg);
  /// \brief True (counted, warned at most every 2 s) if `problem` is not "": the message of
  /// `input` is then ignored.
  bool rejected(const std::string& input, const std::string& problem);
  void publishDiagnostics();
  /// \brief Runs the due ticks whose inputs are complete (or waited for too long).
  void processPending();
  /// \brief The stamp of the newest sample of a sensor at `rate_ns` scheduled at or before t.
  static ros::Time scheduled(const ros::Time& t, int64_t period_ns);
  // control (autopilot_control.cpp)
  /// \brief Consumes the samples stamped <= t, decides and publishes the cmd stamped t.
  void tick(const ros::Time& t, const sensor_msgs::Imu& imu);
  void consumeSamples(const ros::Time& t);
  void finish(double t);

  ros::NodeHandle nh_, pnh_;
  std::string name_;

  // parameters
  double control_period_ = 0.1;  ///< [s] sim
  int64_t control_ns_ = 100000000, imu_ns_ = 20000000, gps_ns_ = 200000000, wind_ns_ = 100000000;
  bool lockstep_ = false;
  double lockstep_timeout_ = 2.0;  ///< [s] wall, waiting for a scheduled sample
  bool exit_when_done_ = false;
  double true_wind_tau_ = 5.0;     ///< [s] low-pass of the true wind estimate
  std::string base_frame_, world_frame_, imu_frame_, gps_frame_, wind_sensor_frame_;
  model::HeadingControlParams heading_params_;
  model::SailTrimParams trim_params_;
  model::GuidanceParams guidance_params_;
  double wind_tau_ = 1.0;          ///< [s] low-pass of the apparent wind
  std::vector<Eigen::Vector2d> course_;
  GeographicLib::LocalCartesian geo_;

  // core
  model::HeadingController heading_;
  model::SailTrimmer trimmer_;
  model::Guidance guidance_;
  model::LowPass2 apparent_, true_wind_;

  // inputs, buffered by arrival (each topic in stamp order)
  std::deque<sensor_msgs::Imu::ConstPtr> imu_hist_;   ///< for the attitude at a wind sample
  std::deque<sensor_msgs::Imu::ConstPtr> ticks_;      ///< imu messages of due ticks
  std::deque<sensor_msgs::NavSatFix::ConstPtr> fixes_;
  std::deque<geometry_msgs::TwistStamped::ConstPtr> vels_;
  std::deque<geometry_msgs::Vector3Stamped::ConstPtr> winds_;
  ros::Time newest_fix_, newest_vel_, newest_wind_;
  bool have_fix_msg_ = false, have_vel_msg_ = false, have_wind_msg_ = false;
  ros::WallTime waiting_since_;
  unsigned long late_ticks_ = 0, missed_imu_ticks_ = 0;

  // state
  bool ticked_ = false;
  ros::Time last_tick_;
  double last_rudder_ = 0.0, last_sail_ = 0.0;
  bool have_position_ = false, have_velocity_ = false;
  Eigen::Vector2d position_ = Eigen::Vector2d::Zero();  ///< world ENU [m]
  Eigen::Vector3d velocity_ = Eigen::Vector3d::Zero();  ///< over ground, world ENU [m/s]
  ros::Time velocity_stamp_, wind_stamp_;
  bool have_velocity_stamp_ = false, have_wind_stamp_ = false;
  double distance_ = 0.0;          ///< sailed, from gps/vel [m]
  double last_progress_ = 0.0;     ///< sim time of the last progress line [s]
  bool started_ = false, done_ = false;
  double start_time_ = 0.0;
  bool heading_override_ = false;  ///< ~heading_setpoint received: hold it, no course
  double override_heading_ = 0.0, pending_heading_ = 0.0;
  bool pending_override_ = false, pending_goal_ = false;
  Eigen::Vector2d pending_goal_point_ = Eigen::Vector2d::Zero();
  double heading_setpoint_ = 0.0;

  // rejected inputs
  std::map<std::string, unsigned long> rejected_;  ///< by input topic
  std::string last_problem_;
  ros::WallTime last_warn_;

  ros::Publisher cmd_pub_, diag_pub_;
  ros::Publisher setpoint_pub_;    ///< autopilot/heading_setpoint (std_msgs/Float64, ROS yaw [rad])
  std::vector<ros::Subscriber> subs_;
  ros::WallTimer wait_timer_, diag_timer_;
};

}  // namespace ros_glue
}  // namespace catamaran_sim
