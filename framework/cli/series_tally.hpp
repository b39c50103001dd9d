#pragma once
// What a solved series adds up to: statuses, solve times, iterations, the
// worst wrench residual; the summary lines `solve` prints and its exit code.
// Its memory does not grow with the series.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "forcedist/solution.hpp"

namespace forcedist::cli {

constexpr int kExitOk = 0, kExitInternal = 1, kExitBadInput = 2;

/// Order statistics in memory that does not grow with the samples: values
/// binned on a log scale kWidth wide from kFloor up (a quantile is its bin's
/// geometric middle, within half a bin of the true one), the maximum exact.
class LogHistogram {
 public:
  static constexpr double kFloor = 1e-3, kWidth = 0.01;
  static constexpr int kBins = 3000;  ///< up to kFloor · 1.01^3000 ≈ 1e10

  LogHistogram() : bins_(kBins, 0) {}
  void add(double v) {
    ++count_;
    max_ = count_ == 1 ? v : std::max(max_, v);
    const int bin = v <= kFloor ? 0 : 1 + static_cast<int>(std::log(v / kFloor) / std::log1p(kWidth));
    ++bins_[static_cast<size_t>(std::min(bin, kBins - 1))];
  }
  size_t count() const { return count_; }
  double max() const { return max_; }
  /// The nearest-rank p-quantile (as timingStats), 0 without samples.
  double quantile(double p) const {
    if (count_ == 0) return 0;
    const size_t rank = std::min(count_ - 1, static_cast<size_t>(p * static_cast<double>(count_ - 1) + 0.5)) + 1;
    size_t seen = 0;
    for (int b = 0; b < kBins; ++b) {
      seen += bins_[static_cast<size_t>(b)];
      if (seen >= rank) return b == 0 ? kFloor : std::min(max_, kFloor * std::pow(1 + kWidth, b - 0.5));
    }
    return max_;
  }

 private:
  std::vector<size_t> bins_;
  size_t count_ = 0;
  double max_ = 0;
};

struct SeriesTally {
  std::map<Status, int> counts;
  int rows = 0, bad_rows = 0;
  LogHistogram times, iterations;  ///< of the solved rows: µs, and iterations
  double worst_residual = 0;

  void addBadRow() {
    ++rows;
    ++bad_rows;
    ++counts[Status::invalid_input];
  }
  void add(Status status, const Solution& solution) {
    ++rows;
    ++counts[status];
    if (status == Status::invalid_input) ++bad_rows;
    if (!isFeasible(status)) return;
    times.add(solution.solve_us);
    iterations.add(solution.iterations);
    worst_residual = std::max(worst_residual, solution.wrench_residual);
  }
  /// "N rows: a optimal, b infeasible (solver)"
  std::string statusLine(const std::string& solver) const {
    std::string line = std::to_string(rows) + " rows:";
    const char* separator = " ";
    for (const auto& [status, count] : counts) {
      line += separator + std::to_string(count) + ' ' + toString(status);
      separator = ", ";
    }
    return line + " (" + solver + ")";
  }
  std::string timingLine() const {
    char line[256];
    std::snprintf(line, sizeof line,
                  "solve time: median %.1f us, p99 %.1f us, max %.1f us; iterations: median %.0f, max "
                  "%.0f; worst wrench residual %.1e",
                  times.quantile(0.5), times.quantile(0.99), times.max(), iterations.quantile(0.5), iterations.max(),
                  worst_residual);
    return line;
  }
  /// 1 for solver failures, 2 for rows outside what the stack answers (bad
  /// input, infeasible, beyond the solver's assumptions), else 0.
  int exitCode() const {
    for (const auto& [status, count] : counts)
      if (status == Status::numerical_error || status == Status::max_iterations) return kExitInternal;
    if (bad_rows > 0 || counts.count(Status::infeasible) || counts.count(Status::not_applicable)) return kExitBadInput;
    return kExitOk;
  }
};

}  // namespace forcedist::cli
