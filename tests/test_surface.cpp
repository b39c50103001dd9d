// The `surface` contact (paper §3, Foot CoPs): its bilinear wrench rows and
// their Jacobian, ankle effort over it (eq. 11), Ipopt's non-convex solve
// (constraints respected, local optima reported as such), and interior_point
// declining it.
#include <gtest/gtest.h>

#include <random>

#include "forcedist/derivative_check.hpp"
#include "forcedist/certificates.hpp"
#include "forcedist/wrench_series.hpp"
#include "test_support.hpp"

using namespace forcedist;

namespace {

constexpr double kTorsion = 0.02;

// Two rectangular surface feet; random yaw, tilt and placement when `tilted`.
std::string footCopsYaml(std::mt19937& rng, bool tilted, const std::string& solver) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::string yaml = "contacts:\n";
  for (int i = 0; i < 2; ++i) {
    const double side = i == 0 ? 1.0 : -1.0;
    const double roll = tilted ? 0.25 * u(rng) : 0.0, pitch = tilted ? 0.25 * u(rng) : 0.0;
    yaml += "  - {name: foot" + std::to_string(i) + ", type: surface, position: [" +
            std::to_string(0.1 * u(rng)) + ", " + std::to_string(side * (0.1 + 0.05 * (u(rng) + 1))) + ", " +
            std::to_string(tilted ? 0.05 * u(rng) : 0.0) + "], rpy: [" + std::to_string(roll) + ", " +
            std::to_string(pitch) + ", " + std::to_string(0.3 * u(rng)) +
            "], rectangle: [0.22, 0.12], rectangle_center: [0.03, 0], friction: 0.7, torsional_friction: " +
            std::to_string(kTorsion) + ", effort_point: [" + std::to_string(0.02 * u(rng)) + ", 0, 0.08]}\n";
  }
  yaml += "objectives:\n  - {type: ankle_effort}\nsolver: " + solver + "\n";
  return yaml;
}

// Contact variables strictly inside every constraint: CoP inside the sole,
// force inside its cone, normal moment inside its torsion bound.
VectorXd randomAdmissible(std::mt19937& rng, const Program& program, double fz_max) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  VectorXd x = VectorXd::Zero(program.numVariables());
  for (int c = 0; c < static_cast<int>(program.contacts().size()); ++c) {
    const int o = program.contactOffset(c);
    const Vector3d f = test::randomConeForce(rng, program.contacts()[c].friction(), fz_max);
    x.segment<3>(o) = f + Vector3d(0, 0, 1.0);
    x[o + 3] = 0.03 + 0.1 * u(rng);
    x[o + 4] = 0.05 * u(rng);
    x[o + 5] = 0.9 * kTorsion * x[o + 2] * u(rng);
  }
  return x;
}

/// Solves the program's current instance; true when the answer says it is a
/// local optimum and balances the wrench within the cones (μ = 0.7), the
/// torsional friction and the soles of both feet.
::testing::AssertionResult solvedToALocalOptimum(const Program& p, Solver& solver, Solution& s) {
  if (solveInstance(p, solver, s) != Status::suboptimal || std::string(s.reason).find("local optimum") == std::string::npos)
    return ::testing::AssertionFailure() << toString(s.status) << ": " << s.reason;
  // (moment rows in units of the force scale × the lever: ~10x stricter than the force rows here)
  if (!(s.wrench_residual < 1e-8)) return ::testing::AssertionFailure() << "wrench residual " << s.wrench_residual;
  const double tolerance = 1e-9 * p.forceScale();
  for (int c = 0; c < 2; ++c) {
    const auto v = s.x.segment<6>(p.contactOffset(c));
    if (v.head<2>().norm() > 0.7 * v[2] + tolerance) return ::testing::AssertionFailure() << "cone " << c;
    if (std::abs(v[5]) > kTorsion * v[2] + tolerance) return ::testing::AssertionFailure() << "torsion " << c;
    if (p.contacts()[c].polygon()->signedDistance(v.segment<2>(3)) < -1e-9)
      return ::testing::AssertionFailure() << "CoP outside foot " << c;
  }
  return ::testing::AssertionSuccess();
}

}  // namespace

TEST(SurfaceContact, DeclaresCopNormalMomentAndTheirRows) {
  Registries registries = test::builtinRegistries();
  std::mt19937 rng(1);
  Stack stack = test::stackFromYaml(footCopsYaml(rng, false, "{type: ipopt}"), registries);
  const Program& p = *stack.program;
  EXPECT_EQ(p.numVariables(), 12);
  EXPECT_EQ(p.numForces(), 2);
  EXPECT_EQ(p.variableNames()[3], "foot0.cop_x");
  EXPECT_EQ(p.variableNames()[5], "foot0.normal_moment");
  EXPECT_TRUE(p.isLengthVariable(3) && p.isLengthVariable(4) && !p.isLengthVariable(5));
  EXPECT_FALSE(p.isConvex());
  // 4 polygon edges + 2 torsion rows per foot; the centroid start lies inside.
  ASSERT_EQ(p.inequalities().size(), 12u);
  VectorXd x = VectorXd::Zero(p.numVariables());
  for (int i = 0; i < p.numVariables(); ++i) x[i] = p.startValue(i);
  EXPECT_NEAR(x[3], 0.03, 1e-12);
  for (const LinearRow& row : p.inequalities()) {
    double v = 0;
    for (size_t k = 0; k < row.indices.size(); ++k) v += row.coefficients[k] * x[row.indices[k]];
    EXPECT_LE(v, row.rhs) << row.origin;
  }
}

TEST(SurfaceContact, WrenchRowsAreTheFeetsForcesAndMomentsAtTheirCops) {
  Registries registries = test::builtinRegistries();
  std::mt19937 rng(2);
  for (int trial = 0; trial < 50; ++trial) {
    Stack stack = test::stackFromYaml(footCopsYaml(rng, true, "{type: ipopt}"), registries);
    const Program& p = *stack.program;
    const VectorXd x = randomAdmissible(rng, p, 500);
    Vector6d expected = Vector6d::Zero();
    for (int c = 0; c < 2; ++c) {
      const Pose& pose = p.pose(c);
      const auto v = x.segment<6>(p.contactOffset(c));
      const Vector3d f = pose.rotation * v.head<3>();
      const Vector3d cop = pose.toWorld(Vector3d(v[3], v[4], 0));
      expected.head<3>() += f;
      // paper eq. 6: R (n + c × f) about the CoP, carried to the moment point
      expected.tail<3>() += pose.rotation * Vector3d(0, 0, v[5]) + (cop - p.momentPoint()).cross(f);
    }
    EXPECT_LT((p.wrenchOf(x) - expected).cwiseAbs().maxCoeff(), 1e-10 * expected.cwiseAbs().maxCoeff());
  }
}

TEST(SurfaceContact, WrenchJacobianMatchesFiniteDifferences) {
  Registries registries = test::builtinRegistries();
  std::mt19937 rng(3);
  std::normal_distribution<double> g;
  Stack stack = test::stackFromYaml(footCopsYaml(rng, true, "{type: ipopt}"), registries);
  const Program& p = *stack.program;
  for (int trial = 0; trial < 20; ++trial) {
    const VectorXd x = randomAdmissible(rng, p, 300);
    Vector6d y;
    for (int r = 0; r < 6; ++r) y[r] = g(rng);
    VectorXd jty = VectorXd::Zero(p.numVariables());
    p.addWrenchJacobianTransposed(x, y, jty);
    for (int i = 0; i < p.numVariables(); ++i) {
      const double h = 1e-6 * std::max(1.0, std::abs(x[i]));
      VectorXd a = x, b = x;
      a[i] += h;
      b[i] -= h;
      const double fd = y.dot(p.wrenchOf(a) - p.wrenchOf(b)) / (2 * h);
      EXPECT_NEAR(jty[i], fd, 1e-6 * std::max(1.0, std::abs(fd))) << p.variableNames()[i];
    }
  }
}

TEST(SurfaceContact, AnkleEffortDerivativesMatchFiniteDifferencesAndItIsNotConvex) {
  Registries registries = test::builtinRegistries();
  std::mt19937 rng(4);
  Stack stack = test::stackFromYaml(footCopsYaml(rng, false, "{type: ipopt}"), registries);
  const Program& p = *stack.program;
  const TermBinding& term = *p.terms()[0].binding;
  EXPECT_FALSE(term.isConvex());
  EXPECT_FALSE(term.isQuadratic());
  double most_negative = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const VectorXd x = randomAdmissible(rng, p, trial < 100 ? 1.0 : 800.0);
    const DerivativeReport r = checkDerivatives(term, x);
    ASSERT_TRUE(r.evaluated && r.outputs_written);
    EXPECT_LT(r.gradient_error, 1e-6);
    EXPECT_LT(r.hessian_error, 1e-6);
    EXPECT_EQ(r.asymmetry, 0.0);
    most_negative = std::min(most_negative, r.min_eigenvalue);
  }
  // The bilinear CoP × force terms give the Hessian negative curvature: the
  // isConvex() flag that keeps interior_point away is true to the term.
  EXPECT_LT(most_negative, -1e-3);

  // The same with a weight per moment axis.
  std::string yaml = footCopsYaml(rng, false, "{type: ipopt}");
  yaml.replace(yaml.find("{type: ankle_effort}"), 20, "{type: ankle_effort, axis_weights: [2.0, 0.5, 0.1]}");
  Stack weighted = test::stackFromYaml(yaml, registries);
  for (int trial = 0; trial < 100; ++trial) {
    const VectorXd x = randomAdmissible(rng, *weighted.program, trial < 50 ? 1.0 : 800.0);
    const DerivativeReport r = checkDerivatives(*weighted.program->terms()[0].binding, x);
    ASSERT_TRUE(r.evaluated && r.outputs_written);
    EXPECT_LT(r.gradient_error, 1e-6);
    EXPECT_LT(r.hessian_error, 1e-6);
    EXPECT_EQ(r.asymmetry, 0.0);
  }
}

TEST(SurfaceContact, InteriorPointAnswersNotApplicableWithTheReason) {
  Registries registries = test::builtinRegistries();
  std::mt19937 rng(5);
  Stack stack = test::stackFromYaml(footCopsYaml(rng, false, "{type: ipopt}"), registries);
  const auto& plugin = registries.solvers.get("interior_point");
  auto solver = plugin.build(test::defaultParams(plugin.params));
  EXPECT_NE(solver->whyNotApplicable(*stack.program).find("surface contacts"), std::string::npos);
  solver->setup(*stack.program);
  Solution s = makeSolution(*stack.program);
  Wrench w;
  w.force = Vector3d(0, 0, 500);
  stack.program->setWrench(w);
  EXPECT_EQ(solveInstance(*stack.program, *solver, s), Status::not_applicable);
  EXPECT_NE(std::string(s.reason).find("use ipopt"), std::string::npos);
}

// Random feasible Foot CoPs instances on tilted feet with shear and twist:
// every answer balances the wrench and respects the cone, torsional friction
// and the polygon; it is a KKT point and says that it is only a local optimum.
TEST(FootCops, IpoptAnswersAreFeasibleKktPointsReportedAsLocalOptima) {
  Registries registries = test::builtinRegistries();
  std::mt19937 rng(6);
  int solved = 0;
  for (int trial = 0; trial < 60; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    Stack stack = test::stackFromYaml(footCopsYaml(rng, true, "{type: ipopt}"), registries);
    Program& p = *stack.program;
    const VectorXd generator = randomAdmissible(rng, p, 600);
    const Vector6d target = p.wrenchOf(generator);
    Wrench w;
    w.force = target.head<3>();
    w.moment = target.tail<3>();
    w.reference_point = p.momentPoint();
    p.setWrench(w);
    Solution s = makeSolution(p);
    ASSERT_TRUE(solvedToALocalOptimum(p, *stack.solver, s));
    ++solved;
    for (int c = 0; c < 2; ++c) {
      const auto v = s.x.segment<6>(p.contactOffset(c));
      if (v[2] > 1e-3 * p.forceScale()) {  // reported CoP = the variable
        EXPECT_NEAR(s.contacts[c].cop.x(), v[3], 1e-9);
      }
    }
    Program::Workspace ws = p.makeWorkspace();
    VectorXd scratch;
    const KktResiduals k = kktResiduals(p, s, ws, scratch);
    EXPECT_LE(k.max(), 1e-6);
    double objective = 0;
    ASSERT_TRUE(p.evalObjective(s.x, ws, objective, nullptr, nullptr));
    EXPECT_NEAR(s.objective, objective, 1e-12 * std::max(1.0, objective));
    // The generator is feasible, so a local optimum is no worse than it.
    double at_generator = 0;
    ASSERT_TRUE(p.evalObjective(generator, ws, at_generator, nullptr, nullptr));
    EXPECT_LE(objective, at_generator * (1 + 1e-9));
  }
  EXPECT_EQ(solved, 60);
}

// The first 500 rows of the reaching motion with the Foot CoPs stack: every
// row a local optimum within the cones, torsional friction and the soles, and
// warm starting (the default) takes fewer Ipopt iterations than cold starts.
TEST(FootCops, ReachingMotionRowsAreFeasibleLocalOptimaAndWarmStartHelps) {
  const std::string path = test::sourcePath("examples/stacks/table1/foot_cops.yaml");
  long iterations[2] = {0, 0};
  for (int warm = 0; warm < 2; ++warm) {
    Registries registries = test::builtinRegistries();
    Stack stack = loadStack(path, registries);
    if (!warm) {
      const auto& plugin = registries.solvers.get("ipopt");
      Params params = test::defaultParams(plugin.params);
      params.set("warm_start", false);
      stack.solver = plugin.build(params);
      stack.solver->setup(*stack.program);
    }
    Program& p = *stack.program;
    const std::vector<WrenchRow> rows =
        readWrenchSeries(test::sourcePath("examples/motions/reaching.csv"), stack.reference_point);
    Solution s = makeSolution(p);
    for (int k = 0; k < 500; ++k) {
      p.setWrench(rows[k].wrench);
      ASSERT_TRUE(solvedToALocalOptimum(p, *stack.solver, s)) << "row " << k;
      iterations[warm] += s.iterations;
    }
  }
  EXPECT_LT(iterations[1], iterations[0]);
  RecordProperty("iterations_cold", std::to_string(iterations[0]));
  RecordProperty("iterations_warm", std::to_string(iterations[1]));
}
