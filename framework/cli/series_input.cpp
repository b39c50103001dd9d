#include "series_input.hpp"

#include "forcedist/error.hpp"

namespace forcedist::cli {

SeriesInput::SeriesInput(Stack& stack, const std::string& config, const std::string& wrenches,
                         const std::string& motion)
    : stack_(stack) {
  if (stack.binding) {
    if (!wrenches.empty())
      throw ConfigError(config + ": a stack with `robot:` takes a motion series (--motion CSV), not wrenches");
    path_ = motion.empty() ? stack.motion_path : motion;
    if (path_.empty()) throw ConfigError(config + ": no motion series: give --motion CSV or `motion:` in the config");
    robot_rows_ = readRobotSeries(path_, *stack.robot);
    for (const RobotRow& r : robot_rows_) rows_.push_back({r.line, r.t, r.error});
  } else {
    if (!motion.empty()) throw ConfigError(config + ": --motion needs a stack with `robot:`");
    path_ = wrenches.empty() ? stack.wrenches_path : wrenches;
    if (path_.empty())
      throw ConfigError(config + ": no wrench series: give --wrenches CSV or `wrenches:` in the config");
    wrench_rows_ = readWrenchSeries(path_, stack.reference_point);
    for (const WrenchRow& r : wrench_rows_) rows_.push_back({r.line, r.t, r.error});
  }
  // Contact switching's `NAME.active` columns, by line (a stack without switchable contacts refuses them).
  activity_ = readActivitySeries(path_, *stack.program);
  for (const ActivityRow& a : activity_) activity_at_[a.line] = &a;
  for (Row& row : rows_) {
    const auto switches = activity_at_.find(row.line);
    if (row.error.empty() && switches != activity_at_.end()) row.error = switches->second->error;
  }
}

void SeriesInput::apply(size_t i) {
  const auto switches = activity_at_.find(rows_[i].line);
  if (switches != activity_at_.end()) {
    const ActivityRow& switched = *switches->second;
    for (size_t c = 0; c < switched.active.size(); ++c) {
      if (switched.active[c] >= 0) stack_.switching->setActive(static_cast<int>(c), switched.active[c] == 1);
      if (switched.imposed[c].allFinite()) stack_.switching->setImposedForce(static_cast<int>(c), switched.imposed[c]);
    }
  }
  if (stack_.binding)
    stack_.binding->apply(robot_rows_[i].state, robot_rows_[i].acceleration, stack_.reference_point, *stack_.program);
  else
    stack_.program->setWrench(wrench_rows_[i].wrench);
}

}  // namespace forcedist::cli
