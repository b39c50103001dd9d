#include "forcedist/certificate_search.hpp"

#include <cmath>

#include "forcedist/certificates.hpp"

namespace forcedist {

CertificateSearchResult searchCertificate(const Program& program, int max_steps) noexcept {
  CertificateSearchResult result;
  if (program.hasWrenchSlack() || program.contacts().empty()) return result;
  constexpr int n = 6;
  // z = (y_f, L y_m): a unit of z moves the margin by about F in every direction.
  const double lever = program.lever(), threshold = kCertificateMargin * program.forceScale();
  Vector6d unscale;
  unscale << 1, 1, 1, 1 / lever, 1 / lever, 1 / lever;
  // The ellipsoid {z' : (z' − z)ᵀ P⁻¹ (z' − z) ≤ 1}, first the unit ball.
  Vector6d z = Vector6d::Zero(), supergradient, a;
  Matrix6d P = Matrix6d::Identity();
  for (int step = 0; step < max_steps; ++step) {
    result.steps = step + 1;
    const double norm = z.norm();
    if (norm > 1) {
      a = z / norm;  // outside the ball: keep the side towards it
    } else {
      const Vector6d y = unscale.cwiseProduct(z);
      const double margin = infeasibilityMargin(program, y, supergradient);
      if (margin > threshold * y.norm()) {
        const Vector6d unit = y.normalized();
        const double unit_margin = infeasibilityMargin(program, unit);
        if (unit_margin > threshold) {  // (else rounding in the normalisation: go on)
          result.found = true;
          result.certificate = unit;
          result.margin = unit_margin;
          return result;
        }
      }
      // Keep the half where the margin can be larger (or become finite).
      a = -unscale.cwiseProduct(supergradient);
    }
    const Vector6d Pa = P * a;
    const double width = std::sqrt(a.dot(Pa));
    if (!(width > 0) || !std::isfinite(width)) break;  // collapsed, or a supergradient of zero: nothing to cut
    const Vector6d b = Pa / width;
    z -= b / (n + 1);
    P = (double(n * n) / (n * n - 1)) * (P - (2.0 / (n + 1)) * b * b.transpose());
    P = 0.5 * (P + P.transpose());
  }
  return result;
}

}  // namespace forcedist
