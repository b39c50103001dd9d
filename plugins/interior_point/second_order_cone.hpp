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

/// The cone functions read 3-vectors in place (a segment of a long vector is
/// not copied: a copy's 16 + 8-byte stores then read back as 8 + 16 bytes
/// defeat the CPU's store forwarding, measured at 9 % of a solve in maxStep).
using Vec3 = Eigen::Ref<const Vector3d>;

/// sqrt(t² − ||u||²), computed as sqrt((t − ||u||)(t + ||u||)) to keep digits
/// near the boundary; 0 outside the interior.
inline double lorentzNorm(const Vec3& v) {
  const double r = v.tail<2>().norm();
  const double d = (v[0] - r) * (v[0] + r);
  return d > 0 ? std::sqrt(d) : 0.0;
}

/// a ∘ b = (aᵀb, a0 b1 + b0 a1).
inline Vector3d product(const Vec3& a, const Vec3& b) {
  Vector3d out;
  out[0] = a.dot(b);
  out.tail<2>() = a[0] * b.tail<2>() + b[0] * a.tail<2>();
  return out;
}

/// u with λ ∘ u = r (λ in the interior).
inline Vector3d divide(const Vec3& lambda, const Vec3& r) {
  using L = long double;
  const L norm1 = std::sqrt(L(lambda[1]) * lambda[1] + L(lambda[2]) * lambda[2]);
  const L det = (L(lambda[0]) - norm1) * (L(lambda[0]) + norm1);
  const L u0 = (L(lambda[0]) * r[0] - (L(lambda[1]) * r[1] + L(lambda[2]) * r[2])) / det;
  return Vector3d(double(u0), double((r[1] - u0 * lambda[1]) / lambda[0]),
                  double((r[2] - u0 * lambda[2]) / lambda[0]));
}

/// 1/α for the largest α ≥ 0 with s + α d ∈ Q (≤ 0: any α), given
/// c = sᵀJs > 0 computed once per iterate (see maxStep).
inline double boundaryRate(const Vec3& s, double c, const Vec3& d) {
  const double a = d[0] * d[0] - d.tail<2>().squaredNorm();
  const double b = s[0] * d[0] - s.tail<2>().dot(d.tail<2>());
  const double root = std::sqrt(std::max(0.0, b * b - a * c));
  return b > 0 ? -a / (b + root) : (root - b) / c;
}

/// max(rate, boundaryRate(s, c, d)), with the square root and the division
/// only when the cone's rate can exceed `rate` (rate > 0): the rate is the larger
/// root of q(β) = a + 2bβ + cβ² (c > 0), which exceeds `rate` only if
/// q(rate) < 0 or `rate` lies left of the vertex −b/c. Most cones do not bind.
inline double maxBoundaryRate(double rate, const Vec3& s, double c, const Vec3& d) {
  const double a = d[0] * d[0] - d.tail<2>().squaredNorm();
  const double b = s[0] * d[0] - s.tail<2>().dot(d.tail<2>());
  if (a + rate * (2 * b + c * rate) >= 0 && rate * c >= -b) return rate;
  const double root = std::sqrt(std::max(0.0, b * b - a * c));
  return std::max(rate, b > 0 ? -a / (b + root) : (root - b) / c);
}

/// Largest α ≥ 0 with s + α d ∈ Q, for s in the interior (∞ when unbounded).
/// With a = dᵀJd, b = sᵀJd, c = sᵀJs > 0, the boundary is a + 2bβ + cβ² = 0 in
/// β = 1/α, and 1/α_max is its larger root (b² ≥ ac inside the cone); the
/// root is taken in the form that does not cancel.
inline double maxStep(const Vec3& s, const Vec3& d) {
  const double r = s.tail<2>().norm();
  const double c = (s[0] - r) * (s[0] + r);
  if (!(c > 0)) return 0.0;
  const double rate = boundaryRate(s, c, d);
  return rate > 0 ? 1.0 / rate : std::numeric_limits<double>::infinity();
}

/// The NT scaling W of a pair (s, z) in the interior: W z = W⁻¹ s = λ, W
/// symmetric. With w̄ = (a, q) the scaling point (w̄ᵀJw̄ = 1, J = diag(1, −1, −1)),
/// W = η [a qᵀ; q I + qqᵀ/(1 + a)] is the Lorentz boost by w̄, and
/// W² = η² (2w̄w̄ᵀ − J), W⁻² = (2Jw̄w̄ᵀJ − J)/η².
struct Scaling {
  Matrix3d W, W_inv, W_inv2;  ///< W, W⁻¹, W⁻²
  Vector3d lambda;
};

inline bool computeScaling(const Vec3& s, const Vec3& z, double ns, double nz, Scaling& out) {
  if (!(ns > 0) || !(nz > 0)) return false;
  const Vector3d sb = s / ns, zb = z / nz;
  const double gamma = std::sqrt(0.5 * (1.0 + sb.dot(zb)));
  const double a = (sb[0] + zb[0]) / (2.0 * gamma);
  const double q1 = (sb[1] - zb[1]) / (2.0 * gamma), q2 = (sb[2] - zb[2]) / (2.0 * gamma);
  const double eta = std::sqrt(ns / nz);
  // The entries from scalars, each matrix written once: a matrix written in
  // pieces and read back at once stalls store forwarding.
  const double b11 = 1.0 + q1 * q1 / (1.0 + a), b12 = q1 * q2 / (1.0 + a), b22 = 1.0 + q2 * q2 / (1.0 + a);
  const double l0 = a * z[0] + q1 * z[1] + q2 * z[2];
  const double l1 = q1 * z[0] + b11 * z[1] + b12 * z[2];
  const double l2 = q2 * z[0] + b12 * z[1] + b22 * z[2];
  out.lambda = Vector3d(eta * l0, eta * l1, eta * l2);
  out.W << eta * a, eta * q1, eta * q2, eta * q1, eta * b11, eta * b12, eta * q2, eta * b12, eta * b22;
  out.W_inv << a / eta, -q1 / eta, -q2 / eta, -q1 / eta, b11 / eta, b12 / eta, -q2 / eta, b12 / eta, b22 / eta;
  // W⁻² = (2 v vᵀ − J)/η² with v = J w̄ = (a, −q1, −q2).
  const double e2 = eta * eta;
  const double v0 = a, v1 = -q1, v2 = -q2;
  out.W_inv2 << (2.0 * v0 * v0 - 1.0) / e2, 2.0 * v0 * v1 / e2, 2.0 * v0 * v2 / e2,  //
      2.0 * v1 * v0 / e2, (2.0 * v1 * v1 + 1.0) / e2, 2.0 * v1 * v2 / e2,            //
      2.0 * v2 * v0 / e2, 2.0 * v2 * v1 / e2, (2.0 * v2 * v2 + 1.0) / e2;
  return std::isfinite(out.W_inv2.sum()) && std::isfinite(out.lambda.sum());
}

inline bool computeScaling(const Vec3& s, const Vec3& z, Scaling& out) {
  return computeScaling(s, z, lorentzNorm(s), lorentzNorm(z), out);
}

/// λ_min(λ)² for the NT-scaled point λ of (s, z), without forming W: from
/// λᵀλ = sᵀz and λᵀJλ = ||s||_J ||z||_J. Equals μ on the central path; a
/// small value means the pair is close to losing interiority. With
/// d² = ||s||_J² ||z||_J², λ_min² = d² / (sᵀz + sqrt((sᵀz)² − d²)): three
/// square roots (this runs per cone per backtracking step).
inline double scaledMinEigenvalueSquared(const Vec3& s, const Vec3& z) {
  const double rs = s.tail<2>().norm(), rz = z.tail<2>().norm();
  const double cs = (s[0] - rs) * (s[0] + rs), cz = (z[0] - rz) * (z[0] + rz);
  if (!(cs > 0) || !(cz > 0)) return 0.0;
  const double det2 = cs * cz;
  const double sz = s.dot(z);
  const double denominator = sz + std::sqrt(std::max(0.0, sz * sz - det2));
  return denominator > 0 ? det2 / denominator : 0.0;
}

/// Moves v into the interior so that t − ||u|| ≥ margin (for a warm start).
inline void pushInside(Vector3d& v, double margin) {
  v[0] = std::max(v[0], v.tail<2>().norm() + margin);
}

}  // namespace forcedist::plugins::soc
