#include "forcedist/conic_export.hpp"

#include "forcedist/solution_writer.hpp"

#include <vector>

namespace forcedist {
namespace {

constexpr const char* kFormat = "forcedist-conic-qp";
constexpr int kFormatVersion = 1;

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

/// Sparse triplets of one matrix, row by row.
struct Triplets {
  std::vector<int> rows, cols;
  std::vector<double> values;
  void add(int r, int c, double v) {
    if (v == 0.0) return;
    rows.push_back(r);
    cols.push_back(c);
    values.push_back(v);
  }
  std::string json(int num_rows, int num_cols) const {
    std::string o = "{\"size\":[" + std::to_string(num_rows) + "," + std::to_string(num_cols) + "],\"rows\":[";
    for (size_t k = 0; k < rows.size(); ++k) o += (k ? "," : "") + std::to_string(rows[k]);
    o += "],\"cols\":[";
    for (size_t k = 0; k < cols.size(); ++k) o += (k ? "," : "") + std::to_string(cols[k]);
    o += "],\"values\":[";
    for (size_t k = 0; k < values.size(); ++k) o += (k ? "," : "") + exactNumber(values[k]);
    return o + "]}";
  }
};

std::string vectorJson(const std::vector<double>& v) {
  std::string o = "[";
  for (size_t k = 0; k < v.size(); ++k) o += (k ? "," : "") + exactNumber(v[k]);
  return o + "]";
}

int numCones(const Program& program) {
  int cones = 0;
  for (const ForceBlock& f : program.forces()) cones += f.cone ? 1 : 0;
  return cones;
}

}  // namespace

std::string whyNotConic(const Program& program) {
  if (!program.bilinearWrench().empty())
    return "its wrench rows are bilinear (surface contacts, the Foot CoPs form): not a conic program";
  if (!program.isQuadratic()) {
    for (const TermItem& item : program.terms())
      if (!item.binding->isQuadratic()) return "term '" + item.name + "' is not quadratic: not a conic quadratic program";
    return "its objective is not quadratic";
  }
  return {};
}

void writeConicHeader(std::ostream& out, const Program& program, const std::string& stack) {
  std::string o = "{\"format\":\"" + std::string(kFormat) + "\",\"version\":" + std::to_string(kFormatVersion) +
                  ",\"stack\":" + quoted(stack) + ",\"n\":" + std::to_string(program.numVariables()) +
                  ",\"equalities\":" + std::to_string(6 + program.equalities().size()) +
                  ",\"dims\":{\"l\":" + std::to_string(program.inequalities().size()) + ",\"q\":[";
  const int cones = numCones(program);
  for (int k = 0; k < cones; ++k) o += k ? ",3" : "3";
  o += "],\"s\":[]},\"variables\":[";
  for (size_t i = 0; i < program.variableNames().size(); ++i) o += (i ? "," : "") + quoted(program.variableNames()[i]);
  o += "],\"inequality_origins\":[";
  for (size_t k = 0; k < program.inequalities().size(); ++k) o += (k ? "," : "") + quoted(program.inequalities()[k].origin);
  out << o << "]}\n";
}

std::string conicInstanceMembers(const Program& program, Program::Workspace& workspace) {
  const int n = program.numVariables();
  // A quadratic φ is exactly its second-order expansion at 0.
  VectorXd zero = VectorXd::Zero(n), q(n);
  MatrixXd P(n, n);
  double c = 0;
  program.evalObjective(zero, workspace, c, &q, &P);
  Triplets p;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) p.add(i, j, P(i, j));

  Triplets a;
  std::vector<double> b;
  for (int r = 0; r < 6; ++r) {
    for (int j = 0; j < n; ++j) a.add(r, j, program.wrenchMap()(r, j));
    b.push_back(program.wrenchTarget()[r]);
  }
  int row = 6;
  for (const LinearRow& e : program.equalities()) {
    for (size_t k = 0; k < e.indices.size(); ++k) a.add(row, e.indices[k], e.coefficients[k]);
    b.push_back(e.rhs);
    ++row;
  }

  Triplets g;
  std::vector<double> h;
  row = 0;
  for (const LinearRow& r : program.inequalities()) {
    for (size_t k = 0; k < r.indices.size(); ++k) g.add(row, r.indices[k], r.coefficients[k]);
    h.push_back(r.rhs);
    ++row;
  }
  for (const ForceBlock& f : program.forces()) {
    if (!f.cone) continue;
    // s = h − G x = (μ fz, fx, fy) with h = 0.
    g.add(row, f.offset + 2, -f.friction);
    g.add(row + 1, f.offset, -1.0);
    g.add(row + 2, f.offset + 1, -1.0);
    h.insert(h.end(), {0.0, 0.0, 0.0});
    row += 3;
  }

  const Vector3d& point = program.momentPoint();
  return "\"moment_point\":[" + exactNumber(point.x()) + "," + exactNumber(point.y()) + "," + exactNumber(point.z()) +
         "],\"P\":" + p.json(n, n) + ",\"q\":" + vectorJson(std::vector<double>(q.data(), q.data() + n)) +
         ",\"c\":" + exactNumber(c) + ",\"A\":" + a.json(static_cast<int>(b.size()), n) + ",\"b\":" + vectorJson(b) +
         ",\"G\":" + g.json(row, n) + ",\"h\":" + vectorJson(h);
}

}  // namespace forcedist
