// Stacks with a robot, end to end: the motion series through inverse dynamics
// and the distribution, joint torques in the JSONL output against a direct
// computation at every force point, the joint_torque term against Ipopt, and
// motion series errors.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>

#include "forcedist/error.hpp"
#include "forcedist/robot_series.hpp"
#include "test_support.hpp"

using namespace forcedist;

namespace {

const std::string kMotion = std::string(FORCEDIST_BINARY_DIR) + "/motions/humanoid_reaching.csv";

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string scratch(const std::string& name, const std::string& text) {
  const std::string path = std::string(FORCEDIST_BINARY_DIR) + "/test_robot_stack_" + std::to_string(getpid()) + "_" + name;
  std::ofstream(path) << text;
  return path;
}

/// The header and every `stride`-th row of the bundled motion.
std::string motionSample(int stride) {
  std::istringstream in(slurp(kMotion));
  std::string line, out;
  for (int i = 0; std::getline(in, line); ++i)
    if (i == 0 || i % stride == 1) out += line + "\n";
  return out;
}

int runCli(const std::string& args, std::string& out) {
  const std::string file = scratch("cli.out", "");
  const int status = std::system((std::string(FORCEDIST_CLI) + " " + args + " >" + file + " 2>&1").c_str());
  out = slurp(file);
  return WEXITSTATUS(status);
}

}  // namespace

TEST(RobotStack, JointTorquesInJsonlAreTauMinusJacobianTransposedForces) {
  const std::string stack_path = test::sourcePath("examples/stacks/humanoid/double_support.yaml");
  const std::string motion = scratch("sample.csv", motionSample(23));
  const std::string out = scratch("solutions.jsonl", "");
  std::string log;
  ASSERT_EQ(runCli("solve " + stack_path + " --motion " + motion + " --out " + out, log), 0) << log;

  Registries registries = test::builtinRegistries();
  const Stack stack = loadStack(stack_path, registries);
  Robot& robot = *stack.robot;
  const std::vector<RobotRow> rows = parseRobotSeries(slurp(motion), motion, robot);
  std::istringstream lines(slurp(out));
  std::string line;
  VectorXd tau(robot.numDofs());
  Matrix6Xd J(6, robot.numDofs());
  size_t checked = 0;
  for (const RobotRow& row : rows) {
    ASSERT_TRUE(std::getline(lines, line));
    const YAML::Node solution = YAML::Load(line);
    ASSERT_EQ(solution["status"].as<std::string>(), "optimal") << line;
    ASSERT_TRUE(robot.setState(row.state));
    ASSERT_TRUE(robot.inverseDynamics(row.acceleration, tau));
    // τ̃ − Σ J_pᵀ R f over every vertex force, with each vertex's own point Jacobian.
    VectorXd expected = tau;
    double scale = tau.cwiseAbs().maxCoeff();
    for (size_t c = 0; c < stack.binding->attachments().size(); ++c) {
      const ContactModel& contact = stack.program->contacts()[c];
      const ContactAttachment& a = stack.binding->attachments()[c];
      const Pose frame = robot.linkPose(a.link) * a.offset;
      const YAML::Node forces = solution["contacts"][contact.name()]["vertex_forces"];
      for (int j = 0; j < contact.numForces(); ++j) {
        const Vector3d f(forces[j][0].as<double>(), forces[j][1].as<double>(), forces[j][2].as<double>());
        robot.pointJacobian(a.link, a.offset.toWorld(contact.forcePoints()[static_cast<size_t>(j)]), J);
        expected -= J.topRows<3>().transpose() * (frame.rotation * f);
      }
    }
    // The floating base's part balances: the forces carry the whole wrench.
    EXPECT_LT(expected.head<6>().cwiseAbs().maxCoeff(), 1e-6 * scale);
    for (int j = 0; j < robot.numJoints(); ++j) {
      const double reported = solution["joint_torques"][robot.jointNames()[static_cast<size_t>(j)]].as<double>();
      EXPECT_NEAR(reported, expected[6 + j], 1e-9 * scale) << robot.jointNames()[static_cast<size_t>(j)] << " at t=" << row.t;
    }
    ++checked;
  }
  EXPECT_EQ(checked, rows.size());
  EXPECT_GT(checked, 150u);
}

TEST(RobotStack, JointTorqueTermAgreesWithIpopt) {
  Registries registries = test::builtinRegistries();
  const std::string stack_path = test::sourcePath("examples/stacks/humanoid/joint_torque.yaml");
  Stack ours = loadStack(stack_path, registries);
  std::string text = slurp(stack_path);
  text.replace(text.find("solver: {type: interior_point}"), 30, "solver: {type: ipopt}");
  Stack reference = loadStackFromString(text, "ipopt.yaml", test::sourcePath("examples/stacks/humanoid"), registries);
  const std::vector<RobotRow> rows = parseRobotSeries(motionSample(229), "sample", *ours.robot);
  ASSERT_GE(rows.size(), 20u);
  Solution a = makeSolution(*ours.program), b = makeSolution(*reference.program);
  for (const RobotRow& row : rows) {
    ASSERT_TRUE(ours.binding->apply(row.state, row.acceleration, ours.reference_point, *ours.program));
    ASSERT_TRUE(reference.binding->apply(row.state, row.acceleration, reference.reference_point, *reference.program));
    ASSERT_EQ(solveInstance(*ours.program, *ours.solver, a), Status::optimal) << a.reason;
    ASSERT_TRUE(isFeasible(solveInstance(*reference.program, *reference.solver, b))) << b.reason;
    EXPECT_NEAR(a.objective, b.objective, 1e-6 * std::max(1.0, std::abs(b.objective))) << "t=" << row.t;
    EXPECT_LT(a.wrench_residual, 1e-8);
  }
}

TEST(RobotStack, MotionSeriesErrorsNameTheFileAndLine) {
  Registries registries = test::builtinRegistries();
  const auto robot = test::bundledRobot(registries);
  std::string header = robotSeriesHeader(*robot);
  // A column for a joint the robot does not have.
  try {
    parseRobotSeries(header + ",q.left_toe\n", "m.csv", *robot);
    ADD_FAILURE();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("m.csv:1: column 'q.left_toe': the robot has no joint 'left_toe'"),
              std::string::npos)
        << e.what();
  }
  // A missing joint position.
  try {
    const std::string without = header.substr(0, header.find(",q.left_hip_yaw")) +
                                header.substr(header.find(",q.left_hip_yaw") + 15);
    parseRobotSeries(without + "\n", "m.csv", *robot);
    ADD_FAILURE();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("header lacks column 'q.left_hip_yaw'"), std::string::npos) << e.what();
  }
  // Bad rows keep their line and reason; the others are read.
  RobotState s;
  s.joint_positions = VectorXd::Zero(robot->numJoints());
  s.joint_velocities = VectorXd::Zero(robot->numJoints());
  RobotAcceleration a;
  a.joints = VectorXd::Zero(robot->numJoints());
  std::string good = robotSeriesRow(0.0, s, a);
  std::string nan = good;
  nan.replace(nan.find(",0,0,0,1"), 8, ",0,0,nan,1");
  std::string tilted = good;
  tilted.replace(tilted.find(",1,0,0,0"), 8, ",2,0,0,0");  // base.qw = 2
  const auto rows = parseRobotSeries(header + "\n" + good + "\n" + nan + "\n" + tilted + "\n" + good + "\n", "m.csv", *robot);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_TRUE(rows[0].error.empty()) << rows[0].error;
  EXPECT_NE(rows[1].error.find("line 3: 'nan' is not a finite number"), std::string::npos) << rows[1].error;
  EXPECT_NE(rows[2].error.find("line 4: the base quaternion's norm is 2"), std::string::npos) << rows[2].error;
  EXPECT_TRUE(rows[3].error.empty());
}

TEST(RobotStack, ABadStateIsInvalidInputAndTheNextRowSolves) {
  Registries registries = test::builtinRegistries();
  Stack stack = loadStack(test::sourcePath("examples/stacks/humanoid/double_support.yaml"), registries);
  const std::vector<RobotRow> rows = parseRobotSeries(motionSample(500), "sample", *stack.robot);
  Solution solution = makeSolution(*stack.program);
  RobotState bad = rows[1].state;
  bad.joint_positions[4] = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(stack.binding->apply(bad, rows[1].acceleration, stack.reference_point, *stack.program));
  EXPECT_EQ(solveInstance(*stack.program, *stack.solver, solution), Status::invalid_input);
  EXPECT_TRUE(stack.binding->apply(rows[2].state, rows[2].acceleration, stack.reference_point, *stack.program));
  EXPECT_EQ(solveInstance(*stack.program, *stack.solver, solution), Status::optimal);
}
