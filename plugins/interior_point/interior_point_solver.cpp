// Primal-dual interior-point method for the assembled program (program.hpp):
//
//   minimize φ(x)  s.t.  A x = b (wrench + term equalities),
//                        G x + s = h, s ≥ 0 (linear inequalities),
//                        s_j = D_j f_j ∈ Q (one Lorentz cone per force),
//
// with D f = (μ fz, fx, fy). Nesterov–Todd scaling, Mehrotra predictor–
// corrector (CVXOPT's coneqp, with φ's Hessian at the iterate in place of P).
// Everything is solved in units where the load is 1 (x = F x̃) and the
// objective is O(1), so the tolerances are relative.
#include "forcedist/plugins/interior_point_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>

#include "block_kkt.hpp"
#include "dense_lu.hpp"
#include "forcedist/error.hpp"
#include "forcedist/kkt.hpp"
#include "second_order_cone.hpp"

namespace forcedist::plugins {
namespace {

struct Options {
  double tolerance = 1e-8;
  int max_iterations = 50;
  double time_budget_us = 0;  ///< 0: no budget
  bool warm_start = true;
  double warm_margin = 1e-4;  ///< how far inside the cones a warm start is pushed (scaled units)
  double certify_tolerance = 1e-7;  ///< a stalled best iterate at or below this is optimal
  double step_fraction = 0.99;   ///< of the step to the cone boundary
};

/// A linear inequality Σ coef x ≤ rhs in block-local positions.
struct InequalityRow {
  int block = 0;
  std::vector<int> positions;
  std::vector<double> coefficients;
};

/// The cone of one force that has one (ForceBlock::cone; a friction
/// pyramid's force has rows in lin_ instead).
struct ConeSlot {
  int force = 0;     ///< index into Program::forces()
  int offset = 0;    ///< index of fx in x
  int block = 0;
  int position = 0;  ///< index of fx inside the block
  double mu = 0;
};

/// Right-hand sides of the Newton system: r_x = ∇φ + Aᵀy + Gᵀz, r_y = A x − b,
/// r_lin / r_cone = G x + s − h, and the complementarity targets c (λ ∘ (W⁻¹ds + W dz) = −c).
struct Residuals {
  VectorXd x, y, lin, cone, c_lin, c_cone;
  void resize(int n, int m, int num_lin, int num_forces) {
    x = VectorXd::Zero(n);
    y = VectorXd::Zero(m);
    lin = c_lin = VectorXd::Zero(num_lin);
    cone = c_cone = VectorXd::Zero(3 * num_forces);
  }
};

/// A primal-dual point (x, y, s, z) or a step of one.
struct PrimalDual {
  VectorXd x, y, z_lin, s_lin, z_cone, s_cone;
  void resize(int n, int m, int num_lin, int num_forces) {
    x = VectorXd::Zero(n);
    y = VectorXd::Zero(m);
    z_lin = s_lin = VectorXd::Zero(num_lin);
    z_cone = s_cone = VectorXd::Zero(3 * num_forces);
  }
};

/// to = from with primal parts (x, s) times `primal` and dual parts (y, z) times `dual`.
void rescale(const PrimalDual& from, double primal, double dual, PrimalDual& to) {
  to.x = primal * from.x;
  to.s_lin = primal * from.s_lin;
  to.s_cone = primal * from.s_cone;
  to.y = dual * from.y;
  to.z_lin = dual * from.z_lin;
  to.z_cone = dual * from.z_cone;
}

/// g_l · v for row l of G, with v indexed globally (vars: the row's block's variables).
inline double rowTimes(const InequalityRow& row, const std::vector<int>& vars, const VectorXd& v) {
  double sum = 0;
  for (size_t k = 0; k < row.positions.size(); ++k) sum += row.coefficients[k] * v[vars[row.positions[k]]];
  return sum;
}

/// out += scale · g_lᵀ (row l of G scattered into the global vector out).
inline void addRowTimes(const InequalityRow& row, const std::vector<int>& vars, double scale, VectorXd& out) {
  for (size_t k = 0; k < row.positions.size(); ++k) out[vars[row.positions[k]]] += row.coefficients[k] * scale;
}

/// D f = (μ fz, fx, fy) and Dᵀ v = (v1, v2, μ v0).
inline Vector3d applyD(const soc::Vec3& f, double mu) { return Vector3d(mu * f.z(), f.x(), f.y()); }
inline Vector3d applyDt(const soc::Vec3& v, double mu) { return Vector3d(v[1], v[2], mu * v[0]); }

class InteriorPointSolver final : public Solver {
 public:
  explicit InteriorPointSolver(Options options) : o_(options) {}

  std::string whyNotApplicable(const Program& program) const override {
    return program.isConvex() && !program.hasContactExtras() ? std::string() : kNotConvex;
  }
  void setup(const Program& program) override;
  void resetWarmStart() override { has_previous_ = false; }
  void solve(const Program& program, Solution& solution) noexcept override;

 private:
  enum class Outcome {
    optimal, infeasible, stalled, max_iterations, out_of_time, numerical_error,
    looks_infeasible,  ///< the primal residual stopped shrinking: try phase 1 first
  };

  // --- one solve, in scaled units ---
  void setScaling(const Program& program);
  bool evaluate(const Program& program, bool with_hessian);
  void addTermHessian(int k, double w, std::vector<MatrixXd>& target) const;
  void computeResiduals();
  bool assembleAndFactor(bool identity_scaling);
  void newtonDirection(const Residuals& r, PrimalDual& d);
  void stationarityOf(const Residuals& r, const PrimalDual& d, VectorXd& out);
  double maxStep(const PrimalDual& d, double limit) const;
  bool isCentred(double alpha) const;
  void expandGapAlongDirection();
  /// The mean pair product after a step α along d_ (expandGapAlongDirection first).
  double complementarityAfter(double alpha) const;
  double largestPairAfter(double alpha) const;
  void coldStart(const Program& program, const VectorXd* forces = nullptr);
  void warmStart();
  void forcesFromSlacks();
  void pushInsidePyramids(const Program& program);
  /// How far inside its cone (or pyramid) a non-quadratic φ's cold start puts each force, scaled units.
  static constexpr double kStartPush = 1e-2;
  struct Measures {
    double primal = 0, dual = 0, gap = 0;
    /// The line search's merit: unnormalised (scaled units), so that a step
    /// into a steep region of φ cannot hide behind a larger gradient.
    double descent = 0;
    double objective_scale = 1;  ///< the gap's normalisation, scaled units
  };
  Measures measure() const;
  double dualScale() const;
  void takeStep(const PrimalDual& from, double alpha);
  void advanceQuadraticModel(double alpha);
  double lineSearch(const Program& program, double alpha, double descent);
  /// `patience`: iterations without a better iterate before the attempt stops.
  /// `polish_stalls`: a stall is polished from as far as a breakdown is
  /// (kPolishReachAfterFailure); off for a warm attempt, whose stall the cold
  /// attempt takes up (a polished warm stall would hand its poorly centred
  /// iterate to the next instance's warm start).
  Outcome iterate(const Program& program, int& iterations, std::chrono::steady_clock::time_point start,
                  int patience = 20, bool polish_stalls = true);
  bool certifiesInfeasibility(const Program& program, bool thorough);
  void writeSolution(Solution& solution, Outcome outcome, int iterations) const;
  void remember();
  bool runPhase1(const Program& program, int& iterations, std::chrono::steady_clock::time_point start);
  void storeBest(double merit, double primal);
  bool polishActiveSet(const Program& program, std::chrono::steady_clock::time_point start);
  bool classifyForPolish(double dual_scale, double flat);
  bool polishFrom(const Program& program, std::chrono::steady_clock::time_point start);
  bool solveActiveSet();
  bool flipContradictedGuesses();
  /// What the polish makes of a cone or a row (polish_kind_).
  enum PolishKind { kFree, kUnloaded, kOnBoundary, kFreeRow, kActiveRow };
  double coneViolation() const;
  void largestExcursion(const PrimalDual& p, double& s_out, double& z_out) const;
  void restoreBest();

  Options o_;
  int n_ = 0, m_ = 0, num_cones_ = 0, num_lin_ = 0, num_eq_ = 0;
  bool quadratic_ = true;
  bool phase1_ = false;  ///< solving the least-violation problem (certificate search)
  bool may_bail_ = true;  ///< an attempt may stop early for phase 1 (see iterate)
  double primal_history_[8] = {};
  double hessian_reference_ = 1.0;  ///< max |∂²φ/∂x_i²|, original units, sets the objective scale
  BlockKkt kkt_;
  std::vector<ConeSlot> cones_;
  std::vector<InequalityRow> lin_;
  std::vector<LinearRow> eq_;      ///< the terms' equality rows (global indices)
  std::vector<MatrixXd> hessian_;  ///< per block, original units, weighted
  std::vector<MatrixXd> hessian_fixed_;  ///< the quadratic terms' part of hessian_ (constant)
  /// One structural non-zero of a term's Hessian: where it goes in the blocks.
  struct HessianEntry {
    int block, row, col, local;  ///< local: index into the term's column-major local Hessian
  };
  std::vector<std::vector<HessianEntry>> term_hessian_;  ///< per term
  Program::Workspace workspace_;

  // Instance scaling: x = F x̃, φ̃ = c φ.
  double F_ = 1, c_ = 1;
  VectorXd b_, h_;

  // Iterate and its residuals (scaled units).
  PrimalDual it_;
  VectorXd gradient_, x_original_;
  VectorXd phase1_x_;  ///< phase 1's answer (scaled), for the restart after it
  double objective_ = 0;
  Residuals res_;
  double mu_ = 0;
  double largest_pair_ = 0;  ///< max over pairs of |sᵀz| (kkt.hpp's complementarity)
  // Scalings and directions.
  std::vector<soc::Scaling> scaling_;
  VectorXd lambda_lin_, ratio_lin_, inv_s_lin_, inv_z_lin_;  ///< per row: √(sz), z/s, 1/s, 1/z (assembleAndFactor)
  VectorXd jnorm2_s_, jnorm2_z_;  ///< sᵀJs, zᵀJz per cone at the iterate (step lengths)
  VectorXd q_lin_, rhs_x_, rhs_y_;
  VectorXd block_scratch_, block_hessian_scratch_;  ///< as long as the largest block
  VectorXd hessian_times_dx_;  ///< H̃ dx for the direction stationarityOf saw last (advanceQuadraticModel)
  PrimalDual d_;
  double gap_along_[3] = {};  ///< mean sᵀz along d_: coefficients of 1, α, α²
  PrimalDual base_;  ///< the iterate a line search steps from
  Vector6d certificate_ = Vector6d::Zero();

  // The best iterate of this attempt (by its largest KKT measure).
  double best_merit_ = 0, best_primal_ = 0;
  double b_norm_ = 1;  ///< Solution::wrench_residual's normalisation, max(1, ||w||∞), scaled units
  PrimalDual best_;
  // Active-set polish (polishActiveSet): a dense Newton system, sized at setup.
  MatrixXd polish_jacobian_;
  VectorXd polish_residual_, polish_unknowns_;
  std::vector<int> polish_pivots_, polish_kind_;  ///< polish_kind_: per cone, then per row
  VectorXd polish_gamma_;  ///< per cone on its boundary: z = γ J s
  bool polished_ = false;  ///< this solve's answer was polished; base_ holds the interior point
  bool polish_enabled_ = true;
  /// Primal and dual regularisations of the Newton system (scaled units),
  /// tried in turn until it factors: the largest only rescues a system the
  /// end game has made singular in rounding (a friction pyramid's many
  /// rows at the apex of an unloaded force, next to flat internal forces),
  /// where it costs a little step accuracy instead of the solve.
  static constexpr double kRegularizations[] = {1e-13, 1e-10, 1e-7};
  /// The largest KKT measure of a best iterate polished after a stall or a
  /// failed factorisation (at a degenerate optimum, e.g. a friction pyramid's
  /// unloaded force with all its facets active, or a foot whose vertex forces
  /// all sit at the friction limit, the gap closes linearly while the active
  /// constraints' z/s ratios grow past what the factorisation resolves).
  static constexpr double kPolishReachAfterFailure = 1e-4;
  static constexpr int kMaxPolishSize = 640;  ///< unknowns of the dense system (3.3 MB)
  /// Relative margins at which both sides of a pair count as on their boundaries:
  /// the first guesses, then the second (see polishActiveSet).
  static constexpr double kBoundaryMargin = 1e-6, kBoundaryMarginWide = 1e-4;
  std::vector<int> polish_flips_;  ///< per cone: how often a guess was flipped

  // Warm start: the previous answer in original units.
  bool has_previous_ = false;
  static constexpr const char* kNotConvex =
      "interior_point solves convex programs of polygon and point contacts; surface contacts (Foot CoPs) "
      "make the wrench balance bilinear: use ipopt";
  bool applicable_ = true;
  PrimalDual previous_;  ///< in original units
};

void InteriorPointSolver::setup(const Program& program) {
  applicable_ = whyNotApplicable(program).empty();
  if (!applicable_) return;  // solve() answers not_applicable
  n_ = program.numVariables();
  num_cones_ = static_cast<int>(std::count_if(program.forces().begin(), program.forces().end(),
                                               [](const ForceBlock& f) { return f.cone; }));
  eq_ = program.equalities();
  num_eq_ = static_cast<int>(eq_.size());
  m_ = 6 + num_eq_;
  num_lin_ = static_cast<int>(program.inequalities().size());
  quadratic_ = program.isQuadratic();
  workspace_ = program.makeWorkspace();

  // Blocks: each contact's forces, whatever an inequality row ties, and every
  // pair a term's Hessian couples (found at two random points: a structural
  // zero is zero at both, an entry that merely vanishes at one is not).
  VariablePartition partition(n_);
  for (size_t c = 0; c < program.contacts().size(); ++c) {
    const int begin = program.contactOffset(static_cast<int>(c));
    const int end = program.contactOffset(static_cast<int>(c) + 1);
    for (int i = begin + 1; i < end; ++i) partition.join(begin, i);
  }
  for (const LinearRow& row : program.inequalities())
    for (size_t k = 1; k < row.indices.size(); ++k) partition.join(row.indices[0], row.indices[k]);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.5, 1.5);
  const auto& terms = program.terms();
  std::vector<std::vector<bool>> pattern(terms.size());  // per term, L × L column-major: an entry seen non-zero
  for (size_t k = 0; k < terms.size(); ++k) {
    const std::vector<int>& indices = program.termIndices(static_cast<int>(k));
    const int L = static_cast<int>(indices.size());
    pattern[k].assign(static_cast<size_t>(L) * L, false);
    for (int trial = 0; trial < 2; ++trial) {
      VectorXd& xl = workspace_.local_x[k];
      for (int a = 0; a < L; ++a) xl[a] = u(rng);
      double value = 0;
      if (!terms[k].term->eval(xl, value, &workspace_.local_gradient[k], &workspace_.local_hessian[k]))
        throw std::runtime_error("objective term '" + terms[k].name + "' failed at a test point");
      const MatrixXd& H = workspace_.local_hessian[k];
      for (int a = 0; a < L; ++a)
        for (int b = 0; b < L; ++b)
          if (H(a, b) != 0.0 || H(b, a) != 0.0) {
            pattern[k][static_cast<size_t>(b) * L + a] = true;
            if (a != b) partition.join(indices[a], indices[b]);
          }
    }
  }
  kkt_.setup(partition.groups(), n_, m_);

  // Where each term's Hessian entries land in the blocks (its structural non-zeros only).
  term_hessian_.assign(terms.size(), {});
  for (size_t k = 0; k < terms.size(); ++k) {
    const std::vector<int>& indices = program.termIndices(static_cast<int>(k));
    const int L = static_cast<int>(indices.size());
    for (int b = 0; b < L; ++b)
      for (int a = 0; a < L; ++a)
        if (pattern[k][static_cast<size_t>(b) * L + a] && kkt_.blockOf(indices[a]) == kkt_.blockOf(indices[b]))
          term_hessian_[k].push_back({kkt_.blockOf(indices[a]), kkt_.positionOf(indices[a]),
                                      kkt_.positionOf(indices[b]), b * L + a});
  }

  cones_.clear();
  for (int j = 0; j < program.numForces(); ++j) {
    const ForceBlock& f = program.forces()[j];
    if (f.cone) cones_.push_back({j, f.offset, kkt_.blockOf(f.offset), kkt_.positionOf(f.offset), f.friction});
  }
  lin_.clear();
  for (const LinearRow& row : program.inequalities()) {
    InequalityRow r;
    r.block = kkt_.blockOf(row.indices.front());
    for (int i : row.indices) r.positions.push_back(kkt_.positionOf(i));
    r.coefficients = row.coefficients;
    lin_.push_back(std::move(r));
  }
  // The terms' equality rows are constant columns of A.
  for (int e = 0; e < num_eq_; ++e)
    for (size_t k = 0; k < eq_[e].indices.size(); ++k) {
      const int g = eq_[e].indices[k];
      kkt_.block(kkt_.blockOf(g)).At(kkt_.positionOf(g), 6 + e) += eq_[e].coefficients[k];
    }

  hessian_.clear();
  for (int b = 0; b < kkt_.numBlocks(); ++b) {
    const int nb = static_cast<int>(kkt_.block(b).vars.size());
    hessian_.push_back(MatrixXd::Zero(nb, nb));
  }
  hessian_fixed_ = hessian_;
  for (size_t k = 0; k < terms.size(); ++k) {
    if (!terms[k].term->isQuadratic()) continue;
    double value = 0;
    workspace_.local_x[k].setOnes();
    if (!terms[k].term->eval(workspace_.local_x[k], value, &workspace_.local_gradient[k], &workspace_.local_hessian[k]))
      throw std::runtime_error("objective term '" + terms[k].name + "' failed at a test point");
    addTermHessian(static_cast<int>(k), terms[k].weight, hessian_fixed_);
  }

  auto resize = [](VectorXd& v, int size) { v = VectorXd::Zero(size); };
  for (VectorXd* v : {&gradient_, &x_original_, &rhs_x_, &phase1_x_}) resize(*v, n_);
  for (VectorXd* v : {&b_, &rhs_y_}) resize(*v, m_);
  for (VectorXd* v : {&h_, &lambda_lin_, &ratio_lin_, &inv_s_lin_, &inv_z_lin_, &q_lin_}) resize(*v, num_lin_);
  res_.resize(n_, m_, num_lin_, num_cones_);
  int largest_block = 1;
  for (int bi = 0; bi < kkt_.numBlocks(); ++bi)
    largest_block = std::max(largest_block, static_cast<int>(kkt_.block(bi).vars.size()));
  block_scratch_ = VectorXd::Zero(largest_block);
  block_hessian_scratch_ = VectorXd::Zero(largest_block);
  hessian_times_dx_ = VectorXd::Zero(n_);
  for (PrimalDual* v : {&it_, &best_, &previous_, &d_, &base_}) v->resize(n_, m_, num_lin_, num_cones_);
  scaling_.resize(num_cones_);
  // (A dense system: beyond ~40 contacts it would cost megabytes, and the polish is skipped.)
  const int polish_size = n_ + m_ + num_lin_ + 3 * num_cones_;
  polish_enabled_ = polish_size <= kMaxPolishSize;
  const int storage = polish_enabled_ ? polish_size : 0;
  polish_jacobian_ = MatrixXd::Zero(storage, storage);
  polish_residual_ = VectorXd::Zero(storage);
  polish_unknowns_ = VectorXd::Zero(storage);
  polish_pivots_.assign(storage, 0);
  polish_kind_.assign(num_cones_ + num_lin_, 0);
  polish_gamma_ = VectorXd::Zero(num_cones_);
  polish_flips_.assign(num_cones_, 0);
  jnorm2_s_ = VectorXd::Ones(num_cones_);
  jnorm2_z_ = VectorXd::Ones(num_cones_);

  // The Hessian at a generic point: the cache for quadratic stacks, and the
  // reference that makes the scaled objective O(1).
  F_ = 1.0;
  c_ = 1.0;
  for (int i = 0; i < n_; ++i) it_.x[i] = 1.0;
  if (!evaluate(program, true)) throw std::runtime_error("the objective cannot be evaluated at a test point");
  hessian_reference_ = 1e-12;
  for (const MatrixXd& H : hessian_)
    if (H.size()) hessian_reference_ = std::max(hessian_reference_, H.diagonal().cwiseAbs().maxCoeff());
  has_previous_ = false;
}

void InteriorPointSolver::setScaling(const Program& program) {
  F_ = program.forceScale();
  c_ = 1.0 / (F_ * F_ * hessian_reference_);
  const Vector6d& w = program.wrenchTarget();

  const Matrix6Xd& A = program.wrenchMap();
  for (int bi = 0; bi < kkt_.numBlocks(); ++bi) {
    BlockKkt::Block& b = kkt_.block(bi);
    for (size_t k = 0; k < b.vars.size(); ++k) b.At.row(k).head<6>() = A.col(b.vars[k]).transpose();
  }
  b_.head<6>() = w / F_;
  for (int e = 0; e < num_eq_; ++e) b_[6 + e] = eq_[e].rhs / F_;
  for (int l = 0; l < num_lin_; ++l) h_[l] = program.inequalities()[static_cast<size_t>(l)].rhs / F_;
}

// φ̃ and ∇φ̃ at x̃ (and the Hessian blocks in original units when asked).
bool InteriorPointSolver::evaluate(const Program& program, bool with_hessian) {
  x_original_ = F_ * it_.x;
  gradient_.setZero();
  objective_ = 0;
  if (phase1_) return true;  // no objective: only the distance to the wrench
  // Quadratic terms' Hessians are constant: hessian_fixed_ holds their sum.
  if (with_hessian)
    for (size_t b = 0; b < hessian_.size(); ++b) hessian_[b] = hessian_fixed_[b];
  const auto& terms = program.terms();
  for (size_t k = 0; k < terms.size(); ++k) {
    const std::vector<int>& indices = program.termIndices(static_cast<int>(k));
    VectorXd& xl = workspace_.local_x[k];
    VectorXd& gl = workspace_.local_gradient[k];
    const bool term_hessian = with_hessian && !terms[k].term->isQuadratic();
    for (size_t a = 0; a < indices.size(); ++a) xl[a] = x_original_[indices[a]];
    double value = 0;
    if (!terms[k].term->eval(xl, value, &gl, term_hessian ? &workspace_.local_hessian[k] : nullptr)) return false;
    const double w = terms[k].weight;
    objective_ += w * value;
    for (size_t a = 0; a < indices.size(); ++a) gradient_[indices[a]] += w * gl[a];
    if (term_hessian) addTermHessian(static_cast<int>(k), w, hessian_);
  }
  gradient_ *= c_ * F_;
  return std::isfinite(objective_) && gradient_.allFinite();
}

// target_b += w × term k's local Hessian (in the workspace), over its structural non-zeros.
void InteriorPointSolver::addTermHessian(int k, double w, std::vector<MatrixXd>& target) const {
  const double* local = workspace_.local_hessian[k].data();
  for (const HessianEntry& e : term_hessian_[k]) target[e.block](e.row, e.col) += w * local[e.local];
}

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
  if (phase1_) res_.y.head<6>() -= it_.y.head<6>();  // A x − r = b with r = y at the optimum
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
    res_.x.segment<3>(c.offset) -= applyDt(z, c.mu);
    res_.cone.segment<3>(3 * j) = it_.s_cone.segment<3>(3 * j) - applyD(it_.x.segment<3>(c.offset), c.mu);
  }
  mu_ = gap / std::max(1, num_lin_ + num_cones_);
}

// K_b = scaled Hessian + Σ D_jᵀ W_j⁻² D_j + Σ g_l (z_l / s_l) g_lᵀ, factored.
bool InteriorPointSolver::assembleAndFactor(bool identity_scaling) {
  const double hessian_scale = phase1_ ? 0.0 : c_ * F_ * F_;
  for (int j = 0; j < num_cones_; ++j) {
    soc::Scaling& sc = scaling_[j];
    if (identity_scaling) {
      sc.W.setIdentity();
      sc.W_inv.setIdentity();
      sc.W_inv2.setIdentity();
      sc.lambda = Vector3d(1, 0, 0);
    } else {
      const auto s = it_.s_cone.segment<3>(3 * j), z = it_.z_cone.segment<3>(3 * j);
      const double ns = soc::lorentzNorm(s), nz = soc::lorentzNorm(z);
      jnorm2_s_[j] = ns * ns;
      jnorm2_z_[j] = nz * nz;
      if (!soc::computeScaling(s, z, ns, nz, sc)) return false;
    }
  }
  // Per row, once per iteration: z/s and the reciprocals that the two or
  // three Newton directions and step lengths of the iteration share.
  for (int l = 0; l < num_lin_; ++l) {
    const double s = identity_scaling ? 1.0 : it_.s_lin[l], z = identity_scaling ? 1.0 : it_.z_lin[l];
    lambda_lin_[l] = identity_scaling ? 1.0 : std::sqrt(s * z);
    inv_s_lin_[l] = 1.0 / s;
    inv_z_lin_[l] = 1.0 / z;
    ratio_lin_[l] = z * inv_s_lin_[l];
  }

  for (double reg : kRegularizations) {
    for (int bi = 0; bi < kkt_.numBlocks(); ++bi) {
      BlockKkt::Block& b = kkt_.block(bi);
      const int nb = static_cast<int>(b.vars.size());
      if (!(b.fixed_size && withFixedSize(nb, [&](auto n) {
            // (a fixed-size copy: the dynamic one costs more than the arithmetic)
            Eigen::Map<Eigen::Matrix<double, n, n>, 0, Eigen::OuterStride<n + 6>>(b.T.data()) =
                hessian_scale * Eigen::Map<const Eigen::Matrix<double, n, n>>(hessian_[bi].data());
          })))
        b.matrix() = hessian_scale * hessian_[bi];
    }
    for (int j = 0; j < num_cones_; ++j) {
      const ConeSlot& c = cones_[j];
      // (Dᵀ M D)_ab = σ_a σ_b M_π(a)π(b) with π = (1, 2, 0), σ = (1, 1, μ).
      const int pi[3] = {1, 2, 0};
      const double sigma[3] = {1.0, 1.0, c.mu};
      Eigen::Ref<MatrixXd> K = kkt_.block(c.block).matrix();
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
          K(c.position + a, c.position + b) += sigma[a] * sigma[b] * scaling_[j].W_inv2(pi[a], pi[b]);
    }
    for (int l = 0; l < num_lin_; ++l) {
      const InequalityRow& row = lin_[l];
      const double d = ratio_lin_[l];
      Eigen::Ref<MatrixXd> K = kkt_.block(row.block).matrix();
      for (size_t a = 0; a < row.positions.size(); ++a)
        for (size_t b = 0; b < row.positions.size(); ++b)
          K(row.positions[a], row.positions[b]) += d * row.coefficients[a] * row.coefficients[b];
    }
    if (kkt_.factor(reg, reg, phase1_ ? 1.0 : 0.0)) return true;
  }
  return false;
}

// Solves the linearised KKT conditions with complementarity right-hand sides
// −r (see Residuals): eliminate dz and ds per cone, then the block system.
// Uses the scalings of the last assembleAndFactor (identity at the cold start).
void InteriorPointSolver::newtonDirection(const Residuals& r, PrimalDual& d) {
  rhs_x_ = -r.x;
  rhs_y_ = -r.y;
  for (int j = 0; j < num_cones_; ++j) {
    const ConeSlot& c = cones_[j];
    const soc::Scaling& sc = scaling_[j];
    const Vector3d u = soc::divide(sc.lambda, r.c_cone.segment<3>(3 * j));
    const Vector3d q = sc.W_inv2 * (r.cone.segment<3>(3 * j) - sc.W * u);
    rhs_x_.segment<3>(c.offset) += applyDt(q, c.mu);  // −G_jᵀ q with G_j = −D_j
  }
  for (int l = 0; l < num_lin_; ++l) {
    const InequalityRow& row = lin_[l];
    q_lin_[l] = ratio_lin_[l] * (r.lin[l] - r.c_lin[l] * inv_z_lin_[l]);
    addRowTimes(row, kkt_.block(row.block).vars, -q_lin_[l], rhs_x_);
  }
  kkt_.solve(rhs_x_, rhs_y_, d.x, d.y);
  for (int l = 0; l < num_lin_; ++l) {
    const InequalityRow& row = lin_[l];
    const double gdx = rowTimes(row, kkt_.block(row.block).vars, d.x);
    d.z_lin[l] = ratio_lin_[l] * gdx + q_lin_[l];
    d.s_lin[l] = -r.lin[l] - gdx;
  }
  // ds and dz come from the two linear equations, not from the eliminated
  // complementarity: ds = D dx − r_cone, and dz from stationarity (D is
  // invertible, one cone per force). q − W⁻² D dx would multiply the rounding
  // of dx by W⁻² (~1/μ on active cones) and spoil the dual residual at the
  // end; this way both residuals stay exact and complementarity, which the
  // next iteration re-centres anyway, takes the rounding.
  stationarityOf(r, d, rhs_x_);
  for (int j = 0; j < num_cones_; ++j) {
    const ConeSlot& c = cones_[j];
    const Vector3d t = rhs_x_.segment<3>(c.offset);
    d.z_cone.segment<3>(3 * j) = Vector3d(t.z() / c.mu, t.x(), t.y());  // D⁻ᵀ t
    d.s_cone.segment<3>(3 * j) = applyD(d.x.segment<3>(c.offset), c.mu) - r.cone.segment<3>(3 * j);
  }
}

// out = r_x + H̃ dx + Aᵀ dy + G_linᵀ dz_lin: the stationarity row of the
// Newton system without the cones' −Dᵀ dz.
void InteriorPointSolver::stationarityOf(const Residuals& r, const PrimalDual& d, VectorXd& out) {
  out = r.x;
  const double hessian_scale = phase1_ ? 0.0 : c_ * F_ * F_;
  for (int bi = 0; bi < kkt_.numBlocks(); ++bi) {
    BlockKkt::Block& b = kkt_.block(bi);
    const int nb = static_cast<int>(b.vars.size());
    for (int k = 0; k < nb; ++k) b.v[k] = d.x[b.vars[k]];
    auto t = block_scratch_.head(nb);  // H̃_b dx_b + A_bᵀ dy
    auto h = block_hessian_scratch_.head(nb);  // H̃_b dx_b
    if (!(m_ == 6 && withFixedSize(nb, [&](auto n) {
          Eigen::Map<Eigen::Matrix<double, n, 1>> tn(t.data());
          Eigen::Map<Eigen::Matrix<double, n, 1>> hn(h.data());
          tn.noalias() = Eigen::Map<const Eigen::Matrix<double, n, 6>>(b.At.data()) * d.y.head<6>();
          if (hessian_scale != 0.0) {
            hn.noalias() = hessian_scale * (Eigen::Map<const Eigen::Matrix<double, n, n>>(hessian_[bi].data()) *
                                            Eigen::Map<const Eigen::Matrix<double, n, 1>>(b.v.data()));
            tn += hn;
          }
        }))) {
      t.noalias() = b.At * d.y;
      if (hessian_scale != 0.0) {
        h.noalias() = hessian_scale * (hessian_[bi] * b.v);
        t += h;
      }
    }
    for (int k = 0; k < nb; ++k) out[b.vars[k]] += t[k];
    if (hessian_scale != 0.0)
      for (int k = 0; k < nb; ++k) hessian_times_dx_[b.vars[k]] = h[k];
  }
  for (int l = 0; l < num_lin_; ++l) addRowTimes(lin_[l], kkt_.block(lin_[l].block).vars, d.z_lin[l], out);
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

bool InteriorPointSolver::isCentred(double alpha) const {
  const double beta = 1e-3;  // (1e-4 saved 3 % more iterations and cost endgame accuracy)
  const double floor = beta * complementarityAfter(alpha);
  for (int l = 0; l < num_lin_; ++l)
    if ((it_.s_lin[l] + alpha * d_.s_lin[l]) * (it_.z_lin[l] + alpha * d_.z_lin[l]) < floor) return false;
  for (int j = 0; j < num_cones_; ++j) {
    const Vector3d s = it_.s_cone.segment<3>(3 * j) + alpha * d_.s_cone.segment<3>(3 * j);
    const Vector3d z = it_.z_cone.segment<3>(3 * j) + alpha * d_.z_cone.segment<3>(3 * j);
    if (soc::scaledMinEigenvalueSquared(s, z) < floor) return false;
  }
  return true;
}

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

// CVXOPT's start: with W = I, x minimises φ's model plus ½||G x − h||² on A x = b;
// s and z are then shifted into the cones by a common multiple of e. A
// non-quadratic φ starts from `forces` instead when given (scaled units).
void InteriorPointSolver::coldStart(const Program& program, const VectorXd* forces) {
  it_.x.setZero();
  it_.y.setZero();
  it_.s_lin.setZero();
  it_.z_lin.setZero();
  it_.s_cone.setZero();
  it_.z_cone.setZero();
  evaluate(program, !quadratic_);
  computeResiduals();  // r_lin = −h, r_cone = 0, r_y = −b
  // A non-quadratic φ's gradient at 0 says little about φ near the answer
  // (cop_margin's is all penalty): start from its curvature alone.
  if (!quadratic_ && !phase1_) res_.x.setZero();
  res_.c_lin.setZero();
  res_.c_cone.setZero();
  if (!assembleAndFactor(true)) return;
  newtonDirection(res_, d_);
  it_.x = d_.x;
  it_.y = d_.y;
  double ts = 0, tz = 0;
  largestExcursion(d_, ts, tz);
  const double shift_s = ts >= -1e-8 ? 1.0 + ts : 0.0;
  const double shift_z = tz >= -1e-8 ? 1.0 + tz : 0.0;
  it_.s_lin = d_.s_lin.array() + shift_s;
  it_.z_lin = d_.z_lin.array() + shift_z;
  it_.s_cone = d_.s_cone;
  it_.z_cone = d_.z_cone;
  for (int j = 0; j < num_cones_; ++j) {
    it_.s_cone[3 * j] += shift_s;
    it_.z_cone[3 * j] += shift_z;
  }
  if (!quadratic_ && !phase1_) {
    // Start a non-quadratic φ where it is well behaved: forces inside their
    // cones, the terms' auxiliaries set from them (cop_margin's f_min, F_max
    // otherwise start deep in an exponential, where Newton crawls at 1/r per
    // iteration), and the inequality slacks that these leave.
    // (The forces of the start are kept, just pushed inside: slacks shifted by
    // CVXOPT's common multiple of e would carry ~F/μ of extra load each.)
    if (forces) it_.x = *forces;
    for (int j = 0; j < num_cones_; ++j) {
      Vector3d s = applyD(it_.x.segment<3>(cones_[j].offset), cones_[j].mu);
      soc::pushInside(s, kStartPush);
      it_.s_cone.segment<3>(3 * j) = s;
    }
    forcesFromSlacks();
    pushInsidePyramids(program);
    x_original_ = F_ * it_.x;
    program.startAuxiliaries(x_original_, workspace_);
    it_.x = x_original_ / F_;
    for (int l = 0; l < num_lin_; ++l)
      it_.s_lin[l] = std::max(h_[l] - rowTimes(lin_[l], kkt_.block(lin_[l].block).vars, it_.x), 1e-3);
  }
}

// x_j = D⁻¹ s_j: every force strictly inside its cone, so r_cone = 0 and stays
// 0 along Newton steps. A non-quadratic term may then rely on positive
// normal forces (cop_margin's perspective needs a positive load).
void InteriorPointSolver::forcesFromSlacks() {
  for (int j = 0; j < num_cones_; ++j) {
    const Vector3d s = it_.s_cone.segment<3>(3 * j);
    it_.x.segment<3>(cones_[j].offset) = Vector3d(s[1], s[2], s[0] / cones_[j].mu);
  }
}

// The same for forces in friction pyramids (their facets are rows of lin_):
// each strictly inside, with a normal force of at least the cones' push.
void InteriorPointSolver::pushInsidePyramids(const Program& program) {
  for (const ForceBlock& force : program.forces()) {
    if (force.cone) continue;
    const FrictionModel& model = program.contacts()[force.contact].frictionModel();
    auto f = it_.x.segment<3>(force.offset);
    f.z() = std::max(f.z(), kStartPush);
    // Shear at most half of what the facets allow.
    const double allowed = 0.5 * model.facetReach() * force.friction * f.z();
    double reach = 0;
    for (int i = 0; i < model.facets; ++i) reach = std::max(reach, model.facetNormal(i).dot(f.head<2>()));
    if (reach > allowed) f.head<2>() *= allowed / reach;
  }
}

void InteriorPointSolver::warmStart() {
  // The previous answer, rescaled to this instance and pushed inside the cones.
  rescale(previous_, 1.0 / F_, c_ * F_, it_);
  // Each side of a pair is pushed inside by up to `margin`, less when its
  // partner is large: the pushed pair's product stays within margin × 1e-2, so an
  // inactive row's or an unloaded hand's large multiplier does not start the
  // solve far off the central path. (Measured, warm on the reaching motion:
  // hands and feet 4.92 → 3.52 iterations, max 72 → 34; double support
  // 2.49 → 2.23; cop_margin 6.50 → 6.24, max 22 → 11. 1e-3 gave hands 3.12
  // but double support 2.64 and longer tails; 1e-1 and a flat margin, worse.)
  const double margin = o_.warm_margin;
  auto pushFor = [margin](double partner) { return margin * std::min(1.0, 1e-2 / std::max(partner, 1e-300)); };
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
  if (!quadratic_) forcesFromSlacks();
}

bool InteriorPointSolver::certifiesInfeasibility(const Program& program, bool thorough) {
  const double norm = it_.y.head<6>().norm();
  if (!(norm > 0)) return false;
  certificate_ = it_.y.head<6>() / norm;
  // Positive margin is a proof; the threshold only absorbs rounding.
  if (infeasibilityMargin(program, certificate_) > 1e-12 * F_) return true;
  if (!thorough) return false;
  // y often converges to the boundary of the set of certificates (a shear
  // exactly at μ fz): tilt it slightly towards pushing on the contacts.
  for (double t : {1e-8, 1e-6, 1e-4, 1e-2}) {
    for (int c = -1; c < static_cast<int>(program.contacts().size()); ++c) {
      Vector6d push = Vector6d::Zero();
      for (int i = 0; i < static_cast<int>(program.contacts().size()); ++i)
        if (c < 0 || c == i) push.head<3>() += program.pose(i).rotation.col(2);
      if (!(push.norm() > 0)) continue;
      certificate_ = (it_.y.head<6>() / norm + t * push.normalized()).normalized();
      if (infeasibilityMargin(program, certificate_) > 1e-12 * F_) return true;
    }
  }
  return false;
}

InteriorPointSolver::Outcome InteriorPointSolver::iterate(const Program& program, int& iterations,
                                                           std::chrono::steady_clock::time_point start,
                                                           int patience, bool polish_stalls) {
  const double tol = o_.tolerance;
  polished_ = false;  // set by this attempt's polish only: an earlier attempt's is not the answer's
  // Solution::wrench_residual's normalisation, max(1, ||w||∞), in scaled units.
  b_norm_ = std::max(1.0 / F_, b_.cwiseAbs().maxCoeff());
  best_merit_ = std::numeric_limits<double>::infinity();
  int best_k = 0;
  // Leaves the best iterate seen in place, with its residuals.
  auto finish = [&](Outcome outcome) {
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
    const bool failed = outcome == Outcome::numerical_error || (polish_stalls && outcome == Outcome::stalled);
    if (best_merit_ > tol && best_merit_ <= (failed ? kPolishReachAfterFailure : o_.certify_tolerance) &&
        (failed || best_primal_ <= 0.1 * tol))
      polishActiveSet(program, start);
    // The wrench residual is held to the tight tolerance even then: users read it.
    if (best_merit_ <= o_.certify_tolerance && best_primal_ <= 0.1 * tol) return Outcome::optimal;
    // Out of iterations, or a factorisation broken down, with a feasible best
    // iterate: an answer, just not a certified one.
    if ((outcome == Outcome::max_iterations || outcome == Outcome::numerical_error) && best_primal_ <= 0.1 * tol)
      return Outcome::stalled;
    return outcome;
  };
  bool evaluated = false;  // the step has left the iterate evaluated (line search, quadratic model)
  for (int k = 0;; ++k) {
    if (!evaluated) {
      if (!evaluate(program, !quadratic_)) return finish(Outcome::numerical_error);
      computeResiduals();
    }
    evaluated = false;
    const Measures measures = measure();
    const double primal = measures.primal, dual = measures.dual, gap = measures.gap;
    const double merit = std::max({primal, dual, gap});
    // The wrench residual gets a tenth of the tolerance: it is cheap and users read it.
    if (primal <= 0.1 * tol && dual <= tol && gap <= tol) return Outcome::optimal;
    // A non-quadratic φ moves its Hessian under every step, and the last
    // factor 5 down to the tolerance cost 0.85 iterations on the reaching
    // motion (p99 18 → 14): there, 5 × tolerance is enough. (certify_tolerance,
    // 10 ×, saved 1.2 but let a battery objective drift 1.1e-6 from Ipopt's.)
    if (!quadratic_ && !phase1_ && primal <= 0.1 * tol && merit <= 5 * tol) return Outcome::optimal;
    if ((phase1_ || primal > tol) && k > 0 && certifiesInfeasibility(program, phase1_)) return Outcome::infeasible;
    // Once the best iterate is certifiable, only a 10 % gain counts as
    // progress: a crawl there (measured: 35 iterations at −0.4 % each) ends as
    // optimal anyway, just later.
    const bool certifiable = best_merit_ <= o_.certify_tolerance && best_primal_ <= 0.1 * tol;
    const bool progress = merit < (certifiable ? 0.9 : 1.0) * best_merit_;
    if (merit < best_merit_) storeBest(merit, primal);
    if (progress) {
      best_k = k;
    } else if (k - best_k >= (certifiable ? 2 : patience)) {
      // Rounding has taken over: near the end, the distance of an active
      // cone's slack to the boundary (~μ) is below the digits of its entries.
      const Outcome stalled = finish(Outcome::stalled);
      return stalled == Outcome::stalled && best_primal_ > 0.1 * tol ? Outcome::max_iterations : stalled;
    }
    // On an infeasible wrench the primal residual stalls while y grows; phase 1
    // certifies that in a few iterations, where this attempt would run to the end.
    if (may_bail_ && !phase1_ && k >= 6 && primal > 1e3 * tol && primal > 0.7 * primal_history_[(k - 5) % 8])
      return finish(Outcome::looks_infeasible);
    primal_history_[k % 8] = primal;
    if (k >= o_.max_iterations) return finish(Outcome::max_iterations);
    if (o_.time_budget_us > 0 &&
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count() >
            o_.time_budget_us)
      return finish(Outcome::out_of_time);
    ++iterations;

    if (!assembleAndFactor(false)) return finish(Outcome::numerical_error);
    // Predictor: the affine-scaling direction (rc = λ ∘ λ).
    for (int l = 0; l < num_lin_; ++l) res_.c_lin[l] = lambda_lin_[l] * lambda_lin_[l];
    for (int j = 0; j < num_cones_; ++j)
      res_.c_cone.segment<3>(3 * j) = soc::product(scaling_[j].lambda, scaling_[j].lambda);
    newtonDirection(res_, d_);
    const double step_affine = maxStep(d_, 1e300);  // to the boundary
    const double alpha_affine = std::min(1.0, step_affine);
    // Close to the end (μ small) a quadratic stack's iterate may go nearer the
    // boundary: 1 − √μ instead of 0.99 saves about one iteration in four
    // (measured: 3.65 → 2.59 warm on the reaching motion). With a
    // non-quadratic φ it costs iterations instead (its Hessian moves), so 0.99 stays.
    const double fraction = quadratic_ ? std::max(o_.step_fraction, 1.0 - std::sqrt(mu_)) : o_.step_fraction;
    // The last step of a quadratic stack: when the affine step alone lands
    // within the tolerance (its residuals shrink by 1 − α exactly), take it
    // and skip the corrector's solve; the next check confirms it.
    if (quadratic_ && !phase1_) {
      const double alpha = std::min(1.0, fraction * step_affine);
      if ((1.0 - alpha) * primal <= 0.1 * tol && (1.0 - alpha) * dual <= tol &&
          largestPairAfter(alpha) <= tol * measures.objective_scale) {
        advanceQuadraticModel(alpha);
        takeStep(it_, alpha);
        computeResiduals();
        evaluated = true;
        continue;
      }
    }
    // The first step of an attempt (from a warm start, in practice): when the
    // affine step is all but full, it is taken as it is, without the
    // corrector's solve. (Measured, warm: sweep/8 19.9 → 17.6 µs at 2.00
    // iterations; the reaching rows' iterations unchanged. Skipping at every
    // step, or from α_aff ≥ 0.99, cost the reaching motion 0.04–0.3
    // iterations per row, and hands and feet 0.3.)
    const bool affine_only = quadratic_ && !phase1_ && k == 0 && alpha_affine >= 0.999;
    double sigma = std::pow(1.0 - alpha_affine, 3);
    // A non-quadratic φ's stationarity lags (its Hessian moves under the
    // step): complementarity racing ahead pins pairs to the boundary with the
    // multipliers still wrong, and the steps then crawl. Keep the centring
    // target σμ at least κ ||r_x||∞ (κ = 5e-5, scaled units; measured on the
    // figure-9 stacks: 2e-5 … 1e-4 all ended every reaching row optimal, 0 gave
    // 20–204 stalls per 4580 rows, 1e-3 doubles the iterations).
    if (!quadratic_ && !phase1_ && mu_ > 0)
      sigma = std::max(sigma, std::min(0.5, 5e-5 * res_.x.cwiseAbs().maxCoeff() / mu_));
    double alpha = std::min(1.0, fraction * step_affine);
    if (!affine_only) {
      // Corrector: centring σμ and Mehrotra's second-order term (W⁻¹Δs_a) ∘ (W Δz_a).
      for (int l = 0; l < num_lin_; ++l) res_.c_lin[l] += d_.s_lin[l] * d_.z_lin[l] - sigma * mu_;
      for (int j = 0; j < num_cones_; ++j) {
        const soc::Scaling& sc = scaling_[j];
        Vector3d rc = soc::product(sc.W_inv * d_.s_cone.segment<3>(3 * j), sc.W * d_.z_cone.segment<3>(3 * j));
        rc[0] -= sigma * mu_;
        res_.c_cone.segment<3>(3 * j) += rc;
      }
      newtonDirection(res_, d_);
      alpha = std::min(1.0, fraction * maxStep(d_, 1e300));
    }
    expandGapAlongDirection();
    if (!affine_only && complementarityAfter(alpha) > mu_) {
      // The second-order term misled (far from the path it can): a plain centred step.
      for (int l = 0; l < num_lin_; ++l) res_.c_lin[l] = lambda_lin_[l] * lambda_lin_[l] - std::max(sigma, 0.1) * mu_;
      for (int j = 0; j < num_cones_; ++j) {
        res_.c_cone.segment<3>(3 * j) = soc::product(scaling_[j].lambda, scaling_[j].lambda);
        res_.c_cone[3 * j] -= std::max(sigma, 0.1) * mu_;
      }
      newtonDirection(res_, d_);
      expandGapAlongDirection();
      alpha = std::min(1.0, fraction * maxStep(d_, 1e300));
    }
    // Stay in a neighbourhood of the central path: a pair far more complementary
    // than the average makes the next affine step collapse (α_aff → 0). On
    // quadratic stacks in finer cuts (× 0.9: hands and feet 5.80 → 4.99 warm
    // iterations, where a hand's cone near its apex cut every step to 0.69
    // and convergence to 0.3 per iteration); a non-quadratic φ measured
    // better with × 0.7.
    const double cut = quadratic_ ? 0.9 : 0.7;
    for (int backtrack = 0; backtrack < (quadratic_ ? 20 : 8) && !isCentred(alpha); ++backtrack) alpha *= cut;
    // Nor, on a quadratic stack, let the gap grow: the second-order term
    // α² Δsᵀ Δz can outweigh the centred decrease, and such steps can
    // alternate with shrinking ones forever. (A non-quadratic φ needs the
    // freedom: its Hessian moves, and the guard there stalls rows.)
    if (quadratic_)
      for (int backtrack = 0; backtrack < 8 && complementarityAfter(alpha) > mu_; ++backtrack) alpha *= 0.5;
    if (!(alpha > 0)) return finish(Outcome::numerical_error);
    if (phase1_) {
      takeStep(it_, alpha);
    } else if (quadratic_) {
      advanceQuadraticModel(alpha);
      takeStep(it_, alpha);
      computeResiduals();
      evaluated = true;
    } else {
      // φ is not its quadratic model: backtrack until the KKT residual drops.
      if (!(lineSearch(program, alpha, measures.descent) > 0)) return finish(Outcome::numerical_error);
      evaluated = true;
    }
  }
}

void InteriorPointSolver::takeStep(const PrimalDual& from, double alpha) {
  it_.x = from.x + alpha * d_.x;
  it_.y = from.y + alpha * d_.y;
  it_.s_lin = from.s_lin + alpha * d_.s_lin;
  it_.z_lin = from.z_lin + alpha * d_.z_lin;
  it_.s_cone = from.s_cone + alpha * d_.s_cone;
  it_.z_cone = from.z_cone + alpha * d_.z_cone;
}

// A quadratic φ along a step α d_ (call before takeStep): its gradient and
// value follow from H̃ dx, which stationarityOf computed with the direction,
// so the terms are not evaluated again (8 % of a solve on the sweep).
void InteriorPointSolver::advanceQuadraticModel(double alpha) {
  const double along = gradient_.dot(d_.x), curvature = d_.x.dot(hessian_times_dx_);
  objective_ += (alpha * along + 0.5 * alpha * alpha * curvature) / c_;
  gradient_ += alpha * hessian_times_dx_;
}

// The stationarity residual's normalisation (scaled units): the gradient, at least
// the objective's unit (phase 1 minimises ½||A x − b||², whose scale is 1).
double InteriorPointSolver::dualScale() const {
  return std::max(phase1_ ? 1.0 : c_ * F_, gradient_.cwiseAbs().maxCoeff());
}

// The framework's KKT measures (kkt.hpp) in scaled units: relative to the
// wrench, to the gradient, and to max(1, |φ|) in original units.
InteriorPointSolver::Measures InteriorPointSolver::measure() const {
  Measures m;
  m.primal = std::max({res_.y.cwiseAbs().maxCoeff(), num_lin_ ? res_.lin.cwiseAbs().maxCoeff() : 0.0,
                       num_cones_ ? res_.cone.cwiseAbs().maxCoeff() : 0.0}) / b_norm_;
  // (Phase 1 minimises ½||A x − b||², whose scale is 1.)
  m.dual = res_.x.cwiseAbs().maxCoeff() / dualScale();
  const double objective_scale = std::max(phase1_ ? 1.0 : c_, std::abs(c_ * objective_));
  m.gap = largest_pair_ / objective_scale;
  m.objective_scale = objective_scale;
  m.descent = m.primal + res_.x.cwiseAbs().maxCoeff() + mu_;
  return m;
}

// Backtracking from α on ψ = Measures::descent (primal residual + ||r_x||∞ + μ):
// accepts the first α with ψ(α) ≤ (1 − α/100) ψ(0), or one already at the
// tolerance; after 6 halvings it takes the shortest step anyway (the stall
// logic takes over from there). Leaves the accepted point evaluated.
double InteriorPointSolver::lineSearch(const Program& program, double alpha, double descent) {
  base_ = it_;
  for (int halving = 0; halving <= 6; ++halving, alpha *= 0.5) {
    takeStep(base_, alpha);
    if (!evaluate(program, true)) continue;  // outside a term's domain
    computeResiduals();
    const double trial = measure().descent;
    if (trial <= (1.0 - 0.01 * alpha) * descent || trial <= 0.1 * o_.tolerance || halving == 6) return alpha;
  }
  it_ = base_;
  evaluate(program, true);
  computeResiduals();
  return 0;
}

void InteriorPointSolver::storeBest(double merit, double primal) {
  best_merit_ = merit;
  best_primal_ = primal;
  best_ = it_;  // same sizes: a copy, no allocation
}

void InteriorPointSolver::restoreBest() { it_ = best_; }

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

// The endgame's stall (complementarity 1e-8 … 1e-7 left in an active cone
// whose slack sits a rounding away from its boundary, where the NT-scaled
// system is too ill-conditioned to reduce it) ends with a Newton solve of the
// KKT conditions on the active set the interior point has found: an inactive
// cone's z = 0, an unloaded force's f = 0, a force on its cone's boundary
// (μ f_z = ||f_xy||) with z = γ J D f, active rows as equalities. A guess that
// the solve contradicts (a free force leaving its cone, γ < 0, a free row
// violated, an active row's z < 0, an unloaded force's z outside its cone) is
// flipped and the solve repeated: at most four rounds, none started past
// time_budget_us. Where the iterate leaves a force's side undecided (see
// classifyForPolish) and the first guesses end short of the tolerance, a
// second set of guesses is tried from the same iterate. Quadratic stacks only
// (φ's Hessian is constant); a dense system sized at setup; a result is kept
// only if its KKT measures (cone violations counted) beat the best so far.
// Returns whether one was kept.
bool InteriorPointSolver::polishActiveSet(const Program& program, std::chrono::steady_clock::time_point start) {
  if (!quadratic_ || phase1_ || !polish_enabled_) return false;
  base_ = it_;  // the best iterate, where gradient_ was evaluated
  const double dual_scale = dualScale();
  // Both sides of a pair on their boundaries: relative margins ≤ 1e-6 first
  // (measured on hands and feet: 4560 rows of 4580 within 1e-8, 4503 with
  // 1e-4), then ≤ 1e-4 (a loaded force near its cone's apex has margins on
  // both sides of 1e-6).
  const bool ambiguous = classifyForPolish(dual_scale, kBoundaryMargin);
  bool kept = polishFrom(program, start);
  if (ambiguous && best_merit_ > o_.tolerance) {
    it_ = base_;
    evaluate(program, false);  // gradient_ at base_ again
    classifyForPolish(dual_scale, kBoundaryMarginWide);
    kept = polishFrom(program, start) || kept;
  }
  it_ = kept ? best_ : base_;
  polished_ = kept;
  evaluate(program, false);
  computeResiduals();
  return kept;
}

// The rounds of polishActiveSet from base_ and the guesses in polish_kind_;
// an improvement becomes best_ (base_ keeps the interior point).
bool InteriorPointSolver::polishFrom(const Program& program, std::chrono::steady_clock::time_point start) {
  for (int round = 0; round < 4; ++round) {
    if (o_.time_budget_us > 0 &&
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count() > o_.time_budget_us)
      return false;  // time_budget_us: the certified best iterate stands
    if (!solveActiveSet()) return false;
    if (flipContradictedGuesses()) continue;
    if (!evaluate(program, false)) return false;
    computeResiduals();
    const Measures m = measure();
    const double merit = std::max({m.primal, m.dual, m.gap, coneViolation()});
    if (merit >= best_merit_ || m.primal > 0.1 * o_.tolerance) return false;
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
  const double small = 1e-6;
  bool ambiguous = false;
  for (int j = 0; j < num_cones_; ++j) {
    const auto s = it_.s_cone.segment<3>(3 * j), z = it_.z_cone.segment<3>(3 * j);
    const double ns = s.norm(), nz = z.norm();
    const double margin = std::max((s[0] - s.tail<2>().norm()) / std::max(ns, 1e-300),
                                   (z[0] - z.tail<2>().norm()) / std::max(nz, 1e-300));
    if (ns <= small * b_norm_) {
      polish_kind_[j] = kUnloaded;
    } else if (nz <= small * dual_scale) {
      polish_kind_[j] = kFree;
    } else if (margin <= flat) {
      polish_kind_[j] = kOnBoundary;
    } else {
      ambiguous = ambiguous || margin <= kBoundaryMarginWide;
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
// boundary γ_j.
bool InteriorPointSolver::solveActiveSet() {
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
  const VectorXd& x0 = base_.x;  // where gradient_ was evaluated
  const double hessian_scale = c_ * F_ * F_;
  MatrixXd& J = polish_jacobian_;
  VectorXd& F = polish_residual_;
  // Newton's chord variant: the Jacobian of the start, factored once (the
  // start is within 1e-7 of the answer, so each step still gains orders),
  // and again where a step gained less than a factor 2 (a guess flipped from
  // the start's, the force then far from where J was taken: battery trial
  // 1081; from a factor 10 the same answers with 9 % more factorisations).
  double previous = std::numeric_limits<double>::infinity();
  bool factor = true;
  for (int newton = 0; newton < 6; ++newton) {
    auto setJ = [&](int i, int j, double v) {
      if (factor) J(i, j) = v;
    };
    auto addJ = [&](int i, int j, double v) {
      if (factor) J(i, j) += v;
    };
    if (factor) J.topLeftCorner(N, N).setZero();
    F.head(N).setZero();
    const auto x = u.head(n_);
    const auto y = u.segment(n_, m_);
    // Stationarity ∇φ̃(x) + Aᵀy + Σ g_l z_l − Σ Dᵀ z_j, and A x − b.
    F.head(n_) = gradient_;
    for (int bi = 0; bi < kkt_.numBlocks(); ++bi) {
      const BlockKkt::Block& b = kkt_.block(bi);
      const int nb = static_cast<int>(b.vars.size());
      for (int r = 0; r < nb; ++r) {
        const int gr = b.vars[r];
        for (int c = 0; c < nb; ++c) {
          const double h = hessian_scale * hessian_[bi](r, c);
          setJ(gr, b.vars[c], h);
          F[gr] += h * (x[b.vars[c]] - x0[b.vars[c]]);
        }
        for (int e = 0; e < m_; ++e) {
          setJ(gr, n_ + e, b.At(r, e));
          setJ(n_ + e, gr, b.At(r, e));
          F[gr] += b.At(r, e) * y[e];
          F[n_ + e] += b.At(r, e) * x[gr];
        }
      }
    }
    F.segment(n_, m_) -= b_;
    k = n_ + m_;
    for (int l = 0; l < num_lin_; ++l) {
      if (polish_kind_[num_cones_ + l] != kActiveRow) continue;
      const InequalityRow& row = lin_[l];
      const std::vector<int>& vars = kkt_.block(row.block).vars;
      double gx = 0;
      for (size_t a = 0; a < row.positions.size(); ++a) {
        const int g = vars[row.positions[a]];
        addJ(g, k, row.coefficients[a]);
        addJ(k, g, row.coefficients[a]);
        F[g] += row.coefficients[a] * u[k];
        gx += row.coefficients[a] * x[g];
      }
      F[k++] = gx - h_[l];
    }
    for (int j = 0; j < num_cones_; ++j) {
      const int o = cones_[j].offset;
      const double mu = cones_[j].mu;
      const Vector3d f = x.segment<3>(o);
      if (polish_kind_[j] == kUnloaded) {
        // −Dᵀ z (Dᵀ v = (v1, v2, μ v0)), and f = 0.
        const Vector3d z = u.segment<3>(k);
        F.segment<3>(o) -= Vector3d(z[1], z[2], mu * z[0]);
        addJ(o, k + 1, -1.0);
        addJ(o + 1, k + 2, -1.0);
        addJ(o + 2, k, -mu);
        for (int a = 0; a < 3; ++a) {
          setJ(k + a, o + a, 1.0);
          F[k + a] = f[a];
        }
        k += 3;
      } else if (polish_kind_[j] == kOnBoundary) {
        // −γ Dᵀ J D f = γ (f_x, f_y, −μ² f_z), and μ f_z − ||f_xy|| = 0.
        const double gamma = u[k];
        const double r = std::max(f.head<2>().norm(), 1e-300);
        F.segment<3>(o) += gamma * Vector3d(f.x(), f.y(), -mu * mu * f.z());
        addJ(o, o, gamma);
        addJ(o + 1, o + 1, gamma);
        addJ(o + 2, o + 2, -gamma * mu * mu);
        setJ(o, k, f.x());
        setJ(o + 1, k, f.y());
        setJ(o + 2, k, -mu * mu * f.z());
        setJ(k, o, -f.x() / r);
        setJ(k, o + 1, -f.y() / r);
        setJ(k, o + 2, mu);
        F[k++] = mu * f.z() - r;
      }
    }
    if (!F.head(N).allFinite()) return false;
    const double residual = F.head(N).cwiseAbs().maxCoeff();
    if (residual <= 1e-15 * std::max(1.0, u.head(N).cwiseAbs().maxCoeff())) break;
    if (!factor && residual > 0.5 * previous) {
      factor = true;  // the same step again, with J taken here
      --newton;
      continue;
    }
    previous = residual;
    // Regularised in the Jacobian only (the fixed point stays an exact KKT
    // point): the optimum need not be unique (ankle effort has a line of optima).
    if (factor) {
      for (int i = 0; i < n_; ++i) J(i, i) += 1e-9;
      for (int i = n_; i < N; ++i) J(i, i) -= 1e-9;
      if (!luInPlace(J, N, polish_pivots_)) return false;
    }
    F.head(N) *= -1.0;
    luSolveInPlace(J, N, polish_pivots_, F);
    if (!F.head(N).allFinite()) return false;
    u.head(N) += F.head(N);
    factor = false;
  }
  // The result as an iterate.
  it_.x = u.head(n_);
  it_.y = u.segment(n_, m_);
  k = n_ + m_;
  for (int l = 0; l < num_lin_; ++l) {
    it_.s_lin[l] = h_[l] - rowTimes(lin_[l], kkt_.block(lin_[l].block).vars, it_.x);
    it_.z_lin[l] = polish_kind_[num_cones_ + l] == kActiveRow ? u[k++] : 0.0;
  }
  for (int j = 0; j < num_cones_; ++j) {
    const Vector3d sd = applyD(it_.x.segment<3>(cones_[j].offset), cones_[j].mu);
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
  return true;
}

// After solveActiveSet: flips every guess its result contradicts; false when none.
bool InteriorPointSolver::flipContradictedGuesses() {
  bool flipped = false;
  for (int j = 0; j < num_cones_; ++j) {
    const auto s = it_.s_cone.segment<3>(3 * j);
    const double outside = s.tail<2>().norm() - s[0];
    if (polish_kind_[j] == kFree && outside > 1e-12 * s.norm()) {
      // (A force that left its cone free and pulls inward on its boundary
      // wants no load: the second flip makes it unloaded.)
      polish_kind_[j] = polish_flips_[j]++ ? kUnloaded : kOnBoundary;
      flipped = true;
    } else if (polish_kind_[j] == kOnBoundary && polish_gamma_[j] < 0) {
      polish_kind_[j] = polish_flips_[j]++ ? kUnloaded : kFree;
      flipped = true;
    } else if (polish_kind_[j] == kUnloaded) {
      const auto z = it_.z_cone.segment<3>(3 * j);
      if (z.tail<2>().norm() - z[0] > 1e-12 * z.norm()) {  // the force wants to carry load
        polish_kind_[j] = kOnBoundary;
        flipped = true;
      }
    }
  }
  for (int l = 0; l < num_lin_; ++l) {
    int& kind = polish_kind_[num_cones_ + l];
    if (kind == kFreeRow && it_.s_lin[l] < -1e-12 * b_norm_) {
      kind = kActiveRow;
      flipped = true;
    } else if (kind == kActiveRow && it_.z_lin[l] < 0) {
      kind = kFreeRow;
      flipped = true;
    }
  }
  return flipped;
}

void InteriorPointSolver::remember() {
  // A polished answer sits exactly on its boundaries; the next instance
  // starts from the interior point it came from, as without the polish.
  rescale(polished_ ? base_ : it_, F_, 1.0 / (c_ * F_), previous_);
  has_previous_ = true;
}

void InteriorPointSolver::writeSolution(Solution& solution, Outcome outcome, int iterations) const {
  const double dual = 1.0 / (c_ * F_);
  solution.iterations = iterations;
  solution.x = F_ * it_.x;
  solution.objective = objective_;
  solution.wrench_dual = dual * it_.y.head<6>();
  for (int e = 0; e < num_eq_; ++e) solution.equality_dual[e] = dual * it_.y[6 + e];
  solution.inequality_dual = dual * it_.z_lin;
  solution.cone_dual.setZero();  // a pyramid's force has none: its facets' multipliers are inequality_dual's
  for (int j = 0; j < num_cones_; ++j)
    solution.cone_dual.segment<3>(3 * cones_[j].force) = dual * applyDt(it_.z_cone.segment<3>(3 * j), cones_[j].mu);
  switch (outcome) {
    case Outcome::optimal:
      solution.status = Status::optimal;
      break;
    case Outcome::infeasible:
      solution.status = Status::infeasible;
      solution.reason = "no admissible contact forces produce this wrench";
      solution.certificate = certificate_;
      solution.has_certificate = true;
      break;
    case Outcome::stalled:
      solution.status = Status::suboptimal;
      solution.reason = "interior point: progress stalled short of the tolerance; best feasible iterate returned";
      break;
    case Outcome::max_iterations:
    case Outcome::looks_infeasible:  // (resolved by solve() before it gets here)
      solution.status = Status::max_iterations;
      solution.reason = "interior point: max_iterations reached; last iterate returned";
      break;
    case Outcome::out_of_time:
      solution.status = Status::max_iterations;
      solution.reason = "interior point: time_budget_us exhausted; last iterate returned";
      break;
    case Outcome::numerical_error:
      solution.status = Status::numerical_error;
      solution.reason = "interior point: the Newton system could not be factored";
      break;
  }
}

// Phase 1: min ½||A x − b||² over the cones and bounds is always feasible; at
// its optimum y = A x − b ≠ 0 proves infeasibility (margin = ||y||²).
bool InteriorPointSolver::runPhase1(const Program& program, int& iterations,
                                    std::chrono::steady_clock::time_point start) {
  phase1_ = true;
  coldStart(program);
  const Outcome outcome = iterate(program, iterations, start);
  phase1_ = false;
  return outcome == Outcome::infeasible;
}

void InteriorPointSolver::solve(const Program& program, Solution& solution) noexcept {
  if (!applicable_) {
    solution.status = Status::not_applicable;
    solution.reason = kNotConvex;
    solution.iterations = 0;
    solution.objective = 0;
    solution.x.setZero();
    return;
  }
  const auto start = std::chrono::steady_clock::now();
  polished_ = false;
  setScaling(program);
  int iterations = 0;
  may_bail_ = true;
  Outcome outcome = Outcome::numerical_error;
  auto settled = [](Outcome o) {
    return o == Outcome::optimal || o == Outcome::infeasible || o == Outcome::out_of_time;
  };
  if (o_.warm_start && has_previous_) {
    warmStart();
    // A warm start that stops improving is abandoned early for a cold one.
    outcome = iterate(program, iterations, start, 8, false);
  }
  // A cold start when there was no previous answer or the warm one failed
  // (a stall too: a start pushed against a boundary can stall where a cold one does not).
  if (!settled(outcome)) {
    coldStart(program);
    outcome = iterate(program, iterations, start);
  }
  // A non-quadratic stack's cold attempt that stalls short of certify_tolerance
  // takes the same way (phase 1, then its forces): the margin battery's two
  // such stalls (in one, complementarity ran ahead of the multipliers) end optimal.
  bool phase1_done = false;
  if (outcome == Outcome::looks_infeasible || (!quadratic_ && outcome == Outcome::stalled)) {
    phase1_done = true;
    if (runPhase1(program, iterations, start)) {
      has_previous_ = false;
      writeSolution(solution, Outcome::infeasible, iterations);
      return;
    }
    may_bail_ = false;  // feasible after all (or phase 1 failed): finish the solve
    // A non-quadratic φ restarts from phase 1's forces, which balance the
    // wrench: from the cold start again, the margin battery's three crawls
    // (steps of α ≈ 0.025 against an exponential) ran out of iterations.
    // (coldStart uses them on non-quadratic stacks only.)
    phase1_x_ = it_.x;
    coldStart(program, phase1_x_.allFinite() ? &phase1_x_ : nullptr);
    outcome = iterate(program, iterations, start);
  }
  if (outcome == Outcome::optimal)
    remember();
  else
    has_previous_ = false;
  writeSolution(solution, outcome, iterations);
  // (Not when phase 1 has run already: it starts cold from the program alone,
  // so a second run would find no certificate either.)
  if (!phase1_done && (outcome == Outcome::max_iterations || outcome == Outcome::numerical_error)) {
    int phase1_iterations = 0;
    if (runPhase1(program, phase1_iterations, start))
      writeSolution(solution, Outcome::infeasible, iterations + phase1_iterations);
  }
}

}  // namespace

SolverPlugin interiorPointSolverPlugin() {
  SolverPlugin plugin;
  plugin.name = "interior_point";
  plugin.doc =
      "primal-dual interior point with exact friction cones (or pyramids' rows), per-contact elimination; real-time "
      "(no allocation, bounded iterations)";
  plugin.params = {
      positiveNumber("tolerance", 1e-8, "relative KKT residuals (as in kkt.hpp) at which iterations stop"),
      positiveNumber("certify_tolerance", 1e-7,
                     "largest relative KKT residual reported optimal when rounding stops progress earlier"),
      [] {
        ParamSpec p = intParam("max_iterations", 50, "iterations per attempt (warm, then cold)");
        p.min = 1;
        return p;
      }(),
      nonNegativeNumber("time_budget_us", 0, "stop after this many µs with the last iterate (0: no budget)"),
      boolParam("warm_start", true, "start from the previous instance's primal and dual solution"),
  };
  plugin.build = [](const Params& params) -> std::unique_ptr<Solver> {
    Options o;
    o.tolerance = params.number("tolerance");
    o.certify_tolerance = params.number("certify_tolerance");
    // `optimal` promises the certificate at certify_tolerance; iterations that
    // stop at a looser tolerance would report rows optimal that miss it.
    if (o.tolerance > o.certify_tolerance) {
      char message[256];
      std::snprintf(message, sizeof message,
                    "tolerance %g is looser than certify_tolerance %g: rows would be called optimal without their "
                    "certificate (raise certify_tolerance as well to accept optimality at that level)",
                    o.tolerance, o.certify_tolerance);
      throw ParamError("tolerance", message);
    }
    o.max_iterations = params.integer("max_iterations");
    o.time_budget_us = params.number("time_budget_us");
    o.warm_start = params.boolean("warm_start");
    return std::make_unique<InteriorPointSolver>(o);
  };
  return plugin;
}

}  // namespace forcedist::plugins
