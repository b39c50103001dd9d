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
    for (int index : selectContacts(binder, names_, [](const ContactModel&) { return true; })) {
      const ContactModel& contact = binder.contacts()[index];
      const int offset = binder.useContactForces(index);
      for (int k = 0; k < 3 * contact.numForces(); ++k) forces_.push_back(offset + k);
      for (size_t k = 0; k < contact.extras().variables.size(); ++k) others_.push_back(offset + 3 * contact.numForces() + static_cast<int>(k));
    }
  }

  bool doEval(const VectorXd& x, double& value, VectorXd* gradient,
              MatrixXd* hessian) const override {
    // Σ of the force components squared; a contact's extras (CoP, normal moment) are not forces.
    value = 0;
    for (int i : forces_) value += x[i] * x[i];
    if (gradient) {
      *gradient = 2.0 * x;
      for (int i : others_) (*gradient)[i] = 0;
    }
    if (hessian) {
      hessian->setZero();
      for (int i : forces_) (*hessian)(i, i) = 2.0;
    }
    return true;
  }

 private:
  std::vector<std::string> names_;
  std::vector<int> forces_, others_;  // local indices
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
  registries.objectives.add(jointTorquePlugin());
  registries.objectives.add(wrenchTrackingPlugin());
  registries.objectives.add(copTrackingPlugin());
  registries.objectives.add(forceRatePlugin());
}

}  // namespace forcedist::objectives
