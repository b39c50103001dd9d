#include "forcedist/series_run.hpp"

namespace forcedist {

WrenchRows::WrenchRows(const std::vector<Wrench>& wrenches) {
  for (size_t k = 0; k < wrenches.size(); ++k) {
    WrenchRow row;
    row.t = static_cast<double>(k);
    row.line = static_cast<int>(k) + 2;  // as if under a header
    row.wrench = wrenches[k];
    rows_.push_back(std::move(row));
  }
}

void solveSeries(Stack& stack, RowSource& rows, Solution& solution, const std::function<void(const SeriesRow&)>& each,
                 const std::function<void()>& before_solve) {
  for (std::uint64_t index = 1; rows.next(); ++index) {
    const double t = rows.t();
    const std::string& error = rows.error();
    if (!error.empty()) {
      each(SeriesRow{index, t, rows.line(), error, Status::invalid_input, solution});
      continue;
    }
    rows.apply(stack);
    if (before_solve) before_solve();
    const Status status = solveStackInstance(stack, t, solution);
    each(SeriesRow{index, t, rows.line(), error, status, solution});
  }
}

}  // namespace forcedist
