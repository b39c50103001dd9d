// The desired wrench as a soft target instead of a hard balance: the term
// declares the wrench slack s (the wrench rows become A x + s = w, s being
// what the contacts leave unmet) and penalises
//
//   force_weight ‖s_f‖² + moment_weight ‖s_m‖²,
//
// s_f the unmet force (world, N), s_m the unmet moment about the centroid of
// the contact origins (world, N·m; Program::momentPoint()). Balanced
// against the stack's other terms by its weight, it trades the wrench for
// their goals; it is also what the least_violation policy minimises.
#include "forcedist/objectives/builtins.hpp"

namespace forcedist::objectives {
namespace {

class WrenchTrackingBinding final : public TermBinding {
 public:
  WrenchTrackingBinding(const double (&weights)[2], int slack) : weights_{weights[0], weights[1]}, slack_(slack) {}
  bool isQuadratic() const override { return true; }
  void hessianPattern(HessianPattern& entries) const override {
    for (int k = 0; k < 6; ++k) entries.emplace_back(slack_ + k, slack_ + k);
  }

 protected:
  bool doEval(const VectorXd& x, double& value, VectorXd* gradient, TermHessian* hessian, TermWorkspace*) const override {
    value = 0;
    if (gradient) gradient->setZero();
    if (hessian) hessian->setZero();
    for (int k = 0; k < 6; ++k) {
      const double w = weights_[k / 3];
      const int i = slack_ + k;
      value += w * x[i] * x[i];
      if (gradient) (*gradient)[i] = 2 * w * x[i];
      if (hessian) (*hessian)(i, i) = 2 * w;
    }
    return true;
  }

 private:
  double weights_[2];
  int slack_;
};

class WrenchTracking final : public ObjectiveTerm {
 public:
  WrenchTracking(double force_weight, double moment_weight) : weights_{force_weight, moment_weight} {}

 protected:
  std::shared_ptr<TermBinding> doBind(TermBinder& binder) const override {
    return std::make_shared<WrenchTrackingBinding>(weights_, binder.addWrenchSlack("unmet"));
  }

 private:
  double weights_[2];
};

}  // namespace

TermPlugin wrenchTrackingPlugin() {
  TermPlugin plugin;
  plugin.name = "wrench_tracking";
  plugin.doc = "force_weight ‖unmet force‖² + moment_weight ‖unmet moment‖²: the desired wrench as a soft target "
               "(the wrench is then not balanced exactly; moment about the contacts' centroid)";
  // Both > 0: an unmet wrench that costs nothing would leave the slack unbounded.
  plugin.params = {positiveNumber("force_weight", 1.0, "weight of the unmet force squared, per N²"),
                   positiveNumber("moment_weight", 1.0, "weight of the unmet moment squared, per (N·m)²")};
  plugin.build = [](const Params& params) {
    return std::make_shared<WrenchTracking>(params.number("force_weight"), params.number("moment_weight"));
  };
  return plugin;
}

}  // namespace forcedist::objectives
