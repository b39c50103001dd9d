// Where an attempt starts: CVXOPT's cold start (with a non-quadratic φ, forces
// pushed inside their cones), or the previous instance's answer, pushed inside.
#include <algorithm>

#include "forcedist/friction_model.hpp"
#include "interior_point.hpp"

namespace forcedist::plugins::interior_point {

// CVXOPT's start: with W = I, x minimises φ's model plus ½||G x − h||² on A x = b;
// s and z are then shifted into the cones by a common multiple of e. A
// non-quadratic φ starts from `forces` instead when given (scaled units), and
// pushes the forces inside their cones, as any φ does with `inside_cones`.
void InteriorPointSolver::coldStart(const Program& program, const VectorXd* forces, bool inside_cones) {
  const bool inside = inside_cones || model_->startsInsideCones();
  it_.x.setZero();
  it_.y.setZero();
  it_.s_lin.setZero();
  it_.z_lin.setZero();
  it_.s_cone.setZero();
  it_.z_cone.setZero();
  evaluate(program, model_->evaluatesHessian());
  computeResiduals();  // r_lin = −h, r_cone = 0, r_y = −b
  // A non-quadratic φ's gradient at 0 says little about φ near the answer
  // (cop_margin's is all penalty): start from its curvature alone.
  if (inside) res_.x.setZero();
  res_.c_lin.setZero();
  res_.c_cone.setZero();
  if (!assembleAndFactor(true)) return;
  newtonDirection(res_, d_);
  it_.x = d_.x;
  it_.y = d_.y;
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
    for (int l = 0; l < num_lin_; ++l)
      it_.s_lin[l] =
          std::max(h_[l] - rowTimes(lin_[l], kkt_.block(lin_[l].block).vars, it_.x), tuning::kStartRowSlack);
  }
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
