#pragma once
// The files the CLI writes (solutions, plots, logs, tables). Each is opened
// before the work starts, so that a path that cannot be written fails first;
// refused when it names one of the run's inputs; and checked when finished,
// so that a full disk or a closed stream ends as an error, never as exit 0
// with the data gone.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "forcedist/error.hpp"

namespace forcedist::cli {

/// Writing an output failed after it was opened (exit 1: the environment, not the input).
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class OutputFile {
 public:
  /// `path` empty: standard output when `stdout_when_empty`, else no output at all.
  /// Throws ConfigError when `path` is one of `inputs` or cannot be opened.
  OutputFile(std::string path, const std::vector<std::string>& inputs, bool stdout_when_empty = false)
      : path_(std::move(path)), to_stdout_(path_.empty() && stdout_when_empty) {
    if (path_.empty()) return;
    std::error_code ec;
    for (const std::string& input : inputs)
      if (!input.empty() && std::filesystem::equivalent(path_, input, ec))
        throw ConfigError(path_ + ": is an input of this run (" + input + "); refusing to overwrite it");
    file_.open(path_);
    if (!file_) throw ConfigError(path_ + ": cannot open for writing");
  }

  bool enabled() const { return to_stdout_ || file_.is_open(); }
  const std::string& path() const { return path_; }
  std::ostream& stream() { return to_stdout_ ? std::cout : file_; }

  /// Flushes and closes; throws OutputError naming the output when any write failed.
  void finish() {
    if (!enabled()) return;
    std::ostream& out = stream();
    out.flush();
    const bool failed = !out;
    if (file_.is_open()) file_.close();
    if (failed || file_.fail())
      throw OutputError((to_stdout_ ? std::string("standard output") : path_) +
                        ": writing failed (disk full, or the stream was closed); the output is incomplete");
  }

 private:
  std::string path_;
  bool to_stdout_ = false;
  std::ofstream file_;
};

}  // namespace forcedist::cli
