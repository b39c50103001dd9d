#pragma once
#include <vector>

namespace forcedist {

struct TimingStats {
  double median = 0, p99 = 0, max = 0, mean = 0;
  int count = 0;
};
/// Order statistics of `samples` (copied; the input is not reordered).
TimingStats timingStats(std::vector<double> samples);

}  // namespace forcedist
