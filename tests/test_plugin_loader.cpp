// Plugins from shared libraries: the example term loaded from a config and
// used, and every loader failure path exercised by a deliberately broken library.
#include <gtest/gtest.h>

#include "forcedist/error.hpp"
#include "forcedist/plugin_loader.hpp"
#include "test_support.hpp"

using namespace forcedist;

namespace {
std::string library(const std::string& name) {
  return std::string(FORCEDIST_TEST_PLUGIN_DIR) + "/lib" + name + ".so";
}
std::string loadError(const std::string& name) {
  Registries registries = test::builtinRegistries();
  try {
    loadPlugin(library(name), registries);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(PluginLoader, TermFromASharedLibraryIsLoadedFromTheConfigAndUsed) {
  Registries registries = test::builtinRegistries();
  const std::string yaml = "plugins: [" + library("forcedist_shear_penalty") + R"(]
contacts:
  - {name: left, type: polygon, position: [0, 0.1, 0], rectangle: [0.2, 0.1], friction: 0.7, effort_point: [0, 0, 0.08]}
  - {name: right, type: polygon, position: [0, -0.1, 0], rectangle: [0.2, 0.1], friction: 0.7, effort_point: [0, 0, 0.08]}
objectives:
  - {type: ankle_effort}
  - {type: shear_penalty, weight: 1000.0}
)";
  Stack stack = test::stackFromYaml(yaml, registries);
  ASSERT_TRUE(registries.objectives.has("shear_penalty"));
  EXPECT_EQ(registries.objectives.get("shear_penalty").origin, library("forcedist_shear_penalty"));
  Program& program = *stack.program;
  Wrench w;
  w.force = Vector3d(30, 0, 600);
  program.setWrench(w);
  Solution solution = makeSolution(program);
  ASSERT_EQ(solveInstance(program, *stack.solver, solution), Status::optimal) << solution.reason;
  // A dominant shear penalty spreads the 30 N of shear evenly over the 8
  // vertices (the least-squares split); ankle effort alone would not.
  for (const ContactResult& c : solution.contacts)
    for (const Vector3d& f : c.point_forces) {
      EXPECT_NEAR(f.x(), 30.0 / 8, 0.05);
      EXPECT_NEAR(f.y(), 0.0, 0.05);
    }
}

// On a surface contact the term sees the force and, after it, the CoP
// variables: it penalises the shear alone (value and derivatives by hand).
TEST(PluginLoader, ThePluginTermReadsASurfaceContactsForceNotItsCop) {
  Registries registries = test::builtinRegistries();
  const std::string yaml = "plugins: [" + library("forcedist_shear_penalty") + R"(]
contacts:
  - {name: sole, type: surface, position: [0, 0, 0], rectangle: [0.2, 0.1], friction: 0.7}
  - {name: hand, type: point, position: [0.3, 0, 1], friction: 0.5}
objectives:
  - {type: shear_penalty}
solver: {type: ipopt}
)";
  Stack stack = test::stackFromYaml(yaml, registries);
  const Program& program = *stack.program;
  ASSERT_EQ(program.terms().size(), 1u);
  const TermBinding& term = *program.terms()[0].binding;
  ASSERT_EQ(term.localSize(), 6 + 3);  // [f | cop_x cop_y n_z] and the hand's force
  VectorXd x(9);
  x << 3, -4, 100, 0.05, -0.02, 0.7, 1, 2, 30;
  double value = 0;
  VectorXd gradient(9);
  TermHessian hessian = term.makeHessian();
  ASSERT_TRUE(term.eval(x, value, &gradient, &hessian));
  EXPECT_DOUBLE_EQ(value, 3 * 3 + 4 * 4 + 1 * 1 + 2 * 2);
  VectorXd expected_gradient(9);
  expected_gradient << 6, -8, 0, 0, 0, 0, 2, 4, 0;
  EXPECT_TRUE(gradient.isApprox(expected_gradient)) << gradient.transpose();
  EXPECT_EQ(hessian.toDense().diagonal().transpose(), (VectorXd(9) << 2, 2, 0, 0, 0, 0, 2, 2, 0).finished().transpose());
}

// The plugin picks contacts with the public helper the built-in terms use:
// an unknown name is refused with the field and the contacts there are.
TEST(PluginLoader, ThePluginTermRefusesAnUnknownContactByName) {
  Registries registries = test::builtinRegistries();
  const std::string yaml = "plugins: [" + library("forcedist_shear_penalty") + R"(]
contacts:
  - {name: left, type: polygon, position: [0, 0.1, 0], rectangle: [0.2, 0.1], friction: 0.7}
objectives:
  - {type: shear_penalty, contacts: [lft]}
)";
  try {
    test::stackFromYaml(yaml, registries);
    ADD_FAILURE() << "unknown contact accepted";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("contacts"), std::string::npos) << what;
    EXPECT_NE(what.find("unknown contact 'lft'; contacts are: left"), std::string::npos) << what;
  }
}

TEST(PluginLoader, MissingLibrary) {
  EXPECT_NE(loadError("no_such_plugin").find("cannot load plugin library"), std::string::npos);
}

TEST(PluginLoader, LibraryWithoutEntryPoints) {
  EXPECT_NE(loadError("forcedist_broken_no_entry").find("is not a forcedist plugin"), std::string::npos);
}

TEST(PluginLoader, WrongAbiVersion) {
  EXPECT_NE(loadError("forcedist_broken_wrong_abi").find("rebuild it"), std::string::npos);
}

TEST(PluginLoader, ThrowingRegistration) {
  EXPECT_NE(loadError("forcedist_broken_throws").find("refuses to register"), std::string::npos);
}

TEST(PluginLoader, DuplicateNameIsAnError) {
  const std::string e = loadError("forcedist_broken_duplicate");
  EXPECT_NE(e.find("'ankle_effort' is registered twice"), std::string::npos) << e;
}
