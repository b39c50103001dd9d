// Σ ‖f − f_prev‖² over the chosen contacts' forces (contact frames, N²):
// the change from the previous instance's answer (Program::setPreviousAnswer;
// `forcedist solve`, the DDS node and Python set it after every feasible
// instance), so that answers move smoothly from tick to tick. Before the
// first answer f_prev is zero and the term acts as force_norm.
#include "forcedist/contact_selection.hpp"
#include "forcedist/objectives/builtins.hpp"

namespace forcedist::objectives {
namespace {

class ForceRate final : public ObjectiveTerm {
 public:
  explicit ForceRate(std::vector<std::string> names) : names_(std::move(names)) {}
  bool isQuadratic() const override { return true; }

  void previousAnswerChanged(const VectorXd& x_local) noexcept override {
    if (x_local.size() == previous_.size()) previous_ = x_local;
  }

 protected:
  void doBind(TermBinder& binder) override {
    for (int index : selectContacts(binder, names_, [](const ContactModel&) { return true; })) {
      const ContactModel& contact = binder.contacts()[static_cast<size_t>(index)];
      const int offset = binder.useContactForces(index);
      for (int k = 0; k < 3 * contact.numForces(); ++k) forces_.push_back(offset + k);
    }
    if (forces_.empty()) throw ParamError("contacts", "no contact left for force_rate");
    previous_ = VectorXd::Zero(binder.localSize());
  }

  bool doEval(const VectorXd& x, double& value, VectorXd* gradient, MatrixXd* hessian) const override {
    value = 0;
    if (gradient) gradient->setZero();
    if (hessian) hessian->setZero();
    for (int i : forces_) {  // a contact's extras (CoP, normal moment) are not forces
      const double change = x[i] - previous_[i];
      value += change * change;
      if (gradient) (*gradient)[i] = 2 * change;
      if (hessian) (*hessian)(i, i) = 2;
    }
    return true;
  }

 private:
  std::vector<std::string> names_;
  std::vector<int> forces_;  // local indices
  VectorXd previous_;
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
