#pragma once
// Plugin parameters are declared once (name, type, default, doc). The same
// declaration drives YAML validation, `forcedist plugins` and the docs.
#include <limits>
#include <map>
#include <string>
#include <variant>
#include <vector>

#include "forcedist/types.hpp"

namespace forcedist {

enum class ParamType { number, integer, boolean, string, vec2, vec3, vec2_list, string_list };
const char* toString(ParamType type);

using ParamValue = std::variant<std::monostate, double, int, bool, std::string, Vector2d, Vector3d,
                                std::vector<Vector2d>, std::vector<std::string>>;

struct ParamSpec {
  std::string name;
  ParamType type = ParamType::number;
  ParamValue default_value;  ///< monostate: no default (see `required`)
  bool required = false;     ///< without a default and not required, the parameter is optional
  std::string doc;
  double min = -std::numeric_limits<double>::infinity();  ///< numbers and integers only
  bool min_exclusive = false;
  double max = std::numeric_limits<double>::infinity();

  std::string defaultText() const;  ///< "required", "none" or the default as YAML
};

// Short builders so that a plugin's declaration reads like a table.
ParamSpec numberParam(std::string name, double default_value, std::string doc);
ParamSpec requiredNumber(std::string name, std::string doc);
ParamSpec optionalParam(std::string name, ParamType type, std::string doc);
ParamSpec requiredParam(std::string name, ParamType type, std::string doc);
ParamSpec boolParam(std::string name, bool default_value, std::string doc);
ParamSpec intParam(std::string name, int default_value, std::string doc);
ParamSpec positiveNumber(std::string name, double default_value, std::string doc);
ParamSpec nonNegativeNumber(std::string name, double default_value, std::string doc);

/// Validated parameter values of one plugin instance (given or defaulted).
class Params {
 public:
  void set(const std::string& name, ParamValue value) { values_[name] = std::move(value); }
  bool has(const std::string& name) const;
  /// The value as stored (monostate when unset); throws std::logic_error if undeclared.
  const ParamValue& value(const std::string& name) const;

  double number(const std::string& name) const { return get<double>(name); }
  int integer(const std::string& name) const { return get<int>(name); }
  bool boolean(const std::string& name) const { return get<bool>(name); }
  const std::string& string(const std::string& name) const { return get<std::string>(name); }
  const Vector2d& vec2(const std::string& name) const { return get<Vector2d>(name); }
  const Vector3d& vec3(const std::string& name) const { return get<Vector3d>(name); }
  const std::vector<Vector2d>& vec2List(const std::string& name) const {
    return get<std::vector<Vector2d>>(name);
  }
  const std::vector<std::string>& stringList(const std::string& name) const {
    return get<std::vector<std::string>>(name);
  }

 private:
  template <class T>
  const T& get(const std::string& name) const;
  std::map<std::string, ParamValue> values_;
};

/// Every parameter at its default (unset where there is none): what a plugin
/// gets when nothing is configured.
Params defaultParams(const std::vector<ParamSpec>& specs);

}  // namespace forcedist
