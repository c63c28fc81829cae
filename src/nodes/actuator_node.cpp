// actuator_node: see src/ros/actuator_node.h and the README's node reference.
#include <ros/ros.h>

#include "../ros/actuator_node.h"
#include "../ros/inline_callback_queue.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "actuator_node");
  // Message callbacks on roscpp's poll thread, the rest on the global queue (inline_callback_queue.h).
  catamaran_sim::ros_glue::InlineCallbackQueue queue(ros::getGlobalCallbackQueue());
  ros::NodeHandle nh, pnh("~");
  nh.setCallbackQueue(&queue);
  pnh.setCallbackQueue(&queue);
  catamaran_sim::ros_glue::ActuatorNode node(nh, pnh);
  if (!node.init()) return 2;  // every problem was logged with ROS_FATAL
  return node.run();
}
