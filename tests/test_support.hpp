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
/// A stack term of `type` with its declared default parameters and `weight`.
inline TermItem defaultTerm(Registries& registries, const std::string& type, double weight) {
  const TermPlugin& plugin = registries.objectives.get(type);
  return TermItem{type, type, weight, plugin.build(forcedist::defaultParams(plugin.params))};
}

/// A random convex polygon, counter-clockwise: 3 to 2 + `vertex_choices`
/// vertices on an ellipse of semi-axes a_min … a_min + 0.1 and 0.03 … 0.09 m,
/// at increasing angles.
inline std::vector<Vector2d> randomEllipsePolygon(std::mt19937& rng, int vertex_choices, double a_min) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int m = 3 + static_cast<int>(vertex_choices * unit(rng)) % vertex_choices;
  const double a = a_min + 0.1 * unit(rng), b = 0.03 + 0.06 * unit(rng);
  std::vector<Vector2d> vertices;
  for (int k = 0; k < m; ++k) {
    const double t = 2 * M_PI * (k + 0.4 * unit(rng)) / m;
    vertices.emplace_back(a * std::cos(t), b * std::sin(t));
  }
  return vertices;
}

/// The force points of a random contact: with probability `polygon_share` a
/// randomEllipsePolygon's vertices (and `polygon` set to it), else one point
/// at the contact's origin.
inline std::vector<Vector3d> randomContactPoints(std::mt19937& rng, double polygon_share, int vertex_choices,
                                                 double a_min, std::optional<ConvexPolygon>& polygon) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  if (!(unit(rng) < polygon_share)) return {Vector3d::Zero()};
  const std::vector<Vector2d> vertices = randomEllipsePolygon(rng, vertex_choices, a_min);
  polygon = ConvexPolygon(vertices);
  std::vector<Vector3d> points;
  for (const Vector2d& v : vertices) points.emplace_back(v.x(), v.y(), 0);
  return points;
}

inline Vector3d randomConeForce(std::mt19937& rng, double mu, double fz_max, double margin = 0.9) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double fz = fz_max * u(rng);
  const double r = margin * mu * fz * std::sqrt(u(rng));
  const double a = 2 * M_PI * u(rng);
  return Vector3d(r * std::cos(a), r * std::sin(a), fz);
}

}  // namespace forcedist::test
