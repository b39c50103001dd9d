#include "forcedist/activity_series.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "csv_fields.hpp"
#include "forcedist/error.hpp"

namespace forcedist {
namespace {

constexpr const char* kSuffix = ".active";

bool parseFlag(const std::string& text, signed char& value) {
  if (text == "1" || text == "true") value = 1;
  else if (text == "0" || text == "false") value = 0;
  else return false;
  return true;
}

}  // namespace

std::vector<ActivityRow> parseActivitySeries(const std::string& text, const std::string& source,
                                             const Program& program) {
  std::istringstream in(csv::normalizedText(text));
  int line_number = 0;
  const csv::Header header = csv::readHeader(in, line_number, source, "series");
  struct Column {
    int field, contact;
  };
  std::vector<Column> columns;
  struct ForceColumns {
    int field[3], contact;
  };
  std::vector<ForceColumns> forces;
  for (size_t c = 0; c < program.contacts().size(); ++c) {
    if (!program.contacts()[c].common().managed) continue;
    const std::string& name = program.contacts()[c].name();
    ForceColumns f{{-1, -1, -1}, static_cast<int>(c)};
    int given = 0;
    for (int a = 0; a < 3; ++a) {
      const auto named = header.column.find(name + ".f" + std::string(1, "xyz"[a]));
      if (named != header.column.end()) f.field[a] = named->second, ++given;
    }
    if (given == 0) continue;
    if (given != 3)
      throw ConfigError(source + ":" + std::to_string(header.line) + ": managed contact '" + name +
                        "' needs all of " + name + ".fx, " + name + ".fy, " + name + ".fz or none of them");
    forces.push_back(f);
  }
  const std::string suffix = kSuffix;
  for (size_t i = 0; i < header.names.size(); ++i) {
    const std::string& name = header.names[i];
    if (name.size() <= suffix.size() || name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) continue;
    const std::string contact = name.substr(0, name.size() - suffix.size());
    int index = -1;
    std::string known;
    for (size_t c = 0; c < program.contacts().size(); ++c) {
      if (program.contacts()[c].name() == contact) index = static_cast<int>(c);
      known += (known.empty() ? "" : ", ") + program.contacts()[c].name();
    }
    const std::string where = source + ":" + std::to_string(header.line) + ": column '" + name + "': ";
    if (index < 0) throw ConfigError(where + "the stack has no contact '" + contact + "'; contacts are: " + known);
    if (!program.contacts()[static_cast<size_t>(index)].common().switchable)
      throw ConfigError(where + "contact '" + contact + "' is not switchable (give it `switchable: true` or a ramp_time)");
    columns.push_back({static_cast<int>(i), index});
  }
  std::vector<ActivityRow> rows;
  if (columns.empty() && forces.empty()) return rows;
  std::string line;
  while (std::getline(in, line)) {
    ++line_number;
    if (csv::isBlankOrComment(line)) continue;
    ActivityRow row;
    row.line = line_number;
    row.active.assign(program.contacts().size(), -1);
    row.imposed.assign(program.contacts().size(), Vector3d::Constant(std::numeric_limits<double>::quiet_NaN()));
    const std::vector<std::string> fields = csv::splitFields(line);
    for (const Column& column : columns) {
      const std::string& name = header.names[static_cast<size_t>(column.field)];
      if (column.field >= static_cast<int>(fields.size())) {
        row.error = "line " + std::to_string(line_number) + ": missing value for '" + name + "'";
        break;
      }
      if (!parseFlag(fields[static_cast<size_t>(column.field)], row.active[static_cast<size_t>(column.contact)])) {
        row.error = "line " + std::to_string(line_number) + ": '" + fields[static_cast<size_t>(column.field)] +
                    "' is not 1, 0, true or false (column '" + name + "')";
        break;
      }
    }
    for (const ForceColumns& f : forces) {
      for (int a = 0; a < 3 && row.error.empty(); ++a) {
        const size_t field = static_cast<size_t>(f.field[a]);
        const std::string& name = header.names[field];
        double value = 0;
        if (field >= fields.size())
          row.error = "line " + std::to_string(line_number) + ": missing value for '" + name + "'";
        else if (!csv::parseNumber(fields[field], value) || !std::isfinite(value))
          row.error = "line " + std::to_string(line_number) + ": '" + fields[field] + "' is not a finite number (column '" + name + "')";
        else
          row.imposed[static_cast<size_t>(f.contact)][a] = value;
      }
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

std::vector<ActivityRow> readActivitySeries(const std::string& path, const Program& program) {
  return parseActivitySeries(csv::readFile(path, "series"), path, program);
}

}  // namespace forcedist
