/// \file inline_callback_queue.h
/// \brief A callback queue that runs each message callback at once, on the thread that
/// received the message (roscpp's poll thread), instead of waking a spinner thread for it.
/// Every other callback (timers, services) goes on to `deferred` (the global queue, which the
/// node's ros::spin() serves). One recursive mutex keeps the node's callbacks one at a time, as
/// a single spinner would.
///
/// Why: a node of the suite as a process answers each lockstep message with a message. With a
/// spinner, a hop costs three thread wake-ups in the two processes: the receiver's poll thread,
/// its spinner, and the poll thread again to write the answer (roscpp's publish() leaves the
/// write of a message to another process to its poll thread: TransportSubscriberLink::
/// enqueueMessage, ros_comm clients/roscpp). Run on the poll thread, the callback's answer is
/// written by that same thread on its next loop: one wake-up per hop. The full suite as
/// processes in lockstep ran 30 % faster exchanging every step, 17 % every 0.05 s (BENCHMARKS.md,
/// issue 7). The nodes use it as processes; as nodelets they have their own queue.
///
/// A callback run here must not block on the network (a service call, waiting for a message):
/// the poll thread serves every connection of the process.
#pragma once

#include <ros/callback_queue.h>
#include <ros/callback_queue_interface.h>

#include <mutex>

namespace catamaran_sim {
namespace ros_glue {

class InlineCallbackQueue : public ros::CallbackQueueInterface {
 public:
  explicit InlineCallbackQueue(ros::CallbackQueueInterface* deferred) : deferred_(deferred) {}
  void addCallback(const ros::CallbackInterfacePtr& callback, uint64_t owner_id) override;
  void removeByID(uint64_t owner_id) override { deferred_->removeByID(owner_id); }
  unsigned long inlineCalls() const { return inline_calls_; }  ///< message callbacks run at once
  /// The lock held around every callback; a node whose own thread shares state with them holds
  /// it too (dynamics_node in lockstep).
  std::recursive_mutex& mutex() { return mutex_; }

 private:
  ros::CallbackQueueInterface* deferred_;
  std::recursive_mutex mutex_;
  unsigned long inline_calls_ = 0;
};

}  // namespace ros_glue
}  // namespace catamaran_sim
