// A robot stack's distribution after setup allocates nothing: the terms'
// per-instance update (joint_torque's Jacobian map), the solve and the joint
// torques. (The state update and inverse dynamics before it run inside DART,
// which allocates there; docs/robot.md says so.)
#include <gtest/gtest.h>

#include "forcedist/robot_series.hpp"
#include "test_support.hpp"
// After every header that declares the allocation functions.
#include "allocation_counter.hpp"

using namespace forcedist;

TEST(RobotRealtime, TheDistributionOfARobotStackAllocatesNothing) {
  for (const char* name : {"double_support", "joint_torque", "hand_on_table"}) {
    SCOPED_TRACE(name);
    Registries registries = test::builtinRegistries();
    Stack stack = loadStack(test::sourcePath(std::string("examples/stacks/humanoid/") + name + ".yaml"), registries);
    const std::vector<RobotRow> rows =
        readRobotSeries(std::string(FORCEDIST_BINARY_DIR) + "/motions/humanoid_reaching.csv", *stack.robot);
    Solution solution = makeSolution(*stack.program);
    const size_t warmup = 10, n = 400;
    int solved = 0;
    for (size_t i = 0; i < warmup + n; ++i) {
      const RobotRow& row = rows[i * 7 % rows.size()];
      stack.binding->apply(row.state, row.acceleration, stack.reference_point, *stack.program);
      counting = i >= warmup;
      stack.program->instanceChanged();
      solved += isFeasible(solveInstance(*stack.program, *stack.solver, solution)) ? 1 : 0;
      counting = false;
    }
    EXPECT_EQ(allocations.exchange(0), 0);
    EXPECT_EQ(solved, static_cast<int>(warmup + n));
  }
}
