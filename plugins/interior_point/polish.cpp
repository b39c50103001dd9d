// The active-set polish. The endgame's stall (complementarity 1e-8 … 1e-7
// left in an active cone whose slack sits a rounding away from its boundary,
// where the NT-scaled system is too ill-conditioned to reduce it) ends with a
// Newton solve of the KKT conditions on the active set the interior point has
// found: an inactive cone's z = 0, an unloaded force's f = 0, a force on its
// cone's boundary (μ f_z = ||f_xy||) with z = γ J D f, active rows as
// equalities. A guess that the solve contradicts (a free force leaving its
// cone, γ < 0, a free row violated, an active row's z < 0, an unloaded
// force's z outside its cone) is flipped and the solve repeated: at most
// kPolishRounds rounds, none started past time_budget_us. Where the iterate
// leaves a force's side undecided (classifyForPolish) and the first guesses
// end short of the tolerance, a second set of guesses is tried from the same
// iterate. Quadratic stacks only (φ's Hessian is constant); a dense system
// sized at setup (dense_lu.hpp); a result is kept only if its KKT measures
// (cone violations counted) beat the best so far.
#include <algorithm>
#include <limits>

#include "dense_lu.hpp"
#include "interior_point.hpp"

namespace forcedist::plugins::interior_point {
namespace {

/// Writes the polish's Jacobian only on the rounds that factor it (the chord
/// reuses the last one).
struct JacobianWriter {
  MatrixXd& J;
  bool factor;
  void set(int i, int j, double v) const {
    if (factor) J(i, j) = v;
  }
  void add(int i, int j, double v) const {
    if (factor) J(i, j) += v;
  }
};

}  // namespace

// Returns whether a polished answer was kept (it is then best_ and it_).
bool InteriorPointSolver::polishActiveSet(const Program& program, Clock::time_point start) {
  if (!model_->polishes() || !polish_enabled_) return false;
  base_ = it_;  // the best iterate, where gradient_ was evaluated
  const double dual_scale = dualScale();
  const bool ambiguous = classifyForPolish(dual_scale, tuning::kBoundaryMargin);
  bool kept = polishFrom(program, start);
  if (ambiguous && best_merit_ > settings_.tolerance) {
    it_ = base_;
    evaluate(program, false);  // gradient_ at base_ again
    classifyForPolish(dual_scale, tuning::kBoundaryMarginWide);
    kept = polishFrom(program, start) || kept;
  }
  it_ = kept ? best_ : base_;
  polished_ = kept;
  evaluate(program, false);
  computeResiduals();
  return kept;
}

// The rounds from base_ and the guesses in polish_kind_; an improvement
// becomes best_ (base_ keeps the interior point).
bool InteriorPointSolver::polishFrom(const Program& program, Clock::time_point start) {
  for (int round = 0; round < tuning::kPolishRounds; ++round) {
    if (outOfTime(start)) return false;  // time_budget_us: the certified best iterate stands
    if (!solveActiveSet()) return false;
    if (flipContradictedGuesses()) continue;
    if (!evaluate(program, false)) return false;
    computeResiduals();
    const Measures m = measure();
    const double merit = std::max({m.primal, m.dual, m.gap, coneViolation()});
    if (merit >= best_merit_ || m.primal > tuning::kPrimalToleranceFraction * settings_.tolerance) return false;
    best_merit_ = merit;
    best_primal_ = m.primal;
    best_ = it_;
    return true;
  }
  return false;
}

// Near the optimum one side of a pair is inside its cone and the other
// vanishes, or both lie on the boundary. On the central path s ∘ z = μe makes
// the two sides' relative margins (x₀ − ||x̄||)/||x|| equal, about
// μ / (2 s₀ z₀): tiny for a pair on the boundaries, O(1) for a pair with one
// side inside. So: a side that vanishes outright decides (s first); else both
// margins ≤ `flat` put the force on its boundary; else the relatively smaller
// side vanishes. Returns whether that last rule decided a force whose
// margins are ≤ kBoundaryMarginWide (undecided: a loaded force near its apex,
// or an unloaded one with z on its boundary). A row: the relatively smaller
// of slack and multiplier vanishes.
bool InteriorPointSolver::classifyForPolish(double dual_scale, double flat) {
  bool ambiguous = false;
  for (int j = 0; j < num_cones_; ++j) {
    const auto s = it_.s_cone.segment<3>(3 * j), z = it_.z_cone.segment<3>(3 * j);
    const double ns = s.norm(), nz = z.norm();
    const double margin = std::max((s[0] - s.tail<2>().norm()) / std::max(ns, 1e-300),
                                   (z[0] - z.tail<2>().norm()) / std::max(nz, 1e-300));
    if (ns <= tuning::kVanishing * b_norm_) {
      polish_kind_[j] = kUnloaded;
    } else if (nz <= tuning::kVanishing * dual_scale) {
      polish_kind_[j] = kFree;
    } else if (margin <= flat) {
      polish_kind_[j] = kOnBoundary;
    } else {
      ambiguous = ambiguous || margin <= tuning::kBoundaryMarginWide;
      polish_kind_[j] = ns / b_norm_ < nz / dual_scale ? kUnloaded : kFree;
    }
  }
  for (int l = 0; l < num_lin_; ++l)
    polish_kind_[num_cones_ + l] = it_.s_lin[l] / b_norm_ < it_.z_lin[l] / dual_scale ? kActiveRow : kFreeRow;
  std::fill(polish_flips_.begin(), polish_flips_.end(), 0);
  return ambiguous;
}

// Newton on the KKT conditions of the guessed active set, from base_ (the best
// iterate); leaves the result in it_ (s = D f, rows' s = h − G x). Unknowns:
// x, y, then per active row z_l, per unloaded force z_j (3), per force on its
// boundary γ_j. Newton's chord variant: the Jacobian of the start, factored
// once (the start is close to the answer, so each step still gains orders),
// and again where a step gained less than kChordRefactor (a guess flipped
// from the start's leaves the force far from where J was taken).
bool InteriorPointSolver::solveActiveSet() {
  const int N = polishStart();
  MatrixXd& J = polish_jacobian_;
  VectorXd& F = polish_residual_;
  VectorXd& u = polish_unknowns_;
  double previous = std::numeric_limits<double>::infinity();
  bool factor = true;
  for (int newton = 0; newton < tuning::kPolishNewtonSteps; ++newton) {
    polishResidual(N, factor);
    if (!F.head(N).allFinite()) return false;
    const double residual = F.head(N).cwiseAbs().maxCoeff();
    if (residual <= tuning::kPolishConverged * std::max(1.0, u.head(N).cwiseAbs().maxCoeff())) break;
    if (!factor && residual > tuning::kChordRefactor * previous) {
      factor = true;  // the same step again, with J taken here
      --newton;
      continue;
    }
    previous = residual;
    // Regularised in the Jacobian only: the fixed point stays an exact KKT point.
    if (factor) {
      for (int i = 0; i < n_; ++i) J(i, i) += tuning::kPolishRegularization;
      for (int i = n_; i < N; ++i) J(i, i) -= tuning::kPolishRegularization;
      if (!luInPlace(J, N, polish_pivots_)) return false;
    }
    F.head(N) *= -1.0;
    luSolveInPlace(J, N, polish_pivots_, F);
    if (!F.head(N).allFinite()) return false;
    u.head(N) += F.head(N);
    factor = false;
  }
  polishResult();
  return true;
}

// The unknowns at base_; returns their number.
int InteriorPointSolver::polishStart() {
  int N = n_ + m_;
  for (int j = 0; j < num_cones_; ++j) N += polish_kind_[j] == kUnloaded ? 3 : polish_kind_[j] == kOnBoundary ? 1 : 0;
  for (int l = 0; l < num_lin_; ++l) N += polish_kind_[num_cones_ + l] == kActiveRow ? 1 : 0;
  VectorXd& u = polish_unknowns_;
  u.head(n_) = base_.x;
  u.segment(n_, m_) = base_.y;
  int k = n_ + m_;
  for (int l = 0; l < num_lin_; ++l)
    if (polish_kind_[num_cones_ + l] == kActiveRow) u[k++] = std::max(base_.z_lin[l], 0.0);
  for (int j = 0; j < num_cones_; ++j) {
    const Vector3d s = base_.s_cone.segment<3>(3 * j), z = base_.z_cone.segment<3>(3 * j);
    if (polish_kind_[j] == kUnloaded) {
      u.segment<3>(k) = z;
      k += 3;
    } else if (polish_kind_[j] == kOnBoundary) {
      u[k++] = std::max(0.0, z[0] * s[0] - z.tail<2>().dot(s.tail<2>())) / std::max(s.squaredNorm(), 1e-300);
    }
  }
  return N;
}

// The residual F of the active set's KKT conditions at the unknowns (and its
// Jacobian J when `factor`): stationarity ∇φ̃(x) + Aᵀy + Σ g_l z_l − Σ Dᵀ z_j,
// A x − b, the active rows, then the cones (polishCones).
void InteriorPointSolver::polishResidual(int N, bool factor) {
  VectorXd& F = polish_residual_;
  const VectorXd& u = polish_unknowns_;
  const JacobianWriter J{polish_jacobian_, factor};
  if (factor) polish_jacobian_.topLeftCorner(N, N).setZero();
  F.head(N).setZero();
  const auto x = u.head(n_);
  const auto y = u.segment(n_, m_);
  const VectorXd& x0 = base_.x;  // where gradient_ was evaluated
  const double hessian_scale = c_ * F_ * F_;
  F.head(n_) = gradient_;
  for (int bi = 0; bi < kkt_.numBlocks(); ++bi) {
    const BlockKkt::Block& b = kkt_.block(bi);
    const int nb = static_cast<int>(b.vars.size());
    for (int r = 0; r < nb; ++r) {
      const int gr = b.vars[r];
      for (int c = 0; c < nb; ++c) {
        const double h = hessian_scale * hessian_[bi](r, c);
        J.set(gr, b.vars[c], h);
        F[gr] += h * (x[b.vars[c]] - x0[b.vars[c]]);
      }
      for (int e = 0; e < m_; ++e) {
        J.set(gr, n_ + e, b.At(r, e));
        J.set(n_ + e, gr, b.At(r, e));
        F[gr] += b.At(r, e) * y[e];
        F[n_ + e] += b.At(r, e) * x[gr];
      }
    }
  }
  F.segment(n_, m_) -= b_;
  int k = n_ + m_;
  for (int l = 0; l < num_lin_; ++l) {
    if (polish_kind_[num_cones_ + l] != kActiveRow) continue;
    const InequalityRow& row = lin_[l];
    const std::vector<int>& vars = kkt_.block(row.block).vars;
    double gx = 0;
    for (size_t a = 0; a < row.positions.size(); ++a) {
      const int g = vars[row.positions[a]];
      J.add(g, k, row.coefficients[a]);
      J.add(k, g, row.coefficients[a]);
      F[g] += row.coefficients[a] * u[k];
      gx += row.coefficients[a] * x[g];
    }
    F[k++] = gx - h_[l];
  }
  polishCones(k, factor);
}

// The cones' part of polishResidual, from unknown k on: an unloaded force's
// −Dᵀ z and f = 0; a force on its boundary's −γ Dᵀ J D f and μ f_z − ||f_xy||.
void InteriorPointSolver::polishCones(int k, bool factor) {
  VectorXd& F = polish_residual_;
  const VectorXd& u = polish_unknowns_;
  const JacobianWriter J{polish_jacobian_, factor};
  for (int j = 0; j < num_cones_; ++j) {
    const int o = cones_[j].offset;
    const double friction = cones_[j].friction;
    const Vector3d f = u.segment<3>(o);
    if (polish_kind_[j] == kUnloaded) {
      // Dᵀ v = (v1, v2, μ v0).
      const Vector3d z = u.segment<3>(k);
      F.segment<3>(o) -= Vector3d(z[1], z[2], friction * z[0]);
      J.add(o, k + 1, -1.0);
      J.add(o + 1, k + 2, -1.0);
      J.add(o + 2, k, -friction);
      for (int a = 0; a < 3; ++a) {
        J.set(k + a, o + a, 1.0);
        F[k + a] = f[a];
      }
      k += 3;
    } else if (polish_kind_[j] == kOnBoundary) {
      // −γ Dᵀ J D f = γ (f_x, f_y, −μ² f_z).
      const double gamma = u[k];
      const double r = std::max(f.head<2>().norm(), 1e-300);
      F.segment<3>(o) += gamma * Vector3d(f.x(), f.y(), -friction * friction * f.z());
      J.add(o, o, gamma);
      J.add(o + 1, o + 1, gamma);
      J.add(o + 2, o + 2, -gamma * friction * friction);
      J.set(o, k, f.x());
      J.set(o + 1, k, f.y());
      J.set(o + 2, k, -friction * friction * f.z());
      J.set(k, o, -f.x() / r);
      J.set(k, o + 1, -f.y() / r);
      J.set(k, o + 2, friction);
      F[k++] = friction * f.z() - r;
    }
  }
}

// The polished unknowns as an iterate in it_.
void InteriorPointSolver::polishResult() {
  const VectorXd& u = polish_unknowns_;
  it_.x = u.head(n_);
  it_.y = u.segment(n_, m_);
  int k = n_ + m_;
  for (int l = 0; l < num_lin_; ++l) {
    it_.s_lin[l] = h_[l] - rowTimes(lin_[l], kkt_.block(lin_[l].block).vars, it_.x);
    it_.z_lin[l] = polish_kind_[num_cones_ + l] == kActiveRow ? u[k++] : 0.0;
  }
  for (int j = 0; j < num_cones_; ++j) {
    const Vector3d sd = applyD(it_.x.segment<3>(cones_[j].offset), cones_[j].friction);
    it_.s_cone.segment<3>(3 * j) = sd;
    polish_gamma_[j] = 0;
    if (polish_kind_[j] == kUnloaded) {
      it_.z_cone.segment<3>(3 * j) = u.segment<3>(k);
      k += 3;
    } else if (polish_kind_[j] == kOnBoundary) {
      polish_gamma_[j] = u[k++];
      it_.z_cone.segment<3>(3 * j) = polish_gamma_[j] * Vector3d(sd[0], -sd[1], -sd[2]);
    } else {
      it_.z_cone.segment<3>(3 * j).setZero();
    }
  }
}

// After solveActiveSet: flips every guess its result contradicts; false when none.
bool InteriorPointSolver::flipContradictedGuesses() {
  const double tiny = tuning::kContradiction;
  bool flipped = false;
  for (int j = 0; j < num_cones_; ++j) {
    const auto s = it_.s_cone.segment<3>(3 * j);
    const double outside = s.tail<2>().norm() - s[0];
    if (polish_kind_[j] == kFree && outside > tiny * s.norm()) {
      // (A force that left its cone free and pulls inward on its boundary
      // wants no load: the second flip makes it unloaded.)
      polish_kind_[j] = polish_flips_[j]++ ? kUnloaded : kOnBoundary;
      flipped = true;
    } else if (polish_kind_[j] == kOnBoundary && polish_gamma_[j] < 0) {
      polish_kind_[j] = polish_flips_[j]++ ? kUnloaded : kFree;
      flipped = true;
    } else if (polish_kind_[j] == kUnloaded) {
      const auto z = it_.z_cone.segment<3>(3 * j);
      if (z.tail<2>().norm() - z[0] > tiny * z.norm()) {  // the force wants to carry load
        polish_kind_[j] = kOnBoundary;
        flipped = true;
      }
    }
  }
  for (int l = 0; l < num_lin_; ++l) {
    int& kind = polish_kind_[num_cones_ + l];
    if (kind == kFreeRow && it_.s_lin[l] < -tiny * b_norm_) {
      kind = kActiveRow;
      flipped = true;
    } else if (kind == kActiveRow && it_.z_lin[l] < 0) {
      kind = kFreeRow;
      flipped = true;
    }
  }
  return flipped;
}

}  // namespace forcedist::plugins::interior_point
