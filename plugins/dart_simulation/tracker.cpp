#include "tracker.hpp"

#include <dart/dynamics/BodyNode.hpp>

#include <Eigen/LU>

namespace forcedist::simulation {
namespace {

/// Makes the tracker's least-squares problem strictly convex in q̈ (1/s⁴ per unit weight).
constexpr double kAccelerationRegularization = 1e-6;
/// Step of the central differences of the references' windows (s).
constexpr double kReferenceStep = 1e-4;

template <class F>
void differentiate(const F& f, double t, Vector3d& velocity, Vector3d& acceleration) {
  const double h = kReferenceStep;
  const Vector3d p = f(t + h), m = f(t - h), c = f(t);
  velocity = (p - m) / (2 * h);
  acceleration = (p - 2 * c + m) / (h * h);
}

Vector3d rotationError(const Matrix3d& target, const Matrix3d& actual) {
  const Eigen::AngleAxisd e(target * actual.transpose());
  return e.angle() * e.axis();
}

}  // namespace

Tracker::Tracker(const Scenario& scenario, dart::dynamics::SkeletonPtr skeleton,
                 std::vector<std::pair<int, Pose>> contacts)
    : scenario_(scenario), skeleton_(std::move(skeleton)), contacts_(std::move(contacts)) {
  com0_ = skeleton_->getCOM();
  for (const PointTarget& target : scenario_.points)
    point0_.push_back(skeleton_->getBodyNode(static_cast<size_t>(target.link))->getWorldTransform() * target.point);
  if (scenario_.tracker.upright >= 0)
    upright0_ = skeleton_->getBodyNode(static_cast<size_t>(scenario_.tracker.upright))->getWorldTransform().linear();
  posture_ = skeleton_->getPositions().tail(skeleton_->getNumDofs() - 6);
  const int n = static_cast<int>(skeleton_->getNumDofs());
  normal_ = MatrixXd::Zero(n, n);
  rhs_ = VectorXd::Zero(n);
  qdd_ = VectorXd::Zero(n);
}

Vector3d Tracker::comReference(double t) const {
  Vector3d c = com0_;
  for (const Window& w : scenario_.com) c += w.at(t);
  return c;
}

Vector3d Tracker::pointReference(const PointTarget& target, double t) const {
  Vector3d p = point0_[static_cast<size_t>(&target - scenario_.points.data())];
  for (const Window& w : target.windows) p += w.at(t);
  return p;
}

void Tracker::addTask(const MatrixXd& A, const VectorXd& b, double weight) {
  normal_.noalias() += weight * A.transpose() * A;
  rhs_.noalias() += weight * A.transpose() * b;
}

const VectorXd& Tracker::accelerations(double t) {
  namespace dd = dart::dynamics;
  const int n = static_cast<int>(skeleton_->getNumDofs());
  const VectorXd& dq = skeleton_->getVelocities();
  const TrackerSettings& s = scenario_.tracker;
  normal_ = kAccelerationRegularization * MatrixXd::Identity(n, n);
  rhs_.setZero();

  {  // CoM
    Vector3d v_ref, a_ref;
    differentiate([&](double u) { return comReference(u); }, t, v_ref, a_ref);
    const MatrixXd J = skeleton_->getCOMLinearJacobian();
    const Vector3d bias = skeleton_->getCOMLinearJacobianDeriv() * dq;
    const Vector3d a = a_ref + s.com.kp * (comReference(t) - skeleton_->getCOM()) +
                       s.com.kd * (v_ref - skeleton_->getCOMLinearVelocity());
    addTask(J, a - bias, s.com.weight);
  }
  for (const PointTarget& target : scenario_.points) {
    const dd::BodyNode* body = skeleton_->getBodyNode(static_cast<size_t>(target.link));
    Vector3d v_ref, a_ref;
    differentiate([&](double u) { return pointReference(target, u); }, t, v_ref, a_ref);
    const MatrixXd J = skeleton_->getLinearJacobian(body, target.point);
    const Vector3d bias = skeleton_->getLinearJacobianDeriv(body, target.point) * dq;
    const Vector3d p = body->getWorldTransform() * target.point;
    const Vector3d a = a_ref + s.points.kp * (pointReference(target, t) - p) + s.points.kd * (v_ref - J * dq);
    addTask(J, a - bias, s.points.weight);
  }
  if (s.upright >= 0) {
    const dd::BodyNode* body = skeleton_->getBodyNode(static_cast<size_t>(s.upright));
    const MatrixXd J = skeleton_->getAngularJacobian(body);
    const Vector3d bias = skeleton_->getAngularJacobianDeriv(body) * dq;
    const Vector3d a = s.orientation.kp * rotationError(upright0_, body->getWorldTransform().linear()) -
                       s.orientation.kd * (J * dq);
    addTask(J, a - bias, s.orientation.weight);
  }
  {  // posture: every joint toward where it started
    const int nj = n - 6;
    MatrixXd A = MatrixXd::Zero(nj, n);
    A.rightCols(nj).setIdentity();
    const VectorXd q = skeleton_->getPositions().tail(nj);
    addTask(A, s.posture.kp * (posture_ - q) - s.posture.kd * dq.tail(nj), s.posture.weight);
  }

  // The contacts: each frame's spatial acceleration cancels its velocity.
  const int m = 6 * static_cast<int>(contacts_.size());
  MatrixXd kkt = MatrixXd::Zero(n + m, n + m);
  VectorXd b = VectorXd::Zero(n + m);
  kkt.topLeftCorner(n, n) = normal_;
  b.head(n) = rhs_;
  for (size_t c = 0; c < contacts_.size(); ++c) {
    const dd::BodyNode* body = skeleton_->getBodyNode(static_cast<size_t>(contacts_[c].first));
    const Vector3d& offset = contacts_[c].second.position;
    const MatrixXd J = skeleton_->getWorldJacobian(body, offset);
    const VectorXd bias = skeleton_->getJacobianClassicDeriv(body, offset, dd::Frame::World()) * dq;
    const int row = n + 6 * static_cast<int>(c);
    kkt.block(row, 0, 6, n) = J;
    kkt.block(0, row, n, 6) = J.transpose();
    b.segment(row, 6) = -bias - s.contact_kd * (J * dq);
  }
  const VectorXd solution = kkt.partialPivLu().solve(b);
  qdd_ = solution.head(n);
  return qdd_;
}

}  // namespace forcedist::simulation
