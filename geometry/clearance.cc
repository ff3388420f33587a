#include "geometry/clearance.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <numeric>
#include <queue>

#include "geometry/distance.h"

namespace f2s {

namespace {

constexpr double kNeighbourReach = 2.5;  // metres

double Cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

bool ProperCross(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  double d1 = Cross(d - c, a - c), d2 = Cross(d - c, b - c);
  double d3 = Cross(b - a, c - a), d4 = Cross(b - a, d - a);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 && d4 != 0;
}

std::vector<Vec2> Ccw(std::vector<Vec2> p) {
  double a = 0;
  for (size_t i = 0; i < p.size(); ++i) a += Cross(p[i], p[(i + 1) % p.size()]);
  if (a < 0) std::reverse(p.begin(), p.end());
  return p;
}

// Distance between a site and a segment (sites: convex polygons or segments).
double SegmentSiteDistance(const Vec2& a, const Vec2& b, const std::vector<Vec2>& site) {
  if (site.size() == 2) return SegmentSegmentDistance(a, b, site[0], site[1]);
  if (PointInConvex(a, site) || PointInConvex(b, site)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < site.size(); ++i)
    best = std::min(best, SegmentSegmentDistance(a, b, site[i], site[(i + 1) % site.size()]));
  return best;
}

double SiteSiteDistance(const std::vector<Vec2>& s, const std::vector<Vec2>& t, Vec2* p, Vec2* q) {
  if (s.size() > 2 && t.size() > 2) return ConvexConvexDistance(s, t, p, q);
  const std::vector<Vec2>& seg = s.size() == 2 ? s : t;
  const std::vector<Vec2>& other = s.size() == 2 ? t : s;
  double best = std::numeric_limits<double>::infinity();
  Vec2 bp, bq;
  if (other.size() > 2) {
    for (const Vec2& e : seg)
      if (PointInConvex(e, other)) { if (p) *p = e; if (q) *q = e; return 0.0; }
  }
  size_t n = other.size() == 2 ? 1 : other.size();
  for (size_t i = 0; i < n; ++i) {
    Vec2 x, y;
    double d = SegmentSegmentDistance(seg[0], seg[1], other[i], other[(i + 1) % other.size()], &x, &y);
    if (d < best) { best = d; bp = x; bq = y; }
  }
  // Report closest points in (s, t) order.
  bool swapped = s.size() != 2;
  if (p) *p = swapped ? bq : bp;
  if (q) *q = swapped ? bp : bq;
  return best;
}

// The parameters t of the line a + t d closer than r to segment pq (the
// chord of its capsule: two discs and a slab, one interval since the capsule
// is convex); false when the line misses it. Exact, replacing a ternary
// search and two bisections of the distance along the segment (180
// distance evaluations per site, most of the cost of a path check).
bool CapsuleChord(const Vec2& a, const Vec2& d, const Vec2& p, const Vec2& q, double r, double* lo, double* hi) {
  double best_lo = std::numeric_limits<double>::infinity(), best_hi = -best_lo;
  const double A = d.dot(d);
  auto disc = [&](const Vec2& c) {
    Vec2 w = a - c;
    double B = 2 * d.dot(w), C = w.dot(w) - r * r;
    double D = B * B - 4 * A * C;
    if (D <= 0) return;
    double sq = std::sqrt(D);
    best_lo = std::min(best_lo, (-B - sq) / (2 * A));
    best_hi = std::max(best_hi, (-B + sq) / (2 * A));
  };
  disc(p);
  disc(q);
  Vec2 e = q - p;
  double len = e.norm();
  if (len > 1e-12) {
    Vec2 u = e / len, n(-u.y(), u.x());
    double t0 = -std::numeric_limits<double>::infinity(), t1 = -t0;
    // lo_v < c0 + t c1 < hi_v
    auto clip = [&](double c0, double c1, double lo_v, double hi_v) {
      if (c1 == 0) {
        if (c0 <= lo_v || c0 >= hi_v) t1 = t0;
        return;
      }
      double ta = (lo_v - c0) / c1, tb = (hi_v - c0) / c1;
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
    };
    clip((a - p).dot(u), d.dot(u), 0.0, len);
    clip((a - p).dot(n), d.dot(n), -r, r);
    if (t0 < t1) {
      best_lo = std::min(best_lo, t0);
      best_hi = std::max(best_hi, t1);
    }
  }
  if (!(best_lo < best_hi)) return false;
  *lo = best_lo;
  *hi = best_hi;
  return true;
}

struct ParityUnionFind {
  std::vector<int> parent;
  std::vector<int> parity;  // parity to parent
  explicit ParityUnionFind(size_t n) : parent(n), parity(n, 0) { std::iota(parent.begin(), parent.end(), 0); }
  int Find(int x, int* par) {
    int p = 0;
    int r = x;
    while (parent[r] != r) { p ^= parity[r]; r = parent[r]; }
    // Path compression with parity.
    int cur = x, cp = p;
    while (parent[cur] != cur) {
      int next = parent[cur];
      int np = cp ^ parity[cur];
      parent[cur] = r;
      parity[cur] = cp;
      cur = next;
      cp = np;
    }
    *par = p;
    return r;
  }
  // Returns true when the edge closes an odd cycle.
  bool Unite(int a, int b, int edge_parity) {
    int pa, pb;
    int ra = Find(a, &pa), rb = Find(b, &pb);
    if (ra == rb) return ((pa ^ pb ^ edge_parity) & 1) != 0;
    parent[ra] = rb;
    parity[ra] = pa ^ pb ^ edge_parity;
    return false;
  }
};

}  // namespace

ClearanceSolver::ClearanceSolver(const Polygon& floor, std::vector<ClearanceObstacle> obstacles) : floor_(floor) {
  for (auto& o : obstacles) {
    if (o.polygon.size() < 3) continue;
    Site s;
    s.poly = Ccw(o.polygon);
    s.rep = Vec2::Zero();
    for (const auto& v : s.poly) s.rep += v;
    s.rep /= double(s.poly.size());
    s.id = o.id;
    sites_.push_back(s);
  }
  for (size_t i = 0; i < floor_.size(); ++i) {
    Site s;
    s.poly = {floor_.EdgeStart(i), floor_.EdgeEnd(i)};
    s.rep = 0.5 * (s.poly[0] + s.poly[1]);
    s.id = -1;
    sites_.push_back(s);
  }
  std::vector<std::pair<Vec2, Vec2>> boxes;
  for (auto& s : sites_) {
    Vec2 lo = s.poly[0], hi = s.poly[0];
    for (const auto& v : s.poly) { lo = lo.cwiseMin(v); hi = hi.cwiseMax(v); }
    s.center = 0.5 * (lo + hi);
    s.radius = 0.5 * (hi - lo).norm();
    boxes.push_back({lo, hi});
  }
  grid_ = BoxGrid(boxes);
  size_t n = sites_.size();
  gaps_.assign(n, std::vector<Gap>(n));
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j) {
      Gap g;
      g.distance = SiteSiteDistance(sites_[i].poly, sites_[j].poly, &g.p, &g.q);
      gaps_[i][j] = g;
    }
}

double ClearanceSolver::SiteDistance(const Vec2& p, const Site& s) const {
  if (s.poly.size() == 2) return PointSegmentDistance(p, s.poly[0], s.poly[1]);
  return PointConvexDistance(p, s.poly);
}

double ClearanceSolver::Clearance(const Vec2& p, int* nearest) const {
  if (!floor_.Contains(p)) {
    if (nearest) *nearest = -1;
    return 0.0;
  }
  // The grid walks outward from p and stops once every site it has not
  // visited lies beyond the nearest so far; the bounding circle skips more.
  // Both bounds carry a margin, so no site at the nearest distance is
  // skipped, and a tie goes to the lowest index, as in a scan in order.
  double best = std::numeric_limits<double>::infinity();
  int best_i = -1;
  grid_.ForEachOutward(
      p,
      [&](int i) {
        if ((p - sites_[i].center).norm() - sites_[i].radius > best + 1e-9) return;
        double d = SiteDistance(p, sites_[i]);
        if (d < best || (d == best && i < best_i)) {
          best = d;
          best_i = i;
        }
      },
      [&](double bound) { return bound > best + 1e-9; });
  if (nearest && best_i >= 0) *nearest = sites_[best_i].id;
  return best;
}

std::vector<Vec2> ClearanceSolver::FreeRepresentatives(const PathEnd& e, double r) const {
  std::vector<Vec2> reps;
  for (const auto& segment : e.segments) {
    // Named copies, not structured bindings: lambdas below capture them
    // (C++17 forbids capturing a binding; clang rejects it).
    const Vec2 a = segment.first, b = segment.second;
    Vec2 d = b - a;
    if (d.norm() < 1e-9) {
      if (Clearance(a) >= r) reps.push_back(a);
      continue;
    }
    // Blocked parameter intervals: outside the floor, or within r of a site.
    std::vector<std::pair<double, double>> blocked;
    std::vector<double> cuts{0.0, 1.0};
    for (size_t i = 0; i < floor_.size(); ++i) {
      Vec2 c = floor_.EdgeStart(i), f = floor_.EdgeEnd(i);
      double den = Cross(d, f - c);
      if (std::fabs(den) < 1e-15) continue;
      double t = Cross(c - a, f - c) / den, u = Cross(c - a, d) / den;
      if (t > 0 && t < 1 && u >= 0 && u <= 1) cuts.push_back(t);
    }
    std::sort(cuts.begin(), cuts.end());
    for (size_t k = 0; k + 1 < cuts.size(); ++k) {
      double m = 0.5 * (cuts[k] + cuts[k + 1]);
      if (!floor_.Contains(a + m * d)) blocked.emplace_back(cuts[k], cuts[k + 1]);
    }
    for (const auto& s : sites_) {
      if (PointSegmentDistance(s.center, a, b) > s.radius + r) continue;  // cannot reach the segment
      // Where the segment comes closer than r to the site: the chord of the
      // site dilated by r, one interval (convex), from its edges' capsules.
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      size_t ne = s.poly.size() == 2 ? 1 : s.poly.size();
      for (size_t k = 0; k < ne; ++k) {
        double l, h;
        if (!CapsuleChord(a, d, s.poly[k], s.poly[(k + 1) % s.poly.size()], r, &l, &h)) continue;
        lo = std::min(lo, l);
        hi = std::max(hi, h);
      }
      if (!(lo < hi) || hi <= 0 || lo >= 1) continue;
      blocked.emplace_back(std::max(0.0, lo), std::min(1.0, hi));
    }
    std::sort(blocked.begin(), blocked.end());
    double cursor = 0;
    auto emit = [&](double t0, double t1) {
      if (t1 - t0 < 1e-9) return;
      Vec2 p = a + 0.5 * (t0 + t1) * d;
      if (Clearance(p) >= r - 1e-9) reps.push_back(p);
    };
    for (const auto& [t0, t1] : blocked) {
      if (t0 > cursor) emit(cursor, t0);
      cursor = std::max(cursor, t1);
    }
    if (cursor < 1) emit(cursor, 1);
  }
  return reps;
}

bool ClearanceSolver::Separated(const Vec2& s_in, const Vec2& t_in, double width, int* ci, int* cj) const {
  // Fixed, irrational nudges keep the crossing count away from degeneracies.
  // They differ at the two ends: opposite nudges (s + n, t - n) keep the
  // segment's midpoint, so a symmetric scene (a wall-to-wall partition
  // centred between the ends) put a site's rep exactly on the segment, no
  // crossing was proper, and the partition read as passable.
  const Vec2 nudge_s(0.7548776662466927e-7, 0.5698402909980532e-7);
  const Vec2 nudge_t(-0.3183098861837907e-7, 0.6180339887498949e-7);
  Vec2 s = s_in + nudge_s, t = t_in + nudge_t;
  size_t n = sites_.size();
  struct E { double g; int i, j; };
  std::vector<E> edges;
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j)
      if (gaps_[i][j].distance < width - 1e-9) edges.push_back({gaps_[i][j].distance, int(i), int(j)});
  // Equal gaps: wall-wall edges first (the floor's corners all have gap 0),
  // so the edge that closes a separating cycle, reported as the bottleneck,
  // names the obstacle (a partition touching two walls), not a corner.
  auto walls_only = [&](const E& e) { return sites_[e.i].id == -1 && sites_[e.j].id == -1; };
  std::sort(edges.begin(), edges.end(), [&](const E& a, const E& b) {
    return a.g < b.g || (a.g == b.g && walls_only(a) && !walls_only(b));
  });
  ParityUnionFind uf(n);
  for (const auto& e : edges) {
    const Gap& g = gaps_[e.i][e.j];
    const Vec2 poly[4] = {sites_[e.i].rep, g.p, g.q, sites_[e.j].rep};
    int parity = 0;
    for (int k = 0; k < 3; ++k)
      if (ProperCross(s, t, poly[k], poly[k + 1])) parity ^= 1;
    if (uf.Unite(e.i, e.j, parity)) {
      if (ci) *ci = e.i;
      if (cj) *cj = e.j;
      return true;
    }
  }
  return false;
}

bool ClearanceSolver::Connected(const PathEnd& s, const PathEnd& t, double width) const {
  double r = 0.5 * width;
  auto rs = FreeRepresentatives(s, r);
  if (rs.empty()) return false;
  auto rt = FreeRepresentatives(t, r);
  if (rt.empty()) return false;
  for (const auto& a : rs)
    for (const auto& b : rt)
      if ((a - b).norm() < 1e-12 || !Separated(a, b, width)) return true;
  return false;
}

std::vector<int> ClearanceSolver::ComponentLabels(const std::vector<Vec2>& points, double width) const {
  std::vector<char> free(points.size());
  for (size_t k = 0; k < points.size(); ++k) free[k] = Clearance(points[k]) >= 0.5 * width;
  return LabelFree(points, free, width);
}

std::vector<int> ClearanceSolver::LatticeComponents(const Vec2& origin, double cell, int nx, int nz, double width) const {
  // Clearance capped at r + cell is all the lattice needs: whether a disc
  // fits at a point (>= r), and whether the segment to a neighbour is
  // certainly free (c_p + c_q >= 2 r + cell: clearance is 1-Lipschitz, so
  // it stays >= r along the segment). Sites bucketed by their bounding box
  // grown by the cap, so a point looks only at the sites of its bucket.
  const double r = 0.5 * width, cap = r + cell;
  const double bucket = std::max(cap, 0.25);
  Vec2 lo = origin - Vec2(cap, cap);
  const int bx = int(std::ceil((nx * cell + 2 * cap) / bucket)) + 1, bz = int(std::ceil((nz * cell + 2 * cap) / bucket)) + 1;
  std::vector<std::vector<int>> buckets(size_t(bx) * bz);
  // Clamped before the conversion: an item far outside the floor must not overflow an int.
  auto bucket_of = [&](double v, double o, int count) {
    return int(std::clamp(std::floor((v - o) / bucket), 0.0, double(count - 1)));
  };
  for (int s = 0; s < int(sites_.size()); ++s) {
    Vec2 a = sites_[s].poly[0], b = a;
    for (const auto& v : sites_[s].poly) { a = a.cwiseMin(v); b = b.cwiseMax(v); }
    int x0 = bucket_of(a.x() - cap, lo.x(), bx), x1 = bucket_of(b.x() + cap, lo.x(), bx);
    int z0 = bucket_of(a.y() - cap, lo.y(), bz), z1 = bucket_of(b.y() + cap, lo.y(), bz);
    for (int i = x0; i <= x1; ++i)
      for (int k = z0; k <= z1; ++k) buckets[size_t(i) * bz + k].push_back(s);
  }
  const size_t count = size_t(nx) * nz;
  std::vector<Vec2> points(count);
  std::vector<double> c(count, 0.0);
  for (size_t idx = 0; idx < count; ++idx) {
    const Vec2 p = points[idx] = LatticePoint(origin, cell, nz, idx);
    if (!floor_.Contains(p)) continue;
    double best = cap;
    for (int s : buckets[size_t(bucket_of(p.x(), lo.x(), bx)) * bz + bucket_of(p.y(), lo.y(), bz)])
      best = std::min(best, SiteDistance(p, sites_[s]));
    c[idx] = best;
  }
  // Certified neighbours united; each union labelled once, exactly.
  std::vector<int> root(count);
  std::iota(root.begin(), root.end(), 0);
  auto find = [&](int x) {
    while (root[x] != x) x = root[x] = root[root[x]];
    return x;
  };
  auto join = [&](size_t a, size_t b) {
    if (c[a] >= r && c[b] >= r && c[a] + c[b] >= 2 * r + cell) root[find(int(a))] = find(int(b));
  };
  for (int i = 0; i < nx; ++i)
    for (int k = 0; k < nz; ++k) {
      const size_t idx = size_t(i) * nz + k;
      if (i + 1 < nx) join(idx, idx + nz);
      if (k + 1 < nz) join(idx, idx + 1);
    }
  std::vector<char> rep(count, 0);
  for (size_t k = 0; k < count; ++k) rep[k] = c[k] >= r && find(int(k)) == int(k);
  std::vector<int> rep_labels = LabelFree(points, rep, width);
  std::vector<int> labels(count, -1);
  for (size_t k = 0; k < count; ++k)
    if (c[k] >= r) labels[k] = rep_labels[find(int(k))];
  return labels;
}

std::vector<int> ClearanceSolver::LabelFree(const std::vector<Vec2>& points, const std::vector<char>& free, double width) const {
  // The touch graph at this width (Separated's edges), a spanning forest of
  // it and the edges off the forest: each closes one fundamental cycle, and
  // those span every cycle. Two free points are separated iff some cycle
  // crosses the segment between them an odd number of times, i.e. iff their
  // rays to far away cross some fundamental cycle with different parities.
  // A ray's parity with cycle (i, j) is phi(i) ^ phi(j) ^ x(i, j), x(e) its
  // crossings with edge e and phi(v) the XOR of x along the forest from v's
  // root: one pass over the edges per point.
  const int n = int(sites_.size());
  struct E { int i, j; };
  std::vector<E> edges;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if (gaps_[i][j].distance < width - 1e-9) edges.push_back({i, j});
  std::vector<int> root(n);
  std::iota(root.begin(), root.end(), 0);
  auto find = [&](int x) {
    while (root[x] != x) x = root[x] = root[root[x]];
    return x;
  };
  std::vector<std::vector<std::pair<int, int>>> tree(n);  // (neighbour, edge)
  std::vector<int> off_tree;
  for (int e = 0; e < int(edges.size()); ++e) {
    int a = find(edges[e].i), b = find(edges[e].j);
    if (a == b) { off_tree.push_back(e); continue; }
    root[a] = b;
    tree[edges[e].i].push_back({edges[e].j, e});
    tree[edges[e].j].push_back({edges[e].i, e});
  }
  // Forest order: each site after its parent, with the edge to it.
  std::vector<std::pair<int, int>> order;  // (site, edge from parent; -1 at a root)
  std::vector<int> parent(n, -2);
  for (int s = 0; s < n; ++s) {
    if (parent[s] != -2) continue;
    parent[s] = -1;
    size_t head = order.size();
    order.push_back({s, -1});
    while (head < order.size()) {
      int v = order[head++].first;
      for (const auto& [u, e] : tree[v])
        if (parent[u] == -2) { parent[u] = v; order.push_back({u, e}); }
    }
  }
  // Rays end beyond everything embedded (sites, their reps and gap points;
  // the walls are sites too).
  Vec2 lo = Vec2::Zero(), hi = lo;
  for (const auto& st : sites_)
    for (const auto& v : st.poly) { lo = lo.cwiseMin(v); hi = hi.cwiseMax(v); }
  const double reach = 2 * (hi - lo).norm() + 10;
  // An irrational direction and nudge keep rays off the embedding's
  // vertices (reps and closest points often sit on round coordinates).
  const Vec2 dir = Vec2(0.8191520442889918, 0.5735764363510462) * reach;
  const Vec2 nudge(0.4142135623730951e-7, -0.2360679774997897e-7);
  std::vector<int> labels(points.size(), -1);
  std::map<std::vector<uint64_t>, int> classes;
  std::vector<uint8_t> x(edges.size()), phi(n);
  for (size_t k = 0; k < points.size(); ++k) {
    if (!free[k]) continue;
    const Vec2 a = points[k] + nudge, b = a + dir;
    for (size_t e = 0; e < edges.size(); ++e) {
      const Gap& g = gaps_[edges[e].i][edges[e].j];
      const Vec2 poly[4] = {sites_[edges[e].i].rep, g.p, g.q, sites_[edges[e].j].rep};
      int parity = 0;
      for (int m = 0; m < 3; ++m)
        if (ProperCross(a, b, poly[m], poly[m + 1])) parity ^= 1;
      x[e] = uint8_t(parity);
    }
    for (const auto& [v, e] : order) phi[v] = e < 0 ? 0 : phi[parent[v]] ^ x[e];
    std::vector<uint64_t> signature((off_tree.size() + 63) / 64, 0);
    for (size_t c = 0; c < off_tree.size(); ++c) {
      const E& e = edges[off_tree[c]];
      if (phi[e.i] ^ phi[e.j] ^ x[off_tree[c]]) signature[c / 64] |= uint64_t(1) << (c % 64);
    }
    labels[k] = classes.emplace(std::move(signature), int(classes.size())).first->second;
  }
  return labels;
}

double ClearanceSolver::MaxWidth(const PathEnd& s, const PathEnd& t, double max_width, double tol) const {
  if (Connected(s, t, max_width)) return max_width;
  if (!Connected(s, t, tol)) return 0.0;
  double lo = tol, hi = max_width;
  while (hi - lo > tol) {
    double m = 0.5 * (lo + hi);
    (Connected(s, t, m) ? lo : hi) = m;
  }
  return lo;
}

ClearanceReport ClearanceSolver::Analyze(const PathEnd& s, const PathEnd& t, double width, bool want_path) const {
  ClearanceReport rep;
  rep.connected = Connected(s, t, width);
  rep.max_width = MaxWidth(s, t);
  // The bottleneck: the pair of sites whose gap closes the passage just above
  // the largest width, or the end whose clearance runs out first.
  double above = rep.max_width + 2e-3;
  auto rs = FreeRepresentatives(s, 0.5 * rep.max_width), rt = FreeRepresentatives(t, 0.5 * rep.max_width);
  bool found = false;
  for (const auto& a : rs) {
    for (const auto& b : rt) {
      if (Separated(a, b, rep.max_width)) continue;
      int i = -1, j = -1;
      bool a_free = Clearance(a) >= 0.5 * above, b_free = Clearance(b) >= 0.5 * above;
      if (a_free && b_free && Separated(a, b, above, &i, &j)) {
        rep.bottleneck = 0.5 * (gaps_[i][j].p + gaps_[i][j].q);
        rep.bottleneck_ids = {sites_[i].id, sites_[j].id};
      } else {
        const Vec2& end = a_free ? b : a;
        int nearest = -1;
        Clearance(end, &nearest);
        rep.bottleneck = end;
        rep.bottleneck_ids = {nearest};
      }
      found = true;
      break;
    }
    if (found) break;
  }
  if (!found && !rs.empty()) rep.bottleneck = rs[0];
  if (want_path && rep.connected) {
    rep.path = ShortestPath(s, t, width);
    rep.path_exact = !rep.path.empty();
    for (size_t k = 1; k < rep.path.size(); ++k) rep.path_length += (rep.path[k] - rep.path[k - 1]).norm();
  }
  return rep;
}

bool ClearanceSolver::SegmentFree(const Vec2& a, const Vec2& b, double r) const {
  // Only sites whose box meets the segment's box grown by r can come within r.
  bool blocked = false;
  const Vec2 margin(r, r);
  grid_.ForEachMeeting(a.cwiseMin(b) - margin, a.cwiseMax(b) + margin, [&](int i) {
    const Site& s = sites_[i];
    if (blocked || PointSegmentDistance(s.center, a, b) > s.radius + r) return;  // far from this site
    if (SegmentSiteDistance(a, b, s.poly) < r - 1e-7) blocked = true;
  });
  return !blocked && floor_.Contains(0.5 * (a + b));
}

std::vector<Vec2> ClearanceSolver::ShortestPath(const PathEnd& s, const PathEnd& t, double width) const {
  const double r = 0.5 * width;
  auto starts = FreeRepresentatives(s, r), goals = FreeRepresentatives(t, r);
  if (starts.empty() || goals.empty()) return {};
  for (double step_deg : {30.0, 10.0}) {
    const double step = DegToRad(step_deg);
    const double rr = r + 1e-5;
    std::vector<Vec2> nodes;
    auto arc = [&](const Vec2& v, double a0, double sweep) {
      int m = std::max(1, int(std::ceil(sweep / step - 1e-9)));
      double st = sweep / m;
      nodes.push_back(v + rr * Vec2(std::cos(a0), std::sin(a0)));
      for (int k = 0; k < m; ++k) {
        double a = a0 + (k + 0.5) * st;
        nodes.push_back(v + rr / std::cos(0.5 * st) * Vec2(std::cos(a), std::sin(a)));
      }
      nodes.push_back(v + rr * Vec2(std::cos(a0 + sweep), std::sin(a0 + sweep)));
    };
    for (const auto& site : sites_) {
      if (site.poly.size() == 2) continue;
      const auto& p = site.poly;  // CCW
      for (size_t k = 0; k < p.size(); ++k) {
        Vec2 e0 = p[k] - p[(k + p.size() - 1) % p.size()], e1 = p[(k + 1) % p.size()] - p[k];
        Vec2 n0 = Vec2(e0.y(), -e0.x()).normalized(), n1 = Vec2(e1.y(), -e1.x()).normalized();
        double a0 = std::atan2(n0.y(), n0.x());
        double sweep = std::atan2(Cross(n0, n1), n0.dot(n1));
        if (sweep < 0) sweep += 2 * kPi;
        arc(p[k], a0, sweep);
      }
    }
    const auto& fv = floor_.vertices();
    for (size_t k = 0; k < fv.size(); ++k) {
      Vec2 e0 = fv[k] - fv[(k + fv.size() - 1) % fv.size()], e1 = fv[(k + 1) % fv.size()] - fv[k];
      Vec2 in0 = Vec2(-e0.y(), e0.x()).normalized(), in1 = Vec2(-e1.y(), e1.x()).normalized();
      if (floor_.IsReflex(k)) {
        double a0 = std::atan2(in0.y(), in0.x());
        double sweep = std::atan2(Cross(in0, in1), in0.dot(in1));
        if (sweep > 0) sweep -= 2 * kPi;  // reflex: turn clockwise
        arc(fv[k], a0 + sweep, -sweep);
      } else {
        Vec2 bis = (in0 + in1).normalized();
        double half = 0.5 * std::acos(std::clamp(-e0.normalized().dot(e1.normalized()), -1.0, 1.0));
        nodes.push_back(fv[k] + rr / std::max(1e-6, std::sin(half)) * bis);
      }
    }
    std::vector<Vec2> all;
    std::vector<int> kind;  // 0 node, 1 start, 2 goal
    for (const auto& p : starts) { all.push_back(p); kind.push_back(1); }
    for (const auto& p : goals) { all.push_back(p); kind.push_back(2); }
    for (const auto& p : nodes)
      if (Clearance(p) >= r - 1e-9) { all.push_back(p); kind.push_back(0); }
    size_t n = all.size();
    std::vector<int> prev(n, -1);
    std::vector<bool> closed(n, false);
    // The heuristic (straight to the nearest goal), once per node.
    std::vector<double> h(n, std::numeric_limits<double>::infinity());
    for (size_t i = 0; i < n; ++i)
      for (const auto& g : goals) h[i] = std::min(h[i], (all[i] - g).norm());
    // A* with lazy edge checks: an edge u-v enters the queue unchecked and
    // is tested for clearance only when it comes first, as the edge that
    // would settle v. The segment tests were most of a crowded room's path
    // planning, and most of them were for edges a shorter route made moot.
    struct Entry {
      double f, g;
      int u, v;  // u = -1: v is a start
      bool operator>(const Entry& o) const { return f > o.f; }
    };
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
    for (size_t i = 0; i < n; ++i)
      if (kind[i] == 1) open.push({h[i], 0.0, -1, int(i)});
    int reached = -1;
    while (!open.empty()) {
      const Entry e = open.top();
      open.pop();
      if (closed[e.v]) continue;
      if (e.u >= 0 && !SegmentFree(all[e.u], all[e.v], r)) continue;
      const size_t u = size_t(e.v);
      closed[u] = true;
      prev[u] = e.u;
      if (kind[u] == 2) { reached = int(u); break; }
      for (size_t v = 0; v < n; ++v) {
        if (closed[v] || kind[v] == 1) continue;
        // Edges only to nodes within reach (and always to a goal): in a
        // crowded room the full visibility graph is quadratic for a path that
        // only steers the surrogate; the exact verdict never uses it.
        double len = (all[u] - all[v]).norm();
        if (kind[v] != 2 && kind[u] != 1 && len > kNeighbourReach) continue;
        open.push({e.g + len + h[v], e.g + len, int(u), int(v)});
      }
    }
    if (reached >= 0) {
      std::vector<Vec2> path;
      for (int v = reached; v >= 0; v = prev[v]) path.push_back(all[v]);
      std::reverse(path.begin(), path.end());
      return path;
    }
  }
  return {};
}

}  // namespace f2s
