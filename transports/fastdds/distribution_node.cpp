#include "forcedist/transports/distribution_node.hpp"

#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <chrono>
#include <condition_variable>
#include <map>
#include <mutex>
#include <set>

#include "dds_endpoints.hpp"
#include "message_conversion.hpp"

namespace forcedist::transports {
namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::GuidPrefix_t;

namespace {

/// The participants (GUID prefixes) whose solution readers the node's writer
/// has matched, kept by Fast DDS's discovery thread.
class MatchedReaders : public dds::DataWriterListener {
 public:
  void on_publication_matched(dds::DataWriter*, const dds::PublicationMatchedStatus& status) override {
    const GuidPrefix_t participant = eprosima::fastrtps::rtps::iHandle2GUID(status.last_subscription_handle).guidPrefix;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      int& readers = readers_[participant];
      readers += status.current_count_change;
      if (readers <= 0) readers_.erase(participant);
    }
    matched_.notify_all();
  }
  bool matched(const GuidPrefix_t& participant) {
    std::lock_guard<std::mutex> lock(mutex_);
    return readers_.count(participant) > 0;
  }
  /// True once a reader of `participant` is matched, false after `timeout`.
  bool waitFor(const GuidPrefix_t& participant, std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    return matched_.wait_for(lock, timeout, [&] { return readers_.count(participant) > 0; });
  }

 private:
  std::mutex mutex_;
  std::condition_variable matched_;
  std::map<GuidPrefix_t, int> readers_;
};

}  // namespace

struct DistributionNode::Impl {
  Impl(Stack& s, const DdsSettings& settings)
      : stack(s), endpoints(settings), applier(s), solution(makeSolution(*s.program)) {
    reader = endpoints.requestReader();
    writer = endpoints.solutionWriter(&matched_readers);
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
    // A controller's first request may arrive before the node's writer knows
    // its reader: hold that answer (once per participant) until it does. A new
    // participant's writer is new too, so known writers skip the lookup.
    const GuidPrefix_t& participant = writer_guid.guidPrefix;
    if (last == last_sequence.end() && greeted.insert(participant).second && !matched_readers.matched(participant)) {
      ++counters.held_for_reader;
      if (!matched_readers.waitFor(participant, kReaderMatchWait)) ++counters.reader_timeouts;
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

  MatchedReaders matched_readers;  // before the endpoints: it outlives the writer it listens to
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
  std::set<GuidPrefix_t> greeted;  ///< participants whose readers the node has waited for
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
