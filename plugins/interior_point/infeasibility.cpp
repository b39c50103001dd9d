// Infeasibility: phase 1 minimises ½||A x − b||² over the cones and bounds,
// which is always feasible; at its optimum y = A x − b ≠ 0, and a y with a
// positive margin (certificates.hpp's infeasibilityMargin) proves that no
// admissible forces produce the wrench. Any attempt's y is tried as well: a
// breakdown on an infeasible problem leaves y large along the certificate.
#include "forcedist/certificates.hpp"
#include "interior_point.hpp"

namespace forcedist::plugins::interior_point {

bool InteriorPointSolver::certifiesInfeasibility(const Program& program, bool thorough) {
  const double norm = it_.y.head<6>().norm();
  if (!(norm > 0)) return false;
  certificate_ = it_.y.head<6>() / norm;
  // Positive margin is a proof; the threshold only absorbs rounding.
  if (infeasibilityMargin(program, certificate_) > tuning::kCertificateMargin * F_) return true;
  if (!thorough) return false;
  // y often converges to the boundary of the set of certificates (a shear
  // exactly at μ fz): tilt it slightly towards pushing on the contacts.
  for (double t : tuning::kCertificateTilts) {
    for (int c = -1; c < static_cast<int>(program.contacts().size()); ++c) {
      Vector6d push = Vector6d::Zero();
      for (int i = 0; i < static_cast<int>(program.contacts().size()); ++i)
        if (c < 0 || c == i) push.head<3>() += program.pose(i).rotation.col(2);
      if (!(push.norm() > 0)) continue;
      certificate_ = (it_.y.head<6>() / norm + t * push.normalized()).normalized();
      if (infeasibilityMargin(program, certificate_) > tuning::kCertificateMargin * F_) return true;
    }
  }
  return false;
}

}  // namespace forcedist::plugins::interior_point
