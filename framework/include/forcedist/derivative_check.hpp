#pragma once
// Public helper for term authors: compare a term's derivatives with central
// finite differences of its own value and gradient.
#include "forcedist/objective_term.hpp"

namespace forcedist {

struct DerivativeReport {
  bool evaluated = false;        ///< eval() succeeded at x and around it
  bool outputs_written = false;  ///< no NaN left where the outputs were pre-filled with NaN
  double gradient_error = 0;     ///< max |g − g_fd| / max(1, |g|∞)
  double hessian_error = 0;      ///< max |H − H_fd| / max(1, |H|∞)
  double asymmetry = 0;          ///< max |H − Hᵀ| / max(1, |H|∞)
  double min_eigenvalue = 0;     ///< of (H + Hᵀ)/2, relative to max(1, |H|∞)
};

/// `step` is relative to max(1, |x|∞). `workspace`: the binding's, refreshed
/// for the instance to check at (Program::refreshWorkspace); without one, a
/// fresh workspace from makeWorkspace() is used.
DerivativeReport checkDerivatives(const TermBinding& term, const VectorXd& x, double step = 1e-5,
                                  TermWorkspace* workspace = nullptr);
/// With a step per coordinate (absolute): for variables of different units,
/// where one step cannot suit all (a CoP in metres beside forces in newtons).
DerivativeReport checkDerivatives(const TermBinding& term, const VectorXd& x, const VectorXd& steps,
                                  TermWorkspace* workspace = nullptr);

}  // namespace forcedist
