// The DART verification run: scenario (b) for 2 s passes every criterion with
// physics agreeing with the plan; its negative controls fail on the criterion
// that names their fault; bad scenarios fail at their file, line and field.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

#include "forcedist/error.hpp"
#include "forcedist/simulation/simulation.hpp"
#include "test_support.hpp"

using namespace forcedist;
using namespace forcedist::simulation;

namespace {

constexpr double kShortRun = 2.0;  ///< s: long enough for (b)'s CoM to pass the toes

const CriterionResult& criterion(const SimulationResult& r, const std::string& name) {
  for (const CriterionResult& c : r.criteria)
    if (c.name == name) return c;
  throw std::runtime_error("no criterion " + name);
}

SimulationResult run(const std::string& scenario_path, double duration) {
  Registries registries = test::builtinRegistries();
  Scenario scenario = loadScenario(test::sourcePath(scenario_path), registries);
  scenario.duration = duration;
  return simulate(scenario, nullptr);
}

std::string scenarioError(const std::string& text) {
  const std::string path = test::sourcePath("examples/scenarios/test_scenario_" + std::to_string(getpid()) + ".yaml");
  std::ofstream(path) << text;
  Registries registries = test::builtinRegistries();
  std::string message = "(loaded)";
  try {
    loadScenario(path, registries);
  } catch (const ConfigError& e) {
    message = e.what();
  }
  std::remove(path.c_str());
  return message;
}

const char* kHeader =
    "stack: ../stacks/humanoid/hand_on_table.yaml\n"
    "initial:\n"
    "  contacts:\n"
    "    left_foot: {position: [0, 0.09, 0]}\n"
    "    right_foot: {position: [0, -0.09, 0]}\n";

}  // namespace

TEST(Simulation, HandOnTableAgreesWithThePlan) {
  const SimulationResult r = run("examples/scenarios/hand_on_table_reaching.yaml", kShortRun);
  ASSERT_TRUE(r.completed) << r.failure;
  EXPECT_EQ(r.ticks, 2000);
  for (const CriterionResult& c : r.criteria) EXPECT_TRUE(c.passed) << c.name << " = " << c.value << " > " << c.threshold;
  EXPECT_TRUE(r.passed());
  // The hand carries load: the scenario is not double support in disguise.
  const ContactTrace& hand = r.contacts[2];
  EXPECT_GT(hand.measured_normal.back(), 50.0);
  EXPECT_NEAR(hand.measured_normal.back(), hand.planned_normal.back(), 0.01 * hand.planned_normal.back());
}

TEST(Simulation, WithoutTheHandTheDistributionFailsAndSaysSo) {
  const SimulationResult r = run("examples/scenarios/negative_controls/without_hand.yaml", kShortRun);
  EXPECT_FALSE(r.passed());
  const CriterionResult& unsolved = criterion(r, "distribution.unsolved_ticks");
  EXPECT_FALSE(unsolved.passed);
  EXPECT_NE(unsolved.unit.find("infeasible"), std::string::npos) << unsolved.unit;
}

TEST(Simulation, ASlipperyTableMakesThePalmSlip) {
  // The palm slides off at once; in the first 0.3 s the feet still hold, so
  // the criterion that fails first names the fault: the hand's.
  const SimulationResult r = run("examples/scenarios/negative_controls/slippery_table.yaml", 0.3);
  EXPECT_FALSE(r.passed());
  EXPECT_FALSE(criterion(r, "right_hand.slip").passed);
  EXPECT_TRUE(criterion(r, "left_foot.slip").passed);
  EXPECT_TRUE(criterion(r, "right_foot.slip").passed);
}

TEST(Simulation, BadScenariosNameTheirFileLineAndField) {
  std::string e = scenarioError(std::string(kHeader) + "    right_hand: {position: [0.40, -0.22, 0.85]}\nduration: -1\n");
  EXPECT_NE(e.find(":7:"), std::string::npos) << e;
  EXPECT_NE(e.find("duration: must be ≥ 0"), std::string::npos) << e;

  e = scenarioError(kHeader);  // the hand has no start pose
  EXPECT_NE(e.find("initial.contacts.right_hand: missing"), std::string::npos) << e;

  e = scenarioError(std::string(kHeader) + "    right_hand: {position: [0.40, -0.22, 0.85]}\n    knee: {position: [0, 0, 0]}\n");
  EXPECT_NE(e.find("initial.contacts.knee: the stack has no contact 'knee'"), std::string::npos) << e;

  e = scenarioError(std::string(kHeader) +
                    "    right_hand: {position: [0.40, -0.22, 0.85]}\n"
                    "motion:\n  points: [{link: left_palm, windows: []}]\n");
  EXPECT_NE(e.find("motion.points[0].link: the robot has no link 'left_palm'"), std::string::npos) << e;

  e = scenarioError(std::string(kHeader) + "    right_hand: {position: [0.40, -0.22, 0.85]}\nwrold: {}\n");
  EXPECT_NE(e.find("scenario.wrold: unknown key"), std::string::npos) << e;

  // A list or a map as a key is named where it is, not "bad conversion".
  e = scenarioError(std::string(kHeader) + "    right_hand: {position: [0.40, -0.22, 0.85]}\n? [a, b]\n: 1\n");
  EXPECT_NE(e.find(":7:"), std::string::npos) << e;
  EXPECT_NE(e.find("expected a name as the key"), std::string::npos) << e;
  e = scenarioError(std::string(kHeader) + "    right_hand: {position: [0.40, -0.22, 0.85]}\n"
                    "  posture: {? {a: 1} : 0.2}\n");
  EXPECT_NE(e.find("initial.posture: expected a name as the key"), std::string::npos) << e;

  // A start the robot cannot reach is bad input, found before the run.
  Registries registries = test::builtinRegistries();
  Scenario far = loadScenario(test::sourcePath("examples/scenarios/hand_on_table_reaching.yaml"), registries);
  far.contact_start[2].position.x() = 2.0;
  try {
    simulate(far, nullptr);
    ADD_FAILURE() << "placed a hand 2 m ahead";
  } catch (const ConfigError& error) {
    EXPECT_NE(std::string(error.what()).find("cannot reach every contact's start pose"), std::string::npos) << error.what();
  }
}

TEST(Simulation, CliExitCodesAndOutputs) {
  const std::string dir = std::string(FORCEDIST_BINARY_DIR) + "/test_simulation_" + std::to_string(getpid());
  std::system(("mkdir -p " + dir).c_str());
  auto cli = [&](const std::string& args) {
    const int status = std::system((std::string(FORCEDIST_CLI) + " " + args + " >" + dir + "/out.txt 2>&1").c_str());
    return WEXITSTATUS(status);
  };
  EXPECT_EQ(cli("simulate " + test::sourcePath("examples/scenarios/negative_controls/without_hand.yaml") +
                " --duration 2 --log " + dir + "/log.jsonl --plot " + dir + "/plot.svg"),
            3);
  std::ifstream out(dir + "/out.txt");
  std::stringstream text;
  text << out.rdbuf();
  EXPECT_NE(text.str().find("FAIL distribution.unsolved_ticks"), std::string::npos) << text.str();
  std::ifstream log(dir + "/log.jsonl");
  std::string first;
  ASSERT_TRUE(std::getline(log, first));
  EXPECT_NE(first.find("\"measured_force\""), std::string::npos) << first;
  std::ifstream svg(dir + "/plot.svg");
  std::stringstream plot;
  plot << svg.rdbuf();
  EXPECT_NE(plot.str().find("<polyline"), std::string::npos);
  EXPECT_EQ(cli("simulate " + test::sourcePath("examples/scenarios/hand_on_table_reaching.yaml") + " --duration 0.5"), 0);
  EXPECT_EQ(cli("simulate " + test::sourcePath("examples/stacks/humanoid/double_support.yaml")), 2);  // a stack, not a scenario
}

TEST(Simulation, AnotherHumanoidOnSphereSolesAgreesWithThePlan) {
  Registries registries = test::builtinRegistries();
  Scenario scenario = loadScenario(test::sourcePath("tests/data/robots/variant_reaching.yaml"), registries);
  const SimulationResult r = simulate(scenario, nullptr);
  ASSERT_TRUE(r.completed) << r.failure;
  for (const CriterionResult& c : r.criteria) EXPECT_TRUE(c.passed) << c.name << " = " << c.value << " > " << c.threshold;
}
