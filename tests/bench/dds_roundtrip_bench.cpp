// forcedist_dds_roundtrip_bench: what the node adds to a DDS round trip, for
// docs/performance.md.
//
//   build/bin/forcedist_dds_roundtrip_bench [STACK] [--transport udp|shm] [--seconds S] [--rate HZ]
//
// In one run, on loopback, with the same settings and message sizes: first a
// raw Fast DDS ping-pong (a child process answers each request with a
// solution message of the stack's size, solving nothing), then `forcedist
// serve STACK` in a child process. Each is driven at HZ (default 1000) for S
// seconds (default 5) by this process, which prints median / p99 / max of the
// round trip (request written → solution received), the node's median solve
// time, and the node's overhead: its median round trip minus the raw one
// minus its median solve time.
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

Figures drive(const transports::DdsSettings& settings, double rate, double seconds) {
  Figures f;
  transports::DistributionClient client(settings);
  if (!client.waitForNode(std::chrono::seconds(20))) return f;
  forcedist::msg::Request request;
  request.force({0, 0, 588.6});
  request.moment({0, -17.6, 0});
  forcedist::msg::Solution solution;
  const auto total = static_cast<std::uint64_t>(rate * seconds);
  const auto start = Clock::now();
  auto take = [&](std::chrono::microseconds wait) {
    while (client.receive(solution, wait)) {
      wait = std::chrono::microseconds(0);
      ++f.answered;
      f.rtt_us.push_back(static_cast<double>(nowNs() - solution.stamp_ns()) / 1000.0);
      f.solve_us.push_back(solution.solve_us());
    }
  };
  for (std::uint64_t seq = 1; seq <= total; ++seq) {
    request.sequence_number(seq);
    request.moment()[1] = -17.6 + 5.0 * std::sin(1e-3 * static_cast<double>(seq));
    request.stamp_ns(nowNs());
    if (client.send(request)) ++f.sent;
    take(std::chrono::microseconds(0));
    const auto next = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(static_cast<double>(seq) / rate));
    while (Clock::now() < next) take(std::chrono::duration_cast<std::chrono::microseconds>(next - Clock::now()));
  }
  const auto end = Clock::now() + std::chrono::seconds(2);
  while (f.answered < f.sent && Clock::now() < end) take(std::chrono::microseconds(10000));
  return f;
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
  double rate = 1000, seconds = 5;
  bool echo_mode = false;
  std::string transport = "udp";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--echo") echo_mode = true;
    else if (a == "--transport" && i + 1 < argc) transport = argv[++i];
    else if (a == "--seconds" && i + 1 < argc) seconds = std::atof(argv[++i]);
    else if (a == "--rate" && i + 1 < argc) rate = std::atof(argv[++i]);
    else if (a == "--partition" && i + 1 < argc) settings.partition = argv[++i];
    else if (a == "--help") {
      std::printf("usage: forcedist_dds_roundtrip_bench [STACK] [--transport udp|shm] [--seconds S] [--rate HZ]\n");
      return 0;
    } else stack_path = a;
  }
  settings.transport = transport == "shm" ? transports::DdsTransport::shared_memory : transports::DdsTransport::udp;
  if (echo_mode) return echo(stack_path, settings);

  const std::string self = argv[0];
  const pid_t raw = spawn({self, stack_path, "--echo", "--transport", transport, "--partition", settings.partition});
  const Figures baseline = drive(settings, rate, seconds);
  stop(raw);
  const pid_t node = spawn({FORCEDIST_CLI, "serve", stack_path, "--transport", transport, "--partition", settings.partition});
  const Figures served = drive(settings, rate, seconds);
  stop(node);

  std::printf("%s over %s at %.0f Hz, %.0f s each:\n", stack_path.c_str(), transport.c_str(), rate, seconds);
  print("raw Fast DDS ping-pong", baseline);
  print("forcedist serve", served);
  const double raw_median = timingStats(baseline.rtt_us).median, node_median = timingStats(served.rtt_us).median;
  const double solve = timingStats(served.solve_us).median;
  std::printf("  node's solve median %.1f us; the node adds %.1f us at the median over raw ping-pong plus its solve\n",
              solve, node_median - raw_median - solve);
  return baseline.answered == baseline.sent && served.answered == served.sent ? 0 : 1;
}
