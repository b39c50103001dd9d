#pragma once
#include <string>
#include <vector>

#include "forcedist/types.hpp"

namespace forcedist {

/// A strictly convex polygon in a contact's local x, y plane (m), vertices CCW.
/// The most vertices a polygon may have. Each vertex carries a force, and a
/// contact's forces are coupled in dense blocks (its ankle effort, margins,
/// the solvers' factorisations): memory grows with the square of the count
/// and time with its cube. A foot needs 4–16; an outline taken from a mesh
/// is its convex hull, simplified.
constexpr int kMaxPolygonVertices = 256;

class ConvexPolygon {
 public:
  /// Throws std::invalid_argument naming the offending vertex when the list has
  /// fewer than 3 vertices or more than kMaxPolygonVertices, repeats one, is
  /// clockwise, or is not convex.
  explicit ConvexPolygon(std::vector<Vector2d> vertices);

  /// An axis-aligned rectangle of `size` (length along x, width along y) centred at `center`.
  static ConvexPolygon rectangle(const Vector2d& size, const Vector2d& center);

  const std::vector<Vector2d>& vertices() const { return vertices_; }
  int size() const { return static_cast<int>(vertices_.size()); }
  /// Signed distance from `point` to the nearest edge line, m: positive inside.
  double signedDistance(const Vector2d& point) const;
  bool contains(const Vector2d& point, double tolerance = 0.0) const {
    return signedDistance(point) >= -tolerance;
  }
  double area() const;

 private:
  std::vector<Vector2d> vertices_;
};

}  // namespace forcedist
