// The odometry period a C++ subscriber sees (scripts/benchmark_suite.sh, BENCHMARKS.md): wall
// time between consecutive odometry messages against the period of their stamps. Prints the
// count, median, 99th percentile and largest absolute deviation [ms]. A compiled subscriber on
// its own callback thread, so that what is measured is the publisher's timing and the
// transport, not a Python interpreter's (it replaces the Python probe of 2026-12-17).
//   usage: odom_period_probe [--topic T] [--seconds S] [--skip S] [--dump CSV] [--fifo P]   (a
//   master must be running); --dump writes each message's wall arrival and stamp [s]; --fifo runs
//   the probe's threads under SCHED_FIFO at priority P (1-99), so that the probe's own wake-ups,
//   which on a busy machine come milliseconds late at the normal policy, are not what is measured.
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sched.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace {

double monotonicSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

int main(int argc, char** argv) {
  std::string topic = "/catamaran/odom", dump;
  double seconds = 60.0, skip = 5.0;  // wall [s]
  int fifo = 0;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--topic")) topic = argv[i + 1];
    else if (!std::strcmp(argv[i], "--seconds")) seconds = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--skip")) skip = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--dump")) dump = argv[i + 1];
    else if (!std::strcmp(argv[i], "--fifo")) fifo = std::atoi(argv[i + 1]);
    else {
      std::fprintf(stderr, "odom_period_probe: unknown option %s\n", argv[i]);
      return 2;
    }
  }
  if (!(seconds > 0.0) || !(skip >= 0.0) || fifo < 0 || fifo > 99) {
    std::fprintf(stderr, "odom_period_probe: --seconds must be > 0, --skip >= 0 and --fifo in 0..99\n");
    return 2;
  }
  if (fifo > 0) {  // before ros::init: roscpp's threads inherit the policy
    sched_param p{};
    p.sched_priority = fifo;
    if (sched_setscheduler(0, SCHED_FIFO, &p) != 0) {
      std::perror("odom_period_probe: --fifo: sched_setscheduler");
      return 2;
    }
  }
  ros::init(argc, argv, "odom_period_probe", ros::init_options::AnonymousName | ros::init_options::NoSigintHandler);
  ros::NodeHandle nh;
  std::mutex mutex;
  std::vector<std::pair<double, double>> arrivals;  // (wall receive [s], stamp [s])
  arrivals.reserve(static_cast<size_t>((seconds + skip + 60.0) * 1000.0));
  bool measuring = false;
  ros::Subscriber sub = nh.subscribe<nav_msgs::Odometry>(
      topic, 1000,
      [&](const nav_msgs::Odometry::ConstPtr& m) {
        const double now = monotonicSeconds();
        std::lock_guard<std::mutex> lock(mutex);
        if (measuring) arrivals.emplace_back(now, m->header.stamp.toSec());
      },
      ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());
  ros::AsyncSpinner spinner(1);
  spinner.start();
  for (const double deadline = monotonicSeconds() + 60.0; sub.getNumPublishers() == 0;) {
    if (monotonicSeconds() > deadline) {
      std::fprintf(stderr, "odom_period_probe: no publisher of %s within 60 s\n", topic.c_str());
      return 1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  std::this_thread::sleep_for(std::chrono::duration<double>(skip));
  { std::lock_guard<std::mutex> lock(mutex); measuring = true; }
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  std::vector<std::pair<double, double>> got;
  { std::lock_guard<std::mutex> lock(mutex); measuring = false; got.swap(arrivals); }
  spinner.stop();
  if (got.size() < 10) {
    std::fprintf(stderr, "odom_period_probe: only %zu messages on %s\n", got.size(), topic.c_str());
    return 1;
  }
  if (!dump.empty()) {
    if (FILE* f = std::fopen(dump.c_str(), "w")) {
      std::fprintf(f, "wall,stamp\n");
      for (const auto& a : got) std::fprintf(f, "%.6f,%.6f\n", a.first, a.second);
      std::fclose(f);
    }
  }
  std::vector<double> dev;  // [ms]
  for (size_t i = 1; i < got.size(); ++i)
    dev.push_back(std::abs((got[i].first - got[i - 1].first) - (got[i].second - got[i - 1].second)) * 1e3);
  std::sort(dev.begin(), dev.end());
  const auto pick = [&](double q) { return dev[std::min(dev.size() - 1, static_cast<size_t>(q * dev.size()))]; };
  const double period = (got.back().second - got.front().second) / (got.size() - 1) * 1e3;
  std::printf("  %zu periods (stamp period %.2f ms), C++ subscriber%s: deviation median %.3f ms, p99 %.3f ms, max %.3f ms\n",
              dev.size(), period, fifo ? " (SCHED_FIFO)" : "", pick(0.5), pick(0.99), dev.back());
  return 0;
}
