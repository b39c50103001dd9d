#pragma once
// `forcedist export`: every instance of a series as a standard conic QP
// (forcedist/conic_export.hpp; docs/export.md), with forcedist's own answer
// beside it, so that another solver can be run on the very same instances.
#include <string>

namespace forcedist::cli {

struct ExportOptions {
  std::string config, wrenches, motion, out;
};

/// Exit code: 0, or 2 for a stack with no conic form, a bad config or bad rows.
int runExport(const ExportOptions& options);

}  // namespace forcedist::cli
