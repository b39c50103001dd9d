#pragma once
#include <string>
#include <vector>

#include "forcedist/program.hpp"

namespace forcedist::cli {

/// What the plot needs of a solved series, per row and contact.
struct SeriesTrace {
  std::vector<double> t;
  std::vector<std::vector<Vector2d>> cop;        ///< [contact][row], local x, y, m (NaN: none)
  std::vector<std::vector<double>> normal_force; ///< [contact][row], N (NaN: not solved)
};

/// An SVG with one panel per polygon contact (outline, effort point, CoP trace,
/// like the paper's figures 5, 7, 9) and a panel of normal forces over time.
std::string copPlotSvg(const Program& program, const SeriesTrace& trace, const std::string& title);

/// One stack's CoP traces in world coordinates, for a side-by-side comparison.
struct ComparisonPanel {
  std::string title;
  const Program* program = nullptr;
  std::vector<std::vector<Vector3d>> cop_world;  ///< [contact][point], world, m
};

/// The paper's figure 9: one top view per stack (every polygon in the world,
/// its effort point and CoP trace), all at the same scale, with `table`
/// (Markdown) printed underneath.
std::string comparisonSvg(const std::vector<ComparisonPanel>& panels, const std::string& table,
                          const std::string& title);

}  // namespace forcedist::cli
