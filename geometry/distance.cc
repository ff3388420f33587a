#include "geometry/distance.h"

#include <cmath>
#include <limits>

namespace f2s {

namespace {
double Cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
double Orient(const Vec2& a, const Vec2& b, const Vec2& c) { return Cross(b - a, c - a); }
bool OnSegment(const Vec2& a, const Vec2& b, const Vec2& p) {
  return std::min(a.x(), b.x()) - 1e-12 <= p.x() && p.x() <= std::max(a.x(), b.x()) + 1e-12 &&
         std::min(a.y(), b.y()) - 1e-12 <= p.y() && p.y() <= std::max(a.y(), b.y()) + 1e-12;
}
}  // namespace

Vec2 ClosestPointOnSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  Vec2 ab = b - a;
  double l2 = ab.squaredNorm();
  if (l2 <= 0) return a;
  double t = std::clamp((p - a).dot(ab) / l2, 0.0, 1.0);
  return a + t * ab;
}

double PointSegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  return (p - ClosestPointOnSegment(p, a, b)).norm();
}

bool SegmentsIntersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  double d1 = Orient(c, d, a), d2 = Orient(c, d, b), d3 = Orient(a, b, c), d4 = Orient(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  if (d1 == 0 && OnSegment(c, d, a)) return true;
  if (d2 == 0 && OnSegment(c, d, b)) return true;
  if (d3 == 0 && OnSegment(a, b, c)) return true;
  if (d4 == 0 && OnSegment(a, b, d)) return true;
  return false;
}

double SegmentSegmentDistance(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d, Vec2* pa,
                              Vec2* pc) {
  if (SegmentsIntersect(a, b, c, d)) {
    // Intersection point (or an endpoint on the other segment when collinear).
    Vec2 r = b - a, s = d - c;
    double den = Cross(r, s);
    Vec2 p = a;
    if (std::fabs(den) > 1e-15) {
      double t = Cross(c - a, s) / den;
      p = a + std::clamp(t, 0.0, 1.0) * r;
    } else {
      p = ClosestPointOnSegment(c, a, b);
    }
    if (pa) *pa = p;
    if (pc) *pc = p;
    return 0.0;
  }
  double best = std::numeric_limits<double>::infinity();
  auto consider = [&](const Vec2& p, const Vec2& q) {
    double dd = (p - q).norm();
    if (dd < best) {
      best = dd;
      if (pa) *pa = p;
      if (pc) *pc = q;
    }
  };
  consider(a, ClosestPointOnSegment(a, c, d));
  consider(b, ClosestPointOnSegment(b, c, d));
  consider(ClosestPointOnSegment(c, a, b), c);
  consider(ClosestPointOnSegment(d, a, b), d);
  return best;
}

bool PointInConvex(const Vec2& p, const std::vector<Vec2>& poly) {
  bool pos = false, neg = false;
  for (size_t i = 0; i < poly.size(); ++i) {
    double o = Orient(poly[i], poly[(i + 1) % poly.size()], p);
    if (o > 0) pos = true;
    if (o < 0) neg = true;
  }
  return !(pos && neg);
}

double PointConvexDistance(const Vec2& p, const std::vector<Vec2>& poly, Vec2* closest) {
  if (PointInConvex(p, poly)) {
    if (closest) *closest = p;
    return 0.0;
  }
  if (!closest) {
    // Squared distances, one square root: the same value (the root is
    // correctly rounded and monotonic, and norm() is the root of the square).
    double best2 = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < poly.size(); ++i)
      best2 = std::min(best2, (p - ClosestPointOnSegment(p, poly[i], poly[(i + 1) % poly.size()])).squaredNorm());
    return std::sqrt(best2);
  }
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < poly.size(); ++i) {
    Vec2 q = ClosestPointOnSegment(p, poly[i], poly[(i + 1) % poly.size()]);
    double d = (p - q).norm();
    if (d < best) {
      best = d;
      *closest = q;
    }
  }
  return best;
}

double ConvexConvexDistance(const std::vector<Vec2>& a, const std::vector<Vec2>& b, Vec2* pa, Vec2* pb) {
  // Intersecting (one vertex inside the other, or crossing edges): 0.
  for (const auto& v : a)
    if (PointInConvex(v, b)) { if (pa) *pa = v; if (pb) *pb = v; return 0.0; }
  for (const auto& v : b)
    if (PointInConvex(v, a)) { if (pa) *pa = v; if (pb) *pb = v; return 0.0; }
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < a.size(); ++i)
    for (size_t j = 0; j < b.size(); ++j) {
      Vec2 p, q;
      double d = SegmentSegmentDistance(a[i], a[(i + 1) % a.size()], b[j], b[(j + 1) % b.size()], &p, &q);
      if (d < best) {
        best = d;
        if (pa) *pa = p;
        if (pb) *pb = q;
      }
    }
  return best;
}

bool SegmentHitsConvex(const Vec2& a, const Vec2& b, const std::vector<Vec2>& poly) {
  if (PointInConvex(a, poly) || PointInConvex(b, poly)) return true;
  for (size_t i = 0; i < poly.size(); ++i)
    if (SegmentsIntersect(a, b, poly[i], poly[(i + 1) % poly.size()])) return true;
  return false;
}

double SegmentLengthInConvex(const Vec2& a, const Vec2& b, const std::vector<Vec2>& poly) {
  // Clip the parametric segment against every edge half-plane (Cyrus-Beck).
  // Works for either winding by taking the half-plane that holds the centroid.
  Vec2 centroid = Vec2::Zero();
  for (const auto& v : poly) centroid += v;
  centroid /= double(poly.size());
  double t0 = 0, t1 = 1;
  Vec2 d = b - a;
  for (size_t i = 0; i < poly.size(); ++i) {
    Vec2 p = poly[i], q = poly[(i + 1) % poly.size()];
    Vec2 e = q - p;
    Vec2 n(-e.y(), e.x());
    if (n.dot(centroid - p) < 0) n = -n;  // inward normal
    double num = n.dot(a - p), den = n.dot(d);
    if (std::fabs(den) < 1e-15) {
      if (num < 0) return 0.0;
      continue;
    }
    double t = -num / den;
    if (den > 0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
    if (t0 > t1) return 0.0;
  }
  return (t1 - t0) * d.norm();
}

}  // namespace f2s
