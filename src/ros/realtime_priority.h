/// \file realtime_priority.h
/// \brief Puts a thread under SCHED_FIFO (Linux), as dynamics_node's opt-in ~realtime_priority
/// does for its stepping thread and for roscpp's poll thread. The poll thread matters as much:
/// roscpp's publish() only queues a message for a subscriber in another process, and the poll
/// thread writes it to the socket when it next wakes (TransportSubscriberLink::enqueueMessage
/// starts the write with immediate = false, ros_comm clients/roscpp). On this project's machine (a 2-vCPU VM whose
/// kernel does not preempt kernel threads), a thread of the normal policy that wakes for a step
/// now and then waits behind another process or a kernel thread on its CPU for 3 to 25 ms;
/// a SCHED_FIFO thread is placed on a free CPU at once (BENCHMARKS.md, issue 7, fifth session).
/// A real-time policy needs root or an rtprio limit (`ulimit -r`, /etc/security/limits.conf).
#pragma once

#include <boost/signals2/connection.hpp>

#include <atomic>
#include <mutex>
#include <string>

namespace catamaran_sim {
namespace ros_glue {

/// \brief Highest priority this accepts (SCHED_FIFO's range on Linux is 1..99).
constexpr int kMaxRealtimePriority = 99;

/// \brief Gives the calling thread SCHED_FIFO at `priority` (1..99); false with `why` set if the
/// system refuses (no permission, or a priority out of range).
bool setThreadRealtimePriority(int priority, std::string* why);

/// \brief The calling thread's policy and priority, as "SCHED_FIFO 50" or "SCHED_OTHER".
std::string threadSchedulingPolicy();

/// \brief Gives roscpp's poll thread SCHED_FIFO at `priority`, from a listener that the poll
/// thread calls at each of its loops (ros::PollManager::addPollThreadListener): the change is
/// made within one poll period (100 ms) of request(). The listener is removed on destruction.
class PollThreadPriority {
 public:
  PollThreadPriority() = default;
  ~PollThreadPriority();
  PollThreadPriority(const PollThreadPriority&) = delete;
  PollThreadPriority& operator=(const PollThreadPriority&) = delete;
  void request(int priority);
  /// \brief The poll thread's policy once it has tried ("SCHED_FIFO 50", or the refusal with
  /// its reason), "" before.
  std::string state() const;

 private:
  void onPollThread();
  boost::signals2::connection listener_;
  int priority_ = 0;
  std::atomic<bool> tried_{false};
  mutable std::mutex mutex_;
  std::string state_;
};

}  // namespace ros_glue
}  // namespace catamaran_sim
