#pragma once
// Shared helpers: registries with every built-in, and random problem generators.
#include <random>
#include <string>

#include "builtins.hpp"
#include "forcedist/error.hpp"
#include "forcedist/stack.hpp"

namespace forcedist::test {

inline Registries builtinRegistries() {
  Registries registries;
  cli::registerAllBuiltins(registries);
  return registries;
}

inline Stack stackFromYaml(const std::string& yaml, Registries& registries) {
  return loadStackFromString(yaml, "test.yaml", FORCEDIST_SOURCE_DIR, registries);
}

/// The ConfigError a stack's YAML raises, or "(loaded)" when it loads.
inline std::string stackErrorOf(const std::string& yaml, Registries& registries) {
  try {
    stackFromYaml(yaml, registries);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(loaded)";
}

/// Every parameter at its declared default (a plugin built as a config would build it).
inline Params defaultParams(const std::vector<ParamSpec>& specs) { return forcedist::defaultParams(specs); }

/// Two 22 × 12 cm feet side by side 20 cm apart, ankles 8 cm above the soles:
/// the `contacts:` entries of a stack's YAML (the list's key not included).
inline std::string twoFeetContacts() {
  return R"(  - {name: left_foot, type: polygon, position: [0, 0.1, 0], rectangle: [0.22, 0.12], rectangle_center: [0.03, 0],
     friction: 0.7, effort_point: [0, 0, 0.08]}
  - {name: right_foot, type: polygon, position: [0, -0.1, 0], rectangle: [0.22, 0.12], rectangle_center: [0.03, 0],
     friction: 0.7, effort_point: [0, 0, 0.08]}
)";
}

inline std::string sourcePath(const std::string& relative) {
  return std::string(FORCEDIST_SOURCE_DIR) + "/" + relative;
}

/// The bundled humanoid (examples/models/humanoid), loaded by the DART plugin.
inline std::shared_ptr<Robot> bundledRobot(Registries& registries) {
  RobotSpec spec;
  spec.urdf = sourcePath("examples/models/humanoid/humanoid.urdf");
  return registries.robots.get("dart").build(spec, Params());
}

/// A random state near the nominal one: base tilted and moving, every joint
/// within ±0.5 rad and moving.
inline RobotState randomRobotState(const Robot& robot, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  RobotState s;
  s.base = Pose::fromRpy(Vector3d(u(rng), u(rng), 0.9 + u(rng)), Vector3d(u(rng), u(rng), 4 * u(rng)));
  s.base_linear_velocity = Vector3d(u(rng), u(rng), u(rng));
  s.base_angular_velocity = Vector3d(u(rng), u(rng), u(rng));
  s.joint_positions = VectorXd::NullaryExpr(robot.numJoints(), [&] { return u(rng); });
  s.joint_velocities = VectorXd::NullaryExpr(robot.numJoints(), [&] { return 2 * u(rng); });
  return s;
}

/// A random admissible force in the cone ||(fx, fy)|| ≤ μ fz, strictly inside by `margin`.
inline Vector3d randomConeForce(std::mt19937& rng, double mu, double fz_max, double margin = 0.9) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double fz = fz_max * u(rng);
  const double r = margin * mu * fz * std::sqrt(u(rng));
  const double a = 2 * M_PI * u(rng);
  return Vector3d(r * std::cos(a), r * std::sin(a), fz);
}

}  // namespace forcedist::test
