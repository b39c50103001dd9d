#include "world.hpp"

#include <dart/collision/ode/OdeCollisionDetector.hpp>
#include <dart/constraint/ConstraintSolver.hpp>
#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/BoxShape.hpp>
#include <dart/dynamics/ShapeNode.hpp>
#include <dart/dynamics/WeldJoint.hpp>

#include "forcedist/error.hpp"
#include "forcedist/plugins/dart_robot.hpp"

namespace forcedist::simulation {
namespace {
namespace dd = dart::dynamics;

/// The robot's own surfaces: DART takes the smaller of two touching
/// coefficients, so the world's boxes decide.
constexpr double kRobotFriction = 10.0;
constexpr double kGroundSize = 20.0, kGroundDepth = 1.0;  ///< m
constexpr int kPlacementIterations = 200;
constexpr double kPlacementTolerance = 1e-9;   ///< on the IK step (rad, m)
constexpr double kPlacementResidual = 1e-6;    ///< largest accepted pose error of a contact (m, rad)
constexpr double kPlacementPostureWeight = 1e-4;  ///< keeps redundant joints near the posture

dd::SkeletonPtr makeBox(const WorldBox& box) {
  auto skeleton = dd::Skeleton::create(box.name);
  auto pair = skeleton->createJointAndBodyNodePair<dd::WeldJoint>();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = box.pose.rotation;
  T.translation() = box.pose.position;
  pair.first->setTransformFromParentBodyNode(T);
  auto* shape = pair.second->createShapeNodeWith<dd::VisualAspect, dd::CollisionAspect, dd::DynamicsAspect>(
      std::make_shared<dd::BoxShape>(box.size));
  shape->getDynamicsAspect()->setFrictionCoeff(box.friction);
  shape->getDynamicsAspect()->setRestitutionCoeff(0);
  return skeleton;
}

Vector6d poseError(const Pose& target, const Pose& actual) {
  Vector6d e;
  const Eigen::AngleAxisd r(target.rotation * actual.rotation.transpose());
  e.head<3>() = r.angle() * r.axis();  // angular first, as DART's Jacobians
  e.tail<3>() = target.position - actual.position;
  return e;
}

void place(const Scenario& scenario, dd::Skeleton& robot) {
  const Robot& model = *scenario.stack.robot;
  const int n = static_cast<int>(robot.getNumDofs());
  VectorXd posture = VectorXd::Zero(n);
  for (const auto& [joint, angle] : scenario.posture) posture[6 + model.findJoint(joint)] = angle;
  VectorXd q = posture;
  // Start upright above the contacts' centroid.
  Vector3d centroid = Vector3d::Zero();
  for (const Pose& p : scenario.contact_start) centroid += p.position;
  centroid /= static_cast<double>(scenario.contact_start.size());
  q.segment<3>(3) = centroid + Vector3d(0, 0, 1.0);
  robot.setPositions(q);
  const auto& attachments = scenario.stack.binding->attachments();
  double worst = 0;
  for (int iteration = 0; iteration < kPlacementIterations; ++iteration) {
    MatrixXd normal = kPlacementPostureWeight * MatrixXd::Identity(n, n);
    VectorXd rhs = VectorXd::Zero(n);
    rhs.tail(n - 6) = kPlacementPostureWeight * (posture - robot.getPositions()).tail(n - 6);
    worst = 0;
    for (size_t c = 0; c < attachments.size(); ++c) {
      const dd::BodyNode* body = robot.getBodyNode(static_cast<size_t>(attachments[c].link));
      const Eigen::Isometry3d T = body->getWorldTransform();
      const Pose frame = Pose{T.linear(), T.translation()} * attachments[c].offset;
      const Vector6d e = poseError(scenario.contact_start[c], frame);
      worst = std::max(worst, e.cwiseAbs().maxCoeff());
      const MatrixXd J = robot.getWorldJacobian(body, attachments[c].offset.position);
      normal += J.transpose() * J;
      rhs += J.transpose() * e;
    }
    const VectorXd step = normal.ldlt().solve(rhs);
    robot.setVelocities(step);
    robot.integratePositions(1.0);
    if (step.norm() < kPlacementTolerance) break;
  }
  robot.setVelocities(VectorXd::Zero(n));
  if (worst > kPlacementResidual)
    throw ConfigError(scenario.source + ": initial.contacts: the robot cannot reach every contact's start pose (" +
                      "largest error " + std::to_string(worst) + " m or rad): move them closer or change the posture");
}

}  // namespace

SimulationWorld buildWorld(const Scenario& scenario) {
  SimulationWorld w;
  w.world = dart::simulation::World::create("forcedist");
  w.world->setTimeStep(scenario.step);
  w.world->setGravity(Vector3d(0, 0, -9.81));
  w.world->getConstraintSolver()->setCollisionDetector(dart::collision::OdeCollisionDetector::create());

  WorldBox ground;
  ground.name = "ground";
  ground.pose.position = Vector3d(0, 0, -kGroundDepth / 2);
  ground.size = Vector3d(kGroundSize, kGroundSize, kGroundDepth);
  ground.friction = scenario.ground_friction;
  w.world->addSkeleton(makeBox(ground));
  for (const WorldBox& box : scenario.boxes) w.world->addSkeleton(makeBox(box));

  const auto source = plugins::dartSkeletonOf(*scenario.stack.robot);
  if (!source) throw ConfigError(scenario.source + ": stack: simulate needs the robot loaded by the `dart` plugin");
  w.robot = source->cloneSkeleton("robot");
  w.robot->setGravity(Vector3d(0, 0, -9.81));
  for (size_t b = 0; b < w.robot->getNumBodyNodes(); ++b)
    for (dd::ShapeNode* shape : w.robot->getBodyNode(b)->getShapeNodesWith<dd::DynamicsAspect>()) {
      shape->getDynamicsAspect()->setFrictionCoeff(kRobotFriction);
      shape->getDynamicsAspect()->setRestitutionCoeff(0);
    }
  place(scenario, *w.robot);
  w.world->addSkeleton(w.robot);
  return w;
}

}  // namespace forcedist::simulation
