#include "dsl/constraint_kinds.h"

#include <map>

namespace f2s {

namespace {

ParamSpec Num(const std::string& name, double def) {
  ParamSpec p;
  p.name = name;
  p.type = ParamType::kNumber;
  p.default_number = def;
  p.has_default = true;
  p.default_text = std::to_string(def);
  return p;
}
ParamSpec NumReq(const std::string& name) {
  ParamSpec p;
  p.name = name;
  p.type = ParamType::kNumber;
  p.required = true;
  return p;
}
ParamSpec NumOpt(const std::string& name) {
  ParamSpec p;
  p.name = name;
  p.type = ParamType::kNumber;
  return p;
}
ParamSpec Sel(const std::string& name, bool required, const std::string& def = "") {
  ParamSpec p;
  p.name = name;
  p.type = ParamType::kSelector;
  p.required = required;
  p.default_text = def;
  return p;
}
ParamSpec Flag(const std::string& name, bool def) {
  ParamSpec p;
  p.name = name;
  p.type = ParamType::kBool;
  p.default_number = def ? 1 : 0;
  p.has_default = true;
  p.default_text = def ? "true" : "false";
  return p;
}
ParamSpec Str(const std::string& name, bool required = false) {
  ParamSpec p;
  p.name = name;
  p.type = ParamType::kString;
  p.required = required;
  return p;
}
ParamSpec Enum(const std::string& name, std::vector<std::string> values, const std::string& def, bool required = false) {
  ParamSpec p;
  p.name = name;
  p.type = ParamType::kEnum;
  p.values = std::move(values);
  p.default_text = def;
  p.required = required;
  return p;
}
ParamSpec Pairs(const std::string& name) {
  ParamSpec p;
  p.name = name;
  p.type = ParamType::kPairs;
  return p;
}
ParamSpec Size(const std::string& name) {
  ParamSpec p;
  p.name = name;
  p.type = ParamType::kSize;
  return p;
}

const std::vector<std::string> kLlmTools = {"size_check",           "reach_check",   "posture_check",
                                            "object_in_zone",       "activity_support_check",
                                            "workflow_check",       "multi_activity_check",
                                            "glare_check",          "acoustic_check"};

}  // namespace

const std::vector<KindSpec>& ConstraintKinds() {
  using K = KindClass;
  static const std::vector<KindSpec> k = {
      {"inside_room", K::kNumeric, {"S1"}, {Sel("targets", false, "all"), Num("margin_m", 0)},
       "footprints inside the floor polygon"},
      {"no_overlap", K::kNumeric, {"S1"},
       {Sel("targets", false, "all"), Pairs("allow"), Num("margin_m", 0), Num("tuck_depth_ratio", 1), Flag("on_items", false)},
       "footprints pairwise disjoint (rugs and on: items exempt; with on_items, on: items counted in 3-D against all "
       "but their own support stack); an allowed pair's tuck at most tuck_depth_ratio deep, clear of what stands on the partner"},
      {"supported", K::kNumeric, {"S2"}, {Sel("targets", false, "all"), Num("tolerance_m", 0.02)},
       "floor items on the floor, wall items flush to a wall, on:X items within X's top"},
      {"against_wall", K::kNumeric, {"S2"}, {Sel("targets", true), Num("gap_m", 0.05), Num("angle_deg", 5), Str("wall")},
       "back within gap_m of a wall, angle within angle_deg"},
      {"wall_mount_solid", K::kNumeric, {"S2"}, {Sel("targets", false, "wall"), Enum("exempt", {"curtain"}, "curtain")},
       "wall items span no opening (curtains exempt over windows)"},
      {"door_swing_clear", K::kNumeric, {"S2", "E2"}, {Sel("doors", false, "every door"), Num("margin_m", 0)},
       "each in-swinging door's sector free"},
      {"door_approach_clear", K::kNumeric, {"S2", "E1"}, {Sel("doors", false, "every door"), Num("depth_m", 0.6), NumOpt("width_m")},
       "depth_m in front of each door free"},
      {"threshold_clear", K::kNumeric, {"S2", "E1"}, {Sel("openings", false, "every opening"), Num("min_width_m", 0.711), Num("depth_m", 0.6)},
       "open thresholds passable at min_width_m"},
      {"window_clear", K::kNumeric, {"S2", "N1"}, {Sel("windows", false, "every window"), Num("depth_m", 0.3)},
       "depth_m in front of each window free of items above the sill"},
      {"use_face_open", K::kNumeric, {"S2"}, {Sel("targets", true), Num("angle_deg", 45), Num("depth_m", 0.45), Num("radius_m", 1.5)},
       "the use face points to open floor"},
      {"path_clearance", K::kNumeric, {"E1", "A1"}, {Sel("from", true), Sel("to", true), NumReq("min_width_m")},
       "a path from -> to with clear width >= min_width_m"},
      {"reachable", K::kNumeric, {"E1", "A1"},
       {Sel("from", false, "the main door"), Sel("targets", false, "floor"), Num("min_width_m", 0.6)},
       "each target's use side reachable from `from` by a disc of min_width_m"},
      {"navigable", K::kNumeric, {"E1"},
       {Sel("from", false, "the main door"), Num("min_width_m", 0.5), Num("min_area_m2", 0.04), Num("cell_m", 0.1)},
       "every spot where a disc of min_width_m fits reachable from `from`; at most min_area_m2 cut off"},
      {"sightline", K::kNumeric, {"E1", "A2"}, {Sel("from", true), Sel("to", true), Num("height_m", 1.575), Flag("clear", true)},
       "segment from -> to at height_m clear (or blocked, for privacy)"},
      {"clearance_zone", K::kNumeric, {"E1", "E2"},
       {Sel("targets", true), Enum("side", {"front", "back", "left", "right"}, "front"), NumReq("depth_m"), NumOpt("width_m"),
        Sel("allow", false, "none")},
       "a free box on one side of each target"},
      {"near", K::kNumeric, {"S3"}, {Sel("a", true), Sel("b", true), Num("min_m", 0), NumOpt("max_m")},  // no max_m: at least min_m
       "edge distance of a to b in [min_m, max_m]"},
      {"facing", K::kNumeric, {"S3", "S5"}, {Sel("a", true), Sel("b", true), Num("angle_deg", 30)},
       "a's front points at b"},
      {"aligned", K::kNumeric, {"S3", "S5"},
       {Sel("a", true), Sel("b", true), Enum("relation", {"parallel", "perpendicular", "right_angle"}, "parallel"), Num("angle_deg", 5)},
       "relative orientation of a and b"},
      {"cluster_coherent", K::kNumeric, {"S3"}, {Str("cluster"), Sel("targets", false), Num("radius_m", 2.0)},
       "members within radius_m of the anchor, no foreign item between"},
      {"size_ratio", K::kCheckOnly, {"S4"}, {Sel("targets", false, "all"), NumReq("max_percent")},
       "footprint <= max_percent of the floor area"},
      {"visual_balance", K::kNumeric, {"S5"}, {Sel("targets", false, "floor"), Num("max_offset_ratio", 0.25)},
       "area-weighted centroid near the room centre"},
      {"reach", K::kNumeric, {"E3"}, {Sel("targets", true), Str("persona"), Enum("range", {"top", "bottom", "both"}, "top")},
       "usable heights within the persona's reach"},
      {"body_fit", K::kCheckOnly, {"E4"}, {Sel("targets", true), Str("persona"), NumOpt("seat_height_m"), NumOpt("surface_height_m")},
       "seat and work-surface heights within the persona's ranges"},
      {"viewing", K::kNumeric, {"E4"},
       {Sel("screen", true), Sel("viewer", true), Num("min_m", 0), NumReq("max_m"), Num("angle_deg", 30)},
       "screen distance and off-axis angle from the viewer"},
      {"zone_free", K::kNumeric, {"A1"}, {Sel("targets", true), Size("size_m"), NumOpt("max_distance_m")},
       "a free rectangle of size_m near the zone's anchor"},
      {"zone_separation", K::kNumeric, {"A1", "A4", "N3"}, {Sel("a", true), Sel("b", true), NumReq("min_m")},
       "zones at least min_m apart"},
      {"workflow", K::kNumeric, {"A3"}, {Sel("sequence", false), NumOpt("max_length_m")},
       "length along the activity's sequence"},
      {"daylight", K::kNumeric, {"N1"}, {Sel("targets", true), Num("max_m", 3.0), Num("max_ratio", 1.0), Sel("windows", false, "every window")},
       "targets near a window; window obstruction bounded"},
      {"glare", K::kNumeric, {"N2"}, {Sel("viewer", true), Sel("screen", false), Num("angle_deg", 30), Sel("windows", false, "every window")},
       "no window in the viewer's forward cone (or its reflection)"},
      {"acoustic_separation", K::kNumeric, {"N3"}, {Sel("a", true), Sel("b", true), NumReq("min_m"), Num("tall_m", 1.2)},
       "a, b apart, or a tall item between"},
      {"heat_clearance", K::kNumeric, {"N4"}, {Num("clearance_m", 0.3), Sel("targets", false), Num("min_m", 0.9)},
       "floor items clear of vents and radiators; targets away from heat sources"},
      {"llm_check", K::kJudged, {}, {Enum("tool", kLlmTools, "", true), Str("question"), Sel("targets", false)},
       "judged by an LLM after solving"},
      {"vlm_check", K::kJudged, {}, {Enum("tool", {"visual_balance_check"}, "", true), Str("question")},
       "judged by a VLM on the plan after solving"},
  };
  return k;
}

const KindSpec* FindKind(const std::string& name) {
  for (const auto& k : ConstraintKinds())
    if (k.name == name) return &k;
  return nullptr;
}

std::vector<std::string> KindNames() {
  std::vector<std::string> out;
  for (const auto& k : ConstraintKinds()) out.push_back(k.name);
  return out;
}

const std::vector<std::string>& Criteria() {
  static const std::vector<std::string> c = {"S1", "S2", "S3", "S4", "S5", "E1", "E2", "E3", "E4",
                                             "A1", "A2", "A3", "A4", "N1", "N2", "N3", "N4"};
  return c;
}

int DefaultTier(const std::string& c) {
  static const std::map<std::string, int> t = {{"S1", 1}, {"S2", 1}, {"S3", 2}, {"S4", 2}, {"E1", 2}, {"A1", 3},
                                               {"A2", 3}, {"E2", 4}, {"E3", 4}, {"E4", 4}, {"S5", 5}, {"A3", 5},
                                               {"A4", 5}, {"N2", 5}, {"N3", 5}, {"N1", 6}, {"N4", 6}};
  auto it = t.find(c);
  return it == t.end() ? 0 : it->second;
}

std::string CriterionTitle(const std::string& c) {
  static const std::map<std::string, std::string> t = {
      {"S1", "Geometry validity"},     {"S2", "Boundary & attachment"},   {"S3", "Spatial relationships"},
      {"S4", "Scale & proportion"},    {"S5", "Visual composition"},      {"E1", "Circulation"},
      {"E2", "Interaction clearance"}, {"E3", "Reachability"},            {"E4", "Body fit & posture"},
      {"A1", "Activity zones"},        {"A2", "Sightlines & privacy"},    {"A3", "Workflow sequencing"},
      {"A4", "Multi-activity compatibility"}, {"N1", "Natural light"},   {"N2", "Glare prevention"},
      {"N3", "Acoustic separation"},   {"N4", "Ventilation & thermal"}};
  auto it = t.find(c);
  return it == t.end() ? c : it->second;
}

const std::vector<std::string>& CommonConstraintFields() {
  static const std::vector<std::string> f = {"id",     "criterion", "tier", "kind",    "modes", "weight",
                                             "rule",   "if_fail",   "optional", "activity", "description"};
  return f;
}

}  // namespace f2s
