// The interior_point solver beyond the shared battery: its cone algebra, the
// real-time contract (no heap allocation after setup, bounded work), and
// warm starting.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <new>
#include <random>
#include <sstream>

#include "forcedist/wrench_series.hpp"
#include "second_order_cone.hpp"
#include "test_support.hpp"

#include "allocation_counter.hpp"
#include "forcedist/certificates.hpp"

using namespace forcedist;

namespace {

std::string withSolver(const std::string& path, const std::string& solver_line) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const auto at = yaml.find("solver:");
  yaml.replace(at, yaml.find('\n', at) - at, solver_line);
  return yaml;
}

Stack reachingStack(Registries& registries, const std::string& solver_line,
                    const std::string& stack = "double_support") {
  const std::string path = test::sourcePath("examples/stacks/" + stack + ".yaml");
  return loadStackFromString(withSolver(path, solver_line), path,
                             test::sourcePath("examples/stacks"), registries);
}

std::vector<WrenchRow> reachingRows() {
  return readWrenchSeries(test::sourcePath("examples/motions/reaching.csv"), Vector3d::Zero());
}

Vector3d randomInterior(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Vector3d v(0, u(rng), u(rng));
  v[0] = v.tail<2>().norm() + 0.01 + std::abs(u(rng));
  return v;
}

}  // namespace

TEST(SecondOrderCone, NesterovToddScalingMapsZAndSToTheSamePoint) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 1000; ++trial) {
    const Vector3d s = randomInterior(rng), z = randomInterior(rng);
    plugins::soc::Scaling sc;
    ASSERT_TRUE(plugins::soc::computeScaling(s, z, sc));
    EXPECT_LT((sc.W * z - sc.W_inv * s).norm(), 1e-12 * (1 + sc.lambda.norm()));
    EXPECT_LT((sc.W * sc.W_inv - Matrix3d::Identity()).norm(), 1e-12);
    EXPECT_LT((sc.W_inv * sc.W_inv - sc.W_inv2).norm(), 1e-10 * sc.W_inv2.norm());
    EXPECT_LT((sc.W - sc.W.transpose()).norm(), 1e-14 * sc.W.norm());
    // λ is in the cone and the scaled complementarity is invariant: λᵀλ = sᵀz.
    EXPECT_GT(plugins::soc::lorentzNorm(sc.lambda), 0);
    EXPECT_NEAR(sc.lambda.squaredNorm(), s.dot(z), 1e-12 * s.dot(z));
    EXPECT_NEAR(plugins::soc::scaledMinEigenvalueSquared(s, z),
                std::pow(sc.lambda[0] - sc.lambda.tail<2>().norm(), 2), 1e-9 * s.dot(z));
  }
}

TEST(SecondOrderCone, JordanDivisionInvertsTheProductAndMaxStepFindsTheBoundary) {
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 1000; ++trial) {
    const Vector3d lambda = randomInterior(rng);
    const Vector3d r(u(rng), u(rng), u(rng));
    EXPECT_LT((plugins::soc::product(lambda, plugins::soc::divide(lambda, r)) - r).norm(), 1e-10 * (1 + r.norm()));
    const Vector3d s = randomInterior(rng), d(u(rng), u(rng), u(rng));
    const double alpha = plugins::soc::maxStep(s, d);
    if (!std::isfinite(alpha)) {
      EXPECT_GE(plugins::soc::lorentzNorm(s + 1e6 * d), 0);  // never leaves
      EXPECT_GE((s + 1e6 * d)[0], (s + 1e6 * d).tail<2>().norm() - 1e-6);
      continue;
    }
    const Vector3d at = s + alpha * d, before = s + 0.999 * alpha * d, after = s + 1.001 * alpha * d;
    EXPECT_NEAR(at[0], at.tail<2>().norm(), 1e-9 * (1 + at.norm()));
    EXPECT_GT(before[0] - before.tail<2>().norm(), 0);
    EXPECT_LT(after[0] - after.tail<2>().norm(), 0);
  }
}

// Both paths: the quadratic one (ankle effort) and the non-quadratic one
// (cop_margin: Hessians re-evaluated, line search, auxiliaries started); hands
// and feet also ends ~5 % of its rows with the active-set polish.
class AllocationFree : public ::testing::TestWithParam<std::string> {};
INSTANTIATE_TEST_SUITE_P(Stacks, AllocationFree,
                         ::testing::Values("double_support", "double_support_margin", "hands_and_feet"));

TEST_P(AllocationFree, TenThousandSolvesAfterSetupAllocateNothing) {
  Registries registries = test::builtinRegistries();
  Stack stack = reachingStack(registries, "solver: {type: interior_point}", GetParam());
  const std::vector<WrenchRow> rows = reachingRows();
  Solution s = makeSolution(*stack.program);
  int optimal = 0;
  allocations = 0;
  for (int k = 0; k < 10000; ++k) {
    const WrenchRow& row = rows[k % rows.size()];
    counting = true;
    stack.program->setWrench(row.wrench);
    const Status status = solveInstance(*stack.program, *stack.solver, s);
    counting = false;
    optimal += status == Status::optimal;
  }
  EXPECT_EQ(allocations.load(), 0);
  EXPECT_EQ(optimal, 10000);
  // The counter works: a solve path that allocates is seen.
  counting = true;
  std::vector<double> probe(16);
  counting = false;
  EXPECT_GT(allocations.load(), 0);
}

TEST_P(AllocationFree, InfeasibleAndInvalidRowsAllocateNothingEither) {
  Registries registries = test::builtinRegistries();
  Stack stack = reachingStack(registries, "solver: {type: interior_point}", GetParam());
  Solution s = makeSolution(*stack.program);
  Wrench pull;
  pull.force = Vector3d(0, 0, -100);  // pulling: infeasible, goes through phase 1
  Wrench nan;
  nan.force = Vector3d(0, 0, std::numeric_limits<double>::quiet_NaN());
  allocations = 0;
  counting = true;
  stack.program->setWrench(pull);
  const Status a = solveInstance(*stack.program, *stack.solver, s);
  stack.program->setWrench(nan);
  const Status b = solveInstance(*stack.program, *stack.solver, s);
  counting = false;
  EXPECT_EQ(a, Status::infeasible);
  EXPECT_EQ(b, Status::invalid_input);
  EXPECT_EQ(allocations.load(), 0);
}

namespace {

// N polygon contacts of `vertices` vertices each on a 1 m circle, the
// per-contact terms ankle effort and force norm: the bytes asked of the heap
// to load the stack, set up interior_point and solve one row, and that row.
struct SetupMemory {
  long bytes = 0;
  Status status = Status::numerical_error;
  double wrench_residual = 0;
  size_t ankle_effort_blocks = 0;
};

SetupMemory setupMemory(int contacts, int vertices) {
  std::ostringstream yaml;
  yaml << "reference_point: [0, 0, 0]\ncontacts:\n";
  for (int c = 0; c < contacts; ++c) {
    const double at = 2 * M_PI * c / contacts;
    yaml << "  - {name: c" << c << ", type: polygon, position: [" << std::cos(at) << ", " << std::sin(at)
         << ", 0], friction: 0.7, effort_point: [0, 0, 0.08], vertices: [";
    for (int v = 0; v < vertices; ++v) {
      const double a = 2 * M_PI * v / vertices;
      yaml << (v ? ", " : "") << "[" << 0.1 * std::cos(a) << ", " << 0.05 * std::sin(a) << "]";
    }
    yaml << "]}\n";
  }
  yaml << "objectives:\n  - {type: ankle_effort, weight: 1}\n  - {type: force_norm, weight: 1e-3}\n"
       << "solver: {type: interior_point}\n";
  Registries registries = test::builtinRegistries();
  SetupMemory m;
  allocated_bytes = 0;
  counting = true;
  {
    Stack stack = test::stackFromYaml(yaml.str(), registries);
    Solution s = makeSolution(*stack.program);
    Wrench w;
    w.force = Vector3d(20, -10, 700);
    w.moment = Vector3d(5, -3, 1);
    stack.program->setWrench(w);
    m.status = solveInstance(*stack.program, *stack.solver, s);
    counting = false;
    m.wrench_residual = s.wrench_residual;
    m.ankle_effort_blocks = stack.program->makeWorkspace().local_hessian[0].ranges().size();
  }
  counting = false;
  m.bytes = allocated_bytes.load();
  return m;
}

}  // namespace

// A term over many contacts keeps one Hessian block per contact, and so does
// the solver: setup memory grows linearly with the number of contacts, not
// with the square of the variable count (32 contacts of 32 vertices: 3072
// force variables, whose dense Hessian alone would be 75 MB per copy).
TEST(InteriorPoint, SetupMemoryGrowsLinearlyWithTheNumberOfContacts) {
  constexpr int kFew = 2, kMany = 32, kVertices = 32;
  constexpr double kLinearAllowance = 1.5;  // fixed costs and vector growth
  const SetupMemory few = setupMemory(kFew, kVertices), many = setupMemory(kMany, kVertices);
  for (const SetupMemory* m : {&few, &many}) {
    EXPECT_EQ(m->status, Status::optimal);
    EXPECT_LT(m->wrench_residual, 1e-6);
  }
  EXPECT_EQ(few.ankle_effort_blocks, static_cast<size_t>(kFew));
  EXPECT_EQ(many.ankle_effort_blocks, static_cast<size_t>(kMany));
  const double ratio = static_cast<double>(many.bytes) / static_cast<double>(few.bytes);
  std::printf("setup bytes: %d contacts %.2f MB, %d contacts %.2f MB (× %.1f for × %d contacts)\n", kFew,
              static_cast<double>(few.bytes) / 1e6, kMany, static_cast<double>(many.bytes) / 1e6, ratio, kMany / kFew);
  EXPECT_LT(ratio, kLinearAllowance * kMany / kFew);
}

TEST(InteriorPoint, WarmStartTakesFewerIterationsOnTheReachingMotion) {
  Registries registries = test::builtinRegistries();
  Stack warm = reachingStack(registries, "solver: {type: interior_point}");
  Registries again = test::builtinRegistries();
  Stack cold = reachingStack(again, "solver: {type: interior_point, warm_start: false}");
  const std::vector<WrenchRow> rows = reachingRows();
  Solution s = makeSolution(*warm.program);
  long warm_iterations = 0, cold_iterations = 0;
  for (const WrenchRow& row : rows) {
    warm.program->setWrench(row.wrench);
    ASSERT_EQ(solveInstance(*warm.program, *warm.solver, s), Status::optimal) << "line " << row.line;
    warm_iterations += s.iterations;
    cold.program->setWrench(row.wrench);
    ASSERT_EQ(solveInstance(*cold.program, *cold.solver, s), Status::optimal) << "line " << row.line;
    cold_iterations += s.iterations;
  }
  EXPECT_LT(warm_iterations, cold_iterations);
  RecordProperty("warm_iterations_mean", std::to_string(double(warm_iterations) / static_cast<double>(rows.size())));
  RecordProperty("cold_iterations_mean", std::to_string(double(cold_iterations) / static_cast<double>(rows.size())));
}

// Hands and feet ends ~5 % of its rows in the endgame stall (an unloaded
// hand's cone at its apex), certified at 1e-8 … 1e-7; the active-set polish
// takes nearly all of them to rounding. Measured: 4320 of 4580 within 1e-8
// without it, 4563 with it (4521 with one set of guesses and the chord alone).
TEST(InteriorPoint, ActiveSetPolishTakesStalledAnswersToTheTolerance) {
  Registries registries = test::builtinRegistries();
  Stack stack = reachingStack(registries, "solver: {type: interior_point}", "hands_and_feet");
  const std::vector<WrenchRow> rows = reachingRows();
  Solution s = makeSolution(*stack.program);
  Program::Workspace ws = stack.program->makeWorkspace();
  VectorXd scratch;
  int tight = 0;
  for (const WrenchRow& row : rows) {
    stack.program->setWrench(row.wrench);
    ASSERT_EQ(solveInstance(*stack.program, *stack.solver, s), Status::optimal) << "line " << row.line;
    const KktResiduals kkt = kktResiduals(*stack.program, s, ws, scratch);
    EXPECT_LE(kkt.max(), 1e-7) << "line " << row.line;
    tight += kkt.max() <= 1e-8;
  }
  EXPECT_GE(tight, 0.995 * static_cast<double>(rows.size()));
  RecordProperty("kkt_within_1e-8", tight);
}

TEST(InteriorPoint, BudgetsStopTheSolveWithAStatusAndTheNextSolveRecovers) {
  Registries registries = test::builtinRegistries();
  const std::vector<WrenchRow> rows = reachingRows();
  for (const char* line : {"solver: {type: interior_point, max_iterations: 1, warm_start: false}",
                           "solver: {type: interior_point, time_budget_us: 0.001, warm_start: false}"}) {
    SCOPED_TRACE(line);
    Stack stack = reachingStack(registries, line);
    Solution s = makeSolution(*stack.program);
    stack.program->setWrench(rows[100].wrench);
    // Out of budget: the best iterate, `suboptimal` when it is at least feasible.
    const Status status = solveInstance(*stack.program, *stack.solver, s);
    EXPECT_TRUE(status == Status::max_iterations || status == Status::suboptimal) << toString(status);
    EXPECT_NE(std::string(s.reason), "");
    EXPECT_TRUE(s.x.allFinite());
    // max_iterations bounds each attempt: from a cold start, the central one
    // and CVXOPT's after it; time_budget_us the whole solve.
    EXPECT_LE(s.iterations, 2);
  }
  Stack stack = reachingStack(registries, "solver: {type: interior_point}");
  Solution s = makeSolution(*stack.program);
  stack.program->setWrench(rows[100].wrench);
  EXPECT_EQ(solveInstance(*stack.program, *stack.solver, s), Status::optimal);
}

// Shear near the friction limit, every row from a cold start (hands and feet:
// the net shear 0.9–1.0 × the feet's μ times the weight): where a foot's vertex
// forces all sit on their cones, the optimum is degenerate and the end game's
// factorisation can break down. Every feasible answer must keep the wrench and
// the cones, stalls are polished from where they stop (certified or reported
// suboptimal with their feasible forces), and no feasible row ends in a
// numerical_error.
TEST(InteriorPoint, ColdRowsAtTheFrictionLimitEndCertifiedOrFeasible) {
  Registries registries = test::builtinRegistries();
  Stack stack = reachingStack(registries, "solver: {type: interior_point, warm_start: false}", "hands_and_feet");
  Solution s = makeSolution(*stack.program);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> angle(0, 2 * M_PI), ratio(0.9, 1.0), x(-0.05, 0.12), y(-0.1, 0.1);
  constexpr double kWeight = 600, kFeetFriction = 0.7;
  std::map<Status, int> statuses;
  for (int k = 0; k < 2000; ++k) {
    const double a = angle(rng), r = kFeetFriction * ratio(rng);
    Wrench w;
    w.force = Vector3d(r * kWeight * std::cos(a), r * kWeight * std::sin(a), kWeight);
    w.moment = Vector3d(x(rng), y(rng), 0).cross(w.force);
    stack.program->setWrench(w);
    const Status status = solveStackInstance(stack, 0, s);
    ++statuses[status];
    if (status == Status::infeasible) {
      EXPECT_GT(infeasibilityMargin(*stack.program, s.certificate), 0.0) << "row " << k;
      continue;
    }
    if (!isFeasible(status)) continue;
    EXPECT_LT(s.wrench_residual, 1e-8) << "row " << k;
    for (const ForceBlock& force : stack.program->forces()) {
      const Vector3d f = s.x.segment<3>(force.offset);
      EXPECT_LT(f.head<2>().norm() - force.friction * f.z(), 1e-6) << "row " << k;
    }
  }
  std::cout << "friction limit, 2000 cold rows:";
  for (const auto& [status, count] : statuses) std::cout << " " << toString(status) << " " << count;
  std::cout << "\n";
  // Measured: see docs/formulation.md, "Degenerate optima"; a cold attempt
  // that breaks down starts again centred.
  EXPECT_GE(statuses[Status::optimal], 1850);
  EXPECT_EQ(statuses[Status::numerical_error], 0);
}
