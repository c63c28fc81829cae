/// \file environment_node.h
/// \brief environment_node: wind, current and waves around one boat (DESIGN.md §3). Answers
/// every accepted odometry message at stamp t with `wind` (true wind at the sail's height) and
/// `current` (both world ENU), `disturbance_wrench` (wind on the hull plus wave loads, base_link
/// FLU) and its two parts, and `waves` (SeaState), all stamped t: the lockstep contract of §5.
/// With ~lockstep_send_ahead the wind and current of the next stamp go out with that answer
/// instead (they depend on time alone), so that their receivers need not wait for this node.
/// Everything is a pure function of sim time and the seeds (model::Environment). Markers at a
/// lower rate; the mean wind, current and sea state can be changed with dynamic_reconfigure.
#pragma once

#include <boost/thread/recursive_mutex.hpp>
#include <dynamic_reconfigure/server.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>

#include "catamaran_sim/EnvironmentConfig.h"

#include <memory>
#include <string>
#include <vector>

#include "catamaran_sim/model/environment.h"
#include "catamaran_sim/model/vessel_model.h"
#include "catamaran_sim/ros/param_reader.h"

namespace catamaran_sim {
namespace ros_glue {

/// \brief The boat's state as the environment needs it, Fossen's frames.
struct BoatState {
  double north = 0.0, east = 0.0;  ///< position of the CO, world NED [m]
  double psi = 0.0;                ///< heading, clockwise from north [rad]
  model::Vec6 nu = model::Vec6::Zero();  ///< body FRD velocity [m/s, rad/s]
};

class EnvironmentNode {
 public:
  EnvironmentNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);
  /// \brief Reads and checks every parameter and the vessel file; false (after logging every
  /// problem with ROS_FATAL) if anything is wrong.
  bool init();
  /// \brief Spins until shutdown; returns the process exit code.
  int run();

 private:
  // set-up and inputs (environment_node.cpp)
  bool readParams();
  void readEnvironmentParams(ParamReader& r);
  void setupRos();
  void onOdom(const nav_msgs::Odometry::ConstPtr& msg);
  void rejectOdom(const std::string& why);
  void onReconfigure(catamaran_sim::EnvironmentConfig& config, uint32_t level);
  // output (environment_publish.cpp)
  /// \brief The answer to the odometry of `stamp`; `fluids`: with the wind and the current.
  void publish(const ros::Time& stamp, const BoatState& b, const model::EnvironmentSample& s, bool fluids);
  /// \brief `wind` and `current` of `stamp` (from s.wind_ned, s.current_ned).
  void publishFluids(const ros::Time& stamp, const model::EnvironmentSample& s);
  void publishMarkers(const ros::Time& stamp, const BoatState& b, const model::EnvironmentSample& s);
  void publishDiagnostics();

  ros::NodeHandle nh_, pnh_;
  std::string name_;

  // parameters
  std::string vessel_file_;
  bool lockstep_ = false;
  /// lockstep: send the wind and current of the next odometry stamp with each answer (they
  /// depend on time alone), so that their receivers need not wait for this node at the next
  /// exchange. The next stamp is this one plus the spacing of the last two.
  bool send_ahead_ = false;
  double marker_rate_ = 2.0;        ///< [Hz] sim; 0 = no markers
  std::string world_frame_, base_frame_;

  // model
  std::unique_ptr<model::VesselModel> model_;
  model::EnvironmentParams params_;  ///< in force (valid)
  std::unique_ptr<model::Environment> env_;

  // dynamic_reconfigure (the callbacks run on the spinning thread, as the odometry's)
  boost::recursive_mutex reconfigure_mutex_;  ///< the server's; held by updateConfig
  std::unique_ptr<dynamic_reconfigure::Server<catamaran_sim::EnvironmentConfig>> reconfigure_;
  catamaran_sim::EnvironmentConfig good_config_;  ///< the values of params_
  unsigned long reconfigure_refused_ = 0;

  // state and statistics
  bool have_odom_ = false;
  ros::Time odom_time_;             ///< stamp of the last odometry answered
  ros::Time marker_time_;           ///< stamp of the last markers
  bool have_markers_ = false;
  model::EnvironmentSample last_;   ///< the last sample published
  ros::Duration odom_spacing_;      ///< between the last two odometry stamps answered (0: none yet)
  ros::Time ahead_stamp_;           ///< of the wind and current last sent ahead (0: none)
  unsigned long sent_ahead_ = 0;
  unsigned long answered_ = 0, odom_rejected_ = 0;
  std::string last_problem_;
  ros::WallTime last_warn_;

  ros::Publisher wind_pub_, current_pub_, wrench_pub_, wind_hull_pub_, waves_wrench_pub_;
  ros::Publisher sea_pub_, markers_pub_, diag_pub_;
  ros::Subscriber odom_sub_;
  ros::WallTimer diag_timer_;
};

/// \brief EnvironmentParams with the dynamic_reconfigure values of `c` put in.
model::EnvironmentParams withConfig(model::EnvironmentParams p, const catamaran_sim::EnvironmentConfig& c);
/// \brief The dynamic_reconfigure values of `p`.
catamaran_sim::EnvironmentConfig toConfig(const model::EnvironmentParams& p);

}  // namespace ros_glue
}  // namespace catamaran_sim
