#include "forcedist/series_reader.hpp"

#include <filesystem>
#include <fstream>
#include <optional>

#include "series_parsers.hpp"

namespace forcedist {

struct SeriesReader::Impl {
  std::string path;
  std::ifstream file;
  std::optional<csv::LineReader> lines;
  csv::Header header;
  std::optional<WrenchRowParser> wrench_parser;
  std::optional<RobotRowParser> robot_parser;
  std::optional<ActivityRowParser> activity_parser;
  WrenchRow wrench;
  RobotRow robot;
  ActivityRow activity;
  std::string error;
  int line = 0;
  double t = 0;
  bool any = false;
  double size = 0;  ///< bytes, 0 when unknown
};

SeriesReader::SeriesReader(const std::string& path, const Program& program, const Robot* robot,
                           const Vector3d& default_reference)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.path = path;
  const char* what = robot ? "motion series" : "wrench series";
  // A device such as /dev/zero never ends; a pipe (a FIFO, /dev/stdin) does.
  std::error_code ec;
  const auto kind = std::filesystem::status(path, ec).type();
  if (kind == std::filesystem::file_type::character || kind == std::filesystem::file_type::block ||
      kind == std::filesystem::file_type::directory)
    throw ConfigError(path + ": not a file (the " + std::string(what) + " must be a file or a pipe)");
  m.file.open(path, std::ios::binary);
  if (!m.file) throw ConfigError(path + ": cannot open the " + std::string(what));
  if (kind == std::filesystem::file_type::regular) m.size = static_cast<double>(std::filesystem::file_size(path, ec));
  m.lines.emplace(m.file);
  m.header = csv::readHeader(*m.lines, path, what);
  if (robot)
    m.robot_parser.emplace(m.header, path, *robot);
  else
    m.wrench_parser.emplace(m.header, path, default_reference);
  m.activity_parser.emplace(m.header, path, program);
  if (m.activity_parser->empty()) m.activity_parser.reset();
}

SeriesReader::~SeriesReader() = default;

bool SeriesReader::next() {
  Impl& m = *impl_;
  std::string text;
  while (m.lines->next(text)) {
    if (csv::isBlankOrComment(text)) continue;
    const int number = m.lines->number();
    m.line = number;
    m.error.clear();
    if (m.wrench_parser) {
      m.wrench = m.wrench_parser->parse(text, number);
      m.t = m.wrench.t;
      m.error = m.wrench.error;
    } else {
      m.robot = m.robot_parser->parse(text, number);
      m.t = m.robot.t;
      m.error = m.robot.error;
    }
    if (m.activity_parser) {
      m.activity = m.activity_parser->parse(text, number);
      if (m.error.empty()) m.error = m.activity.error;
    }
    if (m.lines->truncated())
      m.error = "line " + std::to_string(number) + ": longer than " + std::to_string(csv::LineReader::kMaxLineLength) +
                " bytes";
    m.any = true;
    return true;
  }
  csv::requireRows(m.any, m.path, m.header);
  return false;
}

int SeriesReader::line() const { return impl_->line; }
double SeriesReader::t() const { return impl_->t; }
const std::string& SeriesReader::error() const { return impl_->error; }
const WrenchRow& SeriesReader::wrenchRow() const { return impl_->wrench; }
const RobotRow& SeriesReader::robotRow() const { return impl_->robot; }
const ActivityRow* SeriesReader::activity() const { return impl_->activity_parser ? &impl_->activity : nullptr; }

double SeriesReader::progress() const {
  if (!(impl_->size > 0)) return 0;
  const std::streamoff at = impl_->file.tellg();
  return at < 0 ? 1.0 : std::min(1.0, static_cast<double>(at) / impl_->size);
}

}  // namespace forcedist
