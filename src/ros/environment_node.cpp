#include "environment_node.h"

#include <catamaran_sim/SeaState.h>
#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/Vector3Stamped.h>
#include <geometry_msgs/WrenchStamped.h>
#include <visualization_msgs/MarkerArray.h>

#include <climits>
#include <cmath>
#include <map>

#include "catamaran_sim/model/kinematics.h"
#include "catamaran_sim/model/vessel_config.h"
#include "catamaran_sim/ros/frame_conversions.h"
#include "catamaran_sim/ros/msg_conversions.h"

namespace catamaran_sim {
namespace ros_glue {

using model::formatNumber;

namespace {
constexpr double kWarnPeriod = 2.0;  // [s] wall, between warnings about rejected odometry

/// The private parameter groups and their keys: those of a scenario's `environment:` block.
const std::map<std::string, std::vector<std::string>> kKeys = {
    {"wind", {"speed", "direction_from_deg", "reference_height", "roughness_length", "gusts",
              "gust_components", "direction_std_deg", "direction_time_constant", "seed"}},
    {"current", {"speed", "direction_to_deg", "speed_std", "direction_std_deg", "time_constant", "seed"}},
    {"waves", {"significant_height", "peak_period", "direction_from_deg", "spectrum", "gamma",
               "spreading_exponent", "components", "min_frequency_ratio", "max_frequency_ratio",
               "seed"}}};

/// The dynamic_reconfigure name of a core key ("wind.speed" -> "wind_speed"), or the key.
std::string reconfigureName(const std::string& key) {
  static const std::map<std::string, std::string> names = {
      {"wind.speed", "wind_speed"}, {"wind.direction_from_deg", "wind_direction_from_deg"},
      {"wind.gusts", "gusts"}, {"current.speed", "current_speed"},
      {"current.direction_to_deg", "current_direction_to_deg"},
      {"waves.significant_height", "wave_height"}, {"waves.peak_period", "wave_period"},
      {"waves.direction_from_deg", "wave_direction_from_deg"}};
  const auto it = names.find(key);
  return it == names.end() ? key : it->second;
}
}  // namespace

model::EnvironmentParams withConfig(model::EnvironmentParams p, const catamaran_sim::EnvironmentConfig& c) {
  p.wind.speed = c.wind_speed;
  p.wind.direction_from_deg = c.wind_direction_from_deg;
  p.wind.gusts = c.gusts;
  p.current.speed = c.current_speed;
  p.current.direction_to_deg = c.current_direction_to_deg;
  p.waves.significant_height = c.wave_height;
  p.waves.peak_period = c.wave_period;
  p.waves.direction_from_deg = c.wave_direction_from_deg;
  return p;
}

catamaran_sim::EnvironmentConfig toConfig(const model::EnvironmentParams& p) {
  catamaran_sim::EnvironmentConfig c = catamaran_sim::EnvironmentConfig::__getDefault__();
  c.wind_speed = p.wind.speed;
  c.wind_direction_from_deg = p.wind.direction_from_deg;
  c.gusts = p.wind.gusts;
  c.current_speed = p.current.speed;
  c.current_direction_to_deg = p.current.direction_to_deg;
  c.wave_height = p.waves.significant_height;
  c.wave_period = p.waves.peak_period;
  c.wave_direction_from_deg = p.waves.direction_from_deg;
  return c;
}

EnvironmentNode::EnvironmentNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh)
    : nh_(nh), pnh_(pnh), name_(pnh.getNamespace()) {}

void EnvironmentNode::readEnvironmentParams(ParamReader& r) {
  model::EnvironmentParams& e = params_;
  // Unknown keys are usually typos: refuse them, as the scenario reader does.
  for (const auto& group : kKeys) {
    XmlRpc::XmlRpcValue raw;
    if (!pnh_.getParam(group.first, raw)) continue;
    if (raw.getType() != XmlRpc::XmlRpcValue::TypeStruct) {
      r.problems().add(pnh_.resolveName(group.first), "(not a mapping)", "must be a mapping of " + group.first + " keys");
      continue;
    }
    for (const auto& kv : raw) {
      bool known = false;
      for (const auto& k : group.second) known = known || k == kv.first;
      if (!known) r.problems().add(pnh_.resolveName(group.first + "/" + kv.first), "(set)", "unknown key");
    }
  }
  const auto seed = [&r](const std::string& name) { return static_cast<uint64_t>(r.integer(name, 1, 0, INT_MAX)); };
  model::WindParams& w = e.wind;
  w.speed = r.value("wind/speed", w.speed, "m/s");
  w.direction_from_deg = r.value("wind/direction_from_deg", w.direction_from_deg, "deg");
  w.reference_height = r.value("wind/reference_height", w.reference_height, "m");
  w.roughness_length = r.value("wind/roughness_length", w.roughness_length, "m");
  w.gusts = r.boolean("wind/gusts", w.gusts);
  w.gust_components = r.integer("wind/gust_components", w.gust_components, INT_MIN, INT_MAX);
  w.direction_std_deg = r.value("wind/direction_std_deg", w.direction_std_deg, "deg");
  w.direction_time_constant = r.value("wind/direction_time_constant", w.direction_time_constant, "s");
  w.seed = seed("wind/seed");
  model::CurrentParams& c = e.current;
  c.speed = r.value("current/speed", c.speed, "m/s");
  c.direction_to_deg = r.value("current/direction_to_deg", c.direction_to_deg, "deg");
  c.speed_std = r.value("current/speed_std", c.speed_std, "m/s");
  c.direction_std_deg = r.value("current/direction_std_deg", c.direction_std_deg, "deg");
  c.time_constant = r.value("current/time_constant", c.time_constant, "s");
  c.seed = seed("current/seed");
  model::WaveParams& v = e.waves;
  v.significant_height = r.value("waves/significant_height", v.significant_height, "m");
  v.peak_period = r.value("waves/peak_period", v.peak_period, "s");
  v.direction_from_deg = r.value("waves/direction_from_deg", v.direction_from_deg, "deg");
  v.spectrum = r.text("waves/spectrum", "jonswap", {"jonswap", "pierson_moskowitz"}) == "pierson_moskowitz"
                   ? model::WaveSpectrum::kPiersonMoskowitz
                   : model::WaveSpectrum::kJonswap;
  v.gamma = r.value("waves/gamma", v.gamma, "-");
  v.spreading_exponent = r.value("waves/spreading_exponent", v.spreading_exponent, "-");
  v.components = r.integer("waves/components", v.components, INT_MIN, INT_MAX);
  v.min_frequency_ratio = r.value("waves/min_frequency_ratio", v.min_frequency_ratio, "x omega_p");
  v.max_frequency_ratio = r.value("waves/max_frequency_ratio", v.max_frequency_ratio, "x omega_p");
  v.seed = seed("waves/seed");
  // The ranges are the core's (one place): its keys "wind.speed" name ~wind/speed.
  const model::Problems problems = e.validate();
  model::Problems mapped;
  for (const auto& p : problems.list()) {
    std::string k = p.key;
    for (char& ch : k)
      if (ch == '.') ch = '/';
    mapped.add(pnh_.getNamespace() + "/" + k, p.value, p.allowed);
  }
  r.problems().appendUnlessKnown(mapped);
}

bool EnvironmentNode::readParams() {
  ParamReader r(pnh_);
  vessel_file_ = configPath(r.text("vessel", "catamaran.yaml"));
  lockstep_ = r.boolean("lockstep", false);
  send_ahead_ = r.boolean("lockstep_send_ahead", false) && lockstep_;
  marker_rate_ = r.number("marker_rate", 2.0, 0.0, 1000.0, "Hz");
  const std::string prefix = r.framePrefix("frame_prefix");
  world_frame_ = r.frame("world_frame", "world");
  base_frame_ = r.frame("base_frame", "base_link", prefix);
  readEnvironmentParams(r);

  // The vessel: the same file and checks as the dynamics node and `simulate`.
  model::VesselParams vp;
  model::Problems vessel_problems;
  if (model::loadVesselParams(vessel_file_, &vp, &vessel_problems))
    model_ = model::VesselModel::create(vp, &vessel_problems);
  for (const auto& p : vessel_problems.list()) r.problems().add(vessel_file_ + ": " + p.key, p.value, p.allowed);
  return r.report(name_);
}

bool EnvironmentNode::init() {
  if (!readParams()) return false;
  env_ = std::make_unique<model::Environment>(params_, *model_);
  setupRos();
  const model::EnvironmentParams& e = params_;
  ROS_INFO("%s: wind %s m/s from %s deg%s at %s m, current %s m/s to %s deg, waves Hs %s m Tp %s s from %s deg "
           "(%zu components), %s",
           name_.c_str(), formatNumber(e.wind.speed).c_str(), formatNumber(e.wind.direction_from_deg).c_str(),
           e.wind.gusts ? " with gusts" : "", formatNumber(env_->windHeight()).c_str(),
           formatNumber(e.current.speed).c_str(), formatNumber(e.current.direction_to_deg).c_str(),
           formatNumber(e.waves.significant_height).c_str(), formatNumber(e.waves.peak_period).c_str(),
           formatNumber(e.waves.direction_from_deg).c_str(), env_->waves().components().size(),
           env_->windage() ? "wind on the hull" : "no windage in the vessel file: no wind on the hull");
  return true;
}

void EnvironmentNode::setupRos() {
  // Latency matters in lockstep: the dynamics node waits for disturbance_wrench and current.
  wrench_pub_ = nh_.advertise<geometry_msgs::WrenchStamped>("disturbance_wrench", 100);
  current_pub_ = nh_.advertise<geometry_msgs::Vector3Stamped>("current", 100);
  wind_pub_ = nh_.advertise<geometry_msgs::Vector3Stamped>("wind", 100);
  wind_hull_pub_ = nh_.advertise<geometry_msgs::WrenchStamped>("disturbance_wrench/wind_on_hull", 100);
  waves_wrench_pub_ = nh_.advertise<geometry_msgs::WrenchStamped>("disturbance_wrench/waves", 100);
  sea_pub_ = nh_.advertise<catamaran_sim::SeaState>("waves", 100);
  markers_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("markers", 2);
  diag_pub_ = nh_.advertise<diagnostic_msgs::DiagnosticArray>("/diagnostics", 10);
  // lockstep: every odometry message is answered, in order; otherwise only the newest counts.
  const uint32_t odom_queue = lockstep_ ? 10000 : 1;
  odom_sub_ = nh_.subscribe<nav_msgs::Odometry>(
      "odom", odom_queue, [this](const auto& m) { onOdom(m); }, ros::VoidConstPtr(),
      ros::TransportHints().tcpNoDelay());
  diag_timer_ = nh_.createWallTimer(ros::WallDuration(1.0), [this](const ros::WallTimerEvent&) {
    publishDiagnostics();
  });
  // The server starts from the node's parameters, not from its own (flat) ones.
  good_config_ = toConfig(params_);
  reconfigure_ = std::make_unique<dynamic_reconfigure::Server<catamaran_sim::EnvironmentConfig>>(
      reconfigure_mutex_, pnh_);
  reconfigure_->updateConfig(good_config_);
  reconfigure_->setCallback([this](catamaran_sim::EnvironmentConfig& c, uint32_t level) { onReconfigure(c, level); });
}

int EnvironmentNode::run() {
  ros::spin();
  publishDiagnostics();
  return 0;
}

void EnvironmentNode::onReconfigure(catamaran_sim::EnvironmentConfig& config, uint32_t) {
  const model::EnvironmentParams p = withConfig(params_, config);
  const model::Problems problems = p.validate();
  if (!problems.empty()) {
    ++reconfigure_refused_;
    for (const auto& q : problems.list()) {
      ROS_ERROR("%s: dynamic_reconfigure: refused %s = %s: %s; keeping the last good values", name_.c_str(),
                reconfigureName(q.key).c_str(), q.value.c_str(), q.allowed.c_str());
      last_problem_ = "reconfigure refused: " + reconfigureName(q.key) + " = " + q.value + ": " + q.allowed;
    }
    config = good_config_;  // the server publishes and returns these
    return;
  }
  good_config_ = config;
  const catamaran_sim::EnvironmentConfig old = toConfig(params_);
  if (old.wind_speed == config.wind_speed && old.wind_direction_from_deg == config.wind_direction_from_deg &&
      old.gusts == config.gusts && old.current_speed == config.current_speed &&
      old.current_direction_to_deg == config.current_direction_to_deg && old.wave_height == config.wave_height &&
      old.wave_period == config.wave_period && old.wave_direction_from_deg == config.wave_direction_from_deg)
    return;  // the first call, or nothing changed
  params_ = p;
  env_ = std::make_unique<model::Environment>(params_, *model_);  // same seeds
  ROS_INFO("%s: dynamic_reconfigure: wind %s m/s from %s deg%s, current %s m/s to %s deg, waves Hs %s m Tp %s s "
           "from %s deg, from the next odometry message",
           name_.c_str(), formatNumber(p.wind.speed).c_str(), formatNumber(p.wind.direction_from_deg).c_str(),
           p.wind.gusts ? " with gusts" : "", formatNumber(p.current.speed).c_str(),
           formatNumber(p.current.direction_to_deg).c_str(), formatNumber(p.waves.significant_height).c_str(),
           formatNumber(p.waves.peak_period).c_str(), formatNumber(p.waves.direction_from_deg).c_str());
}

void EnvironmentNode::rejectOdom(const std::string& why) {
  ++odom_rejected_;
  last_problem_ = "odom: " + why;
  const ros::WallTime now = ros::WallTime::now();
  if (last_warn_.isZero() || (now - last_warn_).toSec() >= kWarnPeriod) {  // throttled in wall time
    ROS_WARN("%s: rejected odom (%lu so far): %s", name_.c_str(), odom_rejected_, why.c_str());
    last_warn_ = now;
  }
}

void EnvironmentNode::onOdom(const nav_msgs::Odometry::ConstPtr& msg) {
  const std::string problem = odometryProblem(*msg, world_frame_, base_frame_);
  if (!problem.empty()) return rejectOdom(problem);
  const auto& p = msg->pose.pose.position;
  const auto& o = msg->pose.pose.orientation;
  const auto& tw = msg->twist.twist;
  const Eigen::Quaterniond q(o.w, o.x, o.y, o.z);

  // Fossen frames: position NED, heading from the FRD attitude in NED, nu in FRD.
  BoatState b;
  const Eigen::Vector3d p_ned = frames::enuToNed({p.x, p.y, p.z});
  b.north = p_ned.x();
  b.east = p_ned.y();
  b.psi = model::eulerFromRotation(frames::enuFluToNedFrd(q.normalized()).toRotationMatrix())(2);
  b.nu << frames::fluToFrd(fromMsg(tw.linear)), frames::fluToFrd(fromMsg(tw.angular));
  const ros::Time t = msg->header.stamp;
  last_ = env_->sample(t.toSec(), b.north, b.east, b.psi, b.nu);
  // The wind and current of t went out with the last answer if it sent them ahead for t; an
  // odometry answered before (a re-send at start-up: a peer may have missed them) gets them again.
  const bool sent = !ahead_stamp_.isZero() && t == ahead_stamp_;  // set only with send_ahead_
  publish(t, b, last_, !sent);
  if (send_ahead_ && have_odom_ && t > odom_time_) odom_spacing_ = t - odom_time_;
  ++answered_;
  have_odom_ = true;
  odom_time_ = t;
  if (send_ahead_ && !odom_spacing_.isZero()) {
    ahead_stamp_ = t + odom_spacing_;
    publishFluids(ahead_stamp_, env_->fluids(ahead_stamp_.toSec()));
    ++sent_ahead_;
  }
  if (marker_rate_ > 0.0 && (!have_markers_ || t < marker_time_ || (t - marker_time_).toSec() >= 1.0 / marker_rate_ - 1e-9)) {
    publishMarkers(t, b, last_);
    marker_time_ = t;
    have_markers_ = true;
  }
}

}  // namespace ros_glue
}  // namespace catamaran_sim
