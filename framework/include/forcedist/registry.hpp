#pragma once
// One registry per plugin kind. A plugin is a name, a doc line, its declared
// parameters and a builder from validated Params.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "forcedist/contact_model.hpp"
#include "forcedist/objective_term.hpp"
#include "forcedist/params.hpp"
#include "forcedist/robot.hpp"
#include "forcedist/solver.hpp"

namespace forcedist {

template <class BuildFn>
struct PluginInfo {
  std::string name;
  std::string doc;
  std::vector<ParamSpec> params;
  BuildFn build;
  std::string origin = "built-in";  ///< or the shared library it came from
};

template <class BuildFn>
class Registry {
 public:
  using Info = PluginInfo<BuildFn>;
  explicit Registry(std::string kind) : kind_(std::move(kind)) {}
  /// Throws std::invalid_argument on a duplicate or empty name.
  void add(Info info);
  bool has(const std::string& name) const { return plugins_.count(name) != 0; }
  /// Throws std::out_of_range listing the available names.
  const Info& get(const std::string& name) const;
  std::vector<std::string> names() const;
  const std::string& kind() const { return kind_; }
  /// Plugins added from now on are attributed to `origin` (a library path).
  void setOrigin(const std::string& origin) { current_origin_ = origin; }

 private:
  std::string kind_;
  std::string current_origin_ = "built-in";
  std::map<std::string, Info> plugins_;
};

/// Contact plugins turn (common fields, own params) into a ContactModel.
using ContactBuildFn = std::function<ContactModel(const ContactCommon&, const Params&)>;
using TermBuildFn = std::function<std::shared_ptr<ObjectiveTerm>(const Params&)>;
using SolverBuildFn = std::function<std::unique_ptr<Solver>(const Params&)>;
/// Robot plugins load a model (`robot:` in a stack) into a Robot.
using RobotBuildFn = std::function<std::shared_ptr<Robot>(const RobotSpec&, const Params&)>;
using ContactPlugin = PluginInfo<ContactBuildFn>;
using TermPlugin = PluginInfo<TermBuildFn>;
using SolverPlugin = PluginInfo<SolverBuildFn>;
using RobotPlugin = PluginInfo<RobotBuildFn>;

/// The registries of every plugin kind, passed explicitly (no global state).
struct Registries {
  Registry<ContactBuildFn> contacts{"contact model"};
  Registry<TermBuildFn> objectives{"objective term"};
  Registry<SolverBuildFn> solvers{"solver"};
  Registry<RobotBuildFn> robots{"robot model"};
};

std::string joinNames(const std::vector<std::string>& names);

template <class BuildFn>
void Registry<BuildFn>::add(Info info) {
  if (info.name.empty()) throw std::invalid_argument(kind_ + " plugin with an empty name");
  if (has(info.name))
    throw std::invalid_argument(kind_ + " '" + info.name + "' is registered twice (by " +
                                get(info.name).origin + " and " + current_origin_ + ")");
  info.origin = current_origin_;
  plugins_.emplace(info.name, std::move(info));
}

template <class BuildFn>
const typename Registry<BuildFn>::Info& Registry<BuildFn>::get(const std::string& name) const {
  auto it = plugins_.find(name);
  if (it == plugins_.end())
    throw std::out_of_range("unknown " + kind_ + " '" + name + "'; available: " +
                            joinNames(names()));
  return it->second;
}

template <class BuildFn>
std::vector<std::string> Registry<BuildFn>::names() const {
  std::vector<std::string> out;
  for (const auto& [name, info] : plugins_) out.push_back(name);
  return out;
}

}  // namespace forcedist
