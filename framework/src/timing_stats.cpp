#include "forcedist/timing_stats.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace forcedist {

TimingStats timingStats(std::vector<double> samples) {
  TimingStats stats;
  stats.count = static_cast<int>(samples.size());
  if (samples.empty()) return stats;
  std::sort(samples.begin(), samples.end());
  auto quantile = [&](double q) {
    const auto index = static_cast<size_t>(std::ceil(q * static_cast<double>(samples.size())));
    return samples[std::min(samples.size() - 1, index == 0 ? 0 : index - 1)];
  };
  stats.median = samples.size() % 2
                     ? samples[samples.size() / 2]
                     : 0.5 * (samples[samples.size() / 2 - 1] + samples[samples.size() / 2]);
  stats.p99 = quantile(0.99);
  stats.max = samples.back();
  stats.mean = std::accumulate(samples.begin(), samples.end(), 0.0) / stats.count;
  return stats;
}

}  // namespace forcedist
