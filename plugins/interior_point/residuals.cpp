// The KKT residuals at the iterate and the measures termination reads: the
// framework's (certificates.hpp), in scaled units.
#include <algorithm>
#include <cmath>

#include "interior_point.hpp"

namespace forcedist::plugins::interior_point {

void InteriorPointSolver::computeResiduals() {
  // r_x = ∇φ̃ + Aᵀy + Gᵀz − Σ D_jᵀ z_j;  r_y = A x − b;  r_lin = G x + s − h;  r_cone = s − D f.
  res_.x = gradient_;
  res_.y = -b_;
  for (int bi = 0; bi < kkt_.numBlocks(); ++bi) {
    BlockKkt::Block& b = kkt_.block(bi);
    const int nb = static_cast<int>(b.vars.size());
    for (int k = 0; k < nb; ++k) b.v[k] = it_.x[b.vars[k]];
    // res_y += A_b x_b and v = A_bᵀ y, by fixed-size products where the sizes allow.
    if (!(m_ == 6 && withFixedSize(nb, [&](auto n) {
          Eigen::Map<const Eigen::Matrix<double, n, 6>> At(b.At.data());
          Eigen::Map<Eigen::Matrix<double, n, 1>> v(b.v.data());
          res_.y.head<6>().noalias() += At.transpose() * v;
          v.noalias() = At * it_.y.head<6>();
        }))) {
      res_.y.noalias() += b.At.transpose() * b.v;
      b.v.noalias() = b.At * it_.y;
    }
    for (int k = 0; k < nb; ++k) res_.x[b.vars[k]] += b.v[k];
  }
  if (model_->wrenchRowsRelaxed()) res_.y.head<6>() -= it_.y.head<6>();  // A x − r = b with r = y at the optimum
  for (int l = 0; l < num_lin_; ++l) {
    const InequalityRow& row = lin_[l];
    const std::vector<int>& vars = kkt_.block(row.block).vars;
    addRowTimes(row, vars, it_.z_lin[l], res_.x);
    res_.lin[l] = rowTimes(row, vars, it_.x) + it_.s_lin[l] - h_[l];
  }
  double gap = 0;
  largest_pair_ = 0;
  for (int l = 0; l < num_lin_; ++l) {
    const double pair = it_.s_lin[l] * it_.z_lin[l];
    gap += pair;
    largest_pair_ = std::max(largest_pair_, std::abs(pair));
  }
  for (int j = 0; j < num_cones_; ++j) {
    const ConeSlot& c = cones_[j];
    const auto z = it_.z_cone.segment<3>(3 * j);
    const double pair = it_.s_cone.segment<3>(3 * j).dot(z);
    gap += pair;
    largest_pair_ = std::max(largest_pair_, std::abs(pair));
    res_.x.segment<3>(c.offset) -= applyDt(z, c.friction);
    res_.cone.segment<3>(3 * j) = it_.s_cone.segment<3>(3 * j) - applyD(it_.x.segment<3>(c.offset), c.friction);
  }
  barrier_ = gap / std::max(1, num_lin_ + num_cones_);
}

// The stationarity residual's normalisation (scaled units): the gradient, at
// least the smaller of a unit gradient in original units and the load's own
// (kSmallestObjectiveScale); phase 1 minimises ½||A x − b||², whose scale is 1.
double InteriorPointSolver::dualScale() const {
  return std::max(model_->hasObjective() ? std::min(c_ * F_, tuning::kSmallestObjectiveScale) : 1.0,
                  gradient_.cwiseAbs().maxCoeff());
}

// Relative to the wrench, to the gradient, and to |φ| (see kSmallestObjectiveScale).
InteriorPointSolver::Measures InteriorPointSolver::measure() const {
  Measures m;
  m.primal = std::max({res_.y.cwiseAbs().maxCoeff(), num_lin_ ? res_.lin.cwiseAbs().maxCoeff() : 0.0,
                       num_cones_ ? res_.cone.cwiseAbs().maxCoeff() : 0.0}) / b_norm_;
  m.dual = res_.x.cwiseAbs().maxCoeff() / dualScale();
  const double floor = model_->hasObjective() ? std::min(c_, tuning::kSmallestObjectiveScale) : 1.0;
  const double objective_scale = std::max(floor, std::abs(c_ * objective_));
  m.gap = largest_pair_ / objective_scale;
  m.objective_scale = objective_scale;
  m.descent = m.primal + res_.x.cwiseAbs().maxCoeff() + barrier_;
  return m;
}

double InteriorPointSolver::merit(const Measures& m) {
  return std::max({m.primal / tuning::kPrimalToleranceFraction, m.dual, m.gap});
}

// The largest amount by which p's s and z leave their cones (rows: fall below
// zero), negative when all are inside (−1e300 with no rows and no cones).
void InteriorPointSolver::largestExcursion(const PrimalDual& p, double& s_out, double& z_out) const {
  s_out = z_out = -1e300;
  for (int l = 0; l < num_lin_; ++l) {
    s_out = std::max(s_out, -p.s_lin[l]);
    z_out = std::max(z_out, -p.z_lin[l]);
  }
  for (int j = 0; j < num_cones_; ++j) {
    const auto s = p.s_cone.segment<3>(3 * j), z = p.z_cone.segment<3>(3 * j);
    s_out = std::max(s_out, s.tail<2>().norm() - s[0]);
    z_out = std::max(z_out, z.tail<2>().norm() - z[0]);
  }
}

// How far s and z lie outside their cones (and rows' s, z below zero), relative
// as in measure(): the polished point is on the boundaries, not inside.
double InteriorPointSolver::coneViolation() const {
  double primal = 0, dual = 0;
  largestExcursion(it_, primal, dual);
  return std::max(std::max(primal, 0.0) / b_norm_, std::max(dual, 0.0) / dualScale());
}

}  // namespace forcedist::plugins::interior_point
