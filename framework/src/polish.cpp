#include "forcedist/polish.hpp"

#include <Eigen/QR>
#include <cmath>
#include <limits>

#include "active_set.hpp"

namespace forcedist {
namespace {

using detail::ActiveSet;
using detail::ForceState;
using detail::guessActiveSet;
using detail::rowValue;

class Polisher {
 public:
  Polisher(const Program& program, double force_scale)
      : p_(program), n_(program.numVariables()), scale_(std::max(1.0, force_scale)),
        ws_(program.makeWorkspace()), gradient_(n_), hessian_(n_, n_) {}

  /// Newton on the KKT system of the equality-constrained problem of `set`.
  bool solve(const ActiveSet& set, VectorXd& x, VectorXd& pi, int max_steps) {
    layout(set);
    pi = VectorXd::Zero(m_);
    double merit = 0;
    if (!residual(set, x, pi, merit)) return false;
    for (int step = 0; step < max_steps; ++step) {
      if (converged_) return true;
      MatrixXd K = MatrixXd::Zero(n_ + m_, n_ + m_);
      K.topLeftCorner(n_, n_) = hessian_;
      K.topRightCorner(n_, m_) = J_.transpose();
      K.bottomLeftCorner(m_, n_) = J_;
      VectorXd rhs(n_ + m_);
      rhs.head(n_) = -grad_l_;
      rhs.tail(m_) = -c_;
      // K is singular where the objective is flat along internal forces
      // (forces that cancel) or constraints are redundant: take the
      // minimum-norm Newton step, which stays near x in those directions.
      Eigen::CompleteOrthogonalDecomposition<MatrixXd> cod(K);
      cod.setThreshold(1e-13);
      const VectorXd delta = cod.solve(rhs);
      if (!delta.allFinite()) return false;
      // Damped Newton: the surface constraints curve sharply where ||u|| is small.
      double alpha = 1.0;
      bool improved = false;
      for (int halving = 0; halving < 20 && !improved; ++halving, alpha *= 0.5) {
        VectorXd x_new = x + alpha * delta.head(n_);
        VectorXd pi_new = pi + alpha * delta.tail(m_);
        double merit_new = 0;
        if (residual(set, x_new, pi_new, merit_new) && merit_new < merit * (1 - 1e-4 * alpha)) {
          x = std::move(x_new);
          pi = std::move(pi_new);
          merit = merit_new;
          improved = true;
        }
      }
      if (!improved) {
        residual(set, x, pi, merit);  // restore the workspace for the last iterate
        break;
      }
    }
    if (converged_) return true;
    // Accept a last iterate that solves the system to working precision.
    return grad_l_.cwiseAbs().maxCoeff() <= 1e-9 * std::max(1.0, gradient_.cwiseAbs().maxCoeff()) &&
           c_.cwiseAbs().maxCoeff() <= 1e-9 * scale_;
  }

  /// Evaluates ∇L, c and the Lagrangian Hessian at (x, pi); merit = ||(∇L, c)||² scaled.
  bool residual(const ActiveSet& set, const VectorXd& x, const VectorXd& pi, double& merit) {
    double phi = 0;
    if (!p_.evalObjective(x, ws_, phi, &gradient_, &hessian_)) return false;
    build(set, x);
    for (size_t k = 0; k < surface_.size(); ++k) {
      const int o = p_.forces()[surface_[k]].offset;
      const Vector2d u = x.segment<2>(o);
      const double t = u.norm();
      if (!(t > 0)) return false;
      const Vector2d uh = u / t;
      // ∇²(μ fz − ||u||) = −(I − ûûᵀ)/||u|| on (fx, fy), weighted by its multiplier.
      hessian_.block<2, 2>(o, o) += pi[surface_row_ + k] * (-(Eigen::Matrix2d::Identity() - uh * uh.transpose()) / t);
    }
    grad_l_ = gradient_ + J_.transpose() * pi;
    const double g_scale = std::max(1.0, gradient_.cwiseAbs().maxCoeff());
    converged_ = grad_l_.cwiseAbs().maxCoeff() <= 1e-12 * g_scale && c_.cwiseAbs().maxCoeff() <= 1e-12 * scale_;
    merit = (grad_l_ / g_scale).squaredNorm() + (c_ / scale_).squaredNorm();
    return std::isfinite(merit);
  }

  /// Writes x and the duals of the convex program implied by (set, pi).
  void exportDuals(const VectorXd& x, const VectorXd& pi, Solution& s) const {
    s.x = x;
    s.wrench_dual = pi.head<6>();
    const int ne = static_cast<int>(p_.equalities().size());
    for (int k = 0; k < ne; ++k) s.equality_dual[k] = pi[6 + k];
    s.inequality_dual.setZero();
    for (size_t k = 0; k < rows_.size(); ++k) s.inequality_dual[rows_[k]] = pi[row_row_ + k];
    s.cone_dual.setZero();
    for (size_t k = 0; k < apex_.size(); ++k)
      s.cone_dual.segment<3>(3 * apex_[k]) = -pi.segment<3>(apex_row_ + 3 * k);  // L = φ + πᵀf
    for (size_t k = 0; k < surface_.size(); ++k) {
      const ForceBlock& force = p_.forces()[surface_[k]];
      const Vector2d u = x.segment<2>(force.offset).normalized();
      // L = φ + π (μ fz − ||u||), c ≥ 0 ⇒ λ = −π and s = λ ∇c.
      s.cone_dual.segment<3>(3 * surface_[k]) = -pi[surface_row_ + k] * Vector3d(-u.x(), -u.y(), force.friction);
    }
  }

  double scale() const { return scale_; }

  /// After a failed solve(): the force whose apex or surface constraint is the
  /// most violated (or −1 when the worst row is a linear one, −2 − k for active row k).
  int worstConstraint() const {
    Eigen::Index worst = 0;
    c_.cwiseAbs().maxCoeff(&worst);
    const int r = static_cast<int>(worst);
    if (r >= surface_row_) return surface_[r - surface_row_];
    if (r >= apex_row_) return apex_[(r - apex_row_) / 3];
    if (r >= row_row_) return -2 - rows_[r - row_row_];
    return -1;
  }

 private:
  void layout(const ActiveSet& set) {
    apex_.clear(), surface_.clear(), rows_.clear();
    for (int j = 0; j < p_.numForces(); ++j) {
      if (set.force[j] == ForceState::apex) apex_.push_back(j);
      if (set.force[j] == ForceState::surface) surface_.push_back(j);
    }
    for (size_t k = 0; k < set.row.size(); ++k)
      if (set.row[k]) rows_.push_back(static_cast<int>(k));
    const int ne = static_cast<int>(p_.equalities().size());
    row_row_ = 6 + ne;
    apex_row_ = row_row_ + static_cast<int>(rows_.size());
    surface_row_ = apex_row_ + 3 * static_cast<int>(apex_.size());
    m_ = surface_row_ + static_cast<int>(surface_.size());
  }

  // Constraint rows: wrench, equalities, active inequalities, apex forces, surface forces.
  void build(const ActiveSet&, const VectorXd& x) {
    J_.setZero(m_, n_);
    c_.setZero(m_);
    J_.topRows(6) = p_.wrenchMap();
    c_.head<6>() = p_.wrenchMap() * x - p_.wrenchTarget();
    int r = 6;
    auto linear = [&](const LinearRow& row) {
      for (size_t k = 0; k < row.indices.size(); ++k) J_(r, row.indices[k]) += row.coefficients[k];
      c_[r++] = rowValue(row, x) - row.rhs;
    };
    for (const LinearRow& row : p_.equalities()) linear(row);
    for (int k : rows_) linear(p_.inequalities()[k]);
    for (int j : apex_) {
      const int o = p_.forces()[j].offset;
      for (int a = 0; a < 3; ++a) J_(r, o + a) = 1.0, c_[r++] = x[o + a];
    }
    for (int j : surface_) {
      const ForceBlock& force = p_.forces()[j];
      const Vector3d f = x.segment<3>(force.offset);
      const double t = f.head<2>().norm();
      J_(r, force.offset) = -f.x() / t;
      J_(r, force.offset + 1) = -f.y() / t;
      J_(r, force.offset + 2) = force.friction;
      c_[r++] = force.friction * f.z() - t;
    }
  }

  const Program& p_;
  int n_, m_ = 0, row_row_ = 0, apex_row_ = 0, surface_row_ = 0;
  double scale_;
  Program::Workspace ws_;
  VectorXd gradient_, c_, grad_l_;
  bool converged_ = false;
  MatrixXd hessian_, J_;
  std::vector<int> apex_, surface_, rows_;
};

// Largest wrong-sign dual or primal violation, relative (0 at a KKT point of
// the convex program once stationarity holds, which the Newton solve ensures).
double worstViolation(const Program& program, const Solution& s, double scale) {
  double worst = 0;
  const double dual_scale = std::max(1.0, s.cone_dual.size() ? s.cone_dual.cwiseAbs().maxCoeff() : 0.0);
  for (int j = 0; j < program.numForces(); ++j) {
    const ForceBlock& force = program.forces()[j];
    if (!force.cone) continue;  // a friction pyramid's facets are rows (below)
    const Vector3d f = s.x.segment<3>(force.offset);
    const Vector3d sd = s.cone_dual.segment<3>(3 * j);
    worst = std::max(worst, (f.head<2>().norm() - force.friction * f.z()) / scale);
    worst = std::max(worst, (force.friction * sd.head<2>().norm() - sd.z()) / dual_scale);
  }
  for (size_t k = 0; k < program.inequalities().size(); ++k) {
    const LinearRow& row = program.inequalities()[k];
    worst = std::max(worst, (rowValue(row, s.x) - row.rhs) / scale);
    worst = std::max(worst, -s.inequality_dual[k] / std::max(1.0, s.inequality_dual.cwiseAbs().maxCoeff()));
  }
  return worst;
}

}  // namespace

/// Rounds of active-set corrections before the least-violating point is kept.
constexpr int kCorrectionRounds = 20;
/// Hysteresis of the corrections: a constraint is added for a violation above
/// kAddViolation × the force scale, released for a dual of the wrong sign
/// beyond kReleaseDual × the duals' scale (well below the KKT tolerance the
/// caller checks): a weakly active constraint (dual ≈ 0) is degenerate and
/// may sit on either side, and this keeps the corrections from cycling.
constexpr double kAddViolation = 1e-10, kReleaseDual = 1e-7;

namespace {

/// After a failed solve: gives up the guessed constraint that is violated
/// most (a surface force goes to the apex, an apex force into the cone's
/// interior, a tight row is released). False when there is none to give up.
bool relaxWorst(const Polisher& polisher, ActiveSet& set) {
  const int worst = polisher.worstConstraint();
  if (worst == -1) return false;
  if (worst <= -2) set.row[-2 - worst] = false;
  else if (set.force[worst] == ForceState::surface) set.force[worst] = ForceState::apex;
  else set.force[worst] = ForceState::interior;
  return true;
}

/// One primal-dual correction of `set` at the polished point (x, duals in
/// `trial`): the first force or row whose guess its dual or its value
/// contradicts is flipped (an apex force leaving is moved onto the side its
/// dual points to). Returns whether anything changed.
bool correctActiveSet(const Program& program, const Solution& trial, double eps, double force_scale, ActiveSet& set,
                      VectorXd& x) {
  const double tiny = kAddViolation * force_scale;
  for (int j = 0; j < program.numForces(); ++j) {
    const ForceBlock& force = program.forces()[j];
    if (!force.cone) continue;
    const Vector3d f = x.segment<3>(force.offset);
    const Vector3d sd = trial.cone_dual.segment<3>(3 * j);
    const double mu = force.friction;
    const double release = kReleaseDual * std::max(1.0, trial.cone_dual.cwiseAbs().maxCoeff());
    switch (set.force[j]) {
      case ForceState::apex:
        if (mu * sd.head<2>().norm() - sd.z() > release) {
          // The force wants out of the apex, towards the direction of K that
          // most decreases the Lagrangian: on the surface, opposite the
          // dual's tangential part (straight up if it has none).
          const double side = sd.head<2>().norm();
          if (side > 0) {
            set.force[j] = ForceState::surface;
            const Vector2d dir = -sd.head<2>() / side;
            x.segment<3>(force.offset) = eps * Vector3d(mu * dir.x(), mu * dir.y(), 1.0);
          } else {
            set.force[j] = ForceState::interior;
            x.segment<3>(force.offset) = eps * Vector3d(0, 0, 1);
          }
          return true;
        }
        break;
      case ForceState::surface:
        if (f.z() <= tiny) return set.force[j] = ForceState::apex, true;
        if (sd.z() < -release) return set.force[j] = ForceState::interior, true;
        break;
      case ForceState::interior:
        if (f.head<2>().norm() - mu * f.z() > tiny) return set.force[j] = f.z() > tiny ? ForceState::surface : ForceState::apex, true;
        break;
    }
  }
  if (set.row.empty()) return false;
  const double release = kReleaseDual * std::max(1.0, trial.inequality_dual.cwiseAbs().maxCoeff());
  for (size_t k = 0; k < set.row.size(); ++k) {
    const LinearRow& row = program.inequalities()[k];
    if (set.row[k] && trial.inequality_dual[k] < -release) return set.row[k] = false, true;
    if (!set.row[k] && rowValue(row, x) - row.rhs > tiny) return set.row[k] = true, true;
  }
  return false;
}

}  // namespace

bool polishSolution(const Program& program, Solution& s, double force_scale, double tol,
                    int max_newton_steps) {
  Polisher polisher(program, force_scale);
  const double eps = tol * polisher.scale();
  VectorXd x = s.x, pi;
  ActiveSet set = guessActiveSet(program, x, eps);
  // Primal-dual active-set corrections: release a constraint whose dual has the
  // wrong sign, add one the polished point violates; a few rounds at most.
  // Degenerate optima can make the corrections cycle between sets whose
  // points all satisfy the KKT conditions to working precision, so the
  // least-violating polished point is kept and returned at the end: the
  // caller's certificate decides.
  Solution best = s;
  double best_violation = std::numeric_limits<double>::infinity();
  for (int round = 0; round < kCorrectionRounds; ++round) {
    VectorXd x_try = x;
    if (!polisher.solve(set, x_try, pi, max_newton_steps)) {
      if (!relaxWorst(polisher, set)) return false;
      continue;  // from x again
    }
    Solution trial = s;
    polisher.exportDuals(x_try, pi, trial);
    const double violation = worstViolation(program, trial, polisher.scale());
    if (violation < best_violation) best_violation = violation, best = trial;
    if (!correctActiveSet(program, trial, eps, polisher.scale(), set, x_try)) {
      s = std::move(trial);
      return true;
    }
    x = x_try;
  }
  if (!std::isfinite(best_violation)) return false;
  s = std::move(best);
  return true;
}

}  // namespace forcedist
