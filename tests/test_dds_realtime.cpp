// The node's serving thread allocates nothing per request after setup: taking
// a request, applying it, solving, converting and writing the solution all
// reuse what the first requests sized. Fast DDS's own threads (reception,
// heartbeats) are not counted: they are the middleware's, not the solve path.
#include <fastrtps/xmlparser/XMLProfileManager.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

#include "forcedist/transports/dds_client.hpp"
#include "forcedist/transports/distribution_node.hpp"
#include "dds_test_support.hpp"
#include "test_support.hpp"
// After every header that declares the allocation functions.
#include "allocation_counter.hpp"

using namespace forcedist;
using namespace std::chrono_literals;

namespace {

forcedist::msg::Request request(std::uint64_t sequence) {
  forcedist::msg::Request r;
  r.sequence_number(sequence);
  r.stamp_ns(static_cast<std::int64_t>(sequence));
  const double phase = 0.01 * static_cast<double>(sequence);
  r.force({5.0 * std::sin(phase), 0, 588.6});
  r.moment({3.0 * std::cos(phase), -17.6 + 5.0 * std::sin(phase), 0});
  return r;
}

transports::DdsSettings isolatedSettings(const std::string& name, transports::DdsTransport transport) {
  // The controller lives in this process too; without intra-process delivery
  // the node's writer serves it as it serves one in another process.
  eprosima::fastrtps::LibrarySettingsAttributes library;
  library.intraprocess_delivery = eprosima::fastrtps::INTRAPROCESS_OFF;
  eprosima::fastrtps::xmlparser::XMLProfileManager::library_settings(library);
  transports::DdsSettings s;
  s.domain = 90 + static_cast<int>(getpid() % 40);
  s.partition = name + "_" + std::to_string(getpid());
  s.transport = transport;
  return s;
}

constexpr std::uint64_t kWarmup = 200, kCounted = 2000;

/// Allocations per sample of Fast DDS's own reliable write on this machine:
/// a SolutionPublisher (conversion, then DataWriter::write) to a matched
/// reader, counted on the writing thread.
double allocationsPerRawWrite(Stack& stack, const transports::DdsSettings& base, test::DdsTeardown& teardown) {
  transports::DdsSettings s = base;
  s.partition += "_raw";
  auto publisher_ptr = std::make_shared<transports::SolutionPublisher>(s, *stack.program);
  auto consumer_ptr = std::make_shared<transports::DistributionClient>(s);
  teardown.keep = {publisher_ptr, consumer_ptr};
  transports::SolutionPublisher& publisher = *publisher_ptr;
  transports::DistributionClient& consumer = *consumer_ptr;
  EXPECT_TRUE(publisher.waitForSubscriber(20s));
  Solution solution = makeSolution(*stack.program);
  solveInstance(*stack.program, *stack.solver, solution);
  forcedist::msg::Solution received;
  countOnlyThisThread();
  // The first samples may go out before the consumer's side of the match is
  // complete (a volatile reader misses them): the warm-up does not count them.
  for (std::uint64_t seq = 1; seq <= kWarmup; ++seq) {
    EXPECT_TRUE(publisher.publish(solution, seq, 0));
    consumer.receive(received, 100ms);
  }
  while (consumer.receive(received, 100ms)) {
  }
  for (std::uint64_t seq = kWarmup + 1; seq <= kWarmup + kCounted; ++seq) {
    counting = true;
    const bool published = publisher.publish(solution, seq, 0);
    counting = false;
    if (!published || !consumer.receive(received, 2s)) {  // one in flight, as with the node
      ADD_FAILURE() << "sample " << seq << " not delivered";
      break;
    }
  }
  return static_cast<double>(allocations.exchange(0)) / kCounted;
}

/// Serves `stack` on a thread of this process; returns that thread's
/// allocations per request between the warm-up and the last request.
double allocationsPerServedRequest(Stack& stack, const transports::DdsSettings& s, test::DdsTeardown& teardown) {
  auto node_ptr = std::make_shared<transports::DistributionNode>(stack, s);
  transports::DistributionNode& node = *node_ptr;
  std::atomic<bool> stop{false};
  std::thread serving([&] {
    countOnlyThisThread();
    node.run(stop, 10);
  });
  auto client_ptr = std::make_shared<transports::DistributionClient>(s);
  transports::DistributionClient& client = *client_ptr;
  teardown.keep.insert(teardown.keep.end(), {node_ptr, client_ptr});
  EXPECT_TRUE(client.waitForNode(20s));
  forcedist::msg::Solution solution;
  std::uint64_t optimal = 0;
  for (std::uint64_t seq = 1; seq <= kWarmup + kCounted; ++seq) {
    if (seq == kWarmup + 1) counting = true;  // the warm-up's answers are all in (one at a time)
    if (!client.send(request(seq)) || !client.receive(solution, 2s)) {
      ADD_FAILURE() << "request " << seq << " unanswered";
      break;
    }
    EXPECT_EQ(solution.sequence_number(), seq);
    optimal += solution.status() == "optimal" ? 1 : 0;
  }
  counting = false;
  stop = true;
  serving.join();
  EXPECT_EQ(optimal, kWarmup + kCounted);
  EXPECT_EQ(node.counters().answered, kWarmup + kCounted);
  return static_cast<double>(allocations.exchange(0)) / kCounted;
}

/// Fast DDS 2.9's reliable DataWriter::write allocates by itself (its
/// StatefulWriter hands lambdas to a std::function per matched-reader walk),
/// and no QoS turns that off; so the node's thread must allocate no more per
/// request than that write does alone: taking the request, applying it,
/// solving and converting add nothing.
void expectNothingBeyondFastDdsWrite(const std::string& stack_file, transports::DdsTransport transport) {
  const transports::DdsSettings s = isolatedSettings(transport == transports::DdsTransport::udp ? "realtime_udp" : "realtime_shm", transport);
  Registries registries = test::builtinRegistries();
  Stack stack = loadStack(test::sourcePath(stack_file), registries);
  test::DdsTeardown teardown;  // destroys the DDS entities after the assertions below
  const double raw = allocationsPerRawWrite(stack, s, teardown);
  const double served = allocationsPerServedRequest(stack, s, teardown);
  ::testing::Test::RecordProperty("fastdds_write_allocations_per_sample", std::to_string(raw));
  ::testing::Test::RecordProperty("node_allocations_per_request", std::to_string(served));
  // An allocation of ours per request would add at least 1; the write's own count
  // varies by a few hundredths with the acknowledgements' timing.
  EXPECT_LT(served, raw + 0.5) << "the node's thread allocates beyond Fast DDS's write";
}

}  // namespace

TEST(DdsRealtime, TheServingThreadAllocatesNothingBeyondFastDdsWriteOverUdp) {
  expectNothingBeyondFastDdsWrite("examples/stacks/double_support.yaml", transports::DdsTransport::udp);
}

TEST(DdsRealtime, TheServingThreadAllocatesNothingBeyondFastDdsWriteOverSharedMemory) {
  expectNothingBeyondFastDdsWrite("examples/stacks/hands_and_feet.yaml", transports::DdsTransport::shared_memory);
}
