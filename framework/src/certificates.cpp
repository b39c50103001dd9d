#include "forcedist/certificates.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "forcedist/active_set_polish.hpp"

namespace forcedist {
namespace {

void addRowTransposed(const LinearRow& row, double multiplier, VectorXd& out) {
  for (size_t k = 0; k < row.indices.size(); ++k)
    out[row.indices[k]] += multiplier * row.coefficients[k];
}

}  // namespace

double KktResiduals::max() const {
  return std::max({primal, cone, stationarity, dual_feasibility, complementarity});
}

KktResiduals kktResiduals(const Program& program, const Solution& s, Program::Workspace& ws,
                          VectorXd& r) {
  KktResiduals out;
  const VectorXd& x = s.x;
  const Vector6d& w = program.wrenchTarget();
  // Forces (wrench rows, constraint rows, cones) in units of the instance's
  // force scale F, moments in units of F × lever: a violation counts the same
  // whatever the load, the moment arms or the distance from the origin.
  const double force_scale = program.forceScale();
  const double moment_scale = force_scale * program.lever();

  double phi = 0;
  r.resize(program.numVariables());
  if (!program.evalObjective(x, ws, phi, &r, nullptr)) {
    out.stationarity = std::numeric_limits<double>::infinity();
    return out;
  }
  const double gradient_norm = r.cwiseAbs().maxCoeff();

  const Vector6d wrench_error = program.wrenchOf(x) - w;
  double primal = std::max(wrench_error.head<3>().cwiseAbs().maxCoeff() / force_scale,
                           wrench_error.tail<3>().cwiseAbs().maxCoeff() / moment_scale);
  double complementarity = 0;
  double dual = 0;
  double dual_norm = std::max(s.cone_dual.size() ? s.cone_dual.cwiseAbs().maxCoeff() : 0.0,
                              s.wrench_dual.cwiseAbs().maxCoeff());

  program.addWrenchJacobianTransposed(x, s.wrench_dual, r);
  const auto& eqs = program.equalities();
  for (size_t k = 0; k < eqs.size(); ++k) {
    primal = std::max(primal, std::abs(eqs[k].valueAt(x) - eqs[k].rhs) / force_scale);
    addRowTransposed(eqs[k], s.equality_dual[k], r);
    dual_norm = std::max(dual_norm, std::abs(s.equality_dual[k]));
  }
  const auto& ineqs = program.inequalities();
  for (size_t k = 0; k < ineqs.size(); ++k) {
    const double slack = ineqs[k].rhs - ineqs[k].valueAt(x);
    const double z = s.inequality_dual[k];
    primal = std::max(primal, -slack / force_scale);
    dual = std::max(dual, -z);
    complementarity = std::max(complementarity, std::abs(z * slack));
    addRowTransposed(ineqs[k], z, r);
    dual_norm = std::max(dual_norm, std::abs(z));
  }
  double cone = 0;
  for (int j = 0; j < program.numForces(); ++j) {
    const ForceBlock& force = program.forces()[j];
    if (!force.cone) continue;  // a friction pyramid's facets are inequalities (above)
    const Vector3d f = x.segment<3>(force.offset);
    const Vector3d sd = s.cone_dual.segment<3>(3 * j);
    cone = std::max(cone, f.head<2>().norm() - force.friction * f.z());
    dual = std::max(dual, force.friction * sd.head<2>().norm() - sd.z());
    complementarity = std::max(complementarity, std::abs(sd.dot(f)));
    r.segment<3>(force.offset) -= sd;
  }

  // The floors are one newton's worth (the load's, below a newton): a small
  // load is held to the accuracy a 1 N load is, not excused by the floor.
  const double unit = program.unitForce();
  out.primal = primal;
  out.cone = std::max(0.0, cone) / force_scale;
  out.stationarity = r.cwiseAbs().maxCoeff() /
                     std::max({unit, gradient_norm, program.wrenchMap().cwiseAbs().maxCoeff() *
                                                        s.wrench_dual.cwiseAbs().maxCoeff()});
  out.dual_feasibility = std::max(0.0, dual) / std::max(unit, dual_norm);
  out.complementarity = complementarity / std::max(unit * unit, std::abs(phi));
  return out;
}

namespace {

/// infeasibilityMargin, with the contacts' normal-force bounds or without them
/// (every contact then 0 ≤ Σ fz < ∞). With `supergradient`, also one of the
/// margin at y; when the margin is −∞, one of the offending contact's
/// cheapest cost instead (what the certificate search cuts with).
double marginOf(const Program& program, const Vector6d& y, bool with_bounds, Vector6d* supergradient = nullptr) {
  double total = 0;
  if (supergradient) {
    supergradient->head<3>().setZero();
    supergradient->tail<3>().setZero();
  }
  for (size_t ci = 0; ci < program.contacts().size(); ++ci) {
    const ContactModel& contact = program.contacts()[ci];
    const Pose& pose = program.pose(static_cast<int>(ci));
    // Per unit of normal force, the cheapest direction in force j's cone costs
    // c_z − μ ||c_xy|| (a pyramid: c_z + min over its edges of c_xy · e), with
    // c = A_jᵀy = R_jᵀ (y_f + y_m × r_j); a contact's forces share one bound on Σ fz.
    double cheapest = std::numeric_limits<double>::infinity();
    Vector3d cheapest_c = Vector3d::Zero(), cheapest_r = Vector3d::Zero();
    for (const Vector3d& point : contact.forcePoints()) {
      const Vector3d r = pose.toWorld(point) - program.momentPoint();
      const Vector3d c = pose.rotation.transpose() * (y.head<3>() + y.tail<3>().cross(r));
      const double cost = contact.frictionModel().cheapestPerUnitNormal(c, contact.friction());
      if (cost < cheapest) {
        cheapest = cost;
        cheapest_c = c;
        cheapest_r = r;
      }
    }
    double load = 0;  // the normal force the infimum puts on this contact
    bool bounded = true;
    if (cheapest >= 0)
      load = with_bounds ? contact.minNormalForce() : 0.0;
    else if (with_bounds && std::isfinite(contact.maxNormalForce()))
      load = contact.maxNormalForce();
    else
      bounded = false;
    if (supergradient && (load > 0 || !bounded)) {
      // d(c · g)/dy for c = Rᵀ(y_f + y_m × r): (R g, r × R g).
      const Vector3d g = pose.rotation * contact.frictionModel().cheapestUnitForce(cheapest_c, contact.friction());
      if (!bounded) {
        supergradient->head<3>() = g;
        supergradient->tail<3>() = cheapest_r.cross(g);
        return -std::numeric_limits<double>::infinity();
      }
      supergradient->head<3>() += load * g;
      supergradient->tail<3>() += load * cheapest_r.cross(g);
    }
    if (!bounded) return -std::numeric_limits<double>::infinity();
    total += cheapest * load;
  }
  if (supergradient) *supergradient -= program.wrenchTarget();
  return total - y.dot(program.wrenchTarget());
}

/// Directions tried in the contact plane for a line that separates the ZMP
/// from every contact point (5° apart: a ZMP outside the support polygon by
/// more than a sliver is separated by one of them).
constexpr int kSeparatingDirections = 72;

/// For coplanar contacts with normal n: whether some line in the plane puts
/// the ZMP beyond every contact point. With e the line's outward direction and
/// q the contact point furthest along e, y = ((e·(q − c)) n − h e, n × e)
/// (c the moment point, h = n·(r − c) the plane's offset) costs e·(q − r) ≥ 0
/// per unit normal force at each point r, so it is a certificate without any
/// normal-force bound when the wrench's ZMP lies beyond q.
bool zmpOutsideSupport(const Program& program, const Vector3d& n) {
  const Pose& first = program.pose(0);
  const Vector3d t1 = first.rotation.col(0), t2 = first.rotation.col(1);
  const Vector3d& c = program.momentPoint();
  const double h = n.dot(first.position - c);
  for (int k = 0; k < kSeparatingDirections; ++k) {
    const double angle = 2 * M_PI * k / kSeparatingDirections;
    const Vector3d e = std::cos(angle) * t1 + std::sin(angle) * t2;
    double reach = -std::numeric_limits<double>::infinity();
    for (size_t ci = 0; ci < program.contacts().size(); ++ci)
      for (const Vector3d& point : program.contacts()[ci].forcePoints())
        reach = std::max(reach, e.dot(program.pose(static_cast<int>(ci)).toWorld(point) - c));
    Vector6d y;
    y.head<3>() = reach * n - h * e;
    y.tail<3>() = n.cross(e);
    if (marginOf(program, y, false) > 0) return true;
  }
  return false;
}

}  // namespace

double infeasibilityMargin(const Program& program, const Vector6d& y) {
  // A wrench slack (wrench_tracking) is free: yᵀs has no lower bound for any
  // y ≠ 0, so such a program has no certificate (every wrench is reachable).
  if (program.hasWrenchSlack()) return -std::numeric_limits<double>::infinity();
  return marginOf(program, y, true);
}

double infeasibilityMargin(const Program& program, const Vector6d& y, Vector6d& supergradient) {
  supergradient.setZero();
  if (program.hasWrenchSlack()) return -std::numeric_limits<double>::infinity();
  return marginOf(program, y, true, &supergradient);
}

const char* infeasibilityCause(const Program& program, const Vector6d& y) {
  Vector3d normal = Vector3d::Zero();
  bool coplanar = true, bounded = false;
  const Pose& first = program.pose(0);
  for (size_t c = 0; c < program.contacts().size(); ++c) {
    const Pose& pose = program.pose(static_cast<int>(c));
    normal += pose.rotation.col(2);
    coplanar = coplanar && pose.rotation.col(2).dot(first.rotation.col(2)) > 1 - 1e-9 &&
               std::abs(first.rotation.col(2).dot(pose.position - first.position)) < 1e-6;
    const ContactModel& contact = program.contacts()[c];
    bounded = bounded || contact.minNormalForce() > 0 || std::isfinite(contact.maxNormalForce());
  }
  // The simplest explanations first, each with a certificate of its own that
  // holds without the normal-force bounds; the bounds are blamed only when
  // the wrench is infeasible with them and y proves nothing without them.
  Vector6d pull = Vector6d::Zero();
  pull.head<3>() = normal.normalized();
  if (marginOf(program, pull, false) > 0)
    return "the net force pulls away from the contacts (negative normal force)";
  Vector6d force_only = Vector6d::Zero();
  force_only.head<3>() = y.head<3>();
  if (force_only.norm() > 0 && marginOf(program, force_only, false) > 0)
    return "shear beyond friction: the net force lies outside the friction cones";
  const Vector3d n = normal.normalized();
  const Vector3d& F = program.wrenchTarget().head<3>();
  const Vector3d shear = F - F.dot(n) * n;
  if (shear.norm() > 0) {
    // Against the widest cone: (μ_max n − d, 0) costs μ_max − μ ≥ 0 per unit
    // normal force at every point, and proves |F_t| > μ_max F_n (a pyramid
    // counts with the cone through its edges).
    double mu_max = 0;
    for (const ContactModel& c : program.contacts())
      mu_max = std::max(mu_max, c.friction() * c.frictionModel().edgeReach());
    Vector6d widest = Vector6d::Zero();
    widest.head<3>() = mu_max * n - shear.normalized();
    if (marginOf(program, widest, false) > 0)
      return "shear beyond friction: the net force lies outside the friction cones";
  }
  if (coplanar && zmpOutsideSupport(program, n)) return "the ZMP lies outside the support polygon: no contact forces produce this moment";
  if (bounded && !(marginOf(program, y, false) > 0))
    return "no contact forces within the normal-force bounds (min/max_normal_force) produce this wrench";
  if (coplanar) return "the ZMP lies outside the support polygon: no contact forces produce this moment";
  return "the wrench lies outside the contacts' wrench cone: no contact forces produce this moment";
}

}  // namespace forcedist

namespace forcedist {

void recoverMultipliers(const Program& program, Solution& s, double force_scale, double tol) {
  const VectorXd& x = s.x;
  const int n = program.numVariables();
  const double eps = tol * std::max(program.unitForce(), force_scale);
  Program::Workspace ws = program.makeWorkspace();
  VectorXd gradient(n);
  double phi = 0;
  if (!program.evalObjective(x, ws, phi, &gradient, nullptr)) return;

  // The guess the polish starts from; an apex force's rows leave stationarity.
  ActiveSetGuess set;
  guessActiveSet(program, x, eps, set);
  std::vector<bool> apex_row(static_cast<size_t>(n), false);
  std::vector<int> surface;
  for (int j = 0; j < program.numForces(); ++j) {
    if (set.force[j] == ConeGuess::unloaded)
      for (int a = 0; a < 3; ++a) apex_row[program.forces()[j].offset + a] = true;
    if (set.force[j] == ConeGuess::on_surface) surface.push_back(j);
  }
  // Unknowns: y (6), ν (equalities), z (active inequalities), λ (surface forces).
  const auto& eqs = program.equalities();
  const auto& ineqs = program.inequalities();
  std::vector<int> active;
  for (size_t k = 0; k < ineqs.size(); ++k)
    if (set.row_active[k]) active.push_back(static_cast<int>(k));
  const int ne = static_cast<int>(eqs.size()), na = static_cast<int>(active.size());
  const int unknowns = 6 + ne + na + static_cast<int>(surface.size());

  // Stationarity ∇φ + Aᵀy + Eᵀν + Gᵀz − Σ P_jᵀ s_j = 0 on every row that is not an apex force.
  MatrixXd M = MatrixXd::Zero(n, unknowns);
  M.leftCols(6) = program.wrenchMap().transpose();
  for (int k = 0; k < ne; ++k)
    for (size_t i = 0; i < eqs[k].indices.size(); ++i) M(eqs[k].indices[i], 6 + k) += eqs[k].coefficients[i];
  for (int k = 0; k < na; ++k) {
    const LinearRow& row = ineqs[active[k]];
    for (size_t i = 0; i < row.indices.size(); ++i) M(row.indices[i], 6 + ne + k) += row.coefficients[i];
  }
  for (size_t k = 0; k < surface.size(); ++k) {
    const ForceBlock& force = program.forces()[surface[k]];
    const Vector3d f = x.segment<3>(force.offset);
    // Outward normal of K at f, up to scale: s = λ (−u/|u|, μ).
    const Vector2d u = f.head<2>() / f.head<2>().norm();
    M.block<3, 1>(force.offset, 6 + ne + na + static_cast<int>(k)) = -Vector3d(-u.x(), -u.y(), force.friction);
  }
  std::vector<int> rows;
  for (int i = 0; i < n; ++i)
    if (!apex_row[i]) rows.push_back(i);
  MatrixXd Mr(rows.size(), unknowns);
  VectorXd rhs(rows.size());
  for (size_t r = 0; r < rows.size(); ++r) {
    Mr.row(r) = M.row(rows[r]);
    rhs[r] = -gradient[rows[r]];
  }
  const VectorXd dual = Mr.colPivHouseholderQr().solve(rhs);

  s.wrench_dual = dual.head<6>();
  for (int k = 0; k < ne; ++k) s.equality_dual[k] = dual[6 + k];
  s.inequality_dual.setZero();
  for (int k = 0; k < na; ++k) s.inequality_dual[active[k]] = dual[6 + ne + k];
  // Cone duals: whatever stationarity leaves on each force block.
  VectorXd r = gradient + M.leftCols(6 + ne + na) * dual.head(6 + ne + na);
  s.cone_dual.setZero();
  for (int j = 0; j < program.numForces(); ++j) {
    const ForceBlock& force = program.forces()[j];
    if (set.force[j] == ConeGuess::free) continue;
    s.cone_dual.segment<3>(3 * j) = r.segment<3>(force.offset);
  }
}

Vector6d certificateAbout(const Program& program, const Vector6d& y, const Vector3d& point) {
  Vector6d moved = y;
  moved.head<3>() += Vector3d(y.tail<3>()).cross(point - program.momentPoint());
  const double norm = moved.norm();
  return norm > 0 ? Vector6d(moved / norm) : moved;
}

double infeasibilityMarginAbout(const Program& program, const Vector6d& y_about_point, const Vector3d& point) {
  Vector6d y = y_about_point;
  y.head<3>() += Vector3d(y_about_point.tail<3>()).cross(program.momentPoint() - point);
  return infeasibilityMargin(program, y);
}

}  // namespace forcedist
