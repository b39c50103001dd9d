// forcedist_dds_roundtrip_bench: what the node adds to a DDS round trip, for
// docs/performance.md.
//
//   build/bin/forcedist_dds_roundtrip_bench [STACK] [--transport udp|shm] [--seconds S] [--rate HZ] [--rounds R]
//
// In one run, on loopback, with the same settings and message sizes, two
// child processes on their own partitions: a raw Fast DDS ping-pong (it
// answers each request with a solution message of the stack's size, solving
// nothing) and `forcedist serve STACK`. This process drives them in turn, R
// rounds (default 10) of S / R seconds each at HZ (default 1000; S default
// 10), so that the machine's drifting load falls on both alike. It prints
// median / p99 / max of the round trip (request written → solution received)
// over all rounds, the node's median solve time, and the node's overhead: the
// median over rounds of (node's round-trip median − raw's − node's solve median).
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "builtins.hpp"
#include "dds_endpoints.hpp"
#include "forcedist/transports/dds_client.hpp"
#include "forcedist/timing_stats.hpp"
#include "message_conversion.hpp"

using namespace forcedist;
using Clock = std::chrono::steady_clock;

namespace {

std::atomic<bool> g_stop{false};
extern "C" void onSignal(int) { g_stop = true; }

std::int64_t nowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch()).count();
}

/// The raw side: every request answered with a solution message of the stack's size, nothing solved.
int echo(const std::string& stack_path, const transports::DdsSettings& settings) {
  Registries registries;
  cli::registerAllBuiltins(registries);
  Stack stack = loadStack(stack_path, registries);
  transports::DdsEndpoints endpoints(settings);
  auto* reader = endpoints.requestReader();
  auto* writer = endpoints.solutionWriter();
  forcedist::msg::Request request;
  forcedist::msg::Solution solution;
  transports::prepareSolutionMessage(*stack.program, solution);
  solution.status("optimal");
  eprosima::fastdds::dds::SampleInfo info;
  std::signal(SIGTERM, onSignal);
  while (!g_stop) {
    if (!reader->wait_for_unread_message(eprosima::fastrtps::Duration_t(0.1))) continue;
    while (reader->take_next_sample(&request, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      solution.sequence_number(request.sequence_number());
      solution.stamp_ns(request.stamp_ns());
      writer->write(&solution);
    }
  }
  return 0;
}

struct Figures {
  std::vector<double> rtt_us, solve_us;
  std::uint64_t sent = 0, answered = 0;
};

/// Drives `client` at `rate` for `seconds`, adding to `f`.
void drive(transports::DistributionClient& client, double rate, double seconds, std::uint64_t& seq, Figures& f) {
  forcedist::msg::Request request;
  request.force({0, 0, 588.6});
  request.moment({0, -17.6, 0});
  forcedist::msg::Solution solution;
  const auto total = static_cast<std::uint64_t>(rate * seconds);
  const std::uint64_t answered_before = f.answered, sent_before = f.sent;
  const auto start = Clock::now();
  auto take = [&](std::chrono::microseconds wait) {
    while (client.receive(solution, wait)) {
      wait = std::chrono::microseconds(0);
      ++f.answered;
      f.rtt_us.push_back(static_cast<double>(nowNs() - solution.stamp_ns()) / 1000.0);
      f.solve_us.push_back(solution.solve_us());
    }
  };
  for (std::uint64_t k = 1; k <= total; ++k) {
    request.sequence_number(++seq);
    request.moment()[1] = -17.6 + 5.0 * std::sin(1e-3 * static_cast<double>(seq));
    request.stamp_ns(nowNs());
    if (client.send(request)) ++f.sent;
    take(std::chrono::microseconds(0));
    const auto next = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(static_cast<double>(k) / rate));
    while (Clock::now() < next) take(std::chrono::duration_cast<std::chrono::microseconds>(next - Clock::now()));
  }
  const auto end = Clock::now() + std::chrono::seconds(2);
  while (f.answered - answered_before < f.sent - sent_before && Clock::now() < end) take(std::chrono::microseconds(10000));
}

double medianOfTail(const std::vector<double>& v, size_t from) {
  return timingStats(std::vector<double>(v.begin() + static_cast<std::ptrdiff_t>(from), v.end())).median;
}

pid_t spawn(const std::vector<std::string>& args) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

void stop(pid_t pid) {
  kill(pid, SIGTERM);
  waitpid(pid, nullptr, 0);
}

void print(const char* what, const Figures& f) {
  const TimingStats t = timingStats(f.rtt_us);
  std::printf("  %-30s %6llu of %6llu answered   round trip median %7.1f us   p99 %8.1f us   max %8.1f us\n", what,
              static_cast<unsigned long long>(f.answered), static_cast<unsigned long long>(f.sent), t.median, t.p99, t.max);
}

}  // namespace

int main(int argc, char** argv) {
  std::string stack_path = std::string(FORCEDIST_SOURCE_DIR) + "/examples/stacks/double_support.yaml";
  transports::DdsSettings settings;
  settings.partition = "roundtrip_bench_" + std::to_string(getpid());
  double rate = 1000, seconds = 10;
  int rounds = 10;
  bool echo_mode = false;
  std::string transport = "udp";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--echo") echo_mode = true;
    else if (a == "--transport" && i + 1 < argc) transport = argv[++i];
    else if (a == "--seconds" && i + 1 < argc) seconds = std::atof(argv[++i]);
    else if (a == "--rate" && i + 1 < argc) rate = std::atof(argv[++i]);
    else if (a == "--rounds" && i + 1 < argc) rounds = std::max(1, std::atoi(argv[++i]));
    else if (a == "--partition" && i + 1 < argc) settings.partition = argv[++i];
    else if (a == "--help") {
      std::printf("usage: forcedist_dds_roundtrip_bench [STACK] [--transport udp|shm] [--seconds S] [--rate HZ] [--rounds R]\n");
      return 0;
    } else stack_path = a;
  }
  settings.transport = transport == "shm" ? transports::DdsTransport::shared_memory : transports::DdsTransport::udp;
  if (echo_mode) return echo(stack_path, settings);

  const std::string self = argv[0];
  transports::DdsSettings raw_settings = settings, node_settings = settings;
  raw_settings.partition += "_raw";
  node_settings.partition += "_node";
  const pid_t raw = spawn({self, stack_path, "--echo", "--transport", transport, "--partition", raw_settings.partition});
  const pid_t node = spawn({FORCEDIST_CLI, "serve", stack_path, "--transport", transport, "--partition", node_settings.partition});
  Figures baseline, served;
  std::vector<double> overheads;
  {
    transports::DistributionClient raw_client(raw_settings), node_client(node_settings);
    if (raw_client.waitForNode(std::chrono::seconds(20)) && node_client.waitForNode(std::chrono::seconds(20))) {
      std::uint64_t raw_seq = 0, node_seq = 0;
      for (int r = 0; r < rounds; ++r) {
        const size_t raw_from = baseline.rtt_us.size(), node_from = served.rtt_us.size();
        // Alternate which goes first, so neither always follows the other.
        if (r % 2 == 0) drive(raw_client, rate, seconds / rounds, raw_seq, baseline);
        drive(node_client, rate, seconds / rounds, node_seq, served);
        if (r % 2 == 1) drive(raw_client, rate, seconds / rounds, raw_seq, baseline);
        if (baseline.rtt_us.size() > raw_from && served.rtt_us.size() > node_from)
          overheads.push_back(medianOfTail(served.rtt_us, node_from) - medianOfTail(baseline.rtt_us, raw_from) -
                              medianOfTail(served.solve_us, node_from));
      }
    }
  }
  stop(raw);
  stop(node);

  std::printf("%s over %s at %.0f Hz, %.0f s each in %d alternating rounds:\n", stack_path.c_str(), transport.c_str(),
              rate, seconds, rounds);
  print("raw Fast DDS ping-pong", baseline);
  print("forcedist serve", served);
  const TimingStats adds = timingStats(overheads);
  std::printf("  node's solve median %.1f us; the node adds %.1f us at the median over raw ping-pong plus its solve "
              "(median of %zu rounds; rounds range %.1f to %.1f us)\n",
              timingStats(served.solve_us).median, adds.median, overheads.size(),
              overheads.empty() ? 0.0 : *std::min_element(overheads.begin(), overheads.end()), adds.max);
  return baseline.answered == baseline.sent && served.answered == served.sent ? 0 : 1;
}
