// 10 kHz of requests for 10 s over shared memory, none lost: the example
// controller sends on a 100 µs schedule without waiting for answers, the node
// answers each exactly once. Runs alone (RUN_SERIAL): it loads both cores.
// The rate the controller achieved is recorded, not asserted (a shared
// machine may not keep the schedule, and a request its writer refuses when
// the queue stays full is back-pressure, not loss); the loss and duplicate
// counts are.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>

#include "dds_test_support.hpp"
#include "test_support.hpp"

using namespace forcedist;

TEST(DdsThroughput, TenKilohertzForTenSecondsOverSharedMemoryLosesNothing) {
#if defined(__SANITIZE_ADDRESS__)
  // A rate test: an instrumented build (~10x slower) cannot keep 10 kHz, and
  // under it the controller's shutdown deadlocked inside Fast DDS 2.9
  // (DataWriter deletion waiting in RTPSWriter::release_change).
  GTEST_SKIP() << "10 kHz throughput is measured in an uninstrumented build";
#endif
  forcedist::transports::DdsSettings s = test::isolated("throughput");
  s.transport = forcedist::transports::DdsTransport::shared_memory;
  test::Node node(test::sourcePath("examples/stacks/double_support.yaml"), s);
  const std::string report = std::string(FORCEDIST_BINARY_DIR) + "/test_dds_throughput_" + std::to_string(getpid());
  const std::string command = std::string(FORCEDIST_BINARY_DIR) + "/bin/forcedist_dds_controller --domain " +
                              std::to_string(s.domain) + " --partition " + s.partition +
                              " --transport shm --rate 10000 --seconds 10 --wait 20 > " + report + " 2>&1";
  std::system(command.c_str());
  std::ifstream in(report);
  std::stringstream text;
  text << in.rdbuf();
  std::remove(report.c_str());
  const std::regex summary(R"((\d+) requests at 10000 Hz over ([\d.]+) s: (\d+) answered, (\d+) lost, (\d+) duplicated)");
  std::smatch m;
  const std::string out = text.str();
  ASSERT_TRUE(std::regex_search(out, m, summary)) << out;
  const double sent = std::stod(m[1]), seconds = std::stod(m[2]);
  RecordProperty("requests_sent", m[1].str());
  RecordProperty("achieved_hz", std::to_string(sent / seconds));
  EXPECT_GE(seconds, 9.9) << out;                       // the full 10 s of sending
  EXPECT_EQ(m[3].str(), m[1].str()) << out;             // every request sent was answered
  EXPECT_EQ(m[4].str(), "0") << out;
  EXPECT_EQ(m[5].str(), "0") << out;
  EXPECT_EQ(node.stop(), 0);
}
