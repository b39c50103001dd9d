#pragma once
// `forcedist serve`: a force-distribution node on DDS. It answers every request
// on PREFIX/requests with exactly one solution on PREFIX/solutions, carrying
// the request's sequence number and timestamp. The solve runs on the node's
// own thread (it waits for requests; no DDS listener thread solves), and a
// malformed request is answered with `invalid_input` and its reason.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>

#include "forcedist/stack.hpp"
#include "forcedist/transports/dds_settings.hpp"

namespace forcedist::transports {

/// How long the node holds a new controller's first answer until its solution
/// writer has matched that controller's reader. Discovery matches the two
/// directions separately, and the topics are volatile: an answer written before
/// the match would never reach the controller. A participant that reads no
/// solutions costs this wait once.
constexpr std::chrono::milliseconds kReaderMatchWait(1000);

struct NodeCounters {
  std::uint64_t requests = 0;  ///< taken from the topic
  std::uint64_t answered = 0;  ///< solutions written (one per request)
  std::uint64_t invalid = 0;   ///< of them, invalid_input
  std::uint64_t write_retries = 0;  ///< writes tried again: the solution history stayed full (a slow consumer)
  std::uint64_t unsent = 0;    ///< answers still unwritten when the node was stopped
  std::uint64_t held_for_reader = 0;  ///< first answers to a new participant held until its solution reader matched
  std::uint64_t reader_timeouts = 0;  ///< of them, written after the wait ran out (the participant reads no solutions)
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
