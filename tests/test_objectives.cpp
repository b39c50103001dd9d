// Conformance of every registered objective term: finite-difference
// derivatives, symmetric PSD Hessians, every output written (NaN pre-fill).
#include <gtest/gtest.h>

#include <random>

#include "forcedist/derivative_check.hpp"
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
    Program program(mixedContacts(), {item});
    const ObjectiveTerm& term = *program.terms()[0].term;
    ASSERT_GT(term.localSize(), 0);
    for (int trial = 0; trial < 20; ++trial) {
      VectorXd x(term.localSize());
      for (int i = 0; i < x.size(); ++i) x[i] = u(rng);
      const DerivativeReport r = checkDerivatives(term, x);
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
    Program program(mixedContacts(), {item});
    const ObjectiveTerm& term = *program.terms()[0].term;
    double value = 0;
    VectorXd wrong(term.localSize() + 1);
    EXPECT_FALSE(term.eval(wrong, value, nullptr, nullptr)) << name;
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
