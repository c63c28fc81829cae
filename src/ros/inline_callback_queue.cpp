#include "inline_callback_queue.h"

#include <ros/subscription_queue.h>

#include <boost/make_shared.hpp>

namespace catamaran_sim {
namespace ros_glue {

namespace {
/// A deferred callback, run under the queue's mutex (so never beside an inline one).
class LockedCallback : public ros::CallbackInterface {
 public:
  LockedCallback(ros::CallbackInterfacePtr inner, std::recursive_mutex& mutex) : inner_(std::move(inner)), mutex_(mutex) {}
  CallResult call() override {
    std::lock_guard<std::recursive_mutex> lock(mutex_);
    return inner_->call();
  }
  bool ready() override { return inner_->ready(); }

 private:
  ros::CallbackInterfacePtr inner_;
  std::recursive_mutex& mutex_;
};
}  // namespace

void InlineCallbackQueue::addCallback(const ros::CallbackInterfacePtr& callback, uint64_t owner_id) {
  // A message (roscpp queues each one as a call of its subscription's queue).
  if (dynamic_cast<ros::SubscriptionQueue*>(callback.get()) && callback->ready()) {
    std::unique_lock<std::recursive_mutex> lock(mutex_);
    ++inline_calls_;
    const auto result = callback->call();
    if (result != ros::CallbackInterface::TryAgain) return;  // done (or its subscription is gone)
  }
  deferred_->addCallback(boost::make_shared<LockedCallback>(callback, mutex_), owner_id);
}

}  // namespace ros_glue
}  // namespace catamaran_sim
