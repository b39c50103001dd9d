#pragma once
// `forcedist simulate`: a scenario's DART verification run, its criteria
// table, a JSONL log and an SVG of planned against measured normal forces.
#include <string>

namespace forcedist::cli {

struct SimulateOptions {
  std::string scenario;
  std::string log, plot;  ///< JSONL and SVG outputs (optional)
  double duration = -1;   ///< s; < 0: the scenario's own
};

/// Exit code: 0 every criterion passed, 3 a criterion failed or the run ended
/// early (diverged, fell), 2 bad input.
int runSimulate(const SimulateOptions& options);

}  // namespace forcedist::cli
