#include "forcedist/simulation/simulation.hpp"

#include <dart/collision/CollisionObject.hpp>
#include <dart/collision/CollisionResult.hpp>
#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/ShapeNode.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ostream>

#include "forcedist/timing_stats.hpp"
#include "tracker.hpp"
#include "world.hpp"

namespace forcedist::simulation {
namespace {
namespace dd = dart::dynamics;
using Clock = std::chrono::steady_clock;

/// Beyond this generalized speed (rad/s, m/s) the run has diverged: stop before
/// the contact solver sees it.
constexpr double kDivergedSpeed = 100.0;
/// A contact carries load for the CoP comparison above this share of body weight.
constexpr double kLoadedShare = 0.05;
constexpr double kPi = 3.14159265358979323846;
/// m/s²: the robot's weight, which the criteria's loads are shares of.
constexpr double kStandardGravity = 9.81;
/// A log record is due at t once t is within this of its time (rounding of k · step).
constexpr double kLogTimeSlack = 1e-12;
/// Ticks between two progress reports.
constexpr int kProgressEveryTicks = 100;

/// What DART measured at one stack contact in one step, in the contact's frame.
struct Measured {
  Vector3d force = Vector3d::Zero();   ///< local frame, N
  Vector3d moment = Vector3d::Zero();  ///< about the contact origin, local frame, N·m
};

/// Running sums of one contact's criteria.
struct Accumulator {
  double normal_sq = 0, cop_sq = 0;
  int samples = 0, cop_samples = 0;
  double slip = 0, tilt = 0;  ///< worst over the run: m, rad
  Pose start;
};

Pose worldPose(const dd::BodyNode* body, const Pose& offset) {
  const Eigen::Isometry3d& T = body->getWorldTransform();
  return Pose{T.linear(), T.translation()} * offset;
}

std::string num(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

template <class V>
std::string vec(const V& v) {
  std::string out = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) out += (i ? "," : "") + num(v[i]);
  return out + "]";
}

class Run {
 public:
  explicit Run(Scenario& scenario) : s_(scenario), program_(*scenario.stack.program) {}

  SimulationResult go(std::ostream* log, const std::function<void(double)>& progress) {
    SimulationResult result;
    const auto& attachments = s_.stack.binding->attachments();
    result.contacts.assign(attachments.size(), {});
    w_ = buildWorld(s_);  // a scenario the robot cannot start in is bad input: ConfigError
    std::vector<std::pair<int, Pose>> contacts;
    for (const ContactAttachment& a : attachments) contacts.emplace_back(a.link, a.offset);
    Tracker tracker(s_, w_.robot, contacts);
    const Robot& model = *s_.stack.robot;
    const int nj = model.numJoints();
    weight_ = model.totalMass() * kStandardGravity;
    height0_ = w_.robot->getBodyNode(0)->getWorldTransform().translation().z();
    acc_.assign(attachments.size(), {});
    for (size_t c = 0; c < attachments.size(); ++c)
      acc_[c].start = worldPose(w_.robot->getBodyNode(static_cast<size_t>(attachments[c].link)), attachments[c].offset);

    Solution solution = makeSolution(program_);
    VectorXd torques = VectorXd::Zero(w_.robot->getNumDofs());
    VectorXd applied_joint = VectorXd::Zero(nj);
    bool have_torques = false;
    state_.joint_positions = VectorXd::Zero(nj);
    state_.joint_velocities = VectorXd::Zero(nj);
    acceleration_.joints = VectorXd::Zero(nj);
    std::vector<double> tick_us;
    double worst_effort = 0;
    double next_log = 0;
    const int steps = static_cast<int>(std::lround(s_.duration / s_.step));
    const auto start = Clock::now();

    for (int k = 0; k < steps; ++k) {
      const double t = k * s_.step;
      result.failure = whyStop(t);
      if (!result.failure.empty()) break;
      const auto tick_start = Clock::now();
      const Status status = controlTick(t, tracker, solution);
      if (isFeasible(status)) {
        applied_joint = solution.joint_torques;
        have_torques = true;
      } else {
        ++result.unsolved_ticks;
        if (result.unsolved_ticks == 1) first_unsolved_ = std::string(toString(status)) + " at t = " + num(t) + " s" +
                                                          (*solution.reason ? std::string(": ") + solution.reason : "");
      }
      tick_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - tick_start).count());
      if (!have_torques) {
        result.failure = "the distribution has no answer at the start: " + first_unsolved_;
        break;
      }
      for (int j = 0; j < nj; ++j)
        worst_effort = std::max(worst_effort, std::abs(applied_joint[j]) / model.effortLimits()[j]);
      torques.tail(nj) = applied_joint;
      w_.robot->setForces(torques);
      w_.world->step();
      record(t, status, solution, tracker, result);
      if (log && t + kLogTimeSlack >= next_log) {
        writeLog(*log, t, status, solution, tracker);
        next_log += s_.log_interval;
      }
      if (progress && k % kProgressEveryTicks == 0) progress(t);
      ++result.ticks;
    }
    result.wall_time = std::chrono::duration<double>(Clock::now() - start).count();
    result.simulated_time = result.ticks * s_.step;
    result.completed = result.failure.empty();
    const TimingStats timing = timingStats(tick_us);
    result.tick_us_median = timing.median;
    result.tick_us_max = timing.max;
    judge(result, worst_effort);
    return result;
  }

 private:
  /// Why the run must stop before the tick at t (diverged, fell), or empty.
  std::string whyStop(double t) const {
    const VectorXd& dq = w_.robot->getVelocities();
    if (!w_.robot->getPositions().allFinite() || !dq.allFinite() || dq.cwiseAbs().maxCoeff() > kDivergedSpeed)
      return "diverged at t = " + num(t) + " s (a generalized speed beyond " + num(kDivergedSpeed) + ")";
    if (w_.robot->getBodyNode(0)->getWorldTransform().translation().z() < s_.criteria.min_height * height0_)
      return "fell at t = " + num(t) + " s (the root below " + num(s_.criteria.min_height) + " of its initial height)";
    return {};
  }

  /// The controller of one tick: tracker → inverse dynamics → distribution.
  Status controlTick(double t, Tracker& tracker, Solution& solution) {
    const int nj = static_cast<int>(state_.joint_positions.size());
    dd::BodyNode* root = w_.robot->getBodyNode(0);
    const VectorXd& dq = w_.robot->getVelocities();
    const VectorXd& qdd = tracker.accelerations(t);
    const Eigen::Isometry3d& T = root->getWorldTransform();
    state_.base = Pose{T.linear(), T.translation()};
    state_.base_linear_velocity = root->getLinearVelocity();
    state_.base_angular_velocity = root->getAngularVelocity();
    state_.joint_positions = w_.robot->getPositions().tail(nj);
    state_.joint_velocities = dq.tail(nj);
    w_.robot->setAccelerations(qdd);
    acceleration_.base_linear = root->getLinearAcceleration();
    acceleration_.base_angular = root->getAngularAcceleration();
    acceleration_.joints = qdd.tail(nj);
    s_.stack.binding->apply(state_, acceleration_, s_.stack.reference_point, program_);
    return solveStackInstance(s_.stack, t, solution);
  }

  /// What the step left: frames, measured forces, the planned and measured series, the criteria's sums.
  void record(double t, Status status, const Solution& solution, const Tracker& tracker, SimulationResult& result) {
    updateFrames();
    measure();
    result.t.push_back(t);
    for (size_t c = 0; c < measured_.size(); ++c) {
      result.contacts[c].planned_normal.push_back(isFeasible(status) ? solution.contacts[c].normal_force : NAN);
      result.contacts[c].measured_normal.push_back(measured_[c].force.z());
    }
    accumulate(t, solution, isFeasible(status));
    worst_com_error_ = std::max(worst_com_error_, (w_.robot->getCOM() - tracker.comReference(t + s_.step)).norm());
  }

  /// Every contact frame where the step left it: what measure, accumulate and the log read.
  void updateFrames() {
    const auto& attachments = s_.stack.binding->attachments();
    frames_.resize(attachments.size());
    for (size_t c = 0; c < attachments.size(); ++c)
      frames_[c] = worldPose(w_.robot->getBodyNode(static_cast<size_t>(attachments[c].link)), attachments[c].offset);
  }

  void measure() {
    const auto& attachments = s_.stack.binding->attachments();
    measured_.assign(attachments.size(), Measured());
    std::vector<Vector3d> world_force(attachments.size(), Vector3d::Zero()), world_moment(attachments.size(), Vector3d::Zero());
    const auto& result = w_.world->getLastCollisionResult();
    for (size_t i = 0; i < result.getNumContacts(); ++i) {
      const auto& contact = result.getContact(i);
      const dd::BodyNode* b1 = contact.collisionObject1->getShapeFrame()->asShapeNode()->getBodyNodePtr().get();
      const dd::BodyNode* b2 = contact.collisionObject2->getShapeFrame()->asShapeNode()->getBodyNodePtr().get();
      const bool first = b1->getSkeleton() == w_.robot;
      const dd::BodyNode* body = first ? b1 : b2;
      if (body->getSkeleton() != w_.robot) continue;
      const Vector3d f = first ? contact.force : Vector3d(-contact.force);
      // The stack contact on this link nearest to the point takes it.
      int best = -1;
      double best_distance = HUGE_VAL;
      for (size_t c = 0; c < attachments.size(); ++c) {
        if (attachments[c].link != static_cast<int>(body->getIndexInSkeleton())) continue;
        const double d = (frames_[c].position - contact.point).norm();
        if (d < best_distance) best = static_cast<int>(c), best_distance = d;
      }
      if (best < 0) continue;  // a link the stack has no contact on
      world_force[static_cast<size_t>(best)] += f;
      world_moment[static_cast<size_t>(best)] += (contact.point - frames_[static_cast<size_t>(best)].position).cross(f);
    }
    for (size_t c = 0; c < attachments.size(); ++c) {
      measured_[c].force = frames_[c].rotation.transpose() * world_force[c];
      measured_[c].moment = frames_[c].rotation.transpose() * world_moment[c];
    }
  }

  static Vector2d copOf(const Measured& m) { return Vector2d(-m.moment.y() / m.force.z(), m.moment.x() / m.force.z()); }

  void accumulate(double t, const Solution& solution, bool solved) {
    const auto& attachments = s_.stack.binding->attachments();
    for (size_t c = 0; c < attachments.size(); ++c) {
      Accumulator& a = acc_[c];
      const Pose& frame = frames_[c];
      const Vector3d normal0 = a.start.rotation.col(2);
      const Vector3d moved = frame.position - a.start.position;
      a.slip = std::max(a.slip, (moved - moved.dot(normal0) * normal0).norm());
      a.tilt = std::max(a.tilt, std::acos(std::clamp(frame.rotation.col(2).dot(normal0), -1.0, 1.0)));
      if (t < s_.criteria.warmup || !solved) continue;
      const ContactResult& planned = solution.contacts[c];
      const double e = planned.normal_force - measured_[c].force.z();
      a.normal_sq += e * e;
      ++a.samples;
      if (program_.contacts()[c].polygon() && planned.normal_force > kLoadedShare * weight_ &&
          measured_[c].force.z() > kLoadedShare * weight_) {
        a.cop_sq += (planned.cop - copOf(measured_[c])).squaredNorm();
        ++a.cop_samples;
      }
    }
  }

  void judge(SimulationResult& result, double worst_effort) const {
    const Criteria& k = s_.criteria;
    auto add = [&](const std::string& name, double value, double threshold, const std::string& unit) {
      result.criteria.push_back({name, value, threshold, unit, value <= threshold});
    };
    add("completed", result.completed ? 0 : 1, 0, result.completed ? "" : result.failure);
    add("distribution.unsolved_ticks", result.unsolved_ticks, 0, first_unsolved_);
    for (size_t c = 0; c < acc_.size(); ++c) {
      const std::string name = program_.contacts()[c].name();
      const Accumulator& a = acc_[c];
      add(name + ".normal_force_rms", a.samples ? std::sqrt(a.normal_sq / a.samples) / weight_ : NAN,
          k.normal_force_rms, "of body weight");
      if (program_.contacts()[c].polygon())
        add(name + ".cop_rms", a.cop_samples ? std::sqrt(a.cop_sq / a.cop_samples) : 0, k.cop_rms, "m");
      add(name + ".slip", a.slip, k.slip, "m");
      add(name + ".tilt", a.tilt * 180 / kPi, k.tilt_deg, "deg");
    }
    add("joint_effort", worst_effort, k.effort, "of the URDF limit");
    add("com_tracking", worst_com_error_, k.com_tracking, "m from the reference");
    for (CriterionResult& c : result.criteria)
      if (!std::isfinite(c.value)) c.passed = false;
  }

  void writeLog(std::ostream& log, double t, Status status, const Solution& solution, const Tracker& tracker) const {
    std::string o = "{\"t\":" + num(t) + ",\"status\":\"" + toString(status) + "\"";
    o += ",\"com\":" + vec(w_.robot->getCOM()) + ",\"com_reference\":" + vec(tracker.comReference(t));
    o += ",\"contacts\":{";
    for (size_t c = 0; c < measured_.size(); ++c) {
      const ContactResult& p = solution.contacts[c];
      o += (c ? "," : "") + std::string("\"") + program_.contacts()[c].name() + "\":{\"planned_force\":" + vec(p.force) +
           ",\"measured_force\":" + vec(measured_[c].force);
      if (program_.contacts()[c].polygon())
        o += ",\"planned_cop\":" + vec(p.cop) + ",\"measured_cop\":" +
             vec(measured_[c].force.z() > 0 ? copOf(measured_[c]) : Vector2d::Constant(NAN));
      const Pose& frame = frames_[c];
      const double yaw = std::atan2((acc_[c].start.rotation.transpose() * frame.rotation)(1, 0),
                                    (acc_[c].start.rotation.transpose() * frame.rotation)(0, 0));
      o += ",\"planned_moment\":" + vec(p.moment) + ",\"measured_moment\":" + vec(measured_[c].moment) +
           ",\"position\":" + vec(frame.position) + ",\"yaw\":" + num(yaw) + ",\"slip\":" + num(acc_[c].slip) + "}";
    }
    log << o << "}}\n";
  }

  Scenario& s_;
  Program& program_;
  SimulationWorld w_;
  std::vector<Pose> frames_;  ///< per contact, after the last step
  std::vector<Measured> measured_;
  std::vector<Accumulator> acc_;
  double weight_ = 0, height0_ = 0, worst_com_error_ = 0;
  std::string first_unsolved_;
  RobotState state_;               ///< the robot's state of the tick, as the distribution reads it
  RobotAcceleration acceleration_;  ///< the tracker's accelerations of the tick
};

}  // namespace

bool SimulationResult::passed() const {
  if (!completed) return false;
  for (const CriterionResult& c : criteria)
    if (!c.passed) return false;
  return true;
}

SimulationResult simulate(Scenario& scenario, std::ostream* log, const std::function<void(double)>& progress) {
  return Run(scenario).go(log, progress);
}

}  // namespace forcedist::simulation
