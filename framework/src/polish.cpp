#include "forcedist/polish.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace forcedist {
namespace {

/// Rounds of guesses before the least-violating polished point is kept.
constexpr int kCorrectionRounds = 20;
/// Rounds whose contradicted guesses are all flipped at once; later rounds
/// flip one at a time (simultaneous flips can cycle near a degenerate optimum).
constexpr int kSimultaneousFlipRounds = 4;
/// Newton steps per round: the start is a primal point only, further from
/// the answer than an interior point's iterate with its multipliers.
constexpr int kNewtonSteps = 30;
/// Halvings of a Newton step before the round stops where it is.
constexpr int kStepHalvings = 20;
/// A round whose residual (scaled units: load 1, φ O(1)) ends above this did
/// not converge: its contradicted guesses, else its worst constraint, are given up.
constexpr double kWorkingPrecision = 1e-9;
/// The largest dense system the polish builds (unknowns): 32 MB, allocated
/// at setup; beyond it (~150 contacts) the polish is off and the solver's
/// own multipliers, or recoverMultipliers, are certified instead.
constexpr int kMaxUnknowns = 2000;

// Largest wrong-sign dual or primal violation, relative (0 at a KKT point of
// the convex program once stationarity holds, which the Newton solve ensures).
double worstViolation(const Program& program, const PolishPoint& p, double scale) {
  double worst = 0;
  const double dual_scale = std::max(1.0, p.cone_dual.size() ? p.cone_dual.cwiseAbs().maxCoeff() : 0.0);
  for (int j = 0; j < program.numForces(); ++j) {
    const ForceBlock& force = program.forces()[j];
    if (!force.cone) continue;  // a friction pyramid's facets are rows (below)
    const Vector3d f = p.x.segment<3>(force.offset);
    const Vector3d sd = p.cone_dual.segment<3>(3 * j);
    worst = std::max(worst, (f.head<2>().norm() - force.friction * f.z()) / scale);
    worst = std::max(worst, (force.friction * sd.head<2>().norm() - sd.z()) / dual_scale);
  }
  const double row_dual_scale =
      std::max(1.0, p.inequality_dual.size() ? p.inequality_dual.cwiseAbs().maxCoeff() : 0.0);
  for (size_t k = 0; k < program.inequalities().size(); ++k) {
    const LinearRow& row = program.inequalities()[k];
    worst = std::max(worst, (row.valueAt(p.x) - row.rhs) / scale);
    worst = std::max(worst, -p.inequality_dual[k] / row_dual_scale);
  }
  return worst;
}

}  // namespace

void PrimalPolish::setup(const Program& program) {
  program_ = &program;
  PolishSettings settings;
  settings.newton_steps = kNewtonSteps;
  settings.chord_refactor = 0;  // Newton itself: the multipliers start at zero, far from the answer's
  // Full steps that did not converge may overshoot where a surface curves
  // sharply: the same guess again, with damped steps.
  settings.fallback_above = kWorkingPrecision;
  settings.fallback_newton_steps = kNewtonSteps;
  settings.fallback_halvings = kStepHalvings;
  polish_.setup(program, kMaxUnknowns, settings);
  guess_.reset(program);
  for (PolishPoint* p : {&start_, &trial_, &best_}) p->resize(program);
}

bool PrimalPolish::polish(Solution& s, double force_scale, double tol) noexcept {
  if (!polish_.enabled()) return false;
  const double scale = std::max(program_->unitForce(), force_scale);
  guessActiveSet(*program_, s.x, tol * scale, guess_);
  start_.x = s.x;  // and the multipliers from zero
  start_.wrench_dual.setZero();
  start_.equality_dual.setZero();
  start_.inequality_dual.setZero();
  start_.cone_dual.setZero();
  PolishScale units = polish_.suggestScale(s.x);
  units.force = scale;
  // Degenerate optima can make the corrections cycle between sets whose
  // points all satisfy the KKT conditions to working precision, so the
  // least-violating polished point is kept: the caller's certificate decides.
  double best_violation = std::numeric_limits<double>::infinity();
  for (int round = 0; round < kCorrectionRounds; ++round) {
    if (!polish_.solve(guess_, start_, units, trial_)) break;
    if (polish_.residual() > kWorkingPrecision) {  // (its multipliers say nothing)
      if (!polish_.relaxWorst(guess_)) break;
      continue;
    }
    const double violation = worstViolation(*program_, trial_, scale);
    const bool improved = violation < best_violation;
    if (improved) {
      best_violation = violation;
      std::swap(best_, trial_);
    }
    const PolishPoint& polished = improved ? best_ : trial_;
    // The next round starts from this one's answer, with its cone
    // multipliers: a force released from its apex starts on the side its
    // multiplier asks for load.
    start_.x = polished.x;
    start_.cone_dual = polished.cone_dual;
    if (!polish_.flipContradicted(guess_, polished, round >= kSimultaneousFlipRounds)) break;
  }
  if (!std::isfinite(best_violation)) return false;
  best_.to(s);
  return true;
}

bool polishSolution(const Program& program, Solution& solution, double force_scale, double tol) {
  PrimalPolish polish;
  polish.setup(program);
  return polish.polish(solution, force_scale, tol);
}

}  // namespace forcedist
