#include "forcedist/solver.hpp"

#include "forcedist/certificates.hpp"
#include "forcedist/robot_binding.hpp"

#include <chrono>

namespace forcedist {

Status solveInstance(const Program& program, Solver& solver, Solution& solution) noexcept {
  solution.has_certificate = false;
  solution.reason = "";
  const bool bound = solver.program() == &program;
  if (!bound || !program.instanceIsValid()) {
    solution.status = Status::invalid_input;
    solution.reason = bound ? "NaN or Inf in the wrench or a pose, or a rotation that is not orthonormal"
                            : "the solver is set up for another program (or none)";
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
  computeContactResults(program, solution);
  computeJointTorques(program, solution);
  if (solution.status == Status::infeasible && solution.has_certificate)
    solution.reason = infeasibilityCause(program, solution.certificate);
  return solution.status;
}

}  // namespace forcedist
