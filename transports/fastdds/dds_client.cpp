#include "forcedist/transports/dds_client.hpp"

#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/core/status/SubscriptionMatchedStatus.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <thread>

#include "dds_endpoints.hpp"
#include "message_conversion.hpp"

namespace forcedist::transports {
namespace dds = eprosima::fastdds::dds;

namespace {

/// How often the matching waits look again.
constexpr std::chrono::milliseconds kMatchPoll(10);
/// How long a publisher that is going away waits for its samples to be acknowledged.
constexpr std::chrono::milliseconds kFlushTimeout(5000);

template <class Ready>
bool waitUntil(std::chrono::milliseconds timeout, Ready ready) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (!ready()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(kMatchPoll);
  }
  return true;
}

}  // namespace

struct DistributionClient::Impl {
  explicit Impl(const DdsSettings& s) : endpoints(s) {
    writer = endpoints.requestWriter();
    reader = endpoints.solutionReader();
  }
  DdsEndpoints endpoints;
  dds::DataWriter* writer = nullptr;
  dds::DataReader* reader = nullptr;
  dds::SampleInfo info;
};

DistributionClient::DistributionClient(const DdsSettings& settings) : impl_(std::make_unique<Impl>(settings)) {}
DistributionClient::~DistributionClient() = default;

bool DistributionClient::waitForNode(std::chrono::milliseconds timeout) {
  return waitUntil(timeout, [&] {
    dds::PublicationMatchedStatus pub;
    dds::SubscriptionMatchedStatus sub;
    impl_->writer->get_publication_matched_status(pub);
    impl_->reader->get_subscription_matched_status(sub);
    return pub.current_count > 0 && sub.current_count > 0;
  });
}

bool DistributionClient::send(const forcedist::msg::Request& request) {
  return impl_->writer->write(const_cast<forcedist::msg::Request*>(&request));
}

bool DistributionClient::receive(forcedist::msg::Solution& solution, std::chrono::microseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    if (impl_->reader->take_next_sample(&solution, &impl_->info) == ReturnCode_t::RETCODE_OK) {
      if (impl_->info.valid_data) return true;
      continue;
    }
    const auto left = end - std::chrono::steady_clock::now();
    if (left <= std::chrono::microseconds(0)) return false;
    impl_->reader->wait_for_unread_message(
        eprosima::fastrtps::Duration_t(std::chrono::duration<double>(left).count()));
  }
}

struct SolutionPublisher::Impl {
  Impl(const DdsSettings& s, const Program& p) : endpoints(s), program(p) {
    writer = endpoints.solutionWriter();
    prepareSolutionMessage(program, message);
  }
  DdsEndpoints endpoints;
  const Program& program;
  dds::DataWriter* writer = nullptr;
  forcedist::msg::Solution message;
};

SolutionPublisher::SolutionPublisher(const DdsSettings& settings, const Program& program)
    : impl_(std::make_unique<Impl>(settings, program)) {}
SolutionPublisher::~SolutionPublisher() {
  // A batch run ends right after its last row: let the subscribers acknowledge
  // what is still in flight before the participant goes.
  impl_->writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(kFlushTimeout.count() / 1000.0));
}

bool SolutionPublisher::waitForSubscriber(std::chrono::milliseconds timeout) {
  return waitUntil(timeout, [&] {
    dds::PublicationMatchedStatus status;
    impl_->writer->get_publication_matched_status(status);
    return status.current_count > 0;
  });
}

bool SolutionPublisher::publish(const Solution& solution, std::uint64_t sequence_number, std::int64_t stamp_ns) {
  toMessage(impl_->program, solution, impl_->message);
  impl_->message.sequence_number(sequence_number);
  impl_->message.stamp_ns(stamp_ns);
  return impl_->writer->write(&impl_->message);
}

}  // namespace forcedist::transports
