#pragma once
// What the DDS tests share: a `forcedist serve` node in its own process, and
// settings no other test (or parallel test process) meets.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "forcedist/transports/dds_settings.hpp"

namespace forcedist::test {

/// A `forcedist serve` child process, stopped (SIGTERM) and reaped on destruction.
class Node {
 public:
  Node(const std::string& stack, const forcedist::transports::DdsSettings& s) {
    std::vector<std::string> args = {FORCEDIST_CLI, "serve", stack, "--domain", std::to_string(s.domain),
                                     "--partition", s.partition, "--prefix", s.topic_prefix};
    if (s.ros2_naming) args.push_back("--ros2");
    if (s.transport == forcedist::transports::DdsTransport::shared_memory) args.insert(args.end(), {"--transport", "shm"});
    if (!s.security.empty()) args.insert(args.end(), {"--security", s.security});
    pid_ = fork();
    if (pid_ == 0) {
      std::vector<char*> argv;
      for (std::string& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      execv(FORCEDIST_CLI, argv.data());
      _exit(127);
    }
  }
  /// The exit status after SIGTERM.
  int stop() {
    if (pid_ <= 0) return -1;
    kill(pid_, SIGTERM);
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  ~Node() { stop(); }

 private:
  pid_t pid_ = -1;
};

/// Fast DDS 2.9 can deadlock deleting a writer (in removeRTPSWriter) while
/// other participants of the same process run their timers
/// (eProsima/Fast-DDS#6193, #6502), which would hang the suite. A test that keeps several
/// participants in its process holds its DDS entities in `keep`, makes its
/// assertions, then lets the watchdog destroy them: if that takes longer than
/// `limit`, the process says so and exits with the test's own result, which
/// the entities' destruction cannot change.
class DdsTeardown {
 public:
  explicit DdsTeardown(std::chrono::seconds limit = std::chrono::seconds(60)) : limit_(limit) {}
  ~DdsTeardown() {
    std::thread watchdog([this] {
      std::unique_lock<std::mutex> lock(mutex_);
      if (done_cv_.wait_for(lock, limit_, [this] { return done_; })) return;
      const bool failed = ::testing::Test::HasFailure();
      std::fprintf(stderr,
                   "Fast DDS did not delete this test's entities within %lld s (its known teardown deadlock with "
                   "several participants in one process); exiting with the test's result: %s\n",
                   static_cast<long long>(limit_.count()), failed ? "failed" : "passed");
      std::fflush(stderr);
      std::_Exit(failed ? 1 : 0);
    });
    while (!keep.empty()) keep.pop_back();  // newest first, as scopes unwind
    {
      std::lock_guard<std::mutex> lock(mutex_);
      done_ = true;
    }
    done_cv_.notify_one();
    watchdog.join();
  }
  std::vector<std::shared_ptr<void>> keep;

 private:
  std::chrono::seconds limit_;
  std::mutex mutex_;
  std::condition_variable done_cv_;
  bool done_ = false;
};

/// Settings no other test (or parallel test process) shares.
inline forcedist::transports::DdsSettings isolated(const std::string& name) {
  forcedist::transports::DdsSettings s;
  s.domain = 40 + static_cast<int>(getpid() % 50);
  s.partition = name + "_" + std::to_string(getpid());
  return s;
}

}  // namespace forcedist::test
