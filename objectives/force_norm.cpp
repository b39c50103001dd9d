#include "contact_selection.hpp"
#include "forcedist/objectives/builtins.hpp"

namespace forcedist::objectives {
namespace {

class ForceNorm final : public ObjectiveTerm {
 public:
  explicit ForceNorm(std::vector<std::string> names) : names_(std::move(names)) {}
  bool isQuadratic() const override { return true; }

 protected:
  void doBind(TermBinder& binder) override {
    for (int index : selectContacts(binder, names_, [](const ContactModel&) { return true; }))
      binder.useContactForces(index);
  }

  bool doEval(const VectorXd& x, double& value, VectorXd* gradient,
              MatrixXd* hessian) const override {
    // Every local variable is a force component: the term is ||x||².
    value = x.squaredNorm();
    if (gradient) *gradient = 2.0 * x;
    if (hessian) {
      hessian->setZero();
      hessian->diagonal().setConstant(2.0);
    }
    return true;
  }

 private:
  std::vector<std::string> names_;
};

}  // namespace

TermPlugin forceNormPlugin() {
  TermPlugin plugin;
  plugin.name = "force_norm";
  plugin.doc = "Σ ||f||² over the forces of the chosen contacts, N²";
  plugin.params = {contactsParam("every contact")};
  plugin.build = [](const Params& params) {
    return std::make_shared<ForceNorm>(params.stringList("contacts"));
  };
  return plugin;
}

void registerBuiltins(Registries& registries) {
  registries.objectives.add(ankleEffortPlugin());
  registries.objectives.add(copMarginPlugin());
  registries.objectives.add(forceNormPlugin());
}

}  // namespace forcedist::objectives
