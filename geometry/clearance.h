#pragma once
// Exact circulation: can a disc of diameter w travel from one path end to
// another inside the floor without touching an obstacle, what is the largest
// such w, where is the bottleneck, and what is the shortest such path?
//
// Method (exact, no grid, no polygon offsets). Sites are the convex obstacle
// footprints and the floor's boundary edges. For diameter w the free space
// is the floor minus every site dilated by w/2. Its connectivity changes only
// when two dilated sites touch, i.e. at w = gap(i, j). Two free points s, t
// are separated exactly when the union of dilated sites holds a closed curve
// winding an odd number of times around one of them: by the nerve theorem
// such a curve exists iff the "touch graph" (sites i, j joined when
// gap(i, j) < w), embedded with each edge drawn through the sites' closest
// points, has a cycle crossing the segment s-t an odd number of times
// (Alexander duality, mod 2). That is a union-find with parity per query, on
// pairwise gaps computed once. The largest clear width is found by bisection
// (to 1 mm) over that exact predicate; the shortest path comes from a
// visibility graph of the dilated sites' corner arcs.
#include <string>
#include <vector>

#include "geometry/box_grid.h"
#include "geometry/polygon.h"

namespace f2s {

struct ClearanceObstacle {
  std::vector<Vec2> polygon;  // convex
  int id = -1;                // caller's item index
};

// A path end: any point of any of these segments (a == b for a point).
struct PathEnd {
  std::vector<std::pair<Vec2, Vec2>> segments;
  static PathEnd Point(const Vec2& p) { return PathEnd{{{p, p}}}; }
};

struct ClearanceReport {
  bool connected = false;     // at the requested width
  double max_width = 0;       // largest passable diameter (bisection, 1 mm)
  Vec2 bottleneck = Vec2::Zero();
  std::vector<int> bottleneck_ids;  // obstacle ids at the bottleneck (-1: a wall)
  std::vector<Vec2> path;     // shortest path at the requested width (empty if none)
  double path_length = 0;
  bool path_exact = false;    // visibility-graph path found (else empty)
};

class ClearanceSolver {
 public:
  ClearanceSolver(const Polygon& floor, std::vector<ClearanceObstacle> obstacles);

  // Exact predicate: a disc of diameter `width` connects s and t.
  bool Connected(const PathEnd& s, const PathEnd& t, double width) const;
  // Largest passable diameter, to `tolerance`, bounded by `max_width`.
  double MaxWidth(const PathEnd& s, const PathEnd& t, double max_width = 6.0, double tolerance = 1e-3) const;
  ClearanceReport Analyze(const PathEnd& s, const PathEnd& t, double width, bool want_path = true) const;
  // Shortest collision-free path for a disc of diameter `width`.
  std::vector<Vec2> ShortestPath(const PathEnd& s, const PathEnd& t, double width) const;
  // Distance from p to the nearest site (0 outside the floor).
  double Clearance(const Vec2& p, int* nearest_site = nullptr) const;
  // The free-space component of each point for a disc of diameter `width`:
  // -1 where the disc does not fit (clearance below width / 2), else a label,
  // equal for two points exactly when the disc travels between them (what
  // Connected answers pairwise, for many points at once: the touch graph is
  // built once, and a point's label is the crossing parity of a ray from it
  // with each fundamental cycle).
  std::vector<int> ComponentLabels(const std::vector<Vec2>& points, double width) const;
  // The same for the points origin + ((i + 0.5) cell, (k + 0.5) cell) of a
  // square lattice, i < nx, k < nz (index i * nz + k), faster: neighbours
  // whose clearances certify the segment between them free share a label
  // without a test, and only one point of each such union is labelled.
  std::vector<int> LatticeComponents(const Vec2& origin, double cell, int nx, int nz, double width) const;
  // Point `index` (i * nz + k) of that lattice.
  static Vec2 LatticePoint(const Vec2& origin, double cell, int nz, size_t index) {
    return origin + Vec2((double(index / size_t(nz)) + 0.5) * cell, (double(index % size_t(nz)) + 0.5) * cell);
  }

  size_t site_count() const { return sites_.size(); }

 private:
  struct Site {
    std::vector<Vec2> poly;  // 2 vertices for a wall edge
    Vec2 rep;                // a point inside the site
    int id;                  // obstacle id, -1 for walls
    Vec2 center;             // bounding circle, for quick rejection
    double radius;
  };
  struct Gap {
    double distance;
    Vec2 p, q;  // closest points on sites i and j
  };
  double SiteDistance(const Vec2& p, const Site& s) const;
  // Free sub-segments of the end at radius r, each given by a representative point.
  std::vector<Vec2> FreeRepresentatives(const PathEnd& e, double r) const;
  bool Separated(const Vec2& s, const Vec2& t, double width, int* critical_i = nullptr, int* critical_j = nullptr) const;
  bool SegmentFree(const Vec2& a, const Vec2& b, double r) const;
  // ComponentLabels of the points flagged free (the others -1).
  std::vector<int> LabelFree(const std::vector<Vec2>& points, const std::vector<char>& free, double width) const;

  Polygon floor_;
  std::vector<Site> sites_;
  BoxGrid grid_;                        // the sites' bounding boxes
  std::vector<std::vector<Gap>> gaps_;  // upper triangle used
};

}  // namespace f2s
