#include "forcedist/polygon.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace forcedist {
namespace {

double cross2(const Vector2d& a, const Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

std::string vertexText(int i, const Vector2d& v) {
  return "vertex " + std::to_string(i + 1) + " [" + std::to_string(v.x()) + ", " +
         std::to_string(v.y()) + "]";
}

}  // namespace

ConvexPolygon::ConvexPolygon(std::vector<Vector2d> vertices) : vertices_(std::move(vertices)) {
  const int n = size();
  if (n < 3)
    throw std::invalid_argument("a polygon needs at least 3 vertices, got " + std::to_string(n));
  if (n > kMaxPolygonVertices)
    throw std::invalid_argument("a polygon may have at most " + std::to_string(kMaxPolygonVertices) + " vertices, got " +
                                std::to_string(n) +
                                " (each carries a force, coupled densely within the contact: memory grows with the "
                                "square of the count); approximate the outline with fewer");
  double scale = 0;
  for (int i = 0; i < n; ++i) {
    if (!vertices_[i].allFinite()) throw std::invalid_argument(vertexText(i, vertices_[i]) + " is not finite");
    scale = std::max(scale, vertices_[i].cwiseAbs().maxCoeff());
  }
  const double tiny = 1e-12 * std::max(scale, 1e-3);
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if ((vertices_[i] - vertices_[j]).norm() <= tiny)
        throw std::invalid_argument(vertexText(j, vertices_[j]) + " repeats " +
                                    vertexText(i, vertices_[i]));
  if (area() <= 0)
    throw std::invalid_argument("vertices are clockwise (or collinear); list them counter-clockwise");
  // Strict convexity: every turn is a left turn, and the boundary winds once.
  double winding = 0;
  for (int i = 0; i < n; ++i) {
    const Vector2d& a = vertices_[i];
    const Vector2d& b = vertices_[(i + 1) % n];
    const Vector2d& c = vertices_[(i + 2) % n];
    const double turn = cross2(b - a, c - b);
    if (turn <= tiny * scale)
      throw std::invalid_argument("polygon is not convex at " + vertexText((i + 1) % n, b) +
                                  " (the boundary turns clockwise or goes straight there)");
    winding += std::atan2(turn, (b - a).dot(c - b));
  }
  if (std::abs(winding - 2 * M_PI) > 1e-6)
    throw std::invalid_argument("polygon boundary crosses itself (it winds " +
                                std::to_string(winding / (2 * M_PI)) + " times)");
}

ConvexPolygon ConvexPolygon::rectangle(const Vector2d& size, const Vector2d& center) {
  if (!(size.x() > 0 && size.y() > 0))
    throw std::invalid_argument("rectangle size must be positive, got [" + std::to_string(size.x()) +
                                ", " + std::to_string(size.y()) + "]");
  const Vector2d h = size / 2;
  return ConvexPolygon({center + Vector2d(h.x(), h.y()), center + Vector2d(-h.x(), h.y()),
                        center + Vector2d(-h.x(), -h.y()), center + Vector2d(h.x(), -h.y())});
}

double ConvexPolygon::signedDistance(const Vector2d& p) const {
  double best = std::numeric_limits<double>::infinity();
  const int n = size();
  for (int i = 0; i < n; ++i) {
    const Vector2d& a = vertices_[i];
    const Vector2d edge = vertices_[(i + 1) % n] - a;
    // CCW order: the interior is to the left of every edge.
    best = std::min(best, cross2(edge, p - a) / edge.norm());
  }
  return best;
}

double ConvexPolygon::area() const {
  double twice = 0;
  const int n = size();
  for (int i = 0; i < n; ++i) twice += cross2(vertices_[i], vertices_[(i + 1) % n]);
  return twice / 2;
}

}  // namespace forcedist
