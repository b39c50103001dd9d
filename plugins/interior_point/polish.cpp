// interior_point's use of the active-set polish (forcedist/active_set_polish.hpp,
// which ipopt uses too). The endgame's stall (complementarity 1e-8 … 1e-7
// left in an active cone whose slack sits a rounding away from its boundary,
// where the NT-scaled system is too ill-conditioned to reduce it) ends with a
// Newton solve of the KKT conditions on the active set the interior point has
// found: an inactive cone's z = 0, an unloaded force's f = 0, a force on its
// cone's boundary (μ f_z = ||f_xy||) with z = γ J D f, active rows as
// equalities. The guesses come from the iterate's pairs (classifyForPolish);
// a guess that the solve contradicts is flipped and the solve repeated, one
// that leaves the system unsolved gives up its worst constraint: at most
// kPolishRounds rounds, none started past time_budget_us. Where the iterate
// leaves a force's side undecided and the first guesses end short of the
// goal, a second set of guesses is tried from the same iterate. Stalls of
// quadratic stacks (ProblemModel::polishes), and every answer of any stack
// under polish_all: the tolerance leaves a line of optima (ankle effort's)
// or a weakly active vertex force undecided by up to ~1e-4 m of CoP, the
// polished answer is the optimum to rounding. A result is kept only if its
// KKT measures (cone violations counted) beat the best so far.
#include <algorithm>
#include <limits>

#include "interior_point.hpp"

namespace forcedist::plugins::interior_point {

// Returns whether a polished answer was kept (it is then best_ and it_).
// A second set of guesses is tried where the first leave the best merit
// above `goal` and the iterate left a force's side undecided, or always
// under polish_all (whose goal is the optimum to rounding). A best that is
// certifiable already is only refined (the answer is optimal either way, and
// a kept point is certifiable too): one set of guesses, and rounds only while
// they have spent fewer than kRefiningFactorizations. Where both sets may
// run, the first hands over to the second after kFirstGuessesFactorizations
// and resumes, from its start, only if the second ends short as well.
bool InteriorPointSolver::polishActiveSet(const Program& program, Clock::time_point start, double goal) {
  if (!polish_.enabled() || !model_->stack_objective || !(model_->polishes() || settings_.polish_all)) return false;
  base_ = it_;  // the best iterate
  const bool refining = bestIsCertifiable() && !settings_.polish_all;
  polishStart();
  const double dual_scale = dualScale();
  const bool ambiguous = classifyForPolish(dual_scale, tuning::kBoundaryMargin);
  const bool second_set = (ambiguous && !refining) || settings_.polish_all;
  const bool handing_over = second_set && !settings_.polish_all;
  constexpr int kUnlimited = std::numeric_limits<int>::max();
  polish_budget_ = refining ? tuning::kRefiningFactorizations
                            : (handing_over ? tuning::kFirstGuessesFactorizations : kUnlimited);
  bool kept = polishFrom(program, start, goal);
  const bool first_cut_short = handing_over && polish_budget_ <= 0;
  auto again = [&](double flat) {  // from base_ with guesses at `flat`, without a budget
    it_ = base_;
    evaluate(program, false);  // gradient_ at base_ again
    classifyForPolish(dual_scale, flat);
    polish_budget_ = kUnlimited;
    kept = polishFrom(program, start, goal) || kept;
  };
  if (second_set && best_merit_ > goal) again(tuning::kBoundaryMarginWide);
  if (first_cut_short && best_merit_ > goal) again(tuning::kBoundaryMargin);
  if (settings_.polish_all)
    for (double active : tuning::kPrimalPolishActive) {
      if (best_merit_ <= goal || outOfTime(start)) break;
      kept = polishPrimal(program, active) || kept;
    }
  it_ = kept ? best_ : base_;
  polished_ = kept;
  evaluate(program, false);
  computeResiduals();
  return kept;
}

// The rounds from base_ and the guesses in polish_guess_; every converged
// round's point that beats the best so far (by its KKT measures, cone
// violations counted) becomes best_, contradicted or not: near a degenerate
// optimum the flips can cycle between guesses whose points all satisfy the
// KKT conditions to rounding. The rounds end once the best meets `goal`
// (what a further guess could add is below the caller's tolerance). base_
// keeps the interior point.
bool InteriorPointSolver::polishFrom(const Program& program, Clock::time_point start, double goal) {
  bool kept = false;
  for (int round = 0; round < tuning::kPolishRounds; ++round) {
    // time_budget_us or a refinement's budget spent: the best so far stands
    if (outOfTime(start) || polish_budget_ <= 0) return kept;
    const bool solved = polish_.solve(polish_guess_, polish_start_, PolishScale{F_, c_}, polish_result_,
                                      !quick_polish_, polish_budget_);
    polish_budget_ -= polish_.factorizations();
    if (!solved) return kept;
    if (polish_.residual() > tuning::kPolishConverged) {  // (its multipliers say nothing)
      if (!polish_.relaxWorst(polish_guess_)) return kept;
      continue;
    }
    polishResult();
    bool better = false;
    if (!keepIfBetter(program, better)) return kept;
    kept = kept || better;
    if (best_merit_ <= goal) return kept;
    if (!polish_.flipContradicted(polish_guess_, polish_result_)) return kept;
  }
  return kept;
}

// The primal-only polish from base_'s forces (guesses from their distances,
// multipliers from zero, more rounds): where the iterate's pairs mislead.
bool InteriorPointSolver::polishPrimal(const Program& program, double active) {
  primal_polished_.x = F_ * base_.x;
  if (!primal_polish_.polish(primal_polished_, F_ * b_norm_, active)) return false;
  polish_result_.from(primal_polished_);
  polishResult();
  bool better = false;
  return keepIfBetter(program, better) && better;
}

// The polished point in it_ becomes best_ where its KKT measures (cone
// violations counted) beat the best so far and it balances the wrench;
// false when φ cannot be evaluated there.
bool InteriorPointSolver::keepIfBetter(const Program& program, bool& better) {
  if (!evaluate(program, false)) return false;
  computeResiduals();
  const Measures m = measure();
  const double polished_merit = std::max(merit(m), coneViolation());
  better = polished_merit < best_merit_ && balancesWrench(m.primal);
  if (better) storeBest(polished_merit, m.primal);
  return true;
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
    ConeGuess& guess = polish_guess_.force[cones_[j].force];
    if (ns <= tuning::kVanishing * b_norm_) {
      guess = ConeGuess::unloaded;
    } else if (nz <= tuning::kVanishing * dual_scale) {
      guess = ConeGuess::free;
    } else if (margin <= flat) {
      guess = ConeGuess::on_surface;
    } else {
      ambiguous = ambiguous || margin <= tuning::kBoundaryMarginWide;
      guess = ns / b_norm_ < nz / dual_scale ? ConeGuess::unloaded : ConeGuess::free;
    }
  }
  for (int l = 0; l < num_lin_; ++l) polish_guess_.row_active[l] = it_.s_lin[l] / b_norm_ < it_.z_lin[l] / dual_scale;
  std::fill(polish_guess_.flips.begin(), polish_guess_.flips.end(), 0);
  return ambiguous;
}

// base_ (the best iterate) in the program's units, where the polish starts.
void InteriorPointSolver::polishStart() {
  const double dual = 1.0 / (c_ * F_);
  PolishPoint& p = polish_start_;
  p.x = F_ * base_.x;
  p.wrench_dual = dual * base_.y.head<6>();
  for (int e = 0; e < num_eq_; ++e) p.equality_dual[e] = dual * base_.y[6 + e];
  p.inequality_dual = dual * base_.z_lin;
  p.cone_dual.setZero();
  for (int j = 0; j < num_cones_; ++j)
    p.cone_dual.segment<3>(3 * cones_[j].force) = dual * applyDt(base_.z_cone.segment<3>(3 * j), cones_[j].friction);
}

// The polished point as an iterate in it_ (s = D f, rows' s = h − G x).
void InteriorPointSolver::polishResult() {
  const PolishPoint& p = polish_result_;
  const double dual = c_ * F_;
  it_.x = p.x / F_;
  it_.y.head<6>() = dual * p.wrench_dual;
  for (int e = 0; e < num_eq_; ++e) it_.y[6 + e] = dual * p.equality_dual[e];
  for (int l = 0; l < num_lin_; ++l) {
    it_.s_lin[l] = h_[l] - rowTimes(lin_[l], kkt_.block(lin_[l].block).vars, it_.x);
    it_.z_lin[l] = dual * p.inequality_dual[l];
  }
  for (int j = 0; j < num_cones_; ++j) {
    const ConeSlot& cone = cones_[j];
    it_.s_cone.segment<3>(3 * j) = applyD(it_.x.segment<3>(cone.offset), cone.friction);
    const Vector3d sd = p.cone_dual.segment<3>(3 * cone.force);  // = Dᵀ z
    it_.z_cone.segment<3>(3 * j) = dual * Vector3d(sd.z() / cone.friction, sd.x(), sd.y());
  }
}

}  // namespace forcedist::plugins::interior_point
