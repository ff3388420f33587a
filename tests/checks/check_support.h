#pragma once
// Shared helpers of the checks tests: small scenes written as JSON next to
// the numbers computed from them, loaded and bound exactly as `f2s check`
// does, and one constraint run in one mode.
//
// Geometry reminders (../shared/spec/scene.md): +X east, +Z south; facing
// 180 is the identity (front = +Z), facing 0 fronts north (-Z), 90 east,
// 270 west. A wall's +u is the right of a person inside looking at it:
// wall_n +x, wall_e +z, wall_s -x, wall_w -z.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "checks/check_util.h"
#include "checks/checks.h"
#include "checks/evaluate.h"
#include "checks/layout.h"
#include "dsl/constraints_io.h"
#include "dsl/room.h"
#include "dsl/scene_io.h"
#include "geometry/distance.h"
#include "geometry/sat.h"
#include "tests/dsl/test_support.h"

namespace f2s_test {

using ::testing::ElementsAre;
using ::testing::IsEmpty;
using ::testing::UnorderedElementsAre;

// A floor item of footprint w x d (width along local X, depth along local Z)
// and height h standing on the floor at (x, z).
inline Json Floor(const std::string& name, double x, double z, double w, double d, double h = 0.8,
                  double facing = 180) {
  Json j = Item(name, x, 0.5 * h, z, w, h, d, facing);
  j["placement"] = "floor";
  return j;
}
// An item centred at (x, y, z) (f2s_test::Item, named so inside namespace f2s).
inline Json ItemAt(const std::string& name, double x, double y, double z, double w, double h, double d,
                   double facing = 180) {
  return Item(name, x, y, z, w, h, d, facing);
}
// The same with an explicit placement ("wall", "ceiling", "on:desk").
inline Json Placed(const std::string& placement, const std::string& name, double x, double y, double z, double w,
                   double h, double d, double facing = 180) {
  Json j = Item(name, x, y, z, w, h, d, facing);
  j["placement"] = placement;
  return j;
}
inline Json With(Json j, const std::string& key, const Json& value) {
  j[key] = value;
  return j;
}

// An opening entry on a wall plane: centre (x, z) on the wall's centre line,
// width w, bottom and top heights.
inline Json OpeningEntry(const std::string& name, const std::string& type, double x, double z, double w, double bottom,
                    double top, double facing, double thickness = 0.1) {
  return Json{{"name", name},
              {"type", type},
              {"location", {x, 0.5 * (bottom + top), z}},
              {"dimensions", {w, top - bottom, thickness}},
              {"facing", facing}};
}

// A constraint file around `constraints` (an array), with `extra` top-level
// keys (personas, modes, clusters, zones).
inline Json Doc(const Json& constraints, Json extra = Json::object()) {
  extra["format"] = "function2scene/constraints@1";
  extra["constraints"] = constraints;
  return extra;
}

struct Case {
  f2s::Scene scene;
  f2s::RoomModel room;
  f2s::ConstraintSet set;
};

inline Case Load(const Json& scene, const Json& constraints) {
  Case c;
  c.scene = f2s::SceneFromJson(scene, "test.scene.json");
  c.room = f2s::BuildRoom(c.scene, "test.scene.json");
  c.set = f2s::ParseConstraints(constraints, "test.constraints.json");
  f2s::BindToScene(&c.set, c.scene);
  return c;
}

// Runs constraint `id` in `mode` (the file's first mode when empty).
inline f2s::CheckResult RunCheck(const Case& c, const std::string& id, const std::string& mode = "",
                            bool want_paths = true) {
  const f2s::Mode* m = mode.empty() ? &c.set.modes.front() : c.set.FindMode(mode);
  EXPECT_NE(m, nullptr) << "no mode " << mode;
  if (!m) return {};
  const f2s::Constraint* con = nullptr;
  for (const auto& k : c.set.constraints)
    if (k.id == id) con = &k;
  EXPECT_NE(con, nullptr) << "no constraint " << id;
  if (!con) return {};
  f2s::ModeLayout layout = f2s::BuildModeLayout(c.scene, *m);
  f2s::CheckContext ctx(c.scene, c.room, c.set, *m, layout);
  ctx.want_paths = want_paths;
  f2s::CheckFn fn = f2s::FindCheck(con->kind);
  EXPECT_NE(fn, nullptr) << con->kind;
  if (!fn) return {};
  return fn(*con, ctx);
}

// One constraint (given an id "c" when it has none) on one scene.
inline f2s::CheckResult CheckOne(const Json& scene, Json constraint, Json extra = Json::object(),
                                 const std::string& mode = "") {
  if (!constraint.contains("id")) constraint["id"] = "c";
  Case c = Load(scene, Doc(Json::array({constraint}), extra));
  return RunCheck(c, constraint["id"].get<std::string>(), mode);
}

// The 4 x 4 m test room: inner faces x = +-2, z = +-2, walls 0.1 m thick,
// 2.5 m high; `openings` are appended to the structure.
inline Json Room4(const Json& openings = Json::array()) {
  Json rs = RectRoomStructure(4.0, 4.0, 0.1);
  for (const auto& o : openings) rs.push_back(o);
  return rs;
}

// The 6 x 4 m test room: x in [-3, 3], z in [-2, 2], a door in the west wall at z = 0.
inline Json Room6x4WithDoor() {
  Json rs = RectRoomStructure(6.0, 4.0, 0.1);
  rs.push_back(OpeningEntry("door_main", "door", -3.05, 0, 0.9, 0, 2.1, 90));
  return rs;
}

inline const char* StatusName(const f2s::CheckResult& r) { return f2s::ToString(r.status); }

}  // namespace f2s_test
