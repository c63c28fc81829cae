// nodelet_suite: one process that loads the boat's nodes as nodelets (launch arg nodelets:=true).
//
// Messages between them are passed as shared pointers, never serialised, and no loader
// processes are needed (each would be one more subscriber of /clock). The nodelets take their
// parameters from their usual private namespaces (NS/dynamics_node/..., set by boat.launch), so
// that a node behaves the same as a process or as a nodelet. The process offers the nodelet
// manager's load/unload services, so that a user's own nodelet (an autopilot) can join it.
//   ~dynamics, ~actuators, ~environment, ~sensors, ~autopilot (bool): which nodelets to load
//   ~num_worker_threads (int, default 1): threads for the nodelets' callbacks
//   ~single_thread (bool, default true): every nodelet's callbacks run on the dynamics node's
//     stepping thread, between its steps (no thread switch in a lockstep exchange)
#include <nodelet/loader.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>

#include <atomic>
#include <csignal>
#include <string>
#include <utility>
#include <vector>

namespace {
// SIGINT or SIGTERM (roslaunch), or SIGINT raised by the dynamics nodelet when its run of
// `duration` is over: the nodelets are unloaded while ROS is still up (their timers need it),
// then ROS shuts down.
std::atomic<bool> g_stop{false};
void onSignal(int) { g_stop = true; }
}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "nodelet_suite", ros::init_options::NoSigintHandler);
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  ros::NodeHandle pnh("~");
  int threads = 1;
  pnh.param("num_worker_threads", threads, 1);
  if (threads < 1 || threads > 64) {
    ROS_FATAL("%s: ~num_worker_threads = %d: must be in [1, 64]", ros::this_node::getName().c_str(), threads);
    return 2;
  }
  pnh.setParam("num_worker_threads", threads);  // read by the loader
  bool single = true;
  pnh.param("single_thread", single, true);
  pnh.setParam("single_thread", single);  // read by the nodelets
  nodelet::Loader loader(pnh);
  const std::vector<std::pair<std::string, std::string>> nodes = {
      {"dynamics", "dynamics_node"},    {"actuators", "actuator_node"}, {"environment", "environment_node"},
      {"sensors", "sensor_node"},       {"autopilot", "autopilot_node"}};
  const std::vector<std::string> types = {"DynamicsNodelet", "ActuatorNodelet", "EnvironmentNodelet",
                                          "SensorNodelet", "AutopilotNodelet"};
  const nodelet::M_string remappings = ros::names::getRemappings();
  for (size_t i = 0; i < nodes.size(); ++i) {
    bool wanted = false;
    pnh.param(nodes[i].first, wanted, i == 0);
    if (!wanted) continue;
    const std::string name = ros::names::resolve(nodes[i].second);  // NS/dynamics_node, ...
    if (!loader.load(name, "catamaran_sim/" + types[i], remappings, {})) {
      ROS_FATAL("%s: could not load the nodelet %s (catamaran_sim/%s)", ros::this_node::getName().c_str(),
                name.c_str(), types[i].c_str());
      loader.clear();
      return 2;
    }
  }
  // The nodelets' callbacks run on the loader's worker threads (or the dynamics thread); this
  // thread serves the global queue: the loader's load_nodelet and unload_nodelet services.
  while (!g_stop && ros::ok()) ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.02));
  loader.clear();
  ros::shutdown();
  return 0;
}
