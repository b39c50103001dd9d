#pragma once
// The polygon parameters shared by area contacts (`polygon`, `surface`):
// `vertices`, or the `rectangle` / `rectangle_center` shorthand.
#include <vector>

#include "forcedist/error.hpp"
#include "forcedist/params.hpp"
#include "forcedist/polygon.hpp"

namespace forcedist::contacts {

inline std::vector<ParamSpec> polygonParams() {
  return {
      optionalParam("vertices", ParamType::vec2_list, "polygon vertices in local x, y (m), counter-clockwise, convex"),
      optionalParam("rectangle", ParamType::vec2, "shorthand for vertices: [length along x, width along y], m"),
      optionalParam("rectangle_center", ParamType::vec2, "centre of `rectangle` in local x, y, m (default [0, 0])"),
  };
}

/// The polygon the parameters describe; ParamError naming the field otherwise.
inline ConvexPolygon readPolygon(const Params& params) {
  const bool has_vertices = params.has("vertices");
  const bool has_rectangle = params.has("rectangle");
  if (has_vertices == has_rectangle)
    throw ParamError(has_vertices ? "rectangle" : "vertices", "give exactly one of `vertices` and `rectangle`");
  // A parameter that would do nothing is refused, not ignored.
  if (has_vertices && params.has("rectangle_center"))
    throw ParamError("rectangle_center", "only with `rectangle`: `vertices` are already where they are");
  try {
    const Vector2d center = params.has("rectangle_center") ? params.vec2("rectangle_center") : Vector2d::Zero();
    return has_rectangle ? ConvexPolygon::rectangle(params.vec2("rectangle"), center)
                         : ConvexPolygon(params.vec2List("vertices"));
  } catch (const std::invalid_argument& e) {
    throw ParamError(has_rectangle ? "rectangle" : "vertices", e.what());
  }
}

}  // namespace forcedist::contacts
