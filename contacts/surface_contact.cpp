// The Foot CoPs form (paper §3): one force at a variable CoP c = (x, y, 0) of
// the sole plane plus a normal moment n_z there (eq. 4). Its moment about the
// contact origin, c × f + n_z ẑ, is bilinear (eq. 6): the program is not convex.
#include "forcedist/contacts/builtins.hpp"
#include "polygon_params.hpp"

namespace forcedist::contacts {
namespace {

// Local variables: [fx fy fz | cop_x cop_y normal_moment].
constexpr int kFx = 0, kFy = 1, kFz = 2, kCopX = 3, kCopY = 4, kNormalMoment = 5;

ContactExtras surfaceExtras(const ConvexPolygon& polygon, double torsional_friction) {
  Vector2d centroid = Vector2d::Zero();
  for (const Vector2d& v : polygon.vertices()) centroid += v;
  centroid /= polygon.size();

  ContactExtras extras;
  extras.variables = {
      {"cop_x", Vector3d::Zero(), true, centroid.x()},
      {"cop_y", Vector3d::Zero(), true, centroid.y()},
      {"normal_moment", Vector3d::UnitZ(), false, 0.0},
  };
  // c × f = cop_x (0, −fz, fy) + cop_y (fz, 0, −fx)
  extras.bilinear = {
      {kCopX, kFz, Vector3d(0, -1, 0)},
      {kCopX, kFy, Vector3d(0, 0, 1)},
      {kCopY, kFz, Vector3d(1, 0, 0)},
      {kCopY, kFx, Vector3d(0, 0, -1)},
  };
  extras.cop = ContactExtras::CopVariables{kCopX, kCopY, kNormalMoment};
  // CoP inside the polygon (eq. 10): per CCW edge, outward normal · (c − v_k) ≤ 0.
  const auto& v = polygon.vertices();
  for (int k = 0; k < polygon.size(); ++k) {
    const Vector2d edge = v[(k + 1) % polygon.size()] - v[k];
    const Vector2d normal = Vector2d(edge.y(), -edge.x()).normalized();
    extras.rows.push_back({{kCopX, kCopY}, {normal.x(), normal.y()}, normal.dot(v[k]),
                           "cop_edge_" + std::to_string(k)});
  }
  // Torsional friction (eq. 8): |n_z| ≤ μ_n fz.
  extras.rows.push_back({{kNormalMoment, kFz}, {1.0, -torsional_friction}, 0.0, "torsion_upper"});
  extras.rows.push_back({{kNormalMoment, kFz}, {-1.0, -torsional_friction}, 0.0, "torsion_lower"});
  return extras;
}

}  // namespace

ContactPlugin surfacePlugin() {
  ContactPlugin plugin;
  plugin.name = "surface";
  plugin.doc = "Foot CoPs form (paper §3): one force at a variable CoP inside the polygon plus a normal "
               "moment; non-convex, for NLP solvers (ipopt) and the analytic solution";
  plugin.params = polygonParams();
  plugin.params.push_back(nonNegativeNumber(
      "torsional_friction", 0.02, "μ_n (m): |normal moment at the CoP| ≤ μ_n × normal force (paper eq. 8)"));
  plugin.build = [](const ContactCommon& common, const Params& params) {
    ConvexPolygon polygon = readPolygon(params);
    ContactExtras extras = surfaceExtras(polygon, params.number("torsional_friction"));
    return ContactModel("surface", common, {Vector3d::Zero()}, std::move(polygon), std::move(extras));
  };
  return plugin;
}

}  // namespace forcedist::contacts
