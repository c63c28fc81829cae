/// \file dynamics_node.h
/// \brief dynamics_node: the core hull model on ROS. Integrates at a fixed step, holds the
/// latest actuator and disturbance wrenches and the current, publishes odom, tf, accel,
/// forces, /clock and diagnostics; lockstep, reset and pause (DESIGN.md §3, §5).
#pragma once

#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>
#include <geometry_msgs/Vector3Stamped.h>
#include <geometry_msgs/WrenchStamped.h>
#include <rosgraph_msgs/Clock.h>
#include <std_srvs/SetBool.h>

#include "catamaran_sim/Reset.h"

#include <atomic>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "catamaran_sim/model/capsize.h"
#include "catamaran_sim/model/integrator.h"
#include "catamaran_sim/model/vessel_model.h"
#include "cpu_wake_latency.h"
#include "inline_callback_queue.h"
#include "lateness_histogram.h"
#include "realtime_priority.h"

namespace catamaran_sim {
namespace ros_glue {

/// \brief One subscribed input: its latest accepted value, stamp and counters.
/// In lockstep a required input that has not answered within ~lockstep_timeout (or whose
/// publisher has gone, after it had answered) is marked absent: its last value is held and it
/// is not waited for until a message from it stamped after the outage began arrives; then it
/// is waited for again (waitForLockstepInputs).
struct HeldInput {
  explicit HeldInput(std::string n) : name(std::move(n)) {}
  std::string name;
  model::Vec6 value = model::Vec6::Zero();  ///< wrench FRD [N, N m], or current NED in [0..1]
  ros::Time stamp{};                        ///< stamp of the held value
  /// lockstep: values stamped after the present step, kept until sim time reaches their stamp
  /// (the environment node sends the current one exchange ahead) [stamp -> value]
  std::map<ros::Time, model::Vec6> ahead;
  bool received = false;
  bool required_in_lockstep = false;
  unsigned long rejected = 0;               ///< messages refused (non-finite, wrong frame)
  unsigned long timeouts = 0;               ///< lockstep waits that gave up on this input
  // lockstep outages
  bool absent = false;                      ///< not waited for: timed out or no publisher
  ros::Time absent_since{};                 ///< the odometry stamp it was marked absent at
  unsigned long outages = 0;                ///< times it was marked absent
  unsigned long returns = 0;                ///< times it answered again after an outage
  unsigned long not_waited = 0;             ///< odometry messages not waited for (absent)
  bool outage_warned = false;               ///< the current outage was logged (throttle)
  ros::WallTime last_outage_warn_wall{};    ///< when an outage of it was last logged
  ros::Subscriber subscriber;               ///< its subscription (publishers connected to it)
};

class DynamicsNode {
 public:
  /// \brief `queue`: the callback queue run() serves between steps; null = a queue of its own.
  /// (The nodelet suite passes one that the other nodelets share: their callbacks then run on
  /// the stepping thread.)
  DynamicsNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh, ros::CallbackQueue* queue = nullptr);
  /// \brief Reads and checks every parameter and the vessel file; false (after logging every
  /// problem) if anything is wrong.
  bool init();
  /// \brief Runs until shutdown, requestStop() or `duration`; returns the process exit code.
  int run();
  /// \brief Makes run() return soon (from another thread: a nodelet being unloaded).
  void requestStop() { stop_ = true; }

 private:
  // set-up and inputs (dynamics_node.cpp)
  bool readParams();
  void setupRos();
  void onWrench(HeldInput& in, const geometry_msgs::WrenchStamped::ConstPtr& msg);
  void onCurrent(const geometry_msgs::Vector3Stamped::ConstPtr& msg);
  void onClock(const rosgraph_msgs::Clock::ConstPtr& msg);
  /// /clock shows the sim time of the last step begun (the state of the step being exchanged).
  enum class ClockSend {
    kIfDue,     ///< sim time is due: sent unless shown, or sent less than 1 / ~clock_max_rate ago (wall)
    kIfBehind,  ///< the time last due, if held back by ~clock_max_rate (paused, or at the end)
    kAlways,    ///< sim time, again (a lockstep re-send at start-up, for late subscribers)
  };
  void publishClock(ClockSend when);
  void reject(HeldInput& in, const std::string& why);
  static std::string stampProblem(const ros::Time& stamp, const ros::Time& held);
  bool onReset(catamaran_sim::Reset::Request& req, catamaran_sim::Reset::Response& res);
  bool onPause(std_srvs::SetBool::Request& req, std_srvs::SetBool::Response& res);
  /// \brief Waits until every lockstep input stamped with the current sim time has arrived (or
  /// is given up on: absent). False if the poll thread stepped on meanwhile (stepOnArrival).
  bool waitForLockstepInputs();
  /// \brief An absent input that answers again (stamped after its outage began) is waited for again.
  void noticeReturns();
  bool waitedFor(const HeldInput* in) const { return in->required_in_lockstep && !in->absent; }
  bool arrived(const HeldInput* in) const { return !waitedFor(in) || (in->received && in->stamp == simTime()); }
  bool lockstepInputsArrived() const;
  /// \brief A valid wrench or current of `stamp`: refused if older than the held one, kept
  /// ahead (keepAhead), or held, and then the exchange may step (stepOnArrival).
  void accept(HeldInput& in, const ros::Time& stamp, const model::Vec6& value);
  /// \brief Lockstep: a value stamped after the present step is kept in `in.ahead` (true)
  /// rather than held at once (false: hold it).
  bool keepAhead(HeldInput& in, const ros::Time& stamp, const model::Vec6& value);
  /// \brief Every input holds its newest value kept ahead whose stamp sim time has reached.
  void holdDueAhead();
  /// \brief An exchange stepped without waiting for the absent inputs: counted per input.
  void countNotWaited();
  /// \brief Processes in lockstep as fast as possible: each input's callback, on roscpp's poll
  /// thread, calls this; once the last input of the exchange has arrived it steps to the next
  /// exchange and publishes its state there, so that no other thread has to wake (the stepping
  /// thread then only supervises: timeouts, outages, diagnostics, services, the end).
  void stepOnArrival();
  /// \brief One step of the model (false if the state went non-finite: integration stopped).
  bool stepOnce();
  /// \brief Serves the node's callback queue for up to `timeout`, without the node's lock.
  void serve(ros::WallDuration timeout = ros::WallDuration());
  void wakeSteppingThread();
  /// \brief Capsize detection (model/capsize.h) after each step: one log line per capsize.
  void checkCapsize();
  void waitUntilDue();
  model::Inputs currentInputs() const;
  // output (dynamics_publish.cpp)
  void publishStaticFrames();
  void publishState();
  void publishForces(const model::HullForces& f, const ros::Time& stamp);
  void publishDiagnostics(bool force = false);
  /// \brief ", pacing: ..." (the stepping thread's policy and the lateness quantiles of the
  /// published steps) for a paced run; empty as fast as possible or when following /clock.
  std::string pacingSummary() const;
  bool running() const { return ros::ok() && !stop_; }
  ros::Time simTime() const { return ros::Time().fromNSec(k_ * step_ns_); }
  Eigen::Quaterniond attitudeNedFrd() const;

  ros::NodeHandle nh_, pnh_;
  ros::CallbackQueue own_queue_;
  ros::CallbackQueue* queue_;  ///< own_queue_, or the one given (it outlives this node)
  /// Processes in lockstep as fast as possible (step_on_arrival_): the message callbacks run at
  /// once on the poll thread, the rest on own_queue_; its mutex is the node's lock, which the
  /// stepping thread holds except while it waits (serve).
  std::unique_ptr<InlineCallbackQueue> inline_queue_;
  std::unique_lock<std::recursive_mutex>* node_lock_ = nullptr;
  bool step_on_arrival_ = false;
  unsigned long exchanges_on_arrival_ = 0;  ///< exchanges stepped by the poll thread
  std::string name_;

  // parameters
  std::string vessel_file_;
  double step_ = 0.01;              ///< [s]
  uint64_t step_ns_ = 10000000;     ///< [ns]
  double rtf_ = 1.0;                ///< real-time factor, 0 = as fast as possible
  bool lockstep_ = false;
  double lockstep_timeout_ = 1.0;   ///< [s] wall
  int cpu_wake_latency_us_ = -1;    ///< PM QoS request [us]; -1 = none
  CpuWakeLatency cpu_wake_;
  int realtime_priority_ = 0;       ///< SCHED_FIFO priority of the stepping thread; 0 = normal policy
  std::string scheduling_;          ///< the stepping thread's policy, as it runs ("SCHED_FIFO 50")
  PollThreadPriority poll_priority_;  ///< roscpp's poll thread (it writes to other processes)
  bool publish_clock_ = true;
  double clock_min_interval_ = 0.0; ///< [s] wall between /clock messages (1 / ~clock_max_rate; 0 = none)
  int publish_every_ = 1;           ///< odom/tf/accel every N steps (lockstep: every exchange)
  int forces_every_ = 5;            ///< forces every N steps
  double duration_ = 0.0;           ///< [s] sim; 0 = run until shut down
  double end_linger_ = 0.0;  ///< wall time to keep serving after the end of `duration` [s]
  std::string world_frame_, world_ned_frame_, base_frame_, base_frd_frame_;
  model::Integrator integrator_ = model::Integrator::kRk4;
  model::Attitude attitude_ = model::Attitude::kQuaternion;

  // model and state
  std::unique_ptr<model::VesselModel> model_;
  model::StateVector x_, x0_;
  uint64_t k_ = 0;                  ///< steps done; sim time = k step
  uint64_t end_k_ = 0;              ///< the last step (duration / step); 0 = none
  static constexpr uint64_t kNone = ~0ULL;
  uint64_t published_k_ = kNone;    ///< the step whose state was last published
  std::atomic<bool> stop_{false};
  bool paused_ = false;
  bool failed_ = false;             ///< the state went non-finite: integration stopped
  std::string last_problem_;
  ros::Time clock_in_;              ///< latest /clock when following another clock owner
  ros::Time clock_due_;             ///< the sim time /clock should show
  ros::Time clock_out_;             ///< latest sim time published on /clock
  ros::WallTime clock_out_wall_;    ///< when it was published
  uint64_t clock_sent_ = 0;         ///< /clock messages published

  HeldInput actuator_{"actuator_wrench"};
  HeldInput disturbance_{"disturbance_wrench"};
  HeldInput current_{"current"};
  std::vector<HeldInput*> inputs_{&actuator_, &disturbance_, &current_};

  // pacing and statistics
  ros::WallTime anchor_wall_;
  uint64_t anchor_k_ = 0;
  ros::WallTime stats_wall_;
  uint64_t stats_k_ = 0;
  double achieved_rate_ = 0.0, achieved_rtf_ = 0.0;
  LatenessHistogram pacing_;        ///< paced runs: how late each step's wake-up came [s]
  ros::WallTime last_warn_wall_;
  model::CapsizeDetector capsize_;

  ros::Publisher odom_pub_, accel_pub_, forces_pub_, clock_pub_, diag_pub_;
  std::vector<ros::Publisher> part_pubs_;
  std::vector<ros::Subscriber> subs_;
  ros::ServiceServer reset_srv_, pause_srv_;
  tf2_ros::TransformBroadcaster tf_;
  tf2_ros::StaticTransformBroadcaster static_tf_;
};

}  // namespace ros_glue
}  // namespace catamaran_sim
