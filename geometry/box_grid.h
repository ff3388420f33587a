#pragma once
// A uniform grid over axis-aligned boxes, for the clearance solver's two
// scans: the site nearest a point and the sites near a segment. A room of
// 100 items has about 110 sites, and scanning every one per query was about
// a third of such a room's solve (docs/benchmarks.md "A spatial grid for
// the clearance solver").
//
// Each box is listed in every cell its closed extent overlaps, and each
// query visits a box once: from the first cell (lowest column, then row) of
// the box's cells inside the query's cells. Queries only skip boxes, they
// never reorder a decision: callers get the same answers a full scan gives.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "geometry/polygon.h"

namespace f2s {

class BoxGrid {
 public:
  BoxGrid() = default;
  // Boxes as (lo, hi) corners. The grid covers their union with about two
  // cells per box, no finer than 0.3 m.
  explicit BoxGrid(const std::vector<std::pair<Vec2, Vec2>>& boxes);

  // visit(i) for every box whose extent meets the closed rectangle [lo, hi].
  template <class Visit>
  void ForEachMeeting(const Vec2& lo, const Vec2& hi, Visit visit) const {
    if (ranges_.empty()) return;
    const int a0 = Column(lo.x()), a1 = Column(hi.x()), b0 = Row(lo.y()), b1 = Row(hi.y());
    for (int a = a0; a <= a1; ++a)
      for (int b = b0; b <= b1; ++b)
        for (int k = offsets_[Cell(a, b)]; k < offsets_[Cell(a, b) + 1]; ++k) {
          const int i = entries_[k];
          const Range& r = ranges_[i];
          if (a == std::max(r.a0, a0) && b == std::max(r.b0, b0)) visit(i);
        }
  }

  // visit(i) for the boxes ring by ring of cells outward from p's cell. After
  // each ring, done(bound) is asked with a lower bound on the distance from p
  // to every box not yet visited (infinity once every cell is covered); the
  // walk stops when it says yes.
  template <class Visit, class Done>
  void ForEachOutward(const Vec2& p, Visit visit, Done done) const {
    if (ranges_.empty()) return;
    const int ca = Column(p.x()), cb = Row(p.y());
    for (int k = 0;; ++k) {
      const int a0 = ca - k, a1 = ca + k, b0 = cb - k, b1 = cb + k;
      auto cell = [&](int a, int b) {
        for (int e = offsets_[Cell(a, b)]; e < offsets_[Cell(a, b) + 1]; ++e) {
          const int i = entries_[e];
          const Range& r = ranges_[i];
          // Met by the inner square: visited in an earlier ring.
          if (k > 0 && r.a0 <= a1 - 1 && r.a1 >= a0 + 1 && r.b0 <= b1 - 1 && r.b1 >= b0 + 1) continue;
          if (a == std::max(r.a0, a0) && b == std::max(r.b0, b0)) visit(i);
        }
      };
      for (int a = std::max(0, a0); a <= std::min(nx_ - 1, a1); ++a) {
        if (a == a0 || a == a1) {
          for (int b = std::max(0, b0); b <= std::min(nz_ - 1, b1); ++b) cell(a, b);
        } else {
          if (b0 >= 0) cell(a, b0);
          if (b1 < nz_) cell(a, b1);
        }
      }
      // Unvisited boxes lie beyond a side of the square that is not the
      // grid's edge.
      double bound = std::numeric_limits<double>::infinity();
      if (a0 > 0) bound = std::min(bound, p.x() - (origin_.x() + a0 * cell_));
      if (a1 < nx_ - 1) bound = std::min(bound, origin_.x() + (a1 + 1) * cell_ - p.x());
      if (b0 > 0) bound = std::min(bound, p.y() - (origin_.y() + b0 * cell_));
      if (b1 < nz_ - 1) bound = std::min(bound, origin_.y() + (b1 + 1) * cell_ - p.y());
      bound = std::max(0.0, bound);
      if (done(bound) || (a0 <= 0 && b0 <= 0 && a1 >= nx_ - 1 && b1 >= nz_ - 1)) return;
    }
  }

 private:
  struct Range {
    int a0, a1, b0, b1;  // the box's cells, inclusive
  };
  // Clamped before the cast: a point far outside the grid is in its edge cell.
  int Column(double x) const { return single_ ? 0 : Index((x - origin_.x()) / cell_, nx_); }
  int Row(double z) const { return single_ ? 0 : Index((z - origin_.y()) / cell_, nz_); }
  static int Index(double t, int n) {
    if (!(t > 0)) return 0;  // also NaN
    return t >= n - 1 ? n - 1 : int(std::floor(t));
  }
  int Cell(int a, int b) const { return a * nz_ + b; }

  Vec2 origin_ = Vec2::Zero();
  double cell_ = 1.0;
  bool single_ = false;  // non-finite extent: one cell
  int nx_ = 0, nz_ = 0;
  std::vector<Range> ranges_;
  std::vector<int> offsets_, entries_;  // cell c lists entries_[offsets_[c] .. offsets_[c + 1])
};

}  // namespace f2s
