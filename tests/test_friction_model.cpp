// Friction pyramids (friction_model): the rows the program hands to the solvers
// are the pyramid the docs describe (an inner one inside the exact cone, an
// outer one containing it), answers keep to them and are certified optimal
// (KKT, and against Ipopt on the same pyramid), the optima are ordered as the
// sets are nested (inner ≥ cone ≥ outer), a shear only the cone admits is
// certified infeasible with an inner pyramid, the config is validated, and
// solving allocates nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "forcedist/certificates.hpp"
#include "test_support.hpp"
#include "allocation_counter.hpp"  // after Eigen: it replaces malloc

using namespace forcedist;

namespace {

constexpr double kMu = 0.7;
constexpr double kWeight = 600;

/// Two feet with `model` as every contact's friction_model ("" for the default cone).
std::string feetWith(const std::string& model, const std::string& solver = "interior_point") {
  std::string contacts = test::twoFeetContacts();
  if (!model.empty())
    for (size_t at = contacts.find("friction: 0.7"); at != std::string::npos; at = contacts.find("friction: 0.7", at + 1))
      contacts.insert(at + std::string("friction: 0.7").size(), ", friction_model: " + model);
  return "contacts:\n" + contacts + "objectives:\n  - {type: ankle_effort}\nsolver: {type: " + solver + "}\n";
}

/// The weight with its centre of mass over (x, y) pushed by shear (sx, sy) × the
/// weight, both through the ground point (x, y) (the ZMP there): the wrench about the origin.
Wrench sheared(double x, double y, double sx, double sy) {
  Wrench w;
  w.force = Vector3d(sx * kWeight, sy * kWeight, kWeight);
  w.moment = Vector3d(x, y, 0.0).cross(w.force);
  return w;
}

/// Largest value of the program's friction-pyramid rows at forces f in every force slot.
double worstPyramidRow(const Program& program, const Vector3d& f) {
  VectorXd x = VectorXd::Zero(program.numVariables());
  for (const ForceBlock& force : program.forces()) x.segment<3>(force.offset) = f;
  double worst = -1e300;
  for (const LinearRow& row : program.inequalities()) {
    if (row.origin.find("friction_pyramid") == std::string::npos) continue;
    double v = -row.rhs;
    for (size_t k = 0; k < row.indices.size(); ++k) v += row.coefficients[k] * x[row.indices[k]];
    worst = std::max(worst, v);
  }
  return worst;
}

const char* kModels[] = {"{type: pyramid, facets: 4, inner: true}", "{type: pyramid, facets: 4, inner: false}",
                         "{type: pyramid, facets: 8, inner: true}", "{type: pyramid, facets: 8, inner: false}",
                         "{type: pyramid, facets: 3, inner: false}"};

}  // namespace

TEST(FrictionModel, TheProgramsRowsAreAPyramidInsideOrAroundTheExactCone) {
  Registries registries = test::builtinRegistries();
  for (const char* model : kModels) {
    SCOPED_TRACE(model);
    Stack stack = test::stackFromYaml(feetWith(model), registries);
    const Program& program = *stack.program;
    const FrictionModel& fm = program.contacts()[0].frictionModel();
    ASSERT_FALSE(fm.isCone());
    for (const ForceBlock& force : program.forces()) EXPECT_FALSE(force.cone);
    // Every force has its k rows, and no solver sees a cone.
    int rows = 0;
    for (const LinearRow& row : program.inequalities()) rows += row.origin.find("friction_pyramid") != std::string::npos;
    EXPECT_EQ(rows, fm.facets * program.numForces());
    for (int a = 0; a < 3600; ++a) {  // around the cone's surface, fz = 1, every 0.1°
      const double angle = 2 * M_PI * a / 3600;
      const Vector3d on_cone(kMu * std::cos(angle), kMu * std::sin(angle), 1.0);
      const double row = worstPyramidRow(program, on_cone);
      if (fm.inner) {
        EXPECT_GE(row, -1e-12) << "angle " << angle;  // the cone's surface is outside the inner pyramid…
      } else {
        EXPECT_LE(row, 1e-12) << "angle " << angle;  // …and inside the outer one: it never cuts the cone
      }
    }
    // The pyramid's edges (where the rows meet) lie on the cone for the inner
    // one, outside it for the outer one.
    for (int i = 0; i < fm.facets; ++i) {
      const double angle = 2 * M_PI * (i + 0.5) / fm.facets;
      const double radius = fm.edgeReach() * kMu;
      const Vector3d edge(radius * std::cos(angle), radius * std::sin(angle), 1.0);
      EXPECT_NEAR(worstPyramidRow(program, edge), 0.0, 1e-12);
      const double cone = edge.head<2>().norm() - kMu;
      if (fm.inner) {
        EXPECT_NEAR(cone, 0.0, 1e-12);
      } else {
        EXPECT_GT(cone, 0.0);
      }
    }
  }
}

TEST(FrictionModel, AnswersAreCertifiedOptimaOrderedAsTheSetsAreNested) {
  Registries registries = test::builtinRegistries();
  Stack cone = test::stackFromYaml(feetWith(""), registries);
  std::vector<Stack> pyramids;
  for (const char* model : kModels) pyramids.push_back(test::stackFromYaml(feetWith(model), registries));
  Solution cone_solution = makeSolution(*cone.program);
  std::vector<Solution> solutions;
  for (const Stack& s : pyramids) solutions.push_back(makeSolution(*s.program));
  Program::Workspace ws = cone.program->makeWorkspace();
  VectorXd scratch;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> x(-0.05, 0.12), y(-0.1, 0.1), shear(-0.55, 0.55);
  int inner_infeasible = 0, friction_limited = 0;
  for (int k = 0; k < 400; ++k) {
    const Wrench w = sheared(x(rng), y(rng), shear(rng), shear(rng));
    cone.program->setWrench(w);
    const Status cone_status = solveStackInstance(cone, 0, cone_solution);
    for (size_t p = 0; p < pyramids.size(); ++p) {
      Stack& stack = pyramids[p];
      const FrictionModel& fm = stack.program->contacts()[0].frictionModel();
      SCOPED_TRACE(std::string(kModels[p]) + ", row " + std::to_string(k));
      stack.program->setWrench(w);
      Solution& s = solutions[p];
      const Status status = solveStackInstance(stack, 0, s);
      if (status == Status::infeasible) {
        ASSERT_TRUE(s.has_certificate);
        EXPECT_GT(infeasibilityMargin(*stack.program, s.certificate), 0.0);
        if (!fm.inner) {
          EXPECT_NE(cone_status, Status::optimal) << "an outer pyramid contains the cone: it admits whatever the cone admits";
        }
        inner_infeasible += fm.inner && cone_status == Status::optimal;
        continue;
      }
      ASSERT_EQ(status, Status::optimal) << s.reason << " at " << w.force.transpose() << " " << w.moment.transpose();
      const KktResiduals kkt = kktResiduals(*stack.program, s, ws, scratch);
      EXPECT_LE(kkt.max(), 1e-6) << "primal " << kkt.primal << " stationarity " << kkt.stationarity << " dual "
                                 << kkt.dual_feasibility << " complementarity " << kkt.complementarity;
      bool limited = false;
      for (const ForceBlock& force : stack.program->forces()) {
        const Vector3d f = s.x.segment<3>(force.offset);
        EXPECT_LE(fm.violation(f, kMu), 1e-9 * kWeight);
        if (fm.inner) {
          EXPECT_LE(f.head<2>().norm() - kMu * f.z(), 1e-9 * kWeight);  // never more friction than μ
        }
        limited = limited || fm.violation(f, kMu) > -1e-6 * kWeight;
      }
      friction_limited += limited;
      if (cone_status != Status::optimal) {
        EXPECT_FALSE(fm.inner) << "an inner pyramid lies inside the cone: it admits nothing the cone does not";
        continue;
      }
      const double tol = 1e-6 * std::max(1.0, cone_solution.objective);
      if (fm.inner) {
        EXPECT_GE(s.objective, cone_solution.objective - tol);
      } else {
        EXPECT_LE(s.objective, cone_solution.objective + tol);
      }
    }
  }
  EXPECT_GT(inner_infeasible, 10);   // shear the cone admits and the inner pyramids do not
  EXPECT_GT(friction_limited, 100);  // the battery does press forces against the facets
}

TEST(FrictionModel, InteriorPointAndIpoptReachTheSameOptimumOnAPyramid) {
  Registries registries = test::builtinRegistries();
  for (const char* model : {kModels[0], kModels[3]}) {
    SCOPED_TRACE(model);
    Stack ip = test::stackFromYaml(feetWith(model), registries);
    Stack reference = test::stackFromYaml(feetWith(model, "ipopt"), registries);
    Solution a = makeSolution(*ip.program), b = makeSolution(*reference.program);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> x(-0.05, 0.12), y(-0.1, 0.1), shear(-0.4, 0.4);
    int compared = 0;
    for (int k = 0; k < 40; ++k) {
      const Wrench w = sheared(x(rng), y(rng), shear(rng), shear(rng));
      ip.program->setWrench(w);
      reference.program->setWrench(w);
      const Status sa = solveStackInstance(ip, 0, a), sb = solveStackInstance(reference, 0, b);
      if (sb == Status::infeasible) {
        EXPECT_EQ(sa, Status::infeasible) << "row " << k;
        continue;
      }
      if (sb != Status::optimal) continue;  // the reference did not certify its answer
      ASSERT_EQ(sa, Status::optimal) << "row " << k << ": " << a.reason;
      EXPECT_NEAR(a.objective, b.objective, 1e-6 * std::max(1.0, b.objective)) << "row " << k;
      ++compared;
    }
    EXPECT_GT(compared, 25);
  }
}

TEST(FrictionModel, AShearOnlyTheConeAdmitsIsCertifiedInfeasibleWithAnInnerPyramid) {
  Registries registries = test::builtinRegistries();
  Stack cone = test::stackFromYaml(feetWith(""), registries);
  Stack inner = test::stackFromYaml(feetWith("pyramid"), registries);  // the map's defaults: 4 facets, inner
  Stack outer = test::stackFromYaml(feetWith("{type: pyramid, inner: false}"), registries);
  // Shear along x at 0.6 fz: inside the cone (0.7) and the outer pyramid (|fx| ≤ 0.7 fz),
  // outside the inner one (|fx| ≤ 0.7 cos 45° fz = 0.495 fz).
  const Wrench w = sheared(0.03, 0.0, 0.6, 0.0);
  Solution s = makeSolution(*inner.program);
  for (Stack* stack : {&cone, &outer}) {
    stack->program->setWrench(w);
    Solution feasible = makeSolution(*stack->program);
    EXPECT_EQ(solveStackInstance(*stack, 0, feasible), Status::optimal) << feasible.reason;
  }
  inner.program->setWrench(w);
  ASSERT_EQ(solveStackInstance(inner, 0, s), Status::infeasible);
  ASSERT_TRUE(s.has_certificate);
  EXPECT_GT(infeasibilityMargin(*inner.program, s.certificate), 0.0);
  EXPECT_STREQ(infeasibilityCause(*inner.program, s.certificate),
               "shear beyond friction: the net force lies outside the friction cones");
  // Just inside the inner pyramid it is feasible again.
  inner.program->setWrench(sheared(0.03, 0.0, 0.49, 0.0));
  EXPECT_EQ(solveStackInstance(inner, 0, s), Status::optimal) << s.reason;
}

TEST(FrictionModel, TheConfigIsValidatedAndTheModelRecorded) {
  Registries registries = test::builtinRegistries();
  EXPECT_EQ(test::stackErrorOf(feetWith("{type: pyramid, facets: 4, inner: true}"), registries), "(loaded)");
  EXPECT_EQ(test::stackErrorOf(feetWith("cone"), registries), "(loaded)");
  const std::pair<const char*, const char*> bad[] = {
      {"{type: pyramid, facets: 2}", "friction_model.facets"},
      {"{type: pyramid, facets: 65}", "friction_model.facets"},
      {"{type: cone, facets: 4}", "friction_model.facets: only a pyramid has facets"},
      {"{type: prism}", "friction_model.type: expected cone or pyramid, not 'prism'"},
      {"prism", "friction_model: expected cone or pyramid, not 'prism'"},
      {"{type: pyramid, sides: 4}", "sides"},
      {"[4, true]", "friction_model"},
  };
  for (const auto& [model, message] : bad) {
    const std::string error = test::stackErrorOf(feetWith(model), registries);
    EXPECT_NE(error.find(message), std::string::npos) << model << " gave: " << error;
    EXPECT_NE(error.find("test.yaml:"), std::string::npos) << error;  // with its place
  }
  Stack stack = test::stackFromYaml(feetWith("{type: pyramid, facets: 8, inner: false}"), registries);
  EXPECT_EQ(stack.program->contacts()[0].frictionModel().name(), "pyramid8_outer");
  EXPECT_NE(stack.description.find("friction_model=\"pyramid8_outer\""), std::string::npos) << stack.description;
  EXPECT_NE(stack.description.find("0 friction cones, 8 friction pyramids"), std::string::npos) << stack.description;
}

TEST(FrictionModel, SolvingOnAPyramidAllocatesNothing) {
  Registries registries = test::builtinRegistries();
  Stack stack = test::stackFromYaml(feetWith("{type: pyramid, facets: 8}"), registries);
  Solution solution = makeSolution(*stack.program);
  for (int pass = 0; pass < 2; ++pass) {
    for (int k = 0; k < 200; ++k) {
      stack.program->setWrench(sheared(0.04 + 0.05 * std::sin(0.05 * k), 0.03 * std::cos(0.04 * k),
                                       0.3 * std::sin(0.02 * k), 0.2 * std::cos(0.03 * k)));
      counting = pass == 1;
      const Status status = solveStackInstance(stack, 0, solution);
      counting = false;
      ASSERT_EQ(status, Status::optimal) << "k = " << k << ": " << solution.reason;
    }
  }
  EXPECT_EQ(allocations.load(), 0);
}
