// Every broken config fails with a message naming file, line and field; the
// examples load. Each file under data/broken states its expected message in
// `# expect:` lines.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "forcedist/error.hpp"
#include "test_support.hpp"

using namespace forcedist;
namespace fs = std::filesystem;

namespace {

std::vector<fs::path> brokenFiles() {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(test::sourcePath("tests/data/broken")))
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

TEST(Config, AtLeastEightyBrokenFilesEachFailWithTheirMessage) {
  const auto files = brokenFiles();
  ASSERT_GE(files.size(), 80u);
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.filename().string());
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    std::vector<std::string> expected;
    std::string line;
    std::istringstream lines(text.str());
    while (std::getline(lines, line))
      if (line.rfind("# expect: ", 0) == 0) expected.push_back(line.substr(10));
    ASSERT_FALSE(expected.empty()) << "no '# expect:' line";
    Registries registries = test::builtinRegistries();
    try {
      loadStackFromString(text.str(), "test", test::sourcePath("tests/data/broken"), registries);
      ADD_FAILURE() << "loaded without error";
    } catch (const ConfigError& e) {
      for (const std::string& piece : expected)
        EXPECT_NE(std::string(e.what()).find(piece), std::string::npos)
            << "message: " << e.what() << "\nexpected: " << piece;
    }
  }
}

TEST(Config, ErrorsFromFilesNameTheFile) {
  Registries registries = test::builtinRegistries();
  const std::string path = test::sourcePath("tests/data/broken/02_missing_friction.yaml");
  try {
    loadStack(path, registries);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ":3:", 0), 0u) << e.what();
  }
  EXPECT_THROW(loadStack("no/such/config.yaml", registries), ConfigError);
}

TEST(Config, ExampleStacksLoad) {
  for (const char* name : {"double_support", "ramp", "hands_and_feet"}) {
    SCOPED_TRACE(name);
    Registries registries = test::builtinRegistries();
    const Stack stack = loadStack(test::sourcePath(std::string("examples/stacks/") + name + ".yaml"), registries);
    EXPECT_TRUE(fs::exists(stack.wrenches_path)) << stack.wrenches_path;
    EXPECT_GE(stack.program->contacts().size(), 2u);
  }
}

TEST(Config, DefaultsAreApplied) {
  Registries registries = test::builtinRegistries();
  const Stack s = test::stackFromYaml(R"(
contacts:
  - {name: hand, type: point, position: [0, 0, 1], friction: 0.5}
objectives: [{type: force_norm}]
)", registries);
  EXPECT_EQ(s.solver_type, "interior_point");
  EXPECT_EQ(s.program->terms()[0].weight, 1.0);
  EXPECT_TRUE(s.reference_point.isZero());
  EXPECT_EQ(s.program->contacts()[0].minNormalForce(), 0.0);
  EXPECT_TRUE(std::isinf(s.program->contacts()[0].maxNormalForce()));
}

namespace {

/// interior_point, counting how often it is set up.
class CountingSolver final : public Solver {
 public:
  CountingSolver(std::unique_ptr<Solver> inner, int& setups) : inner_(std::move(inner)), setups_(setups) {}
  SolverCapabilities capabilities() const override { return inner_->capabilities(); }
  std::string whyNotApplicable(const Program& program) const override { return inner_->whyNotApplicable(program); }
  void doSetup(const Program& program) override {
    ++setups_;
    inner_->setup(program);
  }
  void doSolve(const Program&, Solution& solution) noexcept override { inner_->solve(solution); }

 private:
  std::unique_ptr<Solver> inner_;
  int& setups_;
};

}  // namespace

// `forcedist check` loads to the checked stage: the same validation and the
// same description as a stack ready to solve, and no solver set up (contact
// switching's programs included); such a stack refuses to solve.
TEST(Config, TheCheckedStageValidatesEverythingAndSetsUpNoSolver) {
  Registries registries = test::builtinRegistries();
  int setups = 0;
  SolverPlugin counting = registries.solvers.get("interior_point");
  counting.name = "counting";
  counting.build = [&setups, inner = counting.build](const Params& params) {
    return std::make_unique<CountingSolver>(inner(params), setups);
  };
  registries.solvers.add(counting);
  const std::string yaml = "contacts:\n" + test::twoFeetContacts() +
                           "  - {name: hand, type: point, position: [0.35, -0.25, 0.9], friction: 0.5, switchable: true}\n"
                           "objectives: [{type: ankle_effort}, {type: force_norm, weight: 1.0e-3}]\n"
                           "solver: {type: counting}\n"
                           "infeasibility: {policy: least_violation}\n";
  Stack checked = loadStackFromString(yaml, "test.yaml", FORCEDIST_SOURCE_DIR, registries, LoadStage::checked);
  EXPECT_EQ(setups, 0);
  ASSERT_TRUE(checked.switching);
  Solution solution = makeSolution(*checked.program);
  EXPECT_EQ(solveStackInstance(checked, 0.0, solution), Status::invalid_input);
  EXPECT_NE(std::string(solution.reason).find("checked"), std::string::npos);

  Stack ready = loadStackFromString(yaml, "test.yaml", FORCEDIST_SOURCE_DIR, registries);
  EXPECT_GE(setups, 2 + ready.switching->numVariants());  // the stack's, each combination's, the policy's
  EXPECT_EQ(checked.description, ready.description);
  Wrench w;
  w.force = Vector3d(0, 0, 600);
  ready.program->setWrench(w);
  EXPECT_EQ(solveStackInstance(ready, 0.0, solution), Status::optimal);

  // What setting up would refuse, checking refuses too, at the same place.
  const std::string refused = "contacts:\n"
                              "  - {name: foot, type: surface, position: [0, 0, 0], rectangle: [0.2, 0.1], friction: 0.7,\n"
                              "     effort_point: [0, 0, 0.08]}\n"
                              "objectives: [{type: ankle_effort}]\n"
                              "solver: {type: counting}\n";
  std::string message;
  try {
    loadStackFromString(refused, "test.yaml", FORCEDIST_SOURCE_DIR, registries, LoadStage::checked);
  } catch (const ConfigError& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("test.yaml:5:"), std::string::npos) << message;
  EXPECT_NE(message.find("solver.type"), std::string::npos) << message;
}
