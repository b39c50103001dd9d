// An example controller in its own process: it sends the reaching motion's
// wrenches to a `forcedist serve` node at a fixed rate, consumes the
// solutions and prints round-trip latency statistics (request written →
// solution received) and how many requests went unanswered.
//
//   forcedist serve examples/stacks/double_support.yaml &
//   forcedist_dds_controller --wrenches examples/motions/reaching.csv --rate 1000 --seconds 10
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <thread>
#include <vector>

#include "forcedist/timing_stats.hpp"
#include "forcedist/transports/dds_client.hpp"
#include "forcedist/wrench_series.hpp"

using namespace forcedist;
using Clock = std::chrono::steady_clock;

namespace {

/// How long the controller waits for the last solutions after its last request.
constexpr std::chrono::milliseconds kDrain(1000);
/// How long a probe request waits for its answer before the next probe.
constexpr std::chrono::milliseconds kProbePeriod(50);

std::int64_t nowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch()).count();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"forcedist example DDS controller: wrenches to a `forcedist serve` node, round-trip statistics"};
  std::string wrenches = std::string(FORCEDIST_SOURCE_DIR) + "/examples/motions/reaching.csv";
  double rate = 1000, seconds = 10, timeout_s = 10;
  transports::DdsSettings settings;
  std::string transport = "udp";
  app.add_option("--wrenches", wrenches, "wrench series CSV, sent in a loop")->check(CLI::ExistingFile)->capture_default_str();
  app.add_option("--rate", rate, "requests per second")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--seconds", seconds, "how long to send")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--wait", timeout_s, "seconds to wait for the node to appear")->capture_default_str();
  app.add_option("--domain", settings.domain, "DDS domain id");
  app.add_option("--prefix", settings.topic_prefix, "topic prefix")->capture_default_str();
  app.add_option("--partition", settings.partition, "DDS partition");
  app.add_option("--transport", transport, "udp or shm")->check(CLI::IsMember({"udp", "shm"}));
  app.add_flag("--ros2", settings.ros2_naming, "ROS 2 naming");
  app.add_option("--security", settings.security, "DDS Security credentials DIR/NAME");
  CLI11_PARSE(app, argc, argv);
  settings.transport = transport == "shm" ? transports::DdsTransport::shared_memory : transports::DdsTransport::udp;

  try {
    const std::vector<WrenchRow> rows = readWrenchSeries(wrenches, Vector3d::Zero());
    transports::DistributionClient client(settings);
    if (!client.waitForNode(std::chrono::milliseconds(static_cast<int>(timeout_s * 1000)))) {
      std::fprintf(stderr, "no forcedist node on domain %d, topics %s / %s\n", settings.domain,
                   settings.requestTopic().c_str(), settings.solutionTopic().c_str());
      return 2;
    }
    const auto total = static_cast<std::uint64_t>(rate * seconds);
    const auto period = std::chrono::duration<double>(1.0 / rate);
    std::vector<double> rtt_us, solve_us;
    rtt_us.reserve(total);
    solve_us.reserve(total);
    std::vector<bool> answered(total + 1, false);
    std::uint64_t received = 0, duplicates = 0, not_optimal = 0;
    forcedist::msg::Request request;
    forcedist::msg::Solution solution;
    auto fill = [&](std::uint64_t seq, const WrenchRow& row) {
      request.sequence_number(seq);
      for (int k = 0; k < 3; ++k) {
        request.force()[static_cast<size_t>(k)] = row.wrench.force[k];
        request.moment()[static_cast<size_t>(k)] = row.wrench.moment[k];
        request.reference_point()[static_cast<size_t>(k)] = row.wrench.reference_point[k];
      }
      request.stamp_ns(nowNs());
    };
    // Discovery matches the two directions separately: the node's solution
    // writer may not know this controller yet when its request reader does.
    // Probe until one request is answered; the measured stream follows them.
    std::uint64_t base = 0;
    for (bool heard = false; !heard;) {
      if (static_cast<double>(base * static_cast<std::uint64_t>(kProbePeriod.count())) > timeout_s * 1000) {
        std::fprintf(stderr, "the forcedist node answered none of %llu probe requests\n", static_cast<unsigned long long>(base));
        return 2;
      }
      fill(++base, rows.front());
      client.send(request);
      heard = client.receive(solution, kProbePeriod) && solution.sequence_number() <= base;
    }
    auto drain = [&](std::chrono::microseconds wait) {
      while (client.receive(solution, wait)) {
        wait = std::chrono::microseconds(0);
        if (solution.sequence_number() <= base) continue;  // a probe's answer
        const std::uint64_t seq = solution.sequence_number() - base;
        if (seq > total) continue;
        if (answered[seq]) {
          ++duplicates;
          continue;
        }
        answered[seq] = true;
        ++received;
        rtt_us.push_back(static_cast<double>(nowNs() - solution.stamp_ns()) / 1000.0);
        solve_us.push_back(solution.solve_us());
        if (solution.status() != "optimal") ++not_optimal;
      }
    };
    const auto start = Clock::now();
    const auto stop_sending = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
    std::uint64_t sent = 0, refused = 0;
    for (std::uint64_t seq = 1; seq <= total && Clock::now() < stop_sending; ++seq) {
      fill(base + seq, rows[(seq - 1) % rows.size()]);
      if (client.send(request))
        ++sent;
      else
        ++refused;  // the writer's queue stayed full: the node is not keeping up
      drain(std::chrono::microseconds(0));  // keep up even when the schedule slips
      const auto next = start + std::chrono::duration_cast<Clock::duration>(period * static_cast<double>(seq));
      while (Clock::now() < next) drain(std::chrono::duration_cast<std::chrono::microseconds>(next - Clock::now()));
    }
    const auto end = Clock::now() + kDrain;
    const double send_seconds = std::chrono::duration<double>(Clock::now() - start).count();
    while (received < sent && Clock::now() < end) drain(std::chrono::microseconds(10000));
    if (sent < total)
      std::printf("could not keep %.0f Hz: %llu of %llu requests sent in %.1f s (%.0f Hz), %llu refused by a full queue\n",
                  rate, static_cast<unsigned long long>(sent), static_cast<unsigned long long>(total), send_seconds,
                  static_cast<double>(sent) / send_seconds, static_cast<unsigned long long>(refused));
    std::printf("%llu requests at %.0f Hz over %.1f s: %llu answered, %llu lost, %llu duplicated, %llu not optimal\n",
                static_cast<unsigned long long>(sent), rate, send_seconds, static_cast<unsigned long long>(received),
                static_cast<unsigned long long>(sent - received), static_cast<unsigned long long>(duplicates),
                static_cast<unsigned long long>(not_optimal));
    const TimingStats rtt = timingStats(rtt_us);
    std::printf("round trip: median %.1f us, p99 %.1f us, max %.1f us; solve: median %.1f us\n", rtt.median, rtt.p99,
                rtt.max, timingStats(solve_us).median);
    return sent == total && received == total && duplicates == 0 ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}
