#include "forcedist/term_hessian.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace forcedist {

TermHessian::TermHessian(int local_size, const Pattern& pattern) : local_size_(local_size) {
  // Each entry (a, b) asks that [min, max] lie in one block; overlapping runs merge.
  std::vector<std::pair<int, int>> runs;
  runs.reserve(pattern.size());
  for (const auto& [a, b] : pattern) {
    if (a < 0 || b < 0 || a >= local_size || b >= local_size)
      throw std::out_of_range("Hessian entry (" + std::to_string(a) + ", " + std::to_string(b) +
                              ") outside the term's " + std::to_string(local_size) + " variables");
    runs.emplace_back(std::min(a, b), std::max(a, b));
  }
  std::sort(runs.begin(), runs.end());
  block_of_.assign(static_cast<size_t>(std::max(local_size, 0)), -1);
  for (size_t r = 0; r < runs.size();) {
    const int first = runs[r].first;
    int last = runs[r].second;
    for (++r; r < runs.size() && runs[r].first <= last; ++r) last = std::max(last, runs[r].second);
    Range range{first, last - first + 1, storage_size_};
    storage_size_ += range.size * range.size;
    for (int i = first; i <= last; ++i) block_of_[static_cast<size_t>(i)] = static_cast<int>(ranges_.size());
    ranges_.push_back(range);
  }
  scratch_size_ = kLargestFixedView;  // (a dynamic view outside the blocks is clipped to it)
  data_.assign(static_cast<size_t>(storage_size_) + static_cast<size_t>(scratch_size_ * scratch_size_), 0.0);
}

int TermHessian::storageIndex(int i, int j) const {
  if (i < 0 || j < 0 || i >= local_size_ || j >= local_size_) return -1;
  const int b = block_of_[static_cast<size_t>(i)];
  if (b < 0 || b != block_of_[static_cast<size_t>(j)]) return -1;
  const Range& r = ranges_[static_cast<size_t>(b)];
  return r.storage + (j - r.offset) * r.size + (i - r.offset);
}

TermHessian::Corner TermHessian::locate(int row, int col, int rows, int cols) {
  if (rows <= 0 || cols <= 0) return {data_.data(), 1, false};  // an empty view writes nothing
  const int first = storageIndex(row, col), last = storageIndex(row + rows - 1, col + cols - 1);
  if (first >= 0 && last >= 0 && blockOf(row) == blockOf(row + rows - 1))
    return {data_.data() + first, ranges_[static_cast<size_t>(blockOf(row))].size, false};
  wrote_outside_ = true;
  return {data_.data() + storage_size_, scratch_size_, true};
}

double& TermHessian::operator()(int i, int j) { return *locate(i, j, 1, 1).entry; }

double TermHessian::coeff(int i, int j) const {
  const int k = storageIndex(i, j);
  return k < 0 ? 0.0 : data_[static_cast<size_t>(k)];
}

TermHessian::View TermHessian::block(int row, int col, int rows, int cols) {
  const Corner at = locate(row, col, rows, cols);
  if (at.outside) {  // the scratch area: as much of the view as fits
    rows = std::min(rows, scratch_size_);
    cols = std::min(cols, scratch_size_);
  }
  return View(at.entry, std::max(rows, 0), std::max(cols, 0), Eigen::OuterStride<>(at.stride));
}

void TermHessian::setZero() { setConstant(0.0); }

void TermHessian::setConstant(double v) {
  std::fill(data_.begin(), data_.begin() + storage_size_, v);
  wrote_outside_ = false;
}

bool TermHessian::allFinite() const {
  return std::all_of(data_.begin(), data_.begin() + storage_size_, [](double v) { return std::isfinite(v); });
}

MatrixXd TermHessian::toDense() const {
  MatrixXd H = MatrixXd::Zero(local_size_, local_size_);
  for (const Range& r : ranges_)
    H.block(r.offset, r.offset, r.size, r.size) =
        Eigen::Map<const MatrixXd>(data_.data() + r.storage, r.size, r.size);
  return H;
}

}  // namespace forcedist
