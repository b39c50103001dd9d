// Paper §6 and figure 9 on the reaching motion: the CoP-margin penalties keep
// the CoPs further from the foot edges the smaller r1 is, at a price in ankle
// effort that grows too.
#include <gtest/gtest.h>

#include "forcedist/series_summary.hpp"
#include "forcedist/wrench_series.hpp"
#include "test_support.hpp"

using namespace forcedist;

namespace {

struct Outcome {
  double min_margin = 1e300;  ///< over both feet and every row, m
  double effort = 0;          ///< mean total ankle effort, N²m²
  int feasible = 0, rows = 0;
};

Outcome solveReaching(const std::string& config) {
  Registries registries = test::builtinRegistries();
  Stack stack = loadStack(test::sourcePath(config), registries);
  Program& program = *stack.program;
  Solution solution = makeSolution(program);
  SeriesSummary summary(program);
  for (const WrenchRow& row : readWrenchSeries(stack.wrenches_path, stack.reference_point)) {
    if (!row.error.empty()) continue;
    program.setWrench(row.wrench);
    solveInstance(program, *stack.solver, solution);
    summary.add(solution);
  }
  Outcome out;
  for (const ContactSummary& c : summary.contacts()) out.min_margin = std::min(out.min_margin, c.min_margin);
  out.effort = summary.meanTotalEffort();
  out.feasible = summary.feasibleRows();
  out.rows = summary.rows();
  return out;
}

}  // namespace

TEST(CopMarginMotion, SmallerR1KeepsCopsFurtherInsideForMoreAnkleEffort) {
  const Outcome none = solveReaching("examples/stacks/double_support.yaml");
  const Outcome r100 = solveReaching("examples/stacks/figure9/margin_r100.yaml");
  const Outcome r60 = solveReaching("examples/stacks/figure9/margin_r60.yaml");
  const Outcome r30 = solveReaching("examples/stacks/double_support_margin.yaml");
  for (const Outcome* o : {&none, &r100, &r60, &r30}) {
    EXPECT_EQ(o->rows, 4580);
    EXPECT_EQ(o->feasible, o->rows);  // every row answered with admissible forces
  }
  // Minimum ankle effort alone puts CoPs on the edges at some point of the motion.
  EXPECT_LT(none.min_margin, 1e-4);
  EXPECT_LT(none.min_margin, r100.min_margin);
  EXPECT_LT(r100.min_margin, r60.min_margin);
  EXPECT_LT(r60.min_margin, r30.min_margin);
  EXPECT_LT(none.effort, r100.effort);
  EXPECT_LT(r100.effort, r60.effort);
  EXPECT_LT(r60.effort, r30.effort);
  // The price stays moderate (the paper: about +25 % at r1 = 30).
  EXPECT_LT(r30.effort, 1.5 * none.effort);
  RecordProperty("min_margin_mm_r30", std::to_string(1e3 * r30.min_margin));
}
