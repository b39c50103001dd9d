#include "world.hpp"

#include <dart/collision/ode/OdeCollisionDetector.hpp>
#include <dart/constraint/ConstraintSolver.hpp>
#include <dart/constraint/ContactConstraint.hpp>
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
/// Contacts start this far inside their surfaces and DART leaves penetrations up
/// to kContactAllowance uncorrected: a contact resting at zero depth would
/// flicker in and out of detection, and every step it is out the body moves freely.
constexpr double kInitialPenetration = 5e-4;  ///< m
constexpr double kContactAllowance = 1e-3;    ///< m
constexpr double kPlacementTolerance = 1e-10;  ///< pose error at which the IK stops (m, rad)
constexpr double kPlacementResidual = 1e-6;    ///< largest accepted pose error of a contact (m, rad)
constexpr double kPlacementDamping = 1e-8;     ///< of the pseudo-inverse, near singular poses
constexpr double kPlacementPostureGain = 0.2;  ///< share of the posture error corrected per step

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
  // Damped Gauss–Newton on the contacts' pose errors, with the posture pulled
  // towards in the contacts' null space (so it never trades against them).
  const int m = 6 * static_cast<int>(attachments.size()) + 2;  // + the CoM over the ground
  MatrixXd J(m, n);
  VectorXd e(m);
  double worst = 0;
  for (int iteration = 0; iteration < kPlacementIterations; ++iteration) {
    worst = 0;
    for (size_t c = 0; c < attachments.size(); ++c) {
      const dd::BodyNode* body = robot.getBodyNode(static_cast<size_t>(attachments[c].link));
      const Eigen::Isometry3d T = body->getWorldTransform();
      const Pose frame = Pose{T.linear(), T.translation()} * attachments[c].offset;
      Pose target = scenario.contact_start[c];
      target.position -= kInitialPenetration * target.rotation.col(2);
      e.segment<6>(6 * static_cast<Eigen::Index>(c)) = poseError(target, frame);
      J.middleRows<6>(6 * static_cast<Eigen::Index>(c)) = robot.getWorldJacobian(body, attachments[c].offset.position);
    }
    e.tail<2>() = scenario.com_start - robot.getCOM().head<2>();
    J.bottomRows<2>() = robot.getCOMLinearJacobian().topRows<2>();
    worst = e.cwiseAbs().maxCoeff();
    const MatrixXd pinv =
        J.transpose() * (J * J.transpose() + kPlacementDamping * MatrixXd::Identity(m, m)).ldlt().solve(MatrixXd::Identity(m, m));
    VectorXd pull = VectorXd::Zero(n);
    pull.tail(n - 6) = kPlacementPostureGain * (posture - robot.getPositions()).tail(n - 6);
    const VectorXd step = pinv * e + (pull - pinv * (J * pull));
    robot.setVelocities(step);
    robot.integratePositions(1.0);
    if (worst < kPlacementTolerance) break;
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
  dart::constraint::ContactConstraint::setErrorAllowance(kContactAllowance);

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
