#pragma once
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "forcedist/friction_model.hpp"
#include "forcedist/polygon.hpp"
#include "forcedist/pose.hpp"

namespace forcedist {

/// What every contact type shares, read by the framework from the config.
struct ContactCommon {
  std::string name;
  Pose pose;                                  ///< contact frame in world; local z = contact normal
  double friction = 0.7;                      ///< Coulomb coefficient μ: ||(fx, fy)|| ≤ μ fz
  FrictionModel friction_model;               ///< the exact cone, or a pyramid of linear rows
  double min_normal_force = 0.0;              ///< N, bound on the contact's total normal force
  double max_normal_force = std::numeric_limits<double>::infinity();  ///< N
  std::optional<Vector3d> effort_point;       ///< m, local frame (e.g. the ankle centre)
  /// Contact switching (ContactSwitching): the contact may be made and broken
  /// per instance; `ramp_time` s bring its normal force in and out gradually;
  /// `active` is its state before the first instance.
  bool switchable = false;
  double ramp_time = 0;
  bool active = true;
  /// A point contact whose force is imposed per instance (a hand pushing with
  /// a force the controller chose): not optimised, subtracted from the target.
  bool managed = false;
};

/// Variables a contact adds after its forces (the Foot CoPs form's CoP and
/// normal moment, paper eq. 4), and how they enter the contact's local moment:
///   moment = Σ_j p_j × f_j + Σ_k axis_k v_k + Σ_b axis_b v_a v_c
/// with v the contact's local variables [forces | extras]. The bilinear part
/// makes wrench balance non-linear (paper eq. 6): only NLP solvers take it.
struct ContactExtras {
  struct Variable {
    std::string name;
    Vector3d moment_axis = Vector3d::Zero();  ///< linear moment per unit of this variable
    bool is_length = false;  ///< metres (a position), not a force or moment: solvers do not scale it
    double start = 0;        ///< a cold-start value inside the contact's constraints
  };
  struct Bilinear {
    int a = 0, b = 0;         ///< local variable indices
    Vector3d moment_axis;     ///< moment per unit of v_a · v_b, local frame
  };
  /// Σ coefficients · v[indices] ≤ rhs over local variables (e.g. CoP inside the polygon).
  struct Row {
    std::vector<int> indices;
    std::vector<double> coefficients;
    double rhs = 0;
    std::string what;  ///< for messages: "<contact>.<what>"
  };
  /// Where a contact whose CoP is a variable keeps it (the Foot CoPs form:
  /// one force at the CoP, then cop_x, cop_y and the normal moment there):
  /// local indices, as in ContactModel::localWrench's v.
  struct CopVariables {
    int x = 0, y = 0, normal_moment = 0;
  };
  std::vector<Variable> variables;
  std::vector<Bilinear> bilinear;
  std::vector<Row> rows;
  std::optional<CopVariables> cop;  ///< set by contacts whose CoP is a variable
};

/// Immutable description of one contact: a set of force points in the local
/// frame, each with one 3D force in the local frame within its own friction
/// cone or pyramid (FrictionModel), plus optional extra variables (ContactExtras). Contact plugins only
/// decide the points, the extras and, for area contacts, the polygon.
class ContactModel {
 public:
  ContactModel(std::string type, ContactCommon common, std::vector<Vector3d> force_points,
               std::optional<ConvexPolygon> polygon = std::nullopt, ContactExtras extras = {});

  const std::string& type() const { return type_; }
  const ContactCommon& common() const { return common_; }
  /// The same contact with other bounds on its total normal force (N).
  ContactModel withNormalForceBounds(double min_normal_force, double max_normal_force) const;
  const std::string& name() const { return common_.name; }
  const Pose& pose() const { return common_.pose; }
  double friction() const { return common_.friction; }
  const FrictionModel& frictionModel() const { return common_.friction_model; }
  double minNormalForce() const { return common_.min_normal_force; }
  double maxNormalForce() const { return common_.max_normal_force; }
  const std::optional<Vector3d>& effortPoint() const { return common_.effort_point; }
  int numForces() const { return static_cast<int>(points_.size()); }
  /// Force application points, local frame, m (polygon vertices lie at z = 0).
  const std::vector<Vector3d>& forcePoints() const { return points_; }
  /// The support polygon, or nullptr for a point-like contact.
  const ConvexPolygon* polygon() const { return polygon_ ? &*polygon_ : nullptr; }
  const ContactExtras& extras() const { return extras_; }

  // What the contact is, for terms and solvers that take only some contacts
  // (they ask these, never the type's name).
  /// Its forces sit at fixed points of its polygon and it has no other
  /// variables (a polygon contact's vertex forces).
  bool hasVertexForces() const { return polygon_.has_value() && extras_.variables.empty(); }
  /// Its moment is linear in its variables (no bilinear part): the wrench
  /// rows stay linear, as convex solvers need.
  bool momentIsLinear() const { return extras_.bilinear.empty(); }
  /// Where its CoP is among its variables, or nullptr when the CoP follows
  /// from fixed force points (ContactExtras::cop).
  const ContactExtras::CopVariables* copVariables() const { return extras_.cop ? &*extras_.cop : nullptr; }
  /// Local variables: 3 per force point, then the extras.
  int numVariables() const { return 3 * numForces() + static_cast<int>(extras_.variables.size()); }
  /// Net force and moment about the origin of local variables v (local frame).
  template <class Vec>
  void localWrench(const Vec& v, Vector3d& force, Vector3d& moment) const {
    force.setZero();
    moment.setZero();
    for (int j = 0; j < numForces(); ++j) {
      const Vector3d f(v[3 * j], v[3 * j + 1], v[3 * j + 2]);
      force += f;
      moment += points_[j].cross(f);
    }
    const int first = 3 * numForces();
    for (size_t k = 0; k < extras_.variables.size(); ++k)
      moment += extras_.variables[k].moment_axis * v[first + static_cast<int>(k)];
    for (const ContactExtras::Bilinear& b : extras_.bilinear) moment += b.moment_axis * (v[b.a] * v[b.b]);
  }

 private:
  std::string type_;
  ContactCommon common_;
  std::vector<Vector3d> points_;
  std::optional<ConvexPolygon> polygon_;
  ContactExtras extras_;
};

}  // namespace forcedist
