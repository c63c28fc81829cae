/// \file lateness_histogram.h
/// \brief How late a paced loop's wake-ups come: a fixed histogram of 10 us bins up to 100 ms
/// (and a count beyond), so that a run of any length keeps constant memory (40 kB) and gives
/// its quantiles to within one bin. dynamics_node records, at each paced step, how long after
/// the step's due wall time it got to publish (~realtime_priority, BENCHMARKS.md, issue 7).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace catamaran_sim {
namespace ros_glue {

class LatenessHistogram {
 public:
  static constexpr double kBin = 1e-5;  ///< [s] bin width
  static constexpr int kBins = 10000;   ///< bins: 0 .. 100 ms

  /// \brief Adds one lateness [s]; negative (early) counts as 0, non-finite is ignored.
  void add(double lateness) {
    if (!std::isfinite(lateness)) return;
    lateness = std::max(0.0, lateness);
    max_ = std::max(max_, lateness);
    ++count_;
    const double bin = std::floor(lateness / kBin);
    if (bin >= kBins) ++beyond_;
    else ++bins_[static_cast<size_t>(bin)];
  }
  /// \brief The q-quantile (0 < q <= 1) [s]: the upper edge of the bin that holds it, so an
  /// over-estimate by at most one bin; the largest value if it lies beyond the bins; 0 if empty.
  double quantile(double q) const {
    if (count_ == 0) return 0.0;
    const uint64_t rank = static_cast<uint64_t>(std::ceil(std::min(1.0, std::max(0.0, q)) * count_));
    uint64_t seen = 0;
    for (int i = 0; i < kBins; ++i) {
      seen += bins_[static_cast<size_t>(i)];
      if (seen >= std::max<uint64_t>(rank, 1)) return std::min(max_, (i + 1) * kBin);
    }
    return max_;
  }
  double max() const { return max_; }   ///< [s]
  uint64_t count() const { return count_; }
  void clear() { *this = LatenessHistogram(); }

 private:
  std::array<uint32_t, kBins> bins_{};
  uint64_t count_ = 0, beyond_ = 0;
  double max_ = 0.0;
};

}  // namespace ros_glue
}  // namespace catamaran_sim
