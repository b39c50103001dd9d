// The `forcedist` command: solve | compare | export | check | plugins | simulate | serve.

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>

#include "builtins.hpp"
#include "compare.hpp"
#include "conformance.hpp"
#include "cop_plot.hpp"
#include "export.hpp"
#include "progress_bar.hpp"
#include "output_file.hpp"
#include "serve.hpp"
#include "series_input.hpp"
#include "series_tally.hpp"
#include "simulate.hpp"
#include "solve_many.hpp"
#include "forcedist/activity_series.hpp"
#include "forcedist/error.hpp"
#include "forcedist/plugin_loader.hpp"
#include "forcedist/robot_series.hpp"
#include "forcedist/series_summary.hpp"
#include "forcedist/solution_writer.hpp"
#include "forcedist/stack.hpp"
#include "forcedist/timing_stats.hpp"
#include "forcedist/transports/dds_client.hpp"
#include "forcedist/wrench_series.hpp"

namespace forcedist::cli {
namespace {

struct SolveOptions {
  std::string config, wrenches, motion, out, format, plot;
  bool quiet = false;
  bool publish = false;
  double publish_wait_s = 5;
  DdsOptions dds;
};

int runSolve(const SolveOptions& opt) {
  Registries registries;
  registerAllBuiltins(registries);
  Stack stack = loadStack(opt.config, registries);
  Program& program = *stack.program;
  SeriesInput input(stack, opt.config, opt.wrenches, opt.motion);
  const std::string& series_path = input.path();

  OutputFormat format = OutputFormat::jsonl;
  if (!opt.format.empty())
    format = parseOutputFormat(opt.format);
  else if (opt.out.size() > 4 && opt.out.compare(opt.out.size() - 4, 4, ".csv") == 0)
    format = OutputFormat::csv;
  const std::vector<std::string> inputs = {opt.config, series_path};
  OutputFile solutions(opt.out, inputs, true);
  OutputFile plot(opt.plot, inputs);  // opened now: a bad path fails before the run, not after it
  std::ostream& out = solutions.stream();
  auto writer = makeSolutionWriter(format, out, program, stack.policy != Stack::Policy::fail);

  Solution solution = makeSolution(program);
  std::unique_ptr<transports::SolutionPublisher> publisher;
  if (opt.publish) {
    const transports::DdsSettings dds = opt.dds.resolve(stack);
    publisher = std::make_unique<transports::SolutionPublisher>(dds, program);
    if (!publisher->waitForSubscriber(std::chrono::milliseconds(static_cast<int>(opt.publish_wait_s * 1000))))
      std::cerr << "publishing on " << dds.solutionTopic() << " with no subscriber yet\n";
  }
  SeriesTally tally;
  SeriesSummary summary(program);  // the smallest CoP margin of each polygon contact
  // Only a plot keeps something per row: without one, memory does not grow with the series.
  const bool tracing = plot.enabled();
  SeriesTrace trace;
  trace.cop.resize(program.contacts().size());
  trace.normal_force.resize(program.contacts().size());
  auto traceRow = [&](double t, bool solved) {
    if (!tracing) return;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    trace.t.push_back(t);
    for (size_t c = 0; c < program.contacts().size(); ++c) {
      trace.cop[c].push_back(solved ? solution.contacts[c].cop : Vector2d::Constant(nan));
      trace.normal_force[c].push_back(solved ? solution.contacts[c].normal_force : nan);
    }
  };
  constexpr size_t kProgressSteps = 1000;  // the bar follows the bytes read
  ProgressBar progress(kProgressSteps);
  std::map<std::string, int> messages;  // status and reason → rows
  constexpr int kMessagesPerReason = 3;

  solveSeries(stack, input, solution, [&](const SeriesRow& row) {
    if (!row.error.empty()) {
      std::cerr << series_path << ':' << row.error << '\n';
      writer->writeBadRow(row.t, row.line, row.error);
      tally.addBadRow();
    } else {
      tally.add(row.status, solution);
      writer->write(row.t, row.line, solution);
      if (publisher) publisher->publish(solution, row.index, static_cast<std::int64_t>(std::llround(row.t * 1e9)));
      if (row.status != Status::optimal && !opt.quiet) {
        // The first few rows of each status and reason in full; the rest counted at the end.
        const std::string what = std::string(toString(row.status)) +
                                 (solution.reason && *solution.reason ? std::string(": ") + solution.reason : "");
        if (++messages[what] <= kMessagesPerReason)
          std::cerr << series_path << ":line " << row.line << ": t=" << row.t << ": " << what << '\n';
      }
      summary.add(solution);
    }
    traceRow(row.t, row.error.empty() && isFeasible(row.status));
    if (progress.enabled()) progress.update(static_cast<size_t>(input.progress() * (kProgressSteps - 1)));
  });
  progress.update(kProgressSteps);

  writer.reset();  // a format's closing text, if any, goes out before the check
  solutions.finish();
  if (plot.enabled()) {
    plot.stream() << copPlotSvg(program, trace, opt.config + " — " + series_path);
    plot.finish();
  }

  // Summary on stderr, so that stdout stays the solution stream.
  for (const auto& [what, count] : messages)
    if (count > kMessagesPerReason)
      std::cerr << series_path << ": " << count - kMessagesPerReason << " more rows: " << what << '\n';
  std::cerr << tally.statusLine(stack.solver_type) << '\n' << tally.timingLine() << '\n';
  std::string margins;
  const std::vector<ContactSummary> contacts = summary.contacts();
  for (size_t c = 0; c < contacts.size(); ++c)
    if (std::isfinite(contacts[c].min_margin))
      margins += (margins.empty() ? " " : ", ") + program.contacts()[c].name() + " " +
                 millimetres(contacts[c].min_margin) + " mm";
  if (!margins.empty()) std::cerr << "minimum CoP margin:" << margins << '\n';
  if (!opt.out.empty()) std::cerr << "solutions: " << opt.out << '\n';
  if (!opt.plot.empty()) std::cerr << "plot: " << opt.plot << '\n';

  return tally.exitCode();
}

int runCheck(const std::string& config) {
  Registries registries;
  registerAllBuiltins(registries);
  const Stack stack = loadStack(config, registries, LoadStage::checked);
  std::cout << config << ": ok\n" << stack.description;
  std::cout << "reference_point: [" << stack.reference_point.transpose() << "]\n";
  if (!stack.wrenches_path.empty()) {
    const auto rows = readWrenchSeries(stack.wrenches_path, stack.reference_point);
    int bad = 0;
    for (const WrenchRow& row : rows)
      if (!row.error.empty()) {
        ++bad;
        std::cout << stack.wrenches_path << ':' << row.error << '\n';
      }
    std::cout << "wrenches: " << stack.wrenches_path << " (" << rows.size() << " rows, " << bad
              << " unreadable)\n";
    if (bad) return kExitBadInput;
  }
  if (!stack.motion_path.empty()) {
    const auto rows = readRobotSeries(stack.motion_path, *stack.robot);
    int bad = 0;
    for (const RobotRow& row : rows)
      if (!row.error.empty()) {
        ++bad;
        std::cout << stack.motion_path << ':' << row.error << '\n';
      }
    std::cout << "motion: " << stack.motion_path << " (" << rows.size() << " rows, " << bad << " unreadable)\n";
    if (bad) return kExitBadInput;
  }
  return kExitOk;
}

void printParams(const std::vector<ParamSpec>& specs) {
  for (const ParamSpec& spec : specs) {
    char line[512];
    std::snprintf(line, sizeof line, "    %-18s %-16s %-12s %s\n", spec.name.c_str(),
                  toString(spec.type), spec.defaultText().c_str(), spec.doc.c_str());
    std::cout << line;
  }
}

template <class Registry>
void printKind(const Registry& registry) {
  for (const std::string& name : registry.names()) {
    const auto& info = registry.get(name);
    std::cout << "  " << name << " — " << info.doc;
    if (info.origin != "built-in") std::cout << " [" << info.origin << "]";
    std::cout << '\n';
    printParams(info.params);
  }
}

int runPlugins(const std::vector<std::string>& libraries) {
  Registries registries;
  registerAllBuiltins(registries);
  for (const std::string& library : libraries) {
    try {
      loadPlugin(library, registries);
    } catch (const std::exception& e) {  // a bad library is bad input here as in a config's plugins:
      throw ConfigError(std::string("--load: ") + e.what());
    }
  }
  std::cout << "contact models (every contact also takes):\n";
  printParams(commonContactParams());
  std::cout << "  friction_model as a map (`friction_model: pyramid` takes these defaults):\n";
  printParams(frictionModelParams());
  printKind(registries.contacts);
  std::cout << "\nobjective terms (every term also takes):\n";
  printParams(commonTermParams());
  printKind(registries.objectives);
  std::cout << "\nsolvers:\n";
  printKind(registries.solvers);
  std::cout << "\nrobot models (`robot:`; every robot also takes):\n";
  printParams(commonRobotParams());
  printKind(registries.robots);
  std::cout << "\nDDS (`dds:`, for serve and solve --publish; command-line options override it):\n";
  printParams(commonDdsParams());
  std::cout << "\nwhen the wrench cannot be met (`infeasibility:`):\n";
  printParams(commonInfeasibilityParams());
  return kExitOk;
}

}  // namespace
}  // namespace forcedist::cli

int main(int argc, char** argv) {
  using namespace forcedist::cli;
  CLI::App app{"forcedist: distribute a desired net contact wrench over robot contacts"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "forcedist 0.1.0");

  SolveOptions solve;
  auto* solve_cmd = app.add_subcommand(
      "solve", "solve a wrench series (or, with `robot:`, a motion series) with a stack config");
  solve_cmd->add_option("config", solve.config, "stack config (YAML)")->required()->check(CLI::ExistingFile);
  std::vector<std::string> solve_wrenches, solve_motions;
  solve_cmd->add_option("--wrenches", solve_wrenches,
                        "wrench series CSV (default: the config's `wrenches:`); several: each to --out-dir")
      ->check(CLI::ExistingFile);
  solve_cmd->add_option("--motion", solve_motions,
                        "robot motion series CSV, for a stack with `robot:` (default: the config's `motion:`); several: "
                        "each to --out-dir")
      ->check(CLI::ExistingFile);
  solve_cmd->add_option("--out", solve.out, "solutions file (default: stdout)");
  std::string solve_out_dir;
  int solve_jobs = 0;
  solve_cmd->add_option("--out-dir", solve_out_dir,
                        "with several series: the directory each one's solutions go to, as <series name>.jsonl (or .csv)");
  solve_cmd->add_option("--jobs", solve_jobs, "with several series: how many to solve at once (default: one per core)")
      ->check(CLI::PositiveNumber);
  solve_cmd->add_option("--format", solve.format, "jsonl or csv (default: from --out's extension, else jsonl)")
      ->check(CLI::IsMember({"jsonl", "csv"}));
  solve_cmd->add_option("--plot", solve.plot, "write an SVG of each polygon's CoP trace and the normal forces");
  solve_cmd->add_flag("--quiet", solve.quiet, "do not report each non-optimal row on stderr");
  solve_cmd->add_flag("--publish", solve.publish, "also publish every solution on the DDS solution topic (docs/dds.md)");
  solve_cmd->add_option("--publish-wait", solve.publish_wait_s, "seconds to wait for a subscriber before the first row")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  solve.dds.addTo(*solve_cmd);

  CompareOptions compare;
  auto* compare_cmd = app.add_subcommand(
      "compare", "solve one wrench series with several stacks; print a table of CoP margins and ankle effort "
                 "(relative to the first stack, paper fig. 9) and one comparing them as formulations (size, "
                 "solve times, effort, CoP distances: paper Table 1); plot the CoPs side by side");
  compare_cmd->add_option("configs", compare.configs, "stack configs (YAML), the first is the baseline")
      ->required()
      ->check(CLI::ExistingFile);
  compare_cmd->add_option("--labels", compare.labels, "one label per config (default: the file names)")
      ->delimiter(',');
  compare_cmd->add_option("--wrenches", compare.wrenches, "wrench series CSV (default: the first config's `wrenches:`)")
      ->check(CLI::ExistingFile);
  compare_cmd->add_option("--plot", compare.plot, "write an SVG: one top view of the CoPs per stack, and the table");
  compare_cmd->add_option("--table", compare.table, "also write the table to this Markdown file");

  ExportOptions export_options;
  auto* export_cmd = app.add_subcommand(
      "export", "write every instance of a series as a standard conic QP (CVXOPT's coneqp form, JSON Lines), "
                "with forcedist's answer beside it, to run another solver on the same instances (docs/export.md)");
  export_cmd->add_option("config", export_options.config, "stack config (YAML)")->required()->check(CLI::ExistingFile);
  export_cmd->add_option("--wrenches", export_options.wrenches, "wrench series CSV (default: the config's `wrenches:`)")
      ->check(CLI::ExistingFile);
  export_cmd->add_option("--motion", export_options.motion, "motion series CSV, for a stack with `robot:`")
      ->check(CLI::ExistingFile);
  export_cmd->add_option("--out", export_options.out, "output file (default: stdout)");

  std::string check_config;
  auto* check_cmd = app.add_subcommand("check", "validate a stack config and print the composed stack");
  check_cmd->add_option("config", check_config, "stack config (YAML)")->required()->check(CLI::ExistingFile);

  SimulateOptions simulate;
  auto* simulate_cmd = app.add_subcommand(
      "simulate", "run a scenario in DART: track its motion with the stack's distribution and check the measured "
                  "contact forces against the plan (exit 0 pass, 3 a criterion failed)");
  simulate_cmd->add_option("scenario", simulate.scenario, "scenario (YAML)")->required()->check(CLI::ExistingFile);
  simulate_cmd->add_option("--log", simulate.log, "write a JSONL record every log_interval (planned and measured)");
  simulate_cmd->add_option("--plot", simulate.plot, "write an SVG of planned and measured normal force per contact");
  simulate_cmd->add_option("--duration", simulate.duration, "simulated seconds (default: the scenario's)")
      ->check(CLI::NonNegativeNumber);

  std::string serve_config;
  DdsOptions serve_dds;
  auto* serve_cmd = app.add_subcommand(
      "serve", "answer DDS requests with the stack's solutions, one per request, until SIGINT/SIGTERM "
               "(docs/dds.md)");
  serve_cmd->add_option("config", serve_config, "stack config (YAML)")->required()->check(CLI::ExistingFile);
  serve_dds.addTo(*serve_cmd);

  std::vector<std::string> libraries;
  auto* plugins_cmd = app.add_subcommand("plugins", "list registered plugins and their parameters");
  plugins_cmd->add_option("--load", libraries, "also load these plugin libraries")->check(CLI::ExistingFile);

  ConformanceCliOptions conformance;
  auto* conformance_cmd = app.add_subcommand(
      "conformance", "check every registered plugin (and those loaded) against the conformance kit: derivatives, "
                     "declared convexity, wrench rows, solver answers and certificates (docs/plugins.md)");
  conformance_cmd->add_option("--load", conformance.libraries, "also load these plugin libraries")
      ->check(CLI::ExistingFile);
  conformance_cmd->add_option("--only", conformance.only, "check only the plugins of these names");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitBadInput;
  }
  try {
    if (*solve_cmd) {
      if (!solve_wrenches.empty() && !solve_motions.empty())
        throw forcedist::ConfigError("give wrench series (--wrenches) or motion series (--motion), not both");
      const std::vector<std::string>& series = solve_motions.empty() ? solve_wrenches : solve_motions;
      if (series.size() <= 1) {
        if (!solve_out_dir.empty()) throw forcedist::ConfigError("--out-dir is for several series; give --out for one");
        if (!solve_wrenches.empty()) solve.wrenches = solve_wrenches.front();
        if (!solve_motions.empty()) solve.motion = solve_motions.front();
        return runSolve(solve);
      }
      if (solve_out_dir.empty()) throw forcedist::ConfigError("several series need --out-dir (one solutions file each)");
      if (!solve.out.empty() || !solve.plot.empty() || solve.publish)
        throw forcedist::ConfigError("--out, --plot and --publish take one series; with several, each goes to --out-dir");
      return runSolveMany({solve.config, series, !solve_motions.empty(), solve_out_dir, solve.format, solve_jobs});
    }
    if (*compare_cmd) return runCompare(compare);
    if (*check_cmd) return runCheck(check_config);
    if (*export_cmd) return runExport(export_options);
    if (*simulate_cmd) return runSimulate(simulate);
    if (*serve_cmd) return runServe(serve_config, serve_dds);
    if (*plugins_cmd) return runPlugins(libraries);
    if (*conformance_cmd) return runConformance(conformance);
  } catch (const forcedist::ConfigError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return kExitBadInput;
  } catch (const OutputError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return kExitInternal;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << '\n';
    return kExitInternal;
  }
  return kExitInternal;
}
