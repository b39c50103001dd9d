#include <gtest/gtest.h>

#include "forcedist/error.hpp"
#include "test_support.hpp"

using namespace forcedist;

namespace {
const char* kStack = R"(
contacts:
  - {name: foot, type: polygon, position: [0, 0, 0], friction: 0.6, %s}
  - {name: hand, type: point, position: [0.3, 0, 1.0], friction: 0.5, min_normal_force: 5, max_normal_force: 80}
objectives: [{type: force_norm}]
)";
std::string stack(const std::string& foot) {
  char buf[1024];
  std::snprintf(buf, sizeof buf, kStack, foot.c_str());
  return buf;
}
}  // namespace

TEST(PolygonContact, VerticesBecomeForcePointsInOrder) {
  Registries r = test::builtinRegistries();
  Stack s = test::stackFromYaml(stack("vertices: [[0.1, 0.05], [-0.1, 0.05], [-0.1, -0.05], [0.1, -0.05]]"), r);
  const ContactModel& foot = s.program->contacts()[0];
  ASSERT_EQ(foot.numForces(), 4);
  EXPECT_TRUE(foot.forcePoints()[1].isApprox(Vector3d(-0.1, 0.05, 0)));
  ASSERT_NE(foot.polygon(), nullptr);
  EXPECT_EQ(s.program->numForces(), 5);  // four vertices and the hand
}

TEST(PolygonContact, RectangleShorthand) {
  Registries r = test::builtinRegistries();
  Stack s = test::stackFromYaml(stack("rectangle: [0.2, 0.1], rectangle_center: [0.05, 0]"), r);
  const ContactModel& foot = s.program->contacts()[0];
  EXPECT_TRUE(foot.forcePoints()[0].isApprox(Vector3d(0.15, 0.05, 0)));
}

TEST(PointContact, NormalForceBoundsBecomeLinearRows) {
  Registries r = test::builtinRegistries();
  Stack s = test::stackFromYaml(stack("rectangle: [0.2, 0.1]"), r);
  const auto& rows = s.program->inequalities();
  ASSERT_EQ(rows.size(), 2u);
  // −fz ≤ −5 and fz ≤ 80 on the hand's only force.
  EXPECT_EQ(rows[0].indices, std::vector<int>{14});
  EXPECT_DOUBLE_EQ(rows[0].rhs, -5);
  EXPECT_DOUBLE_EQ(rows[1].rhs, 80);
  EXPECT_EQ(s.program->contacts()[1].polygon(), nullptr);
}

TEST(PolygonContact, NeedsExactlyOneShape) {
  Registries r = test::builtinRegistries();
  try {
    test::stackFromYaml(stack("rectangle: [0.2, 0.1], vertices: [[0, 0], [1, 0], [0, 1]]"), r);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("exactly one of `vertices` and `rectangle`"), std::string::npos);
  }
}

// Terms and solvers ask a contact what it is (its attributes), never its type's name.
TEST(ContactModel, AttributesSayWhatEachBuiltInContactIs) {
  Registries r = test::builtinRegistries();
  Stack s = test::stackFromYaml(stack("rectangle: [0.2, 0.1]"), r);
  const ContactModel& foot = s.program->contacts()[0];
  const ContactModel& hand = s.program->contacts()[1];
  EXPECT_TRUE(foot.hasVertexForces());
  EXPECT_TRUE(foot.momentIsLinear());
  EXPECT_EQ(foot.copVariables(), nullptr);
  EXPECT_FALSE(hand.hasVertexForces());  // no polygon
  EXPECT_TRUE(hand.momentIsLinear());
  EXPECT_EQ(hand.copVariables(), nullptr);
  Stack cops = test::stackFromYaml(
      "contacts:\n  - {name: sole, type: surface, position: [0, 0, 0], rectangle: [0.2, 0.1], friction: 0.6}\n"
      "objectives: [{type: force_norm}]\nsolver: {type: ipopt}\n",
      r);
  const ContactModel& sole = cops.program->contacts()[0];
  EXPECT_FALSE(sole.hasVertexForces());
  EXPECT_FALSE(sole.momentIsLinear());
  ASSERT_NE(sole.copVariables(), nullptr);
  // The indices name the variables the contact declares.
  const std::vector<std::string>& names = cops.program->variableNames();
  EXPECT_EQ(names[sole.copVariables()->x], "sole.cop_x");
  EXPECT_EQ(names[sole.copVariables()->y], "sole.cop_y");
  EXPECT_EQ(names[sole.copVariables()->normal_moment], "sole.normal_moment");
}

TEST(ContactModel, AVariableCopMustBeOneForcesExtraOnAPolygon) {
  ContactCommon common;
  common.name = "c";
  ConvexPolygon square({Vector2d(0.1, 0.1), Vector2d(-0.1, 0.1), Vector2d(-0.1, -0.1), Vector2d(0.1, -0.1)});
  ContactExtras extras;
  extras.variables = {{"cop_x", Vector3d::Zero(), true, 0}, {"cop_y", Vector3d::Zero(), true, 0}, {"n", Vector3d::UnitZ(), false, 0}};
  extras.cop = ContactExtras::CopVariables{3, 4, 5};
  EXPECT_NO_THROW(ContactModel("custom", common, {Vector3d::Zero()}, square, extras));
  EXPECT_THROW(ContactModel("custom", common, {Vector3d::Zero()}, std::nullopt, extras), std::invalid_argument);
  ContactExtras on_a_force = extras;
  on_a_force.cop = ContactExtras::CopVariables{2, 4, 5};  // fz is not an extra
  EXPECT_THROW(ContactModel("custom", common, {Vector3d::Zero()}, square, on_a_force), std::invalid_argument);
  ContactExtras beyond = extras;
  beyond.cop = ContactExtras::CopVariables{3, 4, 6};
  EXPECT_THROW(ContactModel("custom", common, {Vector3d::Zero()}, square, beyond), std::invalid_argument);
}
