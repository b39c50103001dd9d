#pragma once
// How a contact's forces are kept within Coulomb friction μ, per force in its
// contact frame (z the normal):
//   cone (default)  ||(fx, fy)|| ≤ μ fz, one second-order cone per force;
//   pyramid         k linear rows n_i · (fx, fy) ≤ c μ fz with the facet
//                   normals n_i = (cos 2πi/k, sin 2πi/k) (for k = 4 the rows
//                   are |fx|, |fy| ≤ c μ fz); inscribed in the cone (inner,
//                   c = cos(π/k): never more friction than μ) or circumscribed
//                   about it (outer, c = 1: never less).
// The pyramid is what QP-based distributors linearise the cone to; solvers
// take it as rows of G x ≤ h, not as a cone.
#include <string>

#include "forcedist/types.hpp"

namespace forcedist {

struct FrictionModel {
  enum class Kind { cone, pyramid };
  Kind kind = Kind::cone;
  int facets = 4;     ///< k ≥ 3 (pyramid only)
  bool inner = true;  ///< inscribed in the cone (pyramid only)

  bool isCone() const { return kind == Kind::cone; }
  /// c: how far a facet lies from the normal axis, per unit μ fz.
  double facetReach() const;
  /// How far the pyramid's edges lie from the normal axis, per unit μ fz
  /// (c / cos(π/k)); 1 for the cone.
  double edgeReach() const;
  /// n_i, unit, in the contact's x, y.
  Vector2d facetNormal(int i) const;
  /// inf of c · f over the admissible forces with fz = 1: c_z − μ ||c_xy||
  /// for the cone, c_z + min over the pyramid's edges of c_xy · e for a
  /// pyramid. Negative: the direction c can be made as cheap as wanted.
  double cheapestPerUnitNormal(const Vector3d& c, double mu) const;
  /// The admissible force with fz = 1 that attains it (c · g = the cheapest
  /// cost): a supergradient of cheapestPerUnitNormal in c, which the shared
  /// certificate search follows. For c_xy = 0 on the cone, any edge.
  Vector3d cheapestUnitForce(const Vector3d& c, double mu) const;
  /// How far f lies outside the model (N; ≤ 0 inside): ||f_xy|| − μ fz for
  /// the cone, max_i n_i · f_xy − c μ fz for a pyramid.
  double violation(const Vector3d& f, double mu) const;
  /// "cone", "pyramid4_inner", "pyramid8_outer": as solutions record it.
  std::string name() const;
};

}  // namespace forcedist
