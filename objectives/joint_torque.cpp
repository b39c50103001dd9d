// ‖W τ_a‖² with τ_a = S_a (τ̃ − Σ_c J_cᵀ [f_c; n_c]): the actuated joints'
// torques that the contact forces leave to the motors (paper §2), quadratic in
// the forces through the current state's Jacobians.
#include <cmath>

#include "forcedist/contact_selection.hpp"
#include "forcedist/objectives/builtins.hpp"
#include "forcedist/program.hpp"

namespace forcedist::objectives {
namespace {

class JointTorque final : public ObjectiveTerm {
 public:
  explicit JointTorque(bool normalize) : normalize_(normalize) {}
  bool needsRobot() const override { return true; }
  // τ depends on every contact's wrench: all pairs (its Hessian changes with
  // the robot's state, so it is not quadratic in the solvers' sense).
  bool hessianPattern(HessianPattern& entries) const override {
    for (int r = 0; r < localSize(); ++r)
      for (int c = 0; c <= r; ++c) entries.emplace_back(r, c);
    return true;
  }

 protected:
  void doBind(TermBinder& binder) override {
    const Robot& robot = *binder.robot();
    // τ_a depends on every contact's wrench, so the term sees every contact.
    for (size_t c = 0; c < binder.contacts().size(); ++c) {
      const ContactModel& contact = binder.contacts()[c];
      if (!contact.momentIsLinear())
        throw ParamError("type", "joint_torque cannot take contact '" + contact.name() + "' (type " +
                                     contact.type() + "): its moment is bilinear in its variables");
      contacts_.push_back({static_cast<int>(c), binder.useContactForces(static_cast<int>(c))});
    }
    const int nj = robot.numJoints();
    weights_ = VectorXd::Ones(nj);
    if (normalize_)
      for (int j = 0; j < nj; ++j) {
        const double limit = robot.effortLimits()[j];
        weights_[j] = std::isfinite(limit) && limit > 0 ? 1.0 / limit : 1.0;
      }
    // W τ_a(x) = offset_ + map_ x. Before the first state every entry may be
    // non-zero: a solver that reads the Hessian's sparsity at setup sees it dense.
    map_ = MatrixXd::Ones(nj, binder.localSize());
    offset_ = VectorXd::Zero(nj);
    residual_ = VectorXd::Zero(nj);
    hessian_ = 2.0 * map_.transpose() * map_;
    local_to_wrench_.assign(contacts_.size(), Matrix6Xd());
    for (size_t k = 0; k < contacts_.size(); ++k) {
      const ContactModel& contact = binder.contacts()[static_cast<size_t>(contacts_[k].index)];
      // [force; moment] at the contact origin, local frame, per local variable.
      Matrix6Xd& L = local_to_wrench_[k];
      L = Matrix6Xd::Zero(6, contact.numVariables());
      for (int j = 0; j < contact.numForces(); ++j) {
        L.block<3, 3>(0, 3 * j).setIdentity();
        L.block<3, 3>(3, 3 * j) = skew(contact.forcePoints()[static_cast<size_t>(j)]);
      }
      for (size_t e = 0; e < contact.extras().variables.size(); ++e)
        L.block<3, 1>(3, 3 * contact.numForces() + static_cast<int>(e)) = contact.extras().variables[e].moment_axis;
      rotated_.push_back(Matrix6Xd::Zero(6, contact.numVariables()));
    }
  }

  void updateInstance(const Program& program) noexcept override {
    if (!program.robot()) return;
    const int nj = static_cast<int>(weights_.size());
    const RobotInstance& instance = program.robotInstance();
    offset_ = weights_.cwiseProduct(instance.tau.tail(nj));
    for (size_t k = 0; k < contacts_.size(); ++k) {
      const Matrix3d& R = program.pose(contacts_[k].index).rotation;
      Matrix6Xd& world = rotated_[k];
      world.topRows<3>().noalias() = R * local_to_wrench_[k].topRows<3>();
      world.bottomRows<3>().noalias() = R * local_to_wrench_[k].bottomRows<3>();
      map_.middleCols(contacts_[k].offset, world.cols()).noalias() =
          -instance.contact_jacobians[static_cast<size_t>(contacts_[k].index)].rightCols(nj).transpose() * world;
    }
    map_ = weights_.asDiagonal() * map_;
    hessian_.noalias() = 2.0 * map_.transpose() * map_;
  }

  bool doEval(const VectorXd& x, double& value, VectorXd* gradient, MatrixXd* hessian) const override {
    residual_ = offset_;
    residual_.noalias() += map_ * x;
    value = residual_.squaredNorm();
    if (gradient) gradient->noalias() = 2.0 * map_.transpose() * residual_;
    if (hessian) *hessian = hessian_;
    return std::isfinite(value);
  }

 private:
  struct Used {
    int index;   ///< contact index in the program
    int offset;  ///< first local variable
  };
  bool normalize_;
  std::vector<Used> contacts_;
  std::vector<Matrix6Xd> local_to_wrench_, rotated_;
  VectorXd weights_, offset_;
  MatrixXd map_, hessian_;
  mutable VectorXd residual_;
};

}  // namespace

TermPlugin jointTorquePlugin() {
  TermPlugin plugin;
  plugin.name = "joint_torque";
  plugin.doc = "‖W τ_a‖²: the actuated joints' torques the forces leave to the motors (needs `robot:`)";
  ParamSpec normalize = optionalParam(
      "normalize", ParamType::boolean,
      "divide each joint's torque by its URDF effort limit (dimensionless); false: N·m");
  normalize.default_value = true;
  plugin.params = {normalize};
  plugin.build = [](const Params& params) { return std::make_shared<JointTorque>(params.boolean("normalize")); };
  return plugin;
}

}  // namespace forcedist::objectives
