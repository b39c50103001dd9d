// The `analytic` solver (paper §3.5): against Ipopt's Foot CoPs optimum under
// the simplifying assumptions, exact wrench balance, its assumption checks and
// the real-time contract.
#include <gtest/gtest.h>

#include <random>

#include "forcedist/error.hpp"
#include "forcedist/wrench_series.hpp"
#include "test_support.hpp"

#include "allocation_counter.hpp"

using namespace forcedist;

namespace {

struct Feet {
  Vector3d position[2];
  double yaw[2] = {0, 0};
  Vector2d effort[2];
  double ankle_height = 0;
  double tilt = 0;  // roll of foot 1
};

Feet randomLevelFeet(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Feet feet;
  const double z0 = 0.2 * u(rng);
  for (int i = 0; i < 2; ++i) {
    const double side = i == 0 ? 1.0 : -1.0;
    feet.position[i] = Vector3d(0.1 * u(rng), side * (0.09 + 0.06 * (u(rng) + 1)), z0);
    feet.yaw[i] = 0.3 * u(rng);
    feet.effort[i] = Vector2d(0.02 * u(rng), 0.01 * u(rng));
  }
  return feet;
}

std::string feetYaml(const Feet& feet, const std::string& solver, const std::string& extra_terms = "") {
  std::string yaml = "contacts:\n";
  for (int i = 0; i < 2; ++i) {
    const Vector3d& p = feet.position[i];
    yaml += "  - {name: foot" + std::to_string(i) + ", type: surface, position: [" + std::to_string(p.x()) + ", " +
            std::to_string(p.y()) + ", " + std::to_string(p.z()) + "], rpy: [" +
            std::to_string(i == 0 ? feet.tilt : 0.0) + ", 0, " + std::to_string(feet.yaw[i]) +
            "], rectangle: [0.22, 0.12], rectangle_center: [0.03, 0], friction: 0.7, torsional_friction: 0.02, "
            "effort_point: [" + std::to_string(feet.effort[i].x()) + ", " + std::to_string(feet.effort[i].y()) +
            ", " + std::to_string(feet.ankle_height) + "]}\n";
  }
  yaml += "objectives:\n  - {type: ankle_effort}\n" + extra_terms + "solver: " + solver + "\n";
  return yaml;
}

/// A vertical force through `zmp` (on the feet's plane), about a random reference point.
Wrench throughZmp(std::mt19937& rng, const Vector3d& zmp, double fz, const Vector3d& shear = Vector3d::Zero()) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Wrench w;
  w.force = Vector3d(0, 0, fz) + shear;
  w.reference_point = Vector3d(u(rng), u(rng), u(rng));
  w.moment = (zmp - w.reference_point).cross(w.force);
  return w;
}

Status solveWith(Stack& stack, const Wrench& w, Solution& s) {
  stack.program->setWrench(w);
  return solveInstance(*stack.program, *stack.solver, s);
}

}  // namespace

// Under the simplifying assumptions (no shear, no twist, ankles on the sole
// plane) the closed form is the Foot CoPs optimum: Ipopt's numerical optimum
// of the full non-convex program lands on the same CoPs.
TEST(Analytic, MatchesIpoptsFootCopsOptimumOnFiveHundredLevelCases) {
  Registries registries = test::builtinRegistries();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int compared = 0;
  double worst_cop = 0, worst_balance = 0;
  while (compared < 500) {
    SCOPED_TRACE("case " + std::to_string(compared));
    const Feet feet = randomLevelFeet(rng);
    Stack analytic = test::stackFromYaml(feetYaml(feet, "{type: analytic}"), registries);
    Solution a = makeSolution(*analytic.program);
    // A ZMP between the feet for which the closed form is admissible.
    Wrench w;
    bool found = false;
    for (int tries = 0; tries < 200 && !found; ++tries) {
      const Vector3d lo = feet.position[0].cwiseMin(feet.position[1]) - Vector3d(0.1, 0.05, 0);
      const Vector3d hi = feet.position[0].cwiseMax(feet.position[1]) + Vector3d(0.15, 0.05, 0);
      const Vector3d zmp(lo.x() + u(rng) * (hi.x() - lo.x()), lo.y() + u(rng) * (hi.y() - lo.y()),
                         feet.position[0].z());
      w = throughZmp(rng, zmp, 20 + 1500 * u(rng));
      found = solveWith(analytic, w, a) == Status::optimal;
    }
    ASSERT_TRUE(found);
    worst_balance = std::max(worst_balance, a.wrench_residual);

    Stack ipopt = test::stackFromYaml(feetYaml(feet, "{type: ipopt}"), registries);
    Solution n = makeSolution(*ipopt.program);
    ASSERT_TRUE(isFeasible(solveWith(ipopt, w, n))) << n.reason;
    for (int c = 0; c < 2; ++c) worst_cop = std::max(worst_cop, (a.contacts[c].cop - n.contacts[c].cop).norm());
    EXPECT_NEAR(a.objective, n.objective, 1e-6 * std::max(1.0, n.objective));
    ++compared;
  }
  EXPECT_LE(worst_cop, 1e-6);
  EXPECT_LE(worst_balance, 1e-13);
  RecordProperty("worst_cop_distance_m", std::to_string(worst_cop));
}

// Shear and twist within `tolerance` keep the wrench balanced exactly, the
// forces in their cones, and the answer honest: suboptimal.
TEST(Analytic, ShearAndTwistAreSplitLikeTheNormalForceAndStillBalance) {
  Registries registries = test::builtinRegistries();
  std::mt19937 rng(12);
  Feet feet = randomLevelFeet(rng);
  feet.ankle_height = 0.08;
  Stack stack = test::stackFromYaml(feetYaml(feet, "{type: analytic}"), registries);
  Solution s = makeSolution(*stack.program);
  const Vector3d zmp = 0.5 * (feet.position[0] + feet.position[1]) + Vector3d(0.03, 0.01, 0);
  Wrench w = throughZmp(rng, zmp, 600, Vector3d(20, -15, 0));
  w.moment += Vector3d(0, 0, 4.0);  // twist: 4 N·m ≤ 0.1 × 600 N × ankle distance
  ASSERT_EQ(solveWith(stack, w, s), Status::suboptimal) << s.reason;
  EXPECT_LE(s.wrench_residual, 1e-14);
  for (int c = 0; c < 2; ++c) {
    const ContactResult& r = s.contacts[c];
    EXPECT_LE(r.force.head<2>().norm(), 0.7 * r.force.z());
    EXPECT_GE(r.cop_margin, 0.0);
  }
}

TEST(Analytic, EachBrokenAssumptionIsNotApplicableWithItsReason) {
  Registries registries = test::builtinRegistries();
  std::mt19937 rng(13);
  Feet feet = randomLevelFeet(rng);
  feet.position[0] = Vector3d(0, 0.1, 0);
  feet.position[1] = Vector3d(0, -0.1, 0);
  feet.yaw[0] = feet.yaw[1] = 0;
  feet.effort[0] = feet.effort[1] = Vector2d::Zero();
  const Vector3d middle(0.0, 0.0, 0.0);
  struct Case {
    const char* name;
    Feet feet;
    Wrench wrench;
    const char* reason;
  };
  Feet tilted = feet;
  tilted.tilt = 0.05;
  Feet stepped = feet;
  stepped.position[1].z() = 0.01;
  Wrench pulling = throughZmp(rng, middle, -100);
  Wrench shear = throughZmp(rng, middle, 500, Vector3d(80, 0, 0));
  Wrench twist = throughZmp(rng, middle, 500);
  twist.moment.z() += 30;
  const std::vector<Case> cases = {
      {"tilted", tilted, throughZmp(rng, middle, 500), "not level"},
      {"stepped", stepped, throughZmp(rng, middle, 500), "not coplanar"},
      {"pulling", feet, pulling, "fz ≤ 0"},
      {"shear", feet, shear, "tangential force or normal moment"},
      {"twist", feet, twist, "tangential force or normal moment"},
      {"zmp outside", feet, throughZmp(rng, Vector3d(0.0, 0.13, 0), 500), "would have to pull"},
      {"cop outside", feet, throughZmp(rng, Vector3d(0.12, 0.05, 0), 500), "outside its foot"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    Stack stack = test::stackFromYaml(feetYaml(c.feet, "{type: analytic}"), registries);
    Solution s = makeSolution(*stack.program);
    EXPECT_EQ(solveWith(stack, c.wrench, s), Status::not_applicable);
    EXPECT_NE(std::string(s.reason).find(c.reason), std::string::npos) << s.reason;
  }
  // Stacks it cannot take at all are refused when the config is loaded.
  EXPECT_THROW(test::stackFromYaml(feetYaml(feet, "{type: analytic}", "  - {type: force_norm, weight: 0.01}\n"),
                                   registries),
               ConfigError);
  const std::string polygons =
      "contacts:\n"
      "  - {name: a, type: polygon, position: [0, 0.1, 0], rectangle: [0.2, 0.1], friction: 0.7, effort_point: [0, 0, 0.08]}\n"
      "  - {name: b, type: polygon, position: [0, -0.1, 0], rectangle: [0.2, 0.1], friction: 0.7, effort_point: [0, 0, 0.08]}\n"
      "objectives:\n  - {type: ankle_effort}\nsolver: {type: analytic}\n";
  try {
    test::stackFromYaml(polygons, registries);
    ADD_FAILURE() << "polygon contacts accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("two surface contacts"), std::string::npos) << e.what();
  }
  // From the library, on a program it cannot take: set up without harm, answer not_applicable.
  Stack vertices = test::stackFromYaml(
      polygons.substr(0, polygons.find("solver:")) + "solver: {type: interior_point}\n", registries);
  const auto& plugin = registries.solvers.get("analytic");
  auto analytic = plugin.build(test::defaultParams(plugin.params));
  analytic->setup(*vertices.program);
  Solution s = makeSolution(*vertices.program);
  EXPECT_EQ(solveWith(vertices, throughZmp(rng, middle, 500), s), Status::optimal);  // the stack's own solver
  vertices.program->setWrench(throughZmp(rng, middle, 500));
  EXPECT_EQ(solveInstance(*vertices.program, *analytic, s), Status::not_applicable);
  EXPECT_NE(std::string(s.reason).find("two surface contacts"), std::string::npos) << s.reason;
}

// The closed form minimises the paper's isotropic ankle effort: equal axis
// weights w scale its objective by w (Ipopt agrees), unequal ones change the
// optimum, and the stack is refused with the reason.
TEST(Analytic, TakesEqualAnkleEffortAxisWeightsAndRefusesUnequalOnes) {
  Registries registries = test::builtinRegistries();
  std::mt19937 rng(17);
  Feet feet = randomLevelFeet(rng);
  auto withWeights = [&](const std::string& solver, const std::string& weights) {
    std::string yaml = feetYaml(feet, solver);
    const std::string plain = "{type: ankle_effort}";
    yaml.replace(yaml.find(plain), plain.size(), "{type: ankle_effort, axis_weights: " + weights + "}");
    return yaml;
  };
  const Vector3d between = 0.5 * (feet.position[0] + feet.position[1]) + Vector3d(0.02, 0, 0);
  const Wrench w = throughZmp(rng, between, 600);
  Stack unit = test::stackFromYaml(withWeights("{type: analytic}", "[1, 1, 1]"), registries);
  Stack doubled = test::stackFromYaml(withWeights("{type: analytic}", "[2, 2, 2]"), registries);
  Stack reference = test::stackFromYaml(withWeights("{type: ipopt}", "[2, 2, 2]"), registries);
  Solution a = makeSolution(*unit.program), b = makeSolution(*doubled.program), n = makeSolution(*reference.program);
  ASSERT_EQ(solveWith(unit, w, a), Status::optimal) << a.reason;
  ASSERT_EQ(solveWith(doubled, w, b), Status::optimal) << b.reason;
  ASSERT_TRUE(isFeasible(solveWith(reference, w, n))) << n.reason;
  EXPECT_NEAR(b.objective, 2 * a.objective, 1e-9 * b.objective);
  EXPECT_NEAR(b.objective, n.objective, 1e-6 * n.objective);
  for (int c = 0; c < 2; ++c) EXPECT_LE((a.contacts[c].cop - b.contacts[c].cop).norm(), 1e-12);
  try {
    test::stackFromYaml(withWeights("{type: analytic}", "[1, 3, 1]"), registries);
    ADD_FAILURE() << "unequal axis weights accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("equal axis weights"), std::string::npos) << e.what();
  }
}

TEST(Analytic, TenThousandSolvesAllocateNothing) {
  Registries registries = test::builtinRegistries();
  const std::string path = test::sourcePath("examples/stacks/table1/analytic.yaml");
  Stack stack = loadStack(path, registries);
  const std::vector<WrenchRow> rows =
      readWrenchSeries(test::sourcePath("examples/motions/reaching.csv"), stack.reference_point);
  Solution s = makeSolution(*stack.program);
  int answered = 0;
  allocations = 0;
  for (int k = 0; k < 10000; ++k) {
    counting = true;
    stack.program->setWrench(rows[k % rows.size()].wrench);
    answered += isFeasible(solveInstance(*stack.program, *stack.solver, s));
    counting = false;
  }
  EXPECT_EQ(allocations.load(), 0);
  EXPECT_GT(answered, 1000);  // the reaching motion: most rows satisfy the assumptions
}
