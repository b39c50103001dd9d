#include "forcedist/transports/dds_settings.hpp"

namespace forcedist::transports {

DdsSettings ddsSettingsFrom(const Params& dds) {
  DdsSettings s;
  s.domain = dds.integer("domain");
  s.topic_prefix = dds.string("prefix");
  s.partition = dds.string("partition");
  s.transport = dds.string("transport") == "shm" ? DdsTransport::shared_memory : DdsTransport::udp;
  s.loopback_only = !dds.boolean("allow_remote");
  s.ros2_naming = dds.boolean("ros2");
  s.deadline_ms = dds.number("deadline_ms");
  s.liveliness_ms = dds.number("liveliness_ms");
  s.security = dds.string("security");
  return s;
}

}  // namespace forcedist::transports
