// forcedist_robot_tick_bench: the per-tick cost of a robot stack, for
// docs/performance.md.
//
//   build/bin/forcedist_robot_tick_bench [STACK] [MOTION] [--passes P]
//
// Default: examples/stacks/humanoid/double_support.yaml on the bundled
// humanoid's reaching motion (build/motions/humanoid_reaching.csv). Per row of
// the motion it times one controller tick as the library runs it: the state
// update (poses, Jacobians), inverse dynamics and the desired wrench
// (RobotBinding::apply), then the distribution and the joint-torque mapping
// (solveInstance). As the baseline, in the same process, the same stack solves
// the same desired wrenches with the poses already set: the distribution alone.
// Each is run P times (default 3) with fresh warm starts; a row's time is its
// fastest pass, and the output gives median / p99 / max µs and the ratio.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "builtins.hpp"
#include "forcedist/robot_series.hpp"
#include "forcedist/stack.hpp"
#include "forcedist/timing_stats.hpp"

using namespace forcedist;
using Clock = std::chrono::steady_clock;

namespace {

double microseconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::micro>(b - a).count();
}

void print(const char* what, const std::vector<double>& us) {
  const TimingStats t = timingStats(us);
  std::printf("  %-44s median %7.1f us   p99 %7.1f us   max %7.1f us\n", what, t.median, t.p99, t.max);
}

}  // namespace

int main(int argc, char** argv) {
  std::string stack_path = std::string(FORCEDIST_SOURCE_DIR) + "/examples/stacks/humanoid/double_support.yaml";
  std::string motion_path = std::string(FORCEDIST_BINARY_DIR) + "/motions/humanoid_reaching.csv";
  int passes = 3, positional = 0;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--passes") && i + 1 < argc) {
      passes = std::max(1, std::atoi(argv[++i]));
    } else if (!std::strcmp(argv[i], "--help")) {
      std::printf("usage: forcedist_robot_tick_bench [STACK] [MOTION] [--passes P]\n");
      return 0;
    } else {
      (positional++ == 0 ? stack_path : motion_path) = argv[i];
    }
  }
  try {
    Registries registries;
    cli::registerAllBuiltins(registries);
    const std::vector<RobotRow> rows = [&] {
      Stack probe = loadStack(stack_path, registries);
      if (!probe.robot) throw std::runtime_error(stack_path + ": the stack has no robot");
      return readRobotSeries(motion_path, *probe.robot);
    }();
    const size_t n = rows.size();
    std::vector<double> tick(n, 1e300), apply(n, 1e300), solve(n, 1e300), baseline(n, 1e300);
    std::vector<Wrench> wrenches(n);
    std::vector<std::vector<Pose>> poses(n);
    int failures = 0;
    for (int pass = 0; pass < passes; ++pass) {
      Stack stack = loadStack(stack_path, registries);  // a fresh solver: the same warm starts each pass
      Program& program = *stack.program;
      Solution solution = makeSolution(program);
      for (size_t i = 0; i < n; ++i) {
        const auto t0 = Clock::now();
        stack.binding->apply(rows[i].state, rows[i].acceleration, stack.reference_point, program);
        const auto t1 = Clock::now();
        const Status status = solveInstance(program, *stack.solver, solution);
        const auto t2 = Clock::now();
        apply[i] = std::min(apply[i], microseconds(t0, t1));
        solve[i] = std::min(solve[i], microseconds(t1, t2));
        tick[i] = std::min(tick[i], microseconds(t0, t2));
        if (pass == 0) {
          failures += isFeasible(status) ? 0 : 1;
          wrenches[i] = program.wrench();
          for (size_t c = 0; c < program.contacts().size(); ++c) poses[i].push_back(program.pose(static_cast<int>(c)));
        }
      }
      // The baseline: the same wrenches and poses, the distribution only.
      Stack plain = loadStack(stack_path, registries);
      Solution s = makeSolution(*plain.program);
      for (size_t i = 0; i < n; ++i) {
        plain.binding->apply(rows[i].state, rows[i].acceleration, plain.reference_point, *plain.program);
        const auto t0 = Clock::now();
        solveInstance(*plain.program, *plain.solver, s);
        baseline[i] = std::min(baseline[i], microseconds(t0, Clock::now()));
      }
    }
    std::printf("%s on %s: %zu ticks, %d not solved, fastest of %d passes per tick\n", stack_path.c_str(),
                motion_path.c_str(), n, failures, passes);
    print("state + inverse dynamics + wrench (apply)", apply);
    print("distribution + joint torques (solveInstance)", solve);
    print("whole tick", tick);
    print("baseline: the distribution alone, same instances", baseline);
    std::printf("  ratio of medians, whole tick / baseline: %.2f\n",
                timingStats(tick).median / std::max(1e-9, timingStats(baseline).median));
    return failures ? 1 : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}
