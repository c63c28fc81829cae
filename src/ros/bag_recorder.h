/// \file bag_recorder.h
/// \brief Writes every message of the topics ~topics to the bag ~bag, losing none (the
/// bag_recorder node, and the BagRecorderNodelet of the nodelet suite; scripts/record_run.py).
///
/// rosbag record holds 100 messages per topic and handles none before sim time is non-zero, so
/// a simulation running faster than real time outruns it. This recorder subscribes with a queue
/// of ~queue_size messages per topic (default 1e6) from the moment it starts, and writes each
/// message stamped with the sim time it arrived at (at least 1 ns: a bag cannot hold time 0).
/// Above real time /clock is sent at most ~clock_max_rate times per wall second and lags the
/// state, so the time a message arrived at is the latest of: /clock, the message's own time
/// (its header stamp, or a Clock's value, if at most 60 s ahead of /clock), and the time given
/// to the message before it. In lockstep that is the exchange it belongs to.
/// As a nodelet of the suite it runs on the stepping thread, so that it keeps pace with any run.
/// ~chunk_size_kb (768 kB, rosbag's default; [1, 1048576]) trades the chunk held in memory
/// against the index kept per chunk until the bag closes.
/// ~split_size_mb (0: one file; [0, 1048576] MB), as `rosbag record --split --size`: once a file
/// holds that much, it is closed and the next opened, `<bag stem>_0.bag`, `_1.bag`, ... Closing a
/// file frees its chunk index, so a recording of any length holds bounded memory.
#pragma once

#include <ros/ros.h>
#include <rosbag/bag.h>

#include <topic_tools/shape_shifter.h>

#include <memory>
#include <string>
#include <vector>

namespace catamaran_sim {
namespace ros_glue {

class BagRecorder {
 public:
  BagRecorder(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);
  ~BagRecorder();
  /// \brief Reads the parameters, opens the bag, subscribes; false (logged) on a problem.
  bool init();
  /// \brief Process exit code after a failed init(): 1 if the bag could not be opened, else 2.
  int failureCode() const { return open_failed_ ? 1 : 2; }
  /// \brief True once a later file of a split could not be opened (the recorder then stops).
  bool failedDuringRun() const { return open_failed_ && !subs_.empty(); }

 private:
  enum class TimeSource { kUnknown, kHeader, kClock, kArrival };
  /// Where a message type carries its own time: a Header first, a Clock, or nowhere.
  static TimeSource timeSourceOf(const std::string& datatype, const std::string& definition);
  /// The message's own time (zero if it has none).
  ros::Time ownTime(const topic_tools::ShapeShifter& msg, TimeSource source);
  /// The bag time of a message now arriving (class comment); `source` is kept by each topic's callback.
  ros::Time arrivalTime(const topic_tools::ShapeShifter& msg, TimeSource& source);
  /// The path of the file now written: ~bag, or with ~split_size_mb its numbered part.
  std::string filePath() const;
  /// Opens filePath(); false (logged) if it cannot be written.
  bool openFile();
  /// Closes the bag written (logging what it holds).
  void closeFile();

  ros::NodeHandle nh_, pnh_;
  std::string name_, path_;
  std::unique_ptr<rosbag::Bag> bag_;        ///< the file written (a new Bag for each)
  bool open_ = false, open_failed_ = false;
  uint32_t chunk_bytes_ = 768u * 1024u;     ///< rosbag's chunk threshold [bytes]
  uint64_t split_bytes_ = 0;                 ///< a file is closed once this large [bytes]; 0: never
  unsigned file_index_ = 0;                  ///< the numbered part written (with ~split_size_mb)
  unsigned long written_ = 0, file_written_ = 0;  ///< messages in all, and in the file written
  ros::Time latest_;                          ///< the bag time given last
  std::vector<uint8_t> buffer_;               ///< a message's bytes, to read its time
  std::vector<ros::Subscriber> subs_;
};

}  // namespace ros_glue
}  // namespace catamaran_sim
