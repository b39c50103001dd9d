#include "forcedist/activity_series.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "series_parsers.hpp"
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

ActivityRowParser::ActivityRowParser(const csv::Header& header, const std::string& source, const Program& program)
    : header_(header), num_contacts_(program.contacts().size()) {
  for (size_t c = 0; c < program.contacts().size(); ++c) {
    if (!program.contacts()[c].common().managed) continue;
    const std::string& name = program.contacts()[c].name();
    ForceColumns f{{-1, -1, -1}, static_cast<int>(c)};
    int given = 0;
    for (int a = 0; a < 3; ++a) {
      const auto named = header_.column.find(name + ".f" + std::string(1, "xyz"[a]));
      if (named != header_.column.end()) f.field[a] = named->second, ++given;
    }
    if (given == 0) continue;
    if (given != 3)
      throw ConfigError(source + ":" + std::to_string(header_.line) + ": managed contact '" + name + "' needs all of " +
                        name + ".fx, " + name + ".fy, " + name + ".fz or none of them");
    forces_.push_back(f);
  }
  const std::string suffix = kSuffix;
  for (size_t i = 0; i < header_.names.size(); ++i) {
    const std::string& name = header_.names[i];
    if (name.size() <= suffix.size() || name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) continue;
    const std::string contact = name.substr(0, name.size() - suffix.size());
    int index = -1;
    std::string known;
    for (size_t c = 0; c < program.contacts().size(); ++c) {
      if (program.contacts()[c].name() == contact) index = static_cast<int>(c);
      known += (known.empty() ? "" : ", ") + program.contacts()[c].name();
    }
    const std::string where = source + ":" + std::to_string(header_.line) + ": column '" + name + "': ";
    if (index < 0) throw ConfigError(where + "the stack has no contact '" + contact + "'; contacts are: " + known);
    if (!program.contacts()[static_cast<size_t>(index)].common().switchable)
      throw ConfigError(where + "contact '" + contact + "' is not switchable (give it `switchable: true` or a ramp_time)");
    columns_.push_back({static_cast<int>(i), index});
  }
}

ActivityRow ActivityRowParser::parse(const std::string& line, int line_number) const {
  ActivityRow row;
  row.line = line_number;
  row.active.assign(num_contacts_, -1);
  row.imposed.assign(num_contacts_, Vector3d::Constant(std::numeric_limits<double>::quiet_NaN()));
  const std::vector<std::string> fields = csv::splitFields(line);
  for (const Column& column : columns_) {
    const std::string& name = header_.names[static_cast<size_t>(column.field)];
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
  for (const ForceColumns& f : forces_) {
    for (int a = 0; a < 3 && row.error.empty(); ++a) {
      const size_t field = static_cast<size_t>(f.field[a]);
      const std::string& name = header_.names[field];
      double value = 0;
      if (field >= fields.size())
        row.error = "line " + std::to_string(line_number) + ": missing value for '" + name + "'";
      else if (!csv::parseNumber(fields[field], value) || !std::isfinite(value))
        row.error = "line " + std::to_string(line_number) + ": '" + fields[field] + "' is not a finite number (column '" +
                    name + "')";
      else
        row.imposed[static_cast<size_t>(f.contact)][a] = value;
    }
  }
  return row;
}

std::vector<ActivityRow> parseActivitySeries(const std::string& text, const std::string& source,
                                             const Program& program) {
  std::istringstream in(text);
  csv::LineReader lines(in);
  const csv::Header header = csv::readHeader(lines, source, "series");
  const ActivityRowParser parser(header, source, program);
  std::vector<ActivityRow> rows;
  if (parser.empty()) return rows;
  for (std::string line; lines.next(line);)
    if (!csv::isBlankOrComment(line)) rows.push_back(parser.parse(line, lines.number()));
  return rows;
}

std::vector<ActivityRow> readActivitySeries(const std::string& path, const Program& program) {
  return parseActivitySeries(csv::readFile(path, "series"), path, program);
}

}  // namespace forcedist
