/// \file sensor_node.h
/// \brief sensor_node: an IMU, a GNSS receiver and a masthead anemometer on the boat
/// (DESIGN.md §3), from the simulated truth: odometry (pose world ENU, twist base_link FLU),
/// accel (the CO's acceleration, base_link) and the true wind (world ENU).
///
/// Each sensor samples the odometry at its own rate in sim time: sample n is taken at the
/// odometry message whose stamp is nearest n / rate (n = floor((t + T_odom / 2) rate)), and
/// published with that odometry's stamp; so with rates that divide the odometry rate
/// (~odom_rate / rate a whole number, checked) the stamps are exactly n / rate. The noise of
/// sample n is a pure function of (~seed, sensor, channel, n) (model::NoiseChannel): the same
/// seed gives the same measurements at any real-time factor.
///
/// Measurements (sensor frames have base_link's axes, at ~<sensor>/position in base_link):
///   imu:         angular velocity, specific force f = a_sensor - R^T g (g = (0, 0, -9.81)
///                ENU: +9.81 on z at rest, as a real IMU), orientation (q_ENU<-FLU, noise a
///                small rotation in the body frame);
///   gps/fix:     the antenna's world position through a local tangent plane at the datum
///                (GeographicLib::LocalCartesian, WGS84) to latitude, longitude, altitude;
///   gps/vel:     the antenna's velocity over ground, world ENU;
///   wind_sensor: the apparent air velocity at the sensor (where the air moves TO, relative to
///                the moving sensor), sensor frame FLU: v_app = R^T w - (v + omega x r).
///                The apparent wind angle an autopilot wants (where it comes FROM, from the
///                bow, positive to port) is atan2(-y, -x).
/// With ~lockstep, the odometry of stamp t is processed only once the accel stamped t (and,
/// with ~lockstep_wind, the wind stamped t) has arrived, so that a lockstep run is deterministic.
#pragma once

#include <ros/ros.h>
#include <geometry_msgs/AccelStamped.h>
#include <geometry_msgs/TwistStamped.h>
#include <geometry_msgs/Vector3Stamped.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/NavSatFix.h>
#include <nav_msgs/Odometry.h>

#include <Eigen/Geometry>
#include <GeographicLib/LocalCartesian.hpp>

#include <array>
#include <deque>
#include <map>
#include <string>
#include <vector>

#include "catamaran_sim/model/sensor_noise.h"

namespace catamaran_sim {
namespace ros_glue {

/// \brief The truth at one odometry stamp, REP 103 frames.
struct SensorTruth {
  ros::Time stamp;
  Eigen::Vector3d p = Eigen::Vector3d::Zero();           ///< CO position, world ENU [m]
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();  ///< base_link (FLU) -> world (ENU)
  Eigen::Vector3d v = Eigen::Vector3d::Zero();           ///< CO velocity, base_link [m/s]
  Eigen::Vector3d w = Eigen::Vector3d::Zero();           ///< angular velocity, base_link [rad/s]
  Eigen::Vector3d a = Eigen::Vector3d::Zero();           ///< CO acceleration rel. world, base_link [m/s^2]
  Eigen::Vector3d alpha = Eigen::Vector3d::Zero();       ///< angular acceleration, base_link [rad/s^2]
  Eigen::Vector3d wind = Eigen::Vector3d::Zero();        ///< true wind (air velocity), world ENU [m/s]
  bool have_accel = false;
};

/// \brief When one sensor samples, and its counters.
struct SensorClock {
  std::string name;        ///< imu, gps, wind_sensor
  double rate = 1.0;       ///< [Hz] sim
  int64_t period_ns = 0;   ///< 1 / rate [ns]
  bool started = false;
  uint64_t last_n = 0;     ///< index of the last sample taken
  unsigned long published = 0, skipped = 0;
  /// \brief The sample index of stamp t if a new sample is due there (else false).
  bool due(const ros::Time& t, int64_t half_odom_ns, uint64_t* n);
};

/// \brief A warning throttled in wall time.
struct SensorWarnThrottle {
  ros::WallTime last;
  bool due();
};

class SensorNode {
 public:
  SensorNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);
  /// \brief Reads and checks every parameter; false (after logging every problem with
  /// ROS_FATAL) if anything is wrong.
  bool init();
  /// \brief Spins until shutdown; returns the process exit code.
  int run();

 private:
  // set-up and inputs (sensor_node.cpp)
  bool readParams();
  void setupRos();
  void onOdom(const nav_msgs::Odometry::ConstPtr& msg);
  void onAccel(const geometry_msgs::AccelStamped::ConstPtr& msg);
  void onWind(const geometry_msgs::Vector3Stamped::ConstPtr& msg);
  void rejectInput(unsigned long& count, const std::string& what, const std::string& why);
  /// \brief lockstep: processes the buffered odometry whose accel (and wind) have arrived.
  void processPending();
  void processOdom(const nav_msgs::Odometry& msg);
  // output (sensor_publish.cpp)
  void publishImu(const SensorTruth& s, uint64_t n);
  void publishGps(const SensorTruth& s, uint64_t n);
  void publishWind(const SensorTruth& s, uint64_t n);
  /// \brief lockstep: publishes `m`, and keeps it in `kept` to be sent again on a re-send.
  template <class M>
  void publishKept(const ros::Publisher& pub, const M& m, boost::shared_ptr<const M>* kept);
  /// \brief lockstep: the samples of the last stamp again (its odometry was re-sent).
  void resendSamples();
  void publishDiagnostics();

  ros::NodeHandle nh_, pnh_;
  std::string name_;

  // parameters
  uint64_t seed_ = 1;
  bool lockstep_ = false, lockstep_wind_ = false;
  double odom_rate_ = 100.0;  ///< [Hz] the dynamics node's publish_rate
  int64_t half_odom_ns_ = 5000000;
  double gravity_ = 9.81;     ///< [m/s^2]
  std::string world_frame_, base_frame_, imu_frame_, gps_frame_, wind_frame_;
  Eigen::Vector3d r_imu_, r_gps_, r_wind_;  ///< sensor positions in base_link (FLU) [m]
  SensorClock imu_clock_, gps_clock_, wind_clock_;
  // noise channels: imu gyro xyz, accel xyz, orientation xyz; gps position ENU, velocity ENU;
  // wind speed, direction
  std::array<model::NoiseChannel, 3> gyro_noise_, accel_noise_, orientation_noise_;
  std::array<model::NoiseChannel, 3> gps_position_noise_, gps_velocity_noise_;
  model::NoiseChannel wind_speed_noise_, wind_direction_noise_;
  double datum_lat_ = 0.0, datum_lon_ = 0.0, datum_alt_ = 0.0;  ///< [deg, deg, m]
  GeographicLib::LocalCartesian geo_;

  // held inputs
  SensorTruth held_;  ///< latest accel and wind (stamp and pose unused)
  std::deque<nav_msgs::Odometry::ConstPtr> pending_;
  std::map<ros::Time, geometry_msgs::Accel> accel_at_;
  std::map<ros::Time, Eigen::Vector3d> wind_at_;
  unsigned long missed_ = 0;  ///< odometry processed without its own accel or wind

  // state and statistics
  bool have_odom_ = false;
  ros::Time odom_time_;
  /// lockstep: the samples published at odom_time_. A start-up re-sends its first odometry
  /// until every input of the dynamics node has answered; each re-send sends these again, so
  /// that a subscriber that connected after them (the autopilot, which must answer that stamp)
  /// gets them too.
  struct KeptSamples {
    boost::shared_ptr<const sensor_msgs::Imu> imu;
    boost::shared_ptr<const sensor_msgs::NavSatFix> fix;
    boost::shared_ptr<const geometry_msgs::TwistStamped> vel;
    boost::shared_ptr<const geometry_msgs::Vector3Stamped> wind;
  } kept_;
  unsigned long samples_resent_ = 0;  ///< odometry re-sends answered with the kept samples
  unsigned long odom_rejected_ = 0, accel_rejected_ = 0, wind_rejected_ = 0, imu_without_accel_ = 0;
  std::string last_problem_;
  SensorWarnThrottle warn_input_, warn_missed_;

  ros::Publisher imu_pub_, fix_pub_, vel_pub_, wind_pub_, diag_pub_;
  std::vector<ros::Subscriber> subs_;
  ros::WallTimer diag_timer_;
};

}  // namespace ros_glue
}  // namespace catamaran_sim
