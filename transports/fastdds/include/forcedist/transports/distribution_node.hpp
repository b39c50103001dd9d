#pragma once
// `forcedist serve`: a force-distribution node on DDS. It answers every request
// on PREFIX/requests with exactly one solution on PREFIX/solutions, carrying
// the request's sequence number and timestamp. The solve runs on the node's
// own thread (it waits for requests; no DDS listener thread solves), and a
// malformed request is answered with `invalid_input` and its reason.
#include <atomic>
#include <cstdint>
#include <memory>

#include "forcedist/stack.hpp"
#include "forcedist/transports/dds_settings.hpp"

namespace forcedist::transports {

struct NodeCounters {
  std::uint64_t requests = 0;  ///< taken from the topic
  std::uint64_t answered = 0;  ///< solutions written (one per request)
  std::uint64_t invalid = 0;   ///< of them, invalid_input
  std::uint64_t write_retries = 0;  ///< writes tried again: the solution history stayed full (a slow consumer)
  std::uint64_t unsent = 0;    ///< answers still unwritten when the node was stopped
};

class DistributionNode {
 public:
  /// Sets up the participant, topics, reader and writer (throws std::runtime_error).
  DistributionNode(Stack& stack, const DdsSettings& settings);
  ~DistributionNode();

  /// Serves until `stop` becomes true (checked at least every `poll_ms`).
  void run(const std::atomic<bool>& stop, int poll_ms = 100);
  NodeCounters counters() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace forcedist::transports
