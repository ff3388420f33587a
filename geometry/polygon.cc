#include "geometry/polygon.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/distance.h"

namespace f2s {

namespace {
double SignedArea(const std::vector<Vec2>& v) {
  double a = 0;
  for (size_t i = 0; i < v.size(); ++i) {
    const Vec2& p = v[i];
    const Vec2& q = v[(i + 1) % v.size()];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * a;
}
double Cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
}  // namespace

Polygon::Polygon(std::vector<Vec2> vertices) : v_(std::move(vertices)) {
  // Drop repeated consecutive vertices (walls drawn meeting exactly).
  std::vector<Vec2> clean;
  for (const auto& p : v_)
    if (clean.empty() || (p - clean.back()).norm() > 1e-9) clean.push_back(p);
  while (clean.size() > 1 && (clean.front() - clean.back()).norm() <= 1e-9) clean.pop_back();
  v_ = std::move(clean);
  if (SignedArea(v_) < 0) std::reverse(v_.begin(), v_.end());
}

double Polygon::Area() const { return std::fabs(SignedArea(v_)); }

Vec2 Polygon::Centroid() const {
  double a = 0;
  Vec2 c = Vec2::Zero();
  for (size_t i = 0; i < v_.size(); ++i) {
    const Vec2& p = v_[i];
    const Vec2& q = v_[(i + 1) % v_.size()];
    double w = p.x() * q.y() - q.x() * p.y();
    a += w;
    c += w * (p + q);
  }
  if (std::fabs(a) < 1e-15) return v_.empty() ? Vec2::Zero() : v_[0];
  return c / (3.0 * a);
}

double SegmentLengthOutside(const Vec2& a, const Vec2& b, const Polygon& floor) {
  const Vec2 d = b - a;
  const double len = d.norm();
  if (floor.size() < 3 || len < 1e-12) return floor.size() >= 3 && floor.Contains(a) ? 0.0 : len;
  // Split ab where it meets an edge; each piece is wholly in or out, as its midpoint is.
  std::vector<double> ts = {0.0, 1.0};
  for (size_t i = 0; i < floor.size(); ++i) {
    const Vec2 p = floor.EdgeStart(i), e = floor.Edge(i);
    const double den = d.x() * e.y() - d.y() * e.x();
    if (std::fabs(den) < 1e-15) continue;  // parallel: a shared stretch is on the boundary, inside
    const Vec2 w = p - a;
    const double t = (w.x() * e.y() - w.y() * e.x()) / den, s = (w.x() * d.y() - w.y() * d.x()) / den;
    if (t > 0 && t < 1 && s >= -1e-12 && s <= 1 + 1e-12) ts.push_back(t);
  }
  std::sort(ts.begin(), ts.end());
  double outside = 0;
  for (size_t k = 1; k < ts.size(); ++k)
    if (ts[k] - ts[k - 1] > 1e-12 && !floor.Contains(a + 0.5 * (ts[k] + ts[k - 1]) * d)) outside += (ts[k] - ts[k - 1]) * len;
  return outside;
}

bool Polygon::Contains(const Vec2& p) const {
  // The ray cast first: most queries are inside, and the boundary test (a
  // distance per edge) then decides nothing.
  bool inside = false;
  for (size_t i = 0, j = v_.size() - 1; i < v_.size(); j = i++) {
    const Vec2& a = v_[i];
    const Vec2& b = v_[j];
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      double x = (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x();
      if (p.x() < x) inside = !inside;
    }
  }
  if (inside) return true;
  // On the boundary (within 1e-12) counts as inside. An edge whose bounding
  // box p is well outside (1e-9, far above the distance's rounding) is
  // farther than that: only the others are measured.
  const double slack = 1e-9;
  for (size_t i = 0; i < v_.size(); ++i) {
    const Vec2& a = v_[i];
    const Vec2& b = v_[(i + 1) % v_.size()];
    if (p.x() < std::min(a.x(), b.x()) - slack || p.x() > std::max(a.x(), b.x()) + slack ||
        p.y() < std::min(a.y(), b.y()) - slack || p.y() > std::max(a.y(), b.y()) + slack)
      continue;
    if (PointSegmentDistance(p, a, b) <= 1e-12) return true;
  }
  return false;
}

double Polygon::BoundaryDistance(const Vec2& p) const {
  double d = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < v_.size(); ++i) d = std::min(d, PointSegmentDistance(p, EdgeStart(i), EdgeEnd(i)));
  return d;
}

double Polygon::SignedDistance(const Vec2& p) const {
  double d = BoundaryDistance(p);
  return Contains(p) ? -d : d;
}

bool Polygon::IsReflex(size_t i) const {
  const Vec2& prev = v_[(i + v_.size() - 1) % v_.size()];
  const Vec2& cur = v_[i];
  const Vec2& next = v_[(i + 1) % v_.size()];
  return Cross(cur - prev, next - cur) < -1e-12;
}

std::vector<size_t> Polygon::ReflexVertices() const {
  std::vector<size_t> out;
  for (size_t i = 0; i < v_.size(); ++i)
    if (IsReflex(i)) out.push_back(i);
  return out;
}

bool Polygon::IsConvex() const { return ReflexVertices().empty(); }

void Polygon::BoundingBox(Vec2* lo, Vec2* hi) const {
  *lo = Vec2(std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity());
  *hi = -*lo;
  for (const auto& p : v_) {
    *lo = lo->cwiseMin(p);
    *hi = hi->cwiseMax(p);
  }
}

std::string Polygon::SimplicityProblem() const {
  if (v_.size() < 3) return "a floor polygon needs at least 3 distinct vertices";
  if (Area() < 1e-6) return "the floor polygon has zero area";
  size_t n = v_.size();
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j) {
      if (j == i + 1 || (i == 0 && j == n - 1)) continue;  // neighbours share a vertex
      if (SegmentsIntersect(EdgeStart(i), EdgeEnd(i), EdgeStart(j), EdgeEnd(j)))
        return "floor polygon edges " + std::to_string(i) + " and " + std::to_string(j) + " cross";
    }
  return "";
}

Vec2 EdgeOutwardNormal(const Polygon& p, size_t i) {
  Vec2 e = p.Edge(i).normalized();
  return Vec2(e.y(), -e.x());  // CCW: interior on the left, outward on the right
}

namespace {

// The parts of BoxOutsideDepth in turn; visit(depth) returns true to stop.
template <class Visit>
void ForEachOutsideDepth(const Box& box, const Polygon& floor, Visit visit) {
  const auto corners = box.Corners();
  for (const auto& c : corners)
    if (visit(floor.SignedDistance(c))) return;
  // A reflex corner of the room poking into the box (an L's notch).
  for (size_t i : floor.ReflexVertices())
    if (visit(-PointBoxSignedDistance<double>(floor.vertices()[i], box))) return;
  // An edge crossing the box with both ends outside it (a thin notch cut
  // through): the depth along the edge is concave, so ternary search is exact.
  std::vector<Vec2> poly(corners.begin(), corners.end());
  for (size_t i = 0; i < floor.size(); ++i) {
    Vec2 a = floor.EdgeStart(i), b = floor.EdgeEnd(i);
    if (SegmentLengthInConvex(a, b, poly) <= 1e-12) continue;
    double lo = 0, hi = 1;
    auto f = [&](double t) { return -PointBoxSignedDistance<double>(a + t * (b - a), box); };
    for (int it = 0; it < 60; ++it) {
      double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
      if (f(m1) < f(m2)) lo = m1; else hi = m2;
    }
    if (visit(f(0.5 * (lo + hi)))) return;
  }
}

}  // namespace

double BoxOutsideDepth(const Box& box, const Polygon& floor) {
  double depth = 0;
  ForEachOutsideDepth(box, floor, [&](double d) {
    depth = std::max(depth, d);
    return false;
  });
  return depth;
}

bool BoxOutsideBy(const Box& box, const Polygon& floor, double tolerance) {
  bool out = false;
  ForEachOutsideDepth(box, floor, [&](double d) { return out = d > tolerance; });
  return out;
}

}  // namespace f2s
