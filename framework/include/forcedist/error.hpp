#pragma once
#include <stdexcept>
#include <string>

namespace forcedist {

/// A setup error in user input: carries "file:line:column: field: message".
class ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(const std::string& what) : std::runtime_error(what) {}
};

/// Thrown by a plugin builder about one of its parameters; the config loader
/// rewrites it into a ConfigError that points at that parameter's YAML node.
class ParamError : public std::invalid_argument {
 public:
  ParamError(std::string field, const std::string& message)
      : std::invalid_argument(message), field_(std::move(field)) {}
  const std::string& field() const { return field_; }

 private:
  std::string field_;
};

}  // namespace forcedist
