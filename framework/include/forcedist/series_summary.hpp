#pragma once
// What a solved series amounts to, per contact: how far the CoPs stayed from
// the polygon edges and what ankle effort they cost (paper fig. 9's table).
#include <string>
#include <vector>

#include "forcedist/solution.hpp"

namespace forcedist {

struct ContactSummary {
  int rows = 0;                 ///< feasible rows where the contact carried load
  double mean_margin = 0;       ///< mean CoP margin, m (polygons; NaN otherwise)
  double min_margin = 0;        ///< smallest CoP margin, m
  double mean_effort = 0;       ///< mean ||moment about the effort point||², N²m² (NaN without one)
};

class SeriesSummary {
 public:
  explicit SeriesSummary(const Program& program);
  /// Counts a solved row; rows with an infeasible status only count as such.
  void add(const Solution& solution);
  int rows() const { return rows_; }
  int feasibleRows() const { return feasible_; }
  /// Per contact, in the program's order.
  std::vector<ContactSummary> contacts() const;
  /// Σ over contacts of the mean ankle effort (the ankle_effort term per row, averaged).
  double meanTotalEffort() const;

 private:
  const Program& program_;
  int rows_ = 0, feasible_ = 0;
  struct Sums {
    int loaded = 0, effort_rows = 0;
    double margin = 0, min_margin = 0, effort = 0;
  };
  std::vector<Sums> sums_;
};

/// ||Σ_j (p_j − a) × f_j||² of one contact's result about its effort point a.
double ankleEffort(const ContactModel& contact, const ContactResult& result);

/// Double support's ankles in the horizontal plane (world x, y of the two
/// contacts' effort points, paper §3.5); false unless the program has exactly
/// two contacts and both have one. Allocation-free.
bool groundAnkles(const Program& program, Vector2d& first, Vector2d& second);

}  // namespace forcedist
