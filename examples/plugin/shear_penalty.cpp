// An objective-term plugin built out of tree against the installed forcedist:
// penalises tangential (shear) force, Σ (fx² + fy²) over the chosen contacts.
//
//   cmake -S examples/plugin -B build-plugin -DCMAKE_PREFIX_PATH=<forcedist prefix>
//   cmake --build build-plugin
//   # then in a stack:  plugins: [path/to/libforcedist_shear_penalty.so]
//   #                   objectives: [{type: shear_penalty, weight: 1e-3}]
#include <forcedist/error.hpp>
#include <forcedist/plugin_api.hpp>

#include <algorithm>

namespace {

class ShearPenalty final : public forcedist::ObjectiveTerm {
 public:
  explicit ShearPenalty(std::vector<std::string> names) : names_(std::move(names)) {}
  bool isQuadratic() const override { return true; }

 protected:
  void doBind(forcedist::TermBinder& binder) override {
    for (size_t i = 0; i < binder.contacts().size(); ++i) {
      const auto& contact = binder.contacts()[i];
      if (!names_.empty() && std::find(names_.begin(), names_.end(), contact.name()) == names_.end())
        continue;
      slices_.push_back(binder.bindContact(static_cast<int>(i)));
    }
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
  forcedist::ParamSpec contacts =
      forcedist::optionalParam("contacts", forcedist::ParamType::string_list, "contacts (default: all)");
  contacts.default_value = std::vector<std::string>{};
  plugin.params = {contacts};
  plugin.build = [](const forcedist::Params& params) {
    return std::make_shared<ShearPenalty>(params.stringList("contacts"));
  };
  registries.objectives.add(plugin);
}
