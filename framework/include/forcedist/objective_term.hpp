#pragma once
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "forcedist/contact_model.hpp"
#include "forcedist/robot.hpp"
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

/// One term of the objective: smooth, and convex in its local variables unless
/// it says otherwise (isConvex(); e.g. ankle effort over a surface contact's CoP).
/// The framework multiplies it by the stack's weight; the term never sees the weight.
class ObjectiveTerm {
 public:
  virtual ~ObjectiveTerm() = default;

  /// Declares blocks, auxiliaries and constraints through a fresh binder; may
  /// throw ParamError (setup only).
  void bind(TermBinder& binder);
  int localSize() const { return local_size_; }

  /// Value, gradient and Hessian (dense, localSize()²) at x_local. Sizes are
  /// checked here once so terms stay short. Real-time path: no allocation, no
  /// throw; returns false on a numerical failure (NaN, domain error).
  bool eval(const VectorXd& x_local, double& value, VectorXd* gradient, MatrixXd* hessian) const;

  /// True when the Hessian does not depend on x (lets solvers cache it).
  virtual bool isQuadratic() const { return false; }
  /// The Hessian's structural non-zeros, as (row, column) pairs of local
  /// indices (either triangle, or both), once the term is bound: solvers build
  /// their block structure from it. False when not declared: a quadratic
  /// term's is then read from its constant Hessian, and any other term's is
  /// found by evaluating it at random points (an entry that vanishes there is
  /// missed: declare it).
  using HessianPattern = std::vector<std::pair<int, int>>;
  virtual bool hessianPattern(HessianPattern& /*entries*/) const { return false; }
  /// False when the term's Hessian can be indefinite (only NLP solvers take it).
  virtual bool isConvex() const { return true; }

  /// Overwrites the term's auxiliary variables in x_local with values that
  /// suit the forces in it (e.g. f_min = the smallest vertex force), so that
  /// a solver can start where the term is well behaved. Default: leaves them.
  /// Real-time path: no allocation, no throw.
  virtual void startAuxiliaries(VectorXd& /*x_local*/) const {}

  /// What a closed-form solver needs of a term it replaces (analytic, paper
  /// §3.5): the term is `scale` × Σ over its contacts of ||τ||², τ the moment
  /// of a contact's wrench about its effort point.
  struct EffortForm {
    double scale = 1;
  };
  /// Set by a term that is that sum (isotropic ankle effort); empty otherwise.
  virtual std::optional<EffortForm> effortForm() const { return std::nullopt; }

  /// True for terms that read the robot's state (bind() fails without one).
  virtual bool needsRobot() const { return false; }
  /// Called by Program::instanceChanged() after the robot's numbers of a new
  /// instance are in (Program::robotInstance()): a term caches what it derives
  /// from them. Real-time path: no allocation, no throw.
  virtual void updateInstance(const Program& /*program*/) noexcept {}
  /// Called by Program::setPreviousAnswer with the previous instance's answer
  /// in this term's local layout (all zero before the first): terms that
  /// penalise change (force_rate) keep it. Real-time path: no allocation.
  virtual void previousAnswerChanged(const VectorXd& /*x_local*/) noexcept {}

 protected:
  virtual void doBind(TermBinder& binder) = 0;
  virtual bool doEval(const VectorXd& x_local, double& value, VectorXd* gradient,
                      MatrixXd* hessian) const = 0;

 private:
  int local_size_ = -1;
};

}  // namespace forcedist
