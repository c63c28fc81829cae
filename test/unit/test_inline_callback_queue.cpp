// The callback queue of the nodes as processes (src/ros/inline_callback_queue.h): a message
// callback runs at once, on the thread that hands the message over (roscpp's poll thread in a
// node), before addCallback returns; any other callback (a timer, a service) waits in the
// deferred queue for its spinner, and runs under the same mutex as the message callbacks.
#include <gtest/gtest.h>
#include <ros/callback_queue.h>
#include <ros/message_deserializer.h>
#include <ros/serialization.h>
#include <ros/subscription_callback_helper.h>
#include <ros/subscription_queue.h>
#include <std_msgs/UInt32.h>

#include <boost/make_shared.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include "../../src/ros/inline_callback_queue.h"

using catamaran_sim::ros_glue::InlineCallbackQueue;

namespace {

/// One message in a subscription's queue, as roscpp's Subscription::handleMessage leaves it.
boost::shared_ptr<ros::SubscriptionQueue> queuedMessage(uint32_t value,
                                                        const boost::function<void(const std_msgs::UInt32ConstPtr&)>& f) {
  auto helper = boost::make_shared<ros::SubscriptionCallbackHelperT<const std_msgs::UInt32ConstPtr&>>(f);
  std_msgs::UInt32 m;
  m.data = value;
  const ros::SerializedMessage bytes = ros::serialization::serializeMessage(m);
  // MessageDeserializer takes the message without the length prefix that serializeMessage adds.
  ros::SerializedMessage body;
  body.num_bytes = bytes.num_bytes - 4;
  body.buf.reset(new uint8_t[body.num_bytes]);
  std::copy(bytes.message_start, bytes.message_start + body.num_bytes, body.buf.get());
  body.message_start = body.buf.get();
  auto deserializer = boost::make_shared<ros::MessageDeserializer>(helper, body, boost::make_shared<ros::M_string>());
  auto q = boost::make_shared<ros::SubscriptionQueue>("/t", 10, false);
  q->push(helper, deserializer, false, ros::VoidConstWPtr(), true);
  return q;
}

class Plain : public ros::CallbackInterface {
 public:
  explicit Plain(std::function<void()> f) : f_(std::move(f)) {}
  CallResult call() override {
    f_();
    return Success;
  }

 private:
  std::function<void()> f_;
};

}  // namespace

TEST(InlineCallbackQueue, AMessageCallbackRunsAtOnceOnTheCallingThread) {
  ros::CallbackQueue deferred;
  InlineCallbackQueue queue(&deferred);
  std::vector<uint32_t> got;
  std::thread::id ran_on;
  auto q = queuedMessage(42, [&](const std_msgs::UInt32ConstPtr& m) {
    got.push_back(m->data);
    ran_on = std::this_thread::get_id();
  });
  queue.addCallback(q, 1);
  ASSERT_EQ(got, std::vector<uint32_t>{42}) << "run before addCallback returned";
  EXPECT_EQ(ran_on, std::this_thread::get_id());
  EXPECT_EQ(queue.inlineCalls(), 1u);
  EXPECT_TRUE(deferred.empty()) << "nothing left for a spinner";
}

TEST(InlineCallbackQueue, OtherCallbacksWaitForTheSpinnerUnderTheSameMutex) {
  ros::CallbackQueue deferred;
  InlineCallbackQueue queue(&deferred);
  std::atomic<bool> in_timer{false}, overlapped{false};
  int timer_calls = 0;
  queue.addCallback(boost::make_shared<Plain>([&] {
    in_timer = true;
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    ++timer_calls;
    in_timer = false;
  }), 2);
  EXPECT_EQ(timer_calls, 0) << "deferred, not run by addCallback";
  EXPECT_FALSE(deferred.empty());
  // The spinner runs the deferred one; a message arriving meanwhile waits for it to finish.
  std::thread spinner([&] { deferred.callAvailable(ros::WallDuration(1.0)); });
  while (!in_timer) std::this_thread::yield();
  auto q = queuedMessage(7, [&](const std_msgs::UInt32ConstPtr&) { overlapped = overlapped || in_timer; });
  queue.addCallback(q, 1);
  spinner.join();
  EXPECT_EQ(timer_calls, 1);
  EXPECT_FALSE(overlapped) << "a message callback ran while a deferred callback was running";
  EXPECT_EQ(queue.inlineCalls(), 1u);
}

TEST(InlineCallbackQueue, RemoveByIdReachesTheDeferredQueue) {
  ros::CallbackQueue deferred;
  InlineCallbackQueue queue(&deferred);
  int calls = 0;
  queue.addCallback(boost::make_shared<Plain>([&] { ++calls; }), 5);
  queue.removeByID(5);  // its owner (a timer, a service) went away
  deferred.callAvailable();
  EXPECT_EQ(calls, 0);
}
