// One attempt: from a starting point, iterations of residuals → termination →
// scalings and factorisation → predictor → corrector → step, until the
// measures reach the tolerance, progress stops, or a limit is hit. The best
// iterate (by its largest KKT measure) is what a stopped attempt returns.
#include <algorithm>
#include <cmath>
#include <limits>

#include "interior_point.hpp"

namespace forcedist::plugins::interior_point {

Outcome InteriorPointSolver::iterate(const Program& program, int& iterations, Clock::time_point start,
                                     AttemptRules rules) {
  polished_ = false;  // set by this attempt's polish only: an earlier attempt's is not the answer's
  // The wrench rows' normalisation, max(Program::unitForce(), ||w||∞), in scaled units.
  b_norm_ = std::max(program.unitForce() / F_, b_.cwiseAbs().maxCoeff());
  best_merit_ = std::numeric_limits<double>::infinity();
  best_iteration_ = 0;
  progress_merit_ = std::numeric_limits<double>::infinity();
  short_steps_ = 0;
  polished_early_ = false;
  bool evaluated = false;  // the step has left the iterate evaluated (line search, quadratic model)
  for (int k = 0;; ++k) {
    if (!evaluated) {
      if (!evaluate(program, model_->evaluatesHessian())) return finishAttempt(program, Outcome::numerical_error, start, rules);
      computeResiduals();
    }
    const Measures measures = measure();
    const Outcome stop = checkTermination(program, measures, k, start, rules);
    if (stop != Outcome::not_started) return stop;
    ++iterations;

    if (!assembleAndFactor(false)) return finishAttempt(program, Outcome::numerical_error, start, rules);
    bool final_step = false;
    const double alpha = chooseStep(measures, k, final_step);
    short_steps_ = alpha < tuning::kShortStep ? short_steps_ + 1 : 0;
    if (!final_step && !(alpha > 0)) return finishAttempt(program, Outcome::numerical_error, start, rules);
    evaluated = true;
    if (model_->followsQuadraticModel()) {
      advanceQuadraticModel(alpha);
      takeStep(it_, alpha);
      computeResiduals();
    } else if (model_->searchesLine()) {
      // φ is not its quadratic model: the line search backtracks until the KKT residual drops.
      if (!(lineSearch(program, alpha, measures.descent) > 0))
        return finishAttempt(program, Outcome::numerical_error, start, rules);
    } else {
      takeStep(it_, alpha);
      evaluated = false;
    }
  }
}

Outcome InteriorPointSolver::checkTermination(const Program& program, const Measures& measures, int k,
                                              Clock::time_point start, AttemptRules rules) {
  using namespace tuning;
  const double tol = settings_.tolerance;
  const double primal = measures.primal;
  const double merit = InteriorPointSolver::merit(measures);
  if ((primal <= kPrimalToleranceFraction * tol && measures.dual <= tol && measures.gap <= tol) ||
      (model_->relaxedOptimality() && primal <= kPrimalToleranceFraction * tol && merit <= kNonQuadraticToleranceFactor * tol)) {
    if (settings_.polish_all) {
      storeBest(merit, primal);
      polishActiveSet(program, start,
                      model_->quadratic ? tuning::kPolishedMerit : tuning::kPolishedMeritNonQuadratic);
    }
    return Outcome::optimal;
  }
  if ((model_->searchesCertificate() || primal > tol) && k > 0 &&
      certifiesInfeasibility(program, model_->searchesCertificate()))
    return Outcome::infeasible;
  // The best iterate is the one the answer's status would rank highest (a
  // certifiable one, then one that balances the wrench), then the lowest merit.
  const auto rank = [&](double m, double p) {
    return balancesWrench(p) && m <= settings_.certify_tolerance ? 2 : balancesWrench(p) ? 1 : 0;
  };
  const int best_rank = std::isfinite(best_merit_) ? rank(best_merit_, best_primal_) : -1;
  const int this_rank = rank(merit, primal);
  const bool certifiable = bestIsCertifiable();
  const bool progress = merit < rules.progress * progress_merit_;
  if (this_rank > best_rank || (this_rank == best_rank && merit < best_merit_)) storeBest(merit, primal);
  if (progress) {
    best_iteration_ = k;
    progress_merit_ = merit;
  } else if (short_steps_ >= kShortSteps && !polished_early_ && best_merit_ <= kPolishReachAfterFailure) {
    // Steps have run into a boundary: the polish may finish now what the
    // iterations would crawl to, if ever (kShortStep).
    polished_early_ = true;
    if (polishAfterShortSteps(program, start)) return Outcome::optimal;
  } else if (k - best_iteration_ >= (certifiable ? kPatienceCertifiable : rules.patience)) {
    // Rounding has taken over: near the end, the distance of an active
    // cone's slack to the boundary (~μ) is below the digits of its entries.
    const Outcome stalled = finishAttempt(program, Outcome::stalled, start, rules);
    return stalled == Outcome::stalled && !balancesWrench(best_primal_) ? Outcome::max_iterations : stalled;
  }
  // On an infeasible wrench the primal residual stalls while y grows; phase 1
  // certifies that in a few iterations, where this attempt would run to the end.
  if (rules.may_bail && model_->mayBail() && k >= kBailFirst && primal > kBailResidual * tol &&
      primal > kBailShrink * primal_history_[(k - kBailWindow) % kPrimalHistory])
    return finishAttempt(program, Outcome::looks_infeasible, start, rules);
  primal_history_[k % kPrimalHistory] = primal;
  if (k >= settings_.max_iterations) return finishAttempt(program, Outcome::max_iterations, start, rules);
  if (outOfTime(start)) return finishAttempt(program, Outcome::out_of_time, start, rules);
  return Outcome::not_started;
}

double InteriorPointSolver::chooseStep(const Measures& measures, int k, bool& final_step) {
  using namespace tuning;
  const double tol = settings_.tolerance;
  // Predictor: the affine-scaling direction (rc = λ ∘ λ).
  for (int l = 0; l < num_lin_; ++l) res_.c_lin[l] = lambda_lin_[l] * lambda_lin_[l];
  for (int j = 0; j < num_cones_; ++j)
    res_.c_cone.segment<3>(3 * j) = soc::product(scaling_[j].lambda, scaling_[j].lambda);
  newtonDirection(res_, d_);
  const double step_affine = maxStep(d_, 1e300);  // to the boundary
  const double alpha_affine = std::min(1.0, step_affine);
  // Close to the end (μ small) a quadratic stack's iterate may go nearer the
  // boundary, 1 − √μ instead of step_fraction; with a non-quadratic φ that
  // costs iterations instead (its Hessian moves).
  const double fraction =
      model_->nearBoundarySteps() ? std::max(settings_.step_fraction, 1.0 - std::sqrt(barrier_)) : settings_.step_fraction;
  double alpha = std::min(1.0, fraction * step_affine);
  // The last step of a quadratic stack: when the affine step alone lands
  // within the tolerance (its residuals shrink by 1 − α exactly), take it
  // and skip the corrector's solve; the next check confirms it.
  if (model_->affineShortcuts() && (1.0 - alpha) * measures.primal <= kPrimalToleranceFraction * tol &&
      (1.0 - alpha) * measures.dual <= tol && largestPairAfter(alpha) <= tol * measures.objective_scale) {
    final_step = true;
    return alpha;
  }
  // The first step of an attempt (from a warm start, in practice): when the
  // affine step is all but full, it is taken as it is, without the corrector.
  const bool affine_only = model_->affineShortcuts() && k == 0 && alpha_affine >= kAffineOnlyStep;
  double sigma = std::pow(1.0 - alpha_affine, kCentringExponent);
  if (model_->lagCentring() && barrier_ > 0)
    sigma = std::max(sigma, std::min(kLagCentringMax, kLagCentring * res_.x.cwiseAbs().maxCoeff() / barrier_));
  if (!affine_only) {
    correctorDirection(sigma);
    alpha = std::min(1.0, fraction * maxStep(d_, 1e300));
  }
  expandGapAlongDirection();
  if (!affine_only && complementarityAfter(alpha) > barrier_) {
    // The second-order term misled (far from the path it can): a plain centred step.
    centredDirection(std::max(sigma, kFallbackCentring));
    expandGapAlongDirection();
    alpha = std::min(1.0, fraction * maxStep(d_, 1e300));
  }
  // Stay in the central path's neighbourhood (isCentred).
  const double cut = model_->quadratic ? kCutQuadratic : kCutNonQuadratic;
  for (int backtrack = 0; backtrack < (model_->quadratic ? kCutsQuadratic : kCutsNonQuadratic) && !isCentred(alpha);
       ++backtrack)
    alpha *= cut;
  // Nor, on a quadratic stack, let the gap grow: the second-order term
  // α² Δsᵀ Δz can outweigh the centred decrease, and such steps can
  // alternate with shrinking ones forever. (A non-quadratic φ needs the
  // freedom: its Hessian moves, and the guard there stalls rows.)
  if (model_->gapGuard())
    for (int backtrack = 0; backtrack < kGapHalvings && complementarityAfter(alpha) > barrier_; ++backtrack)
      alpha *= 0.5;
  return alpha;
}

// A quick polish of the iterate (without the polish's damped-Newton
// fallback). Only a certified one counts: otherwise the attempt goes on from
// the same iterate with the same best (a polished point, on its boundaries,
// is no place for the attempt's end to polish from).
bool InteriorPointSolver::polishAfterShortSteps(const Program& program, Clock::time_point start) {
  best_before_polish_ = best_;
  const double merit_before = best_merit_, primal_before = best_primal_;
  quick_polish_ = true;
  polishActiveSet(program, start, settings_.tolerance);
  quick_polish_ = false;
  if (bestIsCertifiable()) {
    if (!polished_) {  // the best iterate was certifiable already
      restoreBest();
      evaluate(program, false);
      computeResiduals();
    }
    return true;
  }
  if (polished_) {  // a better polished point was kept: the iterate it came from goes on
    it_ = base_;
    evaluate(program, false);
    computeResiduals();
    polished_ = false;
  }
  best_ = best_before_polish_;
  best_merit_ = merit_before;
  best_primal_ = primal_before;
  return false;
}

// Corrector: centring σμ and Mehrotra's second-order term (W⁻¹Δs_a) ∘ (W Δz_a),
// added to the predictor's right-hand sides (d_ holds the predictor).
void InteriorPointSolver::correctorDirection(double sigma) {
  for (int l = 0; l < num_lin_; ++l) res_.c_lin[l] += d_.s_lin[l] * d_.z_lin[l] - sigma * barrier_;
  for (int j = 0; j < num_cones_; ++j) {
    const soc::Scaling& sc = scaling_[j];
    Vector3d rc = soc::product(sc.W_inv * d_.s_cone.segment<3>(3 * j), sc.W * d_.z_cone.segment<3>(3 * j));
    rc[0] -= sigma * barrier_;
    res_.c_cone.segment<3>(3 * j) += rc;
  }
  newtonDirection(res_, d_);
}

// A centred direction without the second-order term: rc = λ ∘ λ − σμ e.
void InteriorPointSolver::centredDirection(double sigma) {
  for (int l = 0; l < num_lin_; ++l) res_.c_lin[l] = lambda_lin_[l] * lambda_lin_[l] - sigma * barrier_;
  for (int j = 0; j < num_cones_; ++j) {
    res_.c_cone.segment<3>(3 * j) = soc::product(scaling_[j].lambda, scaling_[j].lambda);
    res_.c_cone[3 * j] -= sigma * barrier_;
  }
  newtonDirection(res_, d_);
}

// An attempt that stops short of optimal or infeasible leaves its best
// iterate in place, with its residuals, polished where that may certify it.
Outcome InteriorPointSolver::finishAttempt(const Program& program, Outcome outcome, Clock::time_point start,
                                           AttemptRules rules) {
  using namespace tuning;
  const double tol = settings_.tolerance;
  if (outcome == Outcome::optimal || outcome == Outcome::infeasible) return outcome;
  // A breakdown on an infeasible problem leaves y large along the certificate.
  if (certifiesInfeasibility(program, true)) return Outcome::infeasible;
  if (!std::isfinite(best_merit_)) return outcome;
  restoreBest();
  evaluate(program, false);
  computeResiduals();
  // A stall short of the tolerance: the active-set polish (time permitting).
  // An attempt that stalls, or ends in a Newton system too ill-conditioned to
  // factor, polishes from further away (the polish solves the wrench rows
  // exactly): its end game was still closing the gap.
  const bool failed = outcome == Outcome::numerical_error || (rules.polish_stalls && outcome == Outcome::stalled);
  if (best_merit_ > tol && best_merit_ <= (failed ? kPolishReachAfterFailure : settings_.certify_tolerance) &&
      (failed || balancesWrench(best_primal_)))
    polishActiveSet(program, start, tol);
  // (best_primal_ may have changed in the polish.)
  if (bestIsCertifiable()) return Outcome::optimal;
  // Out of iterations, or a factorisation broken down, with a feasible best
  // iterate: an answer, just not a certified one.
  if ((outcome == Outcome::max_iterations || outcome == Outcome::numerical_error) && balancesWrench(best_primal_))
    return Outcome::stalled;
  return outcome;
}

bool InteriorPointSolver::balancesWrench(double primal) const {
  return primal <= tuning::kPrimalToleranceFraction * settings_.tolerance;
}

bool InteriorPointSolver::bestIsCertifiable() const {
  return best_merit_ <= settings_.certify_tolerance && balancesWrench(best_primal_);
}

void InteriorPointSolver::storeBest(double merit, double primal) {
  best_merit_ = merit;
  best_primal_ = primal;
  best_ = it_;  // same sizes: a copy, no allocation
}

void InteriorPointSolver::restoreBest() { it_ = best_; }

bool InteriorPointSolver::outOfTime(Clock::time_point start) const {
  return settings_.time_budget_us > 0 &&
         std::chrono::duration<double, std::micro>(Clock::now() - start).count() > settings_.time_budget_us;
}

}  // namespace forcedist::plugins::interior_point
