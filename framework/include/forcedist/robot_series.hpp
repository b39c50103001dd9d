#pragma once
// A robot motion series (CSV): per row the robot's state and its desired
// accelerations, the input of `forcedist solve` on a stack with `robot:`.
//
//   t                                  s
//   base.x base.y base.z               root link origin, world, m (required)
//   base.qw base.qx base.qy base.qz    root orientation, unit quaternion (default identity)
//   base.vx base.vy base.vz            root origin's velocity, world, m/s (default 0)
//   base.wx base.wy base.wz            root angular velocity, world, rad/s (default 0)
//   base.ax base.ay base.az            their time derivatives (default 0)
//   base.dwx base.dwy base.dwz
//   q.NAME dq.NAME ddq.NAME            per joint NAME: position (required), velocity,
//                                      acceleration (default 0)
//
// Other columns are ignored (a generated series also carries the resulting
// wrench as t,fx,…,pz so that a stack without a robot can solve it too).
#include <iosfwd>
#include <string>
#include <vector>

#include "forcedist/robot.hpp"

namespace forcedist {

struct RobotRow {
  int line = 0;   ///< 1-based line in the file
  double t = 0;   ///< s (NaN when unreadable)
  RobotState state;
  RobotAcceleration acceleration;
  std::string error;  ///< why the row could not be read (the rest of the series still is)
};

/// Throws ConfigError for file-level problems (no file, a header without a
/// required column, a column naming a joint the robot does not have).
std::vector<RobotRow> readRobotSeries(const std::string& path, const Robot& robot);
std::vector<RobotRow> parseRobotSeries(const std::string& text, const std::string& source_name,
                                       const Robot& robot);

/// The series' header for `robot` (every column), without a line end.
std::string robotSeriesHeader(const Robot& robot);
/// One row in robotSeriesHeader's column order, without a line end.
std::string robotSeriesRow(double t, const RobotState& state, const RobotAcceleration& acceleration);

}  // namespace forcedist
