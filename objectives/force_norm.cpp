#include "forcedist/contact_selection.hpp"
#include "forcedist/objectives/builtins.hpp"

namespace forcedist::objectives {
namespace {

/// Σ w_axis f_axis² over the bound contacts' force components (local x, y, z
/// of each force); a contact's extras (CoP, normal moment) are not forces.
class ForceNormBinding final : public TermBinding {
 public:
  ForceNormBinding(std::vector<int> forces, const Vector3d& weights) : forces_(std::move(forces)), weights_(weights) {}
  bool isQuadratic() const override { return true; }
  void hessianPattern(HessianPattern& entries) const override {
    for (int i : forces_) entries.emplace_back(i, i);
  }

 protected:
  bool doEval(const VectorXd& x, double& value, VectorXd* gradient, TermHessian* hessian, TermWorkspace*) const override {
    value = 0;
    if (gradient) gradient->setZero();
    if (hessian) hessian->setZero();
    for (size_t k = 0; k < forces_.size(); ++k) {
      const int i = forces_[k];
      const double w = weights_[static_cast<Eigen::Index>(k % 3)];
      value += w * x[i] * x[i];
      if (gradient) (*gradient)[i] = 2 * w * x[i];
      if (hessian) (*hessian)(i, i) = 2 * w;
    }
    return true;
  }

 private:
  std::vector<int> forces_;  // local indices, 3 per force (x, y, z)
  Vector3d weights_;
};

class ForceNorm final : public ObjectiveTerm {
 public:
  ForceNorm(std::vector<std::string> names, const Vector3d& axis_weights) : names_(std::move(names)), weights_(axis_weights) {}

 protected:
  std::shared_ptr<TermBinding> doBind(TermBinder& binder) const override {
    std::vector<int> forces = bindForceComponents(binder, names_);
    return std::make_shared<ForceNormBinding>(std::move(forces), weights_);
  }

 private:
  std::vector<std::string> names_;
  Vector3d weights_;
};

}  // namespace

TermPlugin forceNormPlugin() {
  TermPlugin plugin;
  plugin.name = "force_norm";
  plugin.doc = "Σ ||f||² over the forces of the chosen contacts, N²";
  ParamSpec axes = optionalParam("axis_weights", ParamType::vec3,
                                 "weights of each force's local x, y, z components squared (each ≥ 0, one > 0); "
                                 "[1, 1, 0] penalises only shear");
  axes.default_value = Vector3d(Vector3d::Ones());
  plugin.params = {contactsParam("every contact"), axes};
  plugin.build = [](const Params& params) {
    const Vector3d w = params.vec3("axis_weights");
    if ((w.array() < 0).any() || !(w.maxCoeff() > 0))
      throw ParamError("axis_weights", "each weight must be ≥ 0 and one > 0");
    return std::make_shared<ForceNorm>(params.stringList("contacts"), w);
  };
  return plugin;
}

}  // namespace forcedist::objectives
