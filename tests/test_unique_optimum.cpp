// One answer per wrench: the bundled *_unique stacks (ankle effort with a
// shear tie-break, ± the CoP margins, solved with polish_all) have a unique
// optimum, which interior_point and ipopt both return, and which moves
// continuously along the reaching motion. The paper's stacks, whose ankle
// effort is flat along an internal lateral force, show what the tests detect.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "forcedist/wrench_series.hpp"
#include "test_support.hpp"

using namespace forcedist;

// Every how many reaching rows the margin stack is compared with Ipopt (tests/CMakeLists.txt).
#ifndef FORCEDIST_UNIQUE_MARGIN_STRIDE
#define FORCEDIST_UNIQUE_MARGIN_STRIDE 4
#endif

namespace {

/// The CoP of every contact, row after row (contact-major within a row).
using CopTrace = std::vector<std::vector<Vector2d>>;

/// A bundled stack's YAML with its solver line replaced (empty: kept).
std::string bundledStack(const std::string& relative, const std::string& solver_line = "") {
  std::ifstream in(test::sourcePath(relative));
  std::ostringstream out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("wrenches:", 0) == 0) continue;  // the series is given below
    if (!solver_line.empty() && line.rfind("solver:", 0) == 0) line = solver_line;
    out << line << '\n';
  }
  return out.str();
}

std::vector<Wrench> reachingWrenches() {
  std::vector<Wrench> wrenches;
  for (const WrenchRow& row : readWrenchSeries(test::sourcePath("examples/motions/reaching.csv"), Vector3d::Zero())) {
    EXPECT_TRUE(row.error.empty()) << row.error;
    wrenches.push_back(row.wrench);
  }
  return wrenches;
}

/// Each row's wrench and `subdivisions` − 1 wrenches interpolated towards the next.
std::vector<Wrench> refined(const std::vector<Wrench>& rows, int subdivisions) {
  std::vector<Wrench> out;
  for (size_t k = 0; k + 1 < rows.size(); ++k)
    for (int s = 0; s < subdivisions; ++s) {
      const double a = static_cast<double>(s) / subdivisions;
      Wrench w = rows[k];
      w.force = (1 - a) * rows[k].force + a * rows[k + 1].force;
      w.moment = (1 - a) * rows[k].moment + a * rows[k + 1].moment;
      out.push_back(w);
    }
  out.push_back(rows.back());
  return out;
}

CopTrace solveSeries(const std::string& yaml, const std::vector<Wrench>& wrenches) {
  Registries registries = test::builtinRegistries();
  Stack stack = test::stackFromYaml(yaml, registries);
  Program& program = *stack.program;
  Solution solution = makeSolution(program);
  CopTrace trace;
  for (size_t k = 0; k < wrenches.size(); ++k) {
    program.setWrench(wrenches[k]);
    EXPECT_EQ(solveInstance(program, *stack.solver, solution), Status::optimal) << "row " << k << ": " << solution.reason;
    std::vector<Vector2d> cops;
    for (const ContactResult& c : solution.contacts) cops.push_back(c.cop);
    trace.push_back(std::move(cops));
  }
  return trace;
}

/// The largest CoP coordinate difference between two traces, and where.
double largestDifference(const CopTrace& a, const CopTrace& b, size_t* where = nullptr) {
  double largest = 0;
  for (size_t k = 0; k < std::min(a.size(), b.size()); ++k)
    for (size_t c = 0; c < a[k].size(); ++c) {
      const double d = (a[k][c] - b[k][c]).cwiseAbs().maxCoeff();
      if (d > largest) {
        largest = d;
        if (where) *where = k;
      }
    }
  return largest;
}

/// The largest CoP step from one row to the next.
double largestStep(const CopTrace& trace) {
  double largest = 0;
  for (size_t k = 0; k + 1 < trace.size(); ++k)
    for (size_t c = 0; c < trace[k].size(); ++c)
      largest = std::max(largest, (trace[k + 1][c] - trace[k][c]).cwiseAbs().maxCoeff());
  return largest;
}

constexpr double kSameCop = 1e-6;  // m: the agreement between solvers

}  // namespace

/// interior_point (the stack's solver) and ipopt on the same series.
void expectSameCops(const std::string& stack, const std::vector<Wrench>& rows) {
  const CopTrace interior = solveSeries(bundledStack(stack), rows);
  const CopTrace ipopt = solveSeries(bundledStack(stack, "solver: {type: ipopt}"), rows);
  size_t row = 0;
  const double apart = largestDifference(interior, ipopt, &row);
  EXPECT_LE(apart, kSameCop) << stack << ": CoPs " << apart << " m apart at row " << row;
}

TEST(UniqueOptimum, InteriorPointAndIpoptReturnTheSameCopsOnEveryReachingRow) {
  const std::vector<Wrench> rows = reachingWrenches();
  ASSERT_EQ(rows.size(), 4580u);
  expectSameCops("examples/stacks/double_support_unique.yaml", rows);
}

TEST(UniqueOptimum, WithTheCopMarginsTooOnEveryFourthRow) {
  // (Ipopt takes ~40 ms a row on the margins, so the test solves a quarter of
  // the motion, a twentieth under the sanitizers; docs/config.md gives the
  // command for every row.)
  constexpr int kStride = FORCEDIST_UNIQUE_MARGIN_STRIDE;
  std::vector<Wrench> rows;
  const std::vector<Wrench> all = reachingWrenches();
  for (size_t k = 0; k < all.size(); k += kStride) rows.push_back(all[k]);
  expectSameCops("examples/stacks/double_support_margin_unique.yaml", rows);
}

TEST(UniqueOptimum, ThePapersObjectiveLeavesTheSolversMillimetresApart) {
  // What the agreement above rules out: with ankle effort alone each solver
  // returns some point of the line of optima.
  const std::vector<Wrench> rows = reachingWrenches();
  const std::string paper = "examples/stacks/double_support.yaml";
  const CopTrace interior = solveSeries(bundledStack(paper), rows);
  const CopTrace ipopt = solveSeries(bundledStack(paper, "solver: {type: ipopt}"), rows);
  EXPECT_GT(largestDifference(interior, ipopt), 1e-3);
}

TEST(UniqueOptimum, CopsMoveContinuouslyWithTheWrench) {
  // Sampling the motion ten times finer divides the wrench steps by ten; a
  // CoP that follows the wrench continuously then steps about ten times less,
  // one that jumps along a line of optima does not.
  constexpr int kFiner = 10;
  constexpr double kContinuousRatio = 0.15;  // largest fine step / largest coarse step (1 / kFiner with margin)
  const std::vector<Wrench> rows = reachingWrenches();
  const std::vector<Wrench> fine = refined(rows, kFiner);
  auto ratio = [&](const std::string& stack) {
    return largestStep(solveSeries(bundledStack(stack), fine)) / largestStep(solveSeries(bundledStack(stack), rows));
  };
  const double unique = ratio("examples/stacks/double_support_unique.yaml");
  const double margins = ratio("examples/stacks/double_support_margin_unique.yaml");
  const double paper = ratio("examples/stacks/double_support.yaml");
  std::printf("largest CoP step, %dx finer sampling / as recorded: unique %.3f, margins unique %.3f, paper %.3f\n",
              kFiner, unique, margins, paper);
  EXPECT_LE(unique, kContinuousRatio);
  EXPECT_LE(margins, kContinuousRatio);
  EXPECT_GT(paper, 2 * kContinuousRatio);  // the paper's objective: jumps along its line of optima
}
