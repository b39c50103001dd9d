#pragma once
// The interior-point method's vectors: a primal-dual point (or a step of one)
// and the right-hand sides of its Newton system, sized once at setup.
#include "forcedist/types.hpp"

namespace forcedist::plugins::interior_point {

/// Right-hand sides of the Newton system: r_x = ∇φ + Aᵀy + Gᵀz, r_y = A x − b,
/// r_lin / r_cone = G x + s − h, and the complementarity targets c (λ ∘ (W⁻¹ds + W dz) = −c).
struct Residuals {
  VectorXd x, y, lin, cone, c_lin, c_cone;
  void resize(int n, int m, int num_lin, int num_cones) {
    x = VectorXd::Zero(n);
    y = VectorXd::Zero(m);
    lin = c_lin = VectorXd::Zero(num_lin);
    cone = c_cone = VectorXd::Zero(3 * num_cones);
  }
};

/// A primal-dual point (x, y, s, z) or a step of one.
struct PrimalDual {
  VectorXd x, y, z_lin, s_lin, z_cone, s_cone;
  void resize(int n, int m, int num_lin, int num_cones) {
    x = VectorXd::Zero(n);
    y = VectorXd::Zero(m);
    z_lin = s_lin = VectorXd::Zero(num_lin);
    z_cone = s_cone = VectorXd::Zero(3 * num_cones);
  }
  void setZero() {
    x.setZero();
    y.setZero();
    z_lin.setZero();
    s_lin.setZero();
    z_cone.setZero();
    s_cone.setZero();
  }
};

/// to = from with primal parts (x, s) times `primal` and dual parts (y, z) times `dual`.
inline void rescale(const PrimalDual& from, double primal, double dual, PrimalDual& to) {
  to.x = primal * from.x;
  to.s_lin = primal * from.s_lin;
  to.s_cone = primal * from.s_cone;
  to.y = dual * from.y;
  to.z_lin = dual * from.z_lin;
  to.z_cone = dual * from.z_cone;
}

}  // namespace forcedist::plugins::interior_point
