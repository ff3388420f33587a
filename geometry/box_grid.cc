#include "geometry/box_grid.h"

namespace f2s {

BoxGrid::BoxGrid(const std::vector<std::pair<Vec2, Vec2>>& boxes) {
  if (boxes.empty()) return;
  Vec2 lo = boxes[0].first, hi = boxes[0].second;
  for (const auto& [l, h] : boxes) {
    lo = lo.cwiseMin(l);
    hi = hi.cwiseMax(h);
  }
  origin_ = lo;
  const Vec2 size = (hi - lo).cwiseMax(Vec2(1e-6, 1e-6));
  if (!std::isfinite(size.x()) || !std::isfinite(size.y())) {
    // Coordinates no cell size divides: one cell holding every box, which
    // every query visits (the full scan).
    single_ = true;
    nx_ = nz_ = 1;
    ranges_.assign(boxes.size(), Range{0, 0, 0, 0});
    offsets_ = {0, int(boxes.size())};
    entries_.resize(boxes.size());
    for (size_t i = 0; i < boxes.size(); ++i) entries_[i] = int(i);
    return;
  }
  cell_ = std::max(0.3, std::sqrt(size.x() * size.y() / (2.0 * double(boxes.size()))));
  // A few items far apart in a huge floor: keep the grid small.
  while ((size.x() / cell_ + 1) * (size.y() / cell_ + 1) > 65536) cell_ *= 2;
  nx_ = int(std::floor(size.x() / cell_)) + 1;
  nz_ = int(std::floor(size.y() / cell_)) + 1;
  ranges_.reserve(boxes.size());
  std::vector<int> count(size_t(nx_) * size_t(nz_) + 1, 0);
  for (const auto& [l, h] : boxes) {
    ranges_.push_back({Column(l.x()), Column(h.x()), Row(l.y()), Row(h.y())});
    const Range& r = ranges_.back();
    for (int a = r.a0; a <= r.a1; ++a)
      for (int b = r.b0; b <= r.b1; ++b) ++count[Cell(a, b) + 1];
  }
  offsets_.assign(count.size(), 0);
  for (size_t c = 1; c < count.size(); ++c) offsets_[c] = offsets_[c - 1] + count[c];
  entries_.resize(size_t(offsets_.back()));
  std::vector<int> fill(offsets_.begin(), offsets_.end() - 1);
  for (size_t i = 0; i < ranges_.size(); ++i) {
    const Range& r = ranges_[i];
    for (int a = r.a0; a <= r.a1; ++a)
      for (int b = r.b0; b <= r.b1; ++b) entries_[size_t(fill[Cell(a, b)]++)] = int(i);
  }
}

}  // namespace f2s
