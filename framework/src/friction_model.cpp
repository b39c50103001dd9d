#include "forcedist/friction_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace forcedist {

double FrictionModel::facetReach() const {
  if (isCone()) return 1.0;
  return inner ? std::cos(M_PI / facets) : 1.0;
}

double FrictionModel::edgeReach() const {
  if (isCone()) return 1.0;
  return facetReach() / std::cos(M_PI / facets);
}

Vector2d FrictionModel::facetNormal(int i) const {
  const double angle = 2 * M_PI * i / facets;
  return Vector2d(std::cos(angle), std::sin(angle));
}

double FrictionModel::cheapestPerUnitNormal(const Vector3d& c, double mu) const {
  if (isCone()) return c.z() - mu * c.head<2>().norm();
  // The pyramid's cross-section at fz = 1 is a regular k-gon whose corners
  // (its edges) sit between consecutive facet normals, at radius edgeReach μ.
  double cheapest = std::numeric_limits<double>::infinity();
  const double radius = edgeReach() * mu;
  for (int i = 0; i < facets; ++i) {
    const double angle = 2 * M_PI * (i + 0.5) / facets;
    cheapest = std::min(cheapest, radius * (c.x() * std::cos(angle) + c.y() * std::sin(angle)));
  }
  return c.z() + cheapest;
}

Vector3d FrictionModel::cheapestUnitForce(const Vector3d& c, double mu) const {
  if (isCone()) {
    const double r = c.head<2>().norm();
    if (!(r > 0)) return Vector3d(-mu, 0, 1);
    return Vector3d(-mu * c.x() / r, -mu * c.y() / r, 1);
  }
  const double radius = edgeReach() * mu;
  double cheapest = std::numeric_limits<double>::infinity();
  Vector3d edge(0, 0, 1);
  for (int i = 0; i < facets; ++i) {
    const double angle = 2 * M_PI * (i + 0.5) / facets;
    const Vector3d e(radius * std::cos(angle), radius * std::sin(angle), 1);
    const double cost = c.head<2>().dot(e.head<2>());
    if (cost < cheapest) {
      cheapest = cost;
      edge = e;
    }
  }
  return edge;
}

double FrictionModel::violation(const Vector3d& f, double mu) const {
  if (isCone()) return f.head<2>().norm() - mu * f.z();
  double worst = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < facets; ++i) worst = std::max(worst, facetNormal(i).dot(f.head<2>()));
  return worst - facetReach() * mu * f.z();
}

std::string FrictionModel::name() const {
  if (isCone()) return "cone";
  return "pyramid" + std::to_string(facets) + (inner ? "_inner" : "_outer");
}

}  // namespace forcedist
