#include "forcedist/contacts/builtins.hpp"
#include "forcedist/error.hpp"

namespace forcedist::contacts {

ContactPlugin polygonPlugin() {
  ContactPlugin plugin;
  plugin.name = "polygon";
  plugin.doc = "flat convex polygon, one 3D force per vertex, each in its exact friction cone";
  plugin.params = {
      optionalParam("vertices", ParamType::vec2_list,
                    "polygon vertices in local x, y (m), counter-clockwise, convex"),
      optionalParam("rectangle", ParamType::vec2,
                    "shorthand for vertices: [length along x, width along y], m"),
      [] {
        ParamSpec center = optionalParam("rectangle_center", ParamType::vec2,
                                         "centre of `rectangle` in local x, y, m");
        center.default_value = Vector2d(Vector2d::Zero());
        return center;
      }(),
  };
  plugin.build = [](const ContactCommon& common, const Params& params) {
    const bool has_vertices = params.has("vertices");
    const bool has_rectangle = params.has("rectangle");
    if (has_vertices == has_rectangle)
      throw ParamError(has_vertices ? "rectangle" : "vertices",
                       "give exactly one of `vertices` and `rectangle`");
    const auto make = [&]() {
      try {
        return has_rectangle ? ConvexPolygon::rectangle(params.vec2("rectangle"),
                                                        params.vec2("rectangle_center"))
                             : ConvexPolygon(params.vec2List("vertices"));
      } catch (const std::invalid_argument& e) {
        throw ParamError(has_rectangle ? "rectangle" : "vertices", e.what());
      }
    };
    ConvexPolygon polygon = make();
    std::vector<Vector3d> points;
    for (const Vector2d& v : polygon.vertices()) points.emplace_back(v.x(), v.y(), 0.0);
    return ContactModel("polygon", common, std::move(points), std::move(polygon));
  };
  return plugin;
}

}  // namespace forcedist::contacts
