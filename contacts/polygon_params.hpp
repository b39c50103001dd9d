#pragma once
// The polygon parameters shared by area contacts (`polygon`, `surface`):
// `vertices`, or the `rectangle` / `rectangle_center` shorthand.
#include <vector>

#include "forcedist/error.hpp"
#include "forcedist/params.hpp"
#include "forcedist/polygon.hpp"

namespace forcedist::contacts {

inline std::vector<ParamSpec> polygonParams() {
  ParamSpec center = optionalParam("rectangle_center", ParamType::vec2, "centre of `rectangle` in local x, y, m");
  center.default_value = Vector2d(Vector2d::Zero());
  return {
      optionalParam("vertices", ParamType::vec2_list, "polygon vertices in local x, y (m), counter-clockwise, convex"),
      optionalParam("rectangle", ParamType::vec2, "shorthand for vertices: [length along x, width along y], m"),
      center,
  };
}

/// The polygon the parameters describe; ParamError naming the field otherwise.
inline ConvexPolygon readPolygon(const Params& params) {
  const bool has_vertices = params.has("vertices");
  const bool has_rectangle = params.has("rectangle");
  if (has_vertices == has_rectangle)
    throw ParamError(has_vertices ? "rectangle" : "vertices", "give exactly one of `vertices` and `rectangle`");
  try {
    return has_rectangle ? ConvexPolygon::rectangle(params.vec2("rectangle"), params.vec2("rectangle_center"))
                         : ConvexPolygon(params.vec2List("vertices"));
  } catch (const std::invalid_argument& e) {
    throw ParamError(has_rectangle ? "rectangle" : "vertices", e.what());
  }
}

}  // namespace forcedist::contacts
