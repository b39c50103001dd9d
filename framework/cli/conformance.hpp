#pragma once
// `forcedist conformance`: the conformance kit (forcedist/testing/conformance.hpp)
// on every registered plugin, built-in or loaded from a library.
#include <string>
#include <vector>

namespace forcedist::cli {

struct ConformanceCliOptions {
  std::vector<std::string> libraries;  ///< plugin libraries to load first
  std::vector<std::string> only;       ///< plugin names to check (default: all)
};

/// Exit code: 0 when every check passes, 3 when one fails, 2 for a library that cannot be loaded.
int runConformance(const ConformanceCliOptions& options);

}  // namespace forcedist::cli
