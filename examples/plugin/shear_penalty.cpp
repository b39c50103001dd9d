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

class ShearPenalty final : public forcedist::ObjectiveTerm {
 public:
  explicit ShearPenalty(std::vector<std::string> names) : names_(std::move(names)) {}
  bool isQuadratic() const override { return true; }

 protected:
  void doBind(forcedist::TermBinder& binder) override {
    // The named contacts (an unknown or repeated name is a ParamError naming
    // the field), or every contact when none is named.
    for (int index : forcedist::selectContacts(binder, names_, [](const forcedist::ContactModel&) { return true; }))
      slices_.push_back(binder.bindContact(index));
    if (slices_.empty()) throw forcedist::ParamError("contacts", "no contact matches");
  }

  bool doEval(const Eigen::VectorXd& x, double& value, Eigen::VectorXd* gradient,
              Eigen::MatrixXd* hessian) const override {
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
  std::vector<std::string> names_;
  std::vector<forcedist::ContactSlice> slices_;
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
