#include "forcedist/contact_model.hpp"

#include <stdexcept>

namespace forcedist {

ContactModel::ContactModel(std::string type, ContactCommon common,
                           std::vector<Vector3d> force_points,
                           std::optional<ConvexPolygon> polygon)
    : type_(std::move(type)),
      common_(std::move(common)),
      points_(std::move(force_points)),
      polygon_(std::move(polygon)) {
  if (points_.empty()) throw std::invalid_argument("a contact needs at least one force point");
  if (!(common_.friction > 0)) throw std::invalid_argument("friction must be positive");
  if (common_.min_normal_force < 0) throw std::invalid_argument("min_normal_force must be ≥ 0");
  if (!(common_.max_normal_force >= common_.min_normal_force))
    throw std::invalid_argument("max_normal_force must be ≥ min_normal_force");
}

}  // namespace forcedist
