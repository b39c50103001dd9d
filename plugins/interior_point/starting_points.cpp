// Where an attempt starts: a quadratic φ's cold start near the central path,
// CVXOPT's (with a non-quadratic φ, forces pushed inside their cones), or the
// previous instance's answer, pushed inside.
#include <algorithm>

#include "forcedist/friction_model.hpp"
#include "interior_point.hpp"

namespace forcedist::plugins::interior_point {

// The direction from the origin with W = I / √weight, into d_ and it_'s x
// and y: x minimises φ's model plus ½ weight ||G x − h||² on A x = b (φ's
// curvature alone with `curvature_only`).
bool InteriorPointSolver::solveFromOrigin(const Program& program, double weight, bool curvature_only) {
  it_.setZero();
  evaluate(program, model_->evaluatesHessian());
  computeResiduals();  // r_lin = −h, r_cone = 0, r_y = −b
  if (curvature_only) res_.x.setZero();
  res_.c_lin.setZero();
  res_.c_cone.setZero();
  if (!assembleAndFactor(true, weight)) return false;
  newtonDirection(res_, d_);
  it_.x = d_.x;
  it_.y = d_.y;
  return true;
}

// CVXOPT's start: with W = I, x minimises φ's model plus ½||G x − h||² on A x = b;
// s and z are then shifted into the cones by a common multiple of e. A
// non-quadratic φ starts from `forces` instead when given (scaled units), and
// pushes the forces inside their cones, as any φ does with `inside_cones`.
void InteriorPointSolver::coldStart(const Program& program, const VectorXd* forces, bool inside_cones) {
  const bool inside = inside_cones || model_->startsInsideCones();
  // A non-quadratic φ's gradient at 0 says little about φ near the answer
  // (cop_margin's is all penalty): start from its curvature alone.
  if (!solveFromOrigin(program, 1.0, inside)) return;
  double ts = 0, tz = 0;
  largestExcursion(d_, ts, tz);
  const double shift_s = ts >= -tuning::kStartInsideSlack ? 1.0 + ts : 0.0;
  const double shift_z = tz >= -tuning::kStartInsideSlack ? 1.0 + tz : 0.0;
  it_.s_lin = d_.s_lin.array() + shift_s;
  it_.z_lin = d_.z_lin.array() + shift_z;
  it_.s_cone = d_.s_cone;
  it_.z_cone = d_.z_cone;
  for (int j = 0; j < num_cones_; ++j) {
    it_.s_cone[3 * j] += shift_s;
    it_.z_cone[3 * j] += shift_z;
  }
  if (inside) {
    // Start a non-quadratic φ where it is well behaved: forces inside their
    // cones, the terms' auxiliaries set from them (cop_margin's f_min, F_max
    // otherwise start deep in an exponential, where Newton crawls at 1/r per
    // iteration), and the inequality slacks that these leave.
    // (The forces of the start are kept, just pushed inside: slacks shifted by
    // CVXOPT's common multiple of e would carry ~F/μ of extra load each.)
    if (forces) it_.x = *forces;
    for (int j = 0; j < num_cones_; ++j) {
      Vector3d s = applyD(it_.x.segment<3>(cones_[j].offset), cones_[j].friction);
      soc::pushInside(s, tuning::kStartPush);
      it_.s_cone.segment<3>(3 * j) = s;
    }
    forcesFromSlacks();
    pushInsidePyramids(program);
    x_original_ = F_ * it_.x;
    program.startAuxiliaries(x_original_, workspace_);
    it_.x = x_original_ / F_;
    rowSlacksAtLeast(tuning::kStartRowSlack);
  }
}

// Each inequality row's slack h − G x at the iterate's x, at least `floor`.
void InteriorPointSolver::rowSlacksAtLeast(double floor) {
  for (int l = 0; l < num_lin_; ++l)
    it_.s_lin[l] = std::max(h_[l] - rowTimes(lin_[l], kkt_.block(lin_[l].block).vars, it_.x), floor);
}

// A quadratic φ's cold start near its central path: x minimises φ plus a
// light ½ w ||G x − h||² on A x = b (nearly φ's own equality-constrained
// minimiser; the term only fixes what φ leaves free), its forces pushed
// inside their cones and its rows' slacks made positive; then each pair is
// put on the central path, s ∘ z = μ e, so that a pair pushed to its
// boundary starts with a multiplier of the order of φ's gradient and a
// loaded one with almost none. False when the system does not factor, or
// when the cones take more than kCentralStartLargestPush of the load to
// reach (shear at the friction limit: the minimiser is then far from the
// optimum's active set); the caller then starts as CVXOPT does.
bool InteriorPointSolver::centralStart(const Program& program) {
  using namespace tuning;
  if (!solveFromOrigin(program, kCentralStartWeight, false)) return false;
  // The load (1 in scaled units) shared by the cones, each pushed by a share of kCentralStartPush.
  const double push = kCentralStartPush / std::max(1, num_cones_);
  double pushed = 0;
  for (int j = 0; j < num_cones_; ++j) {
    Vector3d s = applyD(it_.x.segment<3>(cones_[j].offset), cones_[j].friction);
    const double before = s[0];
    soc::pushInside(s, push);
    pushed += (s[0] - before) / cones_[j].friction;
    it_.s_cone.segment<3>(3 * j) = s;
    // z = μ s⁻¹, the Jordan inverse J s / sᵀJs.
    const double det = (s[0] - s.tail<2>().norm()) * (s[0] + s.tail<2>().norm());
    it_.z_cone.segment<3>(3 * j) = (kCentralStartBarrier / det) * Vector3d(s[0], -s[1], -s[2]);
  }
  if (pushed > kCentralStartLargestPush) return false;
  forcesFromSlacks();
  pushInsidePyramids(program);
  rowSlacksAtLeast(push);
  for (int l = 0; l < num_lin_; ++l) it_.z_lin[l] = kCentralStartBarrier / it_.s_lin[l];
  return it_.x.allFinite() && it_.y.allFinite() && it_.z_cone.allFinite() && it_.z_lin.allFinite();
}

// x_j = D⁻¹ s_j: every force strictly inside its cone, so r_cone = 0 and stays
// 0 along Newton steps. A non-quadratic term may then rely on positive
// normal forces (cop_margin's perspective needs a positive load).
void InteriorPointSolver::forcesFromSlacks() {
  for (int j = 0; j < num_cones_; ++j) {
    const Vector3d s = it_.s_cone.segment<3>(3 * j);
    it_.x.segment<3>(cones_[j].offset) = Vector3d(s[1], s[2], s[0] / cones_[j].friction);
  }
}

// The same for forces in friction pyramids (their facets are inequality rows):
// each strictly inside, with a normal force of at least the cones' push.
void InteriorPointSolver::pushInsidePyramids(const Program& program) {
  for (const ForceBlock& force : program.forces()) {
    if (force.cone) continue;
    const FrictionModel& model = program.contacts()[force.contact].frictionModel();
    auto f = it_.x.segment<3>(force.offset);
    f.z() = std::max(f.z(), tuning::kStartPush);
    // Shear at most half of what the facets allow.
    const double allowed = 0.5 * model.facetReach() * force.friction * f.z();
    double reach = 0;
    for (int i = 0; i < model.facets; ++i) reach = std::max(reach, model.facetNormal(i).dot(f.head<2>()));
    if (reach > allowed) f.head<2>() *= allowed / reach;
  }
}

// The previous answer, rescaled to this instance and pushed inside the cones:
// each side of a pair by up to warm_margin, less when its partner is large
// (tuning::kWarmPairProduct).
void InteriorPointSolver::warmStart() {
  rescale(previous_, 1.0 / F_, c_ * F_, it_);
  const double margin = settings_.warm_margin;
  auto pushFor = [margin](double partner) {
    return margin * std::min(1.0, tuning::kWarmPairProduct / std::max(partner, 1e-300));
  };
  for (int l = 0; l < num_lin_; ++l) {
    const double s = it_.s_lin[l], z = it_.z_lin[l];
    it_.s_lin[l] = std::max(s, pushFor(z));
    it_.z_lin[l] = std::max(z, pushFor(s));
  }
  for (int j = 0; j < num_cones_; ++j) {
    Vector3d s = it_.s_cone.segment<3>(3 * j), z = it_.z_cone.segment<3>(3 * j);
    const double s_size = s.norm(), z_size = z.norm();
    soc::pushInside(s, pushFor(z_size));
    soc::pushInside(z, pushFor(s_size));
    it_.s_cone.segment<3>(3 * j) = s;
    it_.z_cone.segment<3>(3 * j) = z;
  }
  if (!model_->quadratic) forcesFromSlacks();
}

}  // namespace forcedist::plugins::interior_point
