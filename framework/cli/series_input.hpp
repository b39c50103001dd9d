#pragma once
// The input series of a CLI run, whatever its kind: a wrench series, or with
// `robot:` a motion series; plus contact switching's columns of either.
// `solve` and `export` read it the same way and set each row's instance the
// same way.
#include <map>
#include <string>
#include <vector>

#include "forcedist/activity_series.hpp"
#include "forcedist/robot_series.hpp"
#include "forcedist/stack.hpp"
#include "forcedist/wrench_series.hpp"

namespace forcedist::cli {

class SeriesInput {
 public:
  /// `wrenches` / `motion`: the command line's (empty: the config's). Throws
  /// ConfigError for the wrong kind for the stack or a missing series.
  SeriesInput(Stack& stack, const std::string& config, const std::string& wrenches, const std::string& motion);

  struct Row {
    int line = 0;
    double t = 0;
    std::string error;  ///< the row's own error, or its switching columns'
  };
  const std::vector<Row>& rows() const { return rows_; }
  const std::string& path() const { return path_; }
  /// Sets row i's instance on the stack (switching columns, then the wrench or
  /// the robot's state); the row must have no error.
  void apply(size_t i);

 private:
  Stack& stack_;
  std::string path_;
  std::vector<Row> rows_;
  std::vector<WrenchRow> wrench_rows_;
  std::vector<RobotRow> robot_rows_;
  std::vector<ActivityRow> activity_;
  std::map<int, const ActivityRow*> activity_at_;
};

}  // namespace forcedist::cli
