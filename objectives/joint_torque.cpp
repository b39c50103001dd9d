// ‖W τ_a‖² with τ_a = S_a (τ̃ − Σ_c J_cᵀ [f_c; n_c]): the actuated joints'
// torques that the contact forces leave to the motors (paper §2), quadratic in
// the forces through the current state's Jacobians.
#include <cmath>

#include "forcedist/contact_selection.hpp"
#include "forcedist/objectives/builtins.hpp"
#include "forcedist/program.hpp"

namespace forcedist::objectives {
namespace {

/// One contact the term reads.
struct Used {
  int index;   ///< contact index in the program
  int offset;  ///< first local variable
};

/// W τ_a(x) = offset + map x for the current state, and its scratch.
struct TorqueMap final : TermWorkspace {
  TorqueMap(int joints, int local_size, const std::vector<Matrix6Xd>& local_to_wrench)
      // Before the first state every entry may be non-zero (as the pattern says).
      : offset(VectorXd::Zero(joints)),
        residual(VectorXd::Zero(joints)),
        map(MatrixXd::Ones(joints, local_size)),
        hessian(2.0 * map.transpose() * map) {
    for (const Matrix6Xd& L : local_to_wrench) rotated.push_back(Matrix6Xd::Zero(6, L.cols()));
  }
  VectorXd offset, residual;
  MatrixXd map, hessian;
  std::vector<Matrix6Xd> rotated;  ///< per contact, its wrench map in the world
};

class JointTorqueBinding final : public TermBinding {
 public:
  JointTorqueBinding(std::vector<Used> contacts, std::vector<Matrix6Xd> local_to_wrench, VectorXd weights, int local_size)
      : contacts_(std::move(contacts)), local_to_wrench_(std::move(local_to_wrench)), weights_(std::move(weights)),
        local_size_(local_size) {}
  // τ depends on every contact's wrench: all pairs (its Hessian changes with
  // the robot's state, so it is not quadratic in the solvers' sense).
  void hessianPattern(HessianPattern& entries) const override {
    for (int r = 0; r < local_size_; ++r)
      for (int c = 0; c <= r; ++c) entries.emplace_back(r, c);
  }
  std::unique_ptr<TermWorkspace> makeWorkspace() const override {
    return std::make_unique<TorqueMap>(static_cast<int>(weights_.size()), local_size_, local_to_wrench_);
  }

  void updateWorkspace(const TermInstance& instance, TermWorkspace& workspace) const noexcept override {
    const Program& program = instance.program;
    if (!program.robot()) return;
    TorqueMap& w = static_cast<TorqueMap&>(workspace);
    const int nj = static_cast<int>(weights_.size());
    const RobotInstance& state = program.robotInstance();
    w.offset = weights_.cwiseProduct(state.tau.tail(nj));
    for (size_t k = 0; k < contacts_.size(); ++k) {
      const Matrix3d& R = program.pose(contacts_[k].index).rotation;
      Matrix6Xd& world = w.rotated[k];
      world.topRows<3>().noalias() = R * local_to_wrench_[k].topRows<3>();
      world.bottomRows<3>().noalias() = R * local_to_wrench_[k].bottomRows<3>();
      w.map.middleCols(contacts_[k].offset, world.cols()).noalias() =
          -state.contact_jacobians[static_cast<size_t>(contacts_[k].index)].rightCols(nj).transpose() * world;
    }
    w.map = weights_.asDiagonal() * w.map;
    w.hessian.noalias() = 2.0 * w.map.transpose() * w.map;
  }

 protected:
  bool doEval(const VectorXd& x, double& value, VectorXd* gradient, TermHessian* hessian,
              TermWorkspace* workspace) const override {
    if (!workspace) return false;
    TorqueMap& w = *static_cast<TorqueMap*>(workspace);
    w.residual = w.offset;
    w.residual.noalias() += w.map * x;
    value = w.residual.squaredNorm();
    if (gradient) gradient->noalias() = 2.0 * w.map.transpose() * w.residual;
    if (hessian) hessian->block(0, 0, local_size_, local_size_) = w.hessian;
    return std::isfinite(value);
  }

 private:
  std::vector<Used> contacts_;
  std::vector<Matrix6Xd> local_to_wrench_;  ///< per contact: [force; moment] at its origin, local frame, per variable
  VectorXd weights_;
  int local_size_;
};

class JointTorque final : public ObjectiveTerm {
 public:
  explicit JointTorque(bool normalize) : normalize_(normalize) {}
  bool needsRobot() const override { return true; }

 protected:
  std::shared_ptr<TermBinding> doBind(TermBinder& binder) const override {
    const Robot& robot = *binder.robot();
    // τ_a depends on every contact's wrench, so the term sees every contact.
    std::vector<Used> contacts;
    for (size_t c = 0; c < binder.contacts().size(); ++c) {
      const ContactModel& contact = binder.contacts()[c];
      if (!contact.momentIsLinear())
        throw ParamError("type", "joint_torque cannot take contact '" + contact.name() + "' (type " +
                                     contact.type() + "): its moment is bilinear in its variables");
      contacts.push_back({static_cast<int>(c), binder.useContactForces(static_cast<int>(c))});
    }
    const int nj = robot.numJoints();
    VectorXd weights = VectorXd::Ones(nj);
    if (normalize_)
      for (int j = 0; j < nj; ++j) {
        const double limit = robot.effortLimits()[j];
        weights[j] = std::isfinite(limit) && limit > 0 ? 1.0 / limit : 1.0;
      }
    std::vector<Matrix6Xd> local_to_wrench;
    for (const Used& used : contacts) {
      const ContactModel& contact = binder.contacts()[static_cast<size_t>(used.index)];
      Matrix6Xd L = Matrix6Xd::Zero(6, contact.numVariables());
      for (int j = 0; j < contact.numForces(); ++j) {
        L.block<3, 3>(0, 3 * j).setIdentity();
        L.block<3, 3>(3, 3 * j) = skew(contact.forcePoints()[static_cast<size_t>(j)]);
      }
      for (size_t e = 0; e < contact.extras().variables.size(); ++e)
        L.block<3, 1>(3, 3 * contact.numForces() + static_cast<int>(e)) = contact.extras().variables[e].moment_axis;
      local_to_wrench.push_back(std::move(L));
    }
    return std::make_shared<JointTorqueBinding>(std::move(contacts), std::move(local_to_wrench), std::move(weights),
                                                binder.localSize());
  }

 private:
  bool normalize_;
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
