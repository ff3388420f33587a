#include "metrics/occupancy_grid.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

namespace f2s {

namespace {

bool InsideConvex(const std::vector<Vec2>& poly, const Vec2& p) {
  // Either winding: inside when p is on the same side of every edge.
  int sign = 0;
  for (size_t i = 0; i < poly.size(); ++i) {
    Vec2 a = poly[i], b = poly[(i + 1) % poly.size()];
    double c = (b - a).x() * (p - a).y() - (b - a).y() * (p - a).x();
    if (std::fabs(c) < 1e-12) continue;
    int s = c > 0 ? 1 : -1;
    if (sign == 0) sign = s;
    else if (s != sign) return false;
  }
  return true;
}

// Felzenszwalb & Huttenlocher's 1-D squared distance transform of f (n values).
void DistanceTransform1D(const double* f, int n, double* d, std::vector<int>& v, std::vector<double>& z) {
  const double inf = std::numeric_limits<double>::infinity();
  int k = 0;
  v[0] = 0;
  z[0] = -inf;
  z[1] = inf;
  for (int q = 1; q < n; ++q) {
    if (!std::isfinite(f[q])) continue;
    if (!std::isfinite(f[v[k]])) {  // the envelope so far is empty
      v[k] = q;
      continue;
    }
    double s;
    while (true) {
      s = ((f[q] + double(q) * q) - (f[v[k]] + double(v[k]) * v[k])) / (2.0 * q - 2.0 * v[k]);
      if (s <= z[k] && k > 0) --k;
      else break;
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = inf;
  }
  if (!std::isfinite(f[v[0]])) {
    for (int q = 0; q < n; ++q) d[q] = inf;
    return;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    d[q] = double(q - v[k]) * (q - v[k]) + f[v[k]];
  }
}

}  // namespace

OccupancyGrid::OccupancyGrid(const Polygon& floor, const std::vector<std::vector<Vec2>>& obstacles, double cell)
    : cell_(cell) {
  Vec2 lo, hi;
  floor.BoundingBox(&lo, &hi);
  // One empty cell of margin all round: the raster's edge is never floor.
  origin_ = lo - Vec2(cell, cell);
  nx_ = int(std::ceil((hi.x() - lo.x()) / cell)) + 2;
  nz_ = int(std::ceil((hi.y() - lo.y()) / cell)) + 2;
  size_t n = size_t(nx_) * nz_;
  floor_.assign(n, 0);
  blocked_.assign(n, 0);
  for (int k = 0; k < int(n); ++k) floor_[k] = floor.Contains(Center(k));
  for (const auto& poly : obstacles) {
    if (poly.size() < 3) continue;
    Vec2 a = poly[0], b = poly[0];
    for (const auto& p : poly) {
      a = a.cwiseMin(p);
      b = b.cwiseMax(p);
    }
    int i0 = std::max(0, int(std::floor((a.x() - origin_.x()) / cell))), i1 = std::min(nx_ - 1, int((b.x() - origin_.x()) / cell));
    int j0 = std::max(0, int(std::floor((a.y() - origin_.y()) / cell))), j1 = std::min(nz_ - 1, int((b.y() - origin_.y()) / cell));
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i)
        if (InsideConvex(poly, Center(j * nx_ + i))) blocked_[j * nx_ + i] = 1;
  }
  // Squared distance (in cells) to the nearest cell that is not free, by rows then columns.
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> g(n), col(std::max(nx_, nz_)), out(std::max(nx_, nz_)), zz(std::max(nx_, nz_) + 1);
  std::vector<int> vv(std::max(nx_, nz_));
  for (int j = 0; j < nz_; ++j) {
    for (int i = 0; i < nx_; ++i) col[i] = Free(j * nx_ + i) ? inf : 0.0;
    DistanceTransform1D(col.data(), nx_, out.data(), vv, zz);
    for (int i = 0; i < nx_; ++i) g[j * nx_ + i] = out[i];
  }
  clearance_.assign(n, 0.0);
  for (int i = 0; i < nx_; ++i) {
    for (int j = 0; j < nz_; ++j) col[j] = g[j * nx_ + i];
    DistanceTransform1D(col.data(), nz_, out.data(), vv, zz);
    for (int j = 0; j < nz_; ++j) {
      int k = j * nx_ + i;
      clearance_[k] = Free(k) ? std::max(0.0, cell_ * (std::sqrt(out[j]) - 0.5)) : 0.0;
    }
  }
}

Vec2 OccupancyGrid::Center(int k) const {
  return origin_ + Vec2((k % nx_ + 0.5) * cell_, (k / nx_ + 0.5) * cell_);
}

int OccupancyGrid::CellOf(const Vec2& p) const {
  int i = int(std::floor((p.x() - origin_.x()) / cell_)), j = int(std::floor((p.y() - origin_.y()) / cell_));
  if (i < 0 || j < 0 || i >= nx_ || j >= nz_) return -1;
  return j * nx_ + i;
}

std::vector<uint8_t> OccupancyGrid::Reach(const std::vector<Vec2>& seeds, double radius, double seed_radius) const {
  std::vector<uint8_t> reached(floor_.size(), 0);
  std::deque<int> queue;
  int span = int(std::ceil(seed_radius / cell_));
  for (const Vec2& s : seeds) {
    int c = CellOf(s);
    if (c < 0) continue;
    int ci = c % nx_, cj = c / nx_;
    for (int j = std::max(0, cj - span); j <= std::min(nz_ - 1, cj + span); ++j)
      for (int i = std::max(0, ci - span); i <= std::min(nx_ - 1, ci + span); ++i) {
        int k = j * nx_ + i;
        if (!reached[k] && clearance_[k] >= radius && (Center(k) - s).norm() <= seed_radius) {
          reached[k] = 1;
          queue.push_back(k);
        }
      }
  }
  while (!queue.empty()) {
    int k = queue.front();
    queue.pop_front();
    int i = k % nx_, j = k / nx_;
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di) {
        int a = i + di, b = j + dj;
        if ((!di && !dj) || a < 0 || b < 0 || a >= nx_ || b >= nz_) continue;
        int m = b * nx_ + a;
        if (!reached[m] && clearance_[m] >= radius) {
          reached[m] = 1;
          queue.push_back(m);
        }
      }
  }
  return reached;
}

int OccupancyGrid::StandableCount(double radius) const {
  int n = 0;
  for (double c : clearance_) n += c >= radius;
  return n;
}

}  // namespace f2s
