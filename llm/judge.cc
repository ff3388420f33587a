#include "llm/judge.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "dsl/resolve.h"
#include "dsl/room.h"
#include "llm/json_extract.h"

namespace f2s::llm {

namespace {

double R3(double v) { return std::round(v * 1000.0) / 1000.0; }

Json Vec(const Eigen::Vector3d& v) { return Json::array({R3(v.x()), R3(v.y()), R3(v.z())}); }
Json Vec(const Vec2& v) { return Json::array({R3(v.x()), R3(v.y())}); }

std::string Join(const std::vector<std::string>& v, const std::string& sep) {
  std::string out;
  for (size_t i = 0; i < v.size(); ++i) out += (i ? sep : "") + v[i];
  return out;
}

const char* kJudgeRole =
    "You are an evaluation tool of Function2Scene, an interior-design agent that checks a furniture layout against "
    "functional design constraints. You judge one constraint on a solved layout, as a careful interior designer "
    "would, from the structured scene data you are given (metres; +X east, +Y up, +Z south; facing is a compass "
    "bearing, 0 north, 90 east, 180 south, 270 west; location is an object's centroid, dimensions are [width, height, "
    "depth] in its own frame, its front along its facing).";

}  // namespace

const char* ToString(JudgeStatus s) {
  switch (s) {
    case JudgeStatus::kPass: return "pass";
    case JudgeStatus::kFail: return "fail";
    case JudgeStatus::kSkipped: return "skipped";
    case JudgeStatus::kError: return "error";
  }
  return "error";
}

const std::vector<JudgeTool>& JudgeTools() {
  static const std::vector<JudgeTool> t = {
      {"size_check", false, "size_check(obj) -> {normal, big, small}",
       "whether each object's absolute size is plausible for its type and its use here",
       {"normal"}, {"big", "small"}},
      {"reach_check", false, "reach_check(persona, obj) -> {reachable, too_high, too_low, too_deep}",
       "whether the persona can reach what they use on the objects, given the persona's attributes and object_info()",
       {"reachable"}, {"too_high", "too_low", "too_deep"}},
      {"posture_check", false, "posture_check(persona, obj) -> {fits, too_tight, poor_posture}",
       "whether the persona's posture is healthy given their attributes and the object's size",
       {"fits"}, {"too_tight", "poor_posture"}},
      {"object_in_zone", false, "object_in_zone(zone, activity, scene) -> {correctly_placed, misplaced, missing}",
       "whether the activity-relevant objects are correctly placed within their zone",
       {"correctly_placed"}, {"misplaced", "missing"}},
      {"activity_support_check", false,
       "activity_support_check(activity, objects) -> {supported, unsupported, undersized, oversized}",
       "whether the objects can adequately support the required activity",
       {"supported"}, {"unsupported", "undersized", "oversized"}},
      {"workflow_check", false, "workflow_check(activity_sequence, scene) -> {optimal, suboptimal, backtracking, cross_path}",
       "whether the arrangement follows a logical order of use without backtracking or crossing paths",
       {"optimal", "suboptimal"}, {"backtracking", "cross_path"}},
      {"multi_activity_check", false,
       "multi_activity_check(activities, scene) -> {status: compatible/conflict, conflicting_pair: list or []}",
       "whether the space supports its activities and the changes between modes without conflicts",
       {"compatible"}, {"conflict"}},
      {"glare_check", false, "glare_check(screen, window) -> {no_risk, glare_risk}",
       "glare risk on screens and sustained visual-work surfaces from windows and lamps, from angles and distances",
       {"no_risk"}, {"glare_risk"}},
      {"acoustic_check", false, "acoustic_check(zone_a, zone_b, scene) -> {separated, acoustic_risk}",
       "acoustic separation between a noise source and a quiet zone, by distance or mass on the path between",
       {"separated"}, {"acoustic_risk"}},
      {"visual_balance_check", true, "visual_balance_check(scene) -> free-text assessment of balance, focal point, alignment",
       "the visual balance of the top-down plan: visual weight across quadrants, focal point, alignment",
       {"balanced"}, {"imbalanced"}},
  };
  return t;
}

const JudgeTool* FindJudgeTool(const std::string& name) {
  for (const auto& t : JudgeTools())
    if (t.name == name) return &t;
  return nullptr;
}

JudgeStatus MapVerdict(const JudgeTool& tool, const std::string& verdict) {
  for (const auto& p : tool.pass)
    if (p == verdict) return JudgeStatus::kPass;
  for (const auto& f : tool.fail)
    if (f == verdict) return JudgeStatus::kFail;
  return JudgeStatus::kError;
}

std::string JudgeToolReference() {
  std::ostringstream o;
  for (const auto& t : JudgeTools())
    o << "- " << t.name << (t.vision ? " (vlm_check, on the rendered plan)" : " (llm_check)") << ": " << t.judges
      << "; answers " << Join(t.pass, "/") << " (pass) or " << Join(t.fail, "/") << " (fail)\n";
  return o.str();
}

Json JudgeResult::ToJson() const {
  Json j = {{"id", id},           {"kind", kind},       {"tool", tool},
            {"criterion", criterion}, {"tier", tier},   {"status", ToString(status)},
            {"verdict", verdict}, {"explanation", explanation}};
  if (!conflicting_pair.empty()) j["conflicting_pair"] = conflicting_pair;
  return j;
}

Json SceneFacts(const Scene& scene, const ConstraintSet& set) {
  Json facts;
  RoomModel room = BuildRoom(scene, set.scene_path.value_or("scene"));
  Vec2 lo, hi;
  room.floor.BoundingBox(&lo, &hi);
  Json poly = Json::array();
  for (size_t i = 0; i < room.floor.size(); ++i) poly.push_back(Vec(room.floor.vertices()[i]));
  facts["room"] = {{"shape", room.shape},
                   {"floor_polygon_xz", poly},
                   {"floor_area_m2", R3(room.floor.Area())},
                   {"bounding_box_m", Json::array({R3(hi.x() - lo.x()), R3(hi.y() - lo.y())})},
                   {"ceiling_height_m", R3(room.ceiling_height)}};
  Json walls = Json::array();
  for (const auto& w : room.walls)
    walls.push_back({{"name", w.name}, {"from_xz", Vec(w.start)}, {"to_xz", Vec(w.end)}, {"facing", R3(w.facing)}});
  facts["walls"] = walls;
  Json openings = Json::array();
  for (const auto& o : room.openings) {
    Json e = {{"name", o.name},
              {"kind", o.kind == OpeningKind::kDoor ? "door" : o.kind == OpeningKind::kWindow ? "window" : "opening"},
              {"wall", room.walls[o.wall].name},
              {"center_xz", Vec(room.OpeningCenter(o))},
              {"inward_normal_xz", Vec(room.walls[o.wall].normal)},
              {"width_m", R3(o.width)},
              {"bottom_m", R3(o.bottom)},
              {"top_m", R3(o.top)}};
    if (o.kind == OpeningKind::kDoor) {
      e["swing"] = ToString(o.swing);
      e["hinge"] = ToString(o.hinge);
      if (o.main) e["main"] = true;
    }
    openings.push_back(e);
  }
  facts["openings"] = openings;
  Json heat = Json::array();
  for (const auto& h : room.heat_sources)
    heat.push_back({{"name", h.name}, {"type", h.vent ? "vent" : "radiator"}, {"center_xz", Vec(h.footprint.pose.center())}});
  if (!heat.empty()) facts["heat_sources"] = heat;
  Json items = Json::array();
  for (const auto& it : scene.furniture) {
    Json e = {{"name", it.name},
              {"category", it.category},
              {"placement", it.placement.ToString()},
              {"orientation", ToString(it.orientation)},
              {"location", Vec(it.location)},
              {"dimensions", Vec(it.dimensions)},
              {"facing", R3(it.facing)}};
    if (it.fixed) e["fixed"] = true;
    for (const auto& [name, st] : it.states) {
      Json s = {{"offset", Vec(st.offset)}};
      if (st.dimensions) s["dimensions"] = Vec(*st.dimensions);
      e["states"][name] = s;
    }
    for (const auto& [mode, pose] : it.poses) e["poses"][mode] = {{"location", Vec(pose.location)}, {"facing", R3(pose.facing)}};
    items.push_back(e);
  }
  facts["items"] = items;
  Json personas = Json::array();
  for (const auto& p : set.personas) {
    Json params;
    for (const auto& [name, v] : p.params)
      params[name] = v.is_range ? Json::array({R3(v.lo), R3(v.hi)}) : Json(R3(v.lo));
    Json e = {{"id", p.id}, {"body", p.body}, {"mobility", p.mobility}, {"parameters", params}};
    if (p.height_m > 0) e["height_m"] = p.height_m;
    personas.push_back(e);
  }
  facts["personas"] = personas;
  for (const char* key : {"activities", "modes", "clusters", "zones"})
    if (set.raw.contains(key)) facts[key] = set.raw[key];
  if (!scene.zones.is_null() && !scene.zones.empty()) facts["solved_zone_rectangles"] = scene.zones;
  return facts;
}

std::string ReadPng(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot read the plan image");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string bytes = ss.str();
  static const std::string kSignature("\x89PNG\r\n\x1a\n", 8);
  if (bytes.compare(0, kSignature.size(), kSignature) != 0) throw InputError(path, "", "not a PNG file");
  return bytes;
}

JudgeResult JudgeConstraint(LlmClient* client, const Constraint& c, const ConstraintSet& set, const Scene& scene,
                            const std::optional<std::string>& plan_png) {
  JudgeResult r;
  r.id = c.id;
  r.kind = c.kind;
  r.tool = c.Str("tool");
  r.criterion = c.criterion;
  r.tier = c.tier;
  const JudgeTool* tool = FindJudgeTool(r.tool);
  if (!tool) {
    r.status = JudgeStatus::kError;
    r.explanation = "unknown judge tool \"" + r.tool + "\"";
    return r;
  }
  if (!client || !client->config().Configured()) {
    r.status = JudgeStatus::kSkipped;
    r.explanation = "no LLM endpoint configured (" + (client ? client->config().Problem() : LlmConfig{}.Problem()) + ")";
    return r;
  }
  if (tool->vision && (!plan_png || plan_png->empty())) {
    r.status = JudgeStatus::kSkipped;
    r.explanation = "no plan image to show the VLM (render the plan to PNG first)";
    return r;
  }

  // The question, with what the tool looks at.
  Json ask = {{"constraint_id", c.id}, {"criterion", c.criterion}, {"tool", tool->name}, {"rule", c.rule}};
  if (!c.Str("question").empty()) ask["question"] = c.Str("question");
  if (!c.if_fail.empty()) ask["if_fail"] = c.if_fail;
  if (!c.activity.empty()) ask["activity"] = c.activity;
  if (!c.modes.empty()) ask["modes"] = c.modes;
  if (c.HasSel("targets")) {
    Json names = Json::array();
    for (int i : ResolveItems(c.Sel("targets"), scene, set)) names.push_back(scene.furniture[i].name);
    ask["targets"] = names;
  }
  std::vector<std::string> vocab = tool->pass;
  vocab.insert(vocab.end(), tool->fail.begin(), tool->fail.end());

  std::ostringstream system;
  system << kJudgeRole << "\n\nTool: " << tool->signature << "\nIt judges " << tool->judges << ".\n";
  system << "Verdicts: " << Join(tool->pass, ", ") << " mean the constraint passes; " << Join(tool->fail, ", ")
         << " mean it fails.\n";
  system << "Answer with one JSON object and nothing else: {\"verdict\": one of " << Join(vocab, "|")
         << ", \"explanation\": one or two sentences naming the objects and measurements your verdict rests on";
  if (tool->name == "multi_activity_check") system << ", \"conflicting_pair\": [two activity or object names] or []";
  if (tool->vision) system << ", \"assessment\": a free-text assessment of balance, focal point and alignment";
  system << "}.";

  std::string user = "Constraint:\n" + ask.dump(1) + "\n\nScene data:\n" + SceneFacts(scene, set).dump() + "\n";
  if (tool->vision) user += "\nThe image is the top-down plan of this layout (north up).\n";

  Json props = {{"verdict", {{"type", "string"}, {"enum", vocab}}}, {"explanation", {{"type", "string"}}}};
  std::vector<std::string> required = {"verdict", "explanation"};
  if (tool->name == "multi_activity_check") {
    props["conflicting_pair"] = {{"type", "array"}, {"items", {{"type", "string"}}}};
    required.push_back("conflicting_pair");
  }
  if (tool->vision) {
    props["assessment"] = {{"type", "string"}};
    required.push_back("assessment");
  }
  ChatRequest req;
  req.purpose = tool->name + " for " + c.id;
  req.messages.push_back(ChatMessage::Text("system", system.str()));
  req.messages.push_back(tool->vision ? ChatMessage::TextAndImage(user, *plan_png) : ChatMessage::Text("user", user));
  req.json_schema = Json{{"type", "object"}, {"properties", props}, {"required", required}, {"additionalProperties", false}};
  req.schema_name = tool->name;
  req.strict_schema = true;

  try {
    ChatResponse a = client->Chat(req);
    Json j = ExtractJson(a.content, tool->name + " answer");
    if (!j.is_object() || !j.contains("verdict") || !j["verdict"].is_string()) {
      r.status = JudgeStatus::kError;
      r.explanation = "the answer has no \"verdict\" string";
      return r;
    }
    r.verdict = j["verdict"].get<std::string>();
    if (j.contains("explanation") && j["explanation"].is_string()) r.explanation = j["explanation"].get<std::string>();
    if (tool->vision && j.contains("assessment") && j["assessment"].is_string())
      r.explanation = j["assessment"].get<std::string>() + (r.explanation.empty() ? "" : " — " + r.explanation);
    if (j.contains("conflicting_pair") && j["conflicting_pair"].is_array())
      for (const auto& x : j["conflicting_pair"])
        if (x.is_string()) r.conflicting_pair.push_back(x.get<std::string>());
    r.status = MapVerdict(*tool, r.verdict);
    if (r.status == JudgeStatus::kError)
      r.explanation = "the model answered \"" + r.verdict + "\", not one of " + Join(vocab, ", ") +
                      (r.explanation.empty() ? "" : " (" + r.explanation + ")");
  } catch (const LlmError& e) {
    r.status = JudgeStatus::kError;
    r.explanation = e.what();
  } catch (const InputError& e) {
    r.status = JudgeStatus::kError;
    r.explanation = "the answer is not JSON: " + e.detail();
  }
  return r;
}

std::vector<JudgeResult> JudgeConstraints(LlmClient* client, const ConstraintSet& set, const Scene& scene,
                                          const std::optional<std::string>& plan_png) {
  std::vector<JudgeResult> out;
  for (const auto& c : set.constraints)
    if (c.kind == "llm_check" || c.kind == "vlm_check") out.push_back(JudgeConstraint(client, c, set, scene, plan_png));
  return out;
}

}  // namespace f2s::llm
