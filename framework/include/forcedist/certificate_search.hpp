#pragma once
// The infeasibility-certificate search every solver shares. A wrench w is out
// of reach of the contacts exactly when some direction y has a positive
// margin m(y) = inf over admissible forces f of yᵀ(A f − w)
// (infeasibilityMargin, in closed form). m is concave and positively
// homogeneous in y, so the search is a convex problem in six unknowns,
// whatever the number of contacts: maximise m over the unit ball. It is
// solved by the ellipsoid method, in units where forces count in the
// instance's force scale F and moments in F × lever (so the ball is round
// for any load or moment arm), and it stops at the first y whose margin
// proves the wrench infeasible. solveInstance runs it when a solver ends
// without an answer or a certificate, so that no solver's own
// least-violation search decides whether an infeasible row is proven.
#include "forcedist/program.hpp"

namespace forcedist {

/// Ellipsoid steps at most (each one pass over the force points, about
/// 0.1–3 µs): in six dimensions they shrink the ball's mean radius about
/// e^(−1000/84) ≈ 7e-6 times, and they bound what a row no solver answered
/// and that is not infeasible costs on top of its solve (docs/formulation.md,
/// "Certificates", gives the measured figures).
constexpr int kCertificateSearchSteps = 1000;
/// A margin above this, relative to the force scale F, is taken as a proof
/// (the margin is exact up to rounding in the wrench map).
constexpr double kCertificateMargin = 1e-9;

struct CertificateSearchResult {
  bool found = false;
  Vector6d certificate = Vector6d::Zero();  ///< unit length, force rows then moment rows about momentPoint()
  double margin = 0;                        ///< infeasibilityMargin(certificate), N
  int steps = 0;
};

/// Searches for a certificate of the program's current instance. A program
/// with a wrench slack has none (every wrench is reachable). Real-time path:
/// no allocation, at most kCertificateSearchSteps steps.
CertificateSearchResult searchCertificate(const Program& program, int max_steps = kCertificateSearchSteps) noexcept;

}  // namespace forcedist
