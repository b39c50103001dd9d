#pragma once
// The program as the interior-point method sees it, fixed at setup: which
// forces have cones, the inequality rows in block-local positions, and the
// maps D f = (μ fz, fx, fy) that put a friction cone on the Lorentz cone.
#include <vector>

#include "forcedist/types.hpp"
#include "second_order_cone.hpp"

namespace forcedist::plugins::interior_point {

/// A linear inequality Σ coef x ≤ rhs in block-local positions.
struct InequalityRow {
  int block = 0;
  std::vector<int> positions;
  std::vector<double> coefficients;
};

/// The cone of one force that has one (ForceBlock::cone; a friction
/// pyramid's force has inequality rows instead).
struct ConeSlot {
  int force = 0;     ///< index into Program::forces()
  int offset = 0;    ///< index of fx in x
  int block = 0;
  int position = 0;  ///< index of fx inside the block
  double friction = 0;
};

/// One structural non-zero of a term's Hessian: where it goes in the blocks.
struct HessianEntry {
  int block, row, col, local;  ///< local: index of the entry in the term's TermHessian::data()
};

/// A whole block of a term's Hessian (TermHessian::Range) whose variables are
/// consecutive in one block of the Newton system: added as one square.
struct HessianSquare {
  int block, position, size, storage;  ///< storage: the range's TermHessian::Range::storage
};

/// Where a term's Hessian goes: its squares, and entry by entry whatever is not in one.
struct TermHessianMap {
  std::vector<HessianSquare> squares;
  std::vector<HessianEntry> entries;
};

/// g_l · v for row l of G, with v indexed globally (vars: the row's block's variables).
inline double rowTimes(const InequalityRow& row, const std::vector<int>& vars, const VectorXd& v) {
  double sum = 0;
  for (size_t k = 0; k < row.positions.size(); ++k) sum += row.coefficients[k] * v[vars[row.positions[k]]];
  return sum;
}

/// out += scale · g_lᵀ (row l of G scattered into the global vector out).
inline void addRowTimes(const InequalityRow& row, const std::vector<int>& vars, double scale, VectorXd& out) {
  for (size_t k = 0; k < row.positions.size(); ++k) out[vars[row.positions[k]]] += row.coefficients[k] * scale;
}

/// D f = (μ fz, fx, fy) and Dᵀ v = (v1, v2, μ v0), μ the force's friction.
inline Vector3d applyD(const soc::Vec3& f, double friction) { return Vector3d(friction * f.z(), f.x(), f.y()); }
inline Vector3d applyDt(const soc::Vec3& v, double friction) { return Vector3d(v[1], v[2], friction * v[0]); }

}  // namespace forcedist::plugins::interior_point
