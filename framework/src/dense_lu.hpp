#pragma once
// Dense LU with partial pivoting, in place on the leading N × N block of a
// matrix sized once (the active-set polish's Newton system, active_set_polish.cpp): nothing is
// allocated, unlike Eigen's decompositions, which keep their own storage.
#include <cmath>
#include <utility>
#include <vector>

#include "forcedist/types.hpp"

namespace forcedist::detail {

/// M's leading N × N block becomes L (unit, below) and U; false when singular.
inline bool luInPlace(MatrixXd& M, int N, std::vector<int>& pivots) {
  for (int k = 0; k < N; ++k) {
    int p = k;
    for (int i = k + 1; i < N; ++i)
      if (std::abs(M(i, k)) > std::abs(M(p, k))) p = i;
    pivots[k] = p;
    if (!(std::abs(M(p, k)) > 0)) return false;
    if (p != k) M.row(p).head(N).swap(M.row(k).head(N));
    const double inv = 1.0 / M(k, k);
    for (int i = k + 1; i < N; ++i) M(i, k) *= inv;
    for (int j = k + 1; j < N; ++j) {
      const double a = M(k, j);
      if (a != 0.0)
        for (int i = k + 1; i < N; ++i) M(i, j) -= M(i, k) * a;
    }
  }
  return true;
}

/// b[0, N) ← (LU)⁻¹ P b[0, N) with the factors of luInPlace.
inline void luSolveInPlace(const MatrixXd& M, int N, const std::vector<int>& pivots, VectorXd& b) {
  for (int k = 0; k < N; ++k) std::swap(b[k], b[pivots[k]]);
  for (int k = 0; k < N; ++k)
    for (int i = k + 1; i < N; ++i) b[i] -= M(i, k) * b[k];
  for (int k = N - 1; k >= 0; --k) {
    b[k] /= M(k, k);
    for (int i = 0; i < k; ++i) b[i] -= M(i, k) * b[k];
  }
}

}  // namespace forcedist::detail
