// Free areas and rectangles by the slab sweep, their memo, and their CGAL
// references: the one translation unit that includes CGAL's Boolean set
// operations.
#include "geometry/free_space.h"

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Polygon_with_holes_2.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <mutex>
#include <string>
#include <unordered_map>

#include "geometry/distance.h"

namespace f2s {

namespace {

using K = CGAL::Exact_predicates_exact_constructions_kernel;
using CPoint = K::Point_2;
using CPolygon = CGAL::Polygon_2<K>;
using CPolygonWithHoles = CGAL::Polygon_with_holes_2<K>;
using CPolygonSet = CGAL::Polygon_set_2<K>;

double Cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// Exact Booleans are the costliest step of the checks and the solver's
// surrogates, and the same inputs recur: a surrogate built from a layout is
// checked again on it, and a search candidate leaves most neighbourhoods as
// they were. Results are memoized by the exact bytes of their inputs, so a
// hit returns what the computation would; the table is emptied whole when
// full. Shared by threads, behind a mutex.
template <typename Result>
class Memo {
 public:
  bool Find(const std::string& key, Result* out) {
    std::lock_guard<std::mutex> lock(mu_);
    auto it = table_.find(key);
    if (it == table_.end()) return false;
    *out = it->second;
    return true;
  }
  void Clear() {
    std::lock_guard<std::mutex> lock(mu_);
    table_.clear();
  }
  void Store(const std::string& key, const Result& r) {
    std::lock_guard<std::mutex> lock(mu_);
    if (table_.size() >= kCapacity) table_.clear();
    table_.emplace(key, r);
  }

 private:
  static constexpr size_t kCapacity = 1 << 13;
  std::mutex mu_;
  std::unordered_map<std::string, Result> table_;
};

Memo<FreeRectangle> free_rectangle_memo;

void AppendBytes(std::string* key, const std::vector<Vec2>& pts) {
  size_t n = pts.size();
  key->append(reinterpret_cast<const char*>(&n), sizeof n);
  for (const auto& p : pts) {
    double xy[2] = {p.x(), p.y()};
    key->append(reinterpret_cast<const char*>(xy), sizeof xy);
  }
}

bool ToCgal(const std::vector<Vec2>& pts, CPolygon* out) {
  CPolygon p;
  for (const auto& v : pts) p.push_back(CPoint(v.x(), v.y()));
  if (p.size() < 3 || !p.is_simple()) return false;
  if (p.orientation() == CGAL::CLOCKWISE) p.reverse_orientation();
  if (CGAL::to_double(p.area()) < 1e-14) return false;
  *out = p;
  return true;
}

void Accumulate(const CPolygonSet& set, double* area, Vec2* centroid) {
  std::vector<CPolygonWithHoles> parts;
  set.polygons_with_holes(std::back_inserter(parts));
  double a = 0, cx = 0, cz = 0;
  auto add_ring = [&](const CPolygon& ring, double sign) {
    size_t n = ring.size();
    for (size_t i = 0; i < n; ++i) {
      double x0 = CGAL::to_double(ring[i].x()), y0 = CGAL::to_double(ring[i].y());
      double x1 = CGAL::to_double(ring[(i + 1) % n].x()), y1 = CGAL::to_double(ring[(i + 1) % n].y());
      double w = x0 * y1 - x1 * y0;
      a += sign * 0.5 * w;
      cx += sign * w * (x0 + x1) / 6.0;
      cz += sign * w * (y0 + y1) / 6.0;
    }
  };
  for (const auto& p : parts) {
    CPolygon outer = p.outer_boundary();
    if (outer.orientation() == CGAL::CLOCKWISE) outer.reverse_orientation();
    add_ring(outer, 1.0);
    for (auto h = p.holes_begin(); h != p.holes_end(); ++h) {
      CPolygon hole = *h;
      if (hole.orientation() == CGAL::CLOCKWISE) hole.reverse_orientation();
      add_ring(hole, -1.0);
    }
  }
  *area = a;
  *centroid = a > 1e-12 ? Vec2(cx / a, cz / a) : Vec2::Zero();
}

// A point inside the largest part of the set (for seeding a free rectangle).
bool InteriorPoint(const CPolygonSet& set, Vec2* out) {
  std::vector<CPolygonWithHoles> parts;
  set.polygons_with_holes(std::back_inserter(parts));
  double best = -1;
  bool found = false;
  for (const auto& p : parts) {
    double area = CGAL::to_double(p.outer_boundary().area());
    for (auto h = p.holes_begin(); h != p.holes_end(); ++h) area -= std::fabs(CGAL::to_double(h->area()));
    if (area <= best) continue;
    // Candidates: the outer boundary's vertex average, then midpoints of
    // vertex pairs, kept when strictly inside the part.
    const CPolygon& outer = p.outer_boundary();
    std::vector<Vec2> cand;
    Vec2 avg = Vec2::Zero();
    for (const auto& v : outer.container()) avg += Vec2(CGAL::to_double(v.x()), CGAL::to_double(v.y()));
    avg /= double(outer.size());
    cand.push_back(avg);
    size_t n = outer.size();
    for (size_t i = 0; i < n && cand.size() < 200; ++i)
      for (size_t j = i + 2; j < n && cand.size() < 200; ++j) {
        Vec2 a(CGAL::to_double(outer[i].x()), CGAL::to_double(outer[i].y()));
        Vec2 b(CGAL::to_double(outer[j].x()), CGAL::to_double(outer[j].y()));
        cand.push_back(0.5 * (a + b));
      }
    for (const auto& c : cand) {
      CPoint q(c.x(), c.y());
      if (outer.bounded_side(q) != CGAL::ON_BOUNDED_SIDE) continue;
      bool in_hole = false;
      for (auto h = p.holes_begin(); h != p.holes_end(); ++h)
        if (h->bounded_side(q) != CGAL::ON_UNBOUNDED_SIDE) in_hole = true;
      if (in_hole) continue;
      *out = c;
      best = area;
      found = true;
      break;
    }
  }
  return found;
}

}  // namespace

ConvexPolygon ConvexHull(std::vector<Vec2> pts) {
  std::sort(pts.begin(), pts.end(), [](const Vec2& a, const Vec2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  pts.erase(std::unique(pts.begin(), pts.end(), [](const Vec2& a, const Vec2& b) { return (a - b).norm() < 1e-12; }),
            pts.end());
  if (pts.size() < 3) return pts;
  std::vector<Vec2> h(2 * pts.size());
  size_t k = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && Cross(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  for (size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && Cross(h[k - 2], h[k - 1], pts[i - 1]) <= 0) --k;
    h[k++] = pts[i - 1];
  }
  h.resize(k - 1);
  return h;
}

ConvexPolygon MinkowskiSum(const ConvexPolygon& a, const ConvexPolygon& b) {
  std::vector<Vec2> pts;
  for (const auto& p : a)
    for (const auto& q : b) pts.push_back(p + q);
  return ConvexHull(pts);
}

double ConvexIntersectionArea(const ConvexPolygon& a_in, const ConvexPolygon& b_in) {
  // Sutherland-Hodgman: clip a by each edge of b (both CCW).
  ConvexPolygon a = ConvexHull(a_in), b = ConvexHull(b_in);
  if (a.size() < 3 || b.size() < 3) return 0.0;
  std::vector<Vec2> out = a;
  for (size_t i = 0; i < b.size() && !out.empty(); ++i) {
    Vec2 p = b[i], q = b[(i + 1) % b.size()];
    std::vector<Vec2> in = out;
    out.clear();
    for (size_t k = 0; k < in.size(); ++k) {
      Vec2 c = in[k], d = in[(k + 1) % in.size()];
      double sc = Cross(p, q, c), sd = Cross(p, q, d);
      if (sc >= 0) out.push_back(c);
      if ((sc >= 0) != (sd >= 0)) out.push_back(c + (d - c) * (sc / (sc - sd)));
    }
  }
  double area = 0;
  for (size_t i = 0; i < out.size(); ++i) {
    const Vec2& p = out[i];
    const Vec2& q = out[(i + 1) % out.size()];
    area += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * std::fabs(area);
}

ConvexPolygon DiscPolygon(const Vec2& c, double r, int sides) {
  ConvexPolygon p;
  double R = r / std::cos(kPi / sides);
  for (int k = 0; k < sides; ++k) {
    double a = 2 * kPi * (k + 0.5) / sides;
    p.push_back(c + R * Vec2(std::cos(a), std::sin(a)));
  }
  return p;
}

FreeRegion FreeArea(const Polygon& floor, const ConvexPolygon& region, const std::vector<ConvexPolygon>& obstacles) {
  return FreeAreaBySweep(floor, region, obstacles);
}

FreeRegion FreeAreaCgal(const Polygon& floor, const ConvexPolygon& region, const std::vector<ConvexPolygon>& obstacles) {
  FreeRegion out;
  CPolygon f;
  if (!ToCgal(floor.vertices(), &f)) return out;
  CPolygonSet set(f);
  if (!region.empty()) {
    CPolygon r;
    if (!ToCgal(ConvexHull(region), &r)) return out;
    set.intersection(r);
  }
  std::vector<CPolygon> obs;
  for (const auto& o : obstacles) {
    CPolygon p;
    if (ToCgal(ConvexHull(o), &p)) obs.push_back(p);
  }
  if (!obs.empty()) {
    CPolygonSet blocked;
    blocked.join(obs.begin(), obs.end());
    set.difference(blocked);
  }
  Accumulate(set, &out.area, &out.centroid);
  return out;
}

FreeRectangle FindFreeRectangle(const Polygon& floor, const std::vector<ConvexPolygon>& obstacles, double angle,
                                double hw, double hd, const ConvexPolygon& center_region) {
  Memo<FreeRectangle>& memo = free_rectangle_memo;
  std::string key;
  double params[3] = {angle, hw, hd};
  key.append(reinterpret_cast<const char*>(params), sizeof params);
  AppendBytes(&key, floor.vertices());
  AppendBytes(&key, center_region);
  for (const auto& o : obstacles) AppendBytes(&key, o);
  FreeRectangle out;
  if (memo.Find(key, &out)) return out;
  out = FindFreeRectangleUncached(floor, obstacles, angle, hw, hd, center_region);
  memo.Store(key, out);
  return out;
}

FreeRectangle FindFreeRectangleUncached(const Polygon& floor, const std::vector<ConvexPolygon>& obstacles, double angle,
                                        double hw, double hd, const ConvexPolygon& center_region) {
  FreeRectangle out;
  out.angle = angle;
  // The feasible centres: the region's part of the floor less, for every
  // boundary edge and every obstacle, the centres whose rectangle touches
  // it (their Minkowski sums with the rectangle, all convex) - the free area
  // of those, by the slab sweep.
  Vec2 ax(std::cos(angle), std::sin(angle)), az(-std::sin(angle), std::cos(angle));
  ConvexPolygon rect = {hw * ax + hd * az, -hw * ax + hd * az, -hw * ax - hd * az, hw * ax - hd * az};
  ConvexPolygon centres = ConvexHull(center_region);
  if (centres.size() < 3) return out;
  std::vector<ConvexPolygon> blocked;
  for (size_t i = 0; i < floor.size(); ++i) blocked.push_back(MinkowskiSum({floor.EdgeStart(i), floor.EdgeEnd(i)}, rect));
  for (const auto& o : obstacles) blocked.push_back(MinkowskiSum(ConvexHull(o), rect));
  std::vector<Vec2> pieces;
  FreeRegion feasible = FreeAreaBySweep(floor, centres, blocked, &pieces);
  out.feasible_area = feasible.area;
  if (feasible.area <= 1e-10 || pieces.empty()) return out;
  // The centre: of the trapezoids' centroids (at most 400, evenly spaced),
  // the one farthest from every boundary of the feasible set, so that the
  // rectangle found is the one with most room to spare, not a sliver's.
  std::vector<ConvexPolygon> rings = blocked;
  rings.push_back(floor.vertices());
  rings.push_back(centres);
  double best = -1;
  size_t step = std::max<size_t>(1, pieces.size() / 400);
  for (size_t k = 0; k < pieces.size(); k += step) {
    double clear = std::numeric_limits<double>::infinity();
    for (const auto& r : rings)
      for (size_t i = 0; i < r.size() && clear > best; ++i)
        clear = std::min(clear, PointSegmentDistance(pieces[k], r[i], r[(i + 1) % r.size()]));
    if (clear > best) {
      best = clear;
      out.center = pieces[k];
    }
  }
  out.found = true;
  return out;
}

FreeRectangle FindFreeRectangleCgal(const Polygon& floor, const std::vector<ConvexPolygon>& obstacles, double angle,
                                   double hw, double hd, const ConvexPolygon& center_region) {
  FreeRectangle out;
  out.angle = angle;
  // The rectangle centred at the origin, in world orientation.
  Vec2 ax(std::cos(angle), std::sin(angle)), az(-std::sin(angle), std::cos(angle));
  ConvexPolygon rect = {hw * ax + hd * az, -hw * ax + hd * az, -hw * ax - hd * az, hw * ax - hd * az};
  CPolygon f, reg;
  if (!ToCgal(floor.vertices(), &f) || !ToCgal(ConvexHull(center_region), &reg)) return out;
  CPolygonSet set(f);
  set.intersection(reg);
  std::vector<CPolygon> blocked;
  // Centres whose rectangle would cross the floor's boundary.
  for (size_t i = 0; i < floor.size(); ++i) {
    CPolygon p;
    if (ToCgal(MinkowskiSum({floor.EdgeStart(i), floor.EdgeEnd(i)}, rect), &p)) blocked.push_back(p);
  }
  for (const auto& o : obstacles) {
    CPolygon p;
    if (ToCgal(MinkowskiSum(ConvexHull(o), rect), &p)) blocked.push_back(p);
  }
  if (!blocked.empty()) {
    CPolygonSet b;
    b.join(blocked.begin(), blocked.end());
    set.difference(b);
  }
  Vec2 centroid;
  Accumulate(set, &out.feasible_area, &centroid);
  if (out.feasible_area > 1e-10 && InteriorPoint(set, &out.center)) out.found = true;
  return out;
}

void ClearFreeSpaceMemo() {
  free_rectangle_memo.Clear();
}

}  // namespace f2s
