// The objective at the iterate: φ̃ = c φ(F x̃), its gradient, and the Hessian
// blocks (original units). Quadratic terms' Hessians are constant (summed once
// at setup); along a step a quadratic φ follows from H̃ dx without evaluating
// the terms again.
#include <cmath>

#include "interior_point.hpp"

namespace forcedist::plugins::interior_point {

// φ̃ and ∇φ̃ at x̃ (and the Hessian blocks in original units when asked).
bool InteriorPointSolver::evaluate(const Program& program, bool with_hessian) {
  x_original_ = F_ * it_.x;
  gradient_.setZero();
  objective_ = 0;
  if (!model_->hasObjective()) return true;  // phase 1: only the distance to the wrench
  program.refreshWorkspace(workspace_);  // the terms' numbers of this instance, once per instance
  if (with_hessian)
    for (size_t b = 0; b < hessian_.size(); ++b) hessian_[b] = hessian_fixed_[b];
  const auto& terms = program.terms();
  for (size_t k = 0; k < terms.size(); ++k) {
    const std::vector<int>& indices = program.termIndices(static_cast<int>(k));
    VectorXd& xl = workspace_.local_x[k];
    VectorXd& gl = workspace_.local_gradient[k];
    const bool term_hessian = with_hessian && !terms[k].binding->isQuadratic();
    for (size_t a = 0; a < indices.size(); ++a) xl[a] = x_original_[indices[a]];
    double value = 0;
    if (!terms[k].binding->eval(xl, value, &gl, term_hessian ? &workspace_.local_hessian[k] : nullptr,
                                workspace_.terms[k].get()))
      return false;
    const double w = terms[k].weight;
    objective_ += w * value;
    for (size_t a = 0; a < indices.size(); ++a) gradient_[indices[a]] += w * gl[a];
    if (term_hessian) addTermHessian(static_cast<int>(k), w, hessian_);
  }
  gradient_ *= c_ * F_;
  return std::isfinite(objective_) && gradient_.allFinite();
}

// target_b += w × term k's local Hessian (in the workspace): its squares, then its other structural non-zeros.
void InteriorPointSolver::addTermHessian(int k, double w, std::vector<MatrixXd>& target) const {
  const double* local = workspace_.local_hessian[k].data();
  const TermHessianMap& map = term_hessian_[k];
  for (const HessianSquare& q : map.squares)
    target[q.block].block(q.position, q.position, q.size, q.size).noalias() +=
        w * Eigen::Map<const MatrixXd>(local + q.storage, q.size, q.size);
  for (const HessianEntry& e : map.entries) target[e.block](e.row, e.col) += w * local[e.local];
}

// A quadratic φ along a step α d_ (call before takeStep): its gradient and
// value follow from H̃ dx, which stationarityOf computed with the direction.
void InteriorPointSolver::advanceQuadraticModel(double alpha) {
  const double along = gradient_.dot(d_.x), curvature = d_.x.dot(hessian_times_dx_);
  objective_ += (alpha * along + 0.5 * alpha * alpha * curvature) / c_;
  gradient_ += alpha * hessian_times_dx_;
}

}  // namespace forcedist::plugins::interior_point
