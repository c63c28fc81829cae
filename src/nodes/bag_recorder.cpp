// bag_recorder: writes every message of the topics ~topics to the bag ~bag, losing none.
//
// rosbag record holds 100 messages per topic and handles none before sim time is non-zero, so
// a simulation running faster than real time outruns it. This recorder subscribes with a queue
// of ~queue_size messages per topic (default 1e6) from the moment it starts, and writes each
// message stamped with the sim time it arrived at (at least 1 ns: a bag cannot hold time 0).
// It publishes nothing; scripts/record_run.py starts it and the simulation.
#include <ros/ros.h>
#include <rosbag/bag.h>
#include <topic_tools/shape_shifter.h>

#include <string>
#include <vector>

int main(int argc, char** argv) {
  ros::init(argc, argv, "bag_recorder");
  ros::NodeHandle nh, pnh("~");
  std::string path;
  std::vector<std::string> topics;
  int queue_size = 1000000;
  if (!pnh.getParam("bag", path) || path.empty()) {
    ROS_FATAL("%s: ~bag (the file to write) is required", ros::this_node::getName().c_str());
    return 2;
  }
  if (!pnh.getParam("topics", topics) || topics.empty()) {
    ROS_FATAL("%s: ~topics (a non-empty list of topic names) is required", ros::this_node::getName().c_str());
    return 2;
  }
  pnh.param("queue_size", queue_size, queue_size);
  if (queue_size < 1) {
    ROS_FATAL("%s: ~queue_size = %d: must be >= 1", ros::this_node::getName().c_str(), queue_size);
    return 2;
  }
  rosbag::Bag bag;
  try {
    bag.open(path, rosbag::bagmode::Write);
  } catch (const rosbag::BagException& e) {
    ROS_FATAL("%s: cannot write %s: %s", ros::this_node::getName().c_str(), path.c_str(), e.what());
    return 1;
  }
  unsigned long written = 0;
  std::vector<ros::Subscriber> subs;
  for (const std::string& topic : topics) {
    subs.push_back(nh.subscribe<topic_tools::ShapeShifter>(
        topic, static_cast<uint32_t>(queue_size),
        [&bag, &written, topic](const ros::MessageEvent<topic_tools::ShapeShifter const>& event) {
          const ros::Time now = ros::Time::now();
          const ros::Time t = now < ros::TIME_MIN ? ros::TIME_MIN : now;
          bag.write(topic, t, event.getConstMessage(), event.getConnectionHeaderPtr());
          ++written;
        },
        ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay()));
  }
  ROS_INFO("%s: recording %zu topics to %s", ros::this_node::getName().c_str(), topics.size(), path.c_str());
  ros::spin();
  bag.close();
  ROS_INFO("%s: wrote %lu messages to %s", ros::this_node::getName().c_str(), written, path.c_str());
  return 0;
}
