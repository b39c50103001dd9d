#include "forcedist/params.hpp"

#include <sstream>
#include <stdexcept>

namespace forcedist {

const char* toString(ParamType type) {
  switch (type) {
    case ParamType::number: return "number";
    case ParamType::integer: return "integer";
    case ParamType::boolean: return "bool";
    case ParamType::string: return "string";
    case ParamType::vec2: return "[x, y]";
    case ParamType::vec3: return "[x, y, z]";
    case ParamType::vec2_list: return "list of [x, y]";
    case ParamType::string_list: return "list of strings";
  }
  return "?";
}

namespace {

struct DefaultPrinter {
  std::ostringstream& out;
  void operator()(std::monostate) const { out << "none"; }
  void operator()(double v) const { out << v; }
  void operator()(int v) const { out << v; }
  void operator()(bool v) const { out << (v ? "true" : "false"); }
  void operator()(const std::string& v) const { out << '"' << v << '"'; }
  void operator()(const Vector2d& v) const { out << '[' << v.x() << ", " << v.y() << ']'; }
  void operator()(const Vector3d& v) const {
    out << '[' << v.x() << ", " << v.y() << ", " << v.z() << ']';
  }
  void operator()(const std::vector<Vector2d>& list) const {
    out << '[';
    for (size_t i = 0; i < list.size(); ++i) {
      if (i) out << ", ";
      (*this)(list[i]);
    }
    out << ']';
  }
  void operator()(const std::vector<std::string>& list) const {
    out << '[';
    for (size_t i = 0; i < list.size(); ++i) out << (i ? ", " : "") << list[i];
    out << ']';
  }
};

ParamSpec make(std::string name, ParamType type, ParamValue value, bool required, std::string doc) {
  ParamSpec spec;
  spec.name = std::move(name);
  spec.type = type;
  spec.default_value = std::move(value);
  spec.required = required;
  spec.doc = std::move(doc);
  return spec;
}

}  // namespace

std::string ParamSpec::defaultText() const {
  if (required) return "required";
  std::ostringstream out;
  std::visit(DefaultPrinter{out}, default_value);
  return out.str();
}

ParamSpec numberParam(std::string name, double value, std::string doc) {
  return make(std::move(name), ParamType::number, value, false, std::move(doc));
}
ParamSpec requiredNumber(std::string name, std::string doc) {
  return make(std::move(name), ParamType::number, {}, true, std::move(doc));
}
ParamSpec optionalParam(std::string name, ParamType type, std::string doc) {
  return make(std::move(name), type, {}, false, std::move(doc));
}
ParamSpec requiredParam(std::string name, ParamType type, std::string doc) {
  return make(std::move(name), type, {}, true, std::move(doc));
}
ParamSpec boolParam(std::string name, bool value, std::string doc) {
  return make(std::move(name), ParamType::boolean, value, false, std::move(doc));
}
ParamSpec intParam(std::string name, int value, std::string doc) {
  ParamSpec spec = make(std::move(name), ParamType::integer, value, false, std::move(doc));
  spec.min = 1;
  return spec;
}
ParamSpec positiveNumber(std::string name, double value, std::string doc) {
  ParamSpec spec = numberParam(std::move(name), value, std::move(doc));
  spec.min = 0;
  spec.min_exclusive = true;
  return spec;
}
ParamSpec nonNegativeNumber(std::string name, double value, std::string doc) {
  ParamSpec spec = numberParam(std::move(name), value, std::move(doc));
  spec.min = 0;
  return spec;
}

bool Params::has(const std::string& name) const {
  auto it = values_.find(name);
  return it != values_.end() && !std::holds_alternative<std::monostate>(it->second);
}

const ParamValue& Params::value(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) throw std::logic_error("parameter '" + name + "' is not declared");
  return it->second;
}

template <class T>
const T& Params::get(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end() || !std::holds_alternative<T>(it->second))
    // A plugin asked for a parameter it did not declare (or with another type): a bug.
    throw std::logic_error("parameter '" + name + "' is not declared with this type");
  return std::get<T>(it->second);
}

template const double& Params::get<double>(const std::string&) const;
template const int& Params::get<int>(const std::string&) const;
template const bool& Params::get<bool>(const std::string&) const;
template const std::string& Params::get<std::string>(const std::string&) const;
template const Vector2d& Params::get<Vector2d>(const std::string&) const;
template const Vector3d& Params::get<Vector3d>(const std::string&) const;
template const std::vector<Vector2d>& Params::get<std::vector<Vector2d>>(const std::string&) const;
template const std::vector<std::string>& Params::get<std::vector<std::string>>(
    const std::string&) const;

Params defaultParams(const std::vector<ParamSpec>& specs) {
  Params params;
  for (const ParamSpec& spec : specs) params.set(spec.name, spec.default_value);
  return params;
}

}  // namespace forcedist
