#pragma once
// A wrench or motion series read one row at a time, with its contact-switching
// columns, so that a series of any length is solved in bounded memory
// (`forcedist solve` and `export` read their input so). The rows are those of
// readWrenchSeries / readRobotSeries / readActivitySeries, line for line.
#include <memory>
#include <string>

#include "forcedist/activity_series.hpp"
#include "forcedist/robot_series.hpp"
#include "forcedist/wrench_series.hpp"

namespace forcedist {

class SeriesReader {
 public:
  /// `robot`: read a motion series for it; null: a wrench series, whose rows
  /// without px,py,pz are about `default_reference`. Reads the header; throws
  /// ConfigError for file-level problems (no file, a device, a bad header,
  /// switching columns the program does not have).
  SeriesReader(const std::string& path, const Program& program, const Robot* robot, const Vector3d& default_reference);
  ~SeriesReader();

  /// Reads the next data row; false at the end. Throws ConfigError at the end
  /// of a series that had no data row at all.
  bool next();
  int line() const;
  double t() const;
  /// Why the row or its switching columns could not be read (empty: they could).
  const std::string& error() const;
  const WrenchRow& wrenchRow() const;  ///< a wrench series' current row
  const RobotRow& robotRow() const;    ///< a motion series' current row
  /// The current row's switching columns, or null when the series has none.
  const ActivityRow* activity() const;
  /// How much of the file has been read, 0 to 1 (0 when its size is unknown: a pipe).
  double progress() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace forcedist
