#pragma once
// `forcedist compare`: several stacks on one wrench series, side by side —
// the paper's figure 9 (CoP traces with and without CoP-margin penalties)
// and its table (CoP margins, ankle effort relative to the first stack).
#include <string>
#include <vector>

namespace forcedist::cli {

struct CompareOptions {
  std::vector<std::string> configs;
  std::vector<std::string> labels;  ///< one per config (default: the file names)
  std::string wrenches;             ///< default: the first config's `wrenches:`
  std::string plot, table;          ///< SVG and Markdown outputs (optional)
};

/// Prints the Markdown table on stdout; returns the exit code.
int runCompare(const CompareOptions& options);

/// A CoP margin in mm, "%.1f" (rounding noise under 0.05 mm shown as 0.0; "–" when not finite).
std::string millimetres(double metres);

}  // namespace forcedist::cli
