#pragma once
// A stack config (YAML) turned into an assembled program and a ready solver.
#include <memory>
#include <string>
#include <vector>

#include "forcedist/contact_switching.hpp"
#include "forcedist/program.hpp"
#include "forcedist/registry.hpp"
#include "forcedist/robot_binding.hpp"
#include "forcedist/solver.hpp"

namespace forcedist {

/// How far loading a stack goes. `ready`: every program's solver is set up
/// (what solving needs). `checked`: everything is validated that setting up
/// would meet — parameters, contacts, the terms' bindings, the solver's
/// applicability to every program (contact switching's too) — and no solver
/// is set up: the stack describes itself (`forcedist check`), it does not solve.
enum class LoadStage { checked, ready };

struct Stack {
  std::string source;                       ///< config file (or a name for in-memory text)
  Vector3d reference_point = Vector3d::Zero();  ///< world, m: default moment point of wrenches
  std::string wrenches_path;                ///< resolved against the config's folder; may be empty
  std::string motion_path;                  ///< robot stacks: default motion series (resolved); may be empty
  std::string solver_type;
  std::unique_ptr<Program> program;
  std::unique_ptr<Solver> solver;           ///< set up for `program` when stage is ready
  LoadStage stage = LoadStage::ready;
  /// With switchable contacts: the programs of every combination of their
  /// phases (solveStackInstance goes through it); null without.
  std::unique_ptr<ContactSwitching> switching;
  std::string description;                  ///< the composed stack, every value resolved
  std::shared_ptr<Robot> robot;             ///< `robot:`; null without one
  std::unique_ptr<RobotBinding> binding;    ///< the contacts on the robot's links (with a robot)
  /// `dds:`: how `forcedist serve` and `solve --publish` meet their controllers
  /// (transports/fastdds reads it; command-line options override it). Every
  /// parameter of commonDdsParams() is set, defaulted when not given; a
  /// `security` path is resolved against the config's folder.
  Params dds;

  /// `infeasibility:`: what an infeasible instance's solution carries beside
  /// its certificate (Solution::fallback).
  enum class Policy { fail, hold_last, least_violation };
  Policy policy = Policy::fail;
  struct PolicyState;
  std::shared_ptr<PolicyState> policy_state;  ///< the held answer, or the least-violation stack
};

/// Solves the stack's current instance (the numbers in `program`) at time `t`
/// (s), through its contact switching when it has one, and applies its
/// infeasibility policy. Real-time path. A stack loaded only to be checked
/// answers invalid_input.
Status solveStackInstance(Stack& stack, double t, Solution& solution) noexcept;

/// Loads, validates and assembles a stack. Plugins listed under `plugins:` are
/// loaded into `registries` first. Every error is a ConfigError starting with
/// "file:line:column: field.path:".
Stack loadStack(const std::string& path, Registries& registries, LoadStage stage = LoadStage::ready);
/// The same from YAML text; relative paths resolve against `base_dir`.
Stack loadStackFromString(const std::string& yaml_text, const std::string& source_name,
                          const std::string& base_dir, Registries& registries, LoadStage stage = LoadStage::ready);

/// Parameters shared by every contact, handled by the framework.
const std::vector<ParamSpec>& commonContactParams();
/// A contact's `friction_model:` map (FrictionModel).
const std::vector<ParamSpec>& frictionModelParams();
/// The most facets a friction pyramid may have: beyond it the rows cost more
/// than the exact cone they approach.
constexpr int kMaxPyramidFacets = 64;
/// Parameters of `robot:` handled by the framework (a robot plugin adds its own).
const std::vector<ParamSpec>& commonRobotParams();
/// Parameters of `dds:` (domain, topics, partition, transport, QoS, security).
const std::vector<ParamSpec>& commonDdsParams();
/// Parameters of `infeasibility:` (the policy for infeasible instances).
const std::vector<ParamSpec>& commonInfeasibilityParams();
/// Parameters shared by every objective term, handled by the framework.
const std::vector<ParamSpec>& commonTermParams();

}  // namespace forcedist
