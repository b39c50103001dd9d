#pragma once
// The assembled Contact Vertices program, built once per stack:
//
//   minimize    Σ_k weight_k · term_k(x)
//   subject to  A x = w                  (6 wrench rows, paper eq. 13–16)
//               E x = e, G x ≤ h         (normal-force bounds, term constraints)
//               f_j ∈ K_j                (one exact friction cone per force, or
//                                         a friction pyramid's rows in G x ≤ h)
//
// x = [variables of contact 0 | contact 1 | … | auxiliaries of the terms]; a
// contact's variables are its forces, 3 numbers each in its own frame (N),
// then its extras (a surface contact's CoP and normal moment). Contacts with
// bilinear moments (ContactExtras) make the wrench rows w(x) = A x + B(x)
// quadratic; then the program is not convex. Per instance only numbers change
// (wrench, poses); sizes and sparsity never do.
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "forcedist/contact_model.hpp"
#include "forcedist/objective_term.hpp"
#include "forcedist/wrench.hpp"

namespace forcedist {

/// Below this load (N) an instance counts as unloaded: tolerances relative to
/// the load become absolute at this many newtons.
constexpr double kSmallestForceScale = 1e-9;
/// Lever arms shorter than this (m) count as this long when moments are
/// compared with forces (a single point contact has none).
constexpr double kShortestLever = 0.1;

/// A term of the stack: {name, type, weight, term}; the program binds the
/// term at assembly (`binding`, what solvers evaluate).
struct TermItem {
  TermItem() = default;
  TermItem(std::string name_, std::string type_, double weight_, std::shared_ptr<const ObjectiveTerm> term_)
      : name(std::move(name_)), type(std::move(type_)), weight(weight_), term(std::move(term_)) {}
  std::string name;
  std::string type;
  double weight = 1.0;
  std::shared_ptr<const ObjectiveTerm> term;
  std::shared_ptr<const TermBinding> binding;  ///< set by the Program
};

/// One force variable: 3 consecutive entries of x and its cone ||(fx, fy)|| ≤ μ fz.
struct ForceBlock {
  int contact = 0;      ///< index into contacts()
  int offset = 0;       ///< index of fx in x
  Vector3d point;       ///< application point, contact frame, m
  double friction = 0;  ///< μ
  /// True when the force has its exact cone; false for a friction pyramid,
  /// whose facets are rows of inequalities() and which solvers give no cone.
  bool cone = true;
};

/// A sparse linear row Σ coefficients[k] x[indices[k]] (= or ≤) rhs.
struct LinearRow {
  std::vector<int> indices;
  std::vector<double> coefficients;
  double rhs = 0;
  std::string origin;  ///< who declared it, for messages
  bool from_term = false;  ///< declared by an objective term (not a contact bound)
  /// Σ coefficient · x[index]: the row's left-hand side at x.
  double valueAt(const VectorXd& x) const {
    double v = 0;
    for (size_t k = 0; k < indices.size(); ++k) v += coefficients[k] * x[indices[k]];
    return v;
  }
};

/// One bilinear product in the wrench rows: w[row] += coefficient · x[i] · x[j].
struct BilinearEntry {
  int row = 0;
  int i = 0, j = 0;
  double coefficient = 0;
};

/// A term's bind() failed; carries which term and, when known, which of its fields.
class TermBindError : public std::invalid_argument {
 public:
  TermBindError(int term, std::string field, const std::string& message)
      : std::invalid_argument(message), term_(term), field_(std::move(field)) {}
  int term() const { return term_; }
  const std::string& field() const { return field_; }

 private:
  int term_;
  std::string field_;
};

/// Per-instance numbers of a stack with a robot (written by RobotBinding,
/// read by terms such as joint_torque).
struct RobotInstance {
  VectorXd tau;                               ///< τ̃ = H q̈ + C q̇ + G, Robot::numDofs()
  std::vector<Matrix6Xd> contact_jacobians;   ///< per contact, at its frame origin (Robot::pointJacobian)
};

class Program {
 public:
  /// Binds every term (throws TermBindError) and builds A for the contacts' poses.
  /// `robot` (optional) is what terms that need one read at bind time.
  /// `switched_off`: the stack's contacts left out of this program (contact
  /// switching); terms that name them skip them (TermBinder::isSwitchedOff).
  Program(std::vector<ContactModel> contacts, std::vector<TermItem> terms,
          std::shared_ptr<const Robot> robot = nullptr, std::vector<std::string> switched_off = {});

  // --- structure (fixed after construction) ---
  int numVariables() const { return num_variables_; }
  /// Variables of the contacts (forces and extras), before the terms' auxiliaries.
  int numForceVariables() const { return num_force_variables_; }
  int numForces() const { return static_cast<int>(forces_.size()); }
  const std::vector<ContactModel>& contacts() const { return contacts_; }
  int contactOffset(int contact) const { return contact_offsets_[contact]; }
  const std::vector<ForceBlock>& forces() const { return forces_; }
  const std::vector<TermItem>& terms() const { return terms_; }
  /// Global indices of term k's local variables, in local order.
  const std::vector<int>& termIndices(int k) const { return term_indices_[k]; }
  const std::vector<LinearRow>& equalities() const { return equalities_; }
  /// Solvers read the rows' rhs at every solve: setNormalForceLimit changes it.
  const std::vector<LinearRow>& inequalities() const { return inequalities_; }
  const std::vector<std::string>& variableNames() const { return variable_names_; }
  bool isQuadratic() const;
  /// False when a contact's moment is bilinear or a term is not convex.
  bool isConvex() const;
  /// True when some contact adds extra variables (see ContactExtras).
  bool hasContactExtras() const;
  /// True when a term made the wrench soft (TermBinder::addWrenchSlack): then
  /// every instance is feasible and the wrench rows hold A x + s = w.
  bool hasWrenchSlack() const { return !wrench_slack_.empty(); }
  /// Global indices of the wrench slacks' variables, six (fx … nz) per slack.
  const std::vector<int>& wrenchSlack() const { return wrench_slack_; }
  /// True for variables in metres (positions): solvers must not scale them like forces.
  bool isLengthVariable(int i) const { return is_length_[i]; }
  /// Cold-start value of a contact extra (0 for everything else).
  double startValue(int i) const { return start_values_[i]; }

  // --- numbers of the current instance ---
  /// Sets the desired wrench (NaN/Inf allowed here; solve reports invalid_input).
  void setWrench(const Wrench& wrench);
  /// Moves contact `contact` (world pose) and updates its columns of A.
  void setPose(int contact, const Pose& pose);
  const Pose& pose(int contact) const { return poses_[contact]; }
  /// Moves the upper bound on contact `contact`'s total normal force (N) for
  /// this instance; the contact must have been built with a finite
  /// max_normal_force (that is where its row comes from). Real-time path.
  void setNormalForceLimit(int contact, double newton) noexcept;
  /// True when contact `contact` has an upper normal-force row.
  bool hasNormalForceLimit(int contact) const { return max_normal_row_[contact] >= 0; }
  const Wrench& wrench() const { return wrench_; }
  /// The robot's numbers of this instance (sized at construction; empty without a robot).
  RobotInstance& robotInstance() { return robot_instance_; }
  const RobotInstance& robotInstance() const { return robot_instance_; }
  const Robot* robot() const { return robot_.get(); }
  /// Says that robotInstance() was written: the terms' workspaces are
  /// refreshed before their next evaluation (every other setter here says so
  /// itself). Real-time path.
  void instanceChanged() noexcept { ++instance_; }
  /// Counts the changes of the instance's numbers: a workspace refreshed at
  /// another count is refreshed again (evalObjective).
  std::uint64_t instanceCount() const { return instance_; }
  /// The previous instance's answer (x in this layout; zero until set), which
  /// terms read through their workspace (TermInstance::previous).
  /// solveStackInstance sets it after each feasible solve. Real-time path.
  void setPreviousAnswer(const VectorXd& x) noexcept;
  /// The same from `other`'s previous answer, for a program over the same
  /// contacts in the same order (its contact variables; auxiliaries zero).
  void setPreviousAnswerFrom(const Program& other) noexcept;
  void clearPreviousAnswer() noexcept;
  const VectorXd& previousAnswer() const { return previous_x_; }
  /// True when the wrench and every pose are finite and every rotation is valid.
  bool instanceIsValid() const;
  /// A force scale F (N) of the current instance: max(kSmallestForceScale,
  /// |force|, |moment| / lever(), largest min_normal_force). Solvers work in
  /// units of F and certificates measure in them, so that tolerances mean the
  /// same from a micronewton to meganewtons.
  double forceScale() const;
  /// The largest distance from momentPoint() to a force point, at least
  /// kShortestLever (m): moments are measured in units of F × lever().
  double lever() const;
  /// min(1 N, forceScale()): what absolute floors of tolerances count in, so
  /// that below a newton an instance is held to the accuracy a 1 N one is.
  double unitForce() const { return std::min(1.0, forceScale()); }

  /// The 6 × n wrench map: rows 0–2 net force (world, N), rows 3–5 net moment
  /// (world, N·m) about momentPoint(). Auxiliary columns are zero except a
  /// wrench slack's (TermBinder::addWrenchSlack), which are the identity.
  const Matrix6Xd& wrenchMap() const { return wrench_map_; }
  /// Right-hand side of A x = w: the desired force and its moment about momentPoint().
  const Vector6d& wrenchTarget() const { return wrench_target_; }
  /// The bilinear part B(x) of the wrench rows (empty for Contact Vertices programs).
  const std::vector<BilinearEntry>& bilinearWrench() const { return bilinear_; }
  /// w(x) = A x + B(x): the net wrench of x (force, moment about momentPoint()).
  Vector6d wrenchOf(const VectorXd& x) const;
  /// out += J(x)ᵀ y with J the Jacobian of wrenchOf at x.
  void addWrenchJacobianTransposed(const VectorXd& x, const Vector6d& y, VectorXd& out) const;
  /// The point moments are balanced about internally: the centroid of the
  /// contact origins, so that A stays well conditioned whatever the user's
  /// reference point is.
  const Vector3d& momentPoint() const { return moment_point_; }

  // --- objective, real-time path (no allocation with the given workspace) ---
  /// What evaluating the objective needs besides the program: per term its
  /// local vectors and its binding's workspace. Each solver keeps its own.
  struct Workspace {
    std::vector<VectorXd> local_x, local_gradient;
    std::vector<TermHessian> local_hessian;  ///< per term, in its pattern's blocks (TermBinding::makeHessian)
    std::vector<std::unique_ptr<TermWorkspace>> terms;  ///< TermBinding::makeWorkspace, per term (may be null)
    std::uint64_t instance = ~std::uint64_t{0};           ///< instanceCount() the term workspaces were refreshed at
  };
  Workspace makeWorkspace() const;
  /// Refreshes the terms' workspaces for the current instance when it changed
  /// since (TermBinding::updateWorkspace); evalObjective does it itself.
  void refreshWorkspace(Workspace& workspace) const noexcept;
  /// Weighted objective; gradient (n) and Hessian (n × n, full symmetric) when
  /// non-null. Returns false when a term reports a numerical failure. The
  /// dense Hessian suits small programs (the polish, exports, tests); a
  /// solver that keeps a sparse or blocked Hessian passes `term_hessians`
  /// instead and reads each term's blocks from workspace.local_hessian
  /// (weights not applied), through termIndices().
  bool evalObjective(const VectorXd& x, Workspace& workspace, double& value, VectorXd* gradient,
                     MatrixXd* hessian, bool term_hessians = false) const;
  /// Lets every term set its auxiliary variables in x for the forces in x
  /// (TermBinding::startAuxiliaries); forces are left as they are.
  void startAuxiliaries(VectorXd& x, Workspace& workspace) const;

 private:
  // Assembly, in this order (the constructor).
  void layOutContacts();
  void addContactExtras();
  void addFrictionPyramids();
  void addNormalForceBounds();
  void bindTerms();
  void buildWrenchRows();

  void updateWrenchMap(int contact);
  void updateTarget();
  void mapPreviousToTerms() noexcept;

  std::vector<ContactModel> contacts_;
  std::vector<TermItem> terms_;
  std::vector<std::vector<int>> term_indices_;
  std::vector<int> contact_offsets_;
  std::vector<ForceBlock> forces_;
  std::vector<LinearRow> equalities_, inequalities_;
  std::vector<std::string> variable_names_;
  std::vector<bool> is_length_;
  std::vector<double> start_values_;
  std::vector<BilinearEntry> bilinear_;
  VectorXd previous_x_;
  std::vector<VectorXd> previous_local_;  ///< per term, previous_x_ in its local layout
  std::vector<int> wrench_slack_;     ///< global indices of wrench slacks, six at a time
  std::vector<int> max_normal_row_;  ///< per contact, its max_normal_force row in inequalities_ or -1
  std::vector<std::string> switched_off_;
  std::uint64_t instance_ = 0;
  int num_variables_ = 0;
  int num_force_variables_ = 0;

  std::shared_ptr<const Robot> robot_;
  RobotInstance robot_instance_;
  std::vector<Pose> poses_;
  Wrench wrench_;
  Vector3d moment_point_ = Vector3d::Zero();
  Matrix6Xd wrench_map_;
  Vector6d wrench_target_ = Vector6d::Zero();
};

}  // namespace forcedist
