#pragma once
// Jordan algebra of the 3-D second-order cone Q = {(t, u) : t ≥ ||u||} and its
// Nesterov–Todd scaling (Vandenberghe, "The CVXOPT linear and quadratic cone
// program solvers", §4). A friction cone ||(fx, fy)|| ≤ μ fz is Q after the
// linear map D f = (μ fz, fx, fy). Everything is fixed-size and inline.
#include <algorithm>
#include <cmath>
#include <limits>

#include "forcedist/types.hpp"

namespace forcedist::plugins::soc {

/// sqrt(t² − ||u||²), computed as sqrt((t − ||u||)(t + ||u||)) to keep digits
/// near the boundary; 0 outside the interior.
inline double lorentzNorm(const Vector3d& v) {
  using L = long double;
  const L r = std::sqrt(L(v[1]) * v[1] + L(v[2]) * v[2]);
  const L d = (L(v[0]) - r) * (L(v[0]) + r);
  return d > 0 ? double(std::sqrt(d)) : 0.0;
}

/// a ∘ b = (aᵀb, a0 b1 + b0 a1).
inline Vector3d product(const Vector3d& a, const Vector3d& b) {
  Vector3d out;
  out[0] = a.dot(b);
  out.tail<2>() = a[0] * b.tail<2>() + b[0] * a.tail<2>();
  return out;
}

/// u with λ ∘ u = r (λ in the interior).
inline Vector3d divide(const Vector3d& lambda, const Vector3d& r) {
  using L = long double;
  const L norm1 = std::sqrt(L(lambda[1]) * lambda[1] + L(lambda[2]) * lambda[2]);
  const L det = (L(lambda[0]) - norm1) * (L(lambda[0]) + norm1);
  const L u0 = (L(lambda[0]) * r[0] - (L(lambda[1]) * r[1] + L(lambda[2]) * r[2])) / det;
  return Vector3d(double(u0), double((r[1] - u0 * lambda[1]) / lambda[0]),
                  double((r[2] - u0 * lambda[2]) / lambda[0]));
}

/// Largest α ≥ 0 with s + α d ∈ Q, for s in the interior (∞ when unbounded).
/// Maps s to the identity by a hyperbolic rotation, where the test is 1 + αρ0 ≥ α||ρ1||.
inline double maxStep(const Vector3d& s, const Vector3d& d) {
  using L = long double;
  const L r = std::sqrt(L(s[1]) * s[1] + L(s[2]) * s[2]);
  const L det = (L(s[0]) - r) * (L(s[0]) + r);
  if (!(det > 0)) return 0.0;
  const L n = std::sqrt(det);
  const L sb[3] = {s[0] / n, s[1] / n, s[2] / n}, dh[3] = {d[0] / n, d[1] / n, d[2] / n};
  const L rho0 = sb[0] * dh[0] - sb[1] * dh[1] - sb[2] * dh[2];
  const L k = (rho0 + dh[0]) / (sb[0] + 1);
  const L rho1 = std::sqrt((dh[1] - sb[1] * k) * (dh[1] - sb[1] * k) + (dh[2] - sb[2] * k) * (dh[2] - sb[2] * k));
  const L rate = rho1 - rho0;
  return rate > 0 ? double(1 / rate) : std::numeric_limits<double>::infinity();
}

/// The NT scaling W of a pair (s, z) in the interior: W z = W⁻¹ s = λ, W
/// symmetric. With w̄ = (a, q) the scaling point (w̄ᵀJw̄ = 1, J = diag(1, −1, −1)),
/// W = η [a qᵀ; q I + qqᵀ/(1 + a)] is the Lorentz boost by w̄, and
/// W² = η² (2w̄w̄ᵀ − J), W⁻² = (2Jw̄w̄ᵀJ − J)/η².
struct Scaling {
  Matrix3d W, W_inv, W_inv2;  ///< W, W⁻¹, W⁻²
  Vector3d lambda;
};

inline bool computeScaling(const Vector3d& s, const Vector3d& z, Scaling& out) {
  using L = long double;
  auto jnorm = [](const Vector3d& v) -> L {
    const L r = std::sqrt(L(v[1]) * v[1] + L(v[2]) * v[2]);
    const L d = (L(v[0]) - r) * (L(v[0]) + r);
    return d > 0 ? std::sqrt(d) : L(0);
  };
  const L ns = jnorm(s), nz = jnorm(z);
  if (!(ns > 0) || !(nz > 0)) return false;
  L sb[3], zb[3];
  for (int i = 0; i < 3; ++i) { sb[i] = s[i] / ns; zb[i] = z[i] / nz; }
  const L gamma = std::sqrt(0.5L * (1.0L + sb[0] * zb[0] + sb[1] * zb[1] + sb[2] * zb[2]));
  const L a = (sb[0] + zb[0]) / (2.0L * gamma);
  const L q1 = (sb[1] - zb[1]) / (2.0L * gamma), q2 = (sb[2] - zb[2]) / (2.0L * gamma);
  const L eta = std::sqrt(ns / nz);
  const L b11 = 1 + q1 * q1 / (1 + a), b12 = q1 * q2 / (1 + a), b22 = 1 + q2 * q2 / (1 + a);
  out.W << double(a), double(q1), double(q2), double(q1), double(b11), double(b12), double(q2), double(b12), double(b22);
  out.W_inv << double(a), double(-q1), double(-q2), double(-q1), double(b11), double(b12), double(-q2), double(b12), double(b22);
  const L v[3] = {a, -q1, -q2};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out.W_inv2(i, j) = double((2 * v[i] * v[j] + (i == j ? (i == 0 ? -1 : 1) : 0)) / (eta * eta));
  // λ = W z in extended precision too.
  const L lz0 = eta * (a * z[0] + q1 * z[1] + q2 * z[2]);
  const L lz1 = eta * (q1 * z[0] + b11 * z[1] + b12 * z[2]);
  const L lz2 = eta * (q2 * z[0] + b12 * z[1] + b22 * z[2]);
  out.W *= double(eta);
  out.W_inv /= double(eta);
  out.lambda = Vector3d(double(lz0), double(lz1), double(lz2));
  return std::isfinite(out.W_inv2.sum()) && std::isfinite(out.lambda.sum());
}

/// λ_min(λ)² for the NT-scaled point λ of (s, z), without forming W: from
/// λᵀλ = sᵀz and λᵀJλ = ||s||_J ||z||_J. Equals μ on the central path; a
/// small value means the pair is close to losing interiority.
inline double scaledMinEigenvalueSquared(const Vector3d& s, const Vector3d& z) {
  const double det = lorentzNorm(s) * lorentzNorm(z);
  const double sz = s.dot(z);
  const double sum = std::sqrt(0.5 * (sz + det)) + std::sqrt(std::max(0.0, 0.5 * (sz - det)));
  if (!(sum > 0)) return 0.0;
  const double lambda_min = det / sum;
  return lambda_min * lambda_min;
}

/// Moves v into the interior so that t − ||u|| ≥ margin (for a warm start).
inline void pushInside(Vector3d& v, double margin) {
  v[0] = std::max(v[0], v.tail<2>().norm() + margin);
}

}  // namespace forcedist::plugins::soc
