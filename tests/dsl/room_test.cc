// Derived room geometry against hand-computed numbers: floor polygons from
// walls' inner faces, openings on their walls, hinges and swing sectors.
#include <gtest/gtest.h>

#include <algorithm>

#include "dsl/room.h"
#include "dsl/scene_io.h"
#include "tests/dsl/test_support.h"

namespace f2s {
namespace {

using f2s_test::FixturePath;
using f2s_test::SourcePath;

// Does the polygon have a vertex at p?
bool HasVertex(const Polygon& poly, const Vec2& p, double tol = 1e-9) {
  for (const auto& v : poly.vertices())
    if ((v - p).norm() < tol) return true;
  return false;
}

void ExpectRectangle(const Polygon& poly, double x0, double z0, double x1, double z1) {
  ASSERT_EQ(poly.size(), 4u);
  EXPECT_TRUE(HasVertex(poly, {x0, z0}));
  EXPECT_TRUE(HasVertex(poly, {x1, z0}));
  EXPECT_TRUE(HasVertex(poly, {x1, z1}));
  EXPECT_TRUE(HasVertex(poly, {x0, z1}));
  EXPECT_NEAR(poly.Area(), (x1 - x0) * (z1 - z0), 1e-9);
}

RoomModel Build(const Json& j) {
  Scene s = SceneFromJson(j, "test");
  return BuildRoom(s, "test");
}

TEST(RoomFloor, RectangleFromInnerFaces) {
  // Walls 0.2 m thick centred 0.1 m outside the inner faces x = +-2, z = +-1.5.
  RoomModel room = Build(f2s_test::SceneJson(f2s_test::RectRoomStructure(4.0, 3.0, 0.2)));
  ExpectRectangle(room.floor, -2, -1.5, 2, 1.5);  // 12 m2; the centre lines would give 4.2 x 3.2
  EXPECT_EQ(room.shape, "rectangle");
  EXPECT_EQ(room.walls.size(), 4u);
  EXPECT_NEAR(room.ceiling_height, 2.5, 1e-12);  // no ceiling entry: the walls' top
}

TEST(RoomFloor, WallsDrawnTooLongOrShortGiveTheSamePolygon) {
  for (double extra : {0.4, 0.15, -0.3, -0.8}) {
    SCOPED_TRACE("walls drawn " + std::to_string(extra) + " m off");
    RoomModel room = Build(f2s_test::SceneJson(f2s_test::RectRoomStructure(4.0, 3.0, 0.2, extra)));
    ExpectRectangle(room.floor, -2, -1.5, 2, 1.5);
  }
}

TEST(RoomFloor, PaperSampleRoom) {
  Scene s = LoadScene(FixturePath("paper_room.scene.json"));
  RoomModel room = BuildRoom(s, "paper");
  // Inner faces: wall_n at -2.26 + 0.01, wall_e at 1.76 - 0.01, ...
  ExpectRectangle(room.floor, -1.75, -2.25, 1.75, 2.25);
  EXPECT_NEAR(room.ceiling_height, 2.4, 1e-12);  // the ceiling entry
}

TEST(RoomFloor, LShapeFromSixWalls) {
  RoomModel room = Build(f2s_test::SceneJson(f2s_test::LRoomStructure()));
  EXPECT_EQ(room.shape, "L-shape");
  ASSERT_EQ(room.floor.size(), 6u);
  EXPECT_NEAR(room.floor.Area(), 12.0, 1e-9);
  for (Vec2 p : {Vec2(-2, -2), Vec2(2, -2), Vec2(2, 0), Vec2(0, 0), Vec2(0, 2), Vec2(-2, 2)})
    EXPECT_TRUE(HasVertex(room.floor, p)) << p.transpose();
  auto reflex = room.floor.ReflexVertices();
  ASSERT_EQ(reflex.size(), 1u);
  EXPECT_LT((room.floor.vertices()[reflex[0]] - Vec2(0, 0)).norm(), 1e-9);
  EXPECT_FALSE(room.floor.Contains({1, 1}));  // the notch
  EXPECT_TRUE(room.floor.Contains({1, -1}));
  EXPECT_TRUE(room.floor.Contains({-1, 1}));
}

TEST(RoomFloor, LShapeWallsInAnyOrder) {
  Json rs = f2s_test::LRoomStructure();
  Json shuffled = Json::array({rs[3], rs[0], rs[5], rs[1], rs[4], rs[2]});
  RoomModel room = Build(f2s_test::SceneJson(shuffled));
  EXPECT_EQ(room.shape, "L-shape");
  EXPECT_NEAR(room.floor.Area(), 12.0, 1e-9);
}

TEST(RoomFloor, FloorPolygonOverridesWalls) {
  Json rs = f2s_test::RectRoomStructure(4.0, 3.0, 0.2);
  // A pentagon inside the walls: the rectangle with its north-east corner cut.
  rs.push_back({{"name", "floor"}, {"polygon", {{-2, -1.5}, {1, -1.5}, {2, -0.5}, {2, 1.5}, {-2, 1.5}}}});
  RoomModel room = Build(f2s_test::SceneJson(rs));
  ASSERT_EQ(room.floor.size(), 5u);
  EXPECT_NEAR(room.floor.Area(), 12.0 - 0.5, 1e-9);
  EXPECT_FALSE(room.floor.Contains({1.9, -1.4}));
  EXPECT_EQ(room.shape, "polygon");
  EXPECT_EQ(room.walls.size(), 4u);  // walls are kept for openings
}

TEST(RoomFloor, FloorDimensionsWithoutWalls) {
  Json rs = Json::array({{{"name", "floor"}, {"location", {1, 0, -0.5}}, {"dimensions", {3, 0, 2}}}});
  RoomModel room = Build(f2s_test::SceneJson(rs));
  ExpectRectangle(room.floor, -0.5, -1.5, 2.5, 0.5);
}

TEST(RoomOpenings, PaperHoleIsEastOfCentreOnTheNorthWall) {
  Scene s = LoadScene(FixturePath("paper_room.scene.json"));
  RoomModel room = BuildRoom(s, "paper");
  ASSERT_EQ(room.openings.size(), 1u);
  const Opening& door = room.openings[0];
  EXPECT_EQ(door.name, "wall_n_hole0");
  EXPECT_TRUE(door.from_hole_only);
  EXPECT_EQ(door.kind, OpeningKind::kDoor);  // reaches the floor: 1.2 - 0.15 - 2.1 / 2 = 0
  EXPECT_EQ(door.swing, DoorSwing::kIn);     // the paper's default
  EXPECT_TRUE(door.main);                    // the only door
  EXPECT_EQ(room.walls[door.wall].name, "wall_n");
  EXPECT_NEAR(door.u, 1.1, 1e-12);
  EXPECT_NEAR(door.bottom, 0.0, 1e-12);
  EXPECT_NEAR(door.top, 2.1, 1e-12);
  // +u of a wall facing 180 is east (the right of a person inside looking north).
  Vec2 c = room.OpeningCenter(door);
  EXPECT_NEAR(c.x(), 1.1, 1e-12);
  EXPECT_NEAR(c.y(), -2.25, 1e-12);  // on the inner face
  Vec2 approach = room.ApproachPoint(door);
  EXPECT_NEAR(approach.x(), 1.1, 1e-12);
  EXPECT_NEAR(approach.y(), -1.75, 1e-12);  // 0.5 m into the room (south)
}

TEST(RoomOpenings, HingeLeftIsTheMinusUJamb) {
  Scene s = LoadScene(FixturePath("paper_room.scene.json"));
  RoomModel room = BuildRoom(s, "paper");
  Opening door = room.openings[0];
  ASSERT_EQ(door.hinge, Hinge::kLeft);
  // A person inside facing the north wall has west on their left: x = 1.1 - 0.45.
  EXPECT_LT((room.HingePoint(door) - Vec2(0.65, -2.25)).norm(), 1e-12);
  EXPECT_LT((room.OpeningJamb(door, false) - Vec2(0.65, -2.25)).norm(), 1e-12);
  EXPECT_LT((room.OpeningJamb(door, true) - Vec2(1.55, -2.25)).norm(), 1e-12);
  door.hinge = Hinge::kRight;
  EXPECT_LT((room.HingePoint(door) - Vec2(1.55, -2.25)).norm(), 1e-12);
}

TEST(RoomOpenings, InSwingSectorLiesInsideTheRoom) {
  Scene s = LoadScene(FixturePath("paper_room.scene.json"));
  RoomModel room = BuildRoom(s, "paper");
  Opening door = room.openings[0];
  for (Hinge h : {Hinge::kLeft, Hinge::kRight}) {
    door.hinge = h;
    SCOPED_TRACE(h == Hinge::kLeft ? "left" : "right");
    auto sector = room.SwingSector(door);
    ASSERT_GE(sector.size(), 4u);
    Vec2 hinge = room.HingePoint(door);
    EXPECT_LT((sector[0] - hinge).norm(), 1e-12);
    // Closed leaf along the wall toward the far jamb, open leaf along the inward normal (+z).
    Vec2 far_jamb = room.OpeningJamb(door, h == Hinge::kLeft);
    EXPECT_LT((sector[1] - far_jamb).norm(), 1e-12);
    EXPECT_LT((sector.back() - (hinge + Vec2(0, 0.9))).norm(), 1e-12);
    for (size_t k = 1; k < sector.size(); ++k) {
      const Vec2& p = sector[k];
      EXPECT_GE(p.y(), -2.25 - 1e-12) << "sector point behind the wall: " << p.transpose();
      EXPECT_TRUE(room.floor.Contains(p)) << p.transpose();
      EXPECT_LE((p - hinge).norm(), 0.9 / std::cos(0.25 * kPi / 16) + 1e-12);  // circumscribed arc
      EXPECT_GE((p - hinge).norm(), 0.9 - 1e-12);
    }
    // Points of the arc on both sides of the diagonal: a quarter disc, not a half.
    for (size_t k = 1; k < sector.size(); ++k) {
      Vec2 d = sector[k] - hinge;
      double along = d.x() * (h == Hinge::kLeft ? 1 : -1);
      EXPECT_GE(along, -1e-12);
    }
  }
  door.swing = DoorSwing::kOut;
  EXPECT_TRUE(room.SwingSector(door).empty());
  door.swing = DoorSwing::kSliding;
  EXPECT_TRUE(room.SwingSector(door).empty());
}

TEST(RoomOpenings, EntriesSitOnTheirWalls) {
  Scene s = LoadScene(SourcePath("examples/spare_room/scene.json"));
  RoomModel room = BuildRoom(s, "spare");
  const Opening* door = room.FindOpening("door_main");
  ASSERT_NE(door, nullptr);
  EXPECT_EQ(room.walls[door->wall].name, "wall_s");
  // wall_s faces north (0): its +u is west, so x = 1.8 is u = -1.8, the wall's hole.
  EXPECT_NEAR(door->u, -1.8, 1e-12);
  EXPECT_EQ(door->hinge, Hinge::kRight);
  EXPECT_TRUE(door->main);
  // Hinge right = the +u jamb = the west jamb, x = 1.8 - 0.45.
  // (wall_s is 0.1 m thick at z = 2.05: its inner face is z = 2.0.)
  EXPECT_LT((room.HingePoint(*door) - Vec2(1.35, 2.0)).norm(), 1e-12);
  auto sector = room.SwingSector(*door);
  ASSERT_FALSE(sector.empty());
  for (const auto& p : sector) EXPECT_LE(p.y(), 2.0 + 1e-12);  // into the room (north)
  EXPECT_LT((sector[1] - Vec2(2.25, 2.0)).norm(), 1e-12);      // closed leaf toward the east jamb

  const Opening* wn = room.FindOpening("window_n");
  ASSERT_NE(wn, nullptr);
  EXPECT_EQ(wn->kind, OpeningKind::kWindow);
  EXPECT_EQ(room.walls[wn->wall].name, "wall_n");
  EXPECT_NEAR(wn->u, -0.8, 1e-12);
  EXPECT_NEAR(wn->sill(), 0.9, 1e-12);  // 1.5 - 1.2 / 2
  const Opening* ww = room.FindOpening("window_w");
  ASSERT_NE(ww, nullptr);
  EXPECT_EQ(room.walls[ww->wall].name, "wall_w");
  EXPECT_NEAR(ww->u, -0.5, 1e-12);  // wall_w faces east: +u is north (-z), z = 0.5 is u = -0.5
  // Holes matched by entries make no opening of their own.
  EXPECT_EQ(room.openings.size(), 3u);
  ASSERT_EQ(room.heat_sources.size(), 1u);
  EXPECT_EQ(room.heat_sources[0].name, "radiator_n");
  EXPECT_FALSE(room.heat_sources[0].vent);
}

TEST(RoomOpenings, HighHoleBecomesAWindow) {
  Json rs = f2s_test::RectRoomStructure(4.0, 3.0, 0.1);
  rs[1]["holes"] = Json::array({{{"location", {0.5, 0.25}}, {"dimensions", {1.0, 1.0}}}});
  RoomModel room = Build(f2s_test::SceneJson(rs));
  ASSERT_EQ(room.openings.size(), 1u);
  const Opening& w = room.openings[0];
  EXPECT_EQ(w.kind, OpeningKind::kWindow);
  EXPECT_NEAR(w.sill(), 1.0, 1e-12);  // 1.25 + 0.25 - 0.5
  // wall_e faces west (270): +u is south (+z).
  Vec2 c = room.OpeningCenter(w);
  EXPECT_NEAR(c.x(), 2.0, 1e-12);
  EXPECT_NEAR(c.y(), 0.5, 1e-12);
}

TEST(RoomOpenings, FirstDoorIsMainWithoutAnExplicitOne) {
  Json rs = f2s_test::RectRoomStructure(4.0, 3.0, 0.1);
  rs.push_back({{"name", "door_a"}, {"location", {-1.0, 1.05, 1.55}}, {"dimensions", {0.8, 2.1, 0.05}}, {"facing", 0}});
  rs.push_back({{"name", "door_b"}, {"location", {2.05, 1.05, 0.5}}, {"dimensions", {0.8, 2.1, 0.05}}, {"facing", 270}});
  RoomModel room = Build(f2s_test::SceneJson(rs));
  ASSERT_EQ(room.openings.size(), 2u);
  EXPECT_TRUE(room.FindOpening("door_a")->main);
  EXPECT_FALSE(room.FindOpening("door_b")->main);
  EXPECT_EQ(room.walls[room.FindOpening("door_b")->wall].name, "wall_e");
}

// docs/format.md §3.4: an open threshold marked main is the entry (over the
// first door); main on a window is ignored; with no door, the first
// threshold is the entry.
TEST(RoomOpenings, EntryIsTheMarkedDoorOrThreshold) {
  Json rs = f2s_test::RectRoomStructure(4.0, 3.0, 0.1);
  rs.push_back({{"name", "door_a"}, {"location", {-1.0, 1.05, 1.55}}, {"dimensions", {0.8, 2.1, 0.05}}, {"facing", 0}});
  rs.push_back({{"name", "hall"}, {"type", "opening"}, {"main", true}, {"location", {2.05, 1.05, 0.5}},
                {"dimensions", {1.0, 2.1, 0.05}}, {"facing", 270}});
  RoomModel room = Build(f2s_test::SceneJson(rs));
  ASSERT_NE(room.Entry(), nullptr);
  EXPECT_EQ(room.Entry()->name, "hall");
  EXPECT_FALSE(room.FindOpening("door_a")->main);

  Json ws = f2s_test::RectRoomStructure(4.0, 3.0, 0.1);
  ws.push_back({{"name", "win"}, {"type", "window"}, {"main", true}, {"location", {1.0, 1.5, -1.55}},
                {"dimensions", {1.0, 1.0, 0.05}}, {"facing", 180}});
  ws.push_back({{"name", "arch"}, {"type", "opening"}, {"location", {2.05, 1.05, 0.5}},
                {"dimensions", {1.0, 2.1, 0.05}}, {"facing", 270}});
  RoomModel open = Build(f2s_test::SceneJson(ws));
  ASSERT_NE(open.Entry(), nullptr);
  EXPECT_EQ(open.Entry()->name, "arch");
  EXPECT_TRUE(open.FindOpening("arch")->main);
  EXPECT_FALSE(open.FindOpening("win")->main);
}

TEST(RoomWalls, NearestWallAndAxes) {
  RoomModel room = Build(f2s_test::SceneJson(f2s_test::RectRoomStructure(4.0, 3.0, 0.2)));
  double d = 0;
  int w = room.NearestWall({1.7, 0.1}, &d);
  ASSERT_GE(w, 0);
  EXPECT_EQ(room.walls[w].name, "wall_e");
  EXPECT_NEAR(d, 0.3, 1e-12);
  const WallInfo& e = room.walls[w];
  EXPECT_LT((e.normal - Vec2(-1, 0)).norm(), 1e-12);
  EXPECT_LT((e.u_axis - Vec2(0, 1)).norm(), 1e-12);
  EXPECT_NEAR(e.thickness, 0.2, 1e-12);
  EXPECT_LT((e.inner_center - Vec2(2, 0)).norm(), 1e-12);
}

}  // namespace
}  // namespace f2s
