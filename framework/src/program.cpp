#include "forcedist/program.hpp"

#include <algorithm>

#include <cmath>
#include <stdexcept>

#include "forcedist/error.hpp"

namespace forcedist {
namespace {

// Collects one term's declarations and maps its local variables to global ones.
class ProgramBinder final : public TermBinder {
 public:
  ProgramBinder(const std::vector<ContactModel>& contacts, const std::vector<int>& contact_offsets,
                int first_free_variable, const std::string& term_name, const Robot* robot,
                const std::vector<std::string>& switched_off)
      : switched_off_(switched_off),
        robot_(robot),
        contacts_(contacts),
        offsets_(contact_offsets),
        next_variable_(first_free_variable),
        term_name_(term_name) {}

  const std::vector<ContactModel>& contacts() const override { return contacts_; }
  const Robot* robot() const override { return robot_; }
  bool isSwitchedOff(const std::string& name) const override {
    return std::find(switched_off_.begin(), switched_off_.end(), name) != switched_off_.end();
  }

  std::vector<int> local_to_global;
  std::vector<std::string> auxiliary_names;
  std::vector<LinearRow> equalities, inequalities;
  std::vector<int> wrench_slack;  ///< global indices, six per addWrenchSlack
  int nextVariable() const { return next_variable_; }

 protected:
  void onContactForces(int contact, int) override {
    const int size = contacts_[contact].numVariables();
    for (int k = 0; k < size; ++k) local_to_global.push_back(offsets_[contact] + k);
  }
  void onAuxiliary(const std::string& name, int) override {
    local_to_global.push_back(next_variable_++);
    auxiliary_names.push_back(term_name_ + "." + name);
  }
  void onWrenchSlack(int first) override {
    for (int k = 0; k < 6; ++k) wrench_slack.push_back(local_to_global[static_cast<size_t>(first + k)]);
  }
  void onLinearConstraint(const std::vector<int>& indices, const std::vector<double>& coefficients,
                          ConstraintSense sense, double rhs) override {
    LinearRow row;
    row.coefficients = coefficients;
    row.rhs = rhs;
    row.origin = term_name_;
    row.from_term = true;
    for (int i : indices) row.indices.push_back(local_to_global[i]);
    (sense == ConstraintSense::equal ? equalities : inequalities).push_back(std::move(row));
  }

 private:
  const std::vector<std::string>& switched_off_;
  const Robot* robot_;
  const std::vector<ContactModel>& contacts_;
  const std::vector<int>& offsets_;
  int next_variable_;
  std::string term_name_;
};

}  // namespace

Program::Program(std::vector<ContactModel> contacts, std::vector<TermItem> terms,
                 std::shared_ptr<const Robot> robot, std::vector<std::string> switched_off)
    : contacts_(std::move(contacts)),
      terms_(std::move(terms)),
      switched_off_(std::move(switched_off)),
      robot_(std::move(robot)) {
  if (robot_) {
    robot_instance_.tau = VectorXd::Zero(robot_->numDofs());
    robot_instance_.contact_jacobians.assign(contacts_.size(), Matrix6Xd::Zero(6, robot_->numDofs()));
  }
  if (contacts_.empty()) throw std::invalid_argument("a program needs at least one contact");
  // The order of the rows is part of the program (solvers and exports index them).
  layOutContacts();
  addContactExtras();
  addFrictionPyramids();
  addNormalForceBounds();
  bindTerms();
  buildWrenchRows();
}

// Each contact's forces (3 variables per force point) then its extras.
void Program::layOutContacts() {
  const char* axes[3] = {"fx", "fy", "fz"};
  for (size_t c = 0; c < contacts_.size(); ++c) {
    const ContactModel& contact = contacts_[c];
    contact_offsets_.push_back(num_force_variables_);
    for (int j = 0; j < contact.numForces(); ++j) {
      forces_.push_back(ForceBlock{static_cast<int>(c), num_force_variables_, contact.forcePoints()[j],
                                   contact.friction(), contact.frictionModel().isCone()});
      for (const char* axis : axes)
        variable_names_.push_back(contact.name() + "[" + std::to_string(j) + "]." + axis);
      num_force_variables_ += 3;
    }
    for (const ContactExtras::Variable& extra : contact.extras().variables) {
      variable_names_.push_back(contact.name() + "." + extra.name);
      ++num_force_variables_;
    }
  }
  contact_offsets_.push_back(num_force_variables_);  // sentinel: start of auxiliaries
}

// The extras' units and starts, their rows, and their bilinear moments.
void Program::addContactExtras() {
  is_length_.assign(num_force_variables_, false);
  start_values_.assign(num_force_variables_, 0.0);
  for (size_t c = 0; c < contacts_.size(); ++c) {
    const ContactModel& contact = contacts_[c];
    const int first = contact_offsets_[c] + 3 * contact.numForces();
    for (size_t k = 0; k < contact.extras().variables.size(); ++k) {
      is_length_[first + k] = contact.extras().variables[k].is_length;
      start_values_[first + k] = contact.extras().variables[k].start;
    }
    for (const ContactExtras::Row& local : contact.extras().rows) {
      LinearRow row;
      for (int i : local.indices) row.indices.push_back(contact_offsets_[c] + i);
      row.coefficients = local.coefficients;
      row.rhs = local.rhs;
      row.origin = contact.name() + "." + local.what;
      inequalities_.push_back(std::move(row));
    }
    // Three world moment rows per local bilinear product; coefficients set by updateWrenchMap.
    for (const ContactExtras::Bilinear& b : contact.extras().bilinear)
      for (int k = 0; k < 3; ++k)
        bilinear_.push_back(BilinearEntry{3 + k, contact_offsets_[c] + b.a, contact_offsets_[c] + b.b, 0.0});
  }
}

// A friction pyramid is k rows per force: n_i · (fx, fy) − c μ fz ≤ 0.
void Program::addFrictionPyramids() {
  for (const ForceBlock& force : forces_) {
    if (force.cone) continue;
    const ContactModel& contact = contacts_[force.contact];
    const FrictionModel& model = contact.frictionModel();
    for (int i = 0; i < model.facets; ++i) {
      const Vector2d normal = model.facetNormal(i);
      LinearRow row;
      row.indices = {force.offset, force.offset + 1, force.offset + 2};
      row.coefficients = {normal.x(), normal.y(), -model.facetReach() * force.friction};
      row.origin = contact.name() + ".friction_pyramid";
      inequalities_.push_back(std::move(row));
    }
  }
}

// Normal-force bounds are linear rows on Σ fz of the contact.
void Program::addNormalForceBounds() {
  max_normal_row_.assign(contacts_.size(), -1);
  for (size_t c = 0; c < contacts_.size(); ++c) {
    const ContactModel& contact = contacts_[c];
    LinearRow sum;
    sum.origin = contact.name();
    for (int j = 0; j < contact.numForces(); ++j) {
      sum.indices.push_back(contact_offsets_[c] + 3 * j + 2);
      sum.coefficients.push_back(1.0);
    }
    if (contact.minNormalForce() > 0) {
      LinearRow lower = sum;
      for (double& a : lower.coefficients) a = -1.0;
      lower.rhs = -contact.minNormalForce();
      lower.origin += ".min_normal_force";
      inequalities_.push_back(lower);
    }
    if (std::isfinite(contact.maxNormalForce())) {
      LinearRow upper = sum;
      upper.rhs = contact.maxNormalForce();
      upper.origin += ".max_normal_force";
      max_normal_row_[c] = static_cast<int>(inequalities_.size());
      inequalities_.push_back(upper);
    }
  }
}

// Each term's binding: its variables, auxiliaries and rows after the contacts'.
void Program::bindTerms() {
  num_variables_ = num_force_variables_;
  for (TermItem& item : terms_) {
    if (!item.term) throw std::invalid_argument("term '" + item.name + "' has no implementation");
    if (item.term->needsRobot() && !robot_)
      throw TermBindError(static_cast<int>(&item - terms_.data()), "type",
                          "term '" + item.name + "' needs a robot: add `robot: {urdf: …}` to the stack");
    ProgramBinder binder(contacts_, contact_offsets_, num_variables_, item.name, robot_.get(), switched_off_);
    try {
      item.binding = item.term->bind(binder);
    } catch (const ParamError& e) {
      throw TermBindError(static_cast<int>(&item - terms_.data()), e.field(), e.what());
    } catch (const std::exception& e) {
      throw TermBindError(static_cast<int>(&item - terms_.data()), "", e.what());
    }
    num_variables_ = binder.nextVariable();
    is_length_.resize(num_variables_, false);
    start_values_.resize(num_variables_, 0.0);
    term_indices_.push_back(binder.local_to_global);
    for (auto& name : binder.auxiliary_names) variable_names_.push_back(name);
    for (auto& row : binder.equalities) equalities_.push_back(std::move(row));
    for (auto& row : binder.inequalities) inequalities_.push_back(std::move(row));
    wrench_slack_.insert(wrench_slack_.end(), binder.wrench_slack.begin(), binder.wrench_slack.end());
  }
}

// A for the contacts' poses (moments about the contacts' centroid), and the
// instance's starting numbers.
void Program::buildWrenchRows() {
  Vector3d centroid = Vector3d::Zero();
  for (const ContactModel& contact : contacts_) centroid += contact.pose().position;
  moment_point_ = centroid / static_cast<double>(contacts_.size());
  wrench_map_ = Matrix6Xd::Zero(6, num_variables_);
  for (const ContactModel& contact : contacts_) poses_.push_back(contact.pose());
  for (size_t c = 0; c < contacts_.size(); ++c) updateWrenchMap(static_cast<int>(c));
  for (size_t k = 0; k < wrench_slack_.size(); ++k) wrench_map_(static_cast<Eigen::Index>(k % 6), wrench_slack_[k]) = 1.0;
  updateTarget();
  previous_x_ = VectorXd::Zero(num_variables_);
  for (const auto& indices : term_indices_) previous_local_.push_back(VectorXd::Zero(static_cast<Eigen::Index>(indices.size())));
}

void Program::setPreviousAnswer(const VectorXd& x) noexcept {
  if (x.size() != previous_x_.size()) return;
  previous_x_ = x;
  mapPreviousToTerms();
}

void Program::setPreviousAnswerFrom(const Program& other) noexcept {
  if (other.numForceVariables() != num_force_variables_) return;
  previous_x_.setZero();
  previous_x_.head(num_force_variables_) = other.previous_x_.head(num_force_variables_);
  mapPreviousToTerms();
}

void Program::clearPreviousAnswer() noexcept {
  previous_x_.setZero();
  mapPreviousToTerms();
}

void Program::mapPreviousToTerms() noexcept {
  for (size_t k = 0; k < terms_.size(); ++k) {
    const std::vector<int>& idx = term_indices_[k];
    for (size_t i = 0; i < idx.size(); ++i) previous_local_[k][static_cast<Eigen::Index>(i)] = previous_x_[idx[i]];
  }
  ++instance_;
}

double Program::lever() const {
  double lever = kShortestLever;
  for (const ForceBlock& force : forces_)
    lever = std::max(lever, (poses_[force.contact].toWorld(force.point) - moment_point_).norm());
  return lever;
}

double Program::forceScale() const {
  double scale = std::max({kSmallestForceScale, wrench_target_.head<3>().norm(), wrench_target_.tail<3>().norm() / lever()});
  for (const ContactModel& contact : contacts_) scale = std::max(scale, contact.minNormalForce());
  return scale;
}

bool Program::isConvex() const {
  if (!bilinear_.empty()) return false;
  for (const TermItem& item : terms_)
    if (!item.binding->isConvex()) return false;
  return true;
}

bool Program::hasContactExtras() const {
  for (const ContactModel& contact : contacts_)
    if (!contact.extras().variables.empty()) return true;
  return false;
}

Vector6d Program::wrenchOf(const VectorXd& x) const {
  Vector6d w = wrench_map_ * x;
  for (const BilinearEntry& e : bilinear_) w[e.row] += e.coefficient * x[e.i] * x[e.j];
  return w;
}

void Program::addWrenchJacobianTransposed(const VectorXd& x, const Vector6d& y, VectorXd& out) const {
  out.noalias() += wrench_map_.transpose() * y;
  for (const BilinearEntry& e : bilinear_) {
    out[e.i] += y[e.row] * e.coefficient * x[e.j];
    out[e.j] += y[e.row] * e.coefficient * x[e.i];
  }
}

bool Program::isQuadratic() const {
  for (const TermItem& item : terms_)
    if (!item.binding->isQuadratic()) return false;
  return true;
}

void Program::setWrench(const Wrench& wrench) {
  wrench_ = wrench;
  updateTarget();
  ++instance_;
}

void Program::setNormalForceLimit(int contact, double newton) noexcept {
  if (contact >= 0 && contact < static_cast<int>(contacts_.size()) && max_normal_row_[contact] >= 0)
    inequalities_[max_normal_row_[contact]].rhs = newton;
}

void Program::setPose(int contact, const Pose& pose) {
  poses_.at(contact) = pose;
  updateWrenchMap(contact);
  ++instance_;
}

bool Program::instanceIsValid() const {
  if (!wrench_.isFinite()) return false;
  for (const Pose& pose : poses_)
    if (!pose.isFinite() || !pose.isRotationValid(1e-6)) return false;
  return true;
}

void Program::updateWrenchMap(int c) {
  const Pose& pose = poses_[c];
  const ContactModel& contact = contacts_[c];
  for (int j = 0; j < contact.numForces(); ++j) {
    const int col = contact_offsets_[c] + 3 * j;
    const Vector3d lever = pose.toWorld(contact.forcePoints()[j]) - moment_point_;
    wrench_map_.block<3, 3>(0, col) = pose.rotation;
    wrench_map_.block<3, 3>(3, col) = skew(lever) * pose.rotation;
  }
  // Extras: a linear moment column each, and bilinear moments rotated to the world.
  const int first = contact_offsets_[c] + 3 * contact.numForces();
  const auto& extras = contact.extras();
  for (size_t k = 0; k < extras.variables.size(); ++k)
    wrench_map_.block<3, 1>(3, first + static_cast<int>(k)) = pose.rotation * extras.variables[k].moment_axis;
  int entry = 0;
  for (int d = 0; d < c; ++d) entry += 3 * static_cast<int>(contacts_[d].extras().bilinear.size());
  for (const ContactExtras::Bilinear& b : extras.bilinear) {
    const Vector3d world = pose.rotation * b.moment_axis;
    for (int k = 0; k < 3; ++k) bilinear_[entry++].coefficient = world[k];
  }
}

void Program::updateTarget() {
  wrench_target_.head<3>() = wrench_.force;
  wrench_target_.tail<3>() = wrench_.momentAbout(moment_point_);
}

Program::Workspace Program::makeWorkspace() const {
  Workspace ws;
  for (size_t k = 0; k < term_indices_.size(); ++k) {
    const auto n = static_cast<Eigen::Index>(term_indices_[k].size());
    ws.local_x.emplace_back(VectorXd::Zero(n));
    ws.local_gradient.emplace_back(VectorXd::Zero(n));
    try {
      ws.local_hessian.push_back(terms_[k].binding->makeHessian());
    } catch (const std::out_of_range& e) {
      throw std::invalid_argument("objective term '" + terms_[k].name + "': " + e.what());
    }
  }
  for (const TermItem& item : terms_) ws.terms.push_back(item.binding->makeWorkspace());
  return ws;
}

void Program::refreshWorkspace(Workspace& ws) const noexcept {
  if (ws.instance == instance_ || ws.terms.size() != terms_.size()) return;
  for (size_t k = 0; k < terms_.size(); ++k)
    if (ws.terms[k]) terms_[k].binding->updateWorkspace(TermInstance{*this, previous_local_[k]}, *ws.terms[k]);
  ws.instance = instance_;
}

bool Program::evalObjective(const VectorXd& x, Workspace& ws, double& value, VectorXd* gradient,
                            MatrixXd* hessian, bool term_hessians) const {
  value = 0;
  if (gradient) gradient->setZero();
  if (hessian) hessian->setZero();
  refreshWorkspace(ws);
  for (size_t k = 0; k < terms_.size(); ++k) {
    const std::vector<int>& idx = term_indices_[k];
    VectorXd& xl = ws.local_x[k];
    for (size_t i = 0; i < idx.size(); ++i) xl[i] = x[idx[i]];
    double term_value = 0;
    if (!terms_[k].binding->eval(xl, term_value, gradient ? &ws.local_gradient[k] : nullptr,
                                 hessian || term_hessians ? &ws.local_hessian[k] : nullptr,
                                 k < ws.terms.size() ? ws.terms[k].get() : nullptr))
      return false;
    const double w = terms_[k].weight;
    value += w * term_value;
    if (gradient)
      for (size_t i = 0; i < idx.size(); ++i) (*gradient)[idx[i]] += w * ws.local_gradient[k][i];
    if (hessian) {
      const TermHessian& local = ws.local_hessian[k];
      for (const TermHessian::Range& r : local.ranges())
        for (int j = 0; j < r.size; ++j)
          for (int i = 0; i < r.size; ++i)
            (*hessian)(idx[r.offset + i], idx[r.offset + j]) += w * local.data()[r.storage + j * r.size + i];
    }
  }
  return std::isfinite(value);
}

void Program::startAuxiliaries(VectorXd& x, Workspace& ws) const {
  for (size_t k = 0; k < terms_.size(); ++k) {
    const std::vector<int>& idx = term_indices_[k];
    VectorXd& xl = ws.local_x[k];
    for (size_t i = 0; i < idx.size(); ++i) xl[i] = x[idx[i]];
    terms_[k].binding->startAuxiliaries(xl);
    for (size_t i = 0; i < idx.size(); ++i)
      if (idx[i] >= num_force_variables_) x[idx[i]] = xl[i];
  }
}

}  // namespace forcedist
