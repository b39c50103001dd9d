// Setup: the program's structure as the interior-point method uses it, and
// every buffer solve() needs (it allocates nothing after this).
#include <algorithm>
#include <stdexcept>

#include "interior_point.hpp"

namespace forcedist::plugins::interior_point {

void InteriorPointSolver::doSetup(const Program& program) {
  applicable_ = whyNotApplicable(program).empty();
  if (!applicable_) return;  // solve() answers not_applicable
  n_ = program.numVariables();
  num_cones_ = static_cast<int>(std::count_if(program.forces().begin(), program.forces().end(),
                                               [](const ForceBlock& f) { return f.cone; }));
  eq_ = program.equalities();
  num_eq_ = static_cast<int>(eq_.size());
  m_ = 6 + num_eq_;
  num_lin_ = static_cast<int>(program.inequalities().size());
  objective_model_ = program.isQuadratic() ? &kQuadraticObjective : &kNonlinearObjective;
  model_ = objective_model_;
  workspace_ = program.makeWorkspace();

  buildBlocks(program);
  buildConesAndRows(program);
  sizeWorkspace();
  // (A dense system: beyond ~40 contacts it would cost megabytes, and the polish is skipped.)
  PolishSettings polish_settings;
  polish_settings.surface_multiplier = SurfaceMultiplier::per_force;  // the start is an interior iterate
  polish_settings.fallback_above = tuning::kPolishConverged;
  polish_.setup(program, tuning::kMaxPolishSize, polish_settings);
  polish_guess_.reset(program);
  polish_start_.resize(program);
  polish_result_.resize(program);
  if (settings_.polish_all) {
    primal_polish_.setup(program);
    primal_polished_ = makeSolution(program);
  }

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

// Blocks: each contact's forces, whatever an inequality row ties, and every
// pair a term's Hessian couples (termPattern); then where each term's Hessian
// entries land in the blocks.
void InteriorPointSolver::buildBlocks(const Program& program) {
  VariablePartition partition(n_);
  for (size_t c = 0; c < program.contacts().size(); ++c) {
    const int begin = program.contactOffset(static_cast<int>(c));
    const int end = program.contactOffset(static_cast<int>(c) + 1);
    for (int i = begin + 1; i < end; ++i) partition.join(begin, i);
  }
  for (const LinearRow& row : program.inequalities())
    for (size_t k = 1; k < row.indices.size(); ++k) partition.join(row.indices[0], row.indices[k]);
  const auto& terms = program.terms();
  std::vector<TermBinding::HessianPattern> pattern(terms.size());
  for (size_t k = 0; k < terms.size(); ++k) {
    termPattern(program, static_cast<int>(k), pattern[k]);
    const std::vector<int>& indices = program.termIndices(static_cast<int>(k));
    for (const auto& [a, b] : pattern[k])
      if (a != b) partition.join(indices[a], indices[b]);
  }
  kkt_.setup(partition.groups(), n_, m_);

  term_hessian_.assign(terms.size(), {});
  for (size_t k = 0; k < terms.size(); ++k) {
    const std::vector<int>& indices = program.termIndices(static_cast<int>(k));
    const TermHessian& local = workspace_.local_hessian[k];
    std::vector<bool> square(local.ranges().size(), false);
    for (size_t r = 0; r < local.ranges().size(); ++r) {
      const TermHessian::Range& range = local.ranges()[r];
      const int first = indices[static_cast<size_t>(range.offset)];
      bool consecutive = true;
      for (int i = 1; i < range.size && consecutive; ++i)
        consecutive = indices[static_cast<size_t>(range.offset + i)] == first + i &&
                      kkt_.blockOf(first + i) == kkt_.blockOf(first);
      if (!consecutive) continue;
      square[r] = true;
      term_hessian_[k].squares.push_back({kkt_.blockOf(first), kkt_.positionOf(first), range.size, range.storage});
    }
    for (const auto& [a, b] : pattern[k]) {
      const int ga = indices[a], gb = indices[b];
      if (square[static_cast<size_t>(local.blockOf(a))] || kkt_.blockOf(ga) != kkt_.blockOf(gb)) continue;
      term_hessian_[k].entries.push_back(
          {kkt_.blockOf(ga), kkt_.positionOf(ga), kkt_.positionOf(gb), local.storageIndex(a, b)});
    }
  }
}

// Term k's Hessian structure as its binding declares it: every (a, b) and
// (b, a), once each, sorted.
void InteriorPointSolver::termPattern(const Program& program, int k, TermBinding::HessianPattern& pattern) {
  const TermItem& term = program.terms()[static_cast<size_t>(k)];
  const int L = static_cast<int>(program.termIndices(k).size());
  TermBinding::HessianPattern declared;
  term.binding->hessianPattern(declared);
  pattern.clear();
  for (const auto& [a, b] : declared) {
    if (a < 0 || b < 0 || a >= L || b >= L)
      throw std::runtime_error("objective term '" + term.name + "' declares a Hessian entry outside its variables");
    pattern.emplace_back(a, b);
    pattern.emplace_back(b, a);
  }
  std::sort(pattern.begin(), pattern.end());
  pattern.erase(std::unique(pattern.begin(), pattern.end()), pattern.end());
}

// The cones, the inequality rows in block positions, the terms' equality
// rows as constant columns of A, and the quadratic terms' constant Hessian.
void InteriorPointSolver::buildConesAndRows(const Program& program) {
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
  const auto& terms = program.terms();
  for (size_t k = 0; k < terms.size(); ++k) {
    if (!terms[k].binding->isQuadratic()) continue;
    double value = 0;
    workspace_.local_x[k].setOnes();
    if (!terms[k].binding->eval(workspace_.local_x[k], value, &workspace_.local_gradient[k], &workspace_.local_hessian[k],
                                workspace_.terms[k].get()))
      throw std::runtime_error("objective term '" + terms[k].name + "' failed at a test point");
    addTermHessian(static_cast<int>(k), terms[k].weight, hessian_fixed_);
  }
}

void InteriorPointSolver::sizeWorkspace() {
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
  for (PrimalDual* v : {&it_, &best_, &previous_, &d_, &base_, &best_before_polish_}) v->resize(n_, m_, num_lin_, num_cones_);
  scaling_.resize(num_cones_);
  jnorm2_s_ = VectorXd::Ones(num_cones_);
  jnorm2_z_ = VectorXd::Ones(num_cones_);
}

// The instance's units: forces in the program's force scale, the objective O(1).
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

}  // namespace forcedist::plugins::interior_point
