#pragma once
// What a solved series adds up to: statuses, solve times, iterations, the
// worst wrench residual; the summary lines `solve` prints and its exit code.
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "forcedist/solution.hpp"
#include "forcedist/timing_stats.hpp"

namespace forcedist::cli {

constexpr int kExitOk = 0, kExitInternal = 1, kExitBadInput = 2;

struct SeriesTally {
  std::map<Status, int> counts;
  int rows = 0, bad_rows = 0;
  std::vector<double> times, iterations;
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
    times.push_back(solution.solve_us);
    iterations.push_back(solution.iterations);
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
    const TimingStats t = timingStats(times), it = timingStats(iterations);
    char line[256];
    std::snprintf(line, sizeof line,
                  "solve time: median %.1f us, p99 %.1f us, max %.1f us; iterations: median %.0f, max "
                  "%.0f; worst wrench residual %.1e",
                  t.median, t.p99, t.max, it.median, it.max, worst_residual);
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
