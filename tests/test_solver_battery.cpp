// One battery of problems run over every registered solver plugin: certified
// optima on random feasible problems, the unique single-support answer,
// infeasibility with verified certificates, and bad input that does not break
// the next solve.
#include <gtest/gtest.h>

#include <random>

#include "forcedist/kkt.hpp"
#include "test_support.hpp"

using namespace forcedist;

namespace {

Params defaults(const std::vector<ParamSpec>& specs) {
  Params params;
  for (const ParamSpec& spec : specs) params.set(spec.name, spec.default_value);
  return params;
}

struct Problem {
  std::unique_ptr<Program> program;
  std::unique_ptr<Solver> solver;
  VectorXd generating_x;  // an admissible point with the same wrench
};

// 1–4 contacts mixing tilted polygons and points, μ in [0.3, 1.0], optional
// normal-force bounds, random term weights; the wrench comes from random
// admissible forces so the problem is feasible.
Problem randomProblem(std::mt19937& rng, Registries& registries, const std::string& solver) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), unit(0.0, 1.0);
  const int n = 1 + static_cast<int>(4 * unit(rng)) % 4;
  std::vector<ContactModel> contacts;
  for (int i = 0; i < n; ++i) {
    ContactCommon c;
    c.name = "c" + std::to_string(i);
    c.pose = Pose::fromRpy(Vector3d(0.5 * u(rng), 0.5 * u(rng), 0.3 * u(rng)),
                           Vector3d(0.4 * u(rng), 0.4 * u(rng), M_PI * u(rng)));
    c.friction = 0.3 + 0.7 * unit(rng);
    c.effort_point = Vector3d(0.02 * u(rng), 0.02 * u(rng), 0.05 + 0.05 * unit(rng));
    if (i % 2 == 0) {
      ConvexPolygon poly = ConvexPolygon::rectangle({0.1 + 0.15 * unit(rng), 0.06 + 0.08 * unit(rng)},
                                                    {0.02 * u(rng), 0.01 * u(rng)});
      std::vector<Vector3d> pts;
      for (const Vector2d& v : poly.vertices()) pts.emplace_back(v.x(), v.y(), 0);
      contacts.emplace_back("polygon", c, pts, poly);
    } else {
      contacts.emplace_back("point", c, std::vector<Vector3d>{Vector3d::Zero()});
    }
  }
  const double load = std::pow(10.0, 0.5 + 2.5 * unit(rng));  // ~3 N to 3 kN per force
  std::vector<TermItem> terms;
  terms.push_back({"ankle_effort", "ankle_effort", 0.1 + unit(rng),
                   registries.objectives.get("ankle_effort").build(defaults(registries.objectives.get("ankle_effort").params))});
  terms.push_back({"force_norm", "force_norm", 1e-4 + 1e-2 * unit(rng),
                   registries.objectives.get("force_norm").build(defaults(registries.objectives.get("force_norm").params))});
  // Generate the admissible point first, then bounds that contain it.
  std::vector<Vector3d> forces;
  for (const ContactModel& c : contacts)
    for (int j = 0; j < c.numForces(); ++j) forces.push_back(test::randomConeForce(rng, c.friction(), load));
  std::vector<ContactModel> bounded;
  int k = 0;
  for (const ContactModel& c : contacts) {
    double fz = 0;
    for (int j = 0; j < c.numForces(); ++j) fz += forces[k++].z();
    ContactCommon common{c.name(), c.pose(), c.friction(), 0.0, std::numeric_limits<double>::infinity(), c.effortPoint()};
    if (unit(rng) < 0.3) common.min_normal_force = 0.5 * fz;
    if (unit(rng) < 0.3) common.max_normal_force = 1.5 * fz + 1.0;
    std::optional<ConvexPolygon> poly;
    if (c.polygon()) poly = *c.polygon();
    bounded.emplace_back(c.type(), common, c.forcePoints(), poly);
  }
  Problem p;
  p.program = std::make_unique<Program>(bounded, terms);
  p.generating_x = VectorXd::Zero(p.program->numVariables());
  for (int j = 0; j < p.program->numForces(); ++j) p.generating_x.segment<3>(3 * j) = forces[j];
  Wrench w;
  const Vector6d target = p.program->wrenchMap() * p.generating_x;
  w.force = target.head<3>();
  w.moment = target.tail<3>();
  w.reference_point = p.program->momentPoint();
  p.program->setWrench(w);
  p.solver = registries.solvers.get(solver).build(defaults(registries.solvers.get(solver).params));
  p.solver->setup(*p.program);
  return p;
}

Stack singleFoot(Registries& registries, const std::string& solver) {
  return test::stackFromYaml(R"(
contacts:
  - {name: foot, type: polygon, position: [0, 0, 0], rectangle: [0.22, 0.12], rectangle_center: [0.03, 0], friction: 0.7, effort_point: [0, 0, 0.08]}
objectives: [{type: ankle_effort}]
solver: {type: )" + solver + "}\n", registries);
}

class SolverBattery : public ::testing::TestWithParam<std::string> {};

Wrench zmpWrench(double fz, const Vector2d& zmp, const Vector2d& shear = Vector2d::Zero()) {
  Wrench w;
  w.force = Vector3d(shear.x(), shear.y(), fz);
  w.reference_point = Vector3d(zmp.x(), zmp.y(), 0);  // zero moment about the ZMP
  return w;
}

}  // namespace

TEST_P(SolverBattery, RandomFeasibleProblemsAreCertifiedOptimal) {
  Registries registries = test::builtinRegistries();
  std::mt19937 rng(2024);
  const std::string solver = GetParam();
  int optimal = 0;
  const int trials = 300;
  for (int trial = 0; trial < trials; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    Problem p = randomProblem(rng, registries, solver);
    Solution s = makeSolution(*p.program);
    const Status status = solveInstance(*p.program, *p.solver, s);
    if (status != Status::optimal) {
      ADD_FAILURE() << toString(status) << ": " << s.reason;
      continue;
    }
    ++optimal;
    Program::Workspace ws = p.program->makeWorkspace();
    VectorXd scratch;
    const KktResiduals kkt = kktResiduals(*p.program, s, ws, scratch);
    EXPECT_LE(kkt.max(), 1e-6);
    EXPECT_LE(s.wrench_residual, 1e-9);
    const double load = std::max(1.0, p.program->wrenchTarget().head<3>().norm());
    for (const ForceBlock& f : p.program->forces()) {
      const Vector3d force = s.x.segment<3>(f.offset);
      EXPECT_LE(force.head<2>().norm() - f.friction * force.z(), 1e-9 * load);
    }
    for (size_t r = 0; r < p.program->inequalities().size(); ++r) {
      const LinearRow& row = p.program->inequalities()[r];
      double v = 0;
      for (size_t i = 0; i < row.indices.size(); ++i) v += row.coefficients[i] * s.x[row.indices[i]];
      EXPECT_LE(v - row.rhs, 1e-9 * load);
    }
    // Independent of the duals: no admissible point on the segment to the
    // generating point does better.
    double best = 0;
    ASSERT_TRUE(p.program->evalObjective(s.x, ws, best, nullptr, nullptr));
    for (double t : {1e-3, 1e-2, 0.1, 0.5, 1.0}) {
      const VectorXd x = s.x + t * (p.generating_x - s.x);
      double value = 0;
      ASSERT_TRUE(p.program->evalObjective(x, ws, value, nullptr, nullptr));
      EXPECT_GE(value, best - 1e-9 * std::max(1.0, std::abs(best)));
    }
  }
  EXPECT_EQ(optimal, trials);
}

TEST_P(SolverBattery, SingleSupportGivesTheUniqueAnswerCopEqualsZmp) {
  Registries registries = test::builtinRegistries();
  Stack stack = singleFoot(registries, GetParam());
  Solution s = makeSolution(*stack.program);
  for (const Vector2d& zmp : {Vector2d(0.03, 0.0), Vector2d(0.12, -0.05), Vector2d(-0.07, 0.055)}) {
    stack.program->setWrench(zmpWrench(600, zmp, Vector2d(40, -25)));
    ASSERT_EQ(solveInstance(*stack.program, *stack.solver, s), Status::optimal) << s.reason;
    EXPECT_LT((s.contacts[0].cop - zmp).norm(), 1e-7);
    EXPECT_LT((s.contacts[0].force - Vector3d(40, -25, 600)).norm(), 1e-6);
  }
}

TEST_P(SolverBattery, ZmpATenthOfAMillimetreInsideTheEdge) {
  Registries registries = test::builtinRegistries();
  Stack stack = singleFoot(registries, GetParam());
  Solution s = makeSolution(*stack.program);
  const Vector2d zmp(0.14 - 1e-4, 0.0);
  stack.program->setWrench(zmpWrench(600, zmp));
  ASSERT_EQ(solveInstance(*stack.program, *stack.solver, s), Status::optimal) << s.reason;
  EXPECT_LT((s.contacts[0].cop - zmp).norm(), 1e-7);
  // The heel vertices carry (almost) nothing: the apex case.
  EXPECT_LT(s.contacts[0].point_forces[1].norm(), 1.0);
}

TEST_P(SolverBattery, ZeroWrenchNeedsNoForce) {
  Registries registries = test::builtinRegistries();
  Stack stack = singleFoot(registries, GetParam());
  Solution s = makeSolution(*stack.program);
  stack.program->setWrench(Wrench{});
  ASSERT_EQ(solveInstance(*stack.program, *stack.solver, s), Status::optimal) << s.reason;
  EXPECT_LT(s.x.norm(), 1e-9);
}

TEST_P(SolverBattery, InfeasibleWrenchesComeBackInfeasibleWithACertificate) {
  Registries registries = test::builtinRegistries();
  Stack stack = singleFoot(registries, GetParam());
  Solution s = makeSolution(*stack.program);
  const Wrench cases[] = {zmpWrench(600, Vector2d(0.25, 0.0)),             // ZMP ahead of the toes
                          zmpWrench(600, Vector2d(0.0, -0.1)),             // beside the foot
                          zmpWrench(600, Vector2d(0.03, 0), Vector2d(500, 0)),  // shear beyond μ fz
                          zmpWrench(-100, Vector2d(0.03, 0))};             // pulling on the ground
  for (const Wrench& w : cases) {
    stack.program->setWrench(w);
    ASSERT_EQ(solveInstance(*stack.program, *stack.solver, s), Status::infeasible) << s.reason;
    ASSERT_TRUE(s.has_certificate);
    EXPECT_GT(infeasibilityMargin(*stack.program, s.certificate), 0.0);
  }
  // And the next feasible instance is solved normally.
  stack.program->setWrench(zmpWrench(600, Vector2d(0.03, 0)));
  EXPECT_EQ(solveInstance(*stack.program, *stack.solver, s), Status::optimal);
}

TEST_P(SolverBattery, NanWrenchIsInvalidInputAndTheNextSolveWorks) {
  Registries registries = test::builtinRegistries();
  Stack stack = singleFoot(registries, GetParam());
  Solution s = makeSolution(*stack.program);
  Wrench bad = zmpWrench(600, Vector2d(0.03, 0));
  bad.moment.x() = std::numeric_limits<double>::quiet_NaN();
  stack.program->setWrench(bad);
  EXPECT_EQ(solveInstance(*stack.program, *stack.solver, s), Status::invalid_input);
  stack.program->setWrench(zmpWrench(600, Vector2d(0.03, 0)));
  EXPECT_EQ(solveInstance(*stack.program, *stack.solver, s), Status::optimal);
}

TEST_P(SolverBattery, DoubleSupportWithAFootOnARamp) {
  Registries registries = test::builtinRegistries();
  Registries fresh = test::builtinRegistries();
  Stack ramp = loadStack(test::sourcePath("examples/stacks/ramp.yaml"), fresh);
  // The same ramp stack with the solver under test.
  Stack stack = test::stackFromYaml(R"(
contacts:
  - {name: left_foot, type: polygon, position: [0.0, 0.1, 0.0], rectangle: [0.22, 0.12], rectangle_center: [0.03, 0.0], friction: 0.7, effort_point: [0.0, 0.0, 0.08]}
  - {name: right_foot, type: polygon, position: [0.0, -0.1, 0.02], rpy: [0, -0.17453292519943295, 0], rectangle: [0.22, 0.12], rectangle_center: [0.03, 0.0], friction: 0.7, effort_point: [0.0, 0.0, 0.08]}
objectives: [{type: ankle_effort}]
solver: {type: )" + GetParam() + "}\n", registries);
  ASSERT_EQ(stack.program->numVariables(), ramp.program->numVariables());
  Solution s = makeSolution(*stack.program);
  stack.program->setWrench(zmpWrench(588.6, Vector2d(0.03, 0.0)));
  ASSERT_EQ(solveInstance(*stack.program, *stack.solver, s), Status::optimal) << s.reason;
  // The ramp foot's force, rotated to the world, plus the level foot's, is the wrench.
  const Vector3d world = stack.program->pose(1).rotation * s.contacts[1].force + s.contacts[0].force;
  EXPECT_LT((world - Vector3d(0, 0, 588.6)).norm(), 1e-6);
}

INSTANTIATE_TEST_SUITE_P(EverySolver, SolverBattery, ::testing::ValuesIn([] {
                           Registries registries = test::builtinRegistries();
                           return registries.solvers.names();
                         }()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });
