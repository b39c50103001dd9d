// The Newton system of one iteration: Nesterov–Todd scalings of the cones,
// the block system K_b = scaled Hessian + Σ D_jᵀ W_j⁻² D_j + Σ g_l (z_l/s_l) g_lᵀ
// (block_kkt.hpp factors it), and the direction for given right-hand sides.
#include <cmath>

#include "interior_point.hpp"

namespace forcedist::plugins::interior_point {

// The cones' NT scalings (identity at the cold start) and, per row, z/s and
// the reciprocals that the iteration's two or three directions and step
// lengths share.
bool InteriorPointSolver::computeScalings(bool identity_scaling, double identity_weight) {
  const double root_weight = std::sqrt(identity_weight);
  for (int j = 0; j < num_cones_; ++j) {
    soc::Scaling& sc = scaling_[j];
    if (identity_scaling) {
      sc.W = Matrix3d::Identity() / root_weight;
      sc.W_inv = Matrix3d::Identity() * root_weight;
      sc.W_inv2 = Matrix3d::Identity() * identity_weight;
      sc.lambda = Vector3d(1, 0, 0);
    } else {
      const auto s = it_.s_cone.segment<3>(3 * j), z = it_.z_cone.segment<3>(3 * j);
      const double ns = soc::lorentzNorm(s), nz = soc::lorentzNorm(z);
      jnorm2_s_[j] = ns * ns;
      jnorm2_z_[j] = nz * nz;
      if (!soc::computeScaling(s, z, ns, nz, sc)) return false;
    }
  }
  for (int l = 0; l < num_lin_; ++l) {
    const double s = identity_scaling ? 1.0 / root_weight : it_.s_lin[l],
                 z = identity_scaling ? root_weight : it_.z_lin[l];
    lambda_lin_[l] = identity_scaling ? 1.0 : std::sqrt(s * z);
    inv_s_lin_[l] = 1.0 / s;
    inv_z_lin_[l] = 1.0 / z;
    ratio_lin_[l] = z * inv_s_lin_[l];
  }
  return true;
}

// K_b assembled and factored, with the smallest regularisation that factors.
bool InteriorPointSolver::assembleAndFactor(bool identity_scaling, double identity_weight) {
  if (!computeScalings(identity_scaling, identity_weight)) return false;
  const double hessian_scale = model_->hasObjective() ? c_ * F_ * F_ : 0.0;
  for (double reg : tuning::kRegularizations) {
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
      const double sigma[3] = {1.0, 1.0, c.friction};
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
    if (kkt_.factor(reg, reg, model_->wrenchRowsRelaxed() ? 1.0 : 0.0)) return true;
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
    rhs_x_.segment<3>(c.offset) += applyDt(q, c.friction);  // −G_jᵀ q with G_j = −D_j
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
    d.z_cone.segment<3>(3 * j) = Vector3d(t.z() / c.friction, t.x(), t.y());  // D⁻ᵀ t
    d.s_cone.segment<3>(3 * j) = applyD(d.x.segment<3>(c.offset), c.friction) - r.cone.segment<3>(3 * j);
  }
}

// out = r_x + H̃ dx + Aᵀ dy + G_linᵀ dz_lin: the stationarity row of the
// Newton system without the cones' −Dᵀ dz.
void InteriorPointSolver::stationarityOf(const Residuals& r, const PrimalDual& d, VectorXd& out) {
  out = r.x;
  const double hessian_scale = model_->hasObjective() ? c_ * F_ * F_ : 0.0;
  for (int bi = 0; bi < kkt_.numBlocks(); ++bi) {
    BlockKkt::Block& b = kkt_.block(bi);
    const int nb = static_cast<int>(b.vars.size());
    for (int k = 0; k < nb; ++k) b.v[k] = d.x[b.vars[k]];
    auto t = block_scratch_.head(nb);          // H̃_b dx_b + A_bᵀ dy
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

}  // namespace forcedist::plugins::interior_point
