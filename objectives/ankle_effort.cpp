#include "contact_selection.hpp"
#include "forcedist/objectives/builtins.hpp"

namespace forcedist::objectives {
namespace {

// Q_i maps contact i's stacked local forces to the moment about its effort
// point, so the term is Σ ||Q_i f_i||² with constant Hessian 2 Q_iᵀQ_i.
class AnkleEffort final : public ObjectiveTerm {
 public:
  explicit AnkleEffort(std::vector<std::string> names) : names_(std::move(names)) {}
  bool isQuadratic() const override { return true; }

 protected:
  void doBind(TermBinder& binder) override {
    const std::vector<int> chosen =
        selectContacts(binder, names_, [](const ContactModel& c) { return c.effortPoint().has_value(); });
    if (chosen.empty())
      throw ParamError("contacts", "no contact has an effort_point, so ankle_effort has nothing to penalise");
    for (int index : chosen) {
      const ContactModel& contact = binder.contacts()[index];
      if (!contact.effortPoint())
        throw ParamError("contacts", "contact '" + contact.name() + "' has no effort_point");
      Block block;
      block.offset = binder.useContactForces(index);
      block.Q.resize(3, 3 * contact.numForces());
      for (int j = 0; j < contact.numForces(); ++j)
        block.Q.block<3, 3>(0, 3 * j) = skew(contact.forcePoints()[j] - *contact.effortPoint());
      block.hessian = 2.0 * block.Q.transpose() * block.Q;
      blocks_.push_back(std::move(block));
    }
  }

  bool doEval(const VectorXd& x, double& value, VectorXd* gradient,
              MatrixXd* hessian) const override {
    value = 0;
    if (gradient) gradient->setZero();
    if (hessian) hessian->setZero();
    for (const Block& b : blocks_) {
      const auto n = b.Q.cols();
      const Vector3d moment = b.Q * x.segment(b.offset, n);
      value += moment.squaredNorm();
      if (gradient) gradient->segment(b.offset, n).noalias() = 2.0 * b.Q.transpose() * moment;
      if (hessian) hessian->block(b.offset, b.offset, n, n) = b.hessian;
    }
    return true;
  }

 private:
  struct Block {
    int offset = 0;
    Eigen::Matrix<double, 3, Eigen::Dynamic> Q;
    MatrixXd hessian;
  };
  std::vector<std::string> names_;
  std::vector<Block> blocks_;
};

}  // namespace

TermPlugin ankleEffortPlugin() {
  TermPlugin plugin;
  plugin.name = "ankle_effort";
  plugin.doc = "squared moment of each contact's forces about its effort_point (paper eq. 17), N²m²";
  plugin.params = {contactsParam("every contact with an effort_point")};
  plugin.build = [](const Params& params) {
    return std::make_shared<AnkleEffort>(params.stringList("contacts"));
  };
  return plugin;
}

}  // namespace forcedist::objectives
