#include "simulate.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "builtins.hpp"
#include "output_file.hpp"
#include "progress_bar.hpp"
#include "forcedist/error.hpp"
#include "forcedist/simulation/simulation.hpp"

namespace forcedist::cli {

int runSimulate(const SimulateOptions& opt) {
  constexpr int kExitOk = 0, kExitFailedCriterion = 3;
  Registries registries;
  registerAllBuiltins(registries);
  simulation::Scenario scenario = simulation::loadScenario(opt.scenario, registries);
  if (opt.duration >= 0) scenario.duration = opt.duration;
  const std::vector<std::string> inputs = {opt.scenario};
  OutputFile log(opt.log, inputs);
  OutputFile svg(opt.plot, inputs);
  // One tick of the bar per control step.
  const auto steps = static_cast<size_t>(std::lround(scenario.duration / scenario.step));
  ProgressBar bar(steps);
  auto progress = [&](double t) { bar.update(static_cast<size_t>(std::lround(t / scenario.step))); };
  const simulation::SimulationResult result = simulation::simulate(scenario, log.enabled() ? &log.stream() : nullptr, progress);
  bar.update(steps);  // clears the bar, also after a run that ended early
  log.finish();
  if (svg.enabled()) {
    svg.stream() << simulation::normalForcePlotSvg(scenario, result);
    svg.finish();
  }

  char line[512];
  std::printf("%s: %.2f of %.2f s simulated in %.2f s (real-time factor %.2f); controller %.1f us median, %.1f us max per tick\n",
              opt.scenario.c_str(), result.simulated_time, scenario.duration, result.wall_time,
              result.wall_time > 0 ? result.simulated_time / result.wall_time : 0.0, result.tick_us_median,
              result.tick_us_max);
  if (!result.failure.empty()) std::printf("run ended early: %s\n", result.failure.c_str());
  for (const simulation::CriterionResult& c : result.criteria) {
    std::snprintf(line, sizeof line, "  %-4s %-34s %12.6g  (≤ %g %s)\n", c.passed ? "pass" : "FAIL", c.name.c_str(),
                  c.value, c.threshold, c.unit.c_str());
    std::fputs(line, stdout);
  }
  std::printf("%s\n", result.passed() ? "PASS" : "FAIL");
  if (!opt.log.empty()) std::printf("log: %s\n", opt.log.c_str());
  if (!opt.plot.empty()) std::printf("plot: %s\n", opt.plot.c_str());
  return result.passed() ? kExitOk : kExitFailedCriterion;
}

}  // namespace forcedist::cli
