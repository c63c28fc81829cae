// The bare lockstep exchange (scripts/benchmark_exchange.sh, BENCHMARKS.md, issue 7): the
// ceiling that message latency sets on a lockstep suite, without any model. Three processes
// play the suite's critical chain with messages of the suite's types and sizes:
//   state:  publishes bx/state (nav_msgs/Odometry) stamped k x 0.01 s, then waits for
//           bx/wrench of that stamp before it publishes k + 1 (the dynamics node);
//   wind:   answers each bx/state with bx/wind (geometry_msgs/Vector3Stamped), same stamp
//           (the environment node);
//   wrench: answers once it holds bx/state and bx/wind of one stamp with bx/wrench
//           (geometry_msgs/WrenchStamped) (the actuator node).
// One exchange is three hops in series: state -> wind -> wrench -> state.
//   usage: lockstep_exchange state|wind|wrench [--steps N] [--inline]
// --inline: message callbacks on roscpp's poll thread (src/ros/inline_callback_queue.h, as the
// suite's nodes as processes); for the state role, the wrench's callback publishes the next
// state itself, so that no other thread wakes in that process. Without it: the callbacks on a
// spinner, and the state role waits on its own thread (as dynamics_node does).
// The state role prints the exchanges per second once N are done, and exits.
#include <geometry_msgs/Vector3Stamped.h>
#include <geometry_msgs/WrenchStamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>

#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <string>

#include "../src/ros/inline_callback_queue.h"

namespace {

constexpr double kStep = 0.01;  // [s] of the stamps

ros::Time stampOf(uint64_t k) { return ros::Time(1.0 + k * kStep); }  // 1 s: a non-zero time

/// The dynamics node's part: publish a state, wait for the wrench of its stamp, publish the next.
class StateRole {
 public:
  StateRole(ros::NodeHandle& nh, uint64_t steps, bool inline_step) : steps_(steps), inline_step_(inline_step) {
    pub_ = nh.advertise<nav_msgs::Odometry>("bx/state", 100);
    sub_ = nh.subscribe<geometry_msgs::WrenchStamped>(
        "bx/wrench", 100, [this](const geometry_msgs::WrenchStamped::ConstPtr& m) { onWrench(m); },
        ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());
  }

  /// Runs `steps` exchanges; returns exchanges per wall second (0 if ROS shut down first).
  /// With --inline the wrench's callback publishes the next state on the poll thread and this
  /// thread only waits; without, this thread serves `queue` and publishes (as dynamics_node).
  double run(ros::CallbackQueue& queue) {
    while (ros::ok() && (pub_.getNumSubscribers() < 2 || sub_.getNumPublishers() < 1))
      ros::WallDuration(0.01).sleep();
    uint64_t sent = 0;
    std::unique_lock<std::mutex> lock(mutex_);
    publish(0);
    while (ros::ok() && answered_ <= steps_) {
      if (inline_step_) {
        done_cv_.wait_for(lock, std::chrono::milliseconds(200));
      } else {
        lock.unlock();
        queue.callAvailable(ros::WallDuration(0.2));
        lock.lock();
      }
      if (answered_ == 0) publish(0);  // a peer may still be connecting: re-send state 0
      else if (!inline_step_ && answered_ <= steps_ && answered_ > sent) publish(sent = answered_);
    }
    return answered_ > steps_ ? steps_ / (end_ - start_).toSec() : 0.0;
  }

 private:
  void publish(uint64_t k) {
    nav_msgs::Odometry::Ptr m(new nav_msgs::Odometry);
    m->header.stamp = stampOf(k);
    m->header.frame_id = "world";
    m->child_frame_id = "catamaran/base_link";
    m->pose.pose.orientation.w = 1.0;
    pub_.publish(m);
  }

  void onWrench(const geometry_msgs::WrenchStamped::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (m->header.stamp != stampOf(answered_)) return;  // a repeated answer at start-up
    ++answered_;
    if (answered_ == 1) start_ = ros::WallTime::now();  // the clock starts at the first answer
    if (answered_ == steps_ + 1) end_ = ros::WallTime::now();
    if (!inline_step_) return;
    if (answered_ <= steps_) publish(answered_);  // on the poll thread
    if (answered_ == 1 || answered_ > steps_) done_cv_.notify_all();
  }

  ros::Publisher pub_;
  ros::Subscriber sub_;
  std::mutex mutex_;
  std::condition_variable done_cv_;
  const uint64_t steps_;
  const bool inline_step_;
  uint64_t answered_ = 0;  // wrenches received for stamps 0, 1, ...
  ros::WallTime start_, end_;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "lockstep_exchange", ros::init_options::AnonymousName);
  if (argc < 2) {
    std::fprintf(stderr, "usage: lockstep_exchange state|wind|wrench [--steps N] [--inline]\n");
    return 2;
  }
  const std::string role = argv[1];
  uint64_t steps = 20000;
  bool inline_calls = false;
  for (int i = 2; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--steps") && i + 1 < argc) steps = std::strtoull(argv[++i], nullptr, 10);
    else if (!std::strcmp(argv[i], "--inline")) inline_calls = true;
    else {
      std::fprintf(stderr, "lockstep_exchange: unknown option %s\n", argv[i]);
      return 2;
    }
  }
  if (steps == 0 || (role != "state" && role != "wind" && role != "wrench")) {
    std::fprintf(stderr, "lockstep_exchange: the role must be state, wind or wrench, and --steps >= 1\n");
    return 2;
  }
  catamaran_sim::ros_glue::InlineCallbackQueue inline_queue(ros::getGlobalCallbackQueue());
  ros::CallbackQueue own_queue;  // the state role's, served by its main thread (no --inline)
  ros::NodeHandle nh;
  if (inline_calls) nh.setCallbackQueue(&inline_queue);
  else if (role == "state") nh.setCallbackQueue(&own_queue);
  const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();

  if (role == "state") {
    StateRole state(nh, steps, inline_calls);
    const double rate = state.run(own_queue);
    if (!(rate > 0.0)) return 1;
    std::printf("exchanges per second: %.0f (%llu exchanges, callbacks %s)\n", rate,
                static_cast<unsigned long long>(steps), inline_calls ? "inline on the poll thread" : "on a spinner");
    return 0;
  }
  ros::Publisher pub;
  ros::Subscriber state_sub, wind_sub;
  std::mutex mutex;
  ros::Time state_at, wind_at, answered_at;
  if (role == "wind") {
    pub = nh.advertise<geometry_msgs::Vector3Stamped>("bx/wind", 100);
    state_sub = nh.subscribe<nav_msgs::Odometry>(
        "bx/state", 100,
        [&](const nav_msgs::Odometry::ConstPtr& m) {
          geometry_msgs::Vector3Stamped::Ptr w(new geometry_msgs::Vector3Stamped);
          w->header.stamp = m->header.stamp;
          w->header.frame_id = "world";
          w->vector.x = 5.0;
          pub.publish(w);
        },
        ros::VoidConstPtr(), hints);
  } else {  // wrench: both inputs of one stamp
    pub = nh.advertise<geometry_msgs::WrenchStamped>("bx/wrench", 100);
    const auto answer = [&]() {
      if (state_at != wind_at || state_at == answered_at) return;
      geometry_msgs::WrenchStamped::Ptr w(new geometry_msgs::WrenchStamped);
      w->header.stamp = state_at;
      w->header.frame_id = "catamaran/base_link";
      w->wrench.force.x = 1.0;
      pub.publish(w);
      answered_at = state_at;
    };
    state_sub = nh.subscribe<nav_msgs::Odometry>(
        "bx/state", 100,
        [&](const nav_msgs::Odometry::ConstPtr& m) {
          std::lock_guard<std::mutex> lock(mutex);
          if (m->header.stamp == answered_at) answered_at = ros::Time();  // a re-send: answer again
          state_at = m->header.stamp;
          answer();
        },
        ros::VoidConstPtr(), hints);
    wind_sub = nh.subscribe<geometry_msgs::Vector3Stamped>(
        "bx/wind", 100,
        [&](const geometry_msgs::Vector3Stamped::ConstPtr& m) {
          std::lock_guard<std::mutex> lock(mutex);
          wind_at = m->header.stamp;
          answer();
        },
        ros::VoidConstPtr(), hints);
  }
  ros::spin();
  return 0;
}
