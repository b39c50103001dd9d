#pragma once
// The series loop every command runs (`solve`, `solve --jobs`, `compare`,
// `export`, the bench): row after row, the instance set on the stack and
// solved, an unreadable row handed on with its error and never the end of
// the run. Real-time per row once the stack is loaded: what `each` does is
// the caller's.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "forcedist/stack.hpp"
#include "forcedist/wrench_series.hpp"

namespace forcedist {

/// The rows of a series, whatever their origin; each sets one instance on a stack.
class RowSource {
 public:
  virtual ~RowSource() = default;
  /// Reads the next row; false at the end.
  virtual bool next() = 0;
  virtual double t() const = 0;
  /// The row's line in its file (1 is the header), for messages.
  virtual int line() const = 0;
  /// Why the row cannot be solved; empty when it can.
  virtual const std::string& error() const = 0;
  /// Sets the row's instance on `stack` (the row has no error).
  virtual void apply(Stack& stack) = 0;
  /// How much of the series has been read, 0 to 1 (0 when unknown).
  virtual double progress() const { return 0; }
};

/// A wrench series in memory (readWrenchSeries's rows, or rows a program made).
class WrenchRows final : public RowSource {
 public:
  explicit WrenchRows(std::vector<WrenchRow> rows) : rows_(std::move(rows)) {}
  /// Rows t = 0, 1, 2, … of the given wrenches.
  explicit WrenchRows(const std::vector<Wrench>& wrenches);
  bool next() override { return ++current_ < rows_.size(); }
  double t() const override { return rows_[current_].t; }
  int line() const override { return rows_[current_].line; }
  const std::string& error() const override { return rows_[current_].error; }
  void apply(Stack& stack) override { stack.program->setWrench(rows_[current_].wrench); }
  double progress() const override {
    return rows_.empty() ? 1.0 : static_cast<double>(current_ + 1) / static_cast<double>(rows_.size());
  }

 private:
  std::vector<WrenchRow> rows_;
  size_t current_ = static_cast<size_t>(-1);
};

/// What solveSeries hands on for each row.
struct SeriesRow {
  std::uint64_t index;       ///< 1 for the first row
  double t;
  int line;
  const std::string& error;  ///< non-empty: the row could not be read and was not solved
  Status status;             ///< invalid_input for such a row
  const Solution& solution;  ///< the row's answer (the previous row's for an unread row)
};

/// Solves every row of `rows` on `stack` (solveStackInstance, so switching,
/// policies and the previous answer behave as in every other command),
/// calling `each` after every row. `before_solve`, when given, is called with
/// each readable row's instance set and not yet solved.
void solveSeries(Stack& stack, RowSource& rows, Solution& solution, const std::function<void(const SeriesRow&)>& each,
                 const std::function<void()>& before_solve = {});

}  // namespace forcedist
