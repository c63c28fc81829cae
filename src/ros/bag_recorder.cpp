#include "bag_recorder.h"

#include "catamaran_sim/ros/param_reader.h"

#include <ros/serialization.h>
#include <topic_tools/shape_shifter.h>

#include <algorithm>
#include <cstring>
#include <sstream>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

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
  closeFile();
  if (split_bytes_ > 0) ROS_INFO("%s: wrote %lu messages in %u files", name_.c_str(), written_, file_index_ + 1);
}

std::string BagRecorder::filePath() const {
  if (split_bytes_ == 0) return path_;
  // As rosbag record --split: run.bag -> run_0.bag, run_1.bag, ...
  const bool dot_bag = path_.size() > 4 && path_.compare(path_.size() - 4, 4, ".bag") == 0;
  const std::string stem = dot_bag ? path_.substr(0, path_.size() - 4) : path_;
  return stem + "_" + std::to_string(file_index_) + ".bag";
}

bool BagRecorder::openFile() {
  // A new rosbag::Bag for each file: a Bag reused keeps its chunk buffer, and the part of the
  // last chunk that was in it when the file closed (a 6-hour soak: the 32.8 MB touched grew to 39.4 MB).
  bag_ = std::make_unique<rosbag::Bag>();
  bag_->setChunkThreshold(chunk_bytes_);
  try {
    bag_->open(filePath(), rosbag::bagmode::Write);
  } catch (const rosbag::BagException& e) {
    ROS_FATAL("%s: cannot write %s: %s", name_.c_str(), filePath().c_str(), e.what());
    open_failed_ = true;
    return false;
  }
  open_ = true;
  file_written_ = 0;
  return true;
}

void BagRecorder::closeFile() {
  if (!open_) return;
  bag_->close();
  bag_.reset();
  open_ = false;
  ROS_INFO("%s: wrote %lu messages to %s", name_.c_str(), file_written_, filePath().c_str());
}

bool BagRecorder::init() {
  ParamReader r(pnh_);
  // Required and non-empty; a value of the wrong type is reported by the reader alone.
  size_t known = r.problems().list().size();
  path_ = r.text("bag", "");
  if (!pnh_.hasParam("bag")) {
    r.problems().add(pnh_.resolveName("bag"), "(not set)", "is required: the file to write");
  } else if (path_.empty() && r.problems().list().size() == known) {
    r.problems().add(pnh_.resolveName("bag"), "''", "must be a file path");
  }
  known = r.problems().list().size();
  const std::vector<std::string> topics = r.texts("topics", {}, {});
  if (!pnh_.hasParam("topics")) {
    r.problems().add(pnh_.resolveName("topics"), "(not set)", "is required: a non-empty list of topic names");
  } else if (topics.empty() && r.problems().list().size() == known) {
    r.problems().add(pnh_.resolveName("topics"), "[]", "must be a non-empty list of topic names");
  }
  const int queue_size = r.integer("queue_size", 1000000, 1, 100000000);
  // rosbag holds the open chunk in memory, and keeps about 2 kB of index (a count for each
  // connection) for every chunk written until the file is closed: the 24-hour soak's single
  // 18 GB file of 32 MB chunks grew the recorder by 1.2 MB. Its default chunk, 768 kB, suits
  // runs of minutes; ~split_size_mb bounds the index of a run of any length.
  const int chunk_kb = r.integer("chunk_size_kb", 768, 1, 1048576);
  const int split_mb = r.integer("split_size_mb", 0, 0, 1048576);
  if (!r.report(name_)) return false;
  chunk_bytes_ = static_cast<uint32_t>(chunk_kb) * 1024u;
  split_bytes_ = static_cast<uint64_t>(split_mb) * 1024u * 1024u;
#if defined(__GLIBC__)
  // rosbag keeps the open chunk in a buffer that doubles as it fills; a new Bag for each file
  // frees it. glibc would then raise its mmap threshold to that size (up to 32 MB), and put the
  // next buffers in the thread's arena, where they fragment it: with 4 MB chunks the suite
  // swung between 30 and 41 MB. A fixed threshold (for the whole process) keeps every
  // buffer of 256 kB or more in a mapping of its own, returned whole when freed.
  mallopt(M_MMAP_THRESHOLD, 256 * 1024);
#endif
  if (!openFile()) return false;
  for (const std::string& topic : topics) {
    subs_.push_back(nh_.subscribe<topic_tools::ShapeShifter>(
        topic, static_cast<uint32_t>(queue_size),
        [this, topic, source = TimeSource::kUnknown](const ros::MessageEvent<topic_tools::ShapeShifter const>& event) mutable {
          const auto& msg = event.getConstMessage();
          if (!open_) return;  // the next part of a split could not be opened (logged)
          bag_->write(topic, arrivalTime(*msg, source), msg, event.getConnectionHeaderPtr());
          ++written_;
          ++file_written_;
#if defined(__GLIBC__)
          // glibc keeps the pages of freed messages in the arenas, so the process's resident
          // memory follows the highest it ever held. Handing free pages back every 2^17
          // messages (seconds, in a fast run) lets it follow what is held now.
          if ((written_ & ((1u << 17) - 1)) == 0) malloc_trim(0);
#endif
          if (split_bytes_ > 0 && bag_->getSize() >= split_bytes_) {
            closeFile();
#if defined(__GLIBC__)
            // Closing a file frees what rosbag held for it (its chunk index, the maps of its
            // connections), but glibc keeps freed memory in the thread's arena: at a close in
            // a 6-hour soak this gave 3.2 MB of it back.
            malloc_trim(0);
#endif
            ++file_index_;
            if (!openFile()) ros::requestShutdown();
          }
        },
        ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay()));
  }
  ROS_INFO("%s: recording %zu topics to %s%s", name_.c_str(), topics.size(), filePath().c_str(),
           split_bytes_ > 0 ? " (a new file every ~split_size_mb)" : "");
  return true;
}

}  // namespace ros_glue
}  // namespace catamaran_sim
