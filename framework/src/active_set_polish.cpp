#include "forcedist/active_set_polish.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "dense_lu.hpp"

namespace forcedist {
namespace {

/// Writes the Jacobian only on the steps that factor it (the chord reuses the last one).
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

int numEqualityRows(const Program& program) { return 6 + static_cast<int>(program.equalities().size()); }

/// The fraction of a damped step's length by which it must reduce the residual (Armijo).
constexpr double kSufficientDecrease = 1e-4;

/// Below this the tangential force has no direction (the surface's normal is undefined at the apex).
constexpr double kTiny = 1e-300;
/// A force guessed on its surface but starting within this (relative to the
/// load) of its apex, where the surface has no normal, starts this far out on
/// its surface instead, on the side its multiplier asks for load.
constexpr double kSurfaceSeed = 1e-6;

/// The gradient of μ f_z − ||f_xy||: the inward normal of the cone's surface at f.
Vector3d surfaceNormal(const Vector3d& f, double mu) {
  const double r = std::max(f.head<2>().norm(), kTiny);
  return Vector3d(-f.x() / r, -f.y() / r, mu);
}

}  // namespace

// s_j per unit of the surface force's multiplier: n (π) or (−f_x, −f_y, μ² f_z) (γ).
Vector3d ActiveSetPolish::surfaceMultiplierDirection(const Vector3d& f, double mu) const noexcept {
  if (settings_.surface_multiplier == SurfaceMultiplier::per_force) return Vector3d(-f.x(), -f.y(), mu * mu * f.z());
  return surfaceNormal(f, mu);
}

void PolishPoint::resize(const Program& program) {
  x = VectorXd::Zero(program.numVariables());
  wrench_dual.setZero();
  equality_dual = VectorXd::Zero(static_cast<Eigen::Index>(program.equalities().size()));
  inequality_dual = VectorXd::Zero(static_cast<Eigen::Index>(program.inequalities().size()));
  cone_dual = VectorXd::Zero(3 * program.numForces());
}

void PolishPoint::from(const Solution& s) {
  x = s.x;
  wrench_dual = s.wrench_dual;
  equality_dual = s.equality_dual;
  inequality_dual = s.inequality_dual;
  cone_dual = s.cone_dual;
}

void PolishPoint::to(Solution& s) const {
  s.x = x;
  s.wrench_dual = wrench_dual;
  s.equality_dual = equality_dual;
  s.inequality_dual = inequality_dual;
  s.cone_dual = cone_dual;
}

void ActiveSetPolish::setup(const Program& program, int max_unknowns, PolishSettings settings) {
  program_ = &program;
  settings_ = settings;
  n_ = program.numVariables();
  m_ = numEqualityRows(program);
  int cones = 0;
  for (const ForceBlock& force : program.forces()) cones += force.cone ? 1 : 0;
  max_unknowns_ = n_ + m_ + static_cast<int>(program.inequalities().size()) + 3 * cones;
  enabled_ = max_unknowns_ <= max_unknowns;
  quadratic_ = program.isQuadratic();
  const int storage = enabled_ ? max_unknowns_ : 0;
  jacobian_ = MatrixXd::Zero(storage, storage);
  residual_vector_ = VectorXd::Zero(storage);
  unknowns_vector_ = VectorXd::Zero(storage);
  step_ = VectorXd::Zero(storage);
  backup_ = VectorXd::Zero(storage);
  pivots_.assign(static_cast<size_t>(storage), 0);
  row_unknown_.assign(program.inequalities().size(), -1);
  force_unknown_.assign(static_cast<size_t>(program.numForces()), -1);
  if (enabled_) workspace_ = program.makeWorkspace();  // (a disabled polish evaluates nothing)
  for (VectorXd* v : {&gradient_, &gradient_start_, &x_start_, &x_original_}) *v = VectorXd::Zero(n_);
  hessian_ = MatrixXd::Zero(enabled_ ? n_ : 0, enabled_ ? n_ : 0);
  hessian_rows_.assign(static_cast<size_t>(enabled_ ? n_ * n_ : 0), 0);
  hessian_column_start_.assign(static_cast<size_t>(n_ + 1), 0);
}

PolishScale ActiveSetPolish::suggestScale(const VectorXd& x) noexcept {
  PolishScale scale;
  scale.force = program_->forceScale();
  double phi = 0;
  evaluated_instance_ = ~std::uint64_t{0};  // (hessian_ is overwritten here)
  if (!enabled_ || !program_->evalObjective(x, workspace_, phi, &gradient_, &hessian_)) return scale;
  const double curvature = hessian_.diagonal().cwiseAbs().maxCoeff();
  const double slope = gradient_.cwiseAbs().maxCoeff();
  if (curvature > 0) scale.objective = 1.0 / (scale.force * scale.force * curvature);
  else if (slope > 0) scale.objective = 1.0 / (scale.force * slope);
  return scale;
}

// Assigns each guessed constraint its unknowns after x and y; returns their number.
int ActiveSetPolish::layOut(const ActiveSetGuess& guess) noexcept {
  int k = n_ + m_;
  for (size_t l = 0; l < row_unknown_.size(); ++l) row_unknown_[l] = guess.row_active[l] ? k++ : -1;
  for (size_t j = 0; j < force_unknown_.size(); ++j) {
    force_unknown_[j] = -1;
    if (!program_->forces()[j].cone || guess.force[j] == ConeGuess::free) continue;
    force_unknown_[j] = k;
    k += guess.force[j] == ConeGuess::unloaded ? 3 : 1;
  }
  return k;
}

// The unknowns at `start`, scaled: x̃ = x / F, multipliers × c F; a surface
// force's multiplier from s_j's component along its direction.
void ActiveSetPolish::startUnknowns(const ActiveSetGuess& guess, const PolishPoint& start) noexcept {
  VectorXd& u = unknowns_vector_;
  const double F = scale_.force, dual = scale_.objective * F;
  u.head(n_) = start.x / F;
  u.segment<6>(n_) = dual * start.wrench_dual;
  u.segment(n_ + 6, m_ - 6) = dual * start.equality_dual;
  for (size_t l = 0; l < row_unknown_.size(); ++l)
    if (row_unknown_[l] >= 0) u[row_unknown_[l]] = std::max(dual * start.inequality_dual[l], 0.0);
  for (size_t j = 0; j < force_unknown_.size(); ++j) {
    const int k = force_unknown_[j];
    if (k < 0) continue;
    const Vector3d sd = dual * start.cone_dual.segment<3>(3 * j);
    if (guess.force[j] == ConeGuess::unloaded) {
      u.segment<3>(k) = sd;
      continue;
    }
    // The multiplier's component along s_j's direction on the surface.
    const ForceBlock& force = program_->forces()[j];
    seedOffApex(u.segment<3>(force.offset), sd, force.friction);
    const Vector3d direction = surfaceMultiplierDirection(u.segment<3>(force.offset), force.friction);
    u[k] = std::max(0.0, sd.dot(direction)) / std::max(direction.squaredNorm(), kTiny);
  }
}

// A force at its apex guessed on its surface: placed on the surface, its
// shear against the multiplier's (the direction that multiplier would load).
void ActiveSetPolish::seedOffApex(Eigen::Ref<Vector3d> f, const Vector3d& multiplier, double mu) const noexcept {
  const double seed = kSurfaceSeed * b_norm_;
  if (f.norm() > seed) return;
  const double shear = multiplier.head<2>().norm();
  const Eigen::Vector2d direction =
      shear > kTiny ? Eigen::Vector2d(-multiplier.head<2>() / shear) : Eigen::Vector2d(1.0, 0.0);
  f.head<2>() = mu * seed * direction;
  f.z() = seed;
}

// The constant Hessian's non-zeros by column, for its products in assemble().
void ActiveSetPolish::indexHessian() noexcept {
  int e = 0;
  for (int j = 0; j < n_; ++j) {
    hessian_column_start_[j] = e;
    for (int i = 0; i < n_; ++i)
      if (hessian_(i, j) != 0.0) hessian_rows_[e++] = i;
  }
  hessian_column_start_[n_] = e;
}

// φ's gradient (and Hessian) at the unknowns' x, original units.
bool ActiveSetPolish::evalObjective(bool with_hessian) noexcept {
  x_original_ = scale_.force * unknowns_vector_.head(n_);
  return evalObjectiveAt(x_original_, with_hessian);
}

bool ActiveSetPolish::evalObjectiveAt(const VectorXd& x, bool with_hessian) noexcept {
  double phi = 0;
  return program_->evalObjective(x, workspace_, phi, &gradient_, with_hessian ? &hessian_ : nullptr);
}

bool ActiveSetPolish::solve(const ActiveSetGuess& guess, const PolishPoint& start, PolishScale scale,
                            PolishPoint& out, bool fallback, int max_factorizations) noexcept {
  if (!enabled_) return false;
  scale_ = scale;
  double b_max = program_->wrenchTarget().cwiseAbs().maxCoeff();
  for (const LinearRow& row : program_->equalities()) b_max = std::max(b_max, std::abs(row.rhs));
  b_norm_ = std::max(program_->unitForce(), b_max) / scale_.force;
  unknowns_ = layOut(guess);
  factorizations_ = 0;
  max_factorizations_ = max_factorizations;
  startUnknowns(guess, start);
  // A quadratic φ: ∇φ(x) = ∇φ(x₀) + H (x − x₀), evaluated once per start
  // (a caller's rounds from one start reuse it).
  if (quadratic_ && !(evaluated_instance_ == program_->instanceCount() && x_start_ == start.x)) {
    x_start_ = start.x;
    evaluated_instance_ = ~std::uint64_t{0};
    if (!evalObjectiveAt(start.x, true)) return false;  // (not at the unknowns: startUnknowns may seed forces)
    gradient_start_ = gradient_;
    indexHessian();
    evaluated_instance_ = program_->instanceCount();
  }
  x_start_ = start.x;
  bool solved = newton(guess, settings_.newton_steps, settings_.chord_refactor, settings_.step_halvings);
  if (fallback && settings_.fallback_above > 0 && (!solved || residual_ > settings_.fallback_above) &&
      factorizations_ < max_factorizations_) {
    startUnknowns(guess, start);
    solved = newton(guess, settings_.fallback_newton_steps, 0.0, settings_.fallback_halvings);
  }
  if (solved) exportResult(guess, out);
  return solved;
}

// Newton's method (or its chord variant: the Jacobian kept while each step
// reduces the residual by chord_refactor) from the unknowns as they are;
// false when φ cannot be evaluated or the system cannot be factored.
bool ActiveSetPolish::newton(const ActiveSetGuess& guess, int steps, double chord_refactor, int halvings) noexcept {
  const int N = unknowns_;
  VectorXd& F = residual_vector_;
  VectorXd& u = unknowns_vector_;
  double previous = std::numeric_limits<double>::infinity();
  bool factor = true;
  int stalled = 0;  // damped steps in a row that barely reduced the residual
  for (int newton = 0; newton <= steps; ++newton) {
    if (!quadratic_ && !evalObjective(factor)) return false;
    assemble(guess, factor);
    if (!F.head(N).allFinite()) return false;
    const double residual = F.head(N).cwiseAbs().maxCoeff();
    residual_ = std::max(F.head(n_).cwiseAbs().maxCoeff() / std::max(1.0, gradient_scale_),
                         F.segment(n_, N - n_).cwiseAbs().maxCoeff());
    if (residual <= settings_.converged * std::max(1.0, u.head(N).cwiseAbs().maxCoeff())) break;
    if (newton == steps) break;  // the residual at the last step's result is known now
    if (!factor && halvings > 0 && settings_.stall_steps > 0) {
      stalled = residual > settings_.stall_ratio * previous ? stalled + 1 : 0;
      if (stalled >= settings_.stall_steps) break;
    }
    if (!factor && residual > chord_refactor * previous) {
      factor = true;  // the same step again, with the Jacobian taken here
      --newton;
      continue;
    }
    previous = residual;
    if (factor && factorizations_ >= max_factorizations_) break;  // the caller's budget is spent
    if (factor) {
      MatrixXd& J = jacobian_;
      for (int i = 0; i < n_; ++i) J(i, i) += settings_.regularization;
      for (int i = n_; i < N; ++i) J(i, i) -= settings_.regularization;
      ++factorizations_;
      if (!detail::luInPlace(J, N, pivots_)) return false;
    }
    F.head(N) *= -1.0;
    detail::luSolveInPlace(jacobian_, N, pivots_, F);
    if (!F.head(N).allFinite()) return false;
    factor = false;
    if (halvings == 0) {
      u.head(N) += F.head(N);
      continue;
    }
    if (!dampedStep(guess, residual, halvings)) break;  // no step reduces the residual: this is as close as it gets
  }
  return true;
}

// Backtracking along the Newton step in residual_vector_: the first of 1, ½,
// ¼, … that reduces the largest residual (the surface constraints curve
// sharply near the apex, where a full step can overshoot). False, with the
// unknowns unchanged, when none does.
bool ActiveSetPolish::dampedStep(const ActiveSetGuess& guess, double residual, int halvings) noexcept {
  const int N = unknowns_;
  step_.head(N) = residual_vector_.head(N);
  backup_.head(N) = unknowns_vector_.head(N);
  double alpha = 1.0;
  for (int halving = 0; halving <= halvings; ++halving, alpha *= 0.5) {
    unknowns_vector_.head(N) = backup_.head(N) + alpha * step_.head(N);
    if (!quadratic_ && !evalObjective(false)) continue;
    assemble(guess, false);
    const double trial = residual_vector_.head(N).cwiseAbs().maxCoeff();
    if (trial < (1 - kSufficientDecrease * alpha) * residual) return true;
  }
  unknowns_vector_.head(N) = backup_.head(N);
  if (!quadratic_) evalObjective(false);
  assemble(guess, false);
  return false;
}

// The residual of the guess's KKT conditions at the unknowns (and its
// Jacobian when `factor`): stationarity, A x − b, the active rows, the cones.
void ActiveSetPolish::assemble(const ActiveSetGuess& guess, bool factor) noexcept {
  VectorXd& F = residual_vector_;
  const VectorXd& u = unknowns_vector_;
  const JacobianWriter J{jacobian_, factor};
  const int N = unknowns_;
  if (factor) jacobian_.topLeftCorner(N, N).setZero();
  F.head(N).setZero();
  const double Fs = scale_.force, c = scale_.objective;
  const double gradient_scale = c * Fs, hessian_scale = c * Fs * Fs;
  // Stationarity's φ part.
  if (quadratic_) {
    F.head(n_) = gradient_scale * gradient_start_;
    for (int j = 0; j < n_; ++j) {
      const double dx = hessian_scale * (u[j] - x_start_[j] / Fs);
      for (int e = hessian_column_start_[j]; e < hessian_column_start_[j + 1]; ++e)
        F[hessian_rows_[e]] += hessian_(hessian_rows_[e], j) * dx;
    }
  } else {
    F.head(n_) = gradient_scale * gradient_;
  }
  gradient_scale_ = F.head(n_).cwiseAbs().maxCoeff();
  if (factor) jacobian_.topLeftCorner(n_, n_) = hessian_scale * hessian_;
  // A x = b: the wrench rows (dense), the terms' equalities.
  const Matrix6Xd& W = program_->wrenchMap();
  for (int i = 0; i < n_; ++i)
    for (int e = 0; e < 6; ++e) {
      const double a = W(e, i);
      if (a == 0.0) continue;
      J.set(i, n_ + e, a);
      J.set(n_ + e, i, a);
      F[i] += a * u[n_ + e];
      F[n_ + e] += a * u[i];
    }
  for (int e = 0; e < 6; ++e) F[n_ + e] -= program_->wrenchTarget()[e] / Fs;
  auto linearRow = [&](const LinearRow& row, int k) {
    for (size_t a = 0; a < row.indices.size(); ++a) {
      const int g = row.indices[a];
      J.add(g, k, row.coefficients[a]);
      J.add(k, g, row.coefficients[a]);
      F[g] += row.coefficients[a] * u[k];
      F[k] += row.coefficients[a] * u[g];
    }
    F[k] -= row.rhs / Fs;
  };
  const auto& equalities = program_->equalities();
  for (size_t e = 0; e < equalities.size(); ++e) linearRow(equalities[e], n_ + 6 + static_cast<int>(e));
  for (size_t l = 0; l < row_unknown_.size(); ++l)
    if (row_unknown_[l] >= 0) linearRow(program_->inequalities()[l], row_unknown_[l]);
  addCones(guess, factor);
}

// The cones' part of assemble: an unloaded force's −s_j and f_j = 0; a
// surface force's −s_j (SurfaceMultiplier) and μ f_z − ||f_xy||.
void ActiveSetPolish::addCones(const ActiveSetGuess& guess, bool factor) noexcept {
  VectorXd& F = residual_vector_;
  const VectorXd& u = unknowns_vector_;
  const JacobianWriter J{jacobian_, factor};
  for (size_t j = 0; j < force_unknown_.size(); ++j) {
    const int k = force_unknown_[j];
    if (k < 0) continue;
    const ForceBlock& force = program_->forces()[j];
    const int o = force.offset;
    const double mu = force.friction;
    const Vector3d f = u.segment<3>(o);
    if (guess.force[j] == ConeGuess::unloaded) {
      for (int a = 0; a < 3; ++a) {
        F[o + a] -= u[k + a];
        J.set(o + a, k + a, -1.0);
        J.set(k + a, o + a, 1.0);
        F[k + a] = f[a];
      }
      continue;
    }
    const Vector3d normal = surfaceNormal(f, mu);
    if (settings_.surface_multiplier == SurfaceMultiplier::per_force) {
      // s_j = γ (−f_x, −f_y, μ² f_z): bilinear in (γ, f).
      const double gamma = u[k];
      F.segment<3>(o) += gamma * Vector3d(f.x(), f.y(), -mu * mu * f.z());
      J.add(o, o, gamma);
      J.add(o + 1, o + 1, gamma);
      J.add(o + 2, o + 2, -gamma * mu * mu);
      J.set(o, k, f.x());
      J.set(o + 1, k, f.y());
      J.set(o + 2, k, -mu * mu * f.z());
    } else {
      // s_j = π n; ∂(−π n)/∂f_xy = π (I − ûûᵀ) / ||f_xy||: the surface's curvature.
      const double pi = u[k];
      const double r = std::max(f.head<2>().norm(), kTiny);
      F.segment<3>(o) -= pi * normal;
      const Vector2d uh = f.head<2>() / r;
      const Eigen::Matrix2d curvature = pi * (Eigen::Matrix2d::Identity() - uh * uh.transpose()) / r;
      for (int a = 0; a < 2; ++a)
        for (int b = 0; b < 2; ++b) J.add(o + a, o + b, curvature(a, b));
      for (int a = 0; a < 3; ++a) J.set(o + a, k, -normal[a]);
    }
    for (int a = 0; a < 3; ++a) J.set(k, o + a, normal[a]);
    F[k] = mu * f.z() - f.head<2>().norm();
  }
}

// The unknowns in the program's units; multipliers of free constraints zero.
void ActiveSetPolish::exportResult(const ActiveSetGuess& guess, PolishPoint& out) const noexcept {
  const VectorXd& u = unknowns_vector_;
  const double F = scale_.force, dual = 1.0 / (scale_.objective * F);
  out.x = F * u.head(n_);
  out.wrench_dual = dual * u.segment<6>(n_);
  out.equality_dual = dual * u.segment(n_ + 6, m_ - 6);
  for (size_t l = 0; l < row_unknown_.size(); ++l)
    out.inequality_dual[l] = row_unknown_[l] >= 0 ? dual * u[row_unknown_[l]] : 0.0;
  out.cone_dual.setZero();
  for (size_t j = 0; j < force_unknown_.size(); ++j) {
    const int k = force_unknown_[j];
    if (k < 0) continue;
    if (guess.force[j] == ConeGuess::unloaded) {
      out.cone_dual.segment<3>(3 * j) = dual * u.segment<3>(k);
    } else {
      const ForceBlock& force = program_->forces()[j];
      out.cone_dual.segment<3>(3 * j) =
          dual * u[k] * surfaceMultiplierDirection(u.segment<3>(force.offset), force.friction);
    }
  }
}

}  // namespace forcedist
