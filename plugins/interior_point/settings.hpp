#pragma once
// Every number that steers the interior-point method, named once: the user's
// options (the plugin's parameters) and the tuned constants, each with why
// its value. Tolerances are relative (the solver works in units where the load
// is 1 and the objective O(1)); "scaled units" below means those units.

namespace forcedist::plugins::interior_point {

/// The plugin's parameters (interiorPointSolverPlugin lists them for users).
struct Settings {
  double tolerance = 1e-8;          ///< relative KKT residuals at which iterations stop
  int max_iterations = 50;          ///< per attempt
  double time_budget_us = 0;        ///< 0: no budget
  bool warm_start = true;
  double warm_margin = 1e-4;        ///< how far inside the cones a warm start is pushed (scaled units)
  double certify_tolerance = 1e-7;  ///< a stalled best iterate at or below this is optimal
  double step_fraction = 0.99;      ///< of the step to the cone boundary
  bool polish_all = false;          ///< polish converged answers too, not only stalled ones
};

/// The tuned constants. The reaching motion's iteration counts and the
/// batteries' statuses are what they were tuned on (CHANGELOG.md has the figures).
namespace tuning {

// --- termination ---
/// The wrench residual is held to this fraction of the tolerance: it is cheap
/// to reduce, and it is the figure users read.
constexpr double kPrimalToleranceFraction = 0.1;
/// A non-quadratic φ moves its Hessian under every step: the last factor down
/// to the tolerance costs most of an iteration, and this multiple is enough.
constexpr double kNonQuadraticToleranceFactor = 5;
/// An iteration makes progress when its merit (the largest KKT measure, each
/// relative to its tolerance) falls below this fraction of the merit at the
/// last iteration that did. A crawl of tiny gains is no progress: near a
/// degenerate optimum (a force at its cone's apex with a vanishing
/// multiplier) an attempt can gain a few per cent an iteration for tens of
/// iterations, and patience, not the crawl, then decides. The restart after
/// phase 1 counts every gain (AttemptRules::progress): on an infeasible
/// wrench its multipliers grow along the certificate while the merit crawls.
constexpr double kProgress = 0.7;
/// Iterations without progress before an attempt stops: cold, warm (a warm
/// start that stops improving is abandoned early for a cold one), certifiable.
constexpr int kPatienceCold = 20, kPatienceWarm = 8, kPatienceCertifiable = 2;
/// Steps shorter than kShortStep, kShortSteps in a row, mean the iterate has
/// run into a boundary it cannot follow (both sides of a pair on their cones'
/// boundaries, or a force at its apex): an iterate within polish reach
/// (kPolishReachAfterFailure) is then polished at once, once per attempt,
/// instead of after the attempt's patience has run out, without the polish's
/// damped-Newton fallback (a quick try: with it, such a polish took 2.4 ms on
/// a hands-and-feet row). When it certifies nothing, the attempt goes on from
/// the same iterate.
constexpr double kShortStep = 0.05;
constexpr int kShortSteps = 2;
/// An attempt whose primal residual stays above kBailResidual × tolerance and
/// shrank by less than kBailShrink over kBailWindow iterations (from iteration
/// kBailFirst) looks infeasible: phase 1 certifies that in a few iterations.
constexpr int kBailFirst = 6, kBailWindow = 5, kPrimalHistory = 8;
constexpr double kBailResidual = 1e3, kBailShrink = 0.7;

// --- the step ---
/// Mehrotra's centring σ = (1 − α_aff)^kCentringExponent.
constexpr double kCentringExponent = 3;
/// The first step of an attempt is taken affine (no corrector) from this α_aff.
constexpr double kAffineOnlyStep = 0.999;
/// A non-quadratic φ keeps σμ ≥ κ ||r_x||∞ (κ in scaled units, at most
/// kLagCentringMax): its stationarity lags, and complementarity racing ahead
/// pins pairs to the boundary with the multipliers still wrong.
constexpr double kLagCentring = 5e-5, kLagCentringMax = 0.5;
/// The plain centred step taken when the second-order term misleads: σ at least this.
constexpr double kFallbackCentring = 0.1;
/// The central path's neighbourhood: every pair's product ≥ β × the mean.
constexpr double kNeighbourhood = 1e-3;
/// Step cuts back into the neighbourhood: factor and how many, quadratic φ
/// (finer: a hand's cone near its apex otherwise cuts every step hard) and not.
constexpr double kCutQuadratic = 0.9, kCutNonQuadratic = 0.7;
constexpr int kCutsQuadratic = 20, kCutsNonQuadratic = 8;
/// A quadratic φ's gap may not grow along a step: halvings allowed.
constexpr int kGapHalvings = 8;
/// The non-quadratic line search on the merit: halvings and Armijo's slope.
constexpr int kLineSearchHalvings = 6;
constexpr double kArmijo = 0.01;

// --- starting points ---
/// How far inside its cone (or pyramid) a non-quadratic φ's cold start puts each force.
constexpr double kStartPush = 1e-2;
/// The smallest inequality slack of a non-quadratic cold start.
constexpr double kStartRowSlack = 1e-3;
/// A quadratic φ's cold start (centralStart): the weight of ½||G x − h||²
/// beside φ (small: the start is nearly φ's equality-constrained minimiser,
/// the term only fixes the forces φ leaves free), how far inside its cone
/// each force is then pushed (this share of the load, split between the
/// cones), and the central path's μ it starts on: with both, a force pushed
/// to its boundary starts with a multiplier of about φ's gradient (~1 in
/// scaled units). Measured on the reaching motion: 1e-3 … 1e-1 for the
/// weight and push change little; μ = 1e-4 or 1e-2 cost more iterations.
constexpr double kCentralStartWeight = 1e-2, kCentralStartPush = 1e-2, kCentralStartBarrier = 1e-3;
/// The central start is not used when its forces must be pushed by more than
/// this share of the load in all to enter their cones: on the near-boundary
/// battery such starts (shear at the friction limit) crawl to max_iterations
/// where CVXOPT's start converges.
constexpr double kCentralStartLargestPush = 0.2;
/// CVXOPT's start: s or z already inside when they leave their cones by at most this.
constexpr double kStartInsideSlack = 1e-8;
/// A warm start pushes each side of a pair inside by up to warm_margin, less
/// when its partner is large: the pushed pair's product stays within
/// warm_margin × kWarmPairProduct, so an inactive row's or an unloaded hand's
/// large multiplier does not start the solve far off the central path.
constexpr double kWarmPairProduct = 1e-2;

// --- the Newton system ---
/// Primal and dual regularisations (scaled units), tried in turn until the
/// system factors: the largest only rescues a system the end game has made
/// singular in rounding (a friction pyramid's many rows at the apex of an
/// unloaded force, next to flat internal forces), at a little step accuracy.
constexpr double kRegularizations[] = {1e-13, 1e-10, 1e-7};

// --- infeasibility ---
/// A certificate's margin must exceed this × the force scale (rounding only).
constexpr double kCertificateMargin = 1e-12;
/// Tilts of a boundary certificate towards pushing on the contacts, tried in turn.
constexpr double kCertificateTilts[] = {1e-8, 1e-6, 1e-4, 1e-2};

// --- the active-set polish ---
/// The largest KKT measure of a best iterate polished after a stall or a
/// failed factorisation (at a degenerate optimum, e.g. a friction pyramid's
/// unloaded force with all its facets active, or a foot whose vertex forces
/// all sit at the friction limit, the gap closes linearly while the active
/// constraints' z/s ratios grow past what the factorisation resolves).
constexpr double kPolishReachAfterFailure = 1e-4;
/// Unknowns of the dense polish system (3.3 MB); beyond it the polish is off.
constexpr int kMaxPolishSize = 640;
/// Relative margins at which both sides of a pair count as on their
/// boundaries: the first guesses, then the second.
constexpr double kBoundaryMargin = 1e-6, kBoundaryMarginWide = 1e-4;
/// A side this small (relative) vanishes outright.
constexpr double kVanishing = 1e-6;
/// Rounds of guesses (the polish's own constants: PolishSettings).
constexpr int kPolishRounds = 4;
/// Factorisations a polish may spend on a best iterate that is certifiable
/// already (a refinement: the answer is optimal either way; one cut short
/// keeps the certified iterate). On the reaching motion 254 of the 259
/// refinements that succeed (hands and feet) need at most 10, and one whose
/// guesses are all contradicted spends whatever it is allowed. 10 is the
/// fewest that keeps every problem of the random solver battery within 1e-8
/// (8 leaves one out); hands and feet: 4563 of 4580 rows within 1e-8
/// (4567 with 16).
constexpr int kRefiningFactorizations = 10;
/// Factorisations the first guesses get, where the iterate left a force's
/// side undecided, before the second guesses (kBoundaryMarginWide) have
/// their turn; the first get the rest of their rounds only when the second
/// end short of the goal too. Where the first guesses meet the goal they
/// do so within 1–6 factorisations (hands and feet), and where they do not,
/// the second succeed within 1–4 after the first had spent 7–15.
constexpr int kFirstGuessesFactorizations = 4;
/// polish_all's last resort guesses a force active within these of its apex
/// or surface, relative to the load, in turn: an iterate stopped at a looser
/// tolerance (a non-quadratic φ's) sits further from its active set.
constexpr double kPrimalPolishActive[] = {1e-6, 1e-4, 1e-3};
/// A polish round whose residual (scaled units) ends above this has not
/// converged: it is solved again by damped Newton steps, and if that fails
/// too, its worst constraint is given up for the next round.
constexpr double kPolishConverged = 1e-9;
/// polish_all's goal: KKT measures at which an answer is the optimum to
/// rounding (no further guesses are tried); a non-quadratic φ's measures
/// carry its own rounding (the margins' exponentials: 1e-11 … 1e-10 where
/// the polish has converged, which 1e-12 would send to the slow last resort).
constexpr double kPolishedMerit = 1e-12, kPolishedMeritNonQuadratic = 1e-10;
/// The duality gap is measured relative to |φ̃| and stationarity relative to
/// |∇φ̃|, but never to less than the smaller of φ = 1 (∇φ = 1) in original
/// units and this (scaled units, where the load's own objective — the
/// stiffest term's Hessian times F² — and gradient are 1): under a light load
/// an optimum is found to its load's accuracy, not to one newton's.
constexpr double kSmallestObjectiveScale = 1.0;

}  // namespace tuning
}  // namespace forcedist::plugins::interior_point
