#pragma once
// How forcedist's DDS participants are set up: domain, topics, partition,
// transport, QoS. The same settings on both sides make a node and its
// controllers meet.
#include <string>

#include "forcedist/params.hpp"

namespace forcedist::transports {

enum class DdsTransport { udp, shared_memory };

struct DdsSettings {
  int domain = 0;
  std::string topic_prefix = "forcedist/";  ///< topics: PREFIX + "requests", PREFIX + "solutions"
  std::string partition;                    ///< e.g. one per robot on a shared domain; empty: the default partition
  DdsTransport transport = DdsTransport::udp;
  bool loopback_only = true;   ///< UDP on 127.0.0.1 only, unicast discovery to local peers
  /// ROS 2 naming: topics under "rt/", types forcedist::msg::dds_::Request_ and
  /// Solution_, so that ROS 2 tools see them.
  bool ros2_naming = false;
  /// Reliable, keep-all, at most this many samples queued per topic: enough
  /// for the answers a dead controller leaves unacknowledged until its lease
  /// (liveliness_ms) runs out, at 1 kHz, without delaying the live ones.
  int history_depth = 2000;
  double deadline_ms = 0;      ///< > 0: the node promises a solution at least this often (consumers notice a gap)
  double liveliness_ms = 1000; ///< liveliness and participant lease: a dead node or controller is noticed within it
  /// DDS Security (authentication, access control, encryption) from "DIR/NAME":
  /// DIR/ca.pem (the identity and permissions CA), DIR/governance.smime, and
  /// DIR/NAME.pem, DIR/NAME.key, DIR/NAME_permissions.smime, as
  /// scripts/make-dds-security.sh makes them. Empty: no security.
  std::string security;

  std::string requestTopic() const { return (ros2_naming ? "rt/" : "") + topic_prefix + "requests"; }
  std::string solutionTopic() const { return (ros2_naming ? "rt/" : "") + topic_prefix + "solutions"; }
  std::string requestType() const { return ros2_naming ? "forcedist::msg::dds_::Request_" : "forcedist::msg::Request"; }
  std::string solutionType() const { return ros2_naming ? "forcedist::msg::dds_::Solution_" : "forcedist::msg::Solution"; }
};

/// The settings a stack's `dds:` section gives (Stack::dds, validated by the loader).
DdsSettings ddsSettingsFrom(const Params& dds);

}  // namespace forcedist::transports
