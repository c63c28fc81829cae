#include "dynamics_node.h"

#include <catamaran_sim/ForceBreakdown.h>
#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/AccelStamped.h>
#include <nav_msgs/Odometry.h>

#include <boost/make_shared.hpp>

#include <cmath>

#include "catamaran_sim/model/kinematics.h"
#include "catamaran_sim/model/vessel_state.h"
#include "catamaran_sim/model/vessel_config.h"
#include "catamaran_sim/ros/frame_conversions.h"
#include "catamaran_sim/ros/msg_conversions.h"
#include "catamaran_sim/ros/param_reader.h"

namespace catamaran_sim {
namespace ros_glue {

namespace {
constexpr double kWarnPeriod = 2.0;  // [s] wall, between warnings about rejected inputs
constexpr size_t kMaxAhead = 64;     // values kept per input stamped after sim time (lockstep)
}

DynamicsNode::DynamicsNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh, ros::CallbackQueue* queue)
    : nh_(nh), pnh_(pnh), queue_(queue ? queue : &own_queue_), name_(pnh.getNamespace()) {
  nh_.setCallbackQueue(queue_);
  pnh_.setCallbackQueue(queue_);
}

bool DynamicsNode::readParams() {
  ParamReader r(pnh_);
  vessel_file_ = configPath(r.text("vessel", "catamaran.yaml"));
  step_ = r.number("step", 0.01, 0.0, 0.1, "s", true);
  rtf_ = r.number("real_time_factor", 1.0, 0.0, 1000.0, "-");
  lockstep_ = r.boolean("lockstep", false);
  lockstep_timeout_ = r.number("lockstep_timeout", 1.0, 0.0, 3600.0, "s", true);
  // PM QoS request on the CPUs' wake-up latency while the node runs (cpu_wake_latency.h);
  // -1 (default) leaves the machine alone.
  cpu_wake_latency_us_ = r.integer("cpu_wake_latency_us", -1, -1, 1000000);
  // SCHED_FIFO priority of the stepping thread (realtime_priority.h); 0 (default) = the normal
  // policy. Only for paced runs: as fast as possible, a real-time thread would hold a CPU.
  realtime_priority_ = r.integer("realtime_priority", 0, 0, kMaxRealtimePriority);
  paused_ = r.boolean("start_paused", false);
  const std::vector<std::string> names = {"actuator_wrench", "disturbance_wrench", "current"};
  const auto required = r.texts("lockstep_inputs", {}, names);
  publish_clock_ = r.boolean("publish_clock", true);
  // At most this many /clock messages per wall second (0 = at every step, or every exchange in
  // lockstep): above real time, /clock to every node at every step costs more than the physics.
  const double clock_max_rate = r.number("clock_max_rate", 200.0, 0.0, 1e6, "Hz (wall)");
  clock_min_interval_ = clock_max_rate > 0.0 ? 1.0 / clock_max_rate : 0.0;
  const double publish_rate = r.number("publish_rate", 100.0, 0.0, 1e6, "Hz", true);
  const double forces_rate = r.number("forces_rate", 20.0, 0.0, 1e6, "Hz", true);
  // Lockstep exchange: the state goes out and the answers come back every exchange_period;
  // the wrenches and the current are held in between (0 = at every publish step).
  const double exchange_period = r.number("exchange_period", 0.0, 0.0, 3600.0, "s");
  duration_ = r.number("duration", 0.0, 0.0, 1e9, "s");
  end_linger_ = r.number("end_linger", 0.0, 0.0, 60.0, "s (wall)");
  const std::string prefix = r.framePrefix("frame_prefix");
  world_frame_ = r.frame("world_frame", "world");
  world_ned_frame_ = r.frame("world_ned_frame", "world_ned");
  base_frame_ = r.frame("base_frame", "base_link", prefix);
  base_frd_frame_ = r.frame("base_frd_frame", "base_link_frd", prefix);
  model::parseIntegrator(r.text("integrator", "rk4", {"rk4", "semi_implicit_euler"}), &integrator_);
  model::parseAttitude(r.text("attitude", "quaternion", {"quaternion", "euler"}), &attitude_);
  // ~model: the hull model (planar_model.h); "vessel" (default) keeps the vessel file's.
  const std::string hull_model =
      r.text("model", "vessel", {"vessel", "6dof", "3dof", "3dof_simplified"});
  // The limits of the odometry the other nodes accept (msg_conversions.h).
  const auto p0 = r.numbers("initial_position", {0, 0, 0}, "m, world ENU", kMaxPosition);
  const auto rpy0 = r.numbers("initial_rpy", {0, 0, M_PI / 2}, "rad, base_link in world", kMaxAttitude);
  const auto tw0 = r.numbers("initial_twist", {0, 0, 0, 0, 0, 0}, "m/s, rad/s, base_link", std::min(kMaxSpeed, kMaxRate));

  // Rates and periods must divide into steps: publish every N steps exactly.
  const auto stepsOf = [&](const char* key, double value, double period, const char* rule) {
    const double n = period / step_;
    const long ni = std::lround(n);
    if (std::isfinite(n) && (ni < 1 || std::abs(n - ni) > 1e-9 * n))
      r.problems().add(pnh_.resolveName(key), model::formatNumber(value), rule);
    return static_cast<int>(std::max(1L, ni));
  };
  const auto everyOf = [&](const char* key, double rate) {
    return stepsOf(key, rate, 1.0 / rate, "1 / (rate x step) must be a whole number of steps >= 1");
  };
  publish_every_ = everyOf("publish_rate", publish_rate);
  if (exchange_period > 0.0) {
    if (!lockstep_)
      r.problems().add(pnh_.resolveName("exchange_period"), model::formatNumber(exchange_period),
                       "applies in lockstep only: set ~lockstep true, or exchange_period 0");
    // In lockstep the state is published when it is exchanged: odometry, tf, accel and /clock
    // every exchange_period, and the peers answer each odometry message.
    publish_every_ = stepsOf("exchange_period", exchange_period, exchange_period,
                             "exchange_period / step must be a whole number of steps >= 1");
  }
  forces_every_ = everyOf("forces_rate", forces_rate);
  if (realtime_priority_ > 0 && !(rtf_ > 0.0))
    r.problems().add(pnh_.resolveName("realtime_priority"), std::to_string(realtime_priority_),
                     "applies to paced runs only (real_time_factor > 0); as fast as possible (0), a "
                     "real-time thread would hold a CPU from every other process");
  for (HeldInput* in : inputs_)
    for (const auto& n : required) in->required_in_lockstep |= (n == in->name);

  // The vessel: the same file and checks as `simulate`.
  model::VesselParams vp;
  model::Problems vessel_problems;
  if (model::loadVesselParams(vessel_file_, &vp, &vessel_problems)) {
    if (hull_model != "vessel") model::parseHullModel(hull_model, &vp.model);
    model_ = model::VesselModel::create(vp, &vessel_problems);
  }
  for (const auto& p : vessel_problems.list()) r.problems().add(vessel_file_ + ": " + p.key, p.value, p.allowed);
  if (!r.report(name_)) return false;

  step_ns_ = static_cast<uint64_t>(std::llround(step_ * 1e9));
  // Initial state: REP 103 pose and twist to Fossen's eta, nu.
  const Eigen::Vector3d p_ned = frames::enuToNed({p0[0], p0[1], p0[2]});
  const Eigen::Quaterniond q_enu_flu = Eigen::AngleAxisd(rpy0[2], Eigen::Vector3d::UnitZ()) *
                                       Eigen::AngleAxisd(rpy0[1], Eigen::Vector3d::UnitY()) *
                                       Eigen::AngleAxisd(rpy0[0], Eigen::Vector3d::UnitX());
  const Eigen::Quaterniond q_ned_frd = frames::enuFluToNedFrd(q_enu_flu);
  const model::Vec3 e = model::eulerFromRotation(q_ned_frd.toRotationMatrix());
  model::Vec6 eta, nu;
  eta << p_ned, e;
  nu << frames::fluToFrd(Eigen::Vector3d(tw0[0], tw0[1], tw0[2])),
      frames::fluToFrd(Eigen::Vector3d(tw0[3], tw0[4], tw0[5]));
  const double trim = vp.ballast.model == model::BallastModel::kTrimMoment ? vp.ballast.trim_initial : 0.0;
  x0_ = model::makeState(eta, nu, model::Vec2::Zero(), trim, attitude_);
  const model::StateVector given = x0_;
  model_->constrainToPlane(x0_, attitude_);  // 3-DOF: z, roll, pitch (and w, p, q) held at 0
  if ((x0_ - given).cwiseAbs().maxCoeff() > 1e-12)
    ROS_WARN("%s: the 3-DOF model holds z, roll and pitch (and w, p, q) at 0: the initial state's were set to 0",
             name_.c_str());
  x_ = x0_;
  return true;
}

bool DynamicsNode::init() {
  if (!readParams()) return false;
  std::string why;
  if (cpu_wake_latency_us_ >= 0 && !cpu_wake_.request(cpu_wake_latency_us_, &why))
    ROS_WARN("%s: ~cpu_wake_latency_us = %d: cannot request it (%s); going on with the machine's CPU idle "
             "states (each message hop may then wait for a CPU to wake up)",
             name_.c_str(), cpu_wake_latency_us_, why.c_str());
  else if (cpu_wake_.held())
    ROS_INFO("%s: CPU wake-up latency held at %d us while running (~cpu_wake_latency_us; -1 leaves it alone)",
             name_.c_str(), cpu_wake_latency_us_);
  setupRos();
  return true;
}

void DynamicsNode::setupRos() {
  // A process in lockstep as fast as possible: the inputs' callbacks on the poll thread, which
  // steps as soon as the last has arrived (stepOnArrival). Paced, or following /clock, or as a
  // nodelet (the queue given), every callback runs on the stepping thread as before.
  step_on_arrival_ = queue_ == &own_queue_ && lockstep_ && !(rtf_ > 0.0) && publish_clock_;
  if (step_on_arrival_) {
    inline_queue_ = std::make_unique<InlineCallbackQueue>(&own_queue_);
    nh_.setCallbackQueue(inline_queue_.get());
    pnh_.setCallbackQueue(inline_queue_.get());
  }
  // Deep outgoing queues: a lockstep run as nodelets outpaces a slow remote subscriber (a
  // Python test, a recorder) by thousands of messages, and none may be dropped.
  constexpr uint32_t kStateQueue = 20000;
  odom_pub_ = nh_.advertise<nav_msgs::Odometry>("odom", kStateQueue);
  accel_pub_ = nh_.advertise<geometry_msgs::AccelStamped>("accel", kStateQueue);
  forces_pub_ = nh_.advertise<catamaran_sim::ForceBreakdown>("forces", 20);
  for (const char* part : {"restoring", "payload", "damping", "crossflow", "coriolis", "keel",
                           "actuators", "disturbances", "total"})
    part_pubs_.push_back(nh_.advertise<geometry_msgs::WrenchStamped>(std::string("forces/") + part, 20));
  if (publish_clock_) clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", kStateQueue);
  diag_pub_ = nh_.advertise<diagnostic_msgs::DiagnosticArray>("/diagnostics", 10);
  const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
  actuator_.subscriber = nh_.subscribe<geometry_msgs::WrenchStamped>(
      "actuator_wrench", 100, [this](const auto& m) { onWrench(actuator_, m); }, ros::VoidConstPtr(), hints);
  disturbance_.subscriber = nh_.subscribe<geometry_msgs::WrenchStamped>(
      "disturbance_wrench", 100, [this](const auto& m) { onWrench(disturbance_, m); }, ros::VoidConstPtr(), hints);
  current_.subscriber = nh_.subscribe<geometry_msgs::Vector3Stamped>(
      "current", 100, [this](const auto& m) { onCurrent(m); }, ros::VoidConstPtr(), hints);
  if (!publish_clock_)
    subs_.push_back(nh_.subscribe<rosgraph_msgs::Clock>("/clock", 100, [this](const auto& m) { onClock(m); }));
  reset_srv_ = pnh_.advertiseService("reset", &DynamicsNode::onReset, this);
  pause_srv_ = pnh_.advertiseService("pause", &DynamicsNode::onPause, this);
  publishStaticFrames();
}

void DynamicsNode::reject(HeldInput& in, const std::string& why) {
  ++in.rejected;
  last_problem_ = in.name + ": " + why;
  const ros::WallTime now = ros::WallTime::now();
  if ((now - last_warn_wall_).toSec() >= kWarnPeriod) {  // throttled in wall time
    ROS_WARN("%s: rejected %s (%lu so far): %s", name_.c_str(), in.name.c_str(), in.rejected, why.c_str());
    last_warn_wall_ = now;
  }
}

std::string DynamicsNode::stampProblem(const ros::Time& stamp, const ros::Time& held) {
  return "header.stamp = " + std::to_string(stamp.toSec()) + ": must not be older than the held one's " +
         std::to_string(held.toSec()) + " [s]";
}

void DynamicsNode::onWrench(HeldInput& in, const geometry_msgs::WrenchStamped::ConstPtr& msg) {
  const std::string problem = wrenchProblem(*msg, base_frame_);
  if (!problem.empty()) return reject(in, problem + "; holding the last one");
  accept(in, msg->header.stamp, wrenchMsgToFrd(msg->wrench));
}

void DynamicsNode::onCurrent(const geometry_msgs::Vector3Stamped::ConstPtr& msg) {
  HeldInput& in = current_;
  const std::string problem = vectorProblem(*msg, world_frame_, kMaxCurrentSpeed, "m/s");
  if (!problem.empty()) return reject(in, problem + "; holding the last one");
  const Eigen::Vector3d ned = frames::enuToNed(fromMsg(msg->vector));
  model::Vec6 value = model::Vec6::Zero();
  value.head<2>() = ned.head<2>();  // the hull model takes the horizontal current only
  accept(in, msg->header.stamp, value);
}

void DynamicsNode::accept(HeldInput& in, const ros::Time& stamp, const model::Vec6& value) {
  if (in.received && stamp < in.stamp) return reject(in, stampProblem(stamp, in.stamp));
  if (keepAhead(in, stamp, value)) return;
  in.value = value;
  in.stamp = stamp;
  in.received = true;
  stepOnArrival();
}

bool DynamicsNode::keepAhead(HeldInput& in, const ros::Time& stamp, const model::Vec6& value) {
  if (!lockstep_ || stamp <= simTime()) return false;
  in.ahead[stamp] = value;
  if (in.ahead.size() > kMaxAhead) {
    in.ahead.erase(std::prev(in.ahead.end()));
    reject(in, "more than " + std::to_string(kMaxAhead) + " messages stamped after sim time " +
                   std::to_string(simTime().toSec()) + " s: dropped the latest");
  }
  return true;
}

void DynamicsNode::holdDueAhead() {
  for (HeldInput* in : inputs_) {
    const auto due_end = in->ahead.upper_bound(simTime());
    if (due_end == in->ahead.begin()) continue;
    const auto newest = std::prev(due_end);
    in->value = newest->second;
    in->stamp = newest->first;
    in->received = true;
    in->ahead.erase(in->ahead.begin(), due_end);
  }
}

void DynamicsNode::onClock(const rosgraph_msgs::Clock::ConstPtr& msg) { clock_in_ = msg->clock; }

model::Inputs DynamicsNode::currentInputs() const {
  model::Inputs in;
  in.model_actuators = false;  // sail, rudders and propellers are the actuator node's
  in.tau_external = actuator_.value + disturbance_.value;
  in.current_ned = current_.value.head<2>();
  return in;
}

bool DynamicsNode::onReset(catamaran_sim::Reset::Request& req, catamaran_sim::Reset::Response& res) {
  if (req.to_initial) {
    x_ = x0_;
  } else {
    const auto& p = req.pose.position;
    const auto& o = req.pose.orientation;
    const auto& t = req.twist;
    const Eigen::Quaterniond q(o.w, o.x, o.y, o.z);
    const double v[] = {p.x, p.y, p.z, t.linear.x, t.linear.y, t.linear.z, t.angular.x, t.angular.y, t.angular.z};
    // Within the limits of the odometry the other nodes accept (msg_conversions.h).
    std::string problem = joinProblems(pointProblem(p, "pose.position", kMaxPosition, "m"),
                                       joinProblems(vectorProblem(t.linear, "twist.linear", kMaxSpeed, "m/s"),
                                                    vectorProblem(t.angular, "twist.angular", kMaxRate, "rad/s")));
    if (!q.coeffs().allFinite() || !(std::abs(q.norm() - 1.0) <= 1e-6))
      problem = joinProblems(problem, "pose.orientation = (" + model::formatNumber(o.w) + ", " +
                                          model::formatNumber(o.x) + ", " + model::formatNumber(o.y) + ", " +
                                          model::formatNumber(o.z) + "): must be a unit quaternion (|q| within 1e-6 of 1)");
    if (!problem.empty()) {
      res.success = false;
      res.message = problem;
      ROS_WARN("%s: reset refused: %s", name_.c_str(), problem.c_str());
      return true;
    }
    const Eigen::Quaterniond q_ned_frd = frames::enuFluToNedFrd(q.normalized());
    model::Vec6 eta, nu;
    eta << frames::enuToNed({p.x, p.y, p.z}), model::eulerFromRotation(q_ned_frd.toRotationMatrix());
    nu << frames::fluToFrd(Eigen::Vector3d(v[3], v[4], v[5])), frames::fluToFrd(Eigen::Vector3d(v[6], v[7], v[8]));
    x_ = model::makeState(eta, nu, model::Vec2::Zero(), x0_(model::kTrim), attitude_);
    if (attitude_ == model::Attitude::kQuaternion) {
      const Eigen::Quaterniond qn = q_ned_frd.normalized();
      x_.segment<4>(model::kAtt) << qn.w(), qn.x(), qn.y(), qn.z();
    }
    const model::StateVector given = x_;
    model_->constrainToPlane(x_, attitude_);  // after the attitude is set, so that it holds
    if ((x_ - given).cwiseAbs().maxCoeff() > 1e-12)
      ROS_WARN("%s: reset: the 3-DOF model holds z, roll and pitch (and w, p, q) at 0: set to 0", name_.c_str());
  }
  if (failed_) published_k_ = kNone;  // the step is taken again: its (reset) state goes out again
  failed_ = false;
  anchor_wall_ = ros::WallTime::now();
  anchor_k_ = k_;
  res.success = true;
  res.message = req.to_initial ? "reset to the initial state" : "reset to the given pose and twist";
  ROS_INFO("%s: %s at t = %.3f s", name_.c_str(), res.message.c_str(), simTime().toSec());
  return true;
}

bool DynamicsNode::onPause(std_srvs::SetBool::Request& req, std_srvs::SetBool::Response& res) {
  paused_ = req.data;
  anchor_wall_ = ros::WallTime::now();
  anchor_k_ = k_;
  res.success = true;
  res.message = paused_ ? "paused" : "running";
  return true;
}

namespace {
std::string namesOf(const std::vector<HeldInput*>& v) {
  std::string s;
  for (const HeldInput* in : v) s += (s.empty() ? "" : ", ") + in->name;
  return s;
}

/// A callback that does nothing: queued, it wakes the thread that waits on the queue.
class WakeUp : public ros::CallbackInterface {
 public:
  CallResult call() override { return Success; }
};
}  // namespace

void DynamicsNode::noticeReturns() {
  // An absent input is back with its first message stamped after its outage began (it answers
  // the odometry again): from this step on it is waited for again.
  std::vector<HeldInput*> back;
  for (HeldInput* in : inputs_) {
    if (!in->required_in_lockstep || !in->absent || !in->received || in->stamp <= in->absent_since) continue;
    in->absent = false;
    ++in->returns;
    if (in->outage_warned) back.push_back(in);
  }
  if (back.empty()) return;
  const double t = simTime().toSec();
  last_problem_ = "lockstep: " + namesOf(back) + " answering again at t = " + std::to_string(t) + " s";
  ROS_INFO("%s: lockstep: %s answering again (last stamp %.3f s); waiting for it again from t = %.3f s",
           name_.c_str(), namesOf(back).c_str(), back.front()->stamp.toSec(), t);
}

void DynamicsNode::countNotWaited() {
  for (HeldInput* in : inputs_)
    if (in->required_in_lockstep && in->absent) ++in->not_waited;
}

bool DynamicsNode::lockstepInputsArrived() const {
  for (const HeldInput* in : inputs_)
    if (!arrived(in)) return false;
  return true;
}

void DynamicsNode::stepOnArrival() {
  if (!step_on_arrival_ || !node_lock_ || paused_ || failed_ || !running()) return;
  if (published_k_ != k_) return;  // the stepping thread has yet to publish this step's state
  noticeReturns();
  if (!lockstepInputsArrived()) return;
  if (end_k_ && k_ >= end_k_) return wakeSteppingThread();  // the answers to the final state
  countNotWaited();
  ++exchanges_on_arrival_;
  // The steps to the next exchange (or the end), with the inputs held, as run() takes them.
  do {
    if (!stepOnce()) return wakeSteppingThread();
  } while (k_ % publish_every_ != 0 && !(end_k_ && k_ >= end_k_));
  publishState();
  if (end_k_ && k_ >= end_k_) wakeSteppingThread();
}

void DynamicsNode::wakeSteppingThread() { own_queue_.addCallback(boost::make_shared<WakeUp>()); }

void DynamicsNode::serve(ros::WallDuration timeout) {
  if (!node_lock_) return queue_->callAvailable(timeout);
  node_lock_->unlock();  // the poll thread's callbacks may step meanwhile
  queue_->callAvailable(timeout);
  node_lock_->lock();
}

bool DynamicsNode::waitForLockstepInputs() {
  const ros::Time t = simTime();
  noticeReturns();
  std::vector<HeldInput*> gone;  // marked absent in this wait
  std::string why;
  const auto markAbsent = [&](HeldInput* in, const std::string& reason) {
    in->absent = true;
    in->absent_since = t;
    ++in->outages;
    gone.push_back(in);
    why += (why.empty() ? "" : "; ") + in->name + ": " + reason;
  };
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(lockstep_timeout_);
  // Until every required input has answered once, a peer may still be connecting and miss
  // an odometry message: re-send the same state (same stamp) every 0.2 s while waiting.
  bool starting = false;
  for (const HeldInput* in : inputs_) starting = starting || (waitedFor(in) && !in->received);
  ros::WallTime resend = ros::WallTime::now() + ros::WallDuration(0.2);
  bool timed_out = false;
  for (;;) {
    bool all = true;
    for (HeldInput* in : inputs_) {
      // A peer that had answered and whose publisher has gone (shut down, or the master told
      // us it left) is absent at once: no wait for it. So is one whose value of this step came
      // before it went (the environment's current, sent one exchange ahead): it goes in the
      // same outage as the peer's other inputs, not one step later.
      if (waitedFor(in) && in->received && in->subscriber.getNumPublishers() == 0) markAbsent(in, "its publisher is gone");
      all = all && arrived(in);
    }
    if (all || !running()) break;
    const ros::WallTime now = ros::WallTime::now();
    if (now >= deadline) {
      timed_out = true;
      break;
    }
    if (starting && now >= resend) {
      publishState();
      publishClock(ClockSend::kAlways);
      resend = now + ros::WallDuration(0.2);
    }
    publishClock(ClockSend::kIfDue);  // one held back by ~clock_max_rate, once it is due
    // Wake at least every 50 ms to notice a publisher that has gone.
    serve(std::min({deadline, resend, now + ros::WallDuration(0.05)}) - now);
    if (simTime() != t) return false;  // the poll thread had every input and stepped on
  }
  if (timed_out)
    for (HeldInput* in : inputs_) {
      if (arrived(in)) continue;
      ++in->timeouts;
      markAbsent(in, "nothing stamped " + std::to_string(t.toSec()) + " s within " +
                         model::formatNumber(lockstep_timeout_) + " s");
    }
  countNotWaited();
  if (gone.empty()) return true;
  // One line per outage. Outages of an input that follow each other within the throttle
  // period (a peer slower than lockstep_timeout) are counted in the diagnostics, not printed;
  // another input's outage is (the actuator node falls silent one exchange after a hung
  // environment node, whose wind it had ahead).
  const ros::WallTime now = ros::WallTime::now();
  bool warn = false;
  for (const HeldInput* in : gone)
    warn = warn || in->last_outage_warn_wall.isZero() || (now - in->last_outage_warn_wall).toSec() >= kWarnPeriod;
  for (HeldInput* in : gone) {
    in->outage_warned = warn;
    if (warn) in->last_outage_warn_wall = now;
  }
  last_problem_ = "lockstep: absent since t = " + std::to_string(t.toSec()) + " s: " + why;
  if (!warn) return true;
  ROS_WARN("%s: lockstep: %s absent at t = %.3f s (%s); holding the last value and stepping on without "
           "waiting for it until it answers again (warned once per outage)",
           name_.c_str(), namesOf(gone).c_str(), t.toSec(), why.c_str());
  return true;
}

void DynamicsNode::checkCapsize() {
  const auto e = capsize_.update(simTime().toSec(), x_, attitude_);
  if (e == model::CapsizeDetector::Event::kNone) return;
  const model::Vec3 a = model::eulerAngles(x_, attitude_);
  constexpr double deg = 180.0 / M_PI;
  if (e == model::CapsizeDetector::Event::kCapsized) {
    last_problem_ = "capsized at t = " + std::to_string(simTime().toSec()) + " s";
    ROS_WARN("%s: capsized at t = %.3f s: roll %.1f deg, pitch %.1f deg (heel beyond %.0f deg; capsize %lu); "
             "reported again only after the boat has been back within %.0f deg of upright for %g s",
             name_.c_str(), simTime().toSec(), a(0) * deg, a(1) * deg, capsize_.capsizeAngle() * deg,
             capsize_.count(), capsize_.uprightAngle() * deg, capsize_.uprightDwell());
  } else {
    ROS_INFO("%s: upright again at t = %.3f s (heel within %.0f deg for %g s): capsize detection re-armed",
             name_.c_str(), simTime().toSec(), capsize_.uprightAngle() * deg, capsize_.uprightDwell());
  }
}

void DynamicsNode::waitUntilDue() {
  if (!publish_clock_) {  // follow another node's /clock: step k -> k+1 once it shows t_k
    while (running() && clock_in_ < simTime()) serve(ros::WallDuration(0.01));
    return;
  }
  if (rtf_ <= 0.0) return;
  const ros::WallTime due = anchor_wall_ + ros::WallDuration((k_ - anchor_k_) * step_ / rtf_);
  ros::WallTime now = ros::WallTime::now();
  for (; now < due && running(); now = ros::WallTime::now()) serve(due - now);
  if (k_ % publish_every_ == 0) pacing_.add((now - due).toSec());  // a step that publishes
}

int DynamicsNode::run() {
  // This is the stepping thread (the process's main thread, or the nodelet's own).
  std::string why;
  if (realtime_priority_ > 0 && !setThreadRealtimePriority(realtime_priority_, &why))
    ROS_WARN("%s: ~realtime_priority = %d: cannot have it (%s); stepping at the normal policy, whose "
             "wake-ups may come milliseconds late on a busy machine",
             name_.c_str(), realtime_priority_, why.c_str());
  scheduling_ = threadSchedulingPolicy();
  if (realtime_priority_ > 0 && scheduling_ != "SCHED_OTHER") {
    ROS_INFO("%s: stepping thread at %s, and roscpp's poll thread (~realtime_priority)", name_.c_str(),
             scheduling_.c_str());
    poll_priority_.request(realtime_priority_);  // the poll thread writes every message to other processes
  }
  // As a process in lockstep as fast as possible, the poll thread steps too (stepOnArrival):
  // this thread holds the node's lock except while it waits.
  std::unique_lock<std::recursive_mutex> lock;
  if (inline_queue_) {
    lock = std::unique_lock<std::recursive_mutex>(inline_queue_->mutex());
    node_lock_ = &lock;
  }
  anchor_wall_ = stats_wall_ = ros::WallTime::now();
  const ros::WallTime start = anchor_wall_;
  end_k_ = duration_ > 0 ? static_cast<uint64_t>(std::llround(duration_ / step_)) : 0;
  while (running() && (end_k_ == 0 || k_ < end_k_)) {
    serve();
    publishDiagnostics();
    if (paused_ || failed_) {
      // Paused (or stopped) after a /clock held back by ~clock_max_rate: show the time last due.
      // (Paused at the start, the first /clock comes with the first state.)
      if (clock_sent_ > 0) publishClock(ClockSend::kIfBehind);
      serve(ros::WallDuration(0.01));
      continue;
    }
    waitUntilDue();
    if (k_ % publish_every_ == 0) {
      if (published_k_ != k_) publishState();
      if (lockstep_ && !waitForLockstepInputs()) continue;  // the poll thread stepped on
    } else if (!lockstep_) {  // in lockstep the clock moves at exchanges
      publishClock(ClockSend::kIfDue);
    }
    stepOnce();
  }
  if (end_k_ && k_ >= end_k_) {
    if (published_k_ != k_) publishState();  // the final state at t = duration
    publishClock(ClockSend::kIfBehind);
    if (lockstep_) waitForLockstepInputs();  // and the other nodes' answers to it
    // Stay a while so that subscribers (a bag recorder) receive the last messages before
    // the launch shuts down with this required node.
    for (const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(end_linger_);
         running() && ros::WallTime::now() < until;)
      serve(ros::WallDuration(0.01));
  }
  const double wall = (ros::WallTime::now() - start).toSec();
  long rss_kb = 0;
  if (FILE* f = std::fopen("/proc/self/status", "r")) {
    char line[256];
    while (std::fgets(line, sizeof line, f))
      if (std::sscanf(line, "VmRSS: %ld kB", &rss_kb) == 1) break;
    std::fclose(f);
  }
  ROS_INFO("%s: done: %lu steps (%.3f s simulated) in %.3f s wall: %.0f steps/s, real-time factor %.1f, "
           "resident memory %ld kB, /clock messages %lu%s",
           name_.c_str(), static_cast<unsigned long>(k_), simTime().toSec(), wall, k_ / wall,
           simTime().toSec() / wall, rss_kb, static_cast<unsigned long>(clock_sent_), pacingSummary().c_str());
  publishDiagnostics(true);
  node_lock_ = nullptr;  // the poll thread steps no more
  return failed_ ? 3 : 0;
}

bool DynamicsNode::stepOnce() {
  const model::StateVector before = x_;
  model::step(*model_, integrator_, attitude_, currentInputs(), step_, x_);
  if (!x_.allFinite()) {
    x_ = before;  // keep the last finite state; the non-finite one is never published
    failed_ = true;
    last_problem_ = "the state became non-finite in the step from t = " + std::to_string(simTime().toSec()) +
                    " s; integration stopped (call ~reset to go on)";
    ROS_ERROR("%s: %s", name_.c_str(), last_problem_.c_str());
    publishDiagnostics(true);
    return false;
  }
  ++k_;
  holdDueAhead();
  checkCapsize();
  return true;
}

}  // namespace ros_glue
}  // namespace catamaran_sim
