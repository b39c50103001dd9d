// The robot layer against DART's own algorithms and against finite differences:
// inverse dynamics recovered by forward dynamics (articulated-body algorithm),
// Jacobians against differenced positions, the floating-base wrench against
// forces applied through Jacobians, and URDF / stack errors that name the file.
#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/Skeleton.hpp>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "forcedist/error.hpp"
#include "forcedist/plugins/dart_robot.hpp"
#include "test_support.hpp"

using namespace forcedist;

namespace {

Matrix3d exp3(const Vector3d& w) {
  const double angle = w.norm();
  if (angle < 1e-15) return Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
}

/// The state advanced by h along its own velocities (first order, exact for the
/// base rotation: R(t + h) = exp(h ω) R).
RobotState advanced(const RobotState& s, double h) {
  RobotState out = s;
  out.base.position += h * s.base_linear_velocity;
  out.base.rotation = exp3(h * s.base_angular_velocity) * s.base.rotation;
  out.joint_positions += h * s.joint_velocities;
  return out;
}

Vector3d vee(const Matrix3d& m) { return Vector3d(m(2, 1) - m(1, 2), m(0, 2) - m(2, 0), m(1, 0) - m(0, 1)) / 2; }

RobotAcceleration randomAcceleration(const Robot& robot, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-3, 3);
  RobotAcceleration a;
  a.base_linear = Vector3d(u(rng), u(rng), u(rng));
  a.base_angular = Vector3d(u(rng), u(rng), u(rng));
  a.joints = VectorXd::NullaryExpr(robot.numJoints(), [&] { return u(rng); });
  return a;
}

std::string writeFile(const std::string& name, const std::string& text) {
  const std::string path = std::string(FORCEDIST_BINARY_DIR) + "/test_robot_" + name;
  std::ofstream(path) << text;
  return path;
}

std::string loadError(const std::string& urdf_path) {
  RobotSpec spec;
  spec.urdf = urdf_path;
  try {
    plugins::loadDartRobot(spec);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(loaded)";
}

const char* kTwoLinks = R"(<?xml version="1.0"?>
<robot name="two">
  <link name="base"><inertial><mass value="2"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <link name="arm">
    <inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    VISUAL
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="PARENT"/><child link="arm"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
  </joint>
</robot>
)";

std::string twoLinks(const std::string& parent, const std::string& visual = "") {
  std::string text = kTwoLinks;
  text.replace(text.find("PARENT"), 6, parent);
  text.replace(text.find("VISUAL"), 6, visual);
  return text;
}

}  // namespace

TEST(Robot, BundledHumanoidLoads) {
  Registries registries = test::builtinRegistries();
  const auto robot = test::bundledRobot(registries);
  EXPECT_EQ(robot->numJoints(), 31);
  EXPECT_NEAR(robot->totalMass(), 62.6, 1e-9);
  EXPECT_GE(robot->findLink("left_foot"), 0);
  EXPECT_GE(robot->findJoint("right_ankle_roll"), 0);
  EXPECT_EQ(robot->findLink("pelvis"), 0);
  for (int j = 0; j < robot->numJoints(); ++j) EXPECT_GT(robot->effortLimits()[j], 0);
}

TEST(Robot, InverseDynamicsIsRecoveredByForwardDynamics) {
  Registries registries = test::builtinRegistries();
  const auto robot = test::bundledRobot(registries);
  const auto skeleton = plugins::dartSkeletonOf(*robot);
  ASSERT_TRUE(skeleton);
  std::mt19937 rng(5);
  VectorXd tau(robot->numDofs());
  for (int trial = 0; trial < 10; ++trial) {
    const RobotState state = test::randomRobotState(*robot, rng);
    const RobotAcceleration a = randomAcceleration(*robot, rng);
    ASSERT_TRUE(robot->setState(state));
    ASSERT_TRUE(robot->inverseDynamics(a, tau));
    // τ̃ applied to every DoF, base included (the contact wrench's part),
    // through DART's articulated-body algorithm.
    skeleton->setForces(tau);
    skeleton->computeForwardDynamics();
    const dart::dynamics::BodyNode* root = skeleton->getBodyNode(0);
    const double scale = 1.0 + a.joints.cwiseAbs().maxCoeff();
    EXPECT_LT((skeleton->getAccelerations().tail(robot->numJoints()) - a.joints).cwiseAbs().maxCoeff(), 1e-8 * scale);
    // The base's accelerations are the classical ones of the root origin, world frame.
    EXPECT_LT((root->getLinearAcceleration() - a.base_linear).norm(), 1e-8 * scale);
    EXPECT_LT((root->getAngularAcceleration() - a.base_angular).norm(), 1e-8 * scale);
  }
}

TEST(Robot, JacobiansMatchFiniteDifferencesOfPositions) {
  Registries registries = test::builtinRegistries();
  const auto robot = test::bundledRobot(registries);
  std::mt19937 rng(9);
  Matrix6Xd J(6, robot->numDofs());
  VectorXd v;
  const double h = 1e-6;
  for (const char* link : {"left_foot", "right_hand", "head", "pelvis"}) {
    SCOPED_TRACE(link);
    const int index = robot->findLink(link);
    const Vector3d point(0.03, -0.02, -0.07);
    const RobotState state = test::randomRobotState(*robot, rng);
    ASSERT_TRUE(robot->setState(advanced(state, h)));
    const Pose plus = robot->linkPose(index);
    ASSERT_TRUE(robot->setState(advanced(state, -h)));
    const Pose minus = robot->linkPose(index);
    ASSERT_TRUE(robot->setState(state));
    robot->pointJacobian(index, point, J);
    robot->generalizedVelocity(v);
    const Vector6d twist = J * v;
    const Vector3d linear = (plus.toWorld(point) - minus.toWorld(point)) / (2 * h);
    const Vector3d angular = vee((plus.rotation - minus.rotation) / (2 * h) * robot->linkPose(index).rotation.transpose());
    EXPECT_LT((twist.head<3>() - linear).norm(), 1e-6 * (1 + linear.norm()));
    EXPECT_LT((twist.tail<3>() - angular).norm(), 1e-6 * (1 + angular.norm()));
  }
}

TEST(Robot, ContactWrenchIsWhatForcesThroughJacobiansBalance) {
  Registries registries = test::builtinRegistries();
  const auto robot = test::bundledRobot(registries);
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(-100, 100);
  Matrix6Xd J(6, robot->numDofs());
  for (int trial = 0; trial < 5; ++trial) {
    ASSERT_TRUE(robot->setState(test::randomRobotState(*robot, rng)));
    VectorXd tau = VectorXd::Zero(robot->numDofs());
    Vector3d force = Vector3d::Zero(), moment = Vector3d::Zero();
    const Vector3d reference(0.1, -0.2, 0.05);
    for (const char* link : {"left_foot", "right_foot", "left_hand", "torso"}) {
      const int index = robot->findLink(link);
      const Vector3d point(u(rng) / 1000, u(rng) / 1000, u(rng) / 1000);
      const Vector3d f(u(rng), u(rng), u(rng)), n(u(rng) / 10, u(rng) / 10, u(rng) / 10);
      robot->pointJacobian(index, point, J);
      Vector6d w;
      w << f, n;
      tau += J.transpose() * w;
      force += f;
      moment += n + (robot->linkPose(index).toWorld(point) - reference).cross(f);
    }
    const Wrench w = robot->contactWrenchOf(tau, reference);
    EXPECT_LT((w.force - force).norm(), 1e-9 * force.norm());
    EXPECT_LT((w.moment - moment).norm(), 1e-9 * (moment.norm() + force.norm()));
  }
}

TEST(Robot, StandingStillTheContactsCarryTheWeight) {
  Registries registries = test::builtinRegistries();
  const auto robot = test::bundledRobot(registries);
  std::mt19937 rng(17);
  RobotState state = test::randomRobotState(*robot, rng);
  state.base_linear_velocity.setZero();
  state.base_angular_velocity.setZero();
  state.joint_velocities.setZero();
  ASSERT_TRUE(robot->setState(state));
  RobotAcceleration still;
  still.joints = VectorXd::Zero(robot->numJoints());
  VectorXd tau(robot->numDofs());
  ASSERT_TRUE(robot->inverseDynamics(still, tau));
  const Vector3d com = robot->centerOfMass();
  const Wrench w = robot->contactWrenchOf(tau, Vector3d(com.x(), com.y(), 0));
  const double weight = robot->totalMass() * 9.81;
  EXPECT_LT((w.force - Vector3d(0, 0, weight)).norm(), 1e-9 * weight);
  EXPECT_LT(w.moment.norm(), 1e-9 * weight);  // the weight acts through the CoM
}

TEST(Robot, BadStatesAreRefusedWithoutThrowing) {
  Registries registries = test::builtinRegistries();
  const auto robot = test::bundledRobot(registries);
  std::mt19937 rng(2);
  RobotState state = test::randomRobotState(*robot, rng);
  state.joint_positions[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(robot->setState(state));
  state = test::randomRobotState(*robot, rng);
  state.joint_velocities.resize(3);
  EXPECT_FALSE(robot->setState(state));
  state = test::randomRobotState(*robot, rng);
  state.base.rotation *= 1.1;
  EXPECT_FALSE(robot->setState(state));
}

TEST(Robot, UrdfErrorsNameTheFileTheLineAndTheElement) {
  const std::string missing_link = writeFile("missing_link.urdf", twoLinks("torso"));
  std::string e = loadError(missing_link);
  EXPECT_NE(e.find(missing_link + ":9: <parent>: parent link 'torso' is not defined"), std::string::npos) << e;

  const std::string malformed = writeFile("malformed.urdf", "<robot name='x'>\n<link name='a'>\n</robot>\n");
  e = loadError(malformed);
  EXPECT_NE(e.find(malformed + ":"), std::string::npos) << e;
  EXPECT_NE(e.find("malformed XML"), std::string::npos) << e;

  const std::string mesh = writeFile(
      "missing_mesh.urdf",
      twoLinks("base", "<visual><geometry><mesh filename=\"meshes/arm.stl\"/></geometry></visual>"));
  e = loadError(mesh);
  EXPECT_NE(e.find(mesh + ":6: <mesh>: mesh 'meshes/arm.stl' not found"), std::string::npos) << e;

  const std::string package = writeFile(
      "unknown_package.urdf",
      twoLinks("base", "<collision><geometry><mesh filename=\"package://robot_description/arm.stl\"/></geometry></collision>"));
  e = loadError(package);
  EXPECT_NE(e.find("package not given under robot.packages"), std::string::npos) << e;

  e = loadError(std::string(FORCEDIST_BINARY_DIR) + "/no_such_robot.urdf");
  EXPECT_NE(e.find("no_such_robot.urdf: URDF file not found"), std::string::npos) << e;

  // A well-formed two-link model loads: the checker refuses only what is wrong.
  EXPECT_EQ(loadError(writeFile("good.urdf", twoLinks("base"))), "(loaded)");
}

TEST(Robot, StacksNamingUnknownLinksOrJointsFailAtTheField) {
  Registries registries = test::builtinRegistries();
  const std::string head = "robot: {urdf: examples/models/humanoid/humanoid.urdf}\ncontacts:\n";
  const std::string tail = "objectives: [{type: joint_torque}]\n";
  auto error = [&](const std::string& contacts) { return test::stackErrorOf(head + contacts + tail, registries); };
  std::string e = error("  - {name: foot, type: point, friction: 0.5, link: left_sole}\n");
  EXPECT_NE(e.find("test.yaml:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("contacts[0] (foot).link: the robot has no link 'left_sole'"), std::string::npos) << e;
  e = error("  - {name: foot, type: point, friction: 0.5, link: left_foot, effort_point: {joint: left_ankle}}\n");
  EXPECT_NE(e.find("contacts[0] (foot).effort_point.joint: the robot has no joint 'left_ankle'"), std::string::npos) << e;
  e = error("  - {name: foot, type: point, friction: 0.5, position: [0, 0, 0]}\n");
  EXPECT_NE(e.find("every contact is fixed to a link"), std::string::npos) << e;
  EXPECT_EQ(error("  - {name: foot, type: point, friction: 0.5, link: left_foot}\n"), "(loaded)");

  try {
    test::stackFromYaml("robot: {urdf: no/such.urdf}\ncontacts: []\n", registries);
    ADD_FAILURE();
  } catch (const ConfigError& missing) {
    EXPECT_NE(std::string(missing.what()).find("robot: "), std::string::npos) << missing.what();
    EXPECT_NE(std::string(missing.what()).find("no/such.urdf: URDF file not found"), std::string::npos) << missing.what();
  }
}

TEST(Robot, JointNamedEffortPointIsTheJointOrigin) {
  Registries registries = test::builtinRegistries();
  const Stack stack = test::stackFromYaml(
      "robot: {urdf: examples/models/humanoid/humanoid.urdf}\n"
      "contacts:\n"
      "  - {name: foot, type: polygon, friction: 0.7, link: left_foot, rectangle: [0.22, 0.12],\n"
      "     offset: {position: [0.035, 0, -0.08]}, effort_point: {joint: left_ankle_roll}}\n"
      "objectives: [{type: ankle_effort}]\n",
      registries);
  // The ankle is 8 cm above the sole, 3.5 cm behind the foot's centre.
  const Vector3d p = *stack.program->contacts()[0].effortPoint();
  EXPECT_LT((p - Vector3d(-0.035, 0, 0.08)).norm(), 1e-12) << p.transpose();
}

// A second humanoid: other names, four spheres under each sole, mimic joints,
// sensor frames without inertials on fixed joints.
TEST(Robot, AnotherHumanoidWithMimicJointsAndBareLinksLoadsAndBalances) {
  RobotSpec spec;
  spec.urdf = test::sourcePath("tests/data/robots/variant_humanoid.urdf");
  const auto robot = plugins::loadDartRobot(spec);
  EXPECT_EQ(robot->numJoints(), 35);  // 31 + a mimicking two-finger gripper per hand
  EXPECT_GE(robot->findJoint("h2_left_finger_b"), 0);
  EXPECT_GE(robot->findLink("h2_imu"), 0);
  // The bare frames weigh default_link_mass each, not DART's 1 kg.
  EXPECT_NEAR(robot->totalMass(), 62.6 + 4 * 0.05 + 2 * spec.default_link_mass, 1e-9);
  const auto skeleton = plugins::dartSkeletonOf(*robot);
  std::mt19937 rng(21);
  VectorXd tau(robot->numDofs());
  for (int trial = 0; trial < 5; ++trial) {
    ASSERT_TRUE(robot->setState(test::randomRobotState(*robot, rng)));
    const RobotAcceleration a = randomAcceleration(*robot, rng);
    ASSERT_TRUE(robot->inverseDynamics(a, tau));
    skeleton->setForces(tau);
    skeleton->computeForwardDynamics();
    EXPECT_LT((skeleton->getAccelerations().tail(robot->numJoints()) - a.joints).cwiseAbs().maxCoeff(),
              1e-8 * (1 + a.joints.cwiseAbs().maxCoeff()));
  }
}

TEST(Robot, PackageUrisResolveThroughTheStacksPackages) {
  Registries registries = test::builtinRegistries();
  const std::string robot = "robot: {urdf: tests/data/robots/package_mesh.urdf, packages: {test_pkg: PKG}}\n";
  const std::string rest = "contacts: [{name: palm, type: point, friction: 0.5, link: arm}]\n"
                           "objectives: [{type: force_norm}]\n";
  auto load = [&](const std::string& pkg) {
    std::string text = robot;
    text.replace(text.find("PKG"), 3, pkg);
    return test::stackFromYaml(text + rest, registries);
  };
  const Stack stack = load("tests/data/robots/test_pkg");  // relative to the config's folder
  EXPECT_EQ(stack.robot->numJoints(), 1);
  try {
    load("tests/data/robots");
    ADD_FAILURE() << "found a mesh in the wrong folder";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("<mesh>: mesh 'package://test_pkg/meshes/plate.stl' not found"), std::string::npos)
        << e.what();
  }
  try {
    load("no/such/folder");
    ADD_FAILURE();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("robot.packages.test_pkg: not a folder"), std::string::npos) << e.what();
  }
}
