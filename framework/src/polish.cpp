#include "forcedist/polish.hpp"

#include <Eigen/LU>
#include <cmath>

namespace forcedist {
namespace {

enum class ForceState { interior, surface, apex };

double rowValue(const LinearRow& row, const VectorXd& x) {
  double v = 0;
  for (size_t k = 0; k < row.indices.size(); ++k) v += row.coefficients[k] * x[row.indices[k]];
  return v;
}

}  // namespace

bool polishSolution(const Program& program, Solution& s, double force_scale, double tol,
                    int max_steps) {
  const int n = program.numVariables();
  const double eps = tol * std::max(1.0, force_scale);
  VectorXd x = s.x;

  std::vector<ForceState> state(program.numForces());
  int apex = 0, surface = 0;
  for (int j = 0; j < program.numForces(); ++j) {
    const ForceBlock& force = program.forces()[j];
    const Vector3d f = x.segment<3>(force.offset);
    if (f.norm() <= eps) state[j] = ForceState::apex, ++apex;
    else if (force.friction * f.z() - f.head<2>().norm() <= eps) state[j] = ForceState::surface, ++surface;
    else state[j] = ForceState::interior;
  }
  const auto& eqs = program.equalities();
  const auto& ineqs = program.inequalities();
  std::vector<int> active;
  for (size_t k = 0; k < ineqs.size(); ++k)
    if (ineqs[k].rhs - rowValue(ineqs[k], x) <= eps) active.push_back(static_cast<int>(k));

  const int ne = static_cast<int>(eqs.size()), na = static_cast<int>(active.size());
  const int m = 6 + ne + na + 3 * apex + surface;
  if (m > n + 6 + ne + na) return false;

  Program::Workspace ws = program.makeWorkspace();
  VectorXd gradient(n);
  MatrixXd hessian(n, n);
  MatrixXd K(n + m, n + m);
  VectorXd rhs(n + m), pi = VectorXd::Zero(m);
  // Constraint rows in order: wrench, equalities, active inequalities, apex forces, surface forces.
  auto build = [&](MatrixXd& J, VectorXd& c) {
    J.setZero(m, n);
    c.setZero(m);
    J.block(0, 0, 6, n) = program.wrenchMap();
    c.head<6>() = program.wrenchMap() * x - program.wrenchTarget();
    int r = 6;
    for (const LinearRow& row : eqs) {
      for (size_t k = 0; k < row.indices.size(); ++k) J(r, row.indices[k]) += row.coefficients[k];
      c[r++] = rowValue(row, x) - row.rhs;
    }
    for (int a : active) {
      const LinearRow& row = ineqs[a];
      for (size_t k = 0; k < row.indices.size(); ++k) J(r, row.indices[k]) += row.coefficients[k];
      c[r++] = rowValue(row, x) - row.rhs;
    }
    for (int j = 0; j < program.numForces(); ++j) {
      if (state[j] != ForceState::apex) continue;
      const int o = program.forces()[j].offset;
      for (int a = 0; a < 3; ++a) J(r, o + a) = 1.0, c[r++] = x[o + a];
    }
    for (int j = 0; j < program.numForces(); ++j) {
      if (state[j] != ForceState::surface) continue;
      const ForceBlock& force = program.forces()[j];
      const Vector3d f = x.segment<3>(force.offset);
      const double t = f.head<2>().norm();
      J(r, force.offset) = -f.x() / t;
      J(r, force.offset + 1) = -f.y() / t;
      J(r, force.offset + 2) = force.friction;
      c[r++] = force.friction * f.z() - t;
    }
  };

  MatrixXd J;
  VectorXd c;
  bool converged = false;
  for (int step = 0; step < max_steps; ++step) {
    double phi = 0;
    if (!program.evalObjective(x, ws, phi, &gradient, &hessian)) return false;
    build(J, c);
    // Curvature of the surface constraints, weighted by their multipliers:
    // ∇²(μ fz − ||u||) = −(I − ûûᵀ)/||u|| on (fx, fy).
    int r = 6 + ne + na + 3 * apex;
    for (int j = 0; j < program.numForces(); ++j) {
      if (state[j] != ForceState::surface) continue;
      const int o = program.forces()[j].offset;
      const Vector2d u = x.segment<2>(o);
      const double t = u.norm();
      const Vector2d uh = u / t;
      hessian.block<2, 2>(o, o) += pi[r++] * (-(Eigen::Matrix2d::Identity() - uh * uh.transpose()) / t);
    }
    const VectorXd grad_lagrangian = gradient + J.transpose() * pi;
    const double scale = std::max(1.0, gradient.cwiseAbs().maxCoeff());
    if (step > 0 && grad_lagrangian.cwiseAbs().maxCoeff() <= 1e-13 * scale &&
        c.cwiseAbs().maxCoeff() <= 1e-13 * std::max(1.0, force_scale)) {
      converged = true;
      break;
    }
    K.setZero();
    K.topLeftCorner(n, n) = hessian;
    K.topRightCorner(n, m) = J.transpose();
    K.bottomLeftCorner(m, n) = J;
    rhs.head(n) = -grad_lagrangian;
    rhs.tail(m) = -c;
    // Tiny primal regularisation: the objective may be flat along internal forces.
    K.topLeftCorner(n, n).diagonal().array() += 1e-12 * std::max(1.0, hessian.cwiseAbs().maxCoeff());
    const Eigen::FullPivLU<MatrixXd> lu(K);
    const VectorXd delta = lu.solve(rhs);
    if (!delta.allFinite()) return false;
    x += delta.head(n);
    pi += delta.tail(m);
  }
  if (!converged) {
    // Accept the last Newton iterate if it solves the system to working precision.
    double phi = 0;
    if (!program.evalObjective(x, ws, phi, &gradient, nullptr)) return false;
    build(J, c);
    const double scale = std::max(1.0, gradient.cwiseAbs().maxCoeff());
    if ((gradient + J.transpose() * pi).cwiseAbs().maxCoeff() > 1e-10 * scale) return false;
  }

  // Map the equality multipliers back to the convex program's duals.
  s.x = x;
  s.wrench_dual = pi.head<6>();
  for (int k = 0; k < ne; ++k) s.equality_dual[k] = pi[6 + k];
  s.inequality_dual.setZero();
  for (int k = 0; k < na; ++k) s.inequality_dual[active[k]] = pi[6 + ne + k];
  s.cone_dual.setZero();
  int r = 6 + ne + na;
  for (int j = 0; j < program.numForces(); ++j)
    if (state[j] == ForceState::apex) {
      s.cone_dual.segment<3>(3 * j) = -pi.segment<3>(r);  // L = φ + πᵀf ⇒ s = −π
      r += 3;
    }
  for (int j = 0; j < program.numForces(); ++j)
    if (state[j] == ForceState::surface) {
      const ForceBlock& force = program.forces()[j];
      const Vector2d u = x.segment<2>(force.offset).normalized();
      const double lambda = -pi[r++];  // L = φ + π c with c = μ fz − ||u|| ≥ 0 ⇒ λ = −π
      s.cone_dual.segment<3>(3 * j) = lambda * Vector3d(-u.x(), -u.y(), force.friction);
    }
  return true;
}

}  // namespace forcedist
