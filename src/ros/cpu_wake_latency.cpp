#include "cpu_wake_latency.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>

namespace catamaran_sim {
namespace ros_glue {

namespace {
constexpr const char* kDevice = "/dev/cpu_dma_latency";
}

CpuWakeLatency::~CpuWakeLatency() {
  if (fd_ >= 0) ::close(fd_);  // closing the file ends the request
}

bool CpuWakeLatency::request(int microseconds, std::string* why) {
  if (fd_ >= 0) ::close(fd_);
  fd_ = ::open(kDevice, O_WRONLY | O_CLOEXEC);
  if (fd_ < 0) {
    *why = std::string(kDevice) + ": " + std::strerror(errno);
    return false;
  }
  const int32_t value = microseconds;  // the device takes a binary 32-bit value [us]
  if (::write(fd_, &value, sizeof value) != static_cast<ssize_t>(sizeof value)) {
    *why = std::string(kDevice) + ": write: " + std::strerror(errno);
    ::close(fd_);
    fd_ = -1;
    return false;
  }
  return true;
}

}  // namespace ros_glue
}  // namespace catamaran_sim
