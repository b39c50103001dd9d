#pragma once
// `forcedist serve`: the stack as a DDS node (transports/fastdds), and the
// command-line options every DDS verb shares.
#include <string>

#include "forcedist/stack.hpp"
#include "forcedist/transports/dds_settings.hpp"

namespace CLI {
class App;
}

namespace forcedist::cli {

/// The DDS options of a verb (--domain, --prefix, --partition, --transport,
/// --allow-remote, --ros2, --deadline-ms, --liveliness-ms, --security): each
/// one given overrides the stack's `dds:` section.
class DdsOptions {
 public:
  void addTo(CLI::App& command);
  /// The stack's `dds:` settings with the options given on top.
  transports::DdsSettings resolve(const Stack& stack) const;

 private:
  CLI::App* command_ = nullptr;
  transports::DdsSettings given_;
  std::string transport_;
};

/// Serves until SIGINT or SIGTERM; returns the exit code.
int runServe(const std::string& config, const DdsOptions& options);

}  // namespace forcedist::cli
