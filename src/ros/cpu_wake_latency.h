/// \file cpu_wake_latency.h
/// \brief Holds a PM QoS request on /dev/cpu_dma_latency (Linux), which keeps the CPUs out of
/// idle states slower to leave than the given latency while the request is held (the knob
/// real-time tools such as cyclictest use). A node that sleeps until a message arrives pays a
/// CPU's wake-up at every hop; on this project's machine, a VM, that cost varies over time:
/// holding 0 us once made lockstep exchanges every 0.05 s as processes 3 times faster, an
/// hour later it made no difference, and it slowed the CPU-bound exchange at every step
/// (BENCHMARKS.md, issue 7). Hence opt-in (dynamics_node's ~cpu_wake_latency_us, default -1).
#pragma once

#include <string>

namespace catamaran_sim {
namespace ros_glue {

class CpuWakeLatency {
 public:
  CpuWakeLatency() = default;
  ~CpuWakeLatency();
  CpuWakeLatency(const CpuWakeLatency&) = delete;
  CpuWakeLatency& operator=(const CpuWakeLatency&) = delete;
  /// \brief Requests at most `microseconds` of wake-up latency until destruction; false with
  /// `why` set if the request cannot be made (no such device, no permission).
  bool request(int microseconds, std::string* why);
  bool held() const { return fd_ >= 0; }

 private:
  int fd_ = -1;
};

}  // namespace ros_glue
}  // namespace catamaran_sim
