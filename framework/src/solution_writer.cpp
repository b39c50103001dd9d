#include "forcedist/solution_writer.hpp"

#include "forcedist/certificates.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <stdexcept>

namespace forcedist {
namespace {

// %.10g keeps 1e-10 relative detail of forces; NaN and Inf have no JSON spelling.
std::string num(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

// Joint torques keep 12 digits: they are differences of large generalized forces.
std::string torque(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return buf;
}

// A certificate keeps every bit (17 digits): near the boundary of the
// certificate set, the sign of its margin depends on the last ones.

// Contacts whose phase the switching decides (switchable or managed) report it.
bool hasPhase(const ContactModel& c) { return c.common().switchable || c.common().managed; }

std::string jsonString(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\', out += c;
    else if (c == '\n') out += "\\n";
    else if (static_cast<unsigned char>(c) < 0x20) out += ' ';
    else out += c;
  }
  return out + "\"";
}

template <class V>
std::string jsonVector(const V& v) {
  std::string out = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) out += (i ? "," : "") + num(v[i]);
  return out + "]";
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += (c == '"') ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
  return out + "\"";
}

class JsonlWriter final : public SolutionWriter {
 public:
  JsonlWriter(std::ostream& out, const Program& program) : out_(out), program_(program) {}

  void write(double t, int line, const Solution& s) override {
    std::string o = "{\"t\":" + num(t) + ",\"line\":" + std::to_string(line) + ",\"status\":\"" +
                    toString(s.status) + "\"";
    if (s.reason && *s.reason) o += ",\"reason\":" + jsonString(s.reason);
    o += ",\"objective\":" + num(s.objective) + ",\"iterations\":" + std::to_string(s.iterations) +
         ",\"solve_us\":" + num(s.solve_us) + ",\"wrench_residual\":" + num(s.wrench_residual);
    if (program_.hasWrenchSlack()) o += ",\"unmet_wrench\":" + jsonVector(s.unmet_wrench);
    if (s.has_certificate) {
      // About the row's reference point: it checks against the wrench as the user wrote it.
      const Vector6d y = certificateAbout(program_, s.certificate, program_.wrench().reference_point);
      o += ",\"certificate\":[";
      for (int k = 0; k < 6; ++k) o += (k ? "," : "") + exactNumber(y[k]);
      o += "]";
    }
    o += contactsAndTorques(s.contacts, s.joint_torques);
    if (*s.fallback.policy) {
      o += ",\"fallback\":{\"policy\":\"" + std::string(s.fallback.policy) +
           "\",\"unmet_wrench\":" + jsonVector(s.fallback.unmet_wrench) +
           contactsAndTorques(s.fallback.contacts, s.fallback.joint_torques) + "}";
    }
    out_ << o << "}\n" << std::flush;
  }

  /// ,"contacts":{…}[,"joint_torques":{…}] of one answer.
  std::string contactsAndTorques(const std::vector<ContactResult>& contacts, const VectorXd& joint_torques) const {
    std::string o = ",\"contacts\":{";
    for (size_t c = 0; c < program_.contacts().size(); ++c) {
      const ContactModel& contact = program_.contacts()[c];
      const ContactResult& r = contacts[c];
      o += (c ? "," : "") + jsonString(contact.name()) + ":{\"force\":" + jsonVector(r.force) +
           ",\"moment\":" + jsonVector(r.moment) + ",\"friction_model\":\"" + contact.frictionModel().name() + "\"";
      if (contact.polygon()) o += ",\"cop\":" + jsonVector(r.cop) + ",\"cop_margin_m\":" + num(r.cop_margin);
      if (hasPhase(contact))
        o += ",\"phase\":\"" + std::string(toString(r.phase)) + "\",\"normal_force_limit\":" + num(r.normal_force_limit);
      o += ",\"vertex_forces\":[";
      for (size_t j = 0; j < r.point_forces.size(); ++j)
        o += (j ? "," : "") + jsonVector(r.point_forces[j]);
      o += "]}";
    }
    o += "}";
    if (const Robot* robot = program_.robot(); robot && joint_torques.size() == robot->numJoints()) {
      o += ",\"joint_torques\":{";
      for (int j = 0; j < robot->numJoints(); ++j)
        o += (j ? "," : "") + jsonString(robot->jointNames()[j]) + ":" + torque(joint_torques[j]);
      o += "}";
    }
    return o;
  }

  void writeBadRow(double t, int line, const std::string& error) override {
    out_ << "{\"t\":" << num(t) << ",\"line\":" << line
         << ",\"status\":\"invalid_input\",\"error\":" << jsonString(error) << "}\n"
         << std::flush;
  }

 private:
  std::ostream& out_;
  const Program& program_;
};

class CsvWriter final : public SolutionWriter {
 public:
  CsvWriter(std::ostream& out, const Program& program, bool fallbacks)
      : out_(out), program_(program), fallbacks_(fallbacks) {
    std::string h = "t,line,status,objective,iterations,solve_us,wrench_residual";
    const char* axes[] = {"fx", "fy", "fz", "nx", "ny", "nz"};
    if (program.hasWrenchSlack())
      for (const char* a : axes) h += std::string(",unmet_") + a;
    for (const ContactModel& c : program.contacts()) {
      for (const char* f : {"fx", "fy", "fz", "nx", "ny", "nz"}) h += "," + c.name() + "." + f;
      if (c.polygon()) h += "," + c.name() + ".cop_x," + c.name() + ".cop_y," + c.name() + ".cop_margin_m";
      if (hasPhase(c)) h += "," + c.name() + ".phase," + c.name() + ".normal_force_limit";
      for (int j = 0; j < c.numForces(); ++j)
        for (const char* f : {"fx", "fy", "fz"})
          h += "," + c.name() + ".p" + std::to_string(j) + "." + f;
    }
    if (const Robot* robot = program.robot())
      for (const std::string& joint : robot->jointNames()) h += ",tau." + joint;
    if (fallbacks) {
      h += ",fallback";
      for (const char* a : axes) h += std::string(",fallback.unmet_") + a;
      for (const ContactModel& c : program.contacts())
        for (const char* f : {"fx", "fy", "fz", "nx", "ny", "nz"}) h += ",fallback." + c.name() + "." + f;
    }
    columns_ = 1 + static_cast<int>(std::count(h.begin(), h.end(), ','));
    out_ << h << ",reason\n" << std::flush;
  }

  void write(double t, int line, const Solution& s) override {
    std::string o = num(t) + "," + std::to_string(line) + "," + toString(s.status) + "," +
                    num(s.objective) + "," + std::to_string(s.iterations) + "," + num(s.solve_us) +
                    "," + num(s.wrench_residual);
    if (program_.hasWrenchSlack())
      for (int k = 0; k < 6; ++k) o += "," + num(s.unmet_wrench[k]);
    for (size_t c = 0; c < program_.contacts().size(); ++c) {
      const ContactResult& r = s.contacts[c];
      for (int k = 0; k < 3; ++k) o += "," + num(r.force[k]);
      for (int k = 0; k < 3; ++k) o += "," + num(r.moment[k]);
      if (program_.contacts()[c].polygon())
        o += "," + num(r.cop.x()) + "," + num(r.cop.y()) + "," + num(r.cop_margin);
      if (hasPhase(program_.contacts()[c]))
        o += "," + std::string(toString(r.phase)) + "," + num(r.normal_force_limit);
      for (const Vector3d& f : r.point_forces)
        for (int k = 0; k < 3; ++k) o += "," + num(f[k]);
    }
    if (program_.robot())
      for (Eigen::Index j = 0; j < s.joint_torques.size(); ++j) o += "," + torque(s.joint_torques[j]);
    if (fallbacks_) {
      const bool given = *s.fallback.policy;  // empty fields where there is no fallback
      o += "," + std::string(s.fallback.policy);
      for (int k = 0; k < 6; ++k) o += "," + (given ? num(s.fallback.unmet_wrench[k]) : std::string());
      for (const ContactResult& r : s.fallback.contacts) {
        for (int k = 0; k < 3; ++k) o += "," + (given ? num(r.force[k]) : std::string());
        for (int k = 0; k < 3; ++k) o += "," + (given ? num(r.moment[k]) : std::string());
      }
    }
    out_ << o << "," << csvField(s.reason ? s.reason : "") << "\n" << std::flush;
  }

  void writeBadRow(double t, int line, const std::string& error) override {
    out_ << num(t) << "," << line << ",invalid_input";
    for (int k = 3; k < columns_; ++k) out_ << ',';
    out_ << "," << csvField(error) << "\n" << std::flush;
  }

 private:
  std::ostream& out_;
  const Program& program_;
  bool fallbacks_;
  int columns_ = 0;
};

}  // namespace

OutputFormat parseOutputFormat(const std::string& name) {
  if (name == "jsonl") return OutputFormat::jsonl;
  if (name == "csv") return OutputFormat::csv;
  throw std::invalid_argument("unknown output format '" + name + "' (use jsonl or csv)");
}

std::unique_ptr<SolutionWriter> makeSolutionWriter(OutputFormat format, std::ostream& out,
                                                   const Program& program, bool fallbacks) {
  if (format == OutputFormat::csv) return std::make_unique<CsvWriter>(out, program, fallbacks);
  return std::make_unique<JsonlWriter>(out, program);
}

std::string exactNumber(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace forcedist
