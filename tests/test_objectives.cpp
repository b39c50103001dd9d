// Conformance of every registered objective term: finite-difference
// derivatives, symmetric PSD Hessians, every output written (NaN pre-fill).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "forcedist/derivative_check.hpp"
#include "forcedist/error.hpp"
#include "forcedist/program.hpp"
#include "test_support.hpp"

using namespace forcedist;

namespace {

std::vector<ContactModel> mixedContacts() {
  ContactCommon left;
  left.name = "left_foot";
  left.pose = Pose::fromRpy(Vector3d(0, 0.1, 0), Vector3d::Zero());
  left.effort_point = Vector3d(0, 0, 0.08);
  ConvexPolygon foot = ConvexPolygon::rectangle({0.22, 0.12}, {0.03, 0});
  std::vector<Vector3d> points;
  for (const Vector2d& v : foot.vertices()) points.emplace_back(v.x(), v.y(), 0);
  ContactCommon right = left;
  right.name = "right_foot";
  right.pose = Pose::fromRpy(Vector3d(0, -0.1, 0.02), Vector3d(0, -0.17, 0));
  ContactCommon hand;
  hand.name = "hand";
  hand.pose = Pose::fromRpy(Vector3d(0.4, 0, 0.9), Vector3d::Zero());
  hand.effort_point = Vector3d(0, 0, 0.05);
  ContactCommon knee;
  knee.name = "knee";
  knee.pose = Pose::fromRpy(Vector3d(0.2, 0.1, 0.0), Vector3d::Zero());
  return {ContactModel("polygon", left, points, foot), ContactModel("polygon", right, points, foot),
          ContactModel("point", hand, {Vector3d::Zero()}), ContactModel("point", knee, {Vector3d::Zero()})};
}

/// The program of one term over mixedContacts(); a term that needs a robot
/// gets the bundled humanoid in a random state, each contact's Jacobian taken
/// at a link of its own.
std::unique_ptr<Program> programOf(TermItem item, Registries& registries, std::mt19937& rng) {
  std::shared_ptr<Robot> robot;
  if (item.term->needsRobot()) robot = test::bundledRobot(registries);
  auto program = std::make_unique<Program>(mixedContacts(), std::vector<TermItem>{item}, robot);
  if (robot) {
    robot->setState(test::randomRobotState(*robot, rng));
    RobotInstance& instance = program->robotInstance();
    instance.tau = VectorXd::Random(robot->numDofs()) * 50;
    const char* links[] = {"left_foot", "right_foot", "right_hand", "left_shin"};
    for (size_t c = 0; c < program->contacts().size(); ++c)
      robot->pointJacobian(robot->findLink(links[c]), Vector3d(0.02, -0.01, -0.05), instance.contact_jacobians[c]);
    program->instanceChanged();
  }
  return program;
}

Params defaults(const std::vector<ParamSpec>& specs) {
  Params params;
  for (const ParamSpec& spec : specs) params.set(spec.name, spec.default_value);
  return params;
}

}  // namespace

TEST(ObjectiveConformance, EveryTermMatchesFiniteDifferences) {
  Registries registries = test::builtinRegistries();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-50.0, 200.0);
  ASSERT_FALSE(registries.objectives.names().empty());
  for (const std::string& name : registries.objectives.names()) {
    SCOPED_TRACE(name);
    const auto& plugin = registries.objectives.get(name);
    TermItem item{name, name, 1.0, plugin.build(defaults(plugin.params))};
    const std::unique_ptr<Program> owned = programOf(item, registries, rng);
    const Program& program = *owned;
    const TermBinding& term = *program.terms()[0].binding;
    ASSERT_GT(term.localSize(), 0);
    Program::Workspace workspace = program.makeWorkspace();  // joint_torque's: the robot state above
    program.refreshWorkspace(workspace);
    // Normal forces are drawn positive: a term may be defined only for
    // pushing contacts (cop_margin's perspective needs a positive load).
    std::vector<bool> is_normal(program.numVariables(), false);
    for (const ForceBlock& f : program.forces()) is_normal[f.offset + 2] = true;
    const std::vector<int>& indices = program.termIndices(0);
    for (int trial = 0; trial < 20; ++trial) {
      VectorXd x(term.localSize());
      for (int i = 0; i < x.size(); ++i) x[i] = is_normal[indices[i]] ? std::abs(u(rng)) : u(rng);
      const DerivativeReport r = checkDerivatives(term, x, 1e-5, workspace.terms[0].get());
      ASSERT_TRUE(r.evaluated);
      EXPECT_TRUE(r.outputs_written);
      EXPECT_LT(r.gradient_error, 1e-7);
      EXPECT_LT(r.hessian_error, 1e-7);
      EXPECT_LT(r.asymmetry, 1e-14);
      EXPECT_GT(r.min_eigenvalue, -1e-12);
    }
  }
}

TEST(ObjectiveConformance, TermsRejectWrongSizes) {
  Registries registries = test::builtinRegistries();
  for (const std::string& name : registries.objectives.names()) {
    const auto& plugin = registries.objectives.get(name);
    TermItem item{name, name, 1.0, plugin.build(defaults(plugin.params))};
    std::mt19937 rng(3);
    const std::unique_ptr<Program> program = programOf(item, registries, rng);
    const TermBinding& term = *program->terms()[0].binding;
    Program::Workspace workspace = program->makeWorkspace();
    program->refreshWorkspace(workspace);
    double value = 0;
    EXPECT_TRUE(term.eval(VectorXd::Ones(term.localSize()), value, nullptr, nullptr, workspace.terms[0].get())) << name;
    VectorXd wrong(term.localSize() + 1);
    EXPECT_FALSE(term.eval(wrong, value, nullptr, nullptr, workspace.terms[0].get())) << name;
  }
}

TEST(AnkleEffort, IsTheSquaredMomentAboutEachEffortPoint) {
  Registries registries = test::builtinRegistries();
  const auto& plugin = registries.objectives.get("ankle_effort");
  TermItem item{"ankle_effort", "ankle_effort", 2.5, plugin.build(defaults(plugin.params))};
  Program program(mixedContacts(), {item});
  // Default: the contacts with an effort point (both feet and the hand, not the knee).
  EXPECT_EQ(program.termIndices(0).size(), 3u * (4 + 4 + 1));
  VectorXd x = VectorXd::Random(program.numVariables()) * 100;
  double expected = 0;
  for (const ContactModel& contact : program.contacts()) {
    if (!contact.effortPoint()) continue;
    const int c = static_cast<int>(&contact - program.contacts().data());
    Vector3d moment = Vector3d::Zero();
    for (int j = 0; j < contact.numForces(); ++j)
      moment += (contact.forcePoints()[j] - *contact.effortPoint()).cross(
          Vector3d(x.segment<3>(program.contactOffset(c) + 3 * j)));
    expected += moment.squaredNorm();
  }
  Program::Workspace ws = program.makeWorkspace();
  double value = 0;
  ASSERT_TRUE(program.evalObjective(x, ws, value, nullptr, nullptr));
  EXPECT_NEAR(value, 2.5 * expected, 1e-9 * expected);
}

TEST(AnkleEffort, AxisWeightsWeighTheMomentAboutEachLocalAxis) {
  Registries registries = test::builtinRegistries();
  const auto& plugin = registries.objectives.get("ankle_effort");
  Params params = defaults(plugin.params);
  const Vector3d w(2.0, 0.5, 0.1);
  params.set("axis_weights", w);
  TermItem item{"ankle_effort", "ankle_effort", 1.0, plugin.build(params)};
  Program program(mixedContacts(), {item});
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-100, 100);
  VectorXd x(program.numVariables());
  for (int i = 0; i < x.size(); ++i) x[i] = u(rng);
  double expected = 0;
  for (size_t c = 0; c < program.contacts().size(); ++c) {
    const ContactModel& contact = program.contacts()[c];
    if (!contact.effortPoint()) continue;
    Vector3d moment = Vector3d::Zero();
    for (int j = 0; j < contact.numForces(); ++j)
      moment += (contact.forcePoints()[j] - *contact.effortPoint())
                    .cross(Vector3d(x.segment<3>(program.contactOffset(static_cast<int>(c)) + 3 * j)));
    expected += moment.dot(w.cwiseProduct(moment));
  }
  Program::Workspace ws = program.makeWorkspace();
  double value = 0;
  ASSERT_TRUE(program.evalObjective(x, ws, value, nullptr, nullptr));
  EXPECT_NEAR(value, expected, 1e-9 * expected);
  const TermBinding& term = *program.terms()[0].binding;
  VectorXd local(term.localSize());
  for (int i = 0; i < local.size(); ++i) local[i] = u(rng);
  const DerivativeReport r = checkDerivatives(term, local);
  EXPECT_LT(r.gradient_error, 1e-7);
  EXPECT_LT(r.hessian_error, 1e-7);
  EXPECT_GT(r.min_eigenvalue, -1e-12);  // still convex

  for (const Vector3d& bad : {Vector3d(-1, 1, 1), Vector3d(0, 0, 0)}) {
    params.set("axis_weights", bad);
    EXPECT_THROW(plugin.build(params), ParamError);
  }
}

TEST(ForceNorm, CoversOnlyTheListedContacts) {
  Registries registries = test::builtinRegistries();
  const auto& plugin = registries.objectives.get("force_norm");
  Params params = defaults(plugin.params);
  params.set("contacts", std::vector<std::string>{"hand", "knee"});
  TermItem item{"force_norm", "force_norm", 1.0, plugin.build(params)};
  Program program(mixedContacts(), {item});
  EXPECT_EQ(program.termIndices(0).size(), 6u);
  VectorXd x = VectorXd::Zero(program.numVariables());
  x.segment<3>(program.contactOffset(2)) = Vector3d(1, 2, 3);
  x.segment<3>(program.contactOffset(0)) = Vector3d(100, 100, 100);  // not penalised
  Program::Workspace ws = program.makeWorkspace();
  double value = 0;
  ASSERT_TRUE(program.evalObjective(x, ws, value, nullptr, nullptr));
  EXPECT_DOUBLE_EQ(value, 14.0);
}

TEST(ForceNorm, AxisWeightsWeighEachLocalComponent) {
  Registries registries = test::builtinRegistries();
  const auto& plugin = registries.objectives.get("force_norm");
  Params params = defaults(plugin.params);
  params.set("contacts", std::vector<std::string>{"hand"});
  params.set("axis_weights", Vector3d(1, 1, 0));  // shear only
  TermItem item{"force_norm", "force_norm", 1.0, plugin.build(params)};
  Program program(mixedContacts(), {item});
  VectorXd x = VectorXd::Zero(program.numVariables());
  x.segment<3>(program.contactOffset(2)) = Vector3d(1, 2, 300);
  Program::Workspace ws = program.makeWorkspace();
  double value = 0;
  ASSERT_TRUE(program.evalObjective(x, ws, value, nullptr, nullptr));
  EXPECT_DOUBLE_EQ(value, 5.0);  // the 300 N normal force costs nothing
  const DerivativeReport r = checkDerivatives(*program.terms()[0].binding, VectorXd::Constant(3, 7.0));
  EXPECT_LT(r.hessian_error, 1e-7);
  EXPECT_GT(r.min_eigenvalue, -1e-12);
  for (const Vector3d& bad : {Vector3d(-1, 1, 1), Vector3d(0, 0, 0)}) {
    params.set("axis_weights", bad);
    EXPECT_THROW(plugin.build(params), ParamError);
  }
}

TEST(ObjectiveTerms, UnknownContactNameIsAnError) {
  Registries registries = test::builtinRegistries();
  const auto& plugin = registries.objectives.get("force_norm");
  Params params = defaults(plugin.params);
  params.set("contacts", std::vector<std::string>{"tail"});
  TermItem item{"force_norm", "force_norm", 1.0, plugin.build(params)};
  try {
    Program program(mixedContacts(), {item});
    FAIL() << "expected TermBindError";
  } catch (const TermBindError& e) {
    EXPECT_EQ(e.field(), "contacts");
    EXPECT_NE(std::string(e.what()).find("unknown contact 'tail'"), std::string::npos);
  }
}

namespace {

// The paper's two penalties written out directly (eq. 22, 23), ε added to L.
double copMarginByHand(double rho0, double rho1, double r0, double r1, double epsilon,
                       const std::vector<double>& fz, double f_min, double F_max) {
  double load = epsilon;
  for (double f : fz) load += f;
  return rho0 * std::exp(-r0 * f_min) + rho1 * load * std::exp(r1 * (F_max / load - 1.0));
}

struct MarginFixture {
  Program program;
  const TermBinding& term() const { return *program.terms()[0].binding; }
};

MarginFixture marginProgram(const Params& params) {
  Registries registries = test::builtinRegistries();
  const auto& plugin = registries.objectives.get("cop_margin");
  return {Program(mixedContacts(), {TermItem{"cop_margin", "cop_margin", 1.0, plugin.build(params)}})};
}

Params marginParams() {
  Registries registries = test::builtinRegistries();
  return defaults(registries.objectives.get("cop_margin").params);
}

// Local layout of the term for one polygon contact: 12 forces, f_min, F_max.
VectorXd marginPoint(const std::vector<double>& fz, double f_min, double F_max, int contacts = 2) {
  VectorXd x = VectorXd::Zero(contacts * 14);
  for (int c = 0; c < contacts; ++c) {
    for (int j = 0; j < 4; ++j) {
      x[14 * c + 3 * j] = 0.1 * fz[j];
      x[14 * c + 3 * j + 1] = -0.05 * fz[j];
      x[14 * c + 3 * j + 2] = fz[j];
    }
    x[14 * c + 12] = f_min;
    x[14 * c + 13] = F_max;
  }
  return x;
}

}  // namespace

TEST(CopMargin, DeclaresTheAuxiliariesAndConstraintsOfEachPolygon) {
  MarginFixture f = marginProgram(marginParams());
  // Default: the two feet (polygons), not the hand or the knee (points).
  EXPECT_EQ(f.program.termIndices(0).size(), 2u * (12 + 2));
  EXPECT_EQ(f.program.numVariables(), f.program.numForceVariables() + 4);
  // Per foot: f_min ≤ fz_j for 4 vertices, F_max ≥ fz_k + fz_k' for 4 edges.
  int f_min_rows = 0, edge_rows = 0;
  for (const LinearRow& row : f.program.inequalities()) {
    if (!row.from_term) continue;
    if (row.indices.size() == 2) ++f_min_rows;
    if (row.indices.size() == 3) ++edge_rows;
  }
  EXPECT_EQ(f_min_rows, 8);
  EXPECT_EQ(edge_rows, 8);
  const auto& names = f.program.variableNames();
  EXPECT_NE(std::find(names.begin(), names.end(), "cop_margin.left_foot.f_min"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "cop_margin.right_foot.F_max"), names.end());
}

namespace {

// The term's value with `params` at the same point on both feet (NaN if eval fails).
double marginValue(const Params& params, const std::vector<double>& fz, double f_min, double F_max) {
  MarginFixture f = marginProgram(params);
  double value = 0;
  if (!f.term().eval(marginPoint(fz, f_min, F_max), value, nullptr, nullptr)) return std::nan("");
  return value;
}

}  // namespace

TEST(CopMargin, ValueIsThePapersTwoPenalties) {
  Params params = marginParams();
  params.set("rho0", 5000.0);
  params.set("rho1", 10.0);
  params.set("r0", 0.2);
  params.set("r1", 30.0);
  const std::vector<double> fz = {80, 60, 20, 90};
  const double value = marginValue(params, fz, 15, 160);
  EXPECT_NEAR(value, 2 * copMarginByHand(5000, 10, 0.2, 30, 1e-3, fz, 15, 160), 1e-12 * value);
}

TEST(CopMargin, NamingOnlyR1GivesThePapersGuidance) {
  Params params = marginParams();
  params.set("r1", 60.0);
  const std::vector<double> fz = {100, 150, 120, 130};
  const double value = marginValue(params, fz, 90, 280);
  // r0 = r1 / 150, ρ0 = ρ1 × foot_load = 10 × 500.
  EXPECT_NEAR(value, 2 * copMarginByHand(5000, 10, 60.0 / 150, 60, 1e-3, fz, 90, 280), 1e-12 * value);
}

TEST(CopMargin, DerivativesHoldDownToAnUnloadedContact) {
  MarginFixture f = marginProgram(marginParams());
  // From a loaded foot to one that carries (almost) nothing: L → 0 with
  // F_max ≤ L, as at an optimum, and with F_max far above L, as in early iterates.
  struct Case {
    double load, f_min_ratio, F_max_ratio, step, tolerance;
  };
  for (const Case& c : {Case{400, 0.1, 0.6, 1e-5, 1e-7}, Case{1, 0.2, 0.55, 1e-6, 1e-7},
                        Case{1e-2, 0.2, 0.9, 1e-8, 1e-5}, Case{1e-6, 0.2, 0.5, 1e-6, 1e-7},
                        Case{0, 0, 0, 1e-6, 1e-7}, Case{50, -2.0, 3.0, 1e-6, 1e-6}}) {
    SCOPED_TRACE(c.load);
    const std::vector<double> fz = {0.3 * c.load, 0.2 * c.load, 0.1 * c.load, 0.4 * c.load};
    const VectorXd x = marginPoint(fz, c.f_min_ratio * c.load, c.F_max_ratio * c.load);
    const DerivativeReport r = checkDerivatives(f.term(), x, c.step);
    ASSERT_TRUE(r.evaluated);
    EXPECT_TRUE(r.outputs_written);
    EXPECT_LT(r.gradient_error, c.tolerance);
    EXPECT_LT(r.hessian_error, c.tolerance);
    EXPECT_LT(r.asymmetry, 1e-14);
    EXPECT_GT(r.min_eigenvalue, -1e-12);
    double value = 0;
    VectorXd gradient(x.size());
    TermHessian hessian = f.term().makeHessian();
    ASSERT_TRUE(f.term().eval(x, value, &gradient, &hessian));
    EXPECT_TRUE(std::isfinite(value) && gradient.allFinite() && hessian.allFinite());
  }
}

TEST(CopMargin, StaysFiniteFarFromTheOptimumAndFailsOnlyOnPulling) {
  MarginFixture f = marginProgram(marginParams());
  double value = 0;
  VectorXd gradient(28);
  TermHessian hessian = f.term().makeHessian();
  // f_min = −10 kN and F_max = 1000 × L: the exponentials' continuation keeps it finite.
  VectorXd x = marginPoint({10, 10, 10, 10}, -1e4, 4e4);
  ASSERT_TRUE(f.term().eval(x, value, &gradient, &hessian));
  EXPECT_TRUE(std::isfinite(value) && gradient.allFinite() && hessian.allFinite());
  const DerivativeReport r = checkDerivatives(f.term(), x, 1e-7);
  EXPECT_LT(r.gradient_error, 1e-6);
  EXPECT_GT(r.min_eigenvalue, -1e-12);
  // A contact pulling overall (L + ε ≤ 0) is outside the term's domain.
  x = marginPoint({-1, -1, -1, -1}, 0, 0);
  EXPECT_FALSE(f.term().eval(x, value, &gradient, &hessian));
  x = marginPoint({std::nan(""), 1, 1, 1}, 0, 1);
  EXPECT_FALSE(f.term().eval(x, value, &gradient, &hessian));
}

TEST(CopMargin, StartsItsAuxiliariesInsideTheirConstraints) {
  MarginFixture f = marginProgram(marginParams());
  VectorXd x = marginPoint({80, 60, 20, 90}, -500, 1e4);
  f.term().startAuxiliaries(x);
  for (int c = 0; c < 2; ++c) {
    EXPECT_LT(x[14 * c + 12], 20.0);
    EXPECT_GT(x[14 * c + 12], 20.0 - 5.0);
    EXPECT_GT(x[14 * c + 13], 170.0);  // the largest edge: 80 + 90 (vertices 0 and 3 are adjacent)
    EXPECT_LT(x[14 * c + 13], 170.0 + 5.0);
    EXPECT_EQ(x[14 * c + 2], 80.0);  // forces untouched
  }
}

TEST(CopMargin, APointContactIsRejectedByName) {
  Params params = marginParams();
  params.set("contacts", std::vector<std::string>{"left_foot", "hand"});
  try {
    marginProgram(params);
    FAIL() << "expected TermBindError";
  } catch (const TermBindError& e) {
    EXPECT_EQ(e.field(), "contacts");
    EXPECT_NE(std::string(e.what()).find("'hand' is a point contact"), std::string::npos) << e.what();
  }
}

namespace {

/// Two surface contacts (the Foot CoPs form), the 22 × 12 cm feet, with cop_margin at `params`.
MarginFixture surfaceMarginProgram(const Params& params) {
  Registries registries = test::builtinRegistries();
  Stack feet = test::stackFromYaml(R"(
contacts:
  - {name: left_foot, type: surface, position: [0, 0.1, 0], rectangle: [0.22, 0.12], rectangle_center: [0.03, 0], friction: 0.7}
  - {name: right_foot, type: surface, position: [0, -0.1, 0], rectangle: [0.22, 0.12], rectangle_center: [0.03, 0], friction: 0.7}
objectives: [{type: force_norm}]
solver: {type: ipopt}
)", registries);
  const auto& plugin = registries.objectives.get("cop_margin");
  return {Program(feet.program->contacts(), {TermItem{"cop_margin", "cop_margin", 1.0, plugin.build(params)}})};
}

}  // namespace

TEST(CopMargin, OverASurfaceContactItIsTheLoadTimesEachEdgesPenaltyOfTheCopsDistance) {
  MarginFixture f = surfaceMarginProgram(marginParams());
  const TermBinding& term = f.term();
  EXPECT_FALSE(term.isConvex());  // ℓ times a function of the CoP: for NLP solvers, like the Foot CoPs form
  EXPECT_EQ(f.program.numVariables(), f.program.numForceVariables());  // no auxiliaries, no rows
  ASSERT_EQ(term.localSize(), 12);  // per foot [fx fy fz cop_x cop_y normal_moment]
  const double rho1 = 10, r1 = 30, eps = 1e-3;
  // At the rectangle's centre every edge is half its width away: e^{−r1/2} each;
  // on the front edge that edge's penalty is e^0 = 1, the back one's e^{−r1}.
  VectorXd x = VectorXd::Zero(12);
  x << 5, -3, 300, 0.03, 0.0, 0.4, 2, 1, 100, 0.14, 0.0, -0.2;
  double value = 0;
  ASSERT_TRUE(term.eval(x, value, nullptr, nullptr));
  const double centre = 4 * std::exp(-r1 / 2);
  const double front = 1 + std::exp(-r1) + 2 * std::exp(-r1 / 2);
  EXPECT_NEAR(value, rho1 * (300 + eps) * centre + rho1 * (100 + eps) * front, 1e-12 * value);
  // Derivatives against finite differences, from loaded to nearly unloaded feet, CoPs inside and out.
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 40; ++trial) {
    for (int c = 0; c < 2; ++c) {
      const double fz = trial < 20 ? 300 * std::abs(u(rng)) + 1 : 1e-2 * std::abs(u(rng));
      x.segment<6>(6 * c) << 50 * u(rng), 50 * u(rng), fz, 0.03 + 0.15 * u(rng), 0.09 * u(rng), u(rng);
    }
    // (A small step: the step is relative to the forces, hundreds of N, and the
    // penalty's rate in the CoP is r1 / width ≈ 250 per m.)
    const DerivativeReport r = checkDerivatives(term, x, 1e-8);
    ASSERT_TRUE(r.evaluated) << "trial " << trial;
    EXPECT_TRUE(r.outputs_written);
    EXPECT_LT(r.gradient_error, 1e-7) << "trial " << trial;
    EXPECT_LT(r.hessian_error, 1e-6) << "trial " << trial;
    EXPECT_LT(r.asymmetry, 1e-14);
  }
  x[2] = -1;  // a pulling foot is outside the term's domain
  EXPECT_FALSE(term.eval(x, value, nullptr, nullptr));
}

TEST(CopMargin, OverSurfaceContactsIpoptKeepsTheFootCopsCopsOffTheEdges) {
  Registries registries = test::builtinRegistries();
  const std::string feet = R"(
contacts:
  - {name: left_foot, type: surface, position: [0, 0.1, 0], rectangle: [0.22, 0.12], rectangle_center: [0.03, 0], friction: 0.7, effort_point: [0, 0, 0.08]}
  - {name: right_foot, type: surface, position: [0, -0.1, 0], rectangle: [0.22, 0.12], rectangle_center: [0.03, 0], friction: 0.7, effort_point: [0, 0, 0.08]}
solver: {type: ipopt}
objectives:
  - {type: ankle_effort}
)";
  Stack plain = test::stackFromYaml(feet, registries);
  Stack margin = test::stackFromYaml(feet + "  - {type: cop_margin, r1: 30}\n", registries);
  Solution a = makeSolution(*plain.program), b = makeSolution(*margin.program);
  double plain_worst = 1, margin_worst = 1;
  for (int k = 0; k < 12; ++k) {
    // The weight over a ZMP that walks from the toes' side to the heels' (x from 0.12 to −0.06 m).
    const double zmp = 0.12 - 0.18 * k / 11.0;
    Wrench w;
    w.force = Vector3d(0, 0, 600);
    w.moment = Vector3d(zmp, 0.02, 0).cross(w.force);
    plain.program->setWrench(w);
    margin.program->setWrench(w);
    ASSERT_TRUE(isFeasible(solveStackInstance(plain, 0, a))) << a.reason;
    ASSERT_TRUE(isFeasible(solveStackInstance(margin, 0, b))) << b.reason;
    EXPECT_LT(b.wrench_residual, 1e-8);
    for (int c = 0; c < 2; ++c) {
      plain_worst = std::min(plain_worst, a.contacts[c].cop_margin);
      margin_worst = std::min(margin_worst, b.contacts[c].cop_margin);
      EXPECT_GE(b.contacts[c].cop_margin, -1e-9);  // inside its foot
    }
  }
  EXPECT_LT(plain_worst, 1e-3);     // ankle effort alone puts a CoP on an edge…
  EXPECT_GT(margin_worst, 10e-3);   // …the margin term keeps every CoP 1 cm inside
}

TEST(CopTracking, IsTheLoadWeightedDistanceOfEachCopToItsPointAndPullsTheCopsThere) {
  Registries registries = test::builtinRegistries();
  const auto& plugin = registries.objectives.get("cop_tracking");
  Params params = defaults(plugin.params);
  params.set("point", Vector2d(0.05, 0.01));
  TermItem item{"cop_tracking", "cop_tracking", 1.0, plugin.build(params)};
  Program program(mixedContacts(), {item});
  const TermBinding& term = *program.terms()[0].binding;
  // Vertex forces of both feet, then (L ‖CoP − c‖)² by hand.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(1.0, 100.0);
  VectorXd x(term.localSize());
  for (int i = 0; i < x.size(); ++i) x[i] = u(rng);
  double expected = 0;
  const ConvexPolygon foot = ConvexPolygon::rectangle({0.22, 0.12}, {0.03, 0});
  for (int c = 0; c < 2; ++c) {
    double load = 0;
    Vector2d moment = Vector2d::Zero();
    for (int j = 0; j < 4; ++j) {
      const double fz = x[12 * c + 3 * j + 2];
      load += fz;
      moment += fz * foot.vertices()[static_cast<size_t>(j)];
    }
    expected += std::pow(load * (moment / load - Vector2d(0.05, 0.01)).norm(), 2);
  }
  double value = 0;
  ASSERT_TRUE(term.eval(x, value, nullptr, nullptr));
  EXPECT_NEAR(value, expected, 1e-9 * expected);

  // In a stack: a ZMP at the point lets both CoPs sit exactly on it.
  Stack stack = test::stackFromYaml("contacts:\n" + test::twoFeetContacts() + R"(  - {name: hand, type: point, position: [0.4, 0, 0.9], friction: 0.5}
objectives:
  - {type: cop_tracking, point: [0.05, 0.0]}
  - {type: force_norm, weight: 1.0e-3, contacts: [hand]}
)",
                                    registries);
  Wrench w;
  w.force = Vector3d(0, 0, 588.6);
  w.moment = Vector3d(0, -588.6 * 0.05, 0);
  stack.program->setWrench(w);
  Solution s = makeSolution(*stack.program);
  ASSERT_EQ(solveStackInstance(stack, 0, s), Status::optimal) << s.reason;
  for (int c = 0; c < 2; ++c) EXPECT_LT((s.contacts[static_cast<size_t>(c)].cop - Vector2d(0.05, 0)).norm(), 1e-6);
  // Point contacts have no CoP to move.
  params.set("contacts", std::vector<std::string>{"hand"});
  TermItem hand{"cop_tracking", "cop_tracking", 1.0, plugin.build(params)};
  EXPECT_THROW(Program(mixedContacts(), {hand}), TermBindError);
}

TEST(ForceRate, PenalisesTheChangeFromThePreviousAnswerAndBothSolversAgree) {
  Registries registries = test::builtinRegistries();
  const std::string body = "contacts:\n" + test::twoFeetContacts() + R"(objectives:
  - {type: ankle_effort}
  - {type: force_rate, weight: 0.05}
)";
  Stack ip = test::stackFromYaml(body, registries);
  Stack ipopt = test::stackFromYaml(body + "solver: {type: ipopt}\n", registries);
  Solution a = makeSolution(*ip.program), b = makeSolution(*ipopt.program);
  Wrench w;
  w.force = Vector3d(0, 0, 588.6);
  double previous_split = 0;
  for (int k = 0; k < 6; ++k) {
    w.moment = Vector3d(588.6 * (k % 2 ? 0.06 : -0.06), -588.6 * 0.03, 0);  // the ZMP jumping from foot to foot
    ip.program->setWrench(w);
    ipopt.program->setWrench(w);
    const VectorXd before = ip.program->previousAnswer();
    ASSERT_EQ(solveStackInstance(ip, k, a), Status::optimal) << a.reason;
    ASSERT_EQ(solveStackInstance(ipopt, k, b), Status::optimal) << b.reason;
    EXPECT_NEAR(a.objective, b.objective, 1e-6 * std::max(1.0, b.objective)) << k;
    EXPECT_EQ(ip.program->previousAnswer(), a.x);  // handed on for the next instance
    const double split = a.contacts[0].normal_force - a.contacts[1].normal_force;
    if (k > 1) {
      // Smoothed: the split moves less than without the rate term would (all load on one foot: ±588.6 N).
      EXPECT_LT(std::abs(split - previous_split), 0.9 * 2 * 588.6);
      EXPECT_GT((a.x - before).norm(), 0.0);
    }
    previous_split = split;
  }
}
