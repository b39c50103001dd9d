#pragma once
// The controller's side of the node: write requests, read solutions. Used by
// the example controller and the tests; a controller in another language or
// DDS implementation does the same with the IDL (transports/fastdds/forcedist.idl).
#include <chrono>
#include <memory>

#include "forcedist/solution.hpp"
#include "forcedist/transports/dds_settings.hpp"
#include "forcedistPubSubTypes.h"

namespace forcedist::transports {

class DistributionClient {
 public:
  explicit DistributionClient(const DdsSettings& settings);
  ~DistributionClient();

  /// Waits until a node's reader and writer have matched ours (false on timeout).
  /// The node's writer may learn of this client's reader a little later; a
  /// node holds its first answer to a new client until it has (docs/dds.md).
  bool waitForNode(std::chrono::milliseconds timeout);
  bool send(const forcedist::msg::Request& request);
  /// The next solution, waiting up to `timeout` (false when none came).
  bool receive(forcedist::msg::Solution& solution, std::chrono::microseconds timeout);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Publishes a program's solutions on the solution topic (`forcedist solve --publish`).
class SolutionPublisher {
 public:
  SolutionPublisher(const DdsSettings& settings, const Program& program);
  /// Waits (up to 5 s) until every subscriber has acknowledged what was published.
  ~SolutionPublisher();
  /// Waits up to `timeout` for a subscriber; false when none matched.
  bool waitForSubscriber(std::chrono::milliseconds timeout);
  /// `solution` of the program given at construction, as solution `sequence_number`.
  bool publish(const Solution& solution, std::uint64_t sequence_number, std::int64_t stamp_ns);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace forcedist::transports
