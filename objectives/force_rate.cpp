// Σ ‖f − f_prev‖² over the chosen contacts' forces (contact frames, N²):
// the change from the previous instance's answer (Program::setPreviousAnswer,
// read through the binding's workspace;
// `forcedist solve`, the DDS node and Python set it after every feasible
// instance), so that answers move smoothly from tick to tick. Before the
// first answer f_prev is zero and the term acts as force_norm.
#include "forcedist/contact_selection.hpp"
#include "forcedist/objectives/builtins.hpp"

namespace forcedist::objectives {
namespace {

/// The previous answer, copied in at each instance.
struct PreviousForces final : TermWorkspace {
  explicit PreviousForces(int n) : previous(VectorXd::Zero(n)) {}
  VectorXd previous;
};

class ForceRateBinding final : public TermBinding {
 public:
  ForceRateBinding(std::vector<int> forces, int local_size) : forces_(std::move(forces)), local_size_(local_size) {}
  bool isQuadratic() const override { return true; }
  void hessianPattern(HessianPattern& entries) const override {
    for (int i : forces_) entries.emplace_back(i, i);
  }
  std::unique_ptr<TermWorkspace> makeWorkspace() const override { return std::make_unique<PreviousForces>(local_size_); }
  void updateWorkspace(const TermInstance& instance, TermWorkspace& workspace) const noexcept override {
    auto& previous = static_cast<PreviousForces&>(workspace).previous;
    if (instance.previous.size() == previous.size()) previous = instance.previous;
  }

 protected:
  bool doEval(const VectorXd& x, double& value, VectorXd* gradient, TermHessian* hessian,
              TermWorkspace* workspace) const override {
    if (!workspace) return false;
    const VectorXd& previous = static_cast<const PreviousForces*>(workspace)->previous;
    value = 0;
    if (gradient) gradient->setZero();
    if (hessian) hessian->setZero();
    for (int i : forces_) {  // a contact's extras (CoP, normal moment) are not forces
      const double change = x[i] - previous[i];
      value += change * change;
      if (gradient) (*gradient)[i] = 2 * change;
      if (hessian) (*hessian)(i, i) = 2;
    }
    return true;
  }

 private:
  std::vector<int> forces_;  // local indices
  int local_size_;
};

class ForceRate final : public ObjectiveTerm {
 public:
  explicit ForceRate(std::vector<std::string> names) : names_(std::move(names)) {}

 protected:
  std::shared_ptr<TermBinding> doBind(TermBinder& binder) const override {
    std::vector<int> forces = bindForceComponents(binder, names_);
    if (forces.empty()) throw ParamError("contacts", "no contact left for force_rate");
    return std::make_shared<ForceRateBinding>(std::move(forces), binder.localSize());
  }

 private:
  std::vector<std::string> names_;
};

}  // namespace

TermPlugin forceRatePlugin() {
  TermPlugin plugin;
  plugin.name = "force_rate";
  plugin.doc = "Σ ||f − f_prev||² over the chosen contacts' forces, f_prev the previous instance's answer, N²";
  plugin.params = {contactsParam("every contact")};
  plugin.build = [](const Params& params) { return std::make_shared<ForceRate>(params.stringList("contacts")); };
  return plugin;
}

}  // namespace forcedist::objectives
