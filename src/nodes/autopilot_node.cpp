// autopilot_node: see src/ros/autopilot_node.h and the README's node reference.
#include <ros/ros.h>

#include "../ros/autopilot_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "autopilot_node");
  ros::NodeHandle nh, pnh("~");
  catamaran_sim::ros_glue::AutopilotNode node(nh, pnh);
  if (!node.init()) return 2;  // every problem was logged with ROS_FATAL
  return node.run();
}
