#include "forcedist/robot_series.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "series_parsers.hpp"
#include "forcedist/error.hpp"

namespace forcedist {
namespace {

const char* const kBasePosition[] = {"base.x", "base.y", "base.z"};
const char* const kBaseOrientation[] = {"base.qw", "base.qx", "base.qy", "base.qz"};
const char* const kBaseVelocity[] = {"base.vx", "base.vy", "base.vz", "base.wx", "base.wy", "base.wz"};
const char* const kBaseAcceleration[] = {"base.ax", "base.ay", "base.az", "base.dwx", "base.dwy", "base.dwz"};
/// How far from 1 a quaternion's norm may be (it is normalised); beyond, the row is refused.
constexpr double kQuaternionNormTolerance = 1e-6;

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return buf;
}

/// The column of `name`, or -1 (an optional column left out: its default).
int columnOf(const csv::Header& header, const std::string& name) {
  const auto found = header.column.find(name);
  return found == header.column.end() ? -1 : found->second;
}

}  // namespace

RobotRowParser::RobotRowParser(const csv::Header& header, const std::string& source, const Robot& robot)
    : header_(header), robot_(robot) {
  const std::vector<std::string>& names = header_.names;
  const std::map<std::string, int>& column = header_.column;
  const std::string at = source + ":" + std::to_string(header_.line) + ": ";
  for (size_t i = 0; i < names.size(); ++i) {
    for (const char* prefix : {"q.", "dq.", "ddq."}) {
      const std::string p = prefix;
      if (names[i].rfind(p, 0) == 0 && robot.findJoint(names[i].substr(p.size())) < 0)
        throw ConfigError(at + "column '" + names[i] + "': the robot has no joint '" + names[i].substr(p.size()) + "'");
    }
  }
  auto require = [&](const std::string& name) {
    if (!column.count(name)) throw ConfigError(at + "header lacks column '" + name + "'");
  };
  require("t");
  for (const char* name : kBasePosition) require(name);
  for (const std::string& joint : robot.jointNames()) require("q." + joint);
  int orientation = 0;
  for (const char* name : kBaseOrientation) orientation += static_cast<int>(column.count(name));
  if (orientation != 0 && orientation != 4)
    throw ConfigError(at + "give all of base.qw,base.qx,base.qy,base.qz or none of them");
  const int nj = robot.numJoints();
  q_.resize(nj), dq_.resize(nj), ddq_.resize(nj);
  for (int j = 0; j < nj; ++j) {
    q_[j] = columnOf(header_, "q." + robot.jointNames()[j]);
    dq_[j] = columnOf(header_, "dq." + robot.jointNames()[j]);
    ddq_[j] = columnOf(header_, "ddq." + robot.jointNames()[j]);
  }
}

RobotRow RobotRowParser::parse(const std::string& line, int line_number) const {
  const std::map<std::string, int>& column = header_.column;
  const int nj = robot_.numJoints();
  RobotRow row;
  row.line = line_number;
  row.t = std::numeric_limits<double>::quiet_NaN();
  row.state.joint_positions = VectorXd::Zero(nj);
  row.state.joint_velocities = VectorXd::Zero(nj);
  row.acceleration.joints = VectorXd::Zero(nj);
  const std::vector<std::string> fields = csv::splitFields(line);
  const std::string where = "line " + std::to_string(line_number) + ": ";
  auto read = [&](int index, const std::string& name, double& out) {
    if (index < 0) return true;  // optional column, absent: keeps its default
    if (index >= static_cast<int>(fields.size())) {
      row.error = where + "missing value for '" + name + "'";
      return false;
    }
    if (!csv::parseNumber(fields[index], out) || !std::isfinite(out)) {
      row.error = where + "'" + fields[index] + "' is not a finite number (column '" + name + "')";
      return false;
    }
    return true;
  };
  if (fields.size() != header_.names.size()) {
    row.error = where + std::to_string(fields.size()) + " fields, the header has " + std::to_string(header_.names.size());
    double t = 0;
    if (column.at("t") < static_cast<int>(fields.size()) && csv::parseNumber(fields[column.at("t")], t)) row.t = t;
    return row;
  }
  bool ok = read(column.at("t"), "t", row.t);
  for (int k = 0; ok && k < 3; ++k) ok = read(column.at(kBasePosition[k]), kBasePosition[k], row.state.base.position[k]);
  double quaternion[4] = {1, 0, 0, 0};
  for (int k = 0; ok && k < 4; ++k) ok = read(columnOf(header_, kBaseOrientation[k]), kBaseOrientation[k], quaternion[k]);
  Vector6d velocity = Vector6d::Zero(), acceleration = Vector6d::Zero();
  for (int k = 0; ok && k < 6; ++k) ok = read(columnOf(header_, kBaseVelocity[k]), kBaseVelocity[k], velocity[k]);
  for (int k = 0; ok && k < 6; ++k)
    ok = read(columnOf(header_, kBaseAcceleration[k]), kBaseAcceleration[k], acceleration[k]);
  for (int j = 0; ok && j < nj; ++j) {
    const std::string& name = robot_.jointNames()[j];
    ok = read(q_[j], "q." + name, row.state.joint_positions[j]) &&
         read(dq_[j], "dq." + name, row.state.joint_velocities[j]) &&
         read(ddq_[j], "ddq." + name, row.acceleration.joints[j]);
  }
  if (ok && !rotationFromQuaternion(quaternion[0], quaternion[1], quaternion[2], quaternion[3],
                                    kQuaternionNormTolerance, row.state.base.rotation))
    row.error = where + "the base quaternion's norm is " +
                number(Eigen::Vector4d(quaternion[0], quaternion[1], quaternion[2], quaternion[3]).norm()) + ", not 1";
  row.state.base_linear_velocity = velocity.head<3>();
  row.state.base_angular_velocity = velocity.tail<3>();
  row.acceleration.base_linear = acceleration.head<3>();
  row.acceleration.base_angular = acceleration.tail<3>();
  return row;
}

std::vector<RobotRow> parseRobotSeries(const std::string& text, const std::string& source, const Robot& robot) {
  std::istringstream in(text);
  csv::LineReader lines(in);
  const csv::Header header = csv::readHeader(lines, source, "motion series");
  const RobotRowParser parser(header, source, robot);
  std::vector<RobotRow> rows;
  for (std::string line; lines.next(line);)
    if (!csv::isBlankOrComment(line)) rows.push_back(parser.parse(line, lines.number()));
  csv::requireRows(!rows.empty(), source, header);
  return rows;
}

std::vector<RobotRow> readRobotSeries(const std::string& path, const Robot& robot) {
  return parseRobotSeries(csv::readFile(path, "motion series"), path, robot);
}

std::string robotSeriesHeader(const Robot& robot) {
  std::string h = "t";
  for (const char* name : kBasePosition) h += std::string(",") + name;
  for (const char* name : kBaseOrientation) h += std::string(",") + name;
  for (const char* name : kBaseVelocity) h += std::string(",") + name;
  for (const char* name : kBaseAcceleration) h += std::string(",") + name;
  for (const char* prefix : {"q.", "dq.", "ddq."})
    for (const std::string& joint : robot.jointNames()) h += "," + std::string(prefix) + joint;
  return h;
}

std::string robotSeriesRow(double t, const RobotState& s, const RobotAcceleration& a) {
  std::string o = number(t);
  for (int k = 0; k < 3; ++k) o += "," + number(s.base.position[k]);
  const Eigen::Quaterniond q(s.base.rotation);
  for (double v : {q.w(), q.x(), q.y(), q.z()}) o += "," + number(v);
  for (int k = 0; k < 3; ++k) o += "," + number(s.base_linear_velocity[k]);
  for (int k = 0; k < 3; ++k) o += "," + number(s.base_angular_velocity[k]);
  for (int k = 0; k < 3; ++k) o += "," + number(a.base_linear[k]);
  for (int k = 0; k < 3; ++k) o += "," + number(a.base_angular[k]);
  for (const VectorXd* v : {&s.joint_positions, &s.joint_velocities, &a.joints})
    for (Eigen::Index j = 0; j < v->size(); ++j) o += "," + number((*v)[j]);
  return o;
}

}  // namespace forcedist
