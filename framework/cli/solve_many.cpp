#include "solve_many.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <set>
#include <thread>

#include "builtins.hpp"
#include "forcedist/batch.hpp"
#include "forcedist/error.hpp"
#include "forcedist/solution_writer.hpp"
#include "output_file.hpp"
#include "series_input.hpp"
#include "series_tally.hpp"

namespace fs = std::filesystem;

namespace forcedist::cli {

int runSolveMany(const SolveManyOptions& opt) {
  auto make_stack = [&] {
    Registries registries;  // (plugins stay loaded once loaded: the stack may outlive its registries)
    registerAllBuiltins(registries);
    return loadStack(opt.config, registries);
  };
  // Built once here so that a bad config is an error before any series runs.
  const Stack probe = make_stack();
  const OutputFormat format = opt.format.empty() ? OutputFormat::jsonl : parseOutputFormat(opt.format);
  const std::string extension = format == OutputFormat::csv ? ".csv" : ".jsonl";
  std::vector<std::string> outputs;
  std::set<std::string> seen;
  for (const std::string& series : opt.series) {
    const std::string out = (fs::path(opt.out_dir) / (fs::path(series).stem().string() + extension)).string();
    if (!seen.insert(out).second)
      throw ConfigError(series + ": another series has the same file name; its output " + out + " would be overwritten");
    outputs.push_back(out);
  }
  std::error_code ec;
  fs::create_directories(opt.out_dir, ec);
  if (ec) throw ConfigError(opt.out_dir + ": cannot create the output directory: " + ec.message());

  int threads = opt.jobs > 0 ? opt.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (!probe.solver->capabilities().concurrent) {
    if (opt.jobs > 1)
      std::cerr << "note: solver " << probe.solver_type << " does not run concurrently: one series at a time\n";
    threads = 1;
  }

  std::mutex print;
  std::vector<int> codes(opt.series.size(), kExitInternal);
  const std::vector<BatchOutcome> outcomes = runBatch(opt.series.size(), threads, make_stack, [&](Stack& stack, size_t k) {
    SeriesInput input(stack, opt.config, opt.motion ? "" : opt.series[k], opt.motion ? opt.series[k] : "");
    OutputFile file(outputs[k], {opt.config, input.path()});
    auto writer = makeSolutionWriter(format, file.stream(), *stack.program, stack.policy != Stack::Policy::fail);
    Solution solution = makeSolution(*stack.program);
    SeriesTally tally;
    solveSeries(stack, input, solution, [&](const SeriesRow& row) {
      if (!row.error.empty()) {
        writer->writeBadRow(row.t, row.line, row.error);
        tally.addBadRow();
        return;
      }
      tally.add(row.status, solution);
      writer->write(row.t, row.line, solution);
    });
    writer.reset();
    file.finish();
    codes[k] = tally.exitCode();
    const std::lock_guard<std::mutex> lock(print);
    std::cerr << input.path() << ": " << tally.statusLine(stack.solver_type) << "; " << tally.timingLine() << " -> "
              << outputs[k] << '\n';
  });
  int code = kExitOk;
  for (size_t k = 0; k < outcomes.size(); ++k) {
    if (!outcomes[k].error.empty()) {
      std::cerr << "error: " << opt.series[k] << ": " << outcomes[k].error << '\n';
      codes[k] = kExitBadInput;
    }
    if (codes[k] == kExitInternal || code == kExitInternal)
      code = kExitInternal;
    else
      code = std::max(code, codes[k]);
  }
  std::cerr << opt.series.size() << " series, " << threads << (threads == 1 ? " job" : " jobs") << '\n';
  return code;
}

}  // namespace forcedist::cli
