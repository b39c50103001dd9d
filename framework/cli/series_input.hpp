#pragma once
// The input series of a CLI run, whatever its kind: a wrench series, or with
// `robot:` a motion series; plus contact switching's columns of either. Read
// one row at a time (SeriesReader), so a series of any length runs in bounded
// memory; `solve` and `export` set each row's instance the same way.
#include <memory>
#include <string>

#include "forcedist/series_reader.hpp"
#include "forcedist/series_run.hpp"
#include "forcedist/stack.hpp"

namespace forcedist::cli {

class SeriesInput final : public RowSource {
 public:
  /// `wrenches` / `motion`: the command line's (empty: the config's). Throws
  /// ConfigError for the wrong kind for the stack or a missing series.
  SeriesInput(Stack& stack, const std::string& config, const std::string& wrenches, const std::string& motion);

  const std::string& path() const { return path_; }
  /// Reads the next row; false at the end of the series.
  bool next() override { return reader_->next(); }
  int line() const override { return reader_->line(); }
  double t() const override { return reader_->t(); }
  /// Why the row (or its switching columns) could not be read; empty when it could.
  const std::string& error() const override { return reader_->error(); }
  double progress() const override { return reader_->progress(); }
  /// Sets the current row's instance on the stack it was made for (switching
  /// columns, then the wrench or the robot's state); the row must have no error.
  void apply(Stack& stack) override;

 private:
  std::string path_;
  std::unique_ptr<SeriesReader> reader_;
};

}  // namespace forcedist::cli
