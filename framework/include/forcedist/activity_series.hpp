#pragma once
// A series' contact-switching columns, beside the wrench or robot-state
// columns of the same CSV: `NAME.active` (1 or 0, true or false) per
// switchable contact NAME, and `NAME.fx, NAME.fy, NAME.fz` (contact frame, N)
// per managed contact, the force it imposes. A contact without its columns
// keeps its state; `.fx` columns of other contacts are ignored (a solution
// CSV has them).
#include <string>
#include <vector>

#include "forcedist/program.hpp"

namespace forcedist {

struct ActivityRow {
  int line = 0;                     ///< 1-based line in the file
  std::vector<signed char> active;  ///< per contact of the program: 1 made, 0 broken, -1 no column
  std::vector<Vector3d> imposed;    ///< per contact: a managed contact's force, NaN where no column
  std::string error;                ///< why the row's columns could not be read
};

/// One row per data line of the series, in file order. Throws ConfigError when a
/// `.active` column names no contact, or a contact that is not switchable.
/// Empty when the series has no such column.
std::vector<ActivityRow> parseActivitySeries(const std::string& text, const std::string& source_name,
                                             const Program& program);
std::vector<ActivityRow> readActivitySeries(const std::string& path, const Program& program);

}  // namespace forcedist
