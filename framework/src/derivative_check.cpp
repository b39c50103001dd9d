#include "forcedist/derivative_check.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

namespace forcedist {

DerivativeReport checkDerivatives(const TermBinding& term, const VectorXd& x, double step, TermWorkspace* workspace) {
  return checkDerivatives(term, x, VectorXd::Constant(x.size(), step * std::max(1.0, x.cwiseAbs().maxCoeff())),
                          workspace);
}

DerivativeReport checkDerivatives(const TermBinding& term, const VectorXd& x, const VectorXd& steps,
                                  TermWorkspace* workspace) {
  DerivativeReport report;
  std::unique_ptr<TermWorkspace> fresh;
  if (!workspace) {
    fresh = term.makeWorkspace();
    workspace = fresh.get();
  }
  const Eigen::Index n = x.size();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  VectorXd g = VectorXd::Constant(n, nan);
  TermHessian blocks = term.makeHessian();
  blocks.setConstant(nan);
  double value = nan;
  if (!term.eval(x, value, &g, &blocks, workspace)) return report;
  report.outputs_written = std::isfinite(value) && g.allFinite() && blocks.allFinite();
  if (!report.outputs_written) return report;
  const MatrixXd H = blocks.toDense();

  VectorXd g_fd(n), gp(n), gm(n);
  MatrixXd H_fd(n, n);
  TermHessian scratch = term.makeHessian();
  for (Eigen::Index i = 0; i < n; ++i) {
    const double h = steps[i];
    VectorXd xp = x, xm = x;
    xp[i] += h;
    xm[i] -= h;
    double fp = 0, fm = 0;
    if (!term.eval(xp, fp, &gp, &scratch, workspace) || !term.eval(xm, fm, &gm, &scratch, workspace)) return report;
    g_fd[i] = (fp - fm) / (2 * h);
    H_fd.col(i) = (gp - gm) / (2 * h);
  }
  report.evaluated = true;
  const double g_scale = std::max(1.0, g.cwiseAbs().maxCoeff());
  const double h_scale = std::max(1.0, H.cwiseAbs().maxCoeff());
  report.gradient_error = (g - g_fd).cwiseAbs().maxCoeff() / g_scale;
  report.hessian_error = (H - H_fd).cwiseAbs().maxCoeff() / h_scale;
  report.asymmetry = (H - H.transpose()).cwiseAbs().maxCoeff() / h_scale;
  const MatrixXd sym = 0.5 * (H + H.transpose());
  report.min_eigenvalue = Eigen::SelfAdjointEigenSolver<MatrixXd>(sym).eigenvalues().minCoeff() / h_scale;
  return report;
}

}  // namespace forcedist
