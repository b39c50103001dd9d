#include "dds_endpoints.hpp"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include <filesystem>
#include <stdexcept>

#include "forcedist/error.hpp"
#include "forcedistPubSubTypes.h"

namespace forcedist::transports {
namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::IPLocator;
using eprosima::fastrtps::rtps::Locator_t;

namespace {

/// Loopback-only discovery pings this many participant ports on 127.0.0.1:
/// how many DDS participants (nodes, controllers, tools) one machine may run
/// and still find each other (Fast DDS's default is 4).
constexpr std::uint32_t kLocalParticipants = 32;

dds::TypeSupport typeNamed(dds::TopicDataType* type, const std::string& name) {
  // No type information on the wire: other DDS implementations then match on
  // the type name alone, as the types are @final with plain CDR.
  type->auto_fill_type_information(false);
  type->auto_fill_type_object(false);
  type->setName(name.c_str());
  return dds::TypeSupport(type);
}

template <class Qos>
void reliableKeepAll(Qos& qos, const DdsSettings& s) {
  qos.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
  qos.history().kind = dds::KEEP_ALL_HISTORY_QOS;
  qos.resource_limits().max_samples = s.history_depth;
  qos.resource_limits().max_instances = 1;
  qos.resource_limits().max_samples_per_instance = s.history_depth;
  qos.durability().kind = dds::VOLATILE_DURABILITY_QOS;
  qos.liveliness().kind = dds::AUTOMATIC_LIVELINESS_QOS;
  qos.liveliness().lease_duration = eprosima::fastrtps::Duration_t(s.liveliness_ms / 1000.0);
  qos.liveliness().announcement_period = eprosima::fastrtps::Duration_t(s.liveliness_ms / 3000.0);
}

/// The builtin plugins of DDS Security, with the credentials DdsSettings::security names.
void addSecurity(dds::DomainParticipantQos& pqos, const std::string& credentials) {
  namespace fs = std::filesystem;
  const fs::path base(credentials);
  const fs::path dir = base.parent_path().empty() ? fs::path(".") : base.parent_path();
  const std::string name = base.filename().string();
  const fs::path files[] = {dir / "ca.pem", dir / "governance.smime", dir / (name + ".pem"), dir / (name + ".key"),
                            dir / (name + "_permissions.smime")};
  for (const fs::path& f : files)
    if (!fs::is_regular_file(f))
      throw ConfigError("DDS Security: " + f.string() + " not found (make it with scripts/make-dds-security.sh)");
  auto uri = [](const fs::path& f) { return "file://" + fs::absolute(f).lexically_normal().string(); };
  auto& p = pqos.properties().properties();
  p.emplace_back("dds.sec.auth.plugin", "builtin.PKI-DH");
  p.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_ca", uri(files[0]));
  p.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_certificate", uri(files[2]));
  p.emplace_back("dds.sec.auth.builtin.PKI-DH.private_key", uri(files[3]));
  p.emplace_back("dds.sec.access.plugin", "builtin.Access-Permissions");
  p.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions_ca", uri(files[0]));
  p.emplace_back("dds.sec.access.builtin.Access-Permissions.governance", uri(files[1]));
  p.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions", uri(files[4]));
  p.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

}  // namespace

DdsEndpoints::DdsEndpoints(const DdsSettings& settings) : settings_(settings) {
  dds::DomainParticipantQos pqos;
  pqos.name("forcedist");
  // A participant that dies (a killed controller) is dropped when its lease
  // runs out; until then the node's keep-all solution history keeps the
  // samples the dead reader never acknowledges. Fast DDS's default lease is
  // 20 s; the liveliness lease (1 s by default) bounds it here too.
  auto& discovery = pqos.wire_protocol().builtin.discovery_config;
  discovery.leaseDuration = eprosima::fastrtps::Duration_t(settings.liveliness_ms / 1000.0);
  discovery.leaseDuration_announcementperiod = eprosima::fastrtps::Duration_t(settings.liveliness_ms / 3000.0);
  if (!settings.security.empty()) addSecurity(pqos, settings.security);
  if (settings.loopback_only || settings.transport == DdsTransport::shared_memory) {
    pqos.transport().use_builtin_transports = false;
    if (settings.transport == DdsTransport::shared_memory) {
      pqos.transport().user_transports.push_back(std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>());
    }
    // UDP on loopback carries discovery (and the data, with the udp transport).
    auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
    if (settings.loopback_only) {
      udp->interfaceWhiteList.push_back("127.0.0.1");
      udp->maxInitialPeersRange = kLocalParticipants;
      Locator_t peer;
      IPLocator::setIPv4(peer, 127, 0, 0, 1);  // port 0: every local participant's well-known port
      pqos.wire_protocol().builtin.initialPeersList.push_back(peer);
    }
    pqos.transport().user_transports.push_back(udp);
  }
  participant_ = dds::DomainParticipantFactory::get_instance()->create_participant(
      static_cast<dds::DomainId_t>(settings.domain), pqos);
  if (!participant_)
    throw std::runtime_error("DDS: cannot create a participant on domain " + std::to_string(settings.domain) +
                             (settings.security.empty() ? "" : " (check the DDS Security credentials " + settings.security + ")"));
  dds::TypeSupport request_type = typeNamed(new forcedist::msg::RequestPubSubType(), settings.requestType());
  dds::TypeSupport solution_type = typeNamed(new forcedist::msg::SolutionPubSubType(), settings.solutionType());
  if (request_type.register_type(participant_) != ReturnCode_t::RETCODE_OK ||
      solution_type.register_type(participant_) != ReturnCode_t::RETCODE_OK)
    throw std::runtime_error("DDS: cannot register forcedist's types");
  requests_ = participant_->create_topic(settings.requestTopic(), settings.requestType(), dds::TOPIC_QOS_DEFAULT);
  solutions_ = participant_->create_topic(settings.solutionTopic(), settings.solutionType(), dds::TOPIC_QOS_DEFAULT);
  if (!requests_ || !solutions_) throw std::runtime_error("DDS: cannot create the topics " + settings.requestTopic() + ", " + settings.solutionTopic());

  dds::PublisherQos pub_qos = dds::PUBLISHER_QOS_DEFAULT;
  dds::SubscriberQos sub_qos = dds::SUBSCRIBER_QOS_DEFAULT;
  if (!settings.partition.empty()) {
    pub_qos.partition().push_back(settings.partition.c_str());
    sub_qos.partition().push_back(settings.partition.c_str());
  }
  publisher_ = participant_->create_publisher(pub_qos);
  subscriber_ = participant_->create_subscriber(sub_qos);
  if (!publisher_ || !subscriber_) throw std::runtime_error("DDS: cannot create a publisher or subscriber");
}

DdsEndpoints::~DdsEndpoints() {
  if (!participant_) return;
  participant_->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

namespace {

/// How often a writer asks its readers to acknowledge. Keep-all history holds
/// every sample until acknowledged, so at 10 kHz Fast DDS's default of 3 s would
/// fill the history and block the writer; 2 ms keeps ~20 samples in flight.
constexpr double kHeartbeatPeriodS = 0.002;

dds::DataWriterQos writerQos(dds::Publisher* publisher, const DdsSettings& s, bool with_deadline) {
  dds::DataWriterQos qos = publisher->get_default_datawriter_qos();
  reliableKeepAll(qos, s);
  qos.reliable_writer_qos().times.heartbeatPeriod = eprosima::fastrtps::Duration_t(kHeartbeatPeriodS);
  if (with_deadline && s.deadline_ms > 0) qos.deadline().period = eprosima::fastrtps::Duration_t(s.deadline_ms / 1000.0);
  return qos;
}

dds::DataReaderQos readerQos(dds::Subscriber* subscriber, const DdsSettings& s, bool with_deadline) {
  dds::DataReaderQos qos = subscriber->get_default_datareader_qos();
  reliableKeepAll(qos, s);
  if (with_deadline && s.deadline_ms > 0) qos.deadline().period = eprosima::fastrtps::Duration_t(s.deadline_ms / 1000.0);
  return qos;
}

}  // namespace

dds::DataWriter* DdsEndpoints::requestWriter() {
  if (!request_writer_) request_writer_ = publisher_->create_datawriter(requests_, writerQos(publisher_, settings_, false));
  if (!request_writer_) throw std::runtime_error("DDS: cannot create the request writer");
  return request_writer_;
}
dds::DataReader* DdsEndpoints::requestReader() {
  if (!request_reader_) request_reader_ = subscriber_->create_datareader(requests_, readerQos(subscriber_, settings_, false));
  if (!request_reader_) throw std::runtime_error("DDS: cannot create the request reader");
  return request_reader_;
}
dds::DataWriter* DdsEndpoints::solutionWriter(dds::DataWriterListener* matched) {
  if (!solution_writer_)
    solution_writer_ = publisher_->create_datawriter(solutions_, writerQos(publisher_, settings_, true), matched,
                                                     matched ? dds::StatusMask::publication_matched() : dds::StatusMask::none());
  if (!solution_writer_) throw std::runtime_error("DDS: cannot create the solution writer");
  return solution_writer_;
}
dds::DataReader* DdsEndpoints::solutionReader() {
  if (!solution_reader_) solution_reader_ = subscriber_->create_datareader(solutions_, readerQos(subscriber_, settings_, true));
  if (!solution_reader_) throw std::runtime_error("DDS: cannot create the solution reader");
  return solution_reader_;
}

}  // namespace forcedist::transports
