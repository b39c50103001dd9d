#pragma once
// Shared helpers: registries with every built-in, and random problem generators.
#include <random>
#include <string>

#include "builtins.hpp"
#include "forcedist/stack.hpp"

namespace forcedist::test {

inline Registries builtinRegistries() {
  Registries registries;
  cli::registerAllBuiltins(registries);
  return registries;
}

inline Stack stackFromYaml(const std::string& yaml, Registries& registries) {
  return loadStackFromString(yaml, "test.yaml", FORCEDIST_SOURCE_DIR, registries);
}

/// Every parameter at its declared default (a plugin built as a config would build it).
inline Params defaultParams(const std::vector<ParamSpec>& specs) {
  Params params;
  for (const ParamSpec& spec : specs) params.set(spec.name, spec.default_value);
  return params;
}

inline std::string sourcePath(const std::string& relative) {
  return std::string(FORCEDIST_SOURCE_DIR) + "/" + relative;
}

/// A random admissible force in the cone ||(fx, fy)|| ≤ μ fz, strictly inside by `margin`.
inline Vector3d randomConeForce(std::mt19937& rng, double mu, double fz_max, double margin = 0.9) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double fz = fz_max * u(rng);
  const double r = margin * mu * fz * std::sqrt(u(rng));
  const double a = 2 * M_PI * u(rng);
  return Vector3d(r * std::cos(a), r * std::sin(a), fz);
}

}  // namespace forcedist::test
