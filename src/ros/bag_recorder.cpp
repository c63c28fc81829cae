#include "bag_recorder.h"

#include <topic_tools/shape_shifter.h>

namespace catamaran_sim {
namespace ros_glue {

BagRecorder::BagRecorder(const ros::NodeHandle& nh, const ros::NodeHandle& pnh)
    : nh_(nh), pnh_(pnh), name_(pnh.getNamespace()) {}

BagRecorder::~BagRecorder() {
  subs_.clear();
  if (!open_) return;
  bag_.close();
  ROS_INFO("%s: wrote %lu messages to %s", name_.c_str(), written_, path_.c_str());
}

bool BagRecorder::init() {
  std::vector<std::string> topics;
  int queue_size = 1000000;
  if (!pnh_.getParam("bag", path_) || path_.empty()) {
    ROS_FATAL("%s: ~bag (the file to write) is required", name_.c_str());
    return false;
  }
  if (!pnh_.getParam("topics", topics) || topics.empty()) {
    ROS_FATAL("%s: ~topics (a non-empty list of topic names) is required", name_.c_str());
    return false;
  }
  pnh_.param("queue_size", queue_size, queue_size);
  if (queue_size < 1) {
    ROS_FATAL("%s: ~queue_size = %d: must be >= 1", name_.c_str(), queue_size);
    return false;
  }
  // rosbag holds the open chunk in memory, and keeps about 600 bytes of index for every chunk
  // written until the bag is closed (measured: 2.4 MB for 4100 chunks of 768 kB). Its default
  // chunk, 768 kB, suits runs of minutes; for a day-long run 32 MB chunks keep the index
  // growth under 1 MB (the soak: 19 GB of bag, 600 chunks) at the price of 32 MB held.
  int chunk_kb = 768;
  pnh_.param("chunk_size_kb", chunk_kb, chunk_kb);
  if (chunk_kb < 1 || chunk_kb > 1048576) {
    ROS_FATAL("%s: ~chunk_size_kb = %d: must be in [1, 1048576] (kB)", name_.c_str(), chunk_kb);
    return false;
  }
  bag_.setChunkThreshold(static_cast<uint32_t>(chunk_kb) * 1024u);
  try {
    bag_.open(path_, rosbag::bagmode::Write);
  } catch (const rosbag::BagException& e) {
    ROS_FATAL("%s: cannot write %s: %s", name_.c_str(), path_.c_str(), e.what());
    open_failed_ = true;
    return false;
  }
  open_ = true;
  for (const std::string& topic : topics) {
    subs_.push_back(nh_.subscribe<topic_tools::ShapeShifter>(
        topic, static_cast<uint32_t>(queue_size),
        [this, topic](const ros::MessageEvent<topic_tools::ShapeShifter const>& event) {
          const ros::Time now = ros::Time::now();
          const ros::Time t = now < ros::TIME_MIN ? ros::TIME_MIN : now;
          bag_.write(topic, t, event.getConstMessage(), event.getConnectionHeaderPtr());
          ++written_;
        },
        ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay()));
  }
  ROS_INFO("%s: recording %zu topics to %s", name_.c_str(), topics.size(), path_.c_str());
  return true;
}

}  // namespace ros_glue
}  // namespace catamaran_sim
