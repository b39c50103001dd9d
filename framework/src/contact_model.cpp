#include "forcedist/contact_model.hpp"

#include <stdexcept>

namespace forcedist {

ContactModel::ContactModel(std::string type, ContactCommon common,
                           std::vector<Vector3d> force_points,
                           std::optional<ConvexPolygon> polygon, ContactExtras extras)
    : type_(std::move(type)),
      common_(std::move(common)),
      points_(std::move(force_points)),
      polygon_(std::move(polygon)),
      extras_(std::move(extras)) {
  if (points_.empty()) throw std::invalid_argument("a contact needs at least one force point");
  if (!(common_.friction > 0)) throw std::invalid_argument("friction must be positive");
  if (common_.min_normal_force < 0) throw std::invalid_argument("min_normal_force must be ≥ 0");
  if (!(common_.max_normal_force >= common_.min_normal_force))
    throw std::invalid_argument("max_normal_force must be ≥ min_normal_force");
  const int n = numVariables();
  auto local = [n](int i) { return i >= 0 && i < n; };
  for (const ContactExtras::Bilinear& b : extras_.bilinear)
    if (!local(b.a) || !local(b.b)) throw std::invalid_argument("a bilinear moment uses an undeclared variable");
  for (const ContactExtras::Row& row : extras_.rows) {
    if (row.indices.size() != row.coefficients.size())
      throw std::invalid_argument("contact row '" + row.what + "': indices and coefficients differ in size");
    for (int i : row.indices)
      if (!local(i)) throw std::invalid_argument("contact row '" + row.what + "' uses an undeclared variable");
  }
  // A variable CoP belongs to one force and lives among the extras.
  if (const ContactExtras::CopVariables* cop = copVariables()) {
    const int first_extra = 3 * numForces();
    for (int i : {cop->x, cop->y, cop->normal_moment})
      if (!local(i) || i < first_extra) throw std::invalid_argument("a variable CoP must be among the contact's extras");
    if (numForces() != 1 || !polygon_) throw std::invalid_argument("a variable CoP needs one force and a polygon");
  }
}

ContactModel ContactModel::withNormalForceBounds(double min_normal_force, double max_normal_force) const {
  ContactCommon common = common_;
  common.min_normal_force = min_normal_force;
  common.max_normal_force = max_normal_force;
  return ContactModel(type_, std::move(common), points_, polygon_, extras_);
}

}  // namespace forcedist
