#include "forcedist/stack.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "forcedist/error.hpp"
#include "forcedist/plugin_loader.hpp"
#include "forcedist/robot_binding.hpp"

namespace forcedist {
namespace fs = std::filesystem;

/// least_violation scales the stack's own terms by this: they only choose
/// among forces that leave (nearly) the same wrench unmet.
constexpr double kLeastViolationTieBreak = 1e-6;

struct Stack::PolicyState {
  Solution held;          ///< hold_last: the last feasible answer
  bool has_held = false;
  Stack nearest;          ///< least_violation: the stack with the wrench as a soft target
  Solution nearest_solution;
};

const std::vector<ParamSpec>& commonContactParams() {
  static const std::vector<ParamSpec> specs = [] {
    std::vector<ParamSpec> s;
    s.push_back(requiredParam("name", ParamType::string, "unique contact name"));
    s.push_back(requiredParam("type", ParamType::string, "contact model plugin"));
    s.push_back(optionalParam("position", ParamType::vec3,
                              "contact frame origin in world, m (required unless `link` is given)"));
    s.push_back(optionalParam("link", ParamType::string,
                              "robot link the contact is fixed to (needs `robot:`); its frame is the "
                              "link's frame times `offset: {position, rpy}`"));
    ParamSpec rpy = optionalParam("rpy", ParamType::vec3,
                                  "contact frame orientation, rad, R = Rz(yaw) Ry(pitch) Rx(roll)");
    rpy.default_value = Vector3d(Vector3d::Zero());
    s.push_back(rpy);
    ParamSpec mu = requiredNumber("friction", "Coulomb friction coefficient μ (of the exact cone, or of the pyramid that friction_model gives)");
    mu.min = 0;
    mu.min_exclusive = true;
    s.push_back(mu);
    ParamSpec model = optionalParam("friction_model", ParamType::string,
                                    "cone (exact), pyramid, or a map {type: pyramid, facets: 4, inner: true} (below)");
    model.default_value = std::string("cone");
    s.push_back(model);
    s.push_back(nonNegativeNumber("min_normal_force", 0.0, "lower bound on Σ fz, N"));
    ParamSpec max = optionalParam("max_normal_force", ParamType::number, "upper bound on Σ fz, N");
    max.min = 0;
    s.push_back(max);
    s.push_back(optionalParam("effort_point", ParamType::vec3,
                              "point whose moment ankle_effort penalises (e.g. ankle), local frame, m; "
                              "or {joint: NAME}, that joint's origin (needs `robot:`)"));
    s.push_back(boolParam("switchable", false,
                          "may be made and broken per instance (a series' NAME.active column, a request's "
                          "active flag); docs/switching.md"));
    s.push_back(nonNegativeNumber("ramp_time", 0.0,
                                  "s over which a made or broken contact's normal force limit ramps between 0 "
                                  "and its full value (> 0 makes the contact switchable)"));
    s.push_back(boolParam("active", true, "a switchable contact's state before the first instance"));
    s.push_back(boolParam("managed", false,
                          "a point contact whose force is imposed per instance (a series' NAME.fx/fy/fz columns, "
                          "contact frame) and subtracted from the target instead of optimised; docs/switching.md"));
    return s;
  }();
  return specs;
}

const std::vector<ParamSpec>& commonTermParams() {
  static const std::vector<ParamSpec> specs = [] {
    std::vector<ParamSpec> s;
    s.push_back(requiredParam("type", ParamType::string, "objective term plugin"));
    s.push_back(optionalParam("name", ParamType::string, "unique term name (default: the type)"));
    s.push_back(nonNegativeNumber("weight", 1.0, "multiplier of the term"));
    return s;
  }();
  return specs;
}

const std::vector<ParamSpec>& commonDdsParams() {
  static const std::vector<ParamSpec> specs = [] {
    std::vector<ParamSpec> s;
    ParamSpec domain = intParam("domain", 0, "DDS domain id");
    domain.min = 0;
    domain.max = 232;
    s.push_back(domain);
    ParamSpec prefix = optionalParam("prefix", ParamType::string, "topic prefix: PREFIX + requests, PREFIX + solutions");
    prefix.default_value = std::string("forcedist/");
    s.push_back(prefix);
    ParamSpec partition = optionalParam("partition", ParamType::string, "DDS partition, e.g. one per robot on a shared domain");
    partition.default_value = std::string();
    s.push_back(partition);
    ParamSpec transport = optionalParam("transport", ParamType::string, "udp or shm (shared memory; discovery stays on UDP)");
    transport.default_value = std::string("udp");
    s.push_back(transport);
    s.push_back(boolParam("allow_remote", false, "every network interface (default: loopback only)"));
    s.push_back(boolParam("ros2", false, "ROS 2 naming: rt/ topics, forcedist::msg::dds_::*_ types"));
    s.push_back(nonNegativeNumber("deadline_ms", 0, "solution deadline offered to consumers (0: none)"));
    s.push_back(positiveNumber("liveliness_ms", 1000, "liveliness lease: a dead node is noticed within it"));
    ParamSpec security = optionalParam("security", ParamType::string,
                                       "DDS Security credentials DIR/NAME (scripts/make-dds-security.sh), "
                                       "relative to the config file; none: no security");
    security.default_value = std::string();
    s.push_back(security);
    return s;
  }();
  return specs;
}

const std::vector<ParamSpec>& commonInfeasibilityParams() {
  static const std::vector<ParamSpec> specs = [] {
    std::vector<ParamSpec> s;
    ParamSpec policy = optionalParam("policy", ParamType::string,
                                     "fail, hold_last (the last feasible answer) or least_violation (the forces "
                                     "closest to the wrench), given beside the certificate");
    policy.default_value = std::string("fail");
    s.push_back(policy);
    s.push_back(positiveNumber("force_weight", 1.0, "least_violation: weight of the unmet force squared, per N²"));
    s.push_back(positiveNumber("moment_weight", 1.0, "least_violation: weight of the unmet moment squared, per (N·m)²"));
    return s;
  }();
  return specs;
}

const std::vector<ParamSpec>& frictionModelParams() {
  static const std::vector<ParamSpec> specs = [] {
    std::vector<ParamSpec> s;
    ParamSpec type = optionalParam("type", ParamType::string,
                                   "cone (one second-order cone per force) or pyramid (linear rows per force)");
    type.default_value = std::string("cone");
    s.push_back(type);
    ParamSpec facets = intParam("facets", 4, "pyramid: number of facets k (4: |fx|, |fy| ≤ c μ fz)");
    facets.min = 3;
    facets.max = kMaxPyramidFacets;
    s.push_back(facets);
    s.push_back(boolParam("inner", true,
                          "pyramid: inscribed in the cone (c = cos(π/k), never more friction than μ); false: "
                          "circumscribed (c = 1, never less)"));
    return s;
  }();
  return specs;
}

const std::vector<ParamSpec>& commonRobotParams() {
  static const std::vector<ParamSpec> specs = [] {
    std::vector<ParamSpec> s;
    ParamSpec type = optionalParam("type", ParamType::string, "robot plugin");
    type.default_value = std::string("dart");
    s.push_back(type);
    s.push_back(requiredParam("urdf", ParamType::string, "the robot's URDF, relative to the config file"));
    ParamSpec gravity = optionalParam("gravity", ParamType::vec3, "m/s², world frame");
    gravity.default_value = RobotSpec().gravity;
    s.push_back(gravity);
    s.push_back(nonNegativeNumber("default_link_mass", RobotSpec().default_link_mass,
                                  "kg of a URDF link without <inertial>"));
    // `packages: {NAME: FOLDER}` is a map, read by the loader: listed here for `forcedist plugins`.
    s.push_back(optionalParam("packages", ParamType::string_list,
                              "map NAME: FOLDER resolving package://NAME/ URIs, relative to the config file"));
    return s;
  }();
  return specs;
}

namespace {

/// The programs of contact switching's combinations: the stack's terms (each
/// bound again), over the contacts that are not off. A term left with nothing to act
/// on (its contacts all off) is left out of that combination; a combination
/// with no term left cannot be solved and says so.
ContactSwitching::VariantFactory switchingVariants(const Program& stack_program,
                                                   std::function<std::unique_ptr<Solver>()> solver_of,
                                                   std::shared_ptr<const Robot> robot, LoadStage stage) {
  std::vector<TermItem> items;  // the terms, without their bindings to the stack's program
  for (const TermItem& item : stack_program.terms()) items.push_back(TermItem{item.name, item.type, item.weight, item.term});
  return [items, solver_of, robot, stage](std::vector<ContactModel> contacts, std::vector<std::string> off) {
    std::string off_list;
    for (const std::string& name : off) off_list += (off_list.empty() ? "" : ", ") + name;
    const std::string when = off.empty() ? std::string("while ramping") : "with " + off_list + " off";
    std::vector<bool> dropped(items.size(), false);
    ContactSwitching::Variant variant;
    for (;;) {
      std::vector<TermItem> fresh;
      std::vector<size_t> original;
      for (size_t k = 0; k < items.size(); ++k)
        if (!dropped[k]) {
          fresh.push_back(items[k]);
          original.push_back(k);
        }
      if (fresh.empty()) {
        variant.why_not = when + ", no objective term has a contact left to act on";
        return variant;
      }
      try {
        variant.program = std::make_unique<Program>(contacts, std::move(fresh), robot, off);
        break;
      } catch (const TermBindError& e) {
        dropped[original[static_cast<size_t>(e.term())]] = true;
      }
    }
    variant.solver = solver_of();
    if (std::string why = variant.solver->whyNotApplicable(*variant.program); !why.empty())
      variant.why_not = when + ", the solver cannot take the program: " + why;
    else if (stage == LoadStage::ready)
      variant.solver->setup(*variant.program);
    return variant;
  };
}

std::string childPath(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

class Loader {
 public:
  Loader(std::string source, std::string base_dir, Registries& registries, LoadStage stage)
      : source_(std::move(source)), base_dir_(std::move(base_dir)), registries_(registries), stage_(stage) {}

  Stack load(const YAML::Node& root);

 private:
  /// What the stages of load() hand on to the program and each other.
  struct Staged {
    std::ostringstream description;
    std::vector<ContactModel> models;
    std::vector<ContactAttachment> attachments;
    std::set<std::string> contact_names, term_names;
    std::vector<TermItem> items;
  };
  void loadPlugins(const YAML::Node& plugins, std::ostream& description);
  void loadStackKeys(const YAML::Node& root, Stack& stack, std::ostream& description);
  void loadContact(const YAML::Node& node, size_t i, Stack& stack, Staged& staged);
  ContactCommon contactCommon(const YAML::Node& node, const std::string& path, Params& params, Stack& stack,
                              Staged& staged);
  void loadTerm(const YAML::Node& node, size_t i, Staged& staged);
  void loadSolver(const YAML::Node& solver_node, const YAML::Node& contacts, Stack& stack, Staged& staged);
  void describeProgram(const Stack& stack, std::ostream& description) const;
  void loadDds(const YAML::Node& node, Stack& stack, std::ostream& description);
  void loadPolicy(const YAML::Node& root, Stack& stack, std::ostream& description);
  void loadRobot(const YAML::Node& node, Stack& stack, std::ostream& description);
  FrictionModel frictionModel(const YAML::Node& node, const std::string& path) const;
  /// A contact's frame on the robot from `link` and `offset:`, and a joint-named effort point.
  ContactAttachment attach(const YAML::Node& node, const std::string& path, const std::string& link,
                           const Robot& robot) const;
  Vector3d jointEffortPoint(const YAML::Node& node, const std::string& path,
                            const ContactAttachment& attachment, const Robot& robot) const;

  [[noreturn]] void fail(const YAML::Node& node, const std::string& path,
                         const std::string& message) const {
    std::ostringstream out;
    out << source_;
    if (node.IsDefined() && node.Mark().line >= 0)
      out << ':' << node.Mark().line + 1 << ':' << node.Mark().column + 1;
    out << ": " << (path.empty() ? "" : path + ": ") << message;
    throw ConfigError(out.str());
  }

  std::string resolve(const std::string& relative) const {
    const fs::path p(relative);
    return p.is_absolute() ? p.string() : (fs::path(base_dir_) / p).lexically_normal().string();
  }

  // Also refuses what yaml-cpp reads as keys but forcedist cannot: merge
  // keys (yaml-cpp keeps `<<` as a plain key) and lists or maps as keys.
  void requireMap(const YAML::Node& node, const std::string& path) const {
    if (!node.IsMap()) fail(node, path, "expected a map of key: value");
    for (const auto& entry : node) {
      if (!entry.first.IsScalar()) fail(entry.first, path, "a key must be a plain name, not a list or a map");
      if (entry.first.Scalar() == "<<")
        fail(entry.first, childPath(path, "<<"), "YAML merge keys are not read: write the fields out");
    }
  }
  void checkKeys(const YAML::Node& map, const std::set<std::string>& known,
                 const std::string& path) const;
  double readNumber(const YAML::Node& node, const std::string& path) const;
  ParamValue readValue(const YAML::Node& node, const ParamSpec& spec, const std::string& path) const;
  /// `where`: the node a missing parameter is reported at (default: `map`).
  Params readParams(const YAML::Node& map, const std::vector<ParamSpec>& specs,
                    const std::string& path, const YAML::Node* where = nullptr) const;
  /// readParams over `map` without the entries `skip` takes (fields read by
  /// hand: maps such as `offset:`); errors still point into `map`.
  template <class Skip>
  Params readParamsExcept(const YAML::Node& map, const std::vector<ParamSpec>& specs, const std::string& path,
                          Skip skip) const {
    YAML::Node plain(YAML::NodeType::Map);
    for (const auto& entry : map) {
      if (!entry.first.IsScalar()) fail(entry.first, path, "a key must be a plain name, not a list or a map");
      if (!skip(entry.first.as<std::string>(), entry.second)) plain[entry.first] = entry.second;
    }
    return readParams(plain, specs, path, &map);
  }
  static void describeParams(std::ostream& out, const std::vector<ParamSpec>& specs,
                             const Params& params, const std::set<std::string>& skip);

  /// The plugin named by `node`'s `type:` (or `fallback` when it has none).
  template <class BuildFn>
  const PluginInfo<BuildFn>& pluginFor(const YAML::Node& node, const std::string& path,
                                       const Registry<BuildFn>& registry,
                                       const char* fallback = nullptr) const {
    const YAML::Node type_node = node["type"];
    if (type_node && !type_node.IsScalar()) fail(type_node, path + ".type", "expected a plugin name");
    if (!type_node && !fallback) fail(node, path + ".type", "missing " + registry.kind() + " type");
    const std::string type = type_node ? type_node.Scalar() : fallback;
    if (!registry.has(type))
      fail(type_node ? type_node : node, path + ".type",
           "unknown " + registry.kind() + " '" + type + "'; available: " + joinNames(registry.names()));
    return registry.get(type);
  }

  /// Runs a plugin's builder; its errors point at the field it names, or at `node`.
  template <class Build>
  auto buildAt(const YAML::Node& node, const std::string& path, Build&& build) const {
    try {
      return build();
    } catch (const ParamError& e) {
      const YAML::Node field = node[e.field()];
      fail(field ? field : node, childPath(path, e.field()), e.what());
    } catch (const std::exception& e) {
      fail(node, path, e.what());
    }
  }

  std::string source_, base_dir_;
  Registries& registries_;
  LoadStage stage_;
};

void Loader::checkKeys(const YAML::Node& map, const std::set<std::string>& known,
                       const std::string& path) const {
  std::set<std::string> seen;
  for (const auto& entry : map) {
    if (!entry.first.IsScalar()) fail(entry.first, path, "a key must be a plain name, not a list or a map");
    const std::string key = entry.first.as<std::string>();
    if (key == "<<") fail(entry.first, childPath(path, key), "YAML merge keys are not read: write the fields out");
    if (!seen.insert(key).second) fail(entry.first, childPath(path, key), "duplicate key");
    if (!known.count(key)) {
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      fail(entry.first, childPath(path, key), "unknown key; expected one of: " + list);
    }
  }
}

/// The largest magnitude a config number may have: the parameters are N, m,
/// s and weights, which the objective squares and multiplies; beyond this a
/// number is a unit or typing mistake, and would overflow where it is squared.
constexpr double kLargestConfigNumber = 1e9;

double Loader::readNumber(const YAML::Node& node, const std::string& path) const {
  double v = 0;
  if (!node.IsScalar() || !YAML::convert<double>::decode(node, v))
    fail(node, path, "expected a number");
  if (std::isnan(v)) fail(node, path, "NaN is not allowed");
  if (!std::isfinite(v)) fail(node, path, "must be finite");
  if (std::abs(v) > kLargestConfigNumber) {
    char message[160];
    std::snprintf(message, sizeof message, "%g is beyond ±%g (N, m, s and weights; squared in the objective)", v,
                  kLargestConfigNumber);
    fail(node, path, message);
  }
  return v;
}

ParamValue Loader::readValue(const YAML::Node& node, const ParamSpec& spec,
                             const std::string& path) const {
  auto readVec = [&](const YAML::Node& n, int size, const std::string& p) {
    if (!n.IsSequence() || static_cast<int>(n.size()) != size)
      fail(n, p, "expected a list of " + std::to_string(size) + " numbers");
    Eigen::VectorXd v(size);
    for (int i = 0; i < size; ++i) {
      v[i] = readNumber(n[i], p + "[" + std::to_string(i) + "]");
      if (!std::isfinite(v[i])) fail(n[i], p + "[" + std::to_string(i) + "]", "must be finite");
    }
    return v;
  };
  auto checkRange = [&](double v) {
    if (v < spec.min || (spec.min_exclusive && v == spec.min))
      fail(node, path, "must be " + std::string(spec.min_exclusive ? "> " : "≥ ") +
                           std::to_string(spec.min) + ", got " + std::to_string(v));
    if (v > spec.max) fail(node, path, "must be ≤ " + std::to_string(spec.max));
  };
  switch (spec.type) {
    case ParamType::number: {
      const double v = readNumber(node, path);
      checkRange(v);
      return v;
    }
    case ParamType::integer: {
      int v = 0;
      if (!node.IsScalar() || !YAML::convert<int>::decode(node, v))
        fail(node, path, "expected an integer");
      checkRange(v);
      return v;
    }
    case ParamType::boolean: {
      bool v = false;
      if (!node.IsScalar() || !YAML::convert<bool>::decode(node, v))
        fail(node, path, "expected true or false");
      return v;
    }
    case ParamType::string:
      if (!node.IsScalar() || node.Scalar().empty()) fail(node, path, "expected a non-empty string");
      return node.Scalar();
    case ParamType::vec2: return Vector2d(readVec(node, 2, path));
    case ParamType::vec3: return Vector3d(readVec(node, 3, path));
    case ParamType::vec2_list: {
      if (!node.IsSequence()) fail(node, path, "expected a list of [x, y] pairs");
      std::vector<Vector2d> list;
      for (size_t i = 0; i < node.size(); ++i)
        list.emplace_back(readVec(node[i], 2, path + "[" + std::to_string(i) + "]"));
      return list;
    }
    case ParamType::string_list: {
      if (!node.IsSequence()) fail(node, path, "expected a list of names");
      std::vector<std::string> list;
      for (size_t i = 0; i < node.size(); ++i) {
        if (!node[i].IsScalar()) fail(node[i], path + "[" + std::to_string(i) + "]", "expected a name");
        list.push_back(node[i].Scalar());
      }
      return list;
    }
  }
  fail(node, path, "unsupported parameter type");
}

Params Loader::readParams(const YAML::Node& map, const std::vector<ParamSpec>& specs,
                          const std::string& path, const YAML::Node* where) const {
  std::set<std::string> known;
  for (const ParamSpec& spec : specs) known.insert(spec.name);
  checkKeys(map, known, path);
  Params params;
  for (const ParamSpec& spec : specs) {
    const YAML::Node node = map[spec.name];
    if (node && !node.IsNull())
      params.set(spec.name, readValue(node, spec, childPath(path, spec.name)));
    else if (spec.required)
      fail(where ? *where : map, childPath(path, spec.name), "missing (required: " + spec.doc + ")");
    else
      params.set(spec.name, spec.default_value);
  }
  return params;
}

void Loader::describeParams(std::ostream& out, const std::vector<ParamSpec>& specs,
                            const Params& params, const std::set<std::string>& skip) {
  for (const ParamSpec& spec : specs) {
    if (skip.count(spec.name) || !params.has(spec.name)) continue;
    // Reuse the default printer for the resolved value.
    ParamSpec shown = spec;
    shown.required = false;
    shown.default_value = params.value(spec.name);
    out << ' ' << spec.name << '=' << shown.defaultText();
  }
}

FrictionModel Loader::frictionModel(const YAML::Node& node, const std::string& path) const {
  FrictionModel model;
  std::string type;
  Params params;
  if (node.IsScalar()) {  // `friction_model: pyramid`: the defaults of the map
    type = node.Scalar();
    params = readParams(YAML::Node(YAML::NodeType::Map), frictionModelParams(), path);
  } else {
    requireMap(node, path);
    params = readParams(node, frictionModelParams(), path);
    type = params.string("type");
  }
  if (type == "cone") {
    for (const char* key : {"facets", "inner"})
      if (node.IsMap() && node[key]) fail(node[key], path + "." + key, "only a pyramid has facets (type: pyramid)");
    return model;
  }
  if (type != "pyramid")
    fail(node.IsMap() && node["type"] ? node["type"] : node, node.IsMap() ? path + ".type" : path,
         "expected cone or pyramid, not '" + type + "'");
  model.kind = FrictionModel::Kind::pyramid;
  model.facets = params.integer("facets");
  model.inner = params.boolean("inner");
  return model;
}

void Loader::loadDds(const YAML::Node& node, Stack& stack, std::ostream& description) {
  const bool given = node && !node.IsNull();
  if (given) requireMap(node, "dds");
  const YAML::Node empty(YAML::NodeType::Map);
  stack.dds = readParams(given ? node : empty, commonDdsParams(), "dds");
  const std::string& transport = stack.dds.string("transport");
  if (transport != "udp" && transport != "shm")
    fail(node["transport"], "dds.transport", "expected udp or shm, not '" + transport + "'");
  if (!stack.dds.string("security").empty())
    stack.dds.set("security", fs::absolute(resolve(stack.dds.string("security"))).lexically_normal().string());
  if (given) {
    description << "dds";
    describeParams(description, commonDdsParams(), stack.dds, {});
    description << '\n';
  }
}

void Loader::loadPolicy(const YAML::Node& root, Stack& stack, std::ostream& description) {
  const YAML::Node node = root["infeasibility"];
  if (!node || node.IsNull()) return;
  requireMap(node, "infeasibility");
  const Params params = readParams(node, commonInfeasibilityParams(), "infeasibility");
  const std::string& kind = params.string("policy");
  description << "infeasibility: " << kind;
  if (kind == "fail") {
    description << '\n';
    return;
  }
  auto state = std::make_shared<Stack::PolicyState>();
  if (kind == "hold_last") {
    stack.policy = Stack::Policy::hold_last;
    state->held = makeSolution(*stack.program);
  } else if (kind == "least_violation") {
    stack.policy = Stack::Policy::least_violation;
    // The same stack with the wrench as a soft target: a wrench_tracking term
    // with the policy's weights, the stack's own terms scaled down to break ties.
    YAML::Node soft = YAML::Clone(root);
    for (const char* key : {"infeasibility", "dds", "plugins"}) soft.remove(key);  // plugins: already loaded
    YAML::Node terms = soft["objectives"];
    for (size_t i = 0; i < terms.size(); ++i) {
      const double weight = terms[i]["weight"] ? terms[i]["weight"].as<double>() : 1.0;
      terms[i]["weight"] = weight * kLeastViolationTieBreak;
    }
    YAML::Node unmet(YAML::NodeType::Map);
    unmet["type"] = "wrench_tracking";
    unmet["name"] = "infeasibility.least_violation";
    unmet["force_weight"] = params.number("force_weight");
    unmet["moment_weight"] = params.number("moment_weight");
    terms.push_back(unmet);
    try {
      state->nearest = Loader(source_, base_dir_, registries_, stage_).load(soft);
    } catch (const ConfigError& e) {
      fail(node["policy"], "infeasibility.policy", std::string("least_violation needs the stack with its wrench soft: ") + e.what());
    }
    state->nearest_solution = makeSolution(*state->nearest.program);
    description << " force_weight=" << params.number("force_weight") << " moment_weight=" << params.number("moment_weight");
  } else {
    fail(node["policy"], "infeasibility.policy", "expected fail, hold_last or least_violation, not '" + kind + "'");
  }
  description << '\n';
  stack.policy_state = std::move(state);
}

void Loader::loadRobot(const YAML::Node& node, Stack& stack, std::ostream& description) {
  requireMap(node, "robot");
  const auto& plugin = pluginFor(node, "robot", registries_.robots, "dart");
  std::vector<ParamSpec> specs;
  for (const ParamSpec& spec : commonRobotParams())
    if (spec.name != "packages") specs.push_back(spec);
  specs.insert(specs.end(), plugin.params.begin(), plugin.params.end());
  const Params params = readParamsExcept(node, specs, "robot", [](const std::string& key, const YAML::Node&) {
    return key == "packages";
  });
  RobotSpec spec;
  spec.urdf = fs::absolute(resolve(params.string("urdf"))).lexically_normal().string();
  spec.gravity = params.vec3("gravity");
  spec.default_link_mass = params.number("default_link_mass");
  if (const YAML::Node packages = node["packages"]; packages && !packages.IsNull()) {
    if (!packages.IsMap()) fail(packages, "robot.packages", "expected a map of NAME: FOLDER");
    for (const auto& entry : packages) {
      if (!entry.first.IsScalar()) fail(entry.first, "robot.packages", "a key must be a plain name, not a list or a map");
      const std::string name = entry.first.as<std::string>();
      if (!entry.second.IsScalar()) fail(entry.second, "robot.packages." + name, "expected a folder path");
      const std::string dir = fs::absolute(resolve(entry.second.Scalar())).lexically_normal().string();
      if (!fs::is_directory(dir)) fail(entry.second, "robot.packages." + name, "not a folder: " + dir);
      spec.packages[name] = dir;
    }
  }
  stack.robot = buildAt(node, "robot", [&] { return plugin.build(spec, params); });
  RobotState nominal;  // base at the world origin, every joint at zero: where contacts start
  nominal.joint_positions = VectorXd::Zero(stack.robot->numJoints());
  nominal.joint_velocities = VectorXd::Zero(stack.robot->numJoints());
  stack.robot->setState(nominal);
  char mass[32];
  std::snprintf(mass, sizeof mass, "%.2f", stack.robot->totalMass());
  description << "robot " << spec.urdf << ": " << plugin.name << ", " << stack.robot->numJoints()
              << " joints, " << stack.robot->linkNames().size() << " links, " << mass << " kg\n"
              << "robot joints, in state and torque order: " << joinNames(stack.robot->jointNames()) << '\n';
}

ContactAttachment Loader::attach(const YAML::Node& node, const std::string& path, const std::string& link,
                                 const Robot& robot) const {
  ContactAttachment a;
  a.link = robot.findLink(link);
  if (a.link < 0)
    fail(node["link"], path + ".link", "the robot has no link '" + link + "'; links are: " + joinNames(robot.linkNames()));
  if (const YAML::Node offset = node["offset"]; offset && !offset.IsNull()) {
    requireMap(offset, path + ".offset");
    std::vector<ParamSpec> specs = {optionalParam("position", ParamType::vec3, "in the link frame, m"),
                                    optionalParam("rpy", ParamType::vec3, "rad, relative to the link frame")};
    for (ParamSpec& spec : specs) spec.default_value = Vector3d(Vector3d::Zero());
    const Params params = readParams(offset, specs, path + ".offset");
    a.offset = Pose::fromRpy(params.vec3("position"), params.vec3("rpy"));
  }
  return a;
}

Vector3d Loader::jointEffortPoint(const YAML::Node& node, const std::string& path,
                                  const ContactAttachment& attachment, const Robot& robot) const {
  const Params params = readParams(node, {requiredParam("joint", ParamType::string, "a joint of the robot")}, path);
  const std::string name = params.string("joint");
  const int joint = robot.findJoint(name);
  if (joint < 0)
    fail(node["joint"], path + ".joint", "the robot has no joint '" + name + "'; joints are: " + joinNames(robot.jointNames()));
  // The joint's origin in the contact frame, at the nominal state (fixed while
  // the joint's child is the contact's link or rigidly attached to it).
  const Pose contact = robot.linkPose(attachment.link) * attachment.offset;
  const Pose frame = robot.linkPose(robot.jointChildLink(joint)) * robot.jointFrameInChild(joint);
  return contact.rotation.transpose() * (frame.position - contact.position);
}

// A stack is read in stages, each adding to `stack` and `description` (what
// `forcedist check` prints): plugins and the stack-wide keys, the contacts,
// the objective terms, the program they make, the solver, then what the
// program is.
Stack Loader::load(const YAML::Node& root) {
  requireMap(root, "");
  checkKeys(root, {"reference_point", "contacts", "objectives", "solver", "plugins", "wrenches", "robot", "motion", "dds",
                   "infeasibility"}, "");
  Stack stack;
  stack.source = source_;
  stack.stage = stage_;
  Staged staged;
  loadPlugins(root["plugins"], staged.description);
  loadStackKeys(root, stack, staged.description);

  const YAML::Node contacts = root["contacts"];
  if (!contacts || !contacts.IsSequence() || contacts.size() == 0)
    fail(contacts ? contacts : root, "contacts", "expected a non-empty list of contacts");
  for (size_t i = 0; i < contacts.size(); ++i) loadContact(contacts[i], i, stack, staged);

  const YAML::Node objectives = root["objectives"];
  if (!objectives || !objectives.IsSequence() || objectives.size() == 0)
    fail(objectives ? objectives : root, "objectives", "expected a non-empty list of objective terms");
  for (size_t i = 0; i < objectives.size(); ++i) loadTerm(objectives[i], i, staged);

  try {
    stack.program = std::make_unique<Program>(std::move(staged.models), std::move(staged.items), stack.robot);
  } catch (const TermBindError& e) {
    const YAML::Node node = objectives[e.term()];
    const std::string path = "objectives[" + std::to_string(e.term()) + "]";
    const YAML::Node field = e.field().empty() ? YAML::Node() : node[e.field()];
    fail(field ? field : node, e.field().empty() ? path : childPath(path, e.field()), e.what());
  }
  if (stack.robot) stack.binding = std::make_unique<RobotBinding>(stack.robot, std::move(staged.attachments));

  loadSolver(root["solver"], contacts, stack, staged);
  loadPolicy(root, stack, staged.description);
  describeProgram(stack, staged.description);
  stack.description = staged.description.str();
  return stack;
}

void Loader::loadPlugins(const YAML::Node& plugins, std::ostream& description) {
  if (!plugins || plugins.IsNull()) return;
  if (!plugins.IsSequence()) fail(plugins, "plugins", "expected a list of shared-library paths");
  for (size_t i = 0; i < plugins.size(); ++i) {
    const std::string path = "plugins[" + std::to_string(i) + "]";
    if (!plugins[i].IsScalar()) fail(plugins[i], path, "expected a library path");
    const std::string library = resolve(plugins[i].Scalar());
    try {
      loadPlugin(library, registries_);
    } catch (const std::exception& e) {
      fail(plugins[i], path, e.what());
    }
    description << "plugin " << library << '\n';
  }
}

// reference_point, wrenches, robot, motion, dds.
void Loader::loadStackKeys(const YAML::Node& root, Stack& stack, std::ostream& description) {
  if (const YAML::Node ref = root["reference_point"]; ref && !ref.IsNull()) {
    ParamSpec spec = requiredParam("reference_point", ParamType::vec3, "");
    stack.reference_point = std::get<Vector3d>(readValue(ref, spec, "reference_point"));
  }
  if (const YAML::Node wrenches = root["wrenches"]; wrenches && !wrenches.IsNull()) {
    if (!wrenches.IsScalar()) fail(wrenches, "wrenches", "expected a CSV file path");
    stack.wrenches_path = resolve(wrenches.Scalar());
  }
  if (const YAML::Node robot = root["robot"]; robot && !robot.IsNull()) loadRobot(robot, stack, description);
  if (const YAML::Node motion = root["motion"]; motion && !motion.IsNull()) {
    if (!motion.IsScalar()) fail(motion, "motion", "expected a CSV file path");
    if (!stack.robot) fail(motion, "motion", "a motion series needs `robot:` in the stack");
    stack.motion_path = resolve(motion.Scalar());
  }
  loadDds(root["dds"], stack, description);
}

void Loader::loadContact(const YAML::Node& node, size_t i, Stack& stack, Staged& staged) {
  std::string path = "contacts[" + std::to_string(i) + "]";
  requireMap(node, path);
  const auto& plugin = pluginFor(node, path, registries_.contacts);
  std::vector<ParamSpec> specs = commonContactParams();
  specs.insert(specs.end(), plugin.params.begin(), plugin.params.end());
  if (node["name"] && node["name"].IsScalar()) path += " (" + node["name"].Scalar() + ")";
  // `offset:` and `effort_point: {joint: …}` are maps: read here, not as parameters.
  Params params = readParamsExcept(node, specs, path, [](const std::string& key, const YAML::Node& value) {
    return key == "offset" || (key == "effort_point" && value.IsMap()) || (key == "friction_model" && value.IsMap());
  });
  const ContactCommon common = contactCommon(node, path, params, stack, staged);
  staged.models.push_back(buildAt(node, path, [&] { return plugin.build(common, params); }));
  const ContactModel& model = staged.models.back();
  if (common.managed && (model.numForces() != 1 || model.numVariables() != 3))
    fail(node["managed"], path + ".managed",
         "only a point-like contact (one force, no other variables) can be managed (its imposed force is "
         "one 3D force), not a " + plugin.name + " contact");

  std::ostream& description = staged.description;
  description << "contact " << common.name << ": " << plugin.name << ", " << staged.models.back().numForces()
              << " force point(s)";
  for (const ContactExtras::Variable& extra : staged.models.back().extras().variables)
    description << " + " << extra.name;
  description << ';';
  if (params.has("link")) {
    describeParams(description, specs, params, {"name", "type", "rpy", "effort_point"});
    const Pose& offset = staged.attachments.back().offset;
    const Eigen::IOFormat list(Eigen::StreamPrecision, Eigen::DontAlignCols, ", ", ", ", "", "", "[", "]");
    description << " offset.position=" << offset.position.transpose().format(list);
    if (common.effort_point) description << " effort_point=" << common.effort_point->transpose().format(list);
  } else {
    describeParams(description, specs, params, {"name", "type"});
  }
  description << '\n';
}

// The fields every contact shares, checked against each other and the robot
// (a contact on a link gets its attachment in staged.attachments). Writes
// back into `params` what the composed stack shows.
ContactCommon Loader::contactCommon(const YAML::Node& node, const std::string& path, Params& params, Stack& stack,
                                    Staged& staged) {
  ContactCommon common;
  common.name = params.string("name");
  if (common.name.find_first_of(",\"\n\r") != std::string::npos)
    fail(node["name"], path + ".name", "a contact name may not hold a comma, a quote or a line break (it heads CSV columns)");
  if (!staged.contact_names.insert(common.name).second)
    fail(node["name"], path + ".name", "duplicate contact name '" + common.name + "'");
  if (params.has("link")) {
    if (!stack.robot) fail(node["link"], path + ".link", "a contact on a link needs `robot:` in the stack");
    for (const char* key : {"position", "rpy"})
      if (node[key]) fail(node[key], path + "." + key, std::string("give either `link` (with `offset: {position, rpy}`) or `") + key + "`, not both");
    staged.attachments.push_back(attach(node, path, params.string("link"), *stack.robot));
    common.pose = stack.robot->linkPose(staged.attachments.back().link) * staged.attachments.back().offset;
  } else {
    if (stack.robot)
      fail(node, path + ".link", "missing: with `robot:` every contact is fixed to a link (`link: NAME`)");
    if (node["offset"]) fail(node["offset"], path + ".offset", "`offset` needs `link`");
    if (!params.has("position")) fail(node, path + ".position", "missing (required: contact frame origin in world, m)");
    common.pose = Pose::fromRpy(params.vec3("position"), params.vec3("rpy"));
  }
  common.friction = params.number("friction");
  if (node["friction_model"]) {
    common.friction_model = frictionModel(node["friction_model"], path + ".friction_model");
    params.set("friction_model", common.friction_model.name());  // as the composed stack shows it
  }
  common.min_normal_force = params.number("min_normal_force");
  if (params.has("max_normal_force")) {
    common.max_normal_force = params.number("max_normal_force");
    if (common.max_normal_force < common.min_normal_force)
      fail(node["max_normal_force"], path + ".max_normal_force", "must be ≥ min_normal_force");
  }
  common.ramp_time = params.number("ramp_time");
  common.switchable = params.boolean("switchable") || common.ramp_time > 0;
  params.set("switchable", common.switchable);  // as the composed stack shows it
  common.active = params.boolean("active");
  if (!common.active && !common.switchable)
    fail(node["active"], path + ".active", "a contact that starts inactive must be switchable (switchable: true)");
  common.managed = params.boolean("managed");
  if (common.managed && common.switchable)
    fail(node["managed"], path + ".managed", "a managed contact is not switchable: impose a zero force to release it");
  if (params.has("effort_point")) common.effort_point = params.vec3("effort_point");
  if (node["effort_point"] && node["effort_point"].IsMap()) {
    if (staged.attachments.empty() || !params.has("link"))
      fail(node["effort_point"], path + ".effort_point", "{joint: …} needs the contact on a robot link");
    common.effort_point = jointEffortPoint(node["effort_point"], path + ".effort_point", staged.attachments.back(), *stack.robot);
  }
  return common;
}

void Loader::loadTerm(const YAML::Node& node, size_t i, Staged& staged) {
  const std::string path = "objectives[" + std::to_string(i) + "]";
  requireMap(node, path);
  const auto& plugin = pluginFor(node, path, registries_.objectives);
  const std::string& type = plugin.name;
  std::vector<ParamSpec> specs = commonTermParams();
  specs.insert(specs.end(), plugin.params.begin(), plugin.params.end());
  const Params params = readParams(node, specs, path);
  TermItem item;
  item.type = type;
  item.name = params.has("name") ? params.string("name") : type;
  if (!staged.term_names.insert(item.name).second)
    fail(node, path + ".name", "duplicate term name '" + item.name + "' (give the second one a `name:`)");
  item.weight = params.number("weight");
  item.term = buildAt(node, path, [&] { return plugin.build(params); });
  staged.description << "term " << item.name << ": " << type << ";";
  describeParams(staged.description, specs, params, {"type", "name"});
  staged.description << '\n';
  staged.items.push_back(std::move(item));
}

// The solver, set up for the program; with switchable or managed contacts,
// the programs and solvers of their other states.
void Loader::loadSolver(const YAML::Node& solver_node, const YAML::Node& contacts, Stack& stack, Staged& staged) {
  if (solver_node && !solver_node.IsNull()) requireMap(solver_node, "solver");
  YAML::Node solver_map = solver_node && solver_node.IsMap() ? solver_node : YAML::Node(YAML::NodeType::Map);
  const auto& plugin = pluginFor(solver_map, "solver", registries_.solvers, "interior_point");
  const std::string& type = plugin.name;
  std::vector<ParamSpec> specs = plugin.params;
  ParamSpec type_spec = optionalParam("type", ParamType::string, "solver plugin");
  specs.insert(specs.begin(), type_spec);
  const Params params = readParams(solver_map, specs, "solver");
  stack.solver = buildAt(solver_map, "solver", [&] { return plugin.build(params); });
  if (const std::string why = stack.solver->whyNotApplicable(*stack.program); !why.empty())
    fail(solver_map, "solver.type", "solver '" + type + "' cannot take this stack: " + why);
  try {
    if (stage_ == LoadStage::ready) stack.solver->setup(*stack.program);
  } catch (const std::exception& e) {  // (e.g. a term whose Hessian pattern is out of its variables)
    fail(solver_map, "solver", "solver '" + type + "' cannot be set up for this stack: " + e.what());
  }
  stack.solver_type = type;
  const auto& all_contacts = stack.program->contacts();
  if (std::any_of(all_contacts.begin(), all_contacts.end(),
                  [](const ContactModel& c) { return c.common().switchable || c.common().managed; })) {
    try {
      stack.switching = std::make_unique<ContactSwitching>(
          *stack.program, switchingVariants(*stack.program,
                                            [build = plugin.build, params] { return build(params); }, stack.robot, stage_));
    } catch (const std::exception& e) {
      fail(contacts, "contacts", std::string("contact switching: ") + e.what());
    }
  }
  staged.description << "solver " << type << ":";
  describeParams(staged.description, specs, params, {"type"});
  staged.description << '\n';
}

void Loader::describeProgram(const Stack& stack, std::ostream& description) const {
  const Program& program = *stack.program;
  if (stack.switching) {
    description << "switching:";
    for (const ContactModel& c : program.contacts()) {
      if (c.common().managed) description << ' ' << c.name() << " (managed)";
      if (c.common().switchable)
        description << ' ' << c.name() << " (ramp_time " << c.common().ramp_time << " s, starts "
                    << (c.common().active ? "on" : "off") << ')';
    }
    description << "; " << stack.switching->numVariants() << " programs\n";
  }
  const auto cones = std::count_if(program.forces().begin(), program.forces().end(), [](const ForceBlock& f) { return f.cone; });
  description << "program: " << program.numVariables() << " variables ("
              << program.numForceVariables() << " of the contacts, "
              << program.numVariables() - program.numForceVariables() << " auxiliary), "
              << cones << " friction cones, " << program.numForces() - cones << " friction pyramids, 6 wrench rows"
              << (program.bilinearWrench().empty() ? "" : " (bilinear: non-convex)") << ", "
              << program.equalities().size() << " linear equalities, "
              << program.inequalities().size() << " linear inequalities\n";
}

}  // namespace

namespace {

/// The stack program's instance into `to` (a program over the same contacts).
void copyInstance(const Program& from, Program& to) noexcept {
  to.setWrench(from.wrench());
  for (int c = 0; c < static_cast<int>(from.contacts().size()); ++c) to.setPose(c, from.pose(c));
  if (from.robot()) {
    to.robotInstance().tau = from.robotInstance().tau;
    for (size_t c = 0; c < from.contacts().size(); ++c)
      to.robotInstance().contact_jacobians[c] = from.robotInstance().contact_jacobians[c];
  }
  to.setPreviousAnswerFrom(from);
  to.instanceChanged();
}

void setFallback(Solution& out, const char* policy, const Solution& from) noexcept {
  out.fallback.policy = policy;
  for (size_t c = 0; c < out.contacts.size(); ++c) out.fallback.contacts[c] = from.contacts[c];
  out.fallback.unmet_wrench = from.unmet_wrench;
  out.fallback.joint_torques = from.joint_torques;
}

}  // namespace

Status solveStackInstance(Stack& stack, double t, Solution& solution) noexcept {
  if (stack.stage != LoadStage::ready) {
    solution.status = Status::invalid_input;
    solution.reason = "the stack was loaded to be checked, not solved (its solver is not set up)";
    return solution.status;
  }
  const Status status = stack.switching ? stack.switching->solve(*stack.program, t, solution)
                                        : solveInstance(*stack.program, *stack.solver, solution);
  if (isFeasible(status)) stack.program->setPreviousAnswer(solution.x);  // for terms such as force_rate
  solution.fallback.policy = "";
  if (!stack.policy_state) return status;
  Stack::PolicyState& state = *stack.policy_state;
  if (stack.policy == Stack::Policy::hold_last) {
    if (isFeasible(status)) {
      state.held.x = solution.x;  // same sizes: copied in place
      state.held.contacts = solution.contacts;
      state.held.joint_torques = solution.joint_torques;
      state.has_held = true;
    } else if (status == Status::infeasible && state.has_held) {
      // The held forces against this instance's wrench (at this instance's poses).
      state.held.unmet_wrench = unmetWrench(*stack.program, state.held.x);
      setFallback(solution, "hold_last", state.held);
    }
  } else if (stack.policy == Stack::Policy::least_violation && status == Status::infeasible) {
    Stack& nearest = state.nearest;
    copyInstance(*stack.program, *nearest.program);
    const Status found = nearest.switching
                             ? nearest.switching->solveInPhasesOf(*stack.switching, *nearest.program, state.nearest_solution)
                             : solveInstance(*nearest.program, *nearest.solver, state.nearest_solution);
    if (isFeasible(found)) setFallback(solution, "least_violation", state.nearest_solution);
  }
  return status;
}

namespace {

/// Follows the documents of a YAML stream without building them: whether a
/// document holds anything, and where it starts.
class DocumentScan final : public YAML::EventHandler {
 public:
  YAML::Mark start;    ///< where the document starts
  YAML::Mark first;    ///< where its first value is (when it has one)
  bool content = false;
  void OnDocumentStart(const YAML::Mark& mark) override {
    start = mark;
    content = false;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { found(mark); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t, const std::string&) override { found(mark); }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    found(mark);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    found(mark);
  }
  void OnMapEnd() override {}

 private:
  void found(const YAML::Mark& mark) {
    if (!content) first = mark;
    content = true;
  }
};

/// Empty documents after the first that are skipped before the rest is refused.
constexpr int kMaxEmptyDocuments = 1000;

std::string at(const std::string& source, const YAML::Mark& mark) {
  return source + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

/// ConfigError when `text` holds more than one document (empty ones aside).
/// yaml-cpp 0.7's LoadAll never returns on some malformed text (a line that
/// starts with ',' below a deeper block: it yields empty documents forever,
/// allocating): here a document that starts where the previous one did is
/// text the parser cannot read.
void requireOneDocument(const std::string& text, const std::string& source) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentScan scan;
  if (!parser.HandleNextDocument(scan)) return;
  YAML::Mark previous = scan.start;
  for (int d = 0; parser.HandleNextDocument(scan); ++d) {
    if (scan.content) throw ConfigError(at(source, scan.first) + ": a second YAML document (after ---): a config is one document");
    if ((scan.start.pos == previous.pos && d > 0) || d >= kMaxEmptyDocuments)
      throw ConfigError(at(source, scan.start) + ": YAML syntax: text the YAML parser cannot read");
    previous = scan.start;
  }
}

}  // namespace

Stack loadStackFromString(const std::string& text, const std::string& source_name,
                          const std::string& base_dir, Registries& registries, LoadStage stage) {
  YAML::Node root;
  try {
    requireOneDocument(text, source_name);
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(source_name + ":" + std::to_string(e.mark.line + 1) + ":" +
                      std::to_string(e.mark.column + 1) + ": YAML syntax: " + e.msg);
  }
  if (!root || root.IsNull()) throw ConfigError(source_name + ": the config is empty");
  try {
    return Loader(source_name, base_dir, registries, stage).load(root);
  } catch (const YAML::Exception& e) {  // a value of the wrong YAML kind slipped past a check
    throw ConfigError(source_name + ":" + std::to_string(e.mark.line + 1) + ":" +
                      std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
}

Stack loadStack(const std::string& path, Registries& registries, LoadStage stage) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open the config file");
  std::stringstream text;
  text << in.rdbuf();
  const fs::path parent = fs::path(path).parent_path();
  return loadStackFromString(text.str(), path, parent.empty() ? "." : parent.string(), registries, stage);
}

}  // namespace forcedist
