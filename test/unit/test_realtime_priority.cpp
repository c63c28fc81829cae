// dynamics_node's ~realtime_priority helpers (src/ros/realtime_priority.h) and its pacing
// statistics (src/ros/lateness_histogram.h). The policy checks need root or an rtprio limit;
// where the system refuses, they check that the refusal is reported and skip.
#include <gtest/gtest.h>
#include <ros/poll_manager.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <thread>

#include "../../src/ros/lateness_histogram.h"
#include "../../src/ros/realtime_priority.h"

using catamaran_sim::ros_glue::LatenessHistogram;
using catamaran_sim::ros_glue::PollThreadPriority;
using catamaran_sim::ros_glue::setThreadRealtimePriority;
using catamaran_sim::ros_glue::threadSchedulingPolicy;

TEST(LatenessHistogram, QuantilesWithinOneBin) {
  LatenessHistogram h;
  EXPECT_EQ(h.quantile(0.99), 0.0) << "empty";
  for (int i = 1; i <= 1000; ++i) h.add(i * 1e-6 * 7.0);  // 7 us .. 7 ms, evenly
  EXPECT_EQ(h.count(), 1000u);
  EXPECT_DOUBLE_EQ(h.max(), 7e-3);
  // The exact quantiles are 3.5 ms and 6.93 ms; the histogram gives the upper edge of their bin.
  EXPECT_GE(h.quantile(0.5), 3.5e-3);
  EXPECT_LE(h.quantile(0.5), 3.5e-3 + LatenessHistogram::kBin + 1e-12);  // a value on a bin edge may round either way
  EXPECT_GE(h.quantile(0.99), 6.93e-3);
  EXPECT_LE(h.quantile(0.99), 6.93e-3 + LatenessHistogram::kBin + 1e-12);
  EXPECT_DOUBLE_EQ(h.quantile(1.0), 7e-3) << "never beyond the largest value";
}

TEST(LatenessHistogram, EarlyCountsAsOnTimeNonFiniteIsIgnoredBeyondTheBinsIsTheMax) {
  LatenessHistogram h;
  h.add(-0.004);  // early: 0
  h.add(std::numeric_limits<double>::quiet_NaN());
  h.add(std::numeric_limits<double>::infinity());
  EXPECT_EQ(h.count(), 1u);
  EXPECT_LE(h.quantile(1.0), LatenessHistogram::kBin);
  for (int i = 0; i < 98; ++i) h.add(1e-4);
  h.add(0.25);  // beyond the 100 ms of the bins
  EXPECT_EQ(h.count(), 100u);
  EXPECT_DOUBLE_EQ(h.max(), 0.25);
  EXPECT_DOUBLE_EQ(h.quantile(1.0), 0.25);
  EXPECT_NEAR(h.quantile(0.99), 1e-4, LatenessHistogram::kBin + 1e-12);
  h.clear();
  EXPECT_EQ(h.count(), 0u);
  EXPECT_EQ(h.max(), 0.0);
}

TEST(RealtimePriority, OutOfRangeIsRefusedWithTheRange) {
  std::string why;
  EXPECT_FALSE(setThreadRealtimePriority(0, &why));
  EXPECT_NE(why.find("outside 1..99"), std::string::npos) << why;
  EXPECT_FALSE(setThreadRealtimePriority(100, &why));
  EXPECT_NE(why.find("outside 1..99"), std::string::npos) << why;
  EXPECT_EQ(threadSchedulingPolicy(), "SCHED_OTHER");
}

TEST(RealtimePriority, OnlyTheCallingThreadChanges) {
  bool ok = false;
  std::string why, inside;
  std::thread t([&] {
    ok = setThreadRealtimePriority(7, &why);
    inside = threadSchedulingPolicy();
  });
  t.join();
  EXPECT_EQ(threadSchedulingPolicy(), "SCHED_OTHER") << "the test's own thread keeps its policy";
  if (!ok) {
    EXPECT_EQ(inside, "SCHED_OTHER");
    EXPECT_NE(why.find("pthread_setschedparam"), std::string::npos) << why;
    GTEST_SKIP() << "no real-time policy here: " << why;
  }
  EXPECT_EQ(inside, "SCHED_FIFO 7");
}

TEST(RealtimePriority, PollThreadTakesItWithinAPollPeriod) {
  ros::PollManager::instance()->start();  // roscpp's poll thread, as ros::start() starts it
  {
    PollThreadPriority p;
    EXPECT_EQ(p.state(), "");
    p.request(9);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
    while (p.state().empty() && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    const std::string state = p.state();
    ASSERT_FALSE(state.empty()) << "the poll thread did not run the listener within 2 s";
    if (state.rfind("refused: ", 0) == 0) GTEST_SKIP() << state;
    EXPECT_EQ(state, "SCHED_FIFO 9");
  }  // the listener is removed here; the poll thread runs on
  ros::PollManager::instance()->shutdown();
}
