// The DDS node in its own process, on loopback, as controllers use it: every
// request answered exactly once, none lost at 1 kHz, malformed requests
// answered invalid_input while the node keeps serving, partitions keep two
// robots' nodes apart, a killed controller's replacement is served, and
// SIGTERM stops the node cleanly.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <fstream>
#include <sstream>
#include <cmath>
#include <set>
#include <thread>
#include <filesystem>
#include <map>
#include <vector>

#include <yaml-cpp/yaml.h>

#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "dds_endpoints.hpp"
#include "dds_test_support.hpp"
#include "forcedist/transports/dds_client.hpp"
#include "forcedist/transports/distribution_node.hpp"
#include "test_support.hpp"

using namespace forcedist;
using namespace std::chrono_literals;
using test::isolated;
using test::Node;

namespace {

const std::string kDoubleSupport = test::sourcePath("examples/stacks/double_support.yaml");

/// Whether `writer` matched a reader within `timeout`.
bool matchedWithin(eprosima::fastdds::dds::DataWriter& writer, std::chrono::milliseconds timeout) {
  eprosima::fastdds::dds::PublicationMatchedStatus matched;
  for (const auto end = std::chrono::steady_clock::now() + timeout; matched.current_count == 0;) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(10ms);
    writer.get_publication_matched_status(matched);
  }
  return true;
}

forcedist::msg::Request standing(std::uint64_t sequence) {
  forcedist::msg::Request r;
  r.sequence_number(sequence);
  r.stamp_ns(static_cast<std::int64_t>(sequence) * 1000);
  r.force({0, 0, 588.6});
  r.moment({0, -17.6, 0});
  r.reference_point({0, 0, 0});
  return r;
}

/// One file of tests/data/broken_requests: a request a controller got wrong
/// (or an impossible one), the stack it is sent to, and what the answer must say.
struct BrokenRequest {
  std::string file, stack, expect;
  std::string request;  ///< as YAML text: a YAML::Node assigned to another overwrites what it refers to
  bool repeat_sequence = false;
};

std::vector<BrokenRequest> brokenRequests() {
  std::vector<BrokenRequest> out;
  for (const auto& entry : std::filesystem::directory_iterator(test::sourcePath("tests/data/broken_requests"))) {
    const std::string name = entry.path().filename().string();
    if (name.find("_stack.yaml") != std::string::npos) continue;  // a stack the requests go to
    const YAML::Node node = YAML::LoadFile(entry.path().string());
    out.push_back({name, node["stack"].as<std::string>(), node["expect"].as<std::string>(), YAML::Dump(node["request"]),
                   node["repeat_sequence"] && node["repeat_sequence"].as<bool>()});
  }
  std::sort(out.begin(), out.end(), [](const BrokenRequest& a, const BrokenRequest& b) { return a.file < b.file; });
  return out;
}

template <class Array>
void readArray(const YAML::Node& node, Array& into) {
  if (!node) return;
  for (size_t k = 0; k < into.size() && k < node.size(); ++k) into[k] = node[k].as<double>();
}

/// The request a corpus file describes; a robot stack's joint arrays get one
/// entry per joint plus the file's `joints:` offsets, and `joint_nan` puts a
/// NaN in one of them.
forcedist::msg::Request requestOf(const std::string& text, int joints) {
  const YAML::Node r = YAML::Load(text);
  forcedist::msg::Request m;
  readArray(r["force"], m.force());
  readArray(r["moment"], m.moment());
  readArray(r["reference_point"], m.reference_point());
  m.has_robot_state(r["has_robot_state"] && r["has_robot_state"].as<bool>());
  readArray(r["base_position"], m.base_position());
  readArray(r["base_orientation"], m.base_orientation());
  readArray(r["base_linear_acceleration"], m.base_linear_acceleration());
  if (m.has_robot_state()) {
    auto count = [&](const char* key) {
      const int offset = r["joints"] && r["joints"][key] ? r["joints"][key].as<int>() : 0;
      return static_cast<size_t>(std::max(0, joints + offset));
    };
    m.joint_positions().assign(count("positions"), 0.0);
    m.joint_velocities().assign(count("velocities"), 0.0);
    m.joint_accelerations().assign(count("accelerations"), 0.0);
    if (r["joint_nan"] && r["joint_nan"].as<std::string>() == "velocities" && !m.joint_velocities().empty())
      m.joint_velocities()[0] = std::nan("");
  }
  if (const YAML::Node contacts = r["contacts"]) {
    m.contacts().resize(contacts.size());
    for (size_t k = 0; k < contacts.size(); ++k) {
      forcedist::msg::ContactState& c = m.contacts()[k];
      c.name(contacts[k]["name"].as<std::string>());
      c.active(contacts[k]["active"].as<bool>());
      readArray(contacts[k]["position"], c.position());
      readArray(contacts[k]["rotation"], c.rotation());
      readArray(contacts[k]["imposed_force"], c.imposed_force());
    }
  }
  return m;
}

}  // namespace

TEST(Dds, AStacksDdsSectionGivesTheSettingsAndItsDefaultsAreTheSettingsDefaults) {
  Registries registries = test::builtinRegistries();
  const transports::DdsSettings plain = transports::ddsSettingsFrom(loadStack(kDoubleSupport, registries).dds);
  const transports::DdsSettings defaults;
  EXPECT_EQ(plain.domain, defaults.domain);
  EXPECT_EQ(plain.topic_prefix, defaults.topic_prefix);
  EXPECT_EQ(plain.partition, defaults.partition);
  EXPECT_EQ(plain.transport, defaults.transport);
  EXPECT_EQ(plain.loopback_only, defaults.loopback_only);
  EXPECT_EQ(plain.ros2_naming, defaults.ros2_naming);
  EXPECT_EQ(plain.deadline_ms, defaults.deadline_ms);
  EXPECT_EQ(plain.liveliness_ms, defaults.liveliness_ms);
  EXPECT_EQ(plain.security, defaults.security);

  const Stack stack = test::stackFromYaml(R"(
contacts:
  - {name: hand, type: point, position: [0, 0, 1], friction: 0.5}
objectives:
  - {type: force_norm}
dds: {domain: 7, prefix: robot_a/, partition: left_arm, transport: shm, allow_remote: true, ros2: true,
      deadline_ms: 5, liveliness_ms: 200, security: certs/node}
)", registries);
  const transports::DdsSettings s = transports::ddsSettingsFrom(stack.dds);
  EXPECT_EQ(s.domain, 7);
  EXPECT_EQ(s.topic_prefix, "robot_a/");
  EXPECT_EQ(s.partition, "left_arm");
  EXPECT_EQ(s.transport, transports::DdsTransport::shared_memory);
  EXPECT_FALSE(s.loopback_only);
  EXPECT_TRUE(s.ros2_naming);
  EXPECT_EQ(s.deadline_ms, 5);
  EXPECT_EQ(s.liveliness_ms, 200);
  EXPECT_EQ(s.security, test::sourcePath("certs/node"));  // relative to the stack's folder
}

TEST(Dds, EveryRequestGetsExactlyOneMatchingSolutionAt1kHz) {
  const transports::DdsSettings s = isolated("rate");
  Node node(kDoubleSupport, s);
  transports::DistributionClient client(s);
  ASSERT_TRUE(client.waitForNode(20s));
  constexpr std::uint64_t kRequests = 10000;  // 10 s at 1 kHz
  std::set<std::uint64_t> answered;
  std::uint64_t duplicates = 0, mismatched = 0;
  forcedist::msg::Solution solution;
  const auto start = std::chrono::steady_clock::now();
  auto take = [&](std::chrono::microseconds wait) {
    while (client.receive(solution, wait)) {
      wait = 0us;
      if (!answered.insert(solution.sequence_number()).second) ++duplicates;
      if (solution.stamp_ns() != static_cast<std::int64_t>(solution.sequence_number()) * 1000) ++mismatched;
      EXPECT_EQ(solution.status(), "optimal") << solution.reason();
    }
  };
  for (std::uint64_t seq = 1; seq <= kRequests; ++seq) {
    forcedist::msg::Request r = standing(seq);
    r.moment()[1] = -17.6 + 5.0 * std::sin(0.001 * static_cast<double>(seq));
    ASSERT_TRUE(client.send(r));
    const auto next = start + std::chrono::microseconds(1000 * seq);
    while (std::chrono::steady_clock::now() < next)
      take(std::chrono::duration_cast<std::chrono::microseconds>(next - std::chrono::steady_clock::now()));
  }
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (answered.size() < kRequests && std::chrono::steady_clock::now() < deadline) take(10ms);
  EXPECT_EQ(answered.size(), kRequests);
  EXPECT_EQ(*answered.begin(), 1u);
  EXPECT_EQ(*answered.rbegin(), kRequests);
  EXPECT_EQ(duplicates, 0u);
  EXPECT_EQ(mismatched, 0u);
  EXPECT_EQ(node.stop(), 0);  // SIGTERM: a clean shutdown
}

// The broken-request corpus, each file sent to a node of its stack as a
// controller would send it: each gets its answer (invalid_input with the
// reason, or the honest status of an impossible wrench), and the request after
// it is solved: the node keeps serving and a refused request changed nothing.
TEST(Dds, EveryRequestOfTheBrokenCorpusIsAnsweredAndTheNextIsSolved) {
  std::map<std::string, std::vector<BrokenRequest>> by_stack;
  for (BrokenRequest& b : brokenRequests()) by_stack[b.stack].push_back(std::move(b));
  size_t files = 0;
  for (const auto& [stack, requests] : by_stack) files += requests.size();
  EXPECT_GE(files, 25u);
  Registries registries = test::builtinRegistries();
  int node_index = 0;
  for (const auto& [stack_path, requests] : by_stack) {
    SCOPED_TRACE(stack_path);
    const Stack stack = loadStack(test::sourcePath(stack_path), registries, LoadStage::checked);
    const int joints = stack.robot ? stack.robot->numJoints() : 0;
    const transports::DdsSettings s = isolated("corpus" + std::to_string(node_index++));
    Node node(test::sourcePath(stack_path), s);
    transports::DistributionClient client(s);
    ASSERT_TRUE(client.waitForNode(20s));
    // What a sound request to this stack looks like: standing still.
    const std::string sound = stack.robot ? "{has_robot_state: true, base_position: [0, 0, 0.93], base_orientation: [1, 0, 0, 0]}"
                                          : "{force: [0, 0, 588.6], moment: [0, -17.6, 0]}";
    std::uint64_t sequence = 0;
    forcedist::msg::Solution solution;
    auto ask = [&](forcedist::msg::Request r, std::uint64_t number) {
      r.sequence_number(number);
      EXPECT_TRUE(client.send(r));
      EXPECT_TRUE(client.receive(solution, 5s));
      EXPECT_EQ(solution.sequence_number(), number);
      return solution.status() + ": " + solution.reason();
    };
    for (const BrokenRequest& b : requests) {
      SCOPED_TRACE(b.file);
      if (b.repeat_sequence) ask(requestOf(b.request, joints), ++sequence);
      const std::string answer = ask(requestOf(b.request, joints), b.repeat_sequence ? sequence : ++sequence);
      EXPECT_NE(answer.find(b.expect), std::string::npos) << answer;
      const std::string next = ask(requestOf(sound, joints), ++sequence);
      EXPECT_EQ(next.rfind("optimal", 0), 0u) << next;
    }
  }
}

TEST(Dds, MalformedRequestsAreAnsweredInvalidAndTheNodeKeepsServing) {
  const transports::DdsSettings s = isolated("malformed");
  Node node(kDoubleSupport, s);
  transports::DistributionClient client(s);
  ASSERT_TRUE(client.waitForNode(20s));
  forcedist::msg::Solution solution;
  auto ask = [&](const forcedist::msg::Request& r) {
    EXPECT_TRUE(client.send(r));
    EXPECT_TRUE(client.receive(solution, 5s));
    EXPECT_EQ(solution.sequence_number(), r.sequence_number());
    return solution.status() + ": " + solution.reason();
  };
  EXPECT_EQ(ask(standing(1)).rfind("optimal", 0), 0u);
  forcedist::msg::Request nan = standing(2);
  nan.force()[2] = std::nan("");
  EXPECT_NE(ask(nan).find("invalid_input: NaN or Inf in the wrench"), std::string::npos) << solution.reason();
  forcedist::msg::Request unknown = standing(3);
  unknown.contacts().resize(1);
  unknown.contacts()[0].name("left_hand");
  unknown.contacts()[0].active(true);
  EXPECT_NE(ask(unknown).find("invalid_input: unknown contact 'left_hand'"), std::string::npos);
  forcedist::msg::Request robot = standing(4);
  robot.has_robot_state(true);
  EXPECT_NE(ask(robot).find("invalid_input: this stack has no robot"), std::string::npos);
  forcedist::msg::Request pose = standing(5);
  pose.contacts().resize(1);
  pose.contacts()[0].name("left_foot");
  pose.contacts()[0].active(true);
  pose.contacts()[0].rotation({2, 0, 0, 0, 1, 0, 0, 0, 1});
  EXPECT_NE(ask(pose).find("invalid_input: contact 'left_foot': a pose with NaN or Inf, or a rotation"), std::string::npos);
  EXPECT_EQ(ask(standing(6)).rfind("optimal", 0), 0u);
  EXPECT_NE(ask(standing(6)).find("invalid_input: sequence_number does not increase (after 6)"), std::string::npos);
  EXPECT_NE(ask(standing(3)).find("invalid_input: sequence_number does not increase"), std::string::npos);
  EXPECT_EQ(ask(standing(7)).rfind("optimal", 0), 0u);  // still serving
}

TEST(Dds, RequestsMakeAndBreakSwitchableContactsThroughTheirRamp) {
  const transports::DdsSettings s = isolated("switching");
  Node node(test::sourcePath("examples/stacks/hand_touch.yaml"), s);  // right_hand: ramp_time 0.2 s, max 150 N
  transports::DistributionClient client(s);
  ASSERT_TRUE(client.waitForNode(20s));
  forcedist::msg::Solution solution;
  std::uint64_t sequence = 0;
  auto ask = [&](bool hand_active, const std::string& contact = "right_hand") {
    forcedist::msg::Request r = standing(++sequence);
    r.stamp_ns(static_cast<std::int64_t>(sequence) * 1'000'000);  // 1 kHz
    r.moment({0, -0.09 * 588.6, 0});                               // leaning towards the table
    r.contacts().resize(1);
    r.contacts()[0].name(contact);
    r.contacts()[0].active(hand_active);
    r.contacts()[0].position({0.35, -0.25, 0.9});
    r.contacts()[0].rotation({1, 0, 0, 0, 1, 0, 0, 0, 1});
    if (!hand_active) r.contacts()[0].position({std::nan(""), 0, 0});  // a broken contact's pose is not read
    EXPECT_TRUE(client.send(r));
    EXPECT_TRUE(client.receive(solution, 5s));
    EXPECT_EQ(solution.sequence_number(), r.sequence_number());
    return solution.status() + ": " + solution.reason();
  };
  auto hand = [&]() -> const forcedist::msg::ContactSolution& { return solution.contacts()[2]; };
  EXPECT_NE(ask(false, "left_foot").find("invalid_input: contact 'left_foot': active = false needs a switchable contact"),
            std::string::npos);
  ASSERT_EQ(ask(true).rfind("optimal", 0), 0u) << solution.reason();
  EXPECT_EQ(hand().phase(), 2);  // on: the first instance starts settled
  const double loaded = hand().force()[2];
  EXPECT_GT(loaded, 1.0);
  // Broken: the limit falls by 150 N · 1 ms / 0.2 s per request; after 0.2 s nothing, exactly.
  double previous = loaded;
  for (int k = 1; k <= 200; ++k) {
    ASSERT_EQ(ask(false).rfind("optimal", 0), 0u) << "request " << k << ": " << solution.reason();
    EXPECT_LE(std::abs(hand().force()[2] - previous), 0.75 + 1e-6);
    EXPECT_LE(hand().force()[2], hand().normal_force_limit() + 1e-6);
    previous = hand().force()[2];
    if (k < 200) {
      EXPECT_EQ(hand().phase(), 1) << k;  // ramping
    }
  }
  EXPECT_EQ(hand().phase(), 0);
  EXPECT_EQ(hand().force()[2], 0.0);
  EXPECT_EQ(hand().vertex_forces()[2], 0.0);
  EXPECT_EQ(ask(true).rfind("optimal", 0), 0u);  // made again: ramping up
  EXPECT_EQ(hand().phase(), 1);
  EXPECT_NEAR(hand().normal_force_limit(), 0.75, 1e-9);
}

TEST(Dds, AnInfeasibleRequestCarriesThePolicysAnswer) {
  const std::string stack = std::string(FORCEDIST_BINARY_DIR) + "/test_dds_least_violation.yaml";
  {
    std::ifstream in(kDoubleSupport);
    std::stringstream text;
    text << in.rdbuf();
    std::string yaml = text.str();
    yaml.replace(yaml.find("wrenches:"), std::string("wrenches:").size(), "# wrenches:");
    std::ofstream(stack) << yaml << "\ninfeasibility: {policy: least_violation}\n";
  }
  const transports::DdsSettings s = isolated("policy");
  Node node(stack, s);
  transports::DistributionClient client(s);
  ASSERT_TRUE(client.waitForNode(20s));
  forcedist::msg::Solution solution;
  forcedist::msg::Request beyond = standing(1);
  beyond.moment({0, -0.3 * 588.6, 0});  // the ZMP beyond the toes
  ASSERT_TRUE(client.send(beyond));
  ASSERT_TRUE(client.receive(solution, 5s));
  EXPECT_EQ(solution.status(), "infeasible");
  EXPECT_TRUE(solution.has_certificate());
  EXPECT_EQ(solution.fallback_policy(), "least_violation");
  EXPECT_GT(std::abs(solution.fallback_unmet_wrench()[4]), 10.0);
  double total = 0;
  for (const auto& c : solution.fallback_contacts()) total += c.force()[2];
  EXPECT_GT(total, 500.0);  // the feet still carry the weight
  ASSERT_TRUE(client.send(standing(2)));
  ASSERT_TRUE(client.receive(solution, 5s));
  EXPECT_EQ(solution.status(), "optimal");
  EXPECT_EQ(solution.fallback_policy(), "");
}

TEST(Dds, RobotStackRequestsCarryTheStateAndGetJointTorques) {
  const transports::DdsSettings s = isolated("robot");
  Node node(test::sourcePath("examples/stacks/humanoid/double_support.yaml"), s);
  transports::DistributionClient client(s);
  ASSERT_TRUE(client.waitForNode(20s));
  Registries registries = test::builtinRegistries();
  const auto robot = test::bundledRobot(registries);
  forcedist::msg::Request r;
  r.sequence_number(1);
  r.has_robot_state(true);
  r.base_position({0, 0, 0.93});
  r.base_orientation({1, 0, 0, 0});
  r.joint_positions().assign(static_cast<size_t>(robot->numJoints()), 0.0);
  r.joint_velocities().assign(static_cast<size_t>(robot->numJoints()), 0.0);
  r.joint_accelerations().assign(static_cast<size_t>(robot->numJoints()) - 1, 0.0);  // one short
  forcedist::msg::Solution solution;
  ASSERT_TRUE(client.send(r));
  ASSERT_TRUE(client.receive(solution, 5s));
  EXPECT_EQ(solution.status(), "invalid_input");
  EXPECT_NE(solution.reason().find("one entry per joint"), std::string::npos) << solution.reason();
  r.sequence_number(2);
  r.joint_accelerations().push_back(0.0);
  ASSERT_TRUE(client.send(r));
  ASSERT_TRUE(client.receive(solution, 5s));
  EXPECT_EQ(solution.status(), "optimal") << solution.reason();
  ASSERT_EQ(solution.joint_torques().size(), static_cast<size_t>(robot->numJoints()));
  double total = 0;
  for (const auto& contact : solution.contacts()) total += contact.force()[2];
  EXPECT_NEAR(total, robot->totalMass() * 9.81, 1e-6 * total);  // standing still, straight legs: the weight
}

TEST(Dds, PartitionsKeepTwoRobotsNodesApart) {
  transports::DdsSettings a = isolated("robot_a"), b = isolated("robot_b");
  Node node_a(kDoubleSupport, a), node_b(kDoubleSupport, b);
  transports::DistributionClient client(a);
  ASSERT_TRUE(client.waitForNode(20s));
  for (std::uint64_t seq = 1; seq <= 50; ++seq) ASSERT_TRUE(client.send(standing(seq)));
  forcedist::msg::Solution solution;
  int received = 0;
  while (client.receive(solution, 2s)) ++received;
  EXPECT_EQ(received, 50);  // node_b, in another partition, answered none of them
}

TEST(Dds, AKilledControllersReplacementIsServed) {
  const transports::DdsSettings s = isolated("replaced");
  Node node(kDoubleSupport, s);
  const std::string controller = std::string(FORCEDIST_BINARY_DIR) + "/bin/forcedist_dds_controller";
  const std::string args = " --domain " + std::to_string(s.domain) + " --partition " + s.partition;
  const std::string domain = std::to_string(s.domain);
  const pid_t first = fork();
  if (first == 0) {  // the controller itself (no shell between: SIGKILL must reach it)
    const int null = open("/dev/null", O_WRONLY);
    dup2(null, 1);
    dup2(null, 2);
    execl(controller.c_str(), controller.c_str(), "--domain", domain.c_str(), "--partition", s.partition.c_str(),
          "--seconds", "30", static_cast<char*>(nullptr));
    _exit(127);
  }
  std::this_thread::sleep_for(3s);  // mid-stream
  kill(first, SIGKILL);
  waitpid(first, nullptr, 0);
  const std::string report = std::string(FORCEDIST_BINARY_DIR) + "/test_dds_replacement_" + std::to_string(getpid());
  std::system((controller + args + " --seconds 2 --wait 20 > " + report).c_str());
  std::ifstream in(report);
  std::stringstream text;
  text << in.rdbuf();
  // Every request the replacement sent was answered, none twice (on a loaded
  // machine it may send fewer than 2000: that is the controller's rate, not the node).
  EXPECT_NE(text.str().find(" answered, 0 lost, 0 duplicated"), std::string::npos) << text.str();
  EXPECT_EQ(node.stop(), 0);
}

TEST(Dds, SolvePublishStreamsEveryRowsSolution) {
  const transports::DdsSettings s = isolated("publish");
  transports::DistributionClient subscriber(s);
  // The first 300 rows of the reaching motion.
  const std::string series = std::string(FORCEDIST_BINARY_DIR) + "/test_dds_publish_" + std::to_string(getpid()) + ".csv";
  std::system(("head -301 " + test::sourcePath("examples/motions/reaching.csv") + " > " + series).c_str());
  const std::string command = std::string(FORCEDIST_CLI) + " solve " + kDoubleSupport + " --wrenches " + series +
                              " --out /dev/null --publish --domain " + std::to_string(s.domain) + " --partition " +
                              s.partition + " 2>/dev/null";
  std::thread solve([&] { EXPECT_EQ(WEXITSTATUS(std::system(command.c_str())), 0); });
  forcedist::msg::Solution solution;
  std::set<std::uint64_t> rows;
  while (rows.size() < 300 && subscriber.receive(solution, 20s)) {
    rows.insert(solution.sequence_number());
    EXPECT_EQ(solution.status(), "optimal");
    EXPECT_EQ(solution.contacts().size(), 2u);
  }
  solve.join();
  EXPECT_EQ(rows.size(), 300u);
  EXPECT_EQ(*rows.rbegin(), 300u);
}

TEST(Dds, Ros2NamingAndSharedMemoryStillMeet) {
  for (const bool shm : {false, true}) {
    SCOPED_TRACE(shm ? "shared memory, ROS 2 naming" : "udp, ROS 2 naming");
    transports::DdsSettings s = isolated(shm ? "ros2_shm" : "ros2_udp");
    s.ros2_naming = true;
    if (shm) s.transport = transports::DdsTransport::shared_memory;
    EXPECT_EQ(s.solutionTopic(), "rt/forcedist/solutions");
    Node node(kDoubleSupport, s);
    transports::DistributionClient client(s);
    ASSERT_TRUE(client.waitForNode(20s));
    forcedist::msg::Solution solution;
    ASSERT_TRUE(client.send(standing(1)));
    ASSERT_TRUE(client.receive(solution, 5s));
    EXPECT_EQ(solution.status(), "optimal");
  }
}

// Discovery matches a controller's request writer and solution reader with the
// node separately, and the solution topic is volatile. The node holds a new
// controller's first answer until its writer knows that controller's reader:
// here the reader only comes 200 ms after the first request was sent.
TEST(Dds, ANewControllersFirstAnswerWaitsForItsReader) {
  for (const bool shm : {false, true}) {
    transports::DdsSettings s = isolated(shm ? "first_shm" : "first_udp");
    if (shm) s.transport = transports::DdsTransport::shared_memory;
    SCOPED_TRACE(s.partition);
    Node node(kDoubleSupport, s);
    transports::DdsEndpoints controller(s);
    eprosima::fastdds::dds::DataWriter* writer = controller.requestWriter();
    ASSERT_TRUE(matchedWithin(*writer, 20s)) << "the node's request reader never matched";
    forcedist::msg::Request request = standing(1);
    ASSERT_TRUE(writer->write(&request));
    std::this_thread::sleep_for(200ms);  // well after the node has solved it, well within its wait
    eprosima::fastdds::dds::DataReader* reader = controller.solutionReader();
    ASSERT_TRUE(reader->wait_for_unread_message(eprosima::fastrtps::Duration_t(5.0)));
    forcedist::msg::Solution solution;
    eprosima::fastdds::dds::SampleInfo info;
    ASSERT_EQ(reader->take_next_sample(&solution, &info), ReturnCode_t::RETCODE_OK);
    EXPECT_EQ(solution.sequence_number(), 1u);
    EXPECT_EQ(solution.status(), "optimal");
    EXPECT_EQ(node.stop(), 0);
  }
}

// A participant that writes requests and reads no solutions: its first answer
// is held for the whole wait, once, then written; the rest are not held.
TEST(Dds, AParticipantWithoutAReaderIsHeldOnceThenServed) {
  const transports::DdsSettings s = isolated("no_reader");
  Registries registries = test::builtinRegistries();
  Stack stack = loadStack(kDoubleSupport, registries);
  test::DdsTeardown teardown;  // destroys the DDS entities after the assertions below
  auto node = std::make_shared<transports::DistributionNode>(stack, s);
  auto writer_only = std::make_shared<transports::DdsEndpoints>(s);
  teardown.keep.insert(teardown.keep.end(), {node, writer_only});
  std::atomic<bool> stop{false};
  std::thread serving([&] { node->run(stop, 10); });
  eprosima::fastdds::dds::DataWriter* writer = writer_only->requestWriter();
  ASSERT_TRUE(matchedWithin(*writer, 20s));
  constexpr std::uint64_t kRequests = 3;
  for (std::uint64_t seq = 1; seq <= kRequests; ++seq) {
    forcedist::msg::Request request = standing(seq);
    ASSERT_TRUE(writer->write(&request));
  }
  const auto end = std::chrono::steady_clock::now() + 20s;
  while (node->counters().answered < kRequests && std::chrono::steady_clock::now() < end)
    std::this_thread::sleep_for(10ms);
  stop = true;
  serving.join();
  const transports::NodeCounters c = node->counters();
  EXPECT_EQ(c.answered, kRequests);
  EXPECT_EQ(c.held_for_reader, 1u);
  EXPECT_EQ(c.reader_timeouts, 1u);
}

#ifdef FORCEDIST_CYCLONE_CLIENT
// Another DDS implementation, from the same IDL: Cyclone DDS's requests are
// answered and its reader receives the node's solutions.
TEST(Dds, ACycloneDdsControllerIsAnswered) {
  const transports::DdsSettings s = isolated("cyclone");
  Node node(kDoubleSupport, s);
  // Cyclone on loopback with unicast discovery to the local peers, as the node runs.
  const std::string uri =
      "<CycloneDDS><Domain id=\"any\"><General><Interfaces><NetworkInterface name=\"lo\"/></Interfaces>"
      "<AllowMulticast>false</AllowMulticast></General><Discovery><ParticipantIndex>auto</ParticipantIndex>"
      "<Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery></Domain></CycloneDDS>";
  const std::string report = std::string(FORCEDIST_BINARY_DIR) + "/test_dds_cyclone_" + std::to_string(getpid());
  const std::string command = "CYCLONEDDS_URI='" + uri + "' " + FORCEDIST_CYCLONE_CLIENT + " " +
                              std::to_string(s.domain) + " " + s.partition + " 200 > " + report + " 2>&1";
  const int code = std::system(command.c_str());
  std::ifstream in(report);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(WEXITSTATUS(code), 0) << text.str();
  EXPECT_NE(text.str().find("answered 200 of 200, optimal 200"), std::string::npos) << text.str();
}
#endif

// DDS Security: with credentials from the node's CA a controller is served;
// without credentials, or with an identity from another CA, it neither
// matches the node nor receives a solution.
TEST(Dds, WithSecurityOnlyCredentialedControllersAreServed) {
  const std::string dir = std::string(FORCEDIST_BINARY_DIR) + "/test_dds_security_" + std::to_string(getpid());
  const std::string script = test::sourcePath("scripts/make-dds-security.sh");
  ASSERT_EQ(std::system((script + " " + dir + "/ours node controller >/dev/null").c_str()), 0);
  ASSERT_EQ(std::system((script + " " + dir + "/theirs intruder >/dev/null").c_str()), 0);
  transports::DdsSettings s = isolated("secure");
  // The node's credentials come from its stack (`dds: {security: …}`,
  // relative to the stack file), not the command line.
  const std::string stack = dir + "/secured_stack.yaml";
  {
    std::ifstream in(kDoubleSupport);
    std::ofstream out(stack);
    out << in.rdbuf() << "\ndds:\n  security: ours/node\n";
  }
  Node node(stack, s);
  s.security = dir + "/ours/node";
  forcedist::msg::Solution solution;
  {
    transports::DdsSettings ours = s;
    ours.security = dir + "/ours/controller";
    transports::DistributionClient client(ours);
    ASSERT_TRUE(client.waitForNode(20s));
    ASSERT_TRUE(client.send(standing(1)));
    ASSERT_TRUE(client.receive(solution, 5s));
    EXPECT_EQ(solution.status(), "optimal");
  }
  for (const std::string& who : {std::string(), dir + "/theirs/intruder"}) {
    SCOPED_TRACE(who.empty() ? "no credentials" : "another CA's identity");
    transports::DdsSettings stranger = s;
    stranger.security = who;
    transports::DistributionClient client(stranger);
    EXPECT_FALSE(client.waitForNode(3s));
    client.send(standing(1));
    EXPECT_FALSE(client.receive(solution, 2s));
  }
  EXPECT_EQ(node.stop(), 0);
}
