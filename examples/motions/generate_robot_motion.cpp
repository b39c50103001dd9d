// Generates a whole-body reaching motion for any humanoid, as a robot motion
// series (framework/include/forcedist/robot_series.hpp) with the net contact
// wrench it needs appended (t,…,fx,fy,fz,nx,ny,nz,px,py,pz):
//
//   forcedist_generate_robot_motion examples/motions/humanoid_reaching.yaml > build/motions/humanoid_reaching.csv
//
// The spec (YAML) names the robot, its feet, its standing posture, the root
// link's sway, lean, squat and twist, and the hands' reaches. Per sample, the
// root follows its trajectory and the joints come from a damped Gauss–Newton
// inverse kinematics that holds each foot at its standing pose (weight
// kFootWeight), moves the hands (kHandWeight) and otherwise stays near the
// posture (kPostureWeight). Velocities and accelerations are central
// differences of the IK over ±kDifferenceStep; the wrench is the floating-base
// part of inverse dynamics. The program refuses to write a motion whose ZMP
// leaves the feet's bounding rectangle (less kZmpMargin) or whose feet drift.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>

#include "forcedist/plugins/dart_robot.hpp"
#include "forcedist/robot_series.hpp"

namespace {

using namespace forcedist;
constexpr double kPi = 3.14159265358979323846;
constexpr double kFootWeight = 1e4;       ///< IK weight of a foot's pose error (vs 1 for a hand)
constexpr double kHandWeight = 1.0;
constexpr double kPostureWeight = 1e-3;   ///< keeps the redundant joints near the posture
constexpr double kIkTolerance = 1e-12;    ///< rad, on the IK step
constexpr int kIkIterations = 100;
constexpr double kDifferenceStep = 1e-3;  ///< s, for velocities and accelerations
constexpr double kZmpMargin = 0.015;      ///< m inside the feet's bounding rectangle
constexpr double kMaxFootDrift = 1e-6;    ///< m or rad

double window(double t, double a, double b, double ramp) {
  if (t <= a || t >= b) return 0;
  if (t < a + ramp) return 0.5 - 0.5 * std::cos(kPi * (t - a) / ramp);
  if (t > b - ramp) return 0.5 - 0.5 * std::cos(kPi * (b - t) / ramp);
  return 1;
}

Vector3d vec3(const YAML::Node& node) { return Vector3d(node[0].as<double>(), node[1].as<double>(), node[2].as<double>()); }

struct Foot {
  int link;
  Vector3d sole_center;
  Vector2d sole_size;
  Pose target;  ///< the sole frame at the standing pose
};
struct Reach {
  int link;
  Vector3d point, reach;
  double start, end, ramp;
};
struct BaseMotion {
  double sway, lean, squat, pitch, yaw;
};

class MotionGenerator {
 public:
  explicit MotionGenerator(const std::string& spec_path) {
    const YAML::Node spec = YAML::LoadFile(spec_path);
    const std::filesystem::path dir = std::filesystem::absolute(spec_path).parent_path();
    RobotSpec robot_spec;
    robot_spec.urdf = (dir / spec["urdf"].as<std::string>()).lexically_normal().string();
    robot_ = plugins::loadDartRobot(robot_spec);
    duration_ = spec["duration"].as<double>();
    rate_ = spec["rate"].as<double>();
    reference_ = spec["reference_point"] ? vec3(spec["reference_point"]) : Vector3d::Zero();
    posture_ = VectorXd::Zero(robot_->numJoints());
    for (const auto& entry : spec["posture"]) posture_[jointIndex(entry.first.as<std::string>())] = entry.second.as<double>();
    const YAML::Node base = spec["base"];
    base_ = {base["sway"].as<double>(), base["lean"].as<double>(), base["squat"].as<double>(),
             base["pitch"].as<double>(), base["yaw"].as<double>()};

    // Standing: the root above the origin, high enough that the lowest sole is at z = 0.
    RobotState s = stateAt(Pose(), posture_);
    robot_->setState(s);
    double lowest = 1e9;
    for (const auto& f : spec["feet"]) {
      Foot foot{linkIndex(f["link"].as<std::string>()), vec3(f["sole_center"]),
                Vector2d(f["sole_size"][0].as<double>(), f["sole_size"][1].as<double>()), Pose()};
      lowest = std::min(lowest, robot_->linkPose(foot.link).toWorld(foot.sole_center).z());
      feet_.push_back(foot);
    }
    standing_.position = Vector3d(0, 0, -lowest);
    robot_->setState(stateAt(standing_, posture_));
    for (Foot& foot : feet_) foot.target = robot_->linkPose(foot.link) * Pose{Matrix3d::Identity(), foot.sole_center};
    for (const auto& h : spec["hands"]) {
      reaches_.push_back({linkIndex(h["link"].as<std::string>()), vec3(h["point"]), vec3(h["reach"]),
                          h["start"].as<double>(), h["end"].as<double>(), h["ramp"].as<double>()});
      if (!rest_.count(reaches_.back().link))
        rest_[reaches_.back().link] = {reaches_.back().point, robot_->linkPose(reaches_.back().link).toWorld(reaches_.back().point)};
    }
    // Bounding rectangle of the soles, for the ZMP check.
    lo_ = Vector2d::Constant(1e9);
    hi_ = Vector2d::Constant(-1e9);
    for (const Foot& foot : feet_)
      for (double sx : {-0.5, 0.5})
        for (double sy : {-0.5, 0.5}) {
          const Vector3d corner = foot.target.toWorld(Vector3d(sx * foot.sole_size.x(), sy * foot.sole_size.y(), 0));
          lo_ = lo_.cwiseMin(corner.head<2>());
          hi_ = hi_.cwiseMax(corner.head<2>());
        }
  }

  int run() {
    std::cout << robotSeriesHeader(*robot_) << ",fx,fy,fz,nx,ny,nz,px,py,pz\n";
    const int rows = static_cast<int>(std::lround(duration_ * rate_));
    VectorXd q = posture_, tau(robot_->numDofs());
    double worst_drift = 0;
    for (int i = 0; i < rows; ++i) {
      const double t = i / rate_, h = kDifferenceStep;
      VectorXd q_minus = q, q_plus = q;
      q = solveIk(t, q);
      q_minus = solveIk(t - h, q);
      q_plus = solveIk(t + h, q);
      RobotState state = stateAt(basePose(t), q);
      state.joint_velocities = (q_plus - q_minus) / (2 * h);
      RobotAcceleration acceleration;
      acceleration.joints = (q_plus - 2 * q + q_minus) / (h * h);
      baseRates(t, state, acceleration);
      robot_->setState(state);
      worst_drift = std::max(worst_drift, footDrift());
      worst_hand_ = std::max(worst_hand_, handError(t));
      robot_->inverseDynamics(acceleration, tau);
      const Wrench w = robot_->contactWrenchOf(tau, reference_);
      const Vector3d n = w.momentAbout(Vector3d::Zero());
      const Vector2d zmp(-n.y() / w.force.z(), n.x() / w.force.z());
      if (w.force.z() <= 0 || (zmp.array() < lo_.array() + kZmpMargin).any() ||
          (zmp.array() > hi_.array() - kZmpMargin).any()) {
        std::fprintf(stderr, "t=%.2f: the ZMP (%.3f, %.3f) leaves the feet (x %.3f..%.3f, y %.3f..%.3f)\n", t,
                     zmp.x(), zmp.y(), lo_.x(), hi_.x(), lo_.y(), hi_.y());
        return 1;
      }
      char wrench[256];
      std::snprintf(wrench, sizeof wrench, ",%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g", w.force.x(),
                    w.force.y(), w.force.z(), w.moment.x(), w.moment.y(), w.moment.z(), reference_.x(),
                    reference_.y(), reference_.z());
      std::cout << robotSeriesRow(t, state, acceleration) << wrench << '\n';
    }
    if (worst_drift > kMaxFootDrift) {
      std::fprintf(stderr, "the feet drift by %.2g (more than %.0e): the reaches are beyond the IK\n", worst_drift,
                   kMaxFootDrift);
      return 1;
    }
    std::fprintf(stderr, "%d rows; feet held to %.1e; hands within %.1e m of their targets\n", rows, worst_drift,
                 worst_hand_);
    return 0;
  }

 private:
  int linkIndex(const std::string& name) const {
    const int i = robot_->findLink(name);
    if (i < 0) throw std::runtime_error("the robot has no link '" + name + "'");
    return i;
  }
  int jointIndex(const std::string& name) const {
    const int i = robot_->findJoint(name);
    if (i < 0) throw std::runtime_error("the robot has no joint '" + name + "'");
    return i;
  }

  RobotState stateAt(const Pose& base, const VectorXd& q) const {
    RobotState s;
    s.base = base;
    s.joint_positions = q;
    s.joint_velocities = VectorXd::Zero(q.size());
    return s;
  }

  // The root's offsets from standing: position (m) and pitch, yaw (rad).
  Eigen::Matrix<double, 5, 1> baseCoordinates(double t) const {
    const double w = window(t, 0.0, duration_, 2.0);
    const double reach = window(t, 6.0, 20.0, 2.5) + window(t, 24.0, 36.0, 2.0);
    const double squat = window(t, 22.0, 36.0, 3.0);
    Eigen::Matrix<double, 5, 1> c;
    c << w * 0.4 * base_.lean * std::sin(2 * kPi * t / 9.16) + base_.lean * reach,
        w * base_.sway * std::sin(2 * kPi * t / 6.1), -base_.squat * squat,
        base_.pitch * reach, w * base_.yaw * std::sin(2 * kPi * t / 7.3);
    return c;
  }

  Pose basePose(double t) const {
    const auto c = baseCoordinates(t);
    Pose p;
    p.position = standing_.position + c.head<3>();
    p.rotation = rotationFromRpy(Vector3d(0, c[3], c[4])) * standing_.rotation;
    return p;
  }

  // World velocities and accelerations of the root (R = Rz(yaw) Ry(pitch)).
  void baseRates(double t, RobotState& s, RobotAcceleration& a) const {
    const double h = kDifferenceStep;
    const auto c0 = baseCoordinates(t), cp = baseCoordinates(t + h), cm = baseCoordinates(t - h);
    const Eigen::Matrix<double, 5, 1> d = (cp - cm) / (2 * h), dd = (cp - 2 * c0 + cm) / (h * h);
    const Vector3d z = Vector3d::UnitZ(), y = rotationFromRpy(Vector3d(0, 0, c0[4])) * Vector3d::UnitY();
    s.base_linear_velocity = d.head<3>();
    s.base_angular_velocity = d[4] * z + d[3] * y;
    a.base_linear = dd.head<3>();
    a.base_angular = dd[4] * z + dd[3] * y + d[3] * d[4] * z.cross(y);
  }

  Vector3d handTarget(int link, double t) const {
    Vector3d target = rest_.at(link).second;
    for (const Reach& r : reaches_)
      if (r.link == link) target += window(t, r.start, r.end, r.ramp) * r.reach;
    return target;
  }

  double handError(double t) const {
    double worst = 0;
    for (const auto& [link, rest] : rest_)
      worst = std::max(worst, (handTarget(link, t) - robot_->linkPose(link).toWorld(rest.first)).norm());
    return worst;
  }

  double footDrift() const {
    double drift = 0;
    for (const Foot& foot : feet_) {
      const Pose sole = robot_->linkPose(foot.link) * Pose{Matrix3d::Identity(), foot.sole_center};
      drift = std::max(drift, (sole.position - foot.target.position).norm());
      drift = std::max(drift, Eigen::AngleAxisd(foot.target.rotation * sole.rotation.transpose()).angle());
    }
    return drift;
  }

  VectorXd solveIk(double t, VectorXd q) {
    const int nj = robot_->numJoints();
    const Pose base = basePose(t);
    Matrix6Xd J(6, robot_->numDofs());
    for (int iteration = 0; iteration < kIkIterations; ++iteration) {
      robot_->setState(stateAt(base, q));
      MatrixXd normal = kPostureWeight * MatrixXd::Identity(nj, nj);
      VectorXd rhs = kPostureWeight * (posture_ - q);
      for (const Foot& foot : feet_) {
        const Pose sole = robot_->linkPose(foot.link) * Pose{Matrix3d::Identity(), foot.sole_center};
        Vector6d e;
        e.head<3>() = foot.target.position - sole.position;
        const Eigen::AngleAxisd rotation(foot.target.rotation * sole.rotation.transpose());
        e.tail<3>() = rotation.angle() * rotation.axis();
        robot_->pointJacobian(foot.link, foot.sole_center, J);
        const MatrixXd Jq = J.rightCols(nj);
        normal += kFootWeight * Jq.transpose() * Jq;
        rhs += kFootWeight * Jq.transpose() * e;
      }
      for (const auto& [link, rest] : rest_) {
        robot_->pointJacobian(link, rest.first, J);
        const MatrixXd Jq = J.topRows<3>().rightCols(nj);
        const Vector3d e = handTarget(link, t) - robot_->linkPose(link).toWorld(rest.first);
        normal += kHandWeight * Jq.transpose() * Jq;
        rhs += kHandWeight * Jq.transpose() * e;
      }
      const VectorXd step = normal.ldlt().solve(rhs);
      q += step;
      if (step.norm() < kIkTolerance) break;
    }
    return q;
  }

  std::shared_ptr<Robot> robot_;
  double duration_ = 0, rate_ = 0;
  Vector3d reference_;
  VectorXd posture_;
  BaseMotion base_{};
  Pose standing_;
  std::vector<Foot> feet_;
  std::vector<Reach> reaches_;
  std::map<int, std::pair<Vector3d, Vector3d>> rest_;  ///< hand link → (point, rest position)
  Vector2d lo_, hi_;
  double worst_hand_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2 || std::string(argv[1]) == "--help") {
    std::fprintf(stderr, "usage: forcedist_generate_robot_motion SPEC.yaml > MOTION.csv\n");
    return argc == 2 ? 0 : 2;
  }
  try {
    return MotionGenerator(argv[1]).run();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}
