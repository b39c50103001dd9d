#include "compare.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <iostream>
#include <map>

#include "builtins.hpp"
#include "cop_plot.hpp"
#include "forcedist/error.hpp"
#include "forcedist/series_summary.hpp"
#include "forcedist/stack.hpp"
#include "forcedist/timing_stats.hpp"
#include "forcedist/wrench_series.hpp"

namespace forcedist::cli {
namespace {

std::string stem(const std::string& path) {
  const auto slash = path.find_last_of('/');
  std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const auto dot = name.rfind('.');
  return dot == std::string::npos ? name : name.substr(0, dot);
}

std::string percentChange(double value, double baseline) {
  if (!std::isfinite(value) || !std::isfinite(baseline) || baseline <= 0) return "–";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%+.1f %%", 100.0 * (value / baseline - 1.0));
  return buf;
}

struct Run {
  std::string label;
  Stack stack;
  ComparisonPanel panel;
  std::vector<ContactSummary> contacts;
  double total_effort = 0;
  std::map<Status, int> counts;
  double median_us = 0;
};

}  // namespace

std::string millimetres(double metres) {
  if (!std::isfinite(metres)) return "–";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", std::abs(metres) < 5e-5 ? 0.0 : 1e3 * metres);
  return buf;
}

int runCompare(const CompareOptions& opt) {
  if (!opt.labels.empty() && opt.labels.size() != opt.configs.size())
    throw ConfigError("--labels: " + std::to_string(opt.labels.size()) + " labels for " +
                      std::to_string(opt.configs.size()) + " configs");
  std::vector<Run> runs;
  std::string series_path = opt.wrenches;
  for (size_t k = 0; k < opt.configs.size(); ++k) {
    Registries registries;
    registerAllBuiltins(registries);
    Run run;
    run.label = opt.labels.empty() ? stem(opt.configs[k]) : opt.labels[k];
    run.stack = loadStack(opt.configs[k], registries);
    if (series_path.empty()) series_path = run.stack.wrenches_path;
    if (series_path.empty())
      throw ConfigError(opt.configs[k] + ": no wrench series: give --wrenches CSV or `wrenches:` in the config");
    const std::vector<WrenchRow> rows = readWrenchSeries(series_path, run.stack.reference_point);

    Program& program = *run.stack.program;
    Solution solution = makeSolution(program);
    SeriesSummary summary(program);
    std::vector<double> times;
    run.panel.title = run.label;
    run.panel.program = &program;
    run.panel.cop_world.resize(program.contacts().size());
    for (const WrenchRow& row : rows) {
      if (!row.error.empty()) {
        ++run.counts[Status::invalid_input];
        continue;
      }
      program.setWrench(row.wrench);
      const Status status = solveInstance(program, *run.stack.solver, solution);
      ++run.counts[status];
      summary.add(solution);
      if (!isFeasible(status)) continue;
      times.push_back(solution.solve_us);
      for (size_t c = 0; c < program.contacts().size(); ++c) {
        const Vector2d& cop = solution.contacts[c].cop;
        if (cop.allFinite())
          run.panel.cop_world[c].push_back(program.pose(static_cast<int>(c)).toWorld(Vector3d(cop.x(), cop.y(), 0)));
      }
    }
    run.contacts = summary.contacts();
    run.total_effort = summary.meanTotalEffort();
    run.median_us = timingStats(times).median;
    runs.push_back(std::move(run));
  }

  // The table: one row per stack and polygon contact.
  std::string table = "| stack | contact | mean CoP margin (mm) | min CoP margin (mm) | mean ankle effort (N²m²) | "
                      "vs " + runs.front().label + " | statuses | median solve (µs) |\n"
                      "|---|---|---:|---:|---:|---:|---|---:|\n";
  char line[512];
  for (const Run& run : runs) {
    std::string statuses;
    for (const auto& [status, count] : run.counts)
      statuses += (statuses.empty() ? "" : ", ") + std::to_string(count) + " " + toString(status);
    const Program& program = *run.stack.program;
    const Program& baseline = *runs.front().stack.program;
    for (size_t c = 0; c < program.contacts().size(); ++c) {
      if (!program.contacts()[c].polygon()) continue;
      const ContactSummary& s = run.contacts[c];
      // The baseline's contact of the same name (stacks may differ in their contacts).
      double baseline_effort = std::numeric_limits<double>::quiet_NaN();
      for (size_t b = 0; b < baseline.contacts().size(); ++b)
        if (baseline.contacts()[b].name() == program.contacts()[c].name())
          baseline_effort = runs.front().contacts[b].mean_effort;
      std::snprintf(line, sizeof line, "| %s | %s | %s | %s | %.1f | %s | %s | %.1f |\n", run.label.c_str(),
                    program.contacts()[c].name().c_str(), millimetres(s.mean_margin).c_str(),
                    millimetres(s.min_margin).c_str(), s.mean_effort,
                    percentChange(s.mean_effort, baseline_effort).c_str(), statuses.c_str(),
                    run.median_us);
      table += line;
    }
    std::snprintf(line, sizeof line, "| %s | all | | | %.1f | %s | | |\n", run.label.c_str(), run.total_effort,
                  percentChange(run.total_effort, runs.front().total_effort).c_str());
    table += line;
  }
  std::cout << table;
  if (!opt.table.empty()) {
    std::ofstream out(opt.table);
    if (!out) throw ConfigError(opt.table + ": cannot open for writing");
    out << "Series: `" << series_path << "`\n\n" << table;
  }
  if (!opt.plot.empty()) {
    std::vector<ComparisonPanel> panels;
    for (const Run& run : runs) panels.push_back(run.panel);
    std::ofstream svg(opt.plot);
    if (!svg) throw ConfigError(opt.plot + ": cannot open for writing");
    svg << comparisonSvg(panels, table, "CoPs on " + series_path);
    std::cerr << "plot: " << opt.plot << '\n';
  }

  for (const Run& run : runs)
    for (const auto& [status, count] : run.counts)
      if (status == Status::numerical_error || status == Status::max_iterations) return 1;
  return 0;
}

}  // namespace forcedist::cli
