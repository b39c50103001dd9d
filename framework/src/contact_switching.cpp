#include "forcedist/contact_switching.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "forcedist/robot_binding.hpp"

namespace forcedist {
namespace {

/// A ramping contact whose limit is below this share of the desired force is
/// treated as off: a cone squeezed to its apex has no interior to solve in.
constexpr double kNegligibleRampShare = 1e-6;

/// Digits of a combination's index, one per switchable contact.
constexpr int kPhases = 3;
int digitOf(ContactPhase phase) { return static_cast<int>(phase); }

}  // namespace

struct ContactSwitching::Built {
  Variant variant;
  Solution solution;
  std::vector<int> contacts;       ///< the variant's contact k is the stack's contacts[k]
  std::vector<int> ramping;        ///< the variant's ramping contacts (variant indices)
  std::vector<int> ramping_switch; ///< ... and their index among the switchable contacts
  Vector3d moment_offset = Vector3d::Zero();  ///< stack moment point − the variant's
  VectorXd previous;                          ///< the stack's previous answer in the variant's layout
};

ContactSwitching::~ContactSwitching() = default;

ContactSwitching::ContactSwitching(const Program& program, const VariantFactory& factory) {
  const std::vector<ContactModel>& contacts = program.contacts();
  switchable_index_.assign(contacts.size(), -1);
  managed_index_.assign(contacts.size(), -1);
  for (size_t c = 0; c < contacts.size(); ++c) {
    const ContactCommon& common = contacts[c].common();
    if (common.managed) {
      managed_index_[c] = static_cast<int>(managed_.size());
      managed_.push_back(static_cast<int>(c));
      imposed_.push_back(Vector3d::Zero());
      continue;
    }
    if (!common.switchable) continue;
    switchable_index_[c] = static_cast<int>(switchable_.size());
    switchable_.push_back(static_cast<int>(c));
    ramp_time_.push_back(common.ramp_time);
    reference_limit_.push_back(common.max_normal_force);
    requested_.push_back(common.active);
    alpha_.push_back(common.active ? 1.0 : 0.0);
    limit_.push_back(common.active ? std::numeric_limits<double>::infinity() : 0.0);
    phase_.push_back(common.active ? ContactPhase::on : ContactPhase::off);
  }
  if (switchable_.empty() && managed_.empty())
    throw std::invalid_argument("contact switching needs a switchable or managed contact");
  long combinations = 1, built = 1;
  for (double ramp : ramp_time_) {
    combinations *= kPhases;
    built *= ramp > 0 ? 3 : 2;
    if (built > kMaxVariants)
      throw std::invalid_argument(std::to_string(switchable_.size()) + " switchable contacts need more than " +
                                  std::to_string(kMaxVariants) +
                                  " programs (one per combination of off, ramping and on); make fewer contacts "
                                  "switchable, or give fewer of them a ramp_time");
  }
  variants_.resize(static_cast<size_t>(combinations));

  for (long index = 0; index < combinations; ++index) {
    // Decode the phases; skip combinations no contact can reach.
    std::vector<ContactPhase> phases(switchable_.size());
    long rest = index;
    bool reachable = true;
    for (size_t s = 0; s < switchable_.size(); ++s) {
      phases[s] = static_cast<ContactPhase>(rest % kPhases);
      rest /= kPhases;
      if (phases[s] == ContactPhase::ramping && !(ramp_time_[s] > 0)) reachable = false;
    }
    if (!reachable) continue;
    auto built_variant = std::make_unique<Built>();
    std::vector<ContactModel> models;
    std::vector<std::string> off;
    for (size_t c = 0; c < contacts.size(); ++c) {
      const int s = switchable_index_[c];
      const ContactPhase phase = s < 0 ? ContactPhase::on : phases[static_cast<size_t>(s)];
      if (phase == ContactPhase::off || managed_index_[c] >= 0) {  // a managed contact is never solved for
        off.push_back(contacts[c].name());
        continue;
      }
      if (phase == ContactPhase::ramping) {
        // Its bounds for now; the upper one moves per instance.
        const double placeholder = std::isfinite(contacts[c].maxNormalForce()) ? contacts[c].maxNormalForce() : 1.0;
        models.push_back(contacts[c].withNormalForceBounds(0.0, placeholder));
        built_variant->ramping.push_back(static_cast<int>(models.size()) - 1);
        built_variant->ramping_switch.push_back(s);
      } else {
        models.push_back(contacts[c]);
      }
      built_variant->contacts.push_back(static_cast<int>(c));
    }
    if (models.empty()) continue;  // every contact off: solve() says so
    built_variant->variant = factory(std::move(models), std::move(off));
    if (const Program* vp = built_variant->variant.program.get()) {
      built_variant->solution = makeSolution(*vp);
      built_variant->previous = VectorXd::Zero(vp->numVariables());
      built_variant->moment_offset = program.momentPoint() - vp->momentPoint();
    }
    variants_[static_cast<size_t>(index)] = std::move(built_variant);
  }
}

int ContactSwitching::numVariants() const {
  return static_cast<int>(std::count_if(variants_.begin(), variants_.end(), [](const auto& v) { return v != nullptr; }));
}

bool ContactSwitching::setActive(int contact, bool active) noexcept {
  if (contact < 0 || contact >= static_cast<int>(switchable_index_.size())) return false;
  const int s = switchable_index_[static_cast<size_t>(contact)];
  if (s < 0) return false;
  requested_[static_cast<size_t>(s)] = active;
  return true;
}

bool ContactSwitching::setImposedForce(int contact, const Vector3d& force) noexcept {
  if (contact < 0 || contact >= static_cast<int>(managed_index_.size())) return false;
  const int m = managed_index_[static_cast<size_t>(contact)];
  if (m < 0) return false;
  imposed_[static_cast<size_t>(m)] = force;
  return true;
}

bool ContactSwitching::isActiveRequested(int contact) const {
  const int s = switchable_index_[static_cast<size_t>(contact)];
  return s < 0 || requested_[static_cast<size_t>(s)];
}

ContactPhase ContactSwitching::phase(int contact) const {
  if (managed_index_[static_cast<size_t>(contact)] >= 0) return ContactPhase::managed;
  const int s = switchable_index_[static_cast<size_t>(contact)];
  return s < 0 ? ContactPhase::on : phase_[static_cast<size_t>(s)];
}

double ContactSwitching::rampFraction(int contact) const {
  const int s = switchable_index_[static_cast<size_t>(contact)];
  return s < 0 ? 1.0 : alpha_[static_cast<size_t>(s)];
}

double ContactSwitching::normalForceLimit(int contact) const {
  const int s = switchable_index_[static_cast<size_t>(contact)];
  return s < 0 ? std::numeric_limits<double>::infinity() : limit_[static_cast<size_t>(s)];
}

int ContactSwitching::variantIndex() const {
  int index = 0;
  for (size_t s = switchable_.size(); s-- > 0;) index = index * kPhases + digitOf(phase_[s]);
  return index;
}

Status ContactSwitching::solve(const Program& program, double t, Solution& out) noexcept {
  advance(program, t);
  return solveCurrent(program, out);
}

Status ContactSwitching::solveInPhasesOf(const ContactSwitching& leader, const Program& program, Solution& out) noexcept {
  if (leader.switchable_ == switchable_ && leader.managed_ == managed_) {  // same stack: same sizes (no allocation)
    imposed_ = leader.imposed_;
    requested_ = leader.requested_;
    alpha_ = leader.alpha_;
    limit_ = leader.limit_;
    phase_ = leader.phase_;
  }
  return solveCurrent(program, out);
}

void ContactSwitching::advance(const Program& program, double t) noexcept {
  // Advance every ramp towards its requested state.
  const double dt = started_ && t > last_t_ ? t - last_t_ : 0.0;
  const double load = program.wrench().force.norm();
  for (size_t s = 0; s < switchable_.size(); ++s) {
    const double target = requested_[s] ? 1.0 : 0.0;
    double& alpha = alpha_[s];
    if (!started_ || !(ramp_time_[s] > 0))
      alpha = target;
    else
      alpha = target > alpha ? std::min(target, alpha + dt / ramp_time_[s]) : std::max(target, alpha - dt / ramp_time_[s]);
    const double reference = std::isfinite(reference_limit_[s]) ? reference_limit_[s] : load;
    if (alpha >= 1.0) {
      phase_[s] = ContactPhase::on;
      limit_[s] = std::numeric_limits<double>::infinity();
    } else if (alpha * reference > kNegligibleRampShare * std::max(1.0, load)) {
      phase_[s] = ContactPhase::ramping;
      limit_[s] = alpha * reference;
    } else {
      phase_[s] = ContactPhase::off;
      limit_[s] = 0.0;
    }
  }
  if (t > last_t_ || !started_) last_t_ = t;
  started_ = true;
}

// The stack program's numbers of this instance into the variant's program.
void ContactSwitching::setVariantInstance(const Program& program, Built& built) const noexcept {
  Program& vp = *built.variant.program;
  // The target less what the managed contacts impose (their forces at their origins).
  Wrench target = program.wrench();
  for (size_t m = 0; m < managed_.size(); ++m) {
    const Pose& pose = program.pose(managed_[m]);
    const Vector3d force = pose.rotation * imposed_[m];
    target.force -= force;
    target.moment -= (pose.position - target.reference_point).cross(force);
  }
  vp.setWrench(target);
  const bool robot = vp.robot() != nullptr;
  if (robot) vp.robotInstance().tau = program.robotInstance().tau;
  for (size_t k = 0; k < built.contacts.size(); ++k) {
    const int c = built.contacts[k];
    vp.setPose(static_cast<int>(k), program.pose(c));
    if (robot) vp.robotInstance().contact_jacobians[k] = program.robotInstance().contact_jacobians[static_cast<size_t>(c)];
  }
  for (size_t r = 0; r < built.ramping.size(); ++r)
    vp.setNormalForceLimit(built.ramping[r], limit_[static_cast<size_t>(built.ramping_switch[r])]);
  // The stack's previous answer (whatever combination gave it), for terms such as force_rate.
  built.previous.setZero();
  for (size_t k = 0; k < built.contacts.size(); ++k) {
    const int c = built.contacts[k];
    const int size = program.contacts()[static_cast<size_t>(c)].numVariables();
    built.previous.segment(vp.contactOffset(static_cast<int>(k)), size) =
        program.previousAnswer().segment(program.contactOffset(c), size);
  }
  vp.setPreviousAnswer(built.previous);
  vp.instanceChanged();

}

// The variant's answer `s` in the stack program's layout; switched-off contacts carry nothing.
void ContactSwitching::mapAnswerBack(const Program& program, const Built& built, const Solution& s,
                                     Solution& out) const noexcept {
  const Program& vp = *built.variant.program;
  out.status = s.status;
  out.reason = s.reason;
  out.objective = s.objective;
  out.iterations = s.iterations;
  out.solve_us = s.solve_us;
  out.x.setZero();
  out.equality_dual.setZero();
  out.inequality_dual.setZero();
  out.cone_dual.setZero();
  int variant_force = 0;
  for (size_t k = 0; k < built.contacts.size(); ++k) {
    const int c = built.contacts[k];
    const int size = program.contacts()[static_cast<size_t>(c)].numVariables();
    out.x.segment(program.contactOffset(c), size) = s.x.segment(vp.contactOffset(static_cast<int>(k)), size);
    int stack_force = 0;
    while (program.forces()[static_cast<size_t>(stack_force)].contact != c) ++stack_force;
    const int forces = program.contacts()[static_cast<size_t>(c)].numForces();
    out.cone_dual.segment(3 * stack_force, 3 * forces) = s.cone_dual.segment(3 * variant_force, 3 * forces);
    variant_force += forces;
  }
  for (size_t m = 0; m < managed_.size(); ++m) out.x.segment<3>(program.contactOffset(managed_[m])) = imposed_[m];
  // Multipliers of the wrench rows pair with moments about the stack's moment
  // point: y·w is the same number when y_force gains y_moment × (p_stack − p_variant).
  auto toStackPoint = [&](const Vector6d& y) {
    Vector6d moved = y;
    moved.head<3>() += y.tail<3>().cross(built.moment_offset);
    return moved;
  };
  out.wrench_dual = toStackPoint(s.wrench_dual);
  out.has_certificate = s.has_certificate;
  out.certificate = s.has_certificate ? toStackPoint(s.certificate) : Vector6d::Zero();
  computeContactResults(program, out);
  computeJointTorques(program, out);
}

Status ContactSwitching::solveCurrent(const Program& program, Solution& out) noexcept {
  for (size_t c = 0; c < out.contacts.size(); ++c) {
    out.contacts[c].phase = phase(static_cast<int>(c));
    out.contacts[c].normal_force_limit = normalForceLimit(static_cast<int>(c));
  }
  auto without = [&](Status status, const char* reason) {
    out.status = status;
    out.reason = reason;
    out.x.setZero();
    out.objective = 0;
    out.iterations = 0;
    out.solve_us = 0;
    out.has_certificate = false;
    computeContactResults(program, out);
    computeJointTorques(program, out);
    out.wrench_residual = 0;
    return status;
  };
  Built* built = variants_[static_cast<size_t>(variantIndex())].get();
  if (!built) return without(Status::invalid_input, "every contact is switched off: nothing can carry the wrench");
  if (!built->variant.why_not.empty()) return without(Status::not_applicable, built->variant.why_not.c_str());
  setVariantInstance(program, *built);
  solveInstance(*built->variant.program, *built->variant.solver, built->solution);
  mapAnswerBack(program, *built, built->solution, out);
  return out.status;
}

}  // namespace forcedist
