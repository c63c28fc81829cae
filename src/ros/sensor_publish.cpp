// sensor_node output: imu, gps/fix, gps/vel, wind_sensor, diagnostics.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/TwistStamped.h>
#include <geometry_msgs/Vector3Stamped.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/NavSatFix.h>

#include <cmath>

#include "catamaran_sim/ros/msg_conversions.h"
#include "sensor_node.h"

namespace catamaran_sim {
namespace ros_glue {

namespace {
/// A 3x3 row-major covariance with sigma^2 on the diagonal [unit^2].
void diagonal(boost::array<double, 9>& c, double sx, double sy, double sz) {
  c.fill(0.0);
  c[0] = sx * sx;
  c[4] = sy * sy;
  c[8] = sz * sz;
}

Eigen::Vector3d draw(std::array<model::NoiseChannel, 3>& ch, uint64_t n) {
  return Eigen::Vector3d(ch[0].sample(n), ch[1].sample(n), ch[2].sample(n));
}
}  // namespace

template <class M>
void SensorNode::publishKept(const ros::Publisher& pub, const M& m, boost::shared_ptr<const M>* kept) {
  if (!lockstep_) return publishShared(pub, m);
  *kept = boost::make_shared<const M>(m);
  if (pub.getNumSubscribers() > 0) pub.publish(*kept);
}

void SensorNode::resendSamples() {
  const auto again = [](const ros::Publisher& pub, const auto& kept) {
    if (kept && pub.getNumSubscribers() > 0) pub.publish(kept);
  };
  again(imu_pub_, kept_.imu);
  again(fix_pub_, kept_.fix);
  again(vel_pub_, kept_.vel);
  again(wind_pub_, kept_.wind);
  ++samples_resent_;
}

void SensorNode::publishImu(const SensorTruth& s, uint64_t n) {
  if (!s.have_accel) {  // no acceleration yet: a specific force would be a guess
    ++imu_without_accel_;
    last_problem_ = "imu: no accel received yet; sample not published";
    return;
  }
  const Eigen::Matrix3d R = s.q.toRotationMatrix();  // base_link -> world
  // Specific force at the sensor: the CO's acceleration carried to r (rigid body), minus gravity
  // in body axes. g points down in ENU, so at rest f = (0, 0, +g).
  const Eigen::Vector3d& r = r_imu_;
  const Eigen::Vector3d a = s.a + s.alpha.cross(r) + s.w.cross(s.w.cross(r));
  const Eigen::Vector3d f = a - R.transpose() * Eigen::Vector3d(0.0, 0.0, -gravity_);
  const Eigen::Vector3d dtheta = draw(orientation_noise_, n);  // small rotation, body axes [rad]
  const double angle = dtheta.norm();
  const Eigen::Quaterniond q_noisy =
      angle > 0.0 ? (s.q * Eigen::Quaterniond(Eigen::AngleAxisd(angle, dtheta / angle))).normalized() : s.q;

  sensor_msgs::Imu m;
  m.header.stamp = s.stamp;
  m.header.frame_id = imu_frame_;
  m.orientation.w = q_noisy.w();
  m.orientation.x = q_noisy.x();
  m.orientation.y = q_noisy.y();
  m.orientation.z = q_noisy.z();
  m.angular_velocity = toMsg(s.w + draw(gyro_noise_, n));
  m.linear_acceleration = toMsg(f + draw(accel_noise_, n));
  const double so = orientation_noise_[0].params().white_std, sg = gyro_noise_[0].params().white_std,
               sa = accel_noise_[0].params().white_std;
  diagonal(m.orientation_covariance, so, so, so);
  diagonal(m.angular_velocity_covariance, sg, sg, sg);
  diagonal(m.linear_acceleration_covariance, sa, sa, sa);
  publishKept(imu_pub_, m, &kept_.imu);
  ++imu_clock_.published;
}

void SensorNode::publishGps(const SensorTruth& s, uint64_t n) {
  const Eigen::Matrix3d R = s.q.toRotationMatrix();
  const Eigen::Vector3d p = s.p + R * r_gps_ + draw(gps_position_noise_, n);  // antenna, world ENU [m]
  const Eigen::Vector3d v = R * (s.v + s.w.cross(r_gps_)) + draw(gps_velocity_noise_, n);
  sensor_msgs::NavSatFix fix;
  fix.header.stamp = s.stamp;
  fix.header.frame_id = gps_frame_;
  fix.status.status = sensor_msgs::NavSatStatus::STATUS_FIX;
  fix.status.service = sensor_msgs::NavSatStatus::SERVICE_GPS;
  geo_.Reverse(p.x(), p.y(), p.z(), fix.latitude, fix.longitude, fix.altitude);
  const double sh = gps_position_noise_[0].params().white_std, sv = gps_position_noise_[2].params().white_std;
  diagonal(fix.position_covariance, sh, sh, sv);  // ENU, as NavSatFix defines it
  fix.position_covariance_type = sensor_msgs::NavSatFix::COVARIANCE_TYPE_DIAGONAL_KNOWN;
  publishKept(fix_pub_, fix, &kept_.fix);

  geometry_msgs::TwistStamped vel;
  vel.header.stamp = s.stamp;
  vel.header.frame_id = world_frame_;  // ENU components, as a receiver's velocity over ground
  vel.twist.linear = toMsg(v);
  publishKept(vel_pub_, vel, &kept_.vel);
  ++gps_clock_.published;
}

void SensorNode::publishWind(const SensorTruth& s, uint64_t n) {
  const Eigen::Matrix3d R = s.q.toRotationMatrix();
  // Air velocity relative to the moving sensor, sensor (= body) axes.
  const Eigen::Vector3d app = R.transpose() * s.wind - (s.v + s.w.cross(r_wind_));
  // Noise on the horizontal speed and on the direction (a rotation about the sensor's z).
  const double speed = std::hypot(app.x(), app.y());
  const double angle = std::atan2(app.y(), app.x()) + wind_direction_noise_.sample(n);
  const double noisy = std::max(0.0, speed + wind_speed_noise_.sample(n));
  geometry_msgs::Vector3Stamped m;
  m.header.stamp = s.stamp;
  m.header.frame_id = wind_frame_;
  m.vector = toMsg(Eigen::Vector3d(noisy * std::cos(angle), noisy * std::sin(angle), app.z()));
  publishKept(wind_pub_, m, &kept_.wind);
  ++wind_clock_.published;
}

void SensorNode::publishDiagnostics() {
  diagnostic_msgs::DiagnosticArray arr;
  arr.header.stamp = odom_time_;
  diagnostic_msgs::DiagnosticStatus s;
  s.name = name_ + ": sensors";
  s.hardware_id = "catamaran_sim";
  const unsigned long rejected = odom_rejected_ + accel_rejected_ + wind_rejected_;
  const unsigned long skipped = imu_clock_.skipped + gps_clock_.skipped + wind_clock_.skipped;
  if (rejected || missed_ || skipped || imu_without_accel_) {
    s.level = diagnostic_msgs::DiagnosticStatus::WARN;
    s.message = rejected ? "inputs rejected" : "samples late or skipped";
  } else {
    s.level = diagnostic_msgs::DiagnosticStatus::OK;
    s.message = have_odom_ ? "running" : "waiting for odometry";
  }
  addValue(s, "sim_time [s]", std::to_string(odom_time_.toSec()));
  for (const SensorClock* c : {&imu_clock_, &gps_clock_, &wind_clock_}) {
    addValue(s, c->name + " published", std::to_string(c->published));
    addValue(s, c->name + " samples skipped (odometry gaps)", std::to_string(c->skipped));
  }
  addValue(s, "imu samples without accel", std::to_string(imu_without_accel_));
  if (lockstep_) addValue(s, "samples sent again (start-up re-sends)", std::to_string(samples_resent_));
  addValue(s, "odom rejected", std::to_string(odom_rejected_));
  addValue(s, "accel rejected", std::to_string(accel_rejected_));
  addValue(s, "wind rejected", std::to_string(wind_rejected_));
  if (lockstep_) {
    addValue(s, "odometry waiting for accel/wind", std::to_string(pending_.size()));
    addValue(s, "odometry without its accel/wind", std::to_string(missed_));
  }
  addValue(s, "last problem", last_problem_.empty() ? "none" : last_problem_);
  arr.status.push_back(s);
  publishShared(diag_pub_, arr);
}

}  // namespace ros_glue
}  // namespace catamaran_sim
