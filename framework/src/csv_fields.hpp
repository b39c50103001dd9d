#pragma once
// The two pieces of CSV reading every series shares (internal to the framework).
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

namespace forcedist::csv {

/// Splits at commas and trims blanks and a trailing CR from each field.
inline std::vector<std::string> splitFields(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) {
    const auto first = field.find_first_not_of(" \t\r");
    const auto last = field.find_last_not_of(" \t\r");
    fields.push_back(first == std::string::npos ? "" : field.substr(first, last - first + 1));
  }
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

/// The whole field as one number (strtod's syntax), or false.
inline bool parseNumber(const std::string& text, double& value) {
  if (text.empty()) return false;
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size();
}

/// True for a line that carries no data: blank or a # comment.
inline bool isBlankOrComment(const std::string& line) {
  return line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#';
}

}  // namespace forcedist::csv
