// The five nodes and the bag recorder as nodelets: loaded into one nodelet manager, they pass messages as shared
// pointers without serialising them (launch arg nodelets:=true; README "Nodelets").
//
// Each nodelet builds the same node class as its executable (src/nodes/), with the nodelet's
// node handles: its callbacks run on the manager's worker threads, one at a time per nodelet.
// The dynamics node steps in a thread of its own (its run() loop), and when a run of
// `duration` ends it shuts the manager down, as the process would exit.
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include <atomic>
#include <csignal>
#include <memory>
#include <thread>

#include "../ros/actuator_node.h"
#include "../ros/autopilot_node.h"
#include "../ros/bag_recorder.h"
#include "../ros/dynamics_node.h"
#include "../ros/environment_node.h"
#include "../ros/sensor_node.h"

namespace catamaran_sim {
namespace ros_glue {

namespace {
// With ~single_thread (nodelet_suite's parameter, true by default) every nodelet's callbacks go
// to one queue that the dynamics node's stepping thread serves while it waits for answers: a
// whole lockstep exchange (state -> wind -> wrenches -> state) then runs on one thread, with no
// thread switch at all. The queue outlives every nodelet (their timers and subscriptions
// remove themselves from it when they are destroyed).
bool singleThread() {
  bool single = false;
  ros::param::param(ros::this_node::getName() + "/single_thread", single, false);
  return single;
}

ros::CallbackQueue* suiteQueue() {
  static ros::CallbackQueue queue;
  return singleThread() ? &queue : nullptr;
}

/// \brief The nodelet's handle, on the suite's queue when the suite asks for it.
ros::NodeHandle onSuiteQueue(ros::NodeHandle nh) {
  if (ros::CallbackQueue* q = suiteQueue()) nh.setCallbackQueue(q);
  return nh;
}
}  // namespace

/// \brief A node driven by its subscriptions and timers: built and initialised, nothing more.
template <class Node>
class CallbackNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    node_ = std::make_unique<Node>(onSuiteQueue(getNodeHandle()), onSuiteQueue(getPrivateNodeHandle()));
    // init() logged every problem with ROS_FATAL; a process would exit 2 here.
    if (!node_->init()) {
      NODELET_FATAL("%s: not started (see the problems above)", getName().c_str());
      node_.reset();
    }
  }
  std::unique_ptr<Node> node_;
};

/// \brief The dynamics node: its stepping loop in a thread of its own.
class DynamicsNodelet : public nodelet::Nodelet {
 public:
  ~DynamicsNodelet() override {
    stopping_ = true;
    if (node_) node_->requestStop();
    if (thread_.joinable()) thread_.join();
  }

 private:
  void onInit() override {
    node_ = std::make_unique<DynamicsNode>(getNodeHandle(), getPrivateNodeHandle(), suiteQueue());
    if (!node_->init()) {
      NODELET_FATAL("%s: not started (see the problems above)", getName().c_str());
      node_.reset();
      return;
    }
    thread_ = std::thread([this] {
      const int code = node_->run();
      // A run of `duration` is over: end the process as dynamics_node would end, by the signal
      // roslaunch would send (nodelet_suite then unloads every nodelet and shuts ROS down).
      if (code != 0) NODELET_ERROR("%s: ended with code %d", getName().c_str(), code);
      if (ros::ok() && !stopping_) std::raise(SIGINT);
    });
  }
  std::unique_ptr<DynamicsNode> node_;
  std::thread thread_;
  std::atomic<bool> stopping_{false};
};

using ActuatorNodelet = CallbackNodelet<ActuatorNode>;
using EnvironmentNodelet = CallbackNodelet<EnvironmentNode>;
using SensorNodelet = CallbackNodelet<SensorNode>;
using AutopilotNodelet = CallbackNodelet<AutopilotNode>;
using BagRecorderNodelet = CallbackNodelet<BagRecorder>;

}  // namespace ros_glue
}  // namespace catamaran_sim

PLUGINLIB_EXPORT_CLASS(catamaran_sim::ros_glue::DynamicsNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(catamaran_sim::ros_glue::ActuatorNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(catamaran_sim::ros_glue::EnvironmentNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(catamaran_sim::ros_glue::SensorNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(catamaran_sim::ros_glue::AutopilotNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(catamaran_sim::ros_glue::BagRecorderNodelet, nodelet::Nodelet)
