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
