#pragma once
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "forcedist/contact_model.hpp"
#include "forcedist/robot.hpp"
#include "forcedist/term_hessian.hpp"
#include "forcedist/types.hpp"

namespace forcedist {

class Program;

enum class ConstraintSense { equal, less_equal };

/// Where one contact's variables sit in a term's local vector (TermBinder::bindContact).
struct ContactSlice {
  int contact = -1;    ///< index into the program's contacts
  int offset = 0;      ///< its first local index
  int num_forces = 0;  ///< forces first: 3 entries each (fx, fy, fz, contact frame, N)
  int num_extras = 0;  ///< then its extras (ContactModel::extras(), e.g. a variable CoP)
  /// Local index of force j's fx (fy, fz follow).
  int force(int j) const { return offset + 3 * j; }
  /// Local index of extra variable k (ContactModel::copVariables() indices count from offset).
  int extra(int k) const { return offset + 3 * num_forces + k; }
  int size() const { return 3 * num_forces + num_extras; }
};

/// A term's view of the program while it is being assembled. The term asks for
/// the variable blocks it uses; each call returns the block's offset in the
/// term's own local vector x_local (blocks are concatenated in call order).
class TermBinder {
 public:
  virtual ~TermBinder() = default;
  virtual const std::vector<ContactModel>& contacts() const = 0;
  /// The stack's robot, or nullptr when the stack has none.
  virtual const Robot* robot() const = 0;
  /// Index of the contact named `name`, or -1.
  int findContact(const std::string& name) const;
  /// True for a contact of the stack that is switched off in this program
  /// (ContactSwitching builds one program per set of active contacts): a term
  /// given it by name leaves it out instead of failing.
  virtual bool isSwitchedOff(const std::string& /*name*/) const { return false; }
  /// Adds contact `index`'s variables to x_local: its forces (3 per force point,
  /// local frame, N), then its extras (ContactModel::numVariables()).
  int useContactForces(int contact_index);
  /// The same, with the slice's layout: terms read forces as slice.force(j)
  /// and never assume that every 3 local entries are a force (a surface
  /// contact's CoP variables follow its force).
  ContactSlice bindContact(int contact_index);
  /// Adds one auxiliary variable of this term (e.g. a minimum vertex force).
  int addAuxiliary(const std::string& name);
  /// Adds six auxiliaries s that enter the wrench rows, A x + s = w: the part
  /// of the desired wrench the contacts leave unmet (force, world, N; moment
  /// about Program::momentPoint(), N·m). Makes the wrench soft: a term that
  /// declares it must penalise it (wrench_tracking). Returns s's offset.
  int addWrenchSlack(const std::string& name);
  /// Adds Σ coefficients[k] * x_local[indices[k]] (= or ≤) rhs.
  void addLinearConstraint(const std::vector<int>& indices, const std::vector<double>& coefficients,
                           ConstraintSense sense, double rhs);
  int localSize() const { return local_size_; }

 protected:
  virtual void onContactForces(int contact_index, int local_offset) = 0;
  virtual void onAuxiliary(const std::string& name, int local_offset) = 0;
  virtual void onWrenchSlack(int first_local_offset) = 0;
  virtual void onLinearConstraint(const std::vector<int>& indices,
                                  const std::vector<double>& coefficients, ConstraintSense sense,
                                  double rhs) = 0;

 private:
  int local_size_ = 0;
};

/// Per-instance numbers and scratch of one bound term (TermBinding::makeWorkspace),
/// kept in the Program::Workspace of whoever evaluates it (each solver has its
/// own), so that a binding stays immutable and one program can be evaluated by
/// several solvers or threads at once.
class TermWorkspace {
 public:
  virtual ~TermWorkspace() = default;
};

/// What a binding reads of the current instance when its workspace is
/// refreshed (TermBinding::updateWorkspace).
struct TermInstance {
  const Program& program;   ///< wrench, poses, robotInstance() of this instance
  const VectorXd& previous;  ///< the previous instance's answer in the term's local layout (zero before the first)
};

/// A term bound to one program (ObjectiveTerm::bind): which of the program's
/// variables it reads (its local vector, in the order it asked for them),
/// where its Hessian may be non-zero, and how to evaluate it. Immutable: every
/// number that changes from instance to instance lives in its workspace.
/// The framework multiplies it by the stack's weight; the term never sees the weight.
class TermBinding {
 public:
  using HessianPattern = std::vector<std::pair<int, int>>;
  virtual ~TermBinding() = default;

  int localSize() const { return local_size_; }

  /// Value, gradient and Hessian at x_local, with the workspace from
  /// makeWorkspace() (nullptr for a binding that has none). The Hessian is
  /// stored in the blocks its pattern declares (makeHessian()). Sizes are
  /// checked here once so terms stay short. Real-time path: no allocation, no
  /// throw; returns false on a numerical failure (NaN, domain error), a
  /// missing workspace, or a Hessian entry written outside the pattern's blocks.
  bool eval(const VectorXd& x_local, double& value, VectorXd* gradient, TermHessian* hessian,
            TermWorkspace* workspace = nullptr) const;

  /// The Hessian's structural non-zeros, as (row, column) pairs of local
  /// indices (either triangle, or both): every entry eval() may ever write
  /// non-zero. Solvers build their block structure from it; the conformance
  /// kit checks it against the Hessians it sees.
  virtual void hessianPattern(HessianPattern& entries) const = 0;
  /// A Hessian laid out for hessianPattern(): what eval() writes (setup only).
  TermHessian makeHessian() const;
  /// True when the Hessian does not depend on x or the instance (lets solvers cache it).
  virtual bool isQuadratic() const { return false; }
  /// False when the Hessian can be indefinite (only NLP solvers take it),
  /// e.g. ankle effort over a surface contact's CoP.
  virtual bool isConvex() const { return true; }

  /// What a closed-form solver needs of a term it replaces (analytic, paper
  /// §3.5): the term is `scale` × Σ over its contacts of ||τ||², τ the moment
  /// of a contact's wrench about its effort point.
  struct EffortForm {
    double scale = 1;
  };
  /// Set by a binding that is that sum (isotropic ankle effort); empty otherwise.
  virtual std::optional<EffortForm> effortForm() const { return std::nullopt; }

  /// Overwrites the term's auxiliary variables in x_local with values that
  /// suit the forces in it (e.g. f_min = the smallest vertex force), so that
  /// a solver can start where the term is well behaved. Default: leaves them.
  /// Real-time path: no allocation, no throw.
  virtual void startAuxiliaries(VectorXd& /*x_local*/) const {}

  /// A fresh workspace for this binding (setup only), or nullptr when it
  /// keeps nothing per instance.
  virtual std::unique_ptr<TermWorkspace> makeWorkspace() const { return nullptr; }
  /// Refreshes the workspace for a new instance (Program::evalObjective calls
  /// it once per instance, before the first eval): what the term derives from
  /// the robot's state or the previous answer. Real-time path: no allocation,
  /// no throw.
  virtual void updateWorkspace(const TermInstance& /*instance*/, TermWorkspace& /*workspace*/) const noexcept {}

 protected:
  /// Writes value, gradient (when non-null, every entry) and Hessian (when
  /// non-null: setZero() it, then write its declared entries in local indices).
  virtual bool doEval(const VectorXd& x_local, double& value, VectorXd* gradient, TermHessian* hessian,
                      TermWorkspace* workspace) const = 0;

 private:
  friend class ObjectiveTerm;
  int local_size_ = -1;
};

/// One term of the objective as the config built it: its parameters, and
/// nothing of any program. Immutable; bind() gives its binding to a program
/// (one term binds to every program of a stack: contact switching's too).
/// Smooth, and convex in its local variables unless the binding says otherwise.
class ObjectiveTerm {
 public:
  using HessianPattern = TermBinding::HessianPattern;
  using EffortForm = TermBinding::EffortForm;
  virtual ~ObjectiveTerm() = default;

  /// Declares blocks, auxiliaries and constraints through a fresh binder and
  /// returns the binding; may throw ParamError (setup only).
  std::shared_ptr<const TermBinding> bind(TermBinder& binder) const;

  /// True for terms that read the robot's state (bind() fails without one).
  virtual bool needsRobot() const { return false; }

 protected:
  virtual std::shared_ptr<TermBinding> doBind(TermBinder& binder) const = 0;
};

}  // namespace forcedist
