#pragma once
// `forcedist solve STACK --wrenches A.csv B.csv … --out-dir DIR [--jobs N]`:
// many series with one stack, each on its own stack instance, N at a time.
#include <string>
#include <vector>

namespace forcedist::cli {

struct SolveManyOptions {
  std::string config;
  std::vector<std::string> series;  ///< wrench series, or motion series for a robot stack
  bool motion = false;              ///< `series` are motion series (--motion)
  std::string out_dir, format;
  int jobs = 0;                     ///< 0: one per hardware thread
};

/// Writes DIR/<series file stem>.<jsonl|csv> per series and one summary line
/// per series; the exit code is the worst of the series' (1 over 2 over 0).
int runSolveMany(const SolveManyOptions& options);

}  // namespace forcedist::cli
