#include "forcedist/transports/distribution_node.hpp"

#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <map>
#include <mutex>

#include "dds_endpoints.hpp"
#include "message_conversion.hpp"

namespace forcedist::transports {
namespace dds = eprosima::fastdds::dds;

struct DistributionNode::Impl {
  Impl(Stack& s, const DdsSettings& settings)
      : stack(s), endpoints(settings), applier(s), solution(makeSolution(*s.program)) {
    reader = endpoints.requestReader();
    writer = endpoints.solutionWriter();
    prepareSolutionMessage(*stack.program, message);
    reason.reserve(256);
  }

  void handle(const std::atomic<bool>& stop) {
    ++counters.requests;
    message.sequence_number(request.sequence_number());
    message.stamp_ns(request.stamp_ns());
    // Sequence numbers rise per controller (writer); a replaced controller starts afresh.
    const auto& writer_guid = info.sample_identity.writer_guid();
    const auto last = last_sequence.find(writer_guid);
    const bool backwards = last != last_sequence.end() && request.sequence_number() <= last->second;
    bool ok = !backwards;
    if (backwards) reason = "sequence_number does not increase (after " + std::to_string(last->second) + ")";
    if (ok) ok = applier.apply(request, reason);
    if (ok) {
      if (last == last_sequence.end())
        last_sequence.emplace(writer_guid, request.sequence_number());  // a new controller: once
      else
        last->second = request.sequence_number();
      solveStackInstance(stack, static_cast<double>(request.stamp_ns()) * 1e-9, solution);
      toMessage(*stack.program, solution, message);
    } else {
      ++counters.invalid;
      message.status().assign(toString(Status::invalid_input));
      message.reason().assign(reason);
      message.objective(0);
      message.iterations(0);
      message.solve_us(0);
      message.has_certificate(false);
      message.fallback_policy().clear();
    }
    // A write fails when the keep-all history stayed full for max_blocking_time
    // (the consumer is behind): try again rather than lose the answer.
    while (!writer->write(&message)) {
      ++counters.write_retries;
      if (stop) {
        ++counters.unsent;
        return;
      }
    }
    ++counters.answered;
  }

  Stack& stack;
  DdsEndpoints endpoints;
  RequestApplier applier;
  Solution solution;
  dds::DataReader* reader = nullptr;
  dds::DataWriter* writer = nullptr;
  forcedist::msg::Request request;
  forcedist::msg::Solution message;
  dds::SampleInfo info;
  std::string reason;
  std::map<eprosima::fastrtps::rtps::GUID_t, std::uint64_t> last_sequence;
  mutable std::mutex counters_mutex;
  NodeCounters counters;
};

DistributionNode::DistributionNode(Stack& stack, const DdsSettings& settings)
    : impl_(std::make_unique<Impl>(stack, settings)) {}

DistributionNode::~DistributionNode() = default;

void DistributionNode::run(const std::atomic<bool>& stop, int poll_ms) {
  const eprosima::fastrtps::Duration_t timeout(poll_ms / 1000.0);
  while (!stop) {
    if (!impl_->reader->wait_for_unread_message(timeout)) continue;
    while (!stop && impl_->reader->take_next_sample(&impl_->request, &impl_->info) == ReturnCode_t::RETCODE_OK) {
      if (!impl_->info.valid_data) continue;  // a controller went away: nothing to answer
      std::lock_guard<std::mutex> lock(impl_->counters_mutex);
      impl_->handle(stop);
    }
  }
}

NodeCounters DistributionNode::counters() const {
  std::lock_guard<std::mutex> lock(impl_->counters_mutex);
  return impl_->counters;
}

}  // namespace forcedist::transports
