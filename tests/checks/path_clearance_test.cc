// path_clearance: corridors whose exact clear width is known by hand, the
// bottleneck and its offenders, detours, L-shaped rooms, door path ends.
//
// Most scenes use the 6 x 4 m room x in [-3, 3], z in [-2, 2] and the path
// ends point:[-2, 0] -> point:[2, 0]: each end has 1.0 m to the nearest wall,
// so it admits any width up to 2.0 m and never is the bottleneck below that.
#include <cmath>
#include <map>

#include "tests/checks/check_support.h"

namespace f2s {
namespace {

using namespace f2s_test;

// The bisection stops within 1 mm; widths are asserted to 2 mm.
constexpr double kWidthTol = 2e-3;

Json Room6x4() { return RectRoomStructure(6.0, 4.0, 0.1); }

Json Path(double width, const std::string& from = "point:[-2, 0]", const std::string& to = "point:[2, 0]") {
  return Json{{"criterion", "E1"}, {"kind", "path_clearance"}, {"from", from}, {"to", to}, {"min_width_m", width}};
}

double PolylineLength(const Json& path) {
  double len = 0;
  for (size_t k = 1; k < path.size(); ++k)
    len += std::hypot(path[k][0].get<double>() - path[k - 1][0].get<double>(),
                      path[k][1].get<double>() - path[k - 1][1].get<double>());
  return len;
}

// Two boxes across the room, one on each long wall, leaving z in [-0.4, 0.4]
// at x in [-0.25, 0.25]: the only route is a 0.80 m gap.
Json TwoBoxGap() {
  return SceneJson(Room6x4(), Json::array({Floor("box_north", 0, -1.2, 0.5, 1.6, 1.0),    // z in [-2, -0.4]
                                           Floor("box_south", 0, 1.2, 0.5, 1.6, 1.0)}));  // z in [0.4, 2]
}

TEST(PathClearance, GapOfEightyCentimetresFailsAtCirculationWidth) {
  CheckResult r = CheckOne(TwoBoxGap(), Path(0.914));
  EXPECT_TRUE(r.fail());
  EXPECT_EQ(r.relation, ">=");
  EXPECT_NEAR(r.threshold, 0.914, 1e-12);
  // measured = the widest passage, 0.80 (bisection from below, 1 mm).
  EXPECT_NEAR(r.measured, 0.80, kWidthTol);
  EXPECT_NEAR(r.data["max_width_m"].get<double>(), 0.80, kWidthTol);
  EXPECT_NEAR(r.margin, 0.80 - 0.914, kWidthTol);
  // The bottleneck is the middle of the gap: z = 0, between the boxes' faces.
  EXPECT_NEAR(r.data["bottleneck"][1].get<double>(), 0.0, 1e-6);
  EXPECT_LE(std::fabs(r.data["bottleneck"][0].get<double>()), 0.25 + 1e-9);
  EXPECT_THAT(r.offenders, UnorderedElementsAre("box_north", "box_south"));
  EXPECT_TRUE(r.data["path"].empty());
}

TEST(PathClearance, GapOfEightyCentimetresPassesAtSeventy) {
  CheckResult r = CheckOne(TwoBoxGap(), Path(0.70));
  EXPECT_TRUE(r.pass()) << r.detail;
  EXPECT_NEAR(r.data["max_width_m"].get<double>(), 0.80, kWidthTol);
  EXPECT_NEAR(r.measured, 0.80, kWidthTol);  // the passage, not the threshold
  EXPECT_GE(r.margin, 0.0);
  // 0.10 m of slack: no offenders (they are named within 5 cm of the threshold).
  EXPECT_THAT(r.offenders, IsEmpty());
  // The straight line z = 0 runs through the middle of the gap with 0.40 m
  // to either box, more than the 0.35 m radius: the path is that line.
  ASSERT_GE(r.data["path"].size(), 2u);
  EXPECT_NEAR(r.data["path_length_m"].get<double>(), 4.0, 1e-6);
  EXPECT_NEAR(PolylineLength(r.data["path"]), 4.0, 1e-6);
  EXPECT_NEAR(r.data["path"].front()[0].get<double>(), -2.0, 1e-6);
  EXPECT_NEAR(r.data["path"].back()[0].get<double>(), 2.0, 1e-6);
}

TEST(PathClearance, JustBelowAndAboveTheGap) {
  EXPECT_TRUE(CheckOne(TwoBoxGap(), Path(0.795)).pass());
  EXPECT_TRUE(CheckOne(TwoBoxGap(), Path(0.805)).fail());
}

TEST(PathClearance, GapBetweenABoxAndAWall) {
  // One box from the north wall to z = 1.25: 0.75 m to the south wall.
  Json scene = SceneJson(Room6x4(), Json::array({Floor("cabinet", 0, -0.375, 0.5, 3.25, 1.0)}));  // z in [-2, 1.25]
  CheckResult fail = CheckOne(scene, Path(0.914));
  EXPECT_TRUE(fail.fail());
  EXPECT_NEAR(fail.measured, 0.75, kWidthTol);
  EXPECT_NEAR(fail.data["max_width_m"].get<double>(), 0.75, kWidthTol);
  // Bottleneck halfway between the box's south face and the wall.
  EXPECT_NEAR(fail.data["bottleneck"][1].get<double>(), 1.625, 1e-6);
  EXPECT_THAT(fail.offenders, UnorderedElementsAre("cabinet", "wall"));
  CheckResult pass = CheckOne(scene, Path(0.70));
  EXPECT_TRUE(pass.pass());
  EXPECT_NEAR(pass.measured, 0.75, kWidthTol);
  // The 0.70 m disc goes round the box: its centre passes z >= 1.25 + 0.35.
  double deepest = 0;
  for (const auto& p : pass.data["path"]) deepest = std::max(deepest, p[1].get<double>());
  EXPECT_GE(deepest, 1.60 - 1e-3);
  EXPECT_GT(pass.data["path_length_m"].get<double>(), 4.0);
}

TEST(PathClearance, DiagonalGapBetweenTwoCorners) {
  // box_a touches the north wall with its south-east corner at (0, -0.3);
  // box_b touches the south wall with its north-west corner at (0.5, 0.4).
  // The corners are the closest points: the gap is sqrt(0.5^2 + 0.7^2).
  Json scene = SceneJson(Room6x4(), Json::array({Floor("box_a", -0.5, -1.15, 1.0, 1.7, 1.0),   // x [-1, 0], z [-2, -0.3]
                                                 Floor("box_b", 1.0, 1.2, 1.0, 1.6, 1.0)}));  // x [0.5, 1.5], z [0.4, 2]
  const double gap = std::sqrt(0.25 + 0.49);  // 0.860233
  CheckResult fail = CheckOne(scene, Path(0.914));
  EXPECT_TRUE(fail.fail());
  EXPECT_NEAR(fail.data["max_width_m"].get<double>(), gap, kWidthTol);
  EXPECT_NEAR(fail.measured, gap, kWidthTol);
  // The bottleneck is the midpoint of the two corners.
  EXPECT_NEAR(fail.data["bottleneck"][0].get<double>(), 0.25, 1e-6);
  EXPECT_NEAR(fail.data["bottleneck"][1].get<double>(), 0.05, 1e-6);
  EXPECT_THAT(fail.offenders, UnorderedElementsAre("box_a", "box_b"));
  CheckResult pass = CheckOne(scene, Path(0.80));
  EXPECT_TRUE(pass.pass());
  EXPECT_NEAR(pass.data["max_width_m"].get<double>(), gap, kWidthTol);
  EXPECT_FALSE(pass.data["path"].empty());
}

TEST(PathClearance, BlockedEntirely) {
  // A partition from wall to wall: no width passes; the widest passage is 0.
  Json scene = SceneJson(Room6x4(), Json::array({Floor("partition", 0, 0, 0.5, 4.0, 2.0)}));
  CheckResult r = CheckOne(scene, Path(0.70));
  EXPECT_TRUE(r.fail());
  EXPECT_NEAR(r.data["max_width_m"].get<double>(), 0.0, 1e-12);
  EXPECT_NEAR(r.measured, 0.0, 1e-12);
  EXPECT_NEAR(r.margin, -0.70, 1e-12);
  EXPECT_TRUE(r.data["path"].empty());
  EXPECT_THAT(r.offenders, ::testing::Contains("partition"));
}

TEST(PathClearance, BlockedEntirelyOffCentre) {
  // The same partition, the ends off the partition's centre line.
  Json scene = SceneJson(Room6x4(), Json::array({Floor("partition", 0.3, 0, 0.5, 4.0, 2.0)}));
  CheckResult r = CheckOne(scene, Path(0.70, "point:[-2, 0.37]", "point:[2, -0.81]"));
  EXPECT_TRUE(r.fail());
  EXPECT_NEAR(r.data["max_width_m"].get<double>(), 0.0, 1e-12);
}

TEST(PathClearance, NarrowDirectRouteWideDetour) {
  // Two boxes leave 0.60 m on the straight line z = 0, and each leaves 1.0 m
  // to its wall: at 0.914 the path goes round box_a (or box_b) instead.
  Json scene = SceneJson(Room6x4(), Json::array({Floor("box_a", 0, -0.65, 0.6, 0.7, 1.0),   // z [-1, -0.3]
                                                 Floor("box_b", 0, 0.65, 0.6, 0.7, 1.0)}));  // z [0.3, 1]
  CheckResult r = CheckOne(scene, Path(0.914));
  EXPECT_TRUE(r.pass()) << r.detail;
  EXPECT_NEAR(r.data["max_width_m"].get<double>(), 1.0, kWidthTol);
  EXPECT_NEAR(r.measured, 1.0, kWidthTol);
  // The shortest path of a disc of radius 0.457 round box_a's north corners
  // C1 (-0.3, -1) and C2 (0.3, -1): tangent P -> circle(C1), arc to the top,
  // 0.6 m along z = -1.457, arc, tangent to Q, symmetric.
  const double rr = 0.457;
  const double d = std::hypot(1.7, 1.0);                  // |P - C1|
  const double tangent = std::sqrt(d * d - rr * rr);
  const double to_top = std::acos(-1.0 / d);              // angle C1->P to C1->(0,-1)
  const double arc = rr * (to_top - std::acos(rr / d));
  const double exact = 2 * (tangent + arc) + 0.6;         // 5.137
  double len = r.data["path_length_m"].get<double>();
  EXPECT_GT(len, 4.0 + 1.0);  // much longer than the straight line
  // The visibility graph turns on circumscribed arc vertices: a little longer.
  EXPECT_GE(len, exact - 1e-3);
  EXPECT_LE(len, exact + 0.03);
  EXPECT_NEAR(PolylineLength(r.data["path"]), len, 1e-9);
  double farthest = 0;
  for (const auto& p : r.data["path"]) farthest = std::max(farthest, std::fabs(p[1].get<double>()));
  EXPECT_GE(farthest, 1.0 + rr - 1e-3);  // out past the box, not through the gap
  // The straight route alone would pass at 0.55.
  CheckResult narrow = CheckOne(scene, Path(0.55));
  EXPECT_TRUE(narrow.pass());
  EXPECT_NEAR(narrow.data["path_length_m"].get<double>(), 4.0, 1e-6);
}

TEST(PathClearance, LShapedRoomTurnsTheCorner) {
  // The L of the dsl tests: [-2, 2]^2 without the south-east quadrant; the
  // reflex corner is (0, 0). From the north leg's east end to the west
  // leg's south end the straight line crosses the notch.
  Json scene = SceneJson(LRoomStructure());
  const Vec2 p(1.2, -1.0), q(-1.0, 1.2);
  CheckResult r = CheckOne(scene, Path(0.914, "point:[1.2, -1]", "point:[-1, 1.2]"));
  EXPECT_TRUE(r.pass()) << r.detail;
  // Round the reflex corner at radius 0.457: two tangents and the arc
  // between them, on the side away from the notch.
  const double rr = 0.457;
  const double dp = p.norm(), dq = q.norm();
  const double sweep = 2 * kPi - std::acos(p.dot(q) / (dp * dq));  // the long way round (0,0)
  const double arc = rr * (sweep - std::acos(rr / dp) - std::acos(rr / dq));
  const double exact = std::sqrt(dp * dp - rr * rr) + std::sqrt(dq * dq - rr * rr) + arc;  // 3.342
  double len = r.data["path_length_m"].get<double>();
  EXPECT_GT(len, (p - q).norm() + 0.1);  // 3.111 straight
  EXPECT_GE(len, exact - 1e-3);
  EXPECT_LE(len, exact + 0.03);
  // No vertex and no segment midpoint in the notch x > 0, z > 0.
  const Json& path = r.data["path"];
  for (size_t k = 0; k < path.size(); ++k) {
    Vec2 a(path[k][0].get<double>(), path[k][1].get<double>());
    EXPECT_FALSE(a.x() > 1e-9 && a.y() > 1e-9) << a.transpose();
    if (k + 1 < path.size()) {
      Vec2 b(path[k + 1][0].get<double>(), path[k + 1][1].get<double>());
      Vec2 m = 0.5 * (a + b);
      EXPECT_FALSE(m.x() > 1e-9 && m.y() > 1e-9) << m.transpose();
      // Every segment keeps the disc off the reflex corner.
      EXPECT_GE(PointSegmentDistance(Vec2::Zero(), a, b), rr - 1e-4);
    }
  }
  // Each leg is 2.0 m wide; the ends have 0.8 m to the nearest wall (the
  // east wall, the south wall), so the widest disc that starts and ends there is 1.6.
  EXPECT_NEAR(r.data["max_width_m"].get<double>(), 1.6, kWidthTol);
}

TEST(PathClearance, LShapedRoomNarrowLeg) {
  // A box in the west leg leaves 0.6 m to the west wall and touches the
  // notch wall x = 0: the corner must be turned through 0.6 m.
  Json scene = SceneJson(LRoomStructure(), Json::array({Floor("dresser", -0.7, 1.0, 1.4, 0.6, 1.0)}));  // x [-1.4, 0]
  // The west-leg end (-1, 1.65) has 0.35 m to the dresser and the south wall.
  CheckResult fail = CheckOne(scene, Path(0.914, "point:[1.2, -1]", "point:[-1, 1.65]"));
  EXPECT_TRUE(fail.fail());
  EXPECT_NEAR(fail.data["max_width_m"].get<double>(), 0.6, kWidthTol);
  EXPECT_THAT(fail.offenders, UnorderedElementsAre("dresser", "wall"));
  EXPECT_TRUE(CheckOne(scene, Path(0.5, "point:[1.2, -1]", "point:[-1, 1.65]")).pass());
}

TEST(PathClearance, DoorEndIsASegmentAcrossTheDoor) {
  // A door in the west wall of the 6 x 4 room, 0.9 wide at z = 0. The path
  // end is the segment across it at depth w/2 + 1 cm.
  Json rs = Room6x4();
  rs.push_back(OpeningEntry("door_main", "door", -3.05, 0, 0.9, 0, 2.1, 90));
  Json scene = SceneJson(rs, Json::array({Floor("box_north", 0, -1.2, 0.5, 1.6, 1.0), Floor("box_south", 0, 1.2, 0.5, 1.6, 1.0)}));
  CheckResult r = CheckOne(scene, Path(0.70, "door:door_main", "point:[2, 0]"));
  EXPECT_TRUE(r.pass()) << r.detail;
  ASSERT_FALSE(r.data["path"].empty());
  // Starts on the segment x = -3 + 0.35 + 0.01, z in [-0.45, 0.45].
  EXPECT_NEAR(r.data["path"].front()[0].get<double>(), -3 + 0.36, 1e-6);
  EXPECT_LE(std::fabs(r.data["path"].front()[1].get<double>()), 0.45 + 1e-9);
  // The end segment sits at the depth for the requested width (0.36 m) and
  // admits no disc wider than 0.72; the widest passage is measured with ends
  // made for each trial width: the 0.80 gap, and 0.10 of slack names no one.
  EXPECT_NEAR(r.data["max_width_m"].get<double>(), 0.80, kWidthTol);
  EXPECT_NEAR(r.measured, 0.80, kWidthTol);
  EXPECT_NEAR(r.data["bottleneck"][1].get<double>(), 0.0, 1e-6);
  EXPECT_THAT(r.offenders, IsEmpty());
  // Just above the requested width: the gap (not the wall at the door) is named.
  CheckResult tight = CheckOne(scene, Path(0.77, "door:door_main", "point:[2, 0]"));
  EXPECT_TRUE(tight.pass());
  EXPECT_NEAR(tight.data["max_width_m"].get<double>(), 0.80, kWidthTol);
  EXPECT_THAT(tight.offenders, UnorderedElementsAre("box_north", "box_south"));
  // At 0.914 the end is 0.467 m deep and the 0.80 gap is the bottleneck.
  CheckResult fail = CheckOne(scene, Path(0.914, "door:door_main", "point:[2, 0]"));
  EXPECT_TRUE(fail.fail());
  EXPECT_NEAR(fail.data["max_width_m"].get<double>(), 0.80, kWidthTol);
  EXPECT_THAT(fail.offenders, UnorderedElementsAre("box_north", "box_south"));
}

TEST(PathClearance, ItemEndUsesItsFrontAccessSide) {
  // A desk against the east wall facing west; the path ends at its front.
  Json scene = SceneJson(Room6x4(), Json::array({Floor("desk", 2.7, 0, 1.2, 0.6, 0.75, 270)}));
  CheckResult r = CheckOne(scene, Path(0.914, "point:[-2, 0]", "desk"));
  EXPECT_TRUE(r.pass()) << r.detail;
  // Front face x = 2.4; the end segment is max(0.3, 0.457 + 0.01) in front.
  EXPECT_NEAR(r.data["path"].back()[0].get<double>(), 2.4 - 0.467, 1e-6);
  EXPECT_NEAR(r.data["path_length_m"].get<double>(), 2.4 - 0.467 + 2.0, 1e-6);
  // Nothing narrows the way: the widest disc is the start point's 2.0 m
  // (1.0 to the west wall), and nobody is named.
  EXPECT_NEAR(r.data["max_width_m"].get<double>(), 2.0, kWidthTol);
  EXPECT_THAT(r.offenders, IsEmpty());
}

TEST(PathClearance, WithoutPathsPassFailIsTheSame) {
  Case c = Load(TwoBoxGap(), Doc(Json::array({With(Path(0.914), "id", "narrow"), With(Path(0.70), "id", "wide")})));
  for (const char* id : {"narrow", "wide"}) {
    CheckResult with = RunCheck(c, id, "", true), without = RunCheck(c, id, "", false);
    EXPECT_EQ(with.status, without.status) << id;
    EXPECT_NEAR(with.measured, without.measured, 1e-12) << id;
    EXPECT_TRUE(without.data["path"].empty()) << id;
  }
}

TEST(ClearanceSolver, ParityPredicateAgreesWithHandWidths) {
  // The solver on its own: a 1.0 m corridor between two boxes in a 4 x 4 floor.
  Polygon floor({{-2, -2}, {2, -2}, {2, 2}, {-2, 2}});
  std::vector<ClearanceObstacle> obs = {
      {{{-0.2, -2}, {0.2, -2}, {0.2, -0.5}, {-0.2, -0.5}}, 0},
      {{{-0.2, 0.5}, {0.2, 0.5}, {0.2, 2}, {-0.2, 2}}, 1},
  };
  ClearanceSolver solver(floor, obs);
  PathEnd s = PathEnd::Point({-1.2, 0}), t = PathEnd::Point({1.2, 0});
  EXPECT_TRUE(solver.Connected(s, t, 0.99));
  EXPECT_FALSE(solver.Connected(s, t, 1.01));
  EXPECT_NEAR(solver.MaxWidth(s, t), 1.0, 1e-3);
  // Both ends on the same side: always connected below their clearance.
  EXPECT_TRUE(solver.Connected(s, PathEnd::Point({-1.2, 1.0}), 1.5));
  EXPECT_NEAR(solver.Clearance({-1.2, 0}), 0.8, 1e-12);  // to the west wall
}

}  // namespace
}  // namespace f2s

namespace f2s {
namespace {

// A deterministic LCG for the randomized scenes below.
struct Lcg {
  uint64_t s;
  double U(double lo, double hi) {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * double(s >> 11) / 9007199254740992.0;
  }
};

// Random boxes (`min_boxes` + scene % `spread` of them, sides 0.1 to
// `max_side`) in a 4 x 4 square (odd scenes) or an L floor (even ones).
ClearanceSolver RandomScene(Lcg* g, int scene, int min_boxes, int spread, double max_side) {
  Polygon floor = scene % 2 ? Polygon({{-2, -2}, {2, -2}, {2, 2}, {-2, 2}})
                            : Polygon({{-2, -2}, {2, -2}, {2, 0}, {0, 0}, {0, 2}, {-2, 2}});
  std::vector<ClearanceObstacle> obs;
  for (int k = 0; k < min_boxes + scene % spread; ++k) {
    Box b{Pose2<double>{g->U(-1.8, 1.8), g->U(-1.8, 1.8), g->U(0, kPi)}, g->U(0.1, max_side), g->U(0.1, max_side)};
    auto c = b.Corners();
    obs.push_back({{c[0], c[1], c[2], c[3]}, k});
  }
  return ClearanceSolver(floor, obs);
}

TEST(ClearanceSolver, SegmentEndAgreesWithItsSampledPoints) {
  // A segment end connects iff some point of it does. Point ends use only
  // the clearance at the point; segment ends use the exact blocked
  // intervals along the segment (capsule chords). Random boxes in a square
  // and an L floor; 0.5 mm samples can only miss free pieces shorter than that.
  Lcg g{7};
  int compared = 0, connected = 0;
  for (int scene = 0; scene < 60; ++scene) {
    ClearanceSolver solver = RandomScene(&g, scene, 2, 6, 0.6);
    Vec2 a(g.U(-1.9, 1.9), g.U(-1.9, 1.9));
    Vec2 b = a + Vec2(g.U(-0.5, 0.5), g.U(-0.5, 0.5));
    PathEnd t = PathEnd::Point({g.U(-1.9, 1.9), g.U(-1.9, 1.9)});
    for (double w : {0.3, 0.6, 0.9}) {
      bool seg = solver.Connected(PathEnd{{{a, b}}}, t, w);
      bool any = false;
      const int n = int(std::ceil((b - a).norm() / 5e-4));
      for (int k = 0; k <= n && !any; ++k) any = solver.Connected(PathEnd::Point(a + (b - a) * (double(k) / n)), t, w);
      EXPECT_EQ(seg, any) << "scene " << scene << " width " << w;
      ++compared;
      connected += seg;
    }
  }
  EXPECT_GT(connected, 20);  // the sample exercises both answers
  EXPECT_LT(connected, compared - 20);
}

TEST(ClearanceSolver, ComponentLabelsAgreeWithThePairwisePredicate) {
  // Two points share a label exactly when Connected joins them; -1 exactly
  // where the disc does not fit. Random boxes in a square and an L floor.
  Lcg g{11};
  int pairs = 0, joined = 0;
  for (int scene = 0; scene < 40; ++scene) {
    ClearanceSolver solver = RandomScene(&g, scene, 5, 7, 0.7);
    std::vector<Vec2> pts;
    for (int k = 0; k < 20; ++k) pts.push_back({g.U(-1.9, 1.9), g.U(-1.9, 1.9)});
    for (double w : {0.3, 0.6}) {
      std::vector<int> labels = solver.ComponentLabels(pts, w);
      for (size_t a = 0; a < pts.size(); ++a) {
        EXPECT_EQ(labels[a] < 0, solver.Clearance(pts[a]) < 0.5 * w) << "scene " << scene;
        for (size_t b = a + 1; b < pts.size(); ++b) {
          if (labels[a] < 0 || labels[b] < 0) continue;
          bool c = solver.Connected(PathEnd::Point(pts[a]), PathEnd::Point(pts[b]), w);
          EXPECT_EQ(labels[a] == labels[b], c) << "scene " << scene << " width " << w;
          ++pairs;
          joined += c;
        }
      }
    }
  }
  EXPECT_GT(joined, 100);  // the sample exercises both answers
  EXPECT_LT(joined, pairs - 100) << joined << " of " << pairs;
}


TEST(ClearanceSolver, LatticeComponentsAgreeWithComponentLabels) {
  // The lattice shortcut (certified neighbours share a label untested)
  // labels every lattice point as the point-by-point labelling does, up to
  // renaming: the same partition, the same points where no disc fits.
  Lcg g{5};
  for (int scene = 0; scene < 30; ++scene) {
    ClearanceSolver solver = RandomScene(&g, scene, 4, 8, 0.8);
    const double cell = 0.07;
    const int n = int(std::ceil(4.0 / cell));
    std::vector<Vec2> pts;
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < n; ++k) pts.push_back(Vec2(-2, -2) + Vec2((i + 0.5) * cell, (k + 0.5) * cell));
    for (double w : {0.3, 0.5, 0.8}) {
      std::vector<int> a = solver.LatticeComponents({-2, -2}, cell, n, n, w), b = solver.ComponentLabels(pts, w);
      ASSERT_EQ(a.size(), b.size());
      std::map<int, int> ab, ba;
      for (size_t k = 0; k < a.size(); ++k) {
        ASSERT_EQ(a[k] < 0, b[k] < 0) << "scene " << scene << " point " << k;
        if (a[k] < 0) continue;
        EXPECT_EQ(ab.emplace(a[k], b[k]).first->second, b[k]) << "scene " << scene << " width " << w;
        EXPECT_EQ(ba.emplace(b[k], a[k]).first->second, a[k]) << "scene " << scene << " width " << w;
      }
    }
  }
}

}  // namespace
}  // namespace f2s
