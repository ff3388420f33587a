#include "geometry/free_area_sweep.h"

#include <algorithm>
#include <cmath>

#include "geometry/free_space.h"

namespace f2s {

namespace {

// A non-vertical boundary edge, left end first; `ring` 0 is the floor, 1
// the region, 2 + k obstacle k.
struct SweepEdge {
  Vec2 a, b;
  int ring;
  double YAt(double x) const { return a.y() + (b.y() - a.y()) * (x - a.x()) / (b.x() - a.x()); }
};

void AddRing(const std::vector<Vec2>& v, int ring, std::vector<SweepEdge>* edges) {
  for (size_t i = 0; i < v.size(); ++i) {
    Vec2 p = v[i], q = v[(i + 1) % v.size()];
    if (p.x() == q.x()) continue;  // vertical: crosses no slab's inside
    if (p.x() > q.x()) std::swap(p, q);
    edges->push_back({p, q, ring});
  }
}

// x of a proper crossing of two edges (inside both), if there is one.
bool CrossingX(const SweepEdge& e, const SweepEdge& f, double* x) {
  Vec2 r = e.b - e.a, s = f.b - f.a;
  double den = r.x() * s.y() - r.y() * s.x();
  if (std::fabs(den) < 1e-300) return false;  // parallel: endpoints already cut
  Vec2 d = f.a - e.a;
  double t = (d.x() * s.y() - d.y() * s.x()) / den;
  double u = (d.x() * r.y() - d.y() * r.x()) / den;
  if (t <= 0 || t >= 1 || u <= 0 || u >= 1) return false;
  *x = e.a.x() + t * r.x();
  return true;
}

}  // namespace

FreeRegion FreeAreaBySweep(const Polygon& floor, const ConvexPolygon& region, const std::vector<ConvexPolygon>& obstacles,
                           std::vector<Vec2>* pieces) {
  FreeRegion out;
  if (floor.size() < 3) return out;
  std::vector<SweepEdge> edges;
  AddRing(floor.vertices(), 0, &edges);
  const bool clip = !region.empty();
  if (clip) {
    ConvexPolygon hull = ConvexHull(region);
    if (hull.size() < 3) return out;
    AddRing(hull, 1, &edges);
  }
  int rings = 2;
  for (const auto& o : obstacles) {
    ConvexPolygon hull = ConvexHull(o);
    if (hull.size() >= 3) AddRing(hull, rings++, &edges);
  }
  // Slab cuts: every endpoint and every crossing of two different rings
  // (the floor is simple and the rest convex: a ring never crosses itself).
  std::vector<double> cuts;
  for (const auto& e : edges) {
    cuts.push_back(e.a.x());
    cuts.push_back(e.b.x());
  }
  for (size_t i = 0; i < edges.size(); ++i)
    for (size_t j = i + 1; j < edges.size(); ++j) {
      const SweepEdge &e = edges[i], &f = edges[j];
      if (e.ring == f.ring || e.b.x() <= f.a.x() || f.b.x() <= e.a.x()) continue;
      double x;
      if (CrossingX(e, f, &x)) cuts.push_back(x);
    }
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  // Edges by left end, so each slab scans only those that started.
  std::sort(edges.begin(), edges.end(), [](const SweepEdge& e, const SweepEdge& f) { return e.a.x() < f.a.x(); });

  struct Crossing {
    double y0, ym, y1;
    int ring;
  };
  std::vector<Crossing> stack;
  std::vector<char> inside(rings, 0);
  double area = 0, cx = 0, cz = 0;
  for (size_t s = 0; s + 1 < cuts.size(); ++s) {
    double x0 = cuts[s], x1 = cuts[s + 1];
    if (x1 - x0 <= 0) continue;
    double xm = 0.5 * (x0 + x1);
    stack.clear();
    for (const auto& e : edges) {
      if (e.a.x() > xm) break;
      if (e.b.x() < xm) continue;  // every edge spans whole slabs: ends are cuts
      stack.push_back({e.YAt(x0), e.YAt(xm), e.YAt(x1), e.ring});
    }
    std::sort(stack.begin(), stack.end(), [](const Crossing& a, const Crossing& b) { return a.ym < b.ym; });
    std::fill(inside.begin(), inside.end(), 0);
    int covered = 0;  // obstacles the current band is inside
    for (size_t k = 0; k + 1 < stack.size(); ++k) {
      const Crossing& c = stack[k];
      inside[c.ring] ^= 1;
      if (c.ring >= 2) covered += inside[c.ring] ? 1 : -1;
      if (!inside[0] || (clip && !inside[1]) || covered > 0) continue;
      // The trapezoid between this crossing and the next, by the shoelace
      // formula over (x0, y0) (x1, y1) (x1, Y1) (x0, Y0).
      const Crossing& n = stack[k + 1];
      const Vec2 p[4] = {{x0, c.y0}, {x1, c.y1}, {x1, n.y1}, {x0, n.y0}};
      double ta = 0, tx = 0, tz = 0;
      for (int i = 0; i < 4; ++i) {
        const Vec2 &u = p[i], &v = p[(i + 1) % 4];
        double w = u.x() * v.y() - v.x() * u.y();
        ta += 0.5 * w;
        tx += w * (u.x() + v.x()) / 6.0;
        tz += w * (u.y() + v.y()) / 6.0;
      }
      area += ta;
      cx += tx;
      cz += tz;
      if (pieces && ta > 1e-12) pieces->push_back(Vec2(tx / ta, tz / ta));
    }
  }
  out.area = area;
  out.centroid = area > 1e-12 ? Vec2(cx / area, cz / area) : Vec2::Zero();
  return out;
}

}  // namespace f2s
