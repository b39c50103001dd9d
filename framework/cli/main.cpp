// The `forcedist` command: solve | compare | export | check | plugins | simulate | serve.

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <memory>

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

OutputFormat formatOf(const SolveOptions& opt) {
  if (!opt.format.empty()) return parseOutputFormat(opt.format);
  if (opt.out.size() > 4 && opt.out.compare(opt.out.size() - 4, 4, ".csv") == 0) return OutputFormat::csv;
  return OutputFormat::jsonl;
}

/// What `solve --plot` draws, one entry per row; kept only with a plot, so
/// that without one memory does not grow with the series.
class PlotTrace {
 public:
  PlotTrace(const Program& program, bool enabled) : enabled_(enabled) {
    trace_.cop.resize(program.contacts().size());
    trace_.normal_force.resize(program.contacts().size());
  }
  void add(double t, const Solution* solved) {
    if (!enabled_) return;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    trace_.t.push_back(t);
    for (size_t c = 0; c < trace_.cop.size(); ++c) {
      trace_.cop[c].push_back(solved ? solved->contacts[c].cop : Vector2d::Constant(nan));
      trace_.normal_force[c].push_back(solved ? solved->contacts[c].normal_force : nan);
    }
  }
  const SeriesTrace& trace() const { return trace_; }

 private:
  bool enabled_;
  SeriesTrace trace_;
};

/// The first few non-optimal rows of each status and reason in full on
/// stderr; the rest counted at the end.
class RowMessages {
 public:
  RowMessages(std::string series, bool quiet) : series_(std::move(series)), quiet_(quiet) {}
  void add(const SeriesRow& row, const Solution& solution) {
    if (row.status == Status::optimal || quiet_) return;
    const std::string what = std::string(toString(row.status)) +
                             (solution.reason && *solution.reason ? std::string(": ") + solution.reason : "");
    if (++counts_[what] <= kPerReason) std::cerr << series_ << ":line " << row.line << ": t=" << row.t << ": " << what << '\n';
  }
  void printRest() const {
    for (const auto& [what, count] : counts_)
      if (count > kPerReason) std::cerr << series_ << ": " << count - kPerReason << " more rows: " << what << '\n';
  }

 private:
  static constexpr int kPerReason = 3;
  std::string series_;
  bool quiet_;
  std::map<std::string, int> counts_;  // status and reason → rows
};

std::unique_ptr<transports::SolutionPublisher> publisherFor(const SolveOptions& opt, const Stack& stack) {
  if (!opt.publish) return nullptr;
  const transports::DdsSettings dds = opt.dds.resolve(stack);
  auto publisher = std::make_unique<transports::SolutionPublisher>(dds, *stack.program);
  if (!publisher->waitForSubscriber(std::chrono::milliseconds(static_cast<int>(opt.publish_wait_s * 1000))))
    std::cerr << "publishing on " << dds.solutionTopic() << " with no subscriber yet\n";
  return publisher;
}

/// The summary on stderr (stdout stays the solution stream).
void printSolveSummary(const SolveOptions& opt, const Stack& stack, const SeriesTally& tally,
                       const SeriesSummary& summary) {
  std::cerr << tally.statusLine(stack.solver_type) << '\n' << tally.timingLine() << '\n';
  std::string margins;
  const std::vector<ContactSummary> contacts = summary.contacts();
  for (size_t c = 0; c < contacts.size(); ++c)
    if (std::isfinite(contacts[c].min_margin))
      margins += (margins.empty() ? " " : ", ") + stack.program->contacts()[c].name() + " " +
                 millimetres(contacts[c].min_margin) + " mm";
  if (!margins.empty()) std::cerr << "minimum CoP margin:" << margins << '\n';
  if (!opt.out.empty()) std::cerr << "solutions: " << opt.out << '\n';
  if (!opt.plot.empty()) std::cerr << "plot: " << opt.plot << '\n';
}

int runSolve(const SolveOptions& opt) {
  Registries registries;
  registerAllBuiltins(registries);
  Stack stack = loadStack(opt.config, registries);
  Program& program = *stack.program;
  SeriesInput input(stack, opt.config, opt.wrenches, opt.motion);
  const std::string& series_path = input.path();

  const std::vector<std::string> inputs = {opt.config, series_path};
  OutputFile solutions(opt.out, inputs, true);
  OutputFile plot(opt.plot, inputs);  // opened now: a bad path fails before the run, not after it
  auto writer = makeSolutionWriter(formatOf(opt), solutions.stream(), program, stack.policy != Stack::Policy::fail);
  Solution solution = makeSolution(program);
  const std::unique_ptr<transports::SolutionPublisher> publisher = publisherFor(opt, stack);
  SeriesTally tally;
  SeriesSummary summary(program);  // the smallest CoP margin of each polygon contact
  PlotTrace trace(program, plot.enabled());
  RowMessages messages(series_path, opt.quiet);
  constexpr size_t kProgressSteps = 1000;  // the bar follows the bytes read
  ProgressBar progress(kProgressSteps);

  solveSeries(stack, input, solution, [&](const SeriesRow& row) {
    if (!row.error.empty()) {
      std::cerr << series_path << ':' << row.error << '\n';
      writer->writeBadRow(row.t, row.line, row.error);
      tally.addBadRow();
    } else {
      tally.add(row.status, solution);
      writer->write(row.t, row.line, solution);
      if (publisher) publisher->publish(solution, row.index, static_cast<std::int64_t>(std::llround(row.t * 1e9)));
      messages.add(row, solution);
      summary.add(solution);
    }
    trace.add(row.t, row.error.empty() && isFeasible(row.status) ? &solution : nullptr);
    if (progress.enabled()) progress.update(static_cast<size_t>(input.progress() * (kProgressSteps - 1)));
  });
  progress.update(kProgressSteps);

  writer.reset();  // a format's closing text, if any, goes out before the check
  solutions.finish();
  if (plot.enabled()) {
    plot.stream() << copPlotSvg(program, trace.trace(), opt.config + " — " + series_path);
    plot.finish();
  }
  messages.printRest();
  printSolveSummary(opt, stack, tally, summary);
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

/// One subcommand: its CLI11 app and what runs it (its options live in
/// the closure, which CLI11 has bound them to).
struct Command {
  CLI::App* app;
  std::function<int()> run;
};

Command addSolve(CLI::App& app) {
  struct Options {
    SolveOptions solve;
    std::vector<std::string> wrenches, motions;
    std::string out_dir;
    int jobs = 0;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("solve", "solve a wrench series (or, with `robot:`, a motion series) with a stack config");
  cmd->add_option("config", o->solve.config, "stack config (YAML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--wrenches", o->wrenches, "wrench series CSV (default: the config's `wrenches:`); several: each to --out-dir")
      ->check(CLI::ExistingFile);
  cmd->add_option("--motion", o->motions,
                  "robot motion series CSV, for a stack with `robot:` (default: the config's `motion:`); several: "
                  "each to --out-dir")
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", o->solve.out, "solutions file (default: stdout)");
  cmd->add_option("--out-dir", o->out_dir,
                  "with several series: the directory each one's solutions go to, as <series name>.jsonl (or .csv)");
  cmd->add_option("--jobs", o->jobs, "with several series: how many to solve at once (default: one per core)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--format", o->solve.format, "jsonl or csv (default: from --out's extension, else jsonl)")
      ->check(CLI::IsMember({"jsonl", "csv"}));
  cmd->add_option("--plot", o->solve.plot, "write an SVG of each polygon's CoP trace and the normal forces");
  cmd->add_flag("--quiet", o->solve.quiet, "do not report each non-optimal row on stderr");
  cmd->add_flag("--publish", o->solve.publish, "also publish every solution on the DDS solution topic (docs/dds.md)");
  cmd->add_option("--publish-wait", o->solve.publish_wait_s, "seconds to wait for a subscriber before the first row")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  o->solve.dds.addTo(*cmd);
  return {cmd, [o] {
            SolveOptions& solve = o->solve;
            if (!o->wrenches.empty() && !o->motions.empty())
              throw ConfigError("give wrench series (--wrenches) or motion series (--motion), not both");
            const std::vector<std::string>& series = o->motions.empty() ? o->wrenches : o->motions;
            if (series.size() <= 1) {
              if (!o->out_dir.empty()) throw ConfigError("--out-dir is for several series; give --out for one");
              if (!o->wrenches.empty()) solve.wrenches = o->wrenches.front();
              if (!o->motions.empty()) solve.motion = o->motions.front();
              return runSolve(solve);
            }
            if (o->out_dir.empty()) throw ConfigError("several series need --out-dir (one solutions file each)");
            if (!solve.out.empty() || !solve.plot.empty() || solve.publish)
              throw ConfigError("--out, --plot and --publish take one series; with several, each goes to --out-dir");
            return runSolveMany({solve.config, series, !o->motions.empty(), o->out_dir, solve.format, o->jobs});
          }};
}

Command addCompare(CLI::App& app) {
  auto o = std::make_shared<CompareOptions>();
  auto* cmd = app.add_subcommand(
      "compare", "solve one wrench series with several stacks; print a table of CoP margins and ankle effort "
                 "(relative to the first stack, paper fig. 9) and one comparing them as formulations (size, "
                 "solve times, effort, CoP distances: paper Table 1); plot the CoPs side by side");
  cmd->add_option("configs", o->configs, "stack configs (YAML), the first is the baseline")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--labels", o->labels, "one label per config (default: the file names)")->delimiter(',');
  cmd->add_option("--wrenches", o->wrenches, "wrench series CSV (default: the first config's `wrenches:`)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--plot", o->plot, "write an SVG: one top view of the CoPs per stack, and the table");
  cmd->add_option("--table", o->table, "also write the table to this Markdown file");
  return {cmd, [o] { return runCompare(*o); }};
}

Command addExport(CLI::App& app) {
  auto o = std::make_shared<ExportOptions>();
  auto* cmd = app.add_subcommand(
      "export", "write every instance of a series as a standard conic QP (CVXOPT's coneqp form, JSON Lines), "
                "with forcedist's answer beside it, to run another solver on the same instances (docs/export.md)");
  cmd->add_option("config", o->config, "stack config (YAML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--wrenches", o->wrenches, "wrench series CSV (default: the config's `wrenches:`)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--motion", o->motion, "motion series CSV, for a stack with `robot:`")->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out, "output file (default: stdout)");
  return {cmd, [o] { return runExport(*o); }};
}

Command addCheck(CLI::App& app) {
  auto config = std::make_shared<std::string>();
  auto* cmd = app.add_subcommand("check", "validate a stack config and print the composed stack");
  cmd->add_option("config", *config, "stack config (YAML)")->required()->check(CLI::ExistingFile);
  return {cmd, [config] { return runCheck(*config); }};
}

Command addSimulate(CLI::App& app) {
  auto o = std::make_shared<SimulateOptions>();
  auto* cmd = app.add_subcommand(
      "simulate", "run a scenario in DART: track its motion with the stack's distribution and check the measured "
                  "contact forces against the plan (exit 0 pass, 3 a criterion failed)");
  cmd->add_option("scenario", o->scenario, "scenario (YAML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--log", o->log, "write a JSONL record every log_interval (planned and measured)");
  cmd->add_option("--plot", o->plot, "write an SVG of planned and measured normal force per contact");
  cmd->add_option("--duration", o->duration, "simulated seconds (default: the scenario's)")
      ->check(CLI::NonNegativeNumber);
  return {cmd, [o] { return runSimulate(*o); }};
}

Command addServe(CLI::App& app) {
  struct Options {
    std::string config;
    DdsOptions dds;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "serve", "answer DDS requests with the stack's solutions, one per request, until SIGINT/SIGTERM "
               "(docs/dds.md)");
  cmd->add_option("config", o->config, "stack config (YAML)")->required()->check(CLI::ExistingFile);
  o->dds.addTo(*cmd);
  return {cmd, [o] { return runServe(o->config, o->dds); }};
}

Command addPlugins(CLI::App& app) {
  auto libraries = std::make_shared<std::vector<std::string>>();
  auto* cmd = app.add_subcommand("plugins", "list registered plugins and their parameters");
  cmd->add_option("--load", *libraries, "also load these plugin libraries")->check(CLI::ExistingFile);
  return {cmd, [libraries] { return runPlugins(*libraries); }};
}

Command addConformance(CLI::App& app) {
  auto o = std::make_shared<ConformanceCliOptions>();
  auto* cmd = app.add_subcommand(
      "conformance", "check every registered plugin (and those loaded) against the conformance kit: derivatives, "
                     "declared convexity, wrench rows, solver answers and certificates (docs/plugins.md)");
  cmd->add_option("--load", o->libraries, "also load these plugin libraries")->check(CLI::ExistingFile);
  cmd->add_option("--only", o->only, "check only the plugins of these names");
  return {cmd, [o] { return runConformance(*o); }};
}

/// Runs a command; its errors become the documented exit codes.
int runGuarded(const Command& command) {
  try {
    return command.run();
  } catch (const ConfigError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return kExitBadInput;
  } catch (const OutputError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return kExitInternal;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << '\n';
    return kExitInternal;
  }
}

}  // namespace
}  // namespace forcedist::cli

int main(int argc, char** argv) {
  using namespace forcedist::cli;
  CLI::App app{"forcedist: distribute a desired net contact wrench over robot contacts"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "forcedist 0.1.0");
  const std::vector<Command> commands = {addSolve(app),    addCompare(app), addExport(app),  addCheck(app),
                                         addSimulate(app), addServe(app),   addPlugins(app), addConformance(app)};
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitBadInput;
  }
  for (const Command& command : commands)
    if (*command.app) return runGuarded(command);
  return kExitInternal;
}
