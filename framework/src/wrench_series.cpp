#include "forcedist/wrench_series.hpp"

#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "series_parsers.hpp"
#include "forcedist/error.hpp"

namespace forcedist {
using csv::parseNumber;

namespace {
const std::array<const char*, 7> kRequired = {"t", "fx", "fy", "fz", "nx", "ny", "nz"};
const std::array<const char*, 3> kReference = {"px", "py", "pz"};
}  // namespace

WrenchRowParser::WrenchRowParser(const csv::Header& header, const std::string& source,
                                 const Vector3d& default_reference)
    : header_(header), default_reference_(default_reference) {
  for (const char* name : kRequired)
    if (!header_.column.count(name))
      throw ConfigError(source + ":" + std::to_string(header_.line) + ": header lacks column '" + name +
                        "' (expected t,fx,fy,fz,nx,ny,nz[,px,py,pz])");
  const int refs = static_cast<int>(header_.column.count("px") + header_.column.count("py") + header_.column.count("pz"));
  if (refs != 0 && refs != 3)
    throw ConfigError(source + ":" + std::to_string(header_.line) + ": give all of px,py,pz or none of them");
  has_reference_ = refs == 3;
}

WrenchRow WrenchRowParser::parse(const std::string& line, int line_number) const {
  const std::map<std::string, int>& column = header_.column;
  WrenchRow row;
  row.line = line_number;
  row.t = std::numeric_limits<double>::quiet_NaN();
  row.wrench.reference_point = default_reference_;
  const std::vector<std::string> fields = csv::splitFields(line);
  auto read = [&](const char* name, double& out) {
    const int index = column.at(name);
    if (index >= static_cast<int>(fields.size())) {
      row.error = "line " + std::to_string(line_number) + ": missing value for '" + name + "'";
      return false;
    }
    if (!parseNumber(fields[index], out)) {
      row.error = "line " + std::to_string(line_number) + ": '" + fields[index] + "' is not a number (column '" + name + "')";
      return false;
    }
    return true;
  };
  if (fields.size() != header_.names.size()) {
    row.error = "line " + std::to_string(line_number) + ": " + std::to_string(fields.size()) + " fields, the header has " +
                std::to_string(header_.names.size());
    // Still try to read t for the output record.
    double t = 0;
    if (column.at("t") < static_cast<int>(fields.size()) && parseNumber(fields[column.at("t")], t)) row.t = t;
    return row;
  }
  bool ok = read("t", row.t);
  if (ok && !std::isfinite(row.t)) {
    row.error = "line " + std::to_string(line_number) + ": t = '" + fields[column.at("t")] + "' is not a finite time";
    ok = false;
  }
  for (int k = 0; ok && k < 3; ++k) ok = read(kRequired[1 + k], row.wrench.force[k]);
  for (int k = 0; ok && k < 3; ++k) ok = read(kRequired[4 + k], row.wrench.moment[k]);
  for (int k = 0; ok && has_reference_ && k < 3; ++k) ok = read(kReference[k], row.wrench.reference_point[k]);
  return row;
}

std::vector<WrenchRow> parseWrenchSeries(const std::string& text, const std::string& source,
                                         const Vector3d& default_reference) {
  std::istringstream in(text);
  csv::LineReader lines(in);
  const csv::Header header = csv::readHeader(lines, source, "wrench series");
  const WrenchRowParser parser(header, source, default_reference);
  std::vector<WrenchRow> rows;
  for (std::string line; lines.next(line);)
    if (!csv::isBlankOrComment(line)) rows.push_back(parser.parse(line, lines.number()));
  csv::requireRows(!rows.empty(), source, header);
  return rows;
}

std::vector<WrenchRow> readWrenchSeries(const std::string& path, const Vector3d& default_reference) {
  return parseWrenchSeries(csv::readFile(path, "wrench series"), path, default_reference);
}

}  // namespace forcedist
