#include "forcedist/plugins/dart_robot.hpp"

#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/DegreeOfFreedom.hpp>
#include <dart/dynamics/FreeJoint.hpp>
#include <dart/dynamics/Skeleton.hpp>
#include <dart/utils/urdf/DartLoader.hpp>

#include <cmath>
#include <filesystem>
#include <limits>

#include "forcedist/error.hpp"
#include "urdf_check.hpp"

namespace forcedist::plugins {
namespace {
namespace dd = dart::dynamics;

/// The inertia of a small solid sphere of `mass` (radius 1 cm) for links the
/// URDF gives none: DART's own default is 1 kg with unit inertia.
constexpr double kBareLinkRadius = 0.01;

class DartRobot final : public Robot {
 public:
  DartRobot(dd::SkeletonPtr skeleton, const Vector3d& gravity) : skeleton_(std::move(skeleton)) {
    skeleton_->setGravity(gravity);
    for (size_t b = 0; b < skeleton_->getNumBodyNodes(); ++b)
      links_.push_back(skeleton_->getBodyNode(b)->getName());
    const int n = static_cast<int>(skeleton_->getNumDofs());
    effort_limits_ = VectorXd(n - 6);
    for (int i = 6; i < n; ++i) {
      dd::DegreeOfFreedom* dof = skeleton_->getDof(static_cast<size_t>(i));
      dd::Joint* joint = dof->getJoint();
      joints_.push_back(joint->getName());
      // A mimic joint is an ordinary DoF here: its position comes with the state.
      joint->setActuatorType(dd::Joint::FORCE);
      const double limit = std::max(std::abs(dof->getForceLowerLimit()), std::abs(dof->getForceUpperLimit()));
      effort_limits_[i - 6] = limit > 0 ? limit : std::numeric_limits<double>::infinity();
      joint_child_.push_back(static_cast<int>(joint->getChildBodyNode()->getIndexInSkeleton()));
    }
    positions_ = VectorXd::Zero(n);
    velocities_ = VectorXd::Zero(n);
    accelerations_ = VectorXd::Zero(n);
    body_jacobian_ = Matrix6Xd::Zero(6, n);
  }

  const std::vector<std::string>& jointNames() const override { return joints_; }
  const std::vector<std::string>& linkNames() const override { return links_; }
  const VectorXd& effortLimits() const override { return effort_limits_; }
  double totalMass() const override { return skeleton_->getMass(); }
  int jointChildLink(int joint) const override { return joint_child_[static_cast<size_t>(joint)]; }
  Pose jointFrameInChild(int joint) const override {
    const Eigen::Isometry3d& T = skeleton_->getDof(static_cast<size_t>(6 + joint))
                                     ->getJoint()
                                     ->getTransformFromChildBodyNode();
    return Pose{T.linear(), T.translation()};
  }

  bool setState(const RobotState& s) noexcept override {
    const int nj = numJoints();
    if (s.joint_positions.size() != nj || s.joint_velocities.size() != nj || !s.base.isFinite() ||
        !s.base.isRotationValid(1e-6) || !s.joint_positions.allFinite() ||
        !s.joint_velocities.allFinite() || !s.base_linear_velocity.allFinite() ||
        !s.base_angular_velocity.allFinite())
      return false;
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = s.base.rotation;
    T.translation() = s.base.position;
    positions_.head<6>() = dd::FreeJoint::convertToPositions(T);
    positions_.tail(nj) = s.joint_positions;
    // The free joint's velocity is the root's twist in its own frame.
    const Matrix3d Rt = s.base.rotation.transpose();
    velocities_.head<3>() = Rt * s.base_angular_velocity;
    velocities_.segment<3>(3) = Rt * s.base_linear_velocity;
    velocities_.tail(nj) = s.joint_velocities;
    skeleton_->setPositions(positions_);
    skeleton_->setVelocities(velocities_);
    base_rotation_ = s.base.rotation;
    base_angular_velocity_ = s.base_angular_velocity;
    base_linear_velocity_ = s.base_linear_velocity;
    return true;
  }

  void generalizedVelocity(VectorXd& velocity) const noexcept override { velocity = velocities_; }

  Pose linkPose(int link) const noexcept override {
    const Eigen::Isometry3d& T = skeleton_->getBodyNode(static_cast<size_t>(link))->getWorldTransform();
    return Pose{T.linear(), T.translation()};
  }

  void pointJacobian(int link, const Vector3d& point, Matrix6Xd& jacobian) const noexcept override {
    // DART caches each body's Jacobian in its own frame (angular rows first)
    // over the DoFs it depends on; move it to `point` and to world coordinates.
    const dd::BodyNode* body = skeleton_->getBodyNode(static_cast<size_t>(link));
    const dart::math::Jacobian& J = body->getJacobian();
    const Matrix3d R = body->getWorldTransform().linear();
    jacobian.setZero();
    for (size_t k = 0; k < body->getNumDependentGenCoords(); ++k) {
      const Eigen::Index col = static_cast<Eigen::Index>(body->getDependentGenCoordIndex(k));
      const Eigen::Index c = static_cast<Eigen::Index>(k);
      const Vector3d angular = J.block<3, 1>(0, c);
      const Vector3d linear = J.block<3, 1>(3, c) + angular.cross(point);
      jacobian.block<3, 1>(0, col) = R * linear;
      jacobian.block<3, 1>(3, col) = R * angular;
    }
  }

  bool inverseDynamics(const RobotAcceleration& a, VectorXd& tau) noexcept override {
    const int nj = numJoints();
    if (a.joints.size() != nj || tau.size() != numDofs() || !a.joints.allFinite() ||
        !a.base_linear.allFinite() || !a.base_angular.allFinite())
      return false;
    // The free joint's acceleration is the time derivative of its body-frame
    // twist: Rᵀ α for the angular part, Rᵀ (a − ω × v) for the linear one.
    const Matrix3d Rt = base_rotation_.transpose();
    accelerations_.head<3>() = Rt * a.base_angular;
    accelerations_.segment<3>(3) = Rt * (a.base_linear - base_angular_velocity_.cross(base_linear_velocity_));
    accelerations_.tail(nj) = a.joints;
    // One recursive Newton–Euler pass (O(n)); H q̈ + C q̇ + G through DART's
    // mass matrix would cost one pass per DoF.
    skeleton_->setAccelerations(accelerations_);
    skeleton_->computeInverseDynamics(false, false, false);
    tau = skeleton_->getForces();
    return tau.allFinite();
  }

  Wrench contactWrenchOf(const VectorXd& tau, const Vector3d& reference_point) const noexcept override {
    // For the base's DoFs every point moves with the root: X maps them to the
    // velocity at the reference point and the angular velocity, so a force f
    // at p enters τ̃'s base part as Xᵀ [f; (p − r) × f]. Summed over the
    // contacts, [F; N] = X⁻ᵀ τ̃_base.
    const Pose root = linkPose(0);
    pointJacobian(0, root.rotation.transpose() * (reference_point - root.position), body_jacobian_);
    const Matrix6d X = body_jacobian_.leftCols<6>();
    const Vector6d fn = X.transpose().partialPivLu().solve(tau.head<6>());
    Wrench w;
    w.force = fn.head<3>();
    w.moment = fn.tail<3>();
    w.reference_point = reference_point;
    return w;
  }

  Vector3d centerOfMass() const noexcept override { return skeleton_->getCOM(); }
  void massMatrix(MatrixXd& mass) const noexcept override { mass = skeleton_->getMassMatrix(); }
  void biasForces(VectorXd& bias) const noexcept override { bias = skeleton_->getCoriolisAndGravityForces(); }
  void gravityForces(VectorXd& gravity) const noexcept override { gravity = skeleton_->getGravityForces(); }

  const dd::SkeletonPtr& skeleton() const { return skeleton_; }

 private:
  dd::SkeletonPtr skeleton_;
  std::vector<std::string> links_, joints_;
  std::vector<int> joint_child_;
  VectorXd effort_limits_;
  VectorXd positions_, velocities_, accelerations_;
  Matrix3d base_rotation_ = Matrix3d::Identity();
  Vector3d base_angular_velocity_ = Vector3d::Zero(), base_linear_velocity_ = Vector3d::Zero();
  mutable Matrix6Xd body_jacobian_;
};

}  // namespace

std::shared_ptr<Robot> loadDartRobot(const RobotSpec& spec) {
  namespace fs = std::filesystem;
  if (!fs::path(spec.urdf).is_absolute())
    throw ConfigError(spec.urdf + ": the URDF path must be absolute here");
  dart_robot::checkUrdf(spec.urdf, spec.packages);

  dart::utils::DartLoader::Options options;
  options.mDefaultRootJointType = dart::utils::DartLoader::RootJointType::FLOATING;
  const double m = spec.default_link_mass;
  const double i = 0.4 * m * kBareLinkRadius * kBareLinkRadius;
  options.mDefaultInertia = dd::Inertia(m, Vector3d::Zero(), i * Matrix3d::Identity());
  dart::utils::DartLoader loader(options);
  for (const auto& [name, dir] : spec.packages) loader.addPackageDirectory(name, dir);
  dd::SkeletonPtr skeleton = loader.parseSkeleton(dart::common::Uri::createFromPath(spec.urdf));
  if (!skeleton) throw ConfigError(spec.urdf + ": DART could not load the URDF (see its message above)");
  if (skeleton->getNumDofs() < 6 || !dynamic_cast<dd::FreeJoint*>(skeleton->getRootJoint()))
    throw ConfigError(spec.urdf + ": the root link did not get a floating joint");
  for (size_t j = 0; j < skeleton->getNumJoints(); ++j) {
    const dd::Joint* joint = skeleton->getJoint(j);
    if (j > 0 && joint->getNumDofs() > 1)
      throw ConfigError(spec.urdf + ": joint '" + joint->getName() + "' has " +
                        std::to_string(joint->getNumDofs()) + " DoFs; only the root may float");
  }
  return std::make_shared<DartRobot>(std::move(skeleton), spec.gravity);
}

std::shared_ptr<dart::dynamics::Skeleton> dartSkeletonOf(const Robot& robot) {
  const auto* dart_robot = dynamic_cast<const DartRobot*>(&robot);
  return dart_robot ? dart_robot->skeleton() : nullptr;
}

RobotPlugin dartRobotPlugin() {
  RobotPlugin plugin;
  plugin.name = "dart";
  plugin.doc = "a URDF with a floating base, through DART (kinematics, dynamics, simulation)";
  plugin.build = [](const RobotSpec& spec, const Params&) { return loadDartRobot(spec); };
  return plugin;
}

}  // namespace forcedist::plugins
