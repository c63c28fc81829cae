#include "bag_recorder.h"

#include <ros/serialization.h>
#include <topic_tools/shape_shifter.h>

#include <algorithm>
#include <cstring>
#include <sstream>

namespace catamaran_sim {
namespace ros_glue {
namespace {

// How far [s] a message's own time may lead /clock and still be taken as the time it arrived:
// /clock is held to ~clock_max_rate per wall second (200 Hz), so at a real-time factor of 1000
// it lags the exchanged stamps by up to 5 s.
constexpr double kMaxLead = 60.0;

}  // namespace

BagRecorder::TimeSource BagRecorder::timeSourceOf(const std::string& datatype, const std::string& definition) {
  if (datatype == "rosgraph_msgs/Clock") return TimeSource::kClock;
  // The first field of the definition (comment and blank lines skipped).
  std::istringstream in(definition);
  for (std::string line; std::getline(in, line);) {
    const size_t b = line.find_first_not_of(" \t");
    if (b == std::string::npos || line[b] == '#') continue;
    std::istringstream f(line.substr(b, line.find('#', b) - b));
    std::string type, name;
    f >> type >> name;
    return (type == "Header" || type == "std_msgs/Header") && name == "header" ? TimeSource::kHeader
                                                                                : TimeSource::kArrival;
  }
  return TimeSource::kArrival;
}

ros::Time BagRecorder::ownTime(const topic_tools::ShapeShifter& msg, TimeSource source) {
  // A Header is seq (uint32), then stamp (sec, nsec: uint32); a Clock is the time itself.
  const size_t offset = source == TimeSource::kHeader ? 4 : 0;
  if (source == TimeSource::kArrival || msg.size() < offset + 8) return ros::Time();
  buffer_.resize(msg.size());
  ros::serialization::OStream out(buffer_.data(), static_cast<uint32_t>(buffer_.size()));
  msg.write(out);
  uint32_t sec = 0, nsec = 0;
  std::memcpy(&sec, buffer_.data() + offset, 4);
  std::memcpy(&nsec, buffer_.data() + offset + 4, 4);
  if (nsec >= 1000000000u) return ros::Time();
  return ros::Time(sec, nsec);
}

ros::Time BagRecorder::arrivalTime(const topic_tools::ShapeShifter& msg, TimeSource& source) {
  const ros::Time now = std::max(ros::Time::now(), ros::TIME_MIN);
  if (source == TimeSource::kUnknown) source = timeSourceOf(msg.getDataType(), msg.getMessageDefinition());
  ros::Time t = std::max(now, latest_);
  const ros::Time own = ownTime(msg, source);
  if (own > t && (own - now).toSec() <= kMaxLead) t = own;
  latest_ = t;
  return t;
}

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
        [this, topic, source = TimeSource::kUnknown](const ros::MessageEvent<topic_tools::ShapeShifter const>& event) mutable {
          const auto& msg = event.getConstMessage();
          bag_.write(topic, arrivalTime(*msg, source), msg, event.getConnectionHeaderPtr());
          ++written_;
        },
        ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay()));
  }
  ROS_INFO("%s: recording %zu topics to %s", name_.c_str(), topics.size(), path_.c_str());
  return true;
}

}  // namespace ros_glue
}  // namespace catamaran_sim
