#include "solver/top_arrangement.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "geometry/sat.h"

namespace f2s {

namespace {

constexpr double kInset = 0.001;   // inside the top's edge, clear of the check's tolerance
constexpr double kClear = 0.002;   // apart after a push
constexpr int kSweeps = 200;

// A child on its parent's top, in the parent's frame.
struct OnTop {
  int item;
  double u, v, yaw;  // centre and yaw relative to the parent
  double hw, hd;
  double ex() const { return hw * std::fabs(std::cos(yaw)) + hd * std::fabs(std::sin(yaw)); }
  double ez() const { return hw * std::fabs(std::sin(yaw)) + hd * std::fabs(std::cos(yaw)); }
  Box Footprint() const { return Box{Pose2<double>{u, v, yaw}, hw, hd}; }
};

int Parent(const Scene& scene, int i) {
  const Item& it = scene.furniture[i];
  if (it.placement.kind != PlacementKind::kOn) return -1;
  int p = scene.ItemIndex(it.placement.parent);
  return p == i ? -1 : p;
}

double Overhang(const OnTop& c, double hw, double hd) {
  return std::max(0.0, std::fabs(c.u) + c.ex() - hw) + std::max(0.0, std::fabs(c.v) + c.ez() - hd);
}

// Overlap between siblings (all rest on the one top: the solver sets every
// on: item there), plus overhang off the top.
double Misfit(const std::vector<OnTop>& kids, double hw, double hd) {
  double sum = 0;
  for (size_t i = 0; i < kids.size(); ++i) {
    sum += Overhang(kids[i], hw, hd);
    for (size_t j = i + 1; j < kids.size(); ++j)
      sum += std::max(0.0, BoxBoxPenetration(kids[i].Footprint(), kids[j].Footprint()));
  }
  return sum;
}

void Clamp(OnTop* c, double hw, double hd) {
  double mu = hw - c->ex() - kInset, mv = hd - c->ez() - kInset;
  c->u = mu > 0 ? std::clamp(c->u, -mu, mu) : 0.0;
  c->v = mv > 0 ? std::clamp(c->v, -mv, mv) : 0.0;
}

void Arrange(std::vector<OnTop>* kids, double hw, double hd) {
  for (auto& c : *kids) Clamp(&c, hw, hd);
  for (int sweep = 0; sweep < kSweeps; ++sweep) {
    bool pushed = false;
    for (size_t i = 0; i < kids->size(); ++i)
      for (size_t j = i + 1; j < kids->size(); ++j) {
        OnTop &a = (*kids)[i], &b = (*kids)[j];
        if (BoxBoxPenetration(a.Footprint(), b.Footprint()) <= 1e-4) continue;
        Vec2 push = ConvexSeparation(BoxPolygon(a.Footprint()), BoxPolygon(b.Footprint()));
        Vec2 half = 0.5 * push + 0.5 * kClear * push.normalized();
        a.u -= half.x(), a.v -= half.y();
        b.u += half.x(), b.v += half.y();
        Clamp(&a, hw, hd);
        Clamp(&b, hw, hd);
        pushed = true;
      }
    if (!pushed) break;
  }
}

}  // namespace

void ArrangeOnTops(const Scene& scene, const std::vector<int>& root, std::vector<BoxShape>* relatives) {
  const size_t n = scene.furniture.size();
  std::vector<BoxShape>& rel = *relatives;
  // Children grouped by parent, parents nearer the root first, so an item
  // moved on its parent carries its own children before they are arranged.
  std::vector<int> depth(n, 0);
  for (size_t i = 0; i < n; ++i)
    for (int p = Parent(scene, int(i)), guard = 0; p >= 0 && guard < 16; p = Parent(scene, p), ++guard) ++depth[i];
  std::map<std::pair<int, int>, std::vector<int>> groups;  // (parent's depth, parent) -> children
  for (size_t i = 0; i < n; ++i) {
    int p = Parent(scene, int(i));
    if (p >= 0 && root[i] != int(i)) groups[{depth[p], p}].push_back(int(i));
  }
  for (const auto& [key, members] : groups) {
    const int p = key.second;
    // The parent's top in the root's frame.
    Pose2<double> top = root[p] == p ? Pose2<double>{0, 0, 0} : Pose2<double>{rel[p].ox, rel[p].oz, rel[p].dyaw};
    const double hw = 0.5 * scene.furniture[p].dimensions.x(), hd = 0.5 * scene.furniture[p].dimensions.z();
    std::vector<OnTop> kids;
    for (int i : members) {
      Vec2 c = top.ToLocal(Vec2(rel[i].ox, rel[i].oz));
      kids.push_back({i, c.x(), c.y(), rel[i].dyaw - top.phi, rel[i].hw, rel[i].hd});
    }
    std::vector<OnTop> arranged = kids;
    Arrange(&arranged, hw, hd);
    if (Misfit(arranged, hw, hd) >= Misfit(kids, hw, hd) - 1e-9) continue;
    for (size_t k = 0; k < kids.size(); ++k) {
      Vec2 delta = top.ToWorld(arranged[k].u, arranged[k].v) - top.ToWorld(kids[k].u, kids[k].v);
      if (delta.norm() == 0) continue;
      // The item and everything resting on it move together.
      for (size_t j = 0; j < n; ++j) {
        bool carried = int(j) == kids[k].item;
        for (int q = Parent(scene, int(j)), guard = 0; !carried && q >= 0 && guard < 16; q = Parent(scene, q), ++guard)
          carried = q == kids[k].item;
        if (!carried) continue;
        rel[j].ox += delta.x();
        rel[j].oz += delta.y();
      }
    }
  }
}

}  // namespace f2s
