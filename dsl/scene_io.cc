#include "dsl/scene_io.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>

#include "dsl/room.h"

namespace f2s {

const char* ToString(StructureKind k) {
  switch (k) {
    case StructureKind::kWall: return "wall";
    case StructureKind::kFloor: return "floor";
    case StructureKind::kCeiling: return "ceiling";
    case StructureKind::kDoor: return "door";
    case StructureKind::kWindow: return "window";
    case StructureKind::kOpening: return "opening";
    case StructureKind::kVent: return "vent";
    case StructureKind::kRadiator: return "radiator";
  }
  return "?";
}
const char* ToString(DoorSwing s) {
  switch (s) {
    case DoorSwing::kIn: return "in";
    case DoorSwing::kOut: return "out";
    case DoorSwing::kSliding: return "sliding";
    case DoorSwing::kNone: return "none";
  }
  return "?";
}
const char* ToString(Hinge h) { return h == Hinge::kLeft ? "left" : "right"; }
const char* ToString(Orientation o) {
  switch (o) {
    case Orientation::kDirectional: return "directional";
    case Orientation::kAxial: return "axial";
    case Orientation::kSymmetric: return "symmetric";
  }
  return "?";
}

std::string Placement::ToString() const {
  switch (kind) {
    case PlacementKind::kFloor: return "floor";
    case PlacementKind::kWall: return "wall";
    case PlacementKind::kCeiling: return "ceiling";
    case PlacementKind::kOn: return "on:" + parent;
  }
  return "?";
}

const Item* Scene::FindItem(const std::string& name) const {
  for (const auto& it : furniture)
    if (it.name == name) return &it;
  return nullptr;
}
Item* Scene::FindItem(const std::string& name) {
  for (auto& it : furniture)
    if (it.name == name) return &it;
  return nullptr;
}
int Scene::ItemIndex(const std::string& name) const {
  for (size_t i = 0; i < furniture.size(); ++i)
    if (furniture[i].name == name) return int(i);
  return -1;
}
const StructureElement* Scene::FindStructure(const std::string& name) const {
  for (const auto& s : structure)
    if (s.name == name) return &s;
  return nullptr;
}

double RoundForOutput(double v) {
  double r = std::round(v * 1e6) / 1e6;
  return r == 0 ? 0.0 : r;  // no "-0"
}

namespace {

const std::vector<std::string> kStructureTypes = {"wall", "floor", "ceiling", "door", "window",
                                                  "opening", "vent", "radiator"};

StructureKind KindFromString(const std::string& s) {
  if (s == "wall") return StructureKind::kWall;
  if (s == "floor") return StructureKind::kFloor;
  if (s == "ceiling") return StructureKind::kCeiling;
  if (s == "door") return StructureKind::kDoor;
  if (s == "window") return StructureKind::kWindow;
  if (s == "opening") return StructureKind::kOpening;
  if (s == "vent") return StructureKind::kVent;
  return StructureKind::kRadiator;
}

Json Vec3ToJson(const Eigen::Vector3d& v) {
  return Json::array({RoundForOutput(v.x()), RoundForOutput(v.y()), RoundForOutput(v.z())});
}

Json FacingToJson(double f) {
  double n = NormalizeBearingForOutput(f);
  if (std::fabs(n - std::round(n)) < 1e-9) return Json(int(std::lround(n)) % 360);
  return Json(RoundForOutput(n));
}

// Keys a reader of this element understands; the rest goes to `extra`.
Json CollectExtra(const Json& j, const std::set<std::string>& known) {
  Json extra = Json::object();
  for (auto it = j.begin(); it != j.end(); ++it)
    if (!known.count(it.key())) extra[it.key()] = it.value();
  return extra;
}

double ReadFacing(const JsonView& v) {
  double f = v.Number();
  return NormalizeBearingForOutput(f);
}

StructureElement ParseStructure(const JsonView& v) {
  v.ExpectObject();
  StructureElement e;
  e.name = v.At("name").String();
  if (e.name.empty()) v.At("name").Fail("expected a non-empty name");
  if (v.Has("type")) {
    e.kind = KindFromString(v.At("type").Enum(kStructureTypes));
    e.kind_explicit = true;
  } else {
    bool found = false;
    for (const auto& t : kStructureTypes) {
      if (e.name.rfind(t, 0) == 0) {
        e.kind = KindFromString(t);
        found = true;
        break;
      }
    }
    if (!found)
      v.Fail("cannot tell the kind of \"" + e.name + "\": give \"type\" (one of " + JoinQuoted(kStructureTypes) +
             ") or start the name with one of them");
  }
  bool needs_box = e.kind != StructureKind::kFloor && e.kind != StructureKind::kCeiling;
  e.has_location_key = v.Has("location");
  e.has_dimensions_key = v.Has("dimensions");
  if (v.Has("location")) e.location = v.At("location").Vec3();
  else if (needs_box) v.Fail("missing required key \"location\"");
  if (v.Has("dimensions")) {
    auto d = v.At("dimensions");
    auto nums = d.Numbers(3);
    for (size_t i = 0; i < 3; ++i) {
      // Walls and slabs may be given zero thickness; widths and heights may not.
      bool thickness = (i == 2 && e.kind == StructureKind::kWall) ||
                       (i == 1 && (e.kind == StructureKind::kFloor || e.kind == StructureKind::kCeiling));
      if (thickness ? nums[i] < 0 : !(nums[i] > 0))
        d.At(i).Fail(std::string("expected a ") + (thickness ? "non-negative" : "positive") + " dimension, got " +
                     d.json()[i].dump());
    }
    e.dimensions = {nums[0], nums[1], nums[2]};
  } else if (needs_box) {
    v.Fail("missing required key \"dimensions\"");
  }
  if (v.Has("facing")) e.facing = ReadFacing(v.At("facing"));
  else if (e.kind == StructureKind::kWall) v.Fail("missing required key \"facing\" (a wall's inward normal)");
  e.color = v.OptString("color");
  if (v.Has("holes")) {
    e.has_holes_key = true;
    auto hv = v.At("holes");
    hv.ExpectArray();
    for (size_t i = 0; i < hv.Size(); ++i) {
      auto h = hv.At(i);
      h.ExpectObject();
      WallHole hole;
      auto loc = h.At("location").Numbers(2);
      hole.u = loc[0];
      hole.v = loc[1];
      auto dim = h.At("dimensions");
      auto d = dim.Numbers(2);
      for (size_t k = 0; k < 2; ++k)
        if (!(d[k] > 0)) dim.At(k).Fail("expected a positive hole dimension, got " + dim.json()[k].dump());
      hole.width = d[0];
      hole.height = d[1];
      hole.extra = CollectExtra(h.json(), {"location", "dimensions"});
      e.holes.push_back(hole);
    }
  }
  if (v.Has("swing")) {
    auto s = v.At("swing").Enum({"in", "out", "sliding", "none"});
    e.swing = s == "in" ? DoorSwing::kIn : s == "out" ? DoorSwing::kOut : s == "sliding" ? DoorSwing::kSliding : DoorSwing::kNone;
  }
  if (v.Has("hinge")) e.hinge = v.At("hinge").Enum({"left", "right"}) == "left" ? Hinge::kLeft : Hinge::kRight;
  if (v.Has("main")) e.main = v.At("main").Bool();
  if (v.Has("polygon")) {
    auto pv = v.At("polygon");
    pv.ExpectArray();
    std::vector<Eigen::Vector2d> poly;
    for (size_t i = 0; i < pv.Size(); ++i) {
      auto p = pv.At(i).Numbers(2);
      poly.emplace_back(p[0], p[1]);
    }
    if (poly.size() < 3) pv.Fail("expected at least 3 [x, z] vertices");
    e.polygon = poly;
  }
  e.extra = CollectExtra(v.json(), {"name", "type", "location", "dimensions", "facing", "color", "holes", "swing",
                                    "hinge", "main", "polygon"});
  return e;
}

Item ParseItem(const JsonView& v) {
  v.ExpectObject();
  Item it;
  it.name = v.At("name").String();
  if (it.name.empty()) v.At("name").Fail("expected a non-empty name");
  if (v.Has("orientation")) {
    auto o = v.At("orientation").Enum({"directional", "axial", "symmetric"});
    it.orientation = o == "directional" ? Orientation::kDirectional : o == "axial" ? Orientation::kAxial : Orientation::kSymmetric;
    it.orientation_given = true;
  }
  it.location = v.At("location").Vec3();
  it.dimensions = v.At("dimensions").PositiveVec3();
  if (v.Has("facing")) it.facing = ReadFacing(v.At("facing"));
  it.color = v.OptString("color");
  if (v.Has("category")) {
    it.category = v.At("category").String();
    it.category_given = true;
    if (it.category.empty()) v.At("category").Fail("expected a non-empty category");
  } else {
    it.category = InferCategory(it.name);
  }
  if (v.Has("placement")) {
    auto pv = v.At("placement");
    std::string p = pv.String();
    if (p == "floor") it.placement.kind = PlacementKind::kFloor;
    else if (p == "wall") it.placement.kind = PlacementKind::kWall;
    else if (p == "ceiling") it.placement.kind = PlacementKind::kCeiling;
    else if (p.rfind("on:", 0) == 0 && p.size() > 3) {
      it.placement.kind = PlacementKind::kOn;
      it.placement.parent = p.substr(3);
    } else {
      pv.Fail("unknown placement \"" + p + "\"; accepted values: \"floor\", \"wall\", \"ceiling\", \"on:<item name>\"");
    }
    it.placement_given = true;
  }
  if (v.Has("fixed")) it.fixed = v.At("fixed").Bool();
  if (v.Has("states")) {
    auto sv = v.At("states");
    sv.ExpectObject();
    for (auto s = sv.json().begin(); s != sv.json().end(); ++s) {
      auto one = sv.At(s.key());
      one.ExpectObject();
      ItemState st;
      if (one.Has("dimensions")) st.dimensions = one.At("dimensions").PositiveVec3();
      st.has_offset_key = one.Has("offset");
      if (st.has_offset_key) st.offset = one.At("offset").Vec3();
      st.extra = CollectExtra(one.json(), {"dimensions", "offset"});
      it.states[s.key()] = st;
    }
  }
  if (v.Has("poses")) {
    auto pv = v.At("poses");
    pv.ExpectObject();
    for (auto s = pv.json().begin(); s != pv.json().end(); ++s) {
      auto one = pv.At(s.key());
      one.ExpectKeys({"location", "facing"});
      ModePose mp;
      mp.location = one.At("location").Vec3();
      mp.facing = one.Has("facing") ? ReadFacing(one.At("facing")) : it.facing;
      it.poses[s.key()] = mp;
    }
  }
  it.extra = CollectExtra(v.json(), {"name", "orientation", "location", "dimensions", "facing", "color", "category",
                                     "placement", "fixed", "states", "poses"});
  return it;
}

// The first non-finite number in `j`, depth first: its JSON pointer in
// `*where` and its value in `*value`. nlohmann would write it as `null`.
bool FindNonFinite(const Json& j, const std::string& pointer, std::string* where, double* value) {
  if (j.is_number_float()) {
    double v = j.get<double>();
    if (std::isfinite(v)) return false;
    *where = pointer;
    *value = v;
    return true;
  }
  if (j.is_array()) {
    for (size_t i = 0; i < j.size(); ++i)
      if (FindNonFinite(j[i], pointer + "/" + std::to_string(i), where, value)) return true;
  } else if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it)
      if (FindNonFinite(it.value(), pointer + "/" + EscapePointerToken(it.key()), where, value)) return true;
  }
  return false;
}

// "item \"desk\"" for /furniture/3/..., "structure element \"wall_n\"" for
// /room_structure/1/..., else the top-level key.
std::string OwnerOf(const Scene& scene, const std::string& pointer) {
  auto index_after = [&](const std::string& prefix) -> long {
    if (pointer.rfind(prefix, 0) != 0) return -1;
    return std::strtol(pointer.c_str() + prefix.size(), nullptr, 10);
  };
  long i = index_after("/furniture/");
  if (i >= 0 && size_t(i) < scene.furniture.size()) return "item \"" + scene.furniture[i].name + "\"";
  i = index_after("/room_structure/");
  if (i >= 0 && size_t(i) < scene.structure.size()) return "structure element \"" + scene.structure[i].name + "\"";
  return "\"" + pointer.substr(1, pointer.find('/', 1) - 1) + "\"";
}

}  // namespace

double NormalizeBearingForOutput(double f) {
  double r = std::fmod(f, 360.0);
  if (r < 0) r += 360.0;
  if (r >= 360.0 - 1e-9) r = 0;
  return r;
}

Scene SceneFromJson(const Json& j, const std::string& file) {
  JsonView root(j, file);
  root.ExpectObject();
  Scene s;
  s.description = root.OptString("description");
  auto rs = root.At("room_structure");
  rs.ExpectArray();
  std::set<std::string> names;
  for (size_t i = 0; i < rs.Size(); ++i) {
    s.structure.push_back(ParseStructure(rs.At(i)));
    if (!names.insert(s.structure.back().name).second)
      rs.At(i).At("name").Fail("duplicate name \"" + s.structure.back().name + "\"");
  }
  auto fv = root.At("furniture");
  fv.ExpectArray();
  for (size_t i = 0; i < fv.Size(); ++i) {
    s.furniture.push_back(ParseItem(fv.At(i)));
    if (!names.insert(s.furniture.back().name).second)
      fv.At(i).At("name").Fail("duplicate name \"" + s.furniture.back().name + "\"");
  }
  if (root.Has("zones")) s.zones = j.at("zones");
  s.extra = CollectExtra(j, {"description", "room_structure", "furniture", "zones"});
  // Derived geometry validates the structure and fills in what was inferred.
  RoomModel room = BuildRoom(s, file);
  InferPlacements(&s, room, file);
  ValidateItemsAgainstRoom(s, room, file);
  return s;
}

Json SceneToJson(const Scene& scene) {
  Json j = scene.extra;
  if (scene.description) j["description"] = *scene.description;
  Json rs = Json::array();
  for (const auto& e : scene.structure) {
    Json o = e.extra;
    o["name"] = e.name;
    if (e.kind_explicit) o["type"] = ToString(e.kind);
    bool boxed = e.kind != StructureKind::kFloor && e.kind != StructureKind::kCeiling;
    if (boxed || e.has_location_key || !e.location.isZero()) o["location"] = Vec3ToJson(e.location);
    if (boxed || e.has_dimensions_key || !e.dimensions.isZero()) o["dimensions"] = Vec3ToJson(e.dimensions);
    if (e.facing) o["facing"] = FacingToJson(*e.facing);
    if (e.color) o["color"] = *e.color;
    if (e.has_holes_key || !e.holes.empty()) {
      Json holes = Json::array();
      for (const auto& h : e.holes) {
        Json hj = h.extra;
        hj["location"] = {RoundForOutput(h.u), RoundForOutput(h.v)};
        hj["dimensions"] = {RoundForOutput(h.width), RoundForOutput(h.height)};
        holes.push_back(hj);
      }
      o["holes"] = holes;
    }
    if (e.swing) o["swing"] = ToString(*e.swing);
    if (e.hinge) o["hinge"] = ToString(*e.hinge);
    if (e.main) o["main"] = *e.main;
    if (e.polygon) {
      Json p = Json::array();
      for (const auto& q : *e.polygon) p.push_back({RoundForOutput(q.x()), RoundForOutput(q.y())});
      o["polygon"] = p;
    }
    rs.push_back(o);
  }
  j["room_structure"] = rs;
  Json fs = Json::array();
  for (const auto& it : scene.furniture) {
    Json o = it.extra;
    o["name"] = it.name;
    o["orientation"] = ToString(it.orientation);
    o["location"] = Vec3ToJson(it.location);
    o["dimensions"] = Vec3ToJson(it.dimensions);
    o["facing"] = FacingToJson(it.facing);
    if (it.color) o["color"] = *it.color;
    if (it.category_given) o["category"] = it.category;
    if (it.placement_given) o["placement"] = it.placement.ToString();
    if (it.fixed) o["fixed"] = true;
    if (!it.states.empty()) {
      Json st = Json::object();
      for (const auto& [name, s] : it.states) {
        Json sj = s.extra;
        if (s.dimensions) sj["dimensions"] = Vec3ToJson(*s.dimensions);
        if (s.has_offset_key || !s.offset.isZero()) sj["offset"] = Vec3ToJson(s.offset);
        st[name] = sj;
      }
      o["states"] = st;
    }
    if (!it.poses.empty()) {
      Json ps = Json::object();
      for (const auto& [mode, p] : it.poses) ps[mode] = {{"location", Vec3ToJson(p.location)}, {"facing", FacingToJson(p.facing)}};
      o["poses"] = ps;
    }
    fs.push_back(o);
  }
  j["furniture"] = fs;
  if (!scene.zones.is_null()) j["zones"] = scene.zones;
  // A NaN or an infinity is never written (JSON has neither; nlohmann would
  // write null, which no reader takes for a coordinate).
  std::string where;
  double bad = 0;
  if (FindNonFinite(j, "", &where, &bad))
    throw InputError("", where,
                     OwnerOf(scene, where) + " has a non-finite value (" + (std::isnan(bad) ? "nan" : bad > 0 ? "inf" : "-inf") +
                         "); the scene is not written");
  return j;
}

Scene LoadScene(const std::string& path) { return SceneFromJson(ReadJsonFile(path), path); }

void WriteFileAtomically(const std::string& path, const std::string& contents) {
  std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path, "", "cannot write file (directory missing or not writable)");
    out << contents;
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      throw InputError(path, "", "write failed (disk full?)");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw InputError(path, "", "cannot rename the temporary file into place");
  }
}

void WriteScene(const Scene& scene, const std::string& path) {
  Json j;
  try {
    j = SceneToJson(scene);
  } catch (const InputError& e) {
    if (!e.file().empty()) throw;
    throw InputError(path, e.pointer(), e.detail());  // name the file that was not written
  }
  WriteFileAtomically(path, j.dump(2) + "\n");
}

}  // namespace f2s
