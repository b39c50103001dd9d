#pragma once
// A series' contact-switching columns: `NAME.active` (1 or 0, true or false)
// per switchable contact NAME, beside the wrench or robot-state columns of
// the same CSV. A contact without a column keeps its requested state.
#include <string>
#include <vector>

#include "forcedist/program.hpp"

namespace forcedist {

struct ActivityRow {
  int line = 0;                     ///< 1-based line in the file
  std::vector<signed char> active;  ///< per contact of the program: 1 made, 0 broken, -1 no column
  std::string error;                ///< why the row's columns could not be read
};

/// One row per data line of the series, in file order. Throws ConfigError when a
/// `.active` column names no contact, or a contact that is not switchable.
/// Empty when the series has no `.active` column.
std::vector<ActivityRow> parseActivitySeries(const std::string& text, const std::string& source_name,
                                             const Program& program);
std::vector<ActivityRow> readActivitySeries(const std::string& path, const Program& program);

}  // namespace forcedist
