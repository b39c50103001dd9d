#pragma once
// The two pieces of CSV reading every series shares (internal to the framework).
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <istream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "forcedist/error.hpp"

namespace forcedist::csv {

/// Splits at commas and trims blanks, a trailing CR and one pair of
/// surrounding double quotes from each field (no field may hold a comma).
inline std::vector<std::string> splitFields(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) {
    const auto first = field.find_first_not_of(" \t\r");
    const auto last = field.find_last_not_of(" \t\r");
    std::string trimmed = first == std::string::npos ? "" : field.substr(first, last - first + 1);
    if (trimmed.size() >= 2 && trimmed.front() == '"' && trimmed.back() == '"') trimmed = trimmed.substr(1, trimmed.size() - 2);
    fields.push_back(trimmed);
  }
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

/// The whole field as one decimal number ([+-]digits[.digits][e[+-]digits]),
/// or nan / inf (any case, signed) so that a solve can report them; false for
/// anything else, hexadecimal included (strtod would read 0x24C as 588).
inline bool parseNumber(const std::string& text, double& value) {
  if (text.empty()) return false;
  size_t i = (text[0] == '+' || text[0] == '-') ? 1 : 0;
  std::string rest = text.substr(i);
  for (char& c : rest) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (rest == "nan" || rest == "inf" || rest == "infinity") {
    value = std::strtod(text.c_str(), nullptr);
    return true;
  }
  bool digits = false, dot = false;
  for (; i < text.size() && (std::isdigit(static_cast<unsigned char>(text[i])) || (text[i] == '.' && !dot)); ++i) {
    if (text[i] == '.') dot = true;
    else digits = true;
  }
  if (!digits) return false;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
    const size_t exponent = i;
    while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) ++i;
    if (i == exponent) return false;
  }
  if (i != text.size()) return false;
  value = std::strtod(text.c_str(), nullptr);
  return true;
}

/// True for a line that carries no data: blank or a # comment.
inline bool isBlankOrComment(const std::string& line) {
  return line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#';
}

/// The whole file as text; ConfigError "PATH: cannot open the WHAT" when it cannot be read.
inline std::string readFile(const std::string& path, const std::string& what) {
  // A device such as /dev/zero would be read until memory runs out; a pipe
  // (a FIFO, /dev/stdin) ends and is fine.
  std::error_code ec;
  const auto kind = std::filesystem::status(path, ec).type();
  if (kind == std::filesystem::file_type::character || kind == std::filesystem::file_type::block ||
      kind == std::filesystem::file_type::directory)
    throw ConfigError(path + ": not a file (the " + what + " must be a file or a pipe)");
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open the " + what);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// A series read one line at a time: a UTF-8 byte-order mark at its start is
/// dropped, and lines end at LF, CRLF or, when the first line ends so, a lone
/// CR (old Mac files). A line longer than kMaxLineLength is cut there and the
/// rest of it skipped (the row is then refused, not read into memory).
class LineReader {
 public:
  static constexpr size_t kMaxLineLength = 1 << 20;

  explicit LineReader(std::istream& in) : in_(in) {}

  /// The next line without its end; false at the end of the input.
  bool next(std::string& line) {
    line.clear();
    truncated_ = false;
    int c = in_.get();
    if (c == std::char_traits<char>::eof()) return false;
    for (; c != std::char_traits<char>::eof(); c = in_.get()) {
      if (c == '\n') break;
      if (c == '\r') {
        if (in_.peek() == '\n') {
          in_.get();
          break;
        }
        if (cr_lines_ || !decided_) {
          cr_lines_ = true;
          decided_ = true;
          break;
        }
      }
      if (line.size() < kMaxLineLength)
        line.push_back(static_cast<char>(c));
      else
        truncated_ = true;
    }
    decided_ = true;
    if (number_ == 0 && line.compare(0, 3, "\xEF\xBB\xBF") == 0) line.erase(0, 3);  // (works on a pipe too)
    ++number_;
    return true;
  }
  int number() const { return number_; }
  /// The last line was longer than kMaxLineLength.
  bool truncated() const { return truncated_; }
  /// Bytes read so far (for progress).
  std::streamoff position() { return in_.tellg(); }

 private:
  std::istream& in_;
  int number_ = 0;
  bool decided_ = false, cr_lines_ = false, truncated_ = false;
};

/// A series' header: its columns by name, and the line it stood on.
struct Header {
  std::vector<std::string> names;
  std::map<std::string, int> column;
  int line = 0;
};

/// Reads lines up to the first that carries data and takes it as the header
/// (`line_number` counts what was read). Throws ConfigError on an empty
/// series or a column named twice; `what` names the series in the message.
inline Header readHeader(LineReader& in, const std::string& source, const std::string& what) {
  Header header;
  std::string line;
  while (in.next(line)) {
    if (isBlankOrComment(line)) continue;
    header.names = splitFields(line);
    break;
  }
  const int line_number = in.number();
  header.line = line_number;
  if (header.names.empty()) throw ConfigError(source + ": empty " + what + " (a header is required)");
  for (size_t i = 0; i < header.names.size(); ++i) {
    if (header.column.count(header.names[i]))
      throw ConfigError(source + ":" + std::to_string(line_number) + ": column '" + header.names[i] + "' appears twice");
    header.column[header.names[i]] = static_cast<int>(i);
  }
  return header;
}

/// ConfigError unless the series held a row after its header (a header
/// alone would otherwise run as "all solved").
inline void requireRows(bool any, const std::string& source, const Header& header) {
  if (!any) throw ConfigError(source + ": no data rows after the header (line " + std::to_string(header.line) + ")");
}

}  // namespace forcedist::csv
