// The PM QoS request of dynamics_node's ~cpu_wake_latency_us (src/ros/cpu_wake_latency.h):
// while held, the machine's effective CPU wake-up latency (read back from the device) is the
// requested one; released, it returns to what it was. Where the device cannot be opened (not
// Linux, no permission), the request fails with a message naming the device.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <string>

#include "../../src/ros/cpu_wake_latency.h"

using catamaran_sim::ros_glue::CpuWakeLatency;

namespace {
/// The effective latency limit [us], or -1 if the device cannot be read.
int64_t effectiveLatency() {
  const int fd = ::open("/dev/cpu_dma_latency", O_RDONLY);
  if (fd < 0) return -1;
  int32_t v = -1;
  const bool ok = ::read(fd, &v, sizeof v) == static_cast<ssize_t>(sizeof v);
  ::close(fd);
  return ok ? v : -1;
}
}  // namespace

TEST(CpuWakeLatency, HeldWhileTheObjectLivesAndReleasedAfter) {
  const int64_t before = effectiveLatency();
  std::string why;
  {
    CpuWakeLatency request;
    const bool ok = request.request(7, &why);
    if (!ok) {
      EXPECT_FALSE(request.held());
      EXPECT_NE(why.find("/dev/cpu_dma_latency"), std::string::npos) << why;
      GTEST_SKIP() << "no PM QoS device here: " << why;
    }
    EXPECT_TRUE(request.held());
    std::printf("[ measured ] effective CPU wake-up latency limit: %lld us before, %lld us held\n",
                static_cast<long long>(before), static_cast<long long>(effectiveLatency()));
    if (before > 7) EXPECT_EQ(effectiveLatency(), 7);  // the tightest request wins
    EXPECT_TRUE(request.request(5, &why)) << why;     // a new value replaces the old
    if (before > 5) EXPECT_EQ(effectiveLatency(), 5);
  }
  EXPECT_EQ(effectiveLatency(), before) << "released when the object goes";
}
