#pragma once
// Fixtures for the repair-loop tests: a rectangular room W x D with a door
// on the south wall, items given by (name, x, z, w, d, facing), constraints
// as a JSON array; and a policy that proposes a fixed list of moves.
#include <gtest/gtest.h>

#include <deque>
#include <string>
#include <tuple>
#include <vector>

#include "dsl/constraints_io.h"
#include "dsl/room.h"
#include "dsl/scene_io.h"
#include "solver/repair.h"
#include "solver/repair_policy.h"

namespace f2s::testing {

struct RepairCase {
  Scene scene;
  RoomModel room;
  ConstraintSet set;
};

using ItemSpec = std::tuple<std::string, double, double, double, double, double>;

inline Json WallJson(const std::string& name, double x, double z, double len, double facing) {
  return {{"name", name}, {"location", {x, 1.25, z}}, {"dimensions", {len, 2.5, 0.1}}, {"facing", facing}};
}

inline Json SceneJson(double W, double D, const std::vector<ItemSpec>& items, double door_x = 0.0) {
  Json rs = Json::array({WallJson("wall_n", 0, -D / 2 - 0.05, W + 0.2, 180), WallJson("wall_e", W / 2 + 0.05, 0, D + 0.2, 270),
                         WallJson("wall_s", 0, D / 2 + 0.05, W + 0.2, 0), WallJson("wall_w", -W / 2 - 0.05, 0, D + 0.2, 90)});
  rs.push_back({{"name", "door_main"}, {"type", "door"}, {"location", {door_x, 1.05, D / 2 + 0.05}},
                {"dimensions", {0.9, 2.1, 0.05}}, {"facing", 0}, {"hinge", "left"}});
  Json furniture = Json::array();
  for (const auto& [name, x, z, w, d, f] : items)
    furniture.push_back({{"name", name}, {"orientation", "directional"}, {"location", {x, 0.4, z}},
                         {"dimensions", {w, 0.8, d}}, {"facing", f}});
  return {{"room_structure", rs}, {"furniture", furniture}};
}

inline Json ConstraintsJson(const Json& constraints, const Json& extra = Json::object()) {
  Json j = {{"format", "function2scene/constraints@1"}, {"constraints", constraints}};
  for (auto it = extra.begin(); it != extra.end(); ++it) j[it.key()] = it.value();
  return j;
}

inline RepairCase MakeRepairCase(double W, double D, const std::vector<ItemSpec>& items, const Json& constraints,
                                 double door_x = 0.0, const Json& extra = Json::object()) {
  RepairCase c;
  c.scene = SceneFromJson(SceneJson(W, D, items, door_x), "test.scene.json");
  c.room = BuildRoom(c.scene, "test.scene.json");
  c.set = ParseConstraints(ConstraintsJson(constraints, extra), "test.constraints.json");
  BindToScene(&c.set, c.scene);
  return c;
}

// Proposes the given moves in order (then nothing), recording what it saw.
class ListPolicy : public RepairPolicy {
 public:
  explicit ListPolicy(std::vector<RepairMove> moves) : moves_(moves.begin(), moves.end()) {}
  std::string name() const override { return "list"; }
  std::optional<RepairMove> Propose(const RepairRequest& req, std::string* why) override {
    seen.push_back(req.constraint.id + "@" + req.ctx.mode.id + "#" + std::to_string(req.history.size()));
    if (moves_.empty()) {
      *why = "list exhausted";
      return std::nullopt;
    }
    RepairMove m = moves_.front();
    moves_.pop_front();
    return m;
  }
  std::vector<std::string> seen;

 private:
  std::deque<RepairMove> moves_;
};

inline RepairMove Move(const std::string& item, double dx, double dz, double rotate = 0) {
  RepairMove m;
  m.item = item;
  m.dx = dx;
  m.dz = dz;
  m.rotate_deg = rotate;
  m.description = "test move";
  return m;
}

inline const ConstraintOutcome* FindOutcome(const RepairResult& r, const std::string& id, const std::string& mode = "") {
  for (const auto& o : r.outcomes)
    if (o.id == id && (mode.empty() || o.mode == mode)) return &o;
  return nullptr;
}

inline const CheckResult* FindResult(const Evaluation& e, const std::string& id, const std::string& mode = "") {
  for (const auto& r : e.results)
    if (r.id == id && (mode.empty() || r.mode == mode)) return &r;
  return nullptr;
}

}  // namespace f2s::testing
