// dynamics_node: see src/ros/dynamics_node.h and the README's node reference.
#include <ros/ros.h>

#include <csignal>

#include "../ros/dynamics_node.h"

namespace {
catamaran_sim::ros_glue::DynamicsNode* g_node = nullptr;
// SIGINT or SIGTERM (roslaunch, Ctrl-C): the run loop ends and the node reports its run (the
// "done" line, with its pacing) before ROS shuts down; roscpp's own handler would shut ROS
// down first, after which nothing more is logged.
void onSignal(int) {
  if (g_node) g_node->requestStop();  // sets an atomic flag: async-signal-safe
}
}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "dynamics_node", ros::init_options::NoSigintHandler);
  ros::NodeHandle nh, pnh("~");
  catamaran_sim::ros_glue::DynamicsNode node(nh, pnh);
  g_node = &node;
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  if (!node.init()) return 2;  // every problem was logged with ROS_FATAL
  const int code = node.run();
  g_node = nullptr;
  ros::shutdown();
  return code;
}
