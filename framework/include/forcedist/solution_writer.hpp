#pragma once
#include <iosfwd>
#include <memory>
#include <string>

#include "forcedist/solution.hpp"

namespace forcedist {

/// Writes one record per wrench row; flushes each so nothing written is lost
/// if a later row or the process fails.
class SolutionWriter {
 public:
  virtual ~SolutionWriter() = default;
  virtual void write(double t, int line, const Solution& solution) = 0;
  /// A row that never reached the solver (unreadable line).
  virtual void writeBadRow(double t, int line, const std::string& error) = 0;
};

/// v with every digit a double holds (%.17g), "null" when not finite: the
/// JSON of a number that must read back exactly (certificates, exports).
std::string exactNumber(double v);

enum class OutputFormat { jsonl, csv };
OutputFormat parseOutputFormat(const std::string& name);  ///< throws std::invalid_argument
/// `fallbacks`: the stack has an infeasibility policy (CSV then gains its
/// columns; JSONL writes a fallback wherever a solution has one).
std::unique_ptr<SolutionWriter> makeSolutionWriter(OutputFormat format, std::ostream& out,
                                                   const Program& program, bool fallbacks = false);

}  // namespace forcedist
