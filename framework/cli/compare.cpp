#include "compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <iostream>
#include <map>

#include "builtins.hpp"
#include "output_file.hpp"
#include "series_input.hpp"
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
  std::vector<double> times, iterations;  // of the answered (feasible) rows
  std::vector<std::vector<Vector3d>> cop_rows;  // [row][contact], world; NaN where unanswered or unloaded
  std::vector<double> effort_rows;              // total ankle effort per row; NaN where unanswered
};

Vector3d nanPoint() { return Vector3d::Constant(std::numeric_limits<double>::quiet_NaN()); }

// The paper's observation (§3.5, fig. 8): optima lie near the lines through the
// ankles perpendicular to the line between them. Distance of `cop` (world, in
// the horizontal plane) from contact c's line; NaN unless two contacts with effort points.
double perpendicularDistance(const Program& program, int c, const Vector3d& cop) {
  Vector2d a0, a1;
  if (!groundAnkles(program, a0, a1)) return std::numeric_limits<double>::quiet_NaN();
  const Vector2d axis = (a0 - a1).normalized();
  return std::abs((cop.head<2>() - (c == 0 ? a0 : a1)).dot(axis));
}

double mean(const std::vector<double>& v) {
  double total = 0;
  for (double x : v) total += x;
  return v.empty() ? std::numeric_limits<double>::quiet_NaN() : total / static_cast<double>(v.size());
}

// Table 1 of the paper, generalised: size of each stack's program, solve times
// and iterations over the answered rows, ankle effort, and where its CoPs are
// relative to the first stack's and to the perpendicular lines.
std::string formulationTable(const std::vector<Run>& runs) {
  std::string table = "| stack | solver | variables | constraints | answered rows | mean solve (µs) | worst solve (µs) | "
                      "mean iterations | mean ankle effort, rows every stack answered (N²m²) | CoP distance to " + runs.front().label +
                      ", mean / max (mm) | CoP distance to the perpendicular lines, mean (mm) |\n"
                      "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  const Run& first = runs.front();
  std::vector<bool> common(first.effort_rows.size(), true);
  for (const Run& run : runs)
    for (size_t row = 0; row < common.size(); ++row) common[row] = common[row] && std::isfinite(run.effort_rows[row]);
  char line[768];
  for (const Run& run : runs) {
    const Program& program = *run.stack.program;
    // 6 wrench rows, every linear row, one per friction cone.
    const size_t constraints = 6 + program.equalities().size() + program.inequalities().size() +
        static_cast<size_t>(std::count_if(program.forces().begin(), program.forces().end(), [](const ForceBlock& f) { return f.cone; }));
    std::vector<double> to_first, to_lines;
    for (size_t row = 0; row < run.cop_rows.size(); ++row)
      for (size_t c = 0; c < program.contacts().size(); ++c) {
        const Vector3d& cop = run.cop_rows[row][c];
        if (!cop.allFinite()) continue;
        const double d = perpendicularDistance(program, static_cast<int>(c), cop);
        if (std::isfinite(d)) to_lines.push_back(d);
        // the first stack's contact of the same name, on the same row
        for (size_t b = 0; b < first.stack.program->contacts().size(); ++b)
          if (first.stack.program->contacts()[b].name() == program.contacts()[c].name() &&
              first.cop_rows[row][b].allFinite())
            to_first.push_back((first.cop_rows[row][b] - cop).norm());
      }
    std::vector<double> efforts;
    for (size_t row = 0; row < common.size(); ++row)
      if (common[row]) efforts.push_back(run.effort_rows[row]);
    const TimingStats t = timingStats(run.times);
    const double max_to_first = to_first.empty() ? std::numeric_limits<double>::quiet_NaN()
                                                 : *std::max_element(to_first.begin(), to_first.end());
    std::snprintf(line, sizeof line, "| %s | %s | %d | %zu | %zu of %zu | %.2f | %.1f | %.1f | %.1f | %s / %s | %s |\n",
                  run.label.c_str(), run.stack.solver_type.c_str(), program.numVariables(), constraints,
                  run.times.size(), run.cop_rows.size(), mean(run.times), t.max, mean(run.iterations),
                  mean(efforts), millimetres(mean(to_first)).c_str(), millimetres(max_to_first).c_str(),
                  millimetres(mean(to_lines)).c_str());
    table += line;
  }
  return table;
}

}  // namespace

std::string millimetres(double metres) {
  if (!std::isfinite(metres)) return "–";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", std::abs(metres) < 5e-5 ? 0.0 : 1e3 * metres);
  return buf;
}

namespace {

/// Solves the series with one stack (`series_path` empty: the stack's own
/// `wrenches:`, which then becomes the series of the stacks after it).
Run solveRun(const std::string& config, const std::string& label, std::string& series_path) {
  Registries registries;
  registerAllBuiltins(registries);
  Run run;
  run.label = label;
  run.stack = loadStack(config, registries);
  if (series_path.empty()) series_path = run.stack.wrenches_path;
  if (series_path.empty())
    throw ConfigError(config + ": no wrench series: give --wrenches CSV or `wrenches:` in the config");
  SeriesInput rows(run.stack, config, series_path, "");

  Program& program = *run.stack.program;
  Solution solution = makeSolution(program);
  SeriesSummary summary(program);
  run.panel.title = run.label;
  run.panel.program = &program;
  run.panel.cop_world.resize(program.contacts().size());
  solveSeries(run.stack, rows, solution, [&](const SeriesRow& row) {
    run.cop_rows.emplace_back(program.contacts().size(), nanPoint());
    run.effort_rows.push_back(std::numeric_limits<double>::quiet_NaN());
    ++run.counts[row.status];
    if (!row.error.empty()) return;
    summary.add(solution);
    if (!isFeasible(row.status)) return;
    run.times.push_back(solution.solve_us);
    run.iterations.push_back(solution.iterations);
    double effort = 0;
    for (size_t c = 0; c < program.contacts().size(); ++c)
      if (program.contacts()[c].effortPoint()) effort += ankleEffort(program.contacts()[c], solution.contacts[c]);
    run.effort_rows.back() = effort;
    for (size_t c = 0; c < program.contacts().size(); ++c) {
      const Vector2d& cop = solution.contacts[c].cop;
      if (!cop.allFinite()) continue;
      const Vector3d world = program.pose(static_cast<int>(c)).toWorld(Vector3d(cop.x(), cop.y(), 0));
      run.panel.cop_world[c].push_back(world);
      run.cop_rows.back()[c] = world;
    }
  });
  run.contacts = summary.contacts();
  run.total_effort = summary.meanTotalEffort();
  return run;
}

/// Paper fig. 9's comparison: one row per stack and polygon contact.
std::string marginTable(const std::vector<Run>& runs) {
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
                    timingStats(run.times).median);
      table += line;
    }
    std::snprintf(line, sizeof line, "| %s | all | | | %.1f | %s | | |\n", run.label.c_str(), run.total_effort,
                  percentChange(run.total_effort, runs.front().total_effort).c_str());
    table += line;
  }
  return table;
}

}  // namespace

int runCompare(const CompareOptions& opt) {
  if (!opt.labels.empty() && opt.labels.size() != opt.configs.size())
    throw ConfigError("--labels: " + std::to_string(opt.labels.size()) + " labels for " +
                      std::to_string(opt.configs.size()) + " configs");
  std::vector<std::string> inputs = opt.configs;
  inputs.push_back(opt.wrenches);
  OutputFile table_file(opt.table, inputs);  // opened now: a bad path fails before the runs
  OutputFile plot(opt.plot, inputs);
  std::vector<Run> runs;
  std::string series_path = opt.wrenches;
  for (size_t k = 0; k < opt.configs.size(); ++k)
    runs.push_back(solveRun(opt.configs[k], opt.labels.empty() ? stem(opt.configs[k]) : opt.labels[k], series_path));

  const std::string table = marginTable(runs) + "\n" + formulationTable(runs);
  std::cout << table;
  OutputFile console("", {}, true);  // the table went to standard output: check it got there
  console.finish();
  if (table_file.enabled()) {
    table_file.stream() << "Series: `" << series_path << "`\n\n" << table;
    table_file.finish();
  }
  if (!opt.plot.empty()) {
    std::vector<ComparisonPanel> panels;
    for (const Run& run : runs) panels.push_back(run.panel);
    plot.stream() << comparisonSvg(panels, table, "CoPs on " + series_path);
    plot.finish();
    std::cerr << "plot: " << opt.plot << '\n';
  }

  for (const Run& run : runs)
    for (const auto& [status, count] : run.counts)
      if (status == Status::numerical_error || status == Status::max_iterations) return 1;
  return 0;
}

}  // namespace forcedist::cli
