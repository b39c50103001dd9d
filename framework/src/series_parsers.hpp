#pragma once
// The rows of each kind of series, one line at a time (internal to the
// framework): the whole-text readers and the streaming SeriesReader share them.
#include <string>
#include <vector>

#include "csv_fields.hpp"
#include "forcedist/activity_series.hpp"
#include "forcedist/robot_series.hpp"
#include "forcedist/wrench_series.hpp"

namespace forcedist {

/// t,fx,fy,fz,nx,ny,nz[,px,py,pz] (wrench_series.hpp).
class WrenchRowParser {
 public:
  /// Throws ConfigError for a header that lacks a column.
  WrenchRowParser(const csv::Header& header, const std::string& source, const Vector3d& default_reference);
  WrenchRow parse(const std::string& line, int line_number) const;

 private:
  csv::Header header_;
  Vector3d default_reference_;
  bool has_reference_ = false;
};

/// A robot state per row (robot_series.hpp).
class RobotRowParser {
 public:
  RobotRowParser(const csv::Header& header, const std::string& source, const Robot& robot);
  RobotRow parse(const std::string& line, int line_number) const;

 private:
  csv::Header header_;
  const Robot& robot_;
  std::vector<int> q_, dq_, ddq_;
};

/// NAME.active and a managed contact's NAME.fx/fy/fz (activity_series.hpp).
class ActivityRowParser {
 public:
  ActivityRowParser(const csv::Header& header, const std::string& source, const Program& program);
  /// The series has no such column: every row would be empty.
  bool empty() const { return columns_.empty() && forces_.empty(); }
  ActivityRow parse(const std::string& line, int line_number) const;

 private:
  struct Column {
    int field, contact;
  };
  struct ForceColumns {
    int field[3], contact;
  };
  csv::Header header_;
  size_t num_contacts_ = 0;
  std::vector<Column> columns_;
  std::vector<ForceColumns> forces_;
};

}  // namespace forcedist
