// runBatch: every job runs once on a stack of its own, a job that throws
// costs only itself, and the answers are those of each series solved alone
// (no warm start or previous answer crosses from one job to another).
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>

#include "forcedist/batch.hpp"
#include "test_support.hpp"

using namespace forcedist;

namespace {

const std::string kStack = "contacts:\n" + test::twoFeetContacts() + R"(
objectives:
  - {type: ankle_effort}
  - {type: force_rate, weight: 1.0e-3}
)";

/// Series k: the weight over a ZMP sweeping at its own pace.
Wrench wrenchOf(size_t k, int row) {
  Wrench w;
  w.force = Vector3d(5.0 * static_cast<double>(k), 0, 600);
  const double x = 0.05 * std::sin(0.01 * row * static_cast<double>(k + 1)), y = 0.05 * std::cos(0.02 * row);
  w.moment = Vector3d(x, y, 0).cross(w.force);
  return w;
}

std::vector<double> solveAlone(size_t k) {
  Registries registries = test::builtinRegistries();
  Stack stack = test::stackFromYaml(kStack, registries);
  Solution s = makeSolution(*stack.program);
  std::vector<double> objectives;
  for (int row = 0; row < 50; ++row) {
    stack.program->setWrench(wrenchOf(k, row));
    solveStackInstance(stack, 0.001 * row, s);
    objectives.push_back(s.objective);
  }
  return objectives;
}

}  // namespace

TEST(Batch, EachJobRunsOnceOnItsOwnStackAndAThrowingJobCostsOnlyItself) {
  constexpr size_t kJobs = 9, kThrows = 4;
  std::vector<std::vector<double>> objectives(kJobs);
  std::atomic<int> stacks_built{0};
  const auto outcomes = runBatch(
      kJobs, 3,
      [&] {
        ++stacks_built;
        Registries registries = test::builtinRegistries();
        return test::stackFromYaml(kStack, registries);
      },
      [&](Stack& stack, size_t k) {
        if (k == kThrows) throw std::runtime_error("series 4 is broken");
        Solution s = makeSolution(*stack.program);
        for (int row = 0; row < 50; ++row) {
          stack.program->setWrench(wrenchOf(k, row));
          ASSERT_EQ(solveStackInstance(stack, 0.001 * row, s), Status::optimal);
          objectives[k].push_back(s.objective);
        }
      });
  ASSERT_EQ(outcomes.size(), kJobs);
  EXPECT_EQ(stacks_built.load(), static_cast<int>(kJobs));  // a fresh stack per job
  for (size_t k = 0; k < kJobs; ++k) {
    if (k == kThrows) {
      EXPECT_EQ(outcomes[k].error, "series 4 is broken");
      continue;
    }
    EXPECT_TRUE(outcomes[k].error.empty()) << outcomes[k].error;
    EXPECT_EQ(objectives[k], solveAlone(k)) << "job " << k;  // bit for bit: nothing crossed between jobs
  }
  // More threads than jobs, and none.
  EXPECT_EQ(runBatch(2, 16, [] { return Stack(); }, [](Stack&, size_t) {}).size(), 2u);
  EXPECT_TRUE(runBatch(0, 4, [] { return Stack(); }, [](Stack&, size_t) {}).empty());
}
