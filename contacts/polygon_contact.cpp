#include "forcedist/contacts/builtins.hpp"
#include "polygon_params.hpp"

namespace forcedist::contacts {

ContactPlugin polygonPlugin() {
  ContactPlugin plugin;
  plugin.name = "polygon";
  plugin.doc = "flat convex polygon, one 3D force per vertex, each in its friction cone (or pyramid: friction_model)";
  plugin.params = polygonParams();
  plugin.build = [](const ContactCommon& common, const Params& params) {
    ConvexPolygon polygon = readPolygon(params);
    std::vector<Vector3d> points;
    for (const Vector2d& v : polygon.vertices()) points.emplace_back(v.x(), v.y(), 0.0);
    return ContactModel("polygon", common, std::move(points), std::move(polygon));
  };
  return plugin;
}

}  // namespace forcedist::contacts
