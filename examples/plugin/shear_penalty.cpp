// An objective-term plugin built out of tree against the installed forcedist:
// penalises tangential (shear) force, Σ (fx² + fy²) over the chosen contacts.
//
//   cmake -S examples/plugin -B build-plugin -DCMAKE_PREFIX_PATH=<forcedist prefix>
//   cmake --build build-plugin
//   # then in a stack:  plugins: [path/to/libforcedist_shear_penalty.so]
//   #                   objectives: [{type: shear_penalty, weight: 1e-3}]
#include <forcedist/contact_selection.hpp>
#include <forcedist/error.hpp>
#include <forcedist/plugin_api.hpp>

namespace {

// The term bound to one program: which of its local variables are forces.
// Immutable; it keeps nothing per instance, so it needs no workspace.
class ShearPenaltyBinding final : public forcedist::TermBinding {
 public:
  explicit ShearPenaltyBinding(std::vector<forcedist::ContactSlice> slices) : slices_(std::move(slices)) {}
  bool isQuadratic() const override { return true; }
  // Every entry eval() may write: the diagonal of each force's fx, fy.
  void hessianPattern(HessianPattern& entries) const override {
    for (const forcedist::ContactSlice& slice : slices_)
      for (int j = 0; j < slice.num_forces; ++j) {
        entries.emplace_back(slice.force(j), slice.force(j));
        entries.emplace_back(slice.force(j) + 1, slice.force(j) + 1);
      }
  }

 protected:
  bool doEval(const Eigen::VectorXd& x, double& value, Eigen::VectorXd* gradient, forcedist::TermHessian* hessian,
              forcedist::TermWorkspace* /*workspace*/) const override {
    value = 0;
    if (gradient) gradient->setZero();
    if (hessian) hessian->setZero();
    // Forces only: a contact's extras (a surface contact's CoP) follow its forces.
    for (const forcedist::ContactSlice& slice : slices_)
      for (int j = 0; j < slice.num_forces; ++j) {
        const int k = slice.force(j);  // fx, then fy
        value += x[k] * x[k] + x[k + 1] * x[k + 1];
        if (gradient) (*gradient)[k] = 2 * x[k], (*gradient)[k + 1] = 2 * x[k + 1];
        if (hessian) (*hessian)(k, k) = 2, (*hessian)(k + 1, k + 1) = 2;
      }
    return true;
  }

 private:
  std::vector<forcedist::ContactSlice> slices_;
};

// The term as the config built it: only its parameters.
class ShearPenalty final : public forcedist::ObjectiveTerm {
 public:
  explicit ShearPenalty(std::vector<std::string> names) : names_(std::move(names)) {}

 protected:
  std::shared_ptr<forcedist::TermBinding> doBind(forcedist::TermBinder& binder) const override {
    // The named contacts (an unknown or repeated name is a ParamError naming
    // the field), or every contact when none is named.
    std::vector<forcedist::ContactSlice> slices;
    for (int index : forcedist::selectContacts(binder, names_, [](const forcedist::ContactModel&) { return true; }))
      slices.push_back(binder.bindContact(index));
    if (slices.empty()) throw forcedist::ParamError("contacts", "no contact matches");
    return std::make_shared<ShearPenaltyBinding>(std::move(slices));
  }

 private:
  std::vector<std::string> names_;
};

}  // namespace

FORCEDIST_PLUGIN(registries) {
  forcedist::TermPlugin plugin;
  plugin.name = "shear_penalty";
  plugin.doc = "Σ (fx² + fy²) over the chosen contacts' forces, N² (example plugin)";
  plugin.params = {forcedist::contactsParam("all")};
  plugin.build = [](const forcedist::Params& params) {
    return std::make_shared<ShearPenalty>(params.stringList("contacts"));
  };
  registries.objectives.add(plugin);
}
