#pragma once
// `forcedist serve`: the stack as a DDS node (transports/fastdds), and the
// command-line options every DDS verb shares.
#include <string>

#include "forcedist/transports/dds_settings.hpp"

namespace CLI {
class App;
}

namespace forcedist::cli {

/// Adds --domain, --prefix, --partition, --transport, --allow-remote, --ros2 to `command`.
void addDdsOptions(CLI::App& command, transports::DdsSettings& settings, std::string& transport);
/// Applies the --transport text (udp or shm) to `settings`.
void applyTransport(const std::string& transport, transports::DdsSettings& settings);

/// Serves until SIGINT or SIGTERM; returns the exit code.
int runServe(const std::string& config, const transports::DdsSettings& settings);

}  // namespace forcedist::cli
