#include "forcedist/solver.hpp"

#include "forcedist/certificate_search.hpp"
#include "forcedist/certificates.hpp"
#include "forcedist/robot_binding.hpp"

#include <chrono>
#include <cmath>

namespace forcedist {

namespace {

/// The shared certificate search runs where a solver failed to answer and
/// gave no certificate, and where a solver that is not real-time ran out of
/// iterations; a real-time solver's max_iterations is its budget (a
/// controller's time slice) running out, which the search must not extend.
/// Only on Contact Vertices programs, whose admissible wrenches the
/// closed-form margin describes exactly (a surface contact's moments come
/// from its CoP variables, which the margin does not model).
bool searchesCertificate(const Program& program, const Solver& solver, const Solution& solution) {
  const Status s = solution.status;
  const bool failed = s == Status::numerical_error || (s == Status::infeasible && !solution.has_certificate);
  const bool out_of_iterations = s == Status::max_iterations && !solver.capabilities().real_time;
  return (failed || out_of_iterations) && !program.hasContactExtras() && !program.hasWrenchSlack();
}

}  // namespace

Status solveInstance(const Program& program, Solver& solver, Solution& solution) noexcept {
  solution.has_certificate = false;
  solution.reason = "";
  const bool bound = solver.program() == &program;
  const bool valid = bound && program.instanceIsValid();
  const bool in_range = valid && program.wrenchTarget().cwiseAbs().maxCoeff() <= kLargestWrench;
  if (!in_range) {
    solution.status = Status::invalid_input;
    solution.reason = !bound   ? "the solver is set up for another program (or none)"
                      : !valid ? "NaN or Inf in the wrench or a pose, or a rotation that is not orthonormal"
                               : "a wrench component beyond 1e30 N (N·m about the contacts' centroid): objectives "
                                 "square it, past what double precision holds";
    solution.x.setZero();
    solution.objective = 0;
    solution.iterations = 0;
    solution.solve_us = 0;
    computeContactResults(program, solution);
    computeJointTorques(program, solution);
    solution.wrench_residual = 0;
    return solution.status;
  }
  const auto start = std::chrono::steady_clock::now();
  solver.solve(solution);
  const auto stop = std::chrono::steady_clock::now();
  solution.solve_us = std::chrono::duration<double, std::micro>(stop - start).count();
  if (isFeasible(solution.status) && !(solution.x.allFinite() && std::isfinite(solution.objective))) {
    // A solved status promises forces: whatever a solver did, it never carries NaN.
    solution.status = Status::numerical_error;
    solution.reason = "the solver's answer is not finite";
  }
  if (searchesCertificate(program, solver, solution)) {
    const CertificateSearchResult found = searchCertificate(program);
    if (found.found) {
      solution.status = Status::infeasible;
      solution.certificate = found.certificate;
      solution.has_certificate = true;
      if (!solution.x.allFinite()) solution.x.setZero();
    }
  }
  computeContactResults(program, solution);
  computeJointTorques(program, solution);
  if (solution.status == Status::infeasible && solution.has_certificate)
    solution.reason = infeasibilityCause(program, solution.certificate);
  return solution.status;
}

}  // namespace forcedist
