#pragma once
// `forcedist simulate`: the scenario's robot in a DART world, controlled at the
// scenario's rate by tracker → τ̃ → force distribution → τ_a, and DART's
// contact solver's forces compared with the plan.
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "forcedist/simulation/scenario.hpp"

namespace forcedist::simulation {

/// One pass criterion: its value over the run against its threshold.
struct CriterionResult {
  std::string name;    ///< e.g. "left_foot.normal_force_rms"
  double value = 0;
  double threshold = 0;
  std::string unit;
  bool passed = false;
};

/// Per contact, one sample per tick (after the step): planned and measured.
struct ContactTrace {
  std::vector<double> planned_normal, measured_normal;  ///< N
};

struct SimulationResult {
  bool completed = false;      ///< ran its whole duration (false: diverged, fell, failed to start)
  std::string failure;         ///< why it stopped early, or empty
  double simulated_time = 0;   ///< s
  double wall_time = 0;        ///< s
  int ticks = 0;
  int unsolved_ticks = 0;      ///< ticks whose distribution was not feasible (the last torques held)
  std::vector<CriterionResult> criteria;
  std::vector<double> t;       ///< s, one per tick
  std::vector<ContactTrace> contacts;  ///< per stack contact
  double tick_us_median = 0, tick_us_max = 0;  ///< the controller's work per tick (state → torques)
  bool passed() const;
};

/// Runs the scenario. `log` (optional) receives a JSONL record every
/// scenario.log_interval; `progress` (optional) is called with the simulated
/// time now and then. Throws ConfigError when the robot cannot be placed at
/// the contacts' start poses; never for what happens during the run: a
/// diverging or falling robot ends the run as a failed result with its reason.
SimulationResult simulate(Scenario& scenario, std::ostream* log,
                          const std::function<void(double)>& progress = nullptr);

/// An SVG of planned against measured normal force per contact over time.
std::string normalForcePlotSvg(const Scenario& scenario, const SimulationResult& result);

}  // namespace forcedist::simulation
