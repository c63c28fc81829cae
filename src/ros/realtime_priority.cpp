#include "realtime_priority.h"

#include <pthread.h>
#include <ros/poll_manager.h>
#include <sched.h>

#include <cerrno>
#include <cstring>

namespace catamaran_sim {
namespace ros_glue {

bool setThreadRealtimePriority(int priority, std::string* why) {
  if (priority < 1 || priority > kMaxRealtimePriority) {
    *why = "priority " + std::to_string(priority) + " is outside 1.." + std::to_string(kMaxRealtimePriority);
    return false;
  }
  sched_param p{};
  p.sched_priority = priority;
  const int err = pthread_setschedparam(pthread_self(), SCHED_FIFO, &p);
  if (err != 0) {
    *why = std::string("pthread_setschedparam(SCHED_FIFO, ") + std::to_string(priority) + "): " + std::strerror(err) +
           (err == EPERM ? " (needs root, CAP_SYS_NICE or an rtprio limit: ulimit -r)" : "");
    return false;
  }
  return true;
}

std::string threadSchedulingPolicy() {
  int policy = 0;
  sched_param p{};
  if (pthread_getschedparam(pthread_self(), &policy, &p) != 0) return "unknown";
  switch (policy) {
    case SCHED_FIFO: return "SCHED_FIFO " + std::to_string(p.sched_priority);
    case SCHED_RR: return "SCHED_RR " + std::to_string(p.sched_priority);
    case SCHED_OTHER: return "SCHED_OTHER";
    case SCHED_BATCH: return "SCHED_BATCH";
    case SCHED_IDLE: return "SCHED_IDLE";
    default: return "policy " + std::to_string(policy);
  }
}

PollThreadPriority::~PollThreadPriority() {
  // PollManager calls its listeners and removes them under one mutex: after this, no call runs.
  if (listener_.connected()) ros::PollManager::instance()->removePollThreadListener(listener_);
}

void PollThreadPriority::request(int priority) {
  priority_ = priority;
  listener_ = ros::PollManager::instance()->addPollThreadListener([this] { onPollThread(); });
}

void PollThreadPriority::onPollThread() {
  if (tried_.load(std::memory_order_relaxed)) return;  // one try: each later loop costs a load
  std::string why;
  const std::string state = setThreadRealtimePriority(priority_, &why) ? threadSchedulingPolicy() : "refused: " + why;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    state_ = state;
  }
  tried_ = true;
}

std::string PollThreadPriority::state() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return state_;
}

}  // namespace ros_glue
}  // namespace catamaran_sim
