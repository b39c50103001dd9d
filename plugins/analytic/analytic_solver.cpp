// Paper §3.5: with the wrench reduced to a ZMP q on the ground plane, the
// normal force split by the lever rule along the ankle line (share s of foot
// 1) and the ankles A_i projected on the plane, ankle effort is minimal when
//   CoP_1 = A_1 + r / (2 s),   CoP_2 = A_2 + r / (2 (1 − s)),
// with r the part of q − A_2 perpendicular to A_1 − A_2 (eq. 12): both CoPs
// lie on the perpendiculars through the ankles, colinear with q. Tangential
// force and normal moment are split in the same shares, so the wrench balances
// exactly whatever they are: Σ s_i (CoP_i − q) × f = (Σ s_i CoP_i − q) × f = 0.
#include "forcedist/plugins/analytic_solver.hpp"

#include <algorithm>
#include <cmath>

namespace forcedist::plugins {
namespace {

constexpr double kExact = 1e-9;  // "level", "coplanar", "no shear": to rounding

struct AnalyticOptions {
  double tolerance = 0.1;
};

// A linear row flattened at setup, with the words for when it fails.
struct Row {
  int begin = 0, end = 0;  // into indices_/coefficients_
  int row = 0;             // into Program::inequalities(): its rhs is read per solve
  const char* reason = "";
};

class AnalyticSolver final : public Solver {
 public:
  explicit AnalyticSolver(AnalyticOptions options) : o_(options) {}

  SolverCapabilities capabilities() const override {
    SolverCapabilities c;
    c.non_convex = true;  // the Foot CoPs form, in closed form
    c.real_time = true;
    return c;
  }

  std::string whyNotApplicable(const Program& program) const override {
    const auto& contacts = program.contacts();
    if (contacts.size() != 2) return "analytic takes exactly two contacts (double support)";
    for (const ContactModel& c : contacts)
      if (!c.copVariables() || !c.effortPoint())
        return "analytic takes two surface contacts with an effort_point (contact '" + c.name() + "' is not)";
    if (program.terms().size() != 1 || !program.terms()[0].binding->effortForm() ||
        static_cast<int>(program.termIndices(0).size()) != program.numForceVariables())
      return "analytic minimises ankle effort (equal axis weights) over both contacts and nothing else";
    return {};
  }

  void doSetup(const Program& program) override {
    applicable_ = whyNotApplicable(program).empty();
    if (!applicable_) return;  // solve() answers not_applicable
    weight_ = program.terms()[0].weight * program.terms()[0].binding->effortForm()->scale;
    for (int c = 0; c < 2; ++c) {
      offset_[c] = program.contactOffset(c);
      effort_[c] = *program.contacts()[c].effortPoint();
    }
    rows_.clear();
    indices_.clear();
    coefficients_.clear();
    for (const LinearRow& row : program.inequalities()) {
      Row r;
      r.begin = static_cast<int>(indices_.size());
      for (size_t k = 0; k < row.indices.size(); ++k) {
        indices_.push_back(row.indices[k]);
        coefficients_.push_back(row.coefficients[k]);
      }
      r.end = static_cast<int>(indices_.size());
      r.row = static_cast<int>(&row - program.inequalities().data());
      const bool metres = program.isLengthVariable(row.indices.front());
      r.reason = metres ? "a CoP of the closed form lies outside its foot"
                 : row.origin.find("torsion") != std::string::npos
                     ? "the normal moment at the ZMP exceeds a foot's torsional friction"
                 : row.origin.find("friction_pyramid") != std::string::npos
                     ? "the tangential force exceeds friction"
                     : "a foot's normal force of the closed form leaves its bounds";
      rows_.push_back(r);
    }
    for (int c = 0; c < 2; ++c) {
      friction_[c] = program.contacts()[c].friction();
      friction_model_[c] = program.contacts()[c].frictionModel();
    }
  }

  void doSolve(const Program& program, Solution& solution) noexcept override {
    solution.iterations = 0;
    solution.objective = 0;
    const char* why = applicable_ ? closedForm(program, solution.x)
                                  : "analytic takes two surface contacts with effort points and ankle effort alone";
    if (why) {
      solution.status = Status::not_applicable;
      solution.reason = why;
      solution.x.setZero();
      return;
    }
    solution.objective = weight_ * effort(solution.x);
    solution.status = exact_ ? Status::optimal : Status::suboptimal;
    solution.reason = exact_ ? ""
                             : "the closed form of the simplified problem (paper §3.5): the wrench has shear or "
                               "twist, or an ankle is above the sole, so it is not proven optimal";
  }

 private:
  /// Writes x; returns why not, or nullptr.
  const char* closedForm(const Program& program, VectorXd& x) {
    const Pose& p1 = program.pose(0);
    const Pose& p2 = program.pose(1);
    // Level: the normal vertical, i.e. the world z row of R is (0, 0, 1) to rounding.
    for (const Pose* pose : {&p1, &p2})
      if (std::abs(pose->rotation(2, 0)) > kExact || std::abs(pose->rotation(2, 1)) > kExact)
        return "a foot is not level (its normal is not vertical)";
    const double z0 = p1.position.z();
    if (std::abs(p2.position.z() - z0) > kExact) return "the feet are not coplanar";

    const Wrench& w = program.wrench();
    const Vector3d& f = w.force;
    if (!(f.z() > 0)) return "the wrench does not press on the ground (fz ≤ 0): it has no ZMP";
    const Vector3d origin(0, 0, z0);
    const Vector3d n = w.momentAbout(origin);
    // ZMP q on z = z0: the moment about q is normal to the plane.
    const Vector2d q(-n.y() / f.z(), n.x() / f.z());
    const double twist = n.z() - (q.x() * f.y() - q.y() * f.x());

    const Vector2d a1 = p1.toWorld(effort_[0]).head<2>(), a2 = p2.toWorld(effort_[1]).head<2>();
    const Vector2d u = a1 - a2;
    const double length2 = u.squaredNorm();
    if (!(length2 > 0)) return "the two ankles coincide";
    const double shear = f.head<2>().norm();
    const double lever = std::sqrt(length2);
    if (shear > o_.tolerance * f.z() || std::abs(twist) > o_.tolerance * f.z() * lever)
      return "the wrench has more tangential force or normal moment than `tolerance` allows: the simplified "
             "problem does not describe it";
    const double s = (q - a2).dot(u) / length2;  // foot 1's share
    if (!(s > 0 && s < 1))
      return "the ZMP lies beyond the perpendicular through an ankle: a foot would have to pull";
    const Vector2d r = (q - a2) - s * u;
    const Vector2d cop[2] = {a1 + r / (2 * s), a2 + r / (2 * (1 - s))};
    const double share[2] = {s, 1 - s};
    const Pose* pose[2] = {&p1, &p2};
    for (int c = 0; c < 2; ++c) {
      const Matrix3d& R = pose[c]->rotation;
      const Vector3d local_cop = R.transpose() * (Vector3d(cop[c].x(), cop[c].y(), z0) - pose[c]->position);
      const Vector3d local_force = R.transpose() * (share[c] * f);
      if (friction_model_[c].violation(local_force, friction_[c]) > 0) return "the tangential force exceeds friction";
      double* v = x.data() + offset_[c];
      v[0] = local_force.x(), v[1] = local_force.y(), v[2] = local_force.z();
      v[3] = local_cop.x(), v[4] = local_cop.y();
      v[5] = share[c] * twist;
    }
    for (const Row& row : rows_) {
      double value = 0;
      for (int k = row.begin; k < row.end; ++k) value += coefficients_[k] * x[indices_[k]];
      const double rhs = program.inequalities()[static_cast<size_t>(row.row)].rhs;
      if (value > rhs + kExact * std::max(1.0, std::abs(rhs))) return row.reason;
    }
    exact_ = shear <= kExact * f.z() && std::abs(twist) <= kExact * f.z() * lever &&
             std::abs(effort_[0].z()) <= kExact && std::abs(effort_[1].z()) <= kExact;
    return nullptr;
  }

  double effort(const VectorXd& x) const {
    double total = 0;
    for (int c = 0; c < 2; ++c) {
      const auto v = x.segment<6>(offset_[c]);
      const Vector3d d(v[3] - effort_[c].x(), v[4] - effort_[c].y(), -effort_[c].z());
      total += (d.cross(Vector3d(v[0], v[1], v[2])) + Vector3d(0, 0, v[5])).squaredNorm();
    }
    return total;
  }

  AnalyticOptions o_;
  bool applicable_ = false;
  double weight_ = 1;
  int offset_[2] = {0, 0};
  Vector3d effort_[2];
  double friction_[2] = {0, 0};
  FrictionModel friction_model_[2];
  std::vector<Row> rows_;
  std::vector<int> indices_;
  std::vector<double> coefficients_;
  bool exact_ = false;
};

}  // namespace

SolverPlugin analyticSolverPlugin() {
  SolverPlugin plugin;
  plugin.name = "analytic";
  plugin.doc = "closed-form Foot CoPs solution for two level, coplanar surface contacts (paper §3.5, eq. 12); "
               "not_applicable when its assumptions fail";
  plugin.params = {
      nonNegativeNumber("tolerance", 0.1,
                        "largest |tangential force| / normal force, and |normal moment at the ZMP| / (normal force × "
                        "ankle distance), for which the simplified solution is given"),
  };
  plugin.build = [](const Params& params) -> std::unique_ptr<Solver> {
    AnalyticOptions o;
    o.tolerance = params.number("tolerance");
    return std::make_unique<AnalyticSolver>(o);
  };
  return plugin;
}

}  // namespace forcedist::plugins
