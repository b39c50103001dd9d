#pragma once
// Contacts made and broken from one instance to the next (a hand touching and
// leaving a table, a foot lifting).
//
// A switchable contact is off (no force at all, exactly), ramping, or on. The
// ramp is a rate limit on its share of the load: with α ∈ [0, 1] moving
// towards 1 (made) or 0 (broken) by Δt / ramp_time per instance, the
// contact's total normal force is bounded by α · F_ref, F_ref being its
// max_normal_force when finite and the desired force's magnitude otherwise.
// min_normal_force holds only once the contact is fully on.
//
// A managed contact is never solved for: the force it imposes (set per
// instance) is subtracted from the target and written into the answer as is.
//
// Every combination of the switchable contacts' phases is its own program and
// solver, built at setup: the program over the contacts that are not off,
// ramping contacts with an upper normal-force row whose rhs moves per
// instance. A solve copies the stack program's numbers into the combination's
// program, solves it, and writes the answer back in the stack program's
// layout, so solutions look the same with or without switching. After setup
// nothing allocates.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "forcedist/program.hpp"
#include "forcedist/solution.hpp"
#include "forcedist/solver.hpp"

namespace forcedist {

class ContactSwitching {
 public:
  /// The program and solver of one combination of phases.
  struct Variant {
    std::unique_ptr<Program> program;
    std::unique_ptr<Solver> solver;  ///< set up for `program`, unless `why_not` says why it cannot take it
    std::string why_not;
  };
  /// Builds a combination's program from its contacts (the stack's, in order,
  /// without the ones that are off; ramping ones already carry a finite
  /// max_normal_force) and the names of those left out. May throw (setup).
  using VariantFactory = std::function<Variant(std::vector<ContactModel>, std::vector<std::string> switched_off)>;

  /// Most combinations built at setup: each is a program and a solver.
  static constexpr int kMaxVariants = 256;

  /// Throws std::invalid_argument when `program` has no switchable contact or
  /// its switchable contacts need more than kMaxVariants combinations.
  ContactSwitching(const Program& program, const VariantFactory& factory);
  ~ContactSwitching();

  /// Combinations built (programs with their solvers).
  int numVariants() const;
  bool isSwitchable(int contact) const { return switchable_index_[static_cast<size_t>(contact)] >= 0; }
  /// Requests contact `contact` made (true) or broken (false) from the next
  /// solve on. False (and nothing changes) for a contact that is not switchable.
  bool setActive(int contact, bool active) noexcept;
  bool isActiveRequested(int contact) const;
  bool isManaged(int contact) const { return managed_index_[static_cast<size_t>(contact)] >= 0; }
  /// The force a managed contact imposes from the next solve on (its frame, N;
  /// zero until given). False for a contact that is not managed.
  bool setImposedForce(int contact, const Vector3d& force) noexcept;

  /// Solves the instance in `program` (the stack's program, its wrench, poses
  /// and robot numbers written as without switching) at time `t` (s): ramps
  /// advance by the time since the previous solve (none on the first, nor
  /// when time goes back). `solution` is made for `program`. Real-time path.
  Status solve(const Program& program, double t, Solution& solution) noexcept;
  /// Solves `program` with every contact in the phase `leader` (the same
  /// stack's switching, e.g. the stack a fallback is built from) left it in
  /// after its last solve; nothing advances. Real-time path.
  Status solveInPhasesOf(const ContactSwitching& leader, const Program& program, Solution& solution) noexcept;
  /// The next solve starts afresh: every contact settled in its requested phase.
  void restart() noexcept { started_ = false; }

  /// After a solve: each contact's phase, ramp fraction α and normal-force limit (N; ∞ when unbounded).
  ContactPhase phase(int contact) const;
  double rampFraction(int contact) const;
  double normalForceLimit(int contact) const;

 private:
  struct Built;
  int variantIndex() const;
  void advance(const Program& program, double t) noexcept;
  Status solveCurrent(const Program& program, Solution& solution) noexcept;
  void setVariantInstance(const Program& program, Built& built) const noexcept;
  void mapAnswerBack(const Program& program, const Built& built, const Solution& answer, Solution& out) const noexcept;

  std::vector<int> switchable_;        ///< stack contact index of each switchable contact
  std::vector<int> switchable_index_;  ///< per stack contact, its index in switchable_ or -1
  std::vector<double> ramp_time_, reference_limit_;  ///< per switchable contact
  std::vector<bool> requested_;                      ///< per switchable contact
  std::vector<double> alpha_, limit_;                ///< per switchable contact, after the last solve
  std::vector<ContactPhase> phase_;
  std::vector<int> managed_;           ///< stack contact index of each managed contact
  std::vector<int> managed_index_;     ///< per stack contact, its index in managed_ or -1
  std::vector<Vector3d> imposed_;      ///< per managed contact, its force (contact frame)
  std::vector<std::unique_ptr<Built>> variants_;     ///< by variantIndex(); null: never reached or every contact off
  double last_t_ = 0;
  bool started_ = false;
};

}  // namespace forcedist
