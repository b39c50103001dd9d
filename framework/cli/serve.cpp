#include "serve.hpp"

#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <iostream>
#include <thread>

#include "builtins.hpp"
#include "forcedist/transports/distribution_node.hpp"

namespace forcedist::cli {
namespace {

std::atomic<bool> g_stop{false};
extern "C" void onSignal(int) { g_stop = true; }

}  // namespace

void DdsOptions::addTo(CLI::App& command) {
  command_ = &command;
  transports::DdsSettings& s = given_;
  command.add_option("--domain", s.domain, "DDS domain id (default: the stack's dds.domain, else 0)")->check(CLI::Range(0, 232));
  command.add_option("--prefix", s.topic_prefix, "topic prefix: PREFIX + requests, PREFIX + solutions (default: forcedist/)");
  command.add_option("--partition", s.partition, "DDS partition (one per robot on a shared domain)");
  command.add_option("--transport", transport_, "udp or shm (shared memory; discovery stays on UDP loopback)")
      ->check(CLI::IsMember({"udp", "shm"}));
  command.add_flag("--allow-remote", [&s](std::int64_t) { s.loopback_only = false; },
                   "use every network interface (default: loopback only)");
  command.add_flag("--ros2", s.ros2_naming, "ROS 2 naming: rt/ topics, forcedist::msg::dds_::*_ types");
  command.add_option("--deadline-ms", s.deadline_ms, "solution deadline offered to consumers (0: none)")
      ->check(CLI::NonNegativeNumber);
  command.add_option("--security", s.security,
                     "DDS Security credentials DIR/NAME (scripts/make-dds-security.sh): authenticate, "
                     "check permissions, encrypt");
  command.add_option("--liveliness-ms", s.liveliness_ms, "liveliness lease: a dead node is noticed within it (default 1000)")
      ->check(CLI::PositiveNumber);
}

transports::DdsSettings DdsOptions::resolve(const Stack& stack) const {
  transports::DdsSettings s = transports::ddsSettingsFrom(stack.dds);
  auto given = [this](const char* name) { return command_ && command_->get_option(name)->count() > 0; };
  if (given("--domain")) s.domain = given_.domain;
  if (given("--prefix")) s.topic_prefix = given_.topic_prefix;
  if (given("--partition")) s.partition = given_.partition;
  if (given("--transport"))
    s.transport = transport_ == "shm" ? transports::DdsTransport::shared_memory : transports::DdsTransport::udp;
  if (given("--allow-remote")) s.loopback_only = false;
  if (given("--ros2")) s.ros2_naming = true;
  if (given("--deadline-ms")) s.deadline_ms = given_.deadline_ms;
  if (given("--liveliness-ms")) s.liveliness_ms = given_.liveliness_ms;
  if (given("--security")) s.security = given_.security;
  return s;
}

int runServe(const std::string& config, const DdsOptions& options) {
  Registries registries;
  registerAllBuiltins(registries);
  Stack stack = loadStack(config, registries);
  const transports::DdsSettings settings = options.resolve(stack);
  transports::DistributionNode node(stack, settings);
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  std::cerr << "serving " << config << " on DDS domain " << settings.domain << ": requests on "
            << settings.requestTopic() << ", solutions on " << settings.solutionTopic()
            << (settings.partition.empty() ? "" : ", partition " + settings.partition)
            << (settings.loopback_only ? " (loopback only)" : "") << "; Ctrl-C stops" << std::endl;
  node.run(g_stop);
  const transports::NodeCounters c = node.counters();
  std::cerr << "stopped: " << c.requests << " requests, " << c.answered << " answered, " << c.invalid
            << " invalid_input";
  if (c.write_retries > 0) std::cerr << ", " << c.write_retries << " writes retried (a consumer fell behind)";
  if (c.unsent > 0) std::cerr << ", " << c.unsent << " unsent at the stop";
  if (c.held_for_reader > 0)
    std::cerr << ", " << c.held_for_reader << " first answers held for a new controller's reader ("
              << c.reader_timeouts << " past the " << transports::kReaderMatchWait.count() << " ms wait)";
  std::cerr << std::endl;
  return 0;
}

}  // namespace forcedist::cli
