#include "export.hpp"

#include <iostream>

#include "builtins.hpp"
#include "forcedist/conic_export.hpp"
#include "forcedist/error.hpp"
#include "forcedist/solution_writer.hpp"
#include "output_file.hpp"
#include "series_input.hpp"

namespace forcedist::cli {

int runExport(const ExportOptions& opt) {
  Registries registries;
  registerAllBuiltins(registries);
  Stack stack = loadStack(opt.config, registries);
  Program& program = *stack.program;
  if (const std::string why = whyNotConic(program); !why.empty())
    throw ConfigError(opt.config + ": cannot export this stack: " + why);
  // A switching stack solves each instance with the program of its phases.
  if (stack.switching)
    throw ConfigError(opt.config + ": cannot export a stack with switchable or managed contacts (each phase is its own program)");
  SeriesInput input(stack, opt.config, opt.wrenches, opt.motion);
  OutputFile file(opt.out, {opt.config, input.path()}, true);
  std::ostream& out = file.stream();
  writeConicHeader(out, program, opt.config);
  Program::Workspace workspace = program.makeWorkspace();
  Solution solution = makeSolution(program);
  int bad_rows = 0, written = 0;
  // Solved as `solve` does, so that a term that reads the previous answer
  // (force_rate) sees the same one; the answer goes beside the instance.
  std::string instance;
  solveSeries(
      stack, input, solution,
      [&](const SeriesRow& row) {
        if (!row.error.empty()) {
          std::cerr << input.path() << ':' << row.error << '\n';
          ++bad_rows;
          return;
        }
        out << "{\"t\":" << exactNumber(row.t) << ",\"line\":" << row.line << ',' << instance
            << ",\"forcedist\":{\"status\":\"" << toString(row.status) << "\",\"objective\":"
            << (isFeasible(row.status) ? exactNumber(solution.objective) : std::string("null")) << ",\"x\":[";
        for (int k = 0; k < program.numVariables(); ++k) out << (k ? "," : "") << exactNumber(solution.x[k]);
        out << "]}}\n";
        ++written;
      },
      [&] { instance = conicInstanceMembers(program, workspace); });
  file.finish();
  std::cerr << written << " instances exported";
  if (bad_rows) std::cerr << ", " << bad_rows << " bad rows skipped";
  std::cerr << (opt.out.empty() ? "" : ": " + opt.out) << '\n';
  return bad_rows ? 2 : 0;
}

}  // namespace forcedist::cli
