#pragma once
// What the DDS tests share: a `forcedist serve` node in its own process, and
// settings no other test (or parallel test process) meets.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <string>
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

/// Settings no other test (or parallel test process) shares.
inline forcedist::transports::DdsSettings isolated(const std::string& name) {
  forcedist::transports::DdsSettings s;
  s.domain = 40 + static_cast<int>(getpid() % 50);
  s.partition = name + "_" + std::to_string(getpid());
  return s;
}

}  // namespace forcedist::test
