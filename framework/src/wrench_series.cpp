#include "forcedist/wrench_series.hpp"

#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "csv_fields.hpp"
#include "forcedist/error.hpp"

namespace forcedist {
using csv::parseNumber;

std::vector<WrenchRow> parseWrenchSeries(const std::string& text, const std::string& source,
                                         const Vector3d& default_reference) {
  std::istringstream in(csv::normalizedText(text));
  std::string line;
  int line_number = 0;
  const csv::Header parsed = csv::readHeader(in, line_number, source, "wrench series");
  const std::vector<std::string>& header = parsed.names;
  const std::map<std::string, int>& column = parsed.column;
  const std::array<const char*, 7> required = {"t", "fx", "fy", "fz", "nx", "ny", "nz"};
  for (const char* name : required)
    if (!column.count(name))
      throw ConfigError(source + ":" + std::to_string(line_number) + ": header lacks column '" +
                        name + "' (expected t,fx,fy,fz,nx,ny,nz[,px,py,pz])");
  const int refs = static_cast<int>(column.count("px") + column.count("py") + column.count("pz"));
  if (refs != 0 && refs != 3)
    throw ConfigError(source + ":" + std::to_string(line_number) +
                      ": give all of px,py,pz or none of them");
  const std::array<const char*, 3> ref_names = {"px", "py", "pz"};

  std::vector<WrenchRow> rows;
  while (std::getline(in, line)) {
    ++line_number;
    if (csv::isBlankOrComment(line)) continue;
    WrenchRow row;
    row.line = line_number;
    row.t = std::numeric_limits<double>::quiet_NaN();
    row.wrench.reference_point = default_reference;
    const std::vector<std::string> fields = csv::splitFields(line);
    auto read = [&](const char* name, double& out) {
      const int index = column.at(name);
      if (index >= static_cast<int>(fields.size())) {
        row.error = "line " + std::to_string(line_number) + ": missing value for '" + name + "'";
        return false;
      }
      if (!parseNumber(fields[index], out)) {
        row.error = "line " + std::to_string(line_number) + ": '" + fields[index] +
                    "' is not a number (column '" + name + "')";
        return false;
      }
      return true;
    };
    if (fields.size() != header.size()) {
      row.error = "line " + std::to_string(line_number) + ": " + std::to_string(fields.size()) +
                  " fields, the header has " + std::to_string(header.size());
      // Still try to read t for the output record.
      double t = 0;
      if (column.at("t") < static_cast<int>(fields.size()) && parseNumber(fields[column.at("t")], t))
        row.t = t;
      rows.push_back(row);
      continue;
    }
    bool ok = read("t", row.t);
    if (ok && !std::isfinite(row.t)) {
      row.error = "line " + std::to_string(line_number) + ": t = '" + fields[column.at("t")] + "' is not a finite time";
      ok = false;
    }
    for (int k = 0; ok && k < 3; ++k) ok = read(required[1 + k], row.wrench.force[k]);
    for (int k = 0; ok && k < 3; ++k) ok = read(required[4 + k], row.wrench.moment[k]);
    for (int k = 0; ok && refs == 3 && k < 3; ++k) ok = read(ref_names[k], row.wrench.reference_point[k]);
    rows.push_back(row);
  }
  csv::requireRows(!rows.empty(), source, parsed);
  return rows;
}

std::vector<WrenchRow> readWrenchSeries(const std::string& path, const Vector3d& default_reference) {
  return parseWrenchSeries(csv::readFile(path, "wrench series"), path, default_reference);
}

}  // namespace forcedist
