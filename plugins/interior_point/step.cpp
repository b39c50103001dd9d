// Step lengths along a direction d_: to the cones' boundaries, within the
// central path's neighbourhood, and (non-quadratic φ) by a line search on the
// merit.
#include <algorithm>
#include <cmath>

#include "interior_point.hpp"

namespace forcedist::plugins::interior_point {

double InteriorPointSolver::maxStep(const PrimalDual& d, double limit) const {
  double rate = 1.0 / limit;  // largest 1/α over the constraints: one division at the end
  for (int l = 0; l < num_lin_; ++l) {
    rate = std::max(rate, -d.s_lin[l] * inv_s_lin_[l]);
    rate = std::max(rate, -d.z_lin[l] * inv_z_lin_[l]);
  }
  for (int j = 0; j < num_cones_; ++j) {
    rate = soc::maxBoundaryRate(rate, it_.s_cone.segment<3>(3 * j), jnorm2_s_[j], d.s_cone.segment<3>(3 * j));
    rate = soc::maxBoundaryRate(rate, it_.z_cone.segment<3>(3 * j), jnorm2_z_[j], d.z_cone.segment<3>(3 * j));
  }
  return 1.0 / rate;
}

// Every pair's product at least kNeighbourhood × the mean after a step α:
// a pair far more complementary than the average makes the next affine step
// collapse (α_aff → 0).
bool InteriorPointSolver::isCentred(double alpha) const {
  const double floor = tuning::kNeighbourhood * complementarityAfter(alpha);
  for (int l = 0; l < num_lin_; ++l)
    if ((it_.s_lin[l] + alpha * d_.s_lin[l]) * (it_.z_lin[l] + alpha * d_.z_lin[l]) < floor) return false;
  for (int j = 0; j < num_cones_; ++j) {
    const Vector3d s = it_.s_cone.segment<3>(3 * j) + alpha * d_.s_cone.segment<3>(3 * j);
    const Vector3d z = it_.z_cone.segment<3>(3 * j) + alpha * d_.z_cone.segment<3>(3 * j);
    if (soc::scaledMinEigenvalueSquared(s, z) < floor) return false;
  }
  return true;
}

// The mean pair sᵀz along d_ is a quadratic in α: its coefficients once per
// direction, and every step length tried after that costs nothing.
void InteriorPointSolver::expandGapAlongDirection() {
  double g0 = 0, g1 = 0, g2 = 0;
  for (int l = 0; l < num_lin_; ++l) {
    g0 += it_.s_lin[l] * it_.z_lin[l];
    g1 += it_.s_lin[l] * d_.z_lin[l] + d_.s_lin[l] * it_.z_lin[l];
    g2 += d_.s_lin[l] * d_.z_lin[l];
  }
  for (int j = 0; j < num_cones_; ++j) {
    const auto s = it_.s_cone.segment<3>(3 * j), z = it_.z_cone.segment<3>(3 * j);
    const auto ds = d_.s_cone.segment<3>(3 * j), dz = d_.z_cone.segment<3>(3 * j);
    g0 += s.dot(z);
    g1 += s.dot(dz) + ds.dot(z);
    g2 += ds.dot(dz);
  }
  const double pairs = std::max(1, num_lin_ + num_cones_);
  gap_along_[0] = g0 / pairs;
  gap_along_[1] = g1 / pairs;
  gap_along_[2] = g2 / pairs;
}

double InteriorPointSolver::complementarityAfter(double alpha) const {
  return gap_along_[0] + alpha * (gap_along_[1] + alpha * gap_along_[2]);
}

// max over pairs of |sᵀz| after a step α along d_ (measure()'s gap, unnormalised).
double InteriorPointSolver::largestPairAfter(double alpha) const {
  double largest = 0;
  for (int l = 0; l < num_lin_; ++l)
    largest = std::max(largest, std::abs((it_.s_lin[l] + alpha * d_.s_lin[l]) * (it_.z_lin[l] + alpha * d_.z_lin[l])));
  for (int j = 0; j < num_cones_; ++j)
    largest = std::max(largest, std::abs((it_.s_cone.segment<3>(3 * j) + alpha * d_.s_cone.segment<3>(3 * j))
                                             .dot(it_.z_cone.segment<3>(3 * j) + alpha * d_.z_cone.segment<3>(3 * j))));
  return largest;
}

void InteriorPointSolver::takeStep(const PrimalDual& from, double alpha) {
  it_.x = from.x + alpha * d_.x;
  it_.y = from.y + alpha * d_.y;
  it_.s_lin = from.s_lin + alpha * d_.s_lin;
  it_.z_lin = from.z_lin + alpha * d_.z_lin;
  it_.s_cone = from.s_cone + alpha * d_.s_cone;
  it_.z_cone = from.z_cone + alpha * d_.z_cone;
}

// Backtracking from α on ψ = Measures::descent (primal residual + ||r_x||∞ + μ):
// accepts the first α with ψ(α) ≤ (1 − kArmijo α) ψ(0), or one already at the
// tolerance; after kLineSearchHalvings it takes the shortest step anyway (the
// stall logic takes over from there). Leaves the accepted point evaluated.
double InteriorPointSolver::lineSearch(const Program& program, double alpha, double descent) {
  base_ = it_;
  for (int halving = 0; halving <= tuning::kLineSearchHalvings; ++halving, alpha *= 0.5) {
    takeStep(base_, alpha);
    if (!evaluate(program, true)) continue;  // outside a term's domain
    computeResiduals();
    const double trial = measure().descent;
    if (trial <= (1.0 - tuning::kArmijo * alpha) * descent ||
        trial <= tuning::kPrimalToleranceFraction * settings_.tolerance || halving == tuning::kLineSearchHalvings)
      return alpha;
  }
  it_ = base_;
  evaluate(program, true);
  computeResiduals();
  return 0;
}

}  // namespace forcedist::plugins::interior_point
