#pragma once
// Which constraints a near-optimal point holds with equality: forces at their
// cone's apex or on its surface, inequality rows that are tight. The guess the
// active-set polish starts from (polish.cpp) and the one multipliers are
// recovered on (certificates.cpp: recoverMultipliers).
#include <vector>

#include "forcedist/program.hpp"

namespace forcedist::detail {

enum class ForceState { interior, surface, apex };

struct ActiveSet {
  std::vector<ForceState> force;  ///< per force (a friction pyramid's force is interior: its facets are rows)
  std::vector<bool> row;          ///< per inequality row: tight
};

inline double rowValue(const LinearRow& row, const VectorXd& x) {
  double v = 0;
  for (size_t k = 0; k < row.indices.size(); ++k) v += row.coefficients[k] * x[row.indices[k]];
  return v;
}

/// The active set x suggests: forces within eps of their apex or cone
/// surface (N), rows within eps of tight.
inline ActiveSet guessActiveSet(const Program& program, const VectorXd& x, double eps) {
  ActiveSet set;
  set.force.resize(static_cast<size_t>(program.numForces()));
  for (int j = 0; j < program.numForces(); ++j) {
    const ForceBlock& force = program.forces()[j];
    const Vector3d f = x.segment<3>(force.offset);
    if (!force.cone) set.force[j] = ForceState::interior;
    else if (f.norm() <= eps) set.force[j] = ForceState::apex;
    else if (force.friction * f.z() - f.head<2>().norm() <= eps) set.force[j] = ForceState::surface;
    else set.force[j] = ForceState::interior;
  }
  for (const LinearRow& row : program.inequalities()) set.row.push_back(row.rhs - rowValue(row, x) <= eps);
  return set;
}

}  // namespace forcedist::detail
