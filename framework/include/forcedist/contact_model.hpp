#pragma once
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "forcedist/polygon.hpp"
#include "forcedist/pose.hpp"

namespace forcedist {

/// What every contact type shares, read by the framework from the config.
struct ContactCommon {
  std::string name;
  Pose pose;                                  ///< contact frame in world; local z = contact normal
  double friction = 0.7;                      ///< Coulomb coefficient μ: ||(fx, fy)|| ≤ μ fz
  double min_normal_force = 0.0;              ///< N, bound on the contact's total normal force
  double max_normal_force = std::numeric_limits<double>::infinity();  ///< N
  std::optional<Vector3d> effort_point;       ///< m, local frame (e.g. the ankle centre)
};

/// Immutable description of one contact in the Contact Vertices form: a set of
/// force points in the local frame, each with one 3D force in the local frame
/// and its own exact friction cone. Contact plugins only decide the points
/// (and, for area contacts, the polygon).
class ContactModel {
 public:
  ContactModel(std::string type, ContactCommon common, std::vector<Vector3d> force_points,
               std::optional<ConvexPolygon> polygon = std::nullopt);

  const std::string& type() const { return type_; }
  const std::string& name() const { return common_.name; }
  const Pose& pose() const { return common_.pose; }
  double friction() const { return common_.friction; }
  double minNormalForce() const { return common_.min_normal_force; }
  double maxNormalForce() const { return common_.max_normal_force; }
  const std::optional<Vector3d>& effortPoint() const { return common_.effort_point; }
  int numForces() const { return static_cast<int>(points_.size()); }
  /// Force application points, local frame, m (polygon vertices lie at z = 0).
  const std::vector<Vector3d>& forcePoints() const { return points_; }
  /// The support polygon, or nullptr for a point-like contact.
  const ConvexPolygon* polygon() const { return polygon_ ? &*polygon_ : nullptr; }

 private:
  std::string type_;
  ContactCommon common_;
  std::vector<Vector3d> points_;
  std::optional<ConvexPolygon> polygon_;
};

}  // namespace forcedist
