#include "sensor_node.h"

#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/TwistStamped.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/NavSatFix.h>

#include <climits>
#include <cmath>

#include "catamaran_sim/ros/msg_conversions.h"
#include "catamaran_sim/ros/param_reader.h"

namespace catamaran_sim {
namespace ros_glue {

using model::formatNumber;

namespace {
constexpr double kWarnPeriod = 2.0;     // [s] wall, between warnings of one kind
constexpr size_t kMaxBuffered = 10000;  // lockstep: messages held per input
// Sensor ids of the noise streams (model::noiseStream); never change them: they fix the noise.
constexpr uint32_t kImu = 1, kGps = 2, kWind = 3;
}  // namespace

bool SensorWarnThrottle::due() {
  const ros::WallTime now = ros::WallTime::now();
  if (!last.isZero() && (now - last).toSec() < kWarnPeriod) return false;
  last = now;
  return true;
}

bool SensorClock::due(const ros::Time& t, int64_t half_odom_ns, uint64_t* n) {
  const int64_t ns = static_cast<int64_t>(t.toNSec()) + half_odom_ns;
  const uint64_t k = static_cast<uint64_t>(std::max<int64_t>(ns, 0) / period_ns);
  if (started && k == last_n) return false;
  if (started && k > last_n + 1) skipped += k - last_n - 1;  // an odometry gap
  started = true;
  last_n = k;
  *n = k;
  return true;
}

SensorNode::SensorNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh)
    : nh_(nh), pnh_(pnh), name_(pnh.getNamespace()) {}

bool SensorNode::readParams() {
  ParamReader r(pnh_);
  seed_ = static_cast<uint64_t>(r.integer("seed", 1, 0, INT_MAX));
  lockstep_ = r.boolean("lockstep", false);
  lockstep_wind_ = r.boolean("lockstep_wind", false);
  odom_rate_ = r.number("odom_rate", 100.0, 0.0, 1e6, "Hz", true);
  gravity_ = r.number("gravity", 9.81, 9.7, 9.9, "m/s^2");
  const std::string prefix = r.framePrefix("frame_prefix");
  world_frame_ = r.frame("world_frame", "world");
  base_frame_ = r.frame("base_frame", "base_link", prefix);
  imu_frame_ = r.frame("imu/frame", "imu_link", prefix);
  gps_frame_ = r.frame("gps/frame", "gps_link", prefix);
  wind_frame_ = r.frame("wind_sensor/frame", "wind_sensor_link", prefix);
  const auto position = [&r](const std::string& key, const std::vector<double>& fallback) {
    const std::vector<double> p = r.numbers(key, fallback, "m, base_link FLU", 100.0);
    return Eigen::Vector3d(p[0], p[1], p[2]);
  };
  // The defaults are the URDF's (config/urdf/catamaran.urdf.in): imu_link at the CO, gps_link
  // on the deck aft of the mast, wind_sensor_link on a stalk above the masthead.
  r_imu_ = position("imu/position", {0.0, 0.0, 0.0});
  r_gps_ = position("gps/position", {-0.3, 0.0, 0.35});
  r_wind_ = position("wind_sensor/position", {-0.1, 0.0, 2.94});

  // Rates: each must divide the odometry rate, so that the samples fall on odometry stamps.
  const int64_t odom_ns = std::llround(1e9 / odom_rate_);
  half_odom_ns_ = odom_ns / 2;
  const auto clock = [&](SensorClock& c, const std::string& sensor, double fallback) {
    c.name = sensor;
    const std::string key = sensor + "/rate";
    c.rate = r.number(key, fallback, 0.0, odom_rate_, "Hz", true);
    const double ratio = odom_rate_ / c.rate;
    if (c.rate > 0.0 && c.rate <= odom_rate_ && std::abs(ratio - std::round(ratio)) > 1e-9 * ratio)
      r.problems().add(pnh_.resolveName(key), formatNumber(c.rate),
                       "~odom_rate / rate must be a whole number (~odom_rate = " + formatNumber(odom_rate_) +
                           " Hz): samples are taken on odometry stamps");
    c.period_ns = std::max<int64_t>(1, std::llround(std::round(ratio) * odom_ns));
  };
  clock(imu_clock_, "imu", 50.0);
  clock(gps_clock_, "gps", 5.0);
  clock(wind_clock_, "wind_sensor", 10.0);

  // Noise: white std and bias random walk per channel.
  const auto noise = [&](const std::string& key, double std_fallback, double walk_fallback, double hi,
                         const std::string& unit) {
    model::NoiseParams p;
    p.white_std = r.number(key + "_noise", std_fallback, 0.0, hi, unit);
    p.bias_walk = r.number(key + "_bias_walk", walk_fallback, 0.0, hi, unit + "/sqrt(s)");
    return p;
  };
  const model::NoiseParams gyro = noise("imu/gyro", 0.002, 1e-5, 1.0, "rad/s");
  const model::NoiseParams accel = noise("imu/accel", 0.02, 1e-4, 10.0, "m/s^2");
  const model::NoiseParams orient = noise("imu/orientation", 0.005, 1e-4, 0.5, "rad");
  const model::NoiseParams horiz = noise("gps/horizontal", 0.5, 0.01, 100.0, "m");
  model::NoiseParams vert = horiz;
  vert.white_std = r.number("gps/vertical_noise", 1.0, 0.0, 100.0, "m");
  const model::NoiseParams vel = noise("gps/velocity", 0.05, 0.001, 10.0, "m/s");
  const model::NoiseParams speed = noise("wind_sensor/speed", 0.1, 0.001, 10.0, "m/s");
  const model::NoiseParams dir = noise("wind_sensor/direction", 0.02, 0.0005, 1.0, "rad");
  datum_lat_ = r.number("gps/datum_latitude_deg", 63.4389, -89.0, 89.0, "deg");
  datum_lon_ = r.number("gps/datum_longitude_deg", 10.3990, -180.0, 180.0, "deg");
  datum_alt_ = r.number("gps/datum_altitude", 0.0, -1000.0, 10000.0, "m");
  if (!r.report(name_)) return false;

  // Channels 0-2 x, y, z (ENU e, n, u for the GPS); 3-5 and 6-8 the IMU's other triads.
  for (uint32_t i = 0; i < 3; ++i) {
    gyro_noise_[i] = model::NoiseChannel(seed_, kImu, i, gyro, imu_clock_.rate);
    accel_noise_[i] = model::NoiseChannel(seed_, kImu, 3 + i, accel, imu_clock_.rate);
    orientation_noise_[i] = model::NoiseChannel(seed_, kImu, 6 + i, orient, imu_clock_.rate);
    gps_position_noise_[i] = model::NoiseChannel(seed_, kGps, i, i < 2 ? horiz : vert, gps_clock_.rate);
    gps_velocity_noise_[i] = model::NoiseChannel(seed_, kGps, 3 + i, vel, gps_clock_.rate);
  }
  wind_speed_noise_ = model::NoiseChannel(seed_, kWind, 0, speed, wind_clock_.rate);
  wind_direction_noise_ = model::NoiseChannel(seed_, kWind, 1, dir, wind_clock_.rate);
  geo_.Reset(datum_lat_, datum_lon_, datum_alt_);
  return true;
}

bool SensorNode::init() {
  if (!readParams()) return false;
  setupRos();
  ROS_INFO("%s: imu %g Hz, gps %g Hz, wind_sensor %g Hz (sim time), seed %lu, datum %.6f deg, %.6f deg, %g m",
           name_.c_str(), imu_clock_.rate, gps_clock_.rate, wind_clock_.rate, static_cast<unsigned long>(seed_),
           datum_lat_, datum_lon_, datum_alt_);
  return true;
}

void SensorNode::setupRos() {
  // Deep queues: a subscriber (a bag recorder, a Python client) of a run faster than real time
  // falls behind for a while without losing a sample.
  imu_pub_ = nh_.advertise<sensor_msgs::Imu>("imu", 1000);
  fix_pub_ = nh_.advertise<sensor_msgs::NavSatFix>("gps/fix", 1000);
  vel_pub_ = nh_.advertise<geometry_msgs::TwistStamped>("gps/vel", 1000);
  wind_pub_ = nh_.advertise<geometry_msgs::Vector3Stamped>("wind_sensor", 1000);
  diag_pub_ = nh_.advertise<diagnostic_msgs::DiagnosticArray>("/diagnostics", 10);
  const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
  // Every odometry message counts (a sensor samples on some of them): a deep queue.
  const uint32_t queue = lockstep_ ? 10000 : 100;
  subs_.push_back(nh_.subscribe<nav_msgs::Odometry>(
      "odom", queue, [this](const auto& m) { onOdom(m); }, ros::VoidConstPtr(), hints));
  subs_.push_back(nh_.subscribe<geometry_msgs::AccelStamped>(
      "accel", queue, [this](const auto& m) { onAccel(m); }, ros::VoidConstPtr(), hints));
  subs_.push_back(nh_.subscribe<geometry_msgs::Vector3Stamped>(
      "wind", queue, [this](const auto& m) { onWind(m); }, ros::VoidConstPtr(), hints));
  diag_timer_ = nh_.createWallTimer(ros::WallDuration(1.0), [this](const ros::WallTimerEvent&) {
    publishDiagnostics();
  });
}

int SensorNode::run() {
  ros::spin();
  publishDiagnostics();
  return 0;
}

void SensorNode::rejectInput(unsigned long& count, const std::string& what, const std::string& why) {
  ++count;
  last_problem_ = what + ": " + why;
  if (warn_input_.due())
    ROS_WARN("%s: rejected %s (%lu so far): %s", name_.c_str(), what.c_str(), count, why.c_str());
}

void SensorNode::onAccel(const geometry_msgs::AccelStamped::ConstPtr& msg) {
  const std::string problem = joinProblems(accelProblem(msg->accel), frameProblem(msg->header.frame_id, base_frame_));
  if (!problem.empty()) return rejectInput(accel_rejected_, "accel", problem + "; holding the last one");
  if (lockstep_) {
    accel_at_[msg->header.stamp] = msg->accel;
    if (accel_at_.size() > kMaxBuffered) accel_at_.erase(accel_at_.begin());
    return processPending();
  }
  held_.a = fromMsg(msg->accel.linear);
  held_.alpha = fromMsg(msg->accel.angular);
  held_.have_accel = true;
}

void SensorNode::onWind(const geometry_msgs::Vector3Stamped::ConstPtr& msg) {
  const std::string problem = vectorProblem(*msg, world_frame_, kMaxWindSpeed, "m/s");
  if (!problem.empty()) return rejectInput(wind_rejected_, "wind", problem + "; holding the last one");
  if (lockstep_ && lockstep_wind_) {
    wind_at_[msg->header.stamp] = fromMsg(msg->vector);
    if (wind_at_.size() > kMaxBuffered) wind_at_.erase(wind_at_.begin());
    return processPending();
  }
  held_.wind = fromMsg(msg->vector);
}

void SensorNode::processPending() {
  while (!pending_.empty()) {
    const ros::Time t = pending_.front()->header.stamp;
    const auto a = accel_at_.find(t);
    const auto w = wind_at_.find(t);
    const bool wind_ok = !lockstep_wind_ || w != wind_at_.end();
    if (a == accel_at_.end() || !wind_ok) {
      // Wait, unless a later stamp has been answered already and so this one was skipped.
      const bool accel_later = a != accel_at_.end() || (!accel_at_.empty() && accel_at_.rbegin()->first > t);
      const bool wind_later = wind_ok || (!wind_at_.empty() && wind_at_.rbegin()->first > t);
      if (!(accel_later && wind_later)) return;
      ++missed_;
      last_problem_ = "lockstep: no accel or wind stamped " + std::to_string(t.toSec()) + " s";
      if (warn_missed_.due())
        ROS_WARN("%s: %s; holding the last ones (%lu so far)", name_.c_str(), last_problem_.c_str(), missed_);
    }
    if (a != accel_at_.end()) {
      held_.a = fromMsg(a->second.linear);
      held_.alpha = fromMsg(a->second.angular);
      held_.have_accel = true;
    }
    if (lockstep_wind_ && w != wind_at_.end()) held_.wind = w->second;
    const nav_msgs::Odometry::ConstPtr msg = pending_.front();
    pending_.pop_front();
    processOdom(*msg);
    // Keep the entries of stamp t: a lockstep re-send at start-up repeats that odometry.
    accel_at_.erase(accel_at_.begin(), accel_at_.lower_bound(t));
    wind_at_.erase(wind_at_.begin(), wind_at_.lower_bound(t));
  }
}

void SensorNode::onOdom(const nav_msgs::Odometry::ConstPtr& msg) {
  const std::string problem = odometryProblem(*msg, world_frame_, base_frame_);
  if (!problem.empty()) return rejectInput(odom_rejected_, "odom", problem);
  if (!lockstep_) return processOdom(*msg);
  pending_.push_back(msg);
  if (pending_.size() > kMaxBuffered) {
    pending_.pop_front();
    rejectInput(odom_rejected_, "odom", "more than " + std::to_string(kMaxBuffered) +
                                            " messages waiting for accel and wind: dropped the oldest");
  }
  processPending();
}

void SensorNode::processOdom(const nav_msgs::Odometry& msg) {
  const ros::Time t = msg.header.stamp;
  if (have_odom_ && t == odom_time_) {  // a lockstep re-send of the same state
    if (lockstep_) resendSamples();
    return;
  }
  if (have_odom_ && t < odom_time_)
    ROS_WARN("%s: odometry went back in time from %.3f s to %.3f s", name_.c_str(), odom_time_.toSec(), t.toSec());
  have_odom_ = true;
  odom_time_ = t;
  kept_ = KeptSamples();
  SensorTruth s = held_;
  s.stamp = t;
  const auto& pp = msg.pose.pose;
  s.p = Eigen::Vector3d(pp.position.x, pp.position.y, pp.position.z);
  s.q = Eigen::Quaterniond(pp.orientation.w, pp.orientation.x, pp.orientation.y, pp.orientation.z).normalized();
  s.v = fromMsg(msg.twist.twist.linear);
  s.w = fromMsg(msg.twist.twist.angular);
  uint64_t n = 0;
  if (imu_clock_.due(t, half_odom_ns_, &n)) publishImu(s, n);
  if (gps_clock_.due(t, half_odom_ns_, &n)) publishGps(s, n);
  if (wind_clock_.due(t, half_odom_ns_, &n)) publishWind(s, n);
}

}  // namespace ros_glue
}  // namespace catamaran_sim
