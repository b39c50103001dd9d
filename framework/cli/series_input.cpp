#include "series_input.hpp"

#include "forcedist/error.hpp"

namespace forcedist::cli {

SeriesInput::SeriesInput(Stack& stack, const std::string& config, const std::string& wrenches,
                         const std::string& motion) {
  if (stack.binding) {
    if (!wrenches.empty())
      throw ConfigError(config + ": a stack with `robot:` takes a motion series (--motion CSV), not wrenches");
    path_ = motion.empty() ? stack.motion_path : motion;
    if (path_.empty()) throw ConfigError(config + ": no motion series: give --motion CSV or `motion:` in the config");
  } else {
    if (!motion.empty()) throw ConfigError(config + ": --motion needs a stack with `robot:`");
    path_ = wrenches.empty() ? stack.wrenches_path : wrenches;
    if (path_.empty())
      throw ConfigError(config + ": no wrench series: give --wrenches CSV or `wrenches:` in the config");
  }
  reader_ = std::make_unique<SeriesReader>(path_, *stack.program, stack.binding ? stack.robot.get() : nullptr,
                                           stack.reference_point);
}

void SeriesInput::apply(Stack& stack) {
  if (const ActivityRow* switched = reader_->activity())
    for (size_t c = 0; c < switched->active.size(); ++c) {
      if (switched->active[c] >= 0) stack.switching->setActive(static_cast<int>(c), switched->active[c] == 1);
      if (switched->imposed[c].allFinite()) stack.switching->setImposedForce(static_cast<int>(c), switched->imposed[c]);
    }
  if (stack.binding) {
    const RobotRow& row = reader_->robotRow();
    stack.binding->apply(row.state, row.acceleration, stack.reference_point, *stack.program);
  } else {
    stack.program->setWrench(reader_->wrenchRow().wrench);
  }
}

}  // namespace forcedist::cli
