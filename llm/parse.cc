#include "llm/parse.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <set>
#include <sstream>

#include "dsl/constraint_kinds.h"
#include "dsl/constraints_io.h"
#include "dsl/persona_table.h"
#include "dsl/scene_io.h"
#include "llm/judge.h"

#ifndef F2S_DEFAULT_SOURCE_DIR
#define F2S_DEFAULT_SOURCE_DIR "."
#endif

namespace f2s::llm {

namespace fs = std::filesystem;

namespace {

constexpr const char* kFormat = "function2scene/constraints@1";

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot read file");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string Num(double v) {
  std::ostringstream o;
  o << std::setprecision(6) << v;
  return o.str();
}

std::string Join(const std::vector<std::string>& v, const std::string& sep) {
  std::string out;
  for (size_t i = 0; i < v.size(); ++i) out += (i ? sep : "") + v[i];
  return out;
}

std::string ExeDir() {
  std::error_code ec;
  fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : p.parent_path().string();
}

bool IsExampleDir(const fs::path& d) {
  std::error_code ec;
  return fs::is_regular_file(d / "brief.md", ec) && fs::is_regular_file(d / "constraints.json", ec);
}

// Path of `target` as written in a file that lives in `from_dir`.
std::string RelativeTo(const std::string& target, const std::string& from_dir) {
  std::error_code ec;
  fs::path t = fs::weakly_canonical(fs::absolute(target, ec), ec);
  fs::path f = fs::weakly_canonical(fs::absolute(from_dir.empty() ? "." : from_dir, ec), ec);
  fs::path r = t.lexically_relative(f);
  return r.empty() ? t.string() : r.string();
}

std::string ParamTypeText(const ParamSpec& p) {
  switch (p.type) {
    case ParamType::kNumber: return "number or persona ref";
    case ParamType::kRange: return "[min, max] or persona ref";
    case ParamType::kSelector: return "selector or list of selectors";
    case ParamType::kBool: return "true/false";
    case ParamType::kString: return "string";
    case ParamType::kEnum: return "one of " + Join(p.values, "|");
    case ParamType::kPairs: return "[[a, b], ...] item-name pairs";
    case ParamType::kSize: return "[width, depth] in m";
  }
  return "value";
}

const char* kTaskDescription = R"(You are the parser of Function2Scene, a function-driven interior-design agent. You read a functional design brief: who will use a room and what they need to do there. You turn it into a constraint file that a numeric layout solver optimizes and checks, tier by tier.

From the brief, derive:
- personas: each distinct kind of occupant (body adult/child/senior, mobility none/wheelchair/walker/cane); their anthropometric parameters come from a table, so only give "overrides" when the brief states a number.
- activities: what each persona does here, the objects each activity uses, the ordered sequence of objects touched (starting at the entry door when people walk in), and the modes it happens in.
- modes: the room's configurations (office, movie night, sleep, ...), with the states items take in each (a sofa bed "deployed") and the items that move to a pose of their own ("moves").
- clusters: functionally grouped items, one anchor and its members; zones: the free floor area each activity needs near its cluster.
- constraints: the functional design constraints, grounded in the 17 criteria below (Spatial S1-S5, Ergonomic E1-E4, Activity A1-A4, Environmental N1-N4). Cover every criterion the brief bears on; always include the basic S1 and S2 constraints (inside the room, no overlaps, supported, doors and windows clear). Parameterize thresholds by the personas ("persona:<id>.<param>"), so a wheelchair user gets wider paths than a standing adult.

Prefer numeric kinds: anything that can be measured (distances, widths, angles, heights, clear areas, sightlines) must use a numeric kind so the solver can optimize it. Use "llm_check" or "vlm_check" only for what has no measurable form (whether storage is large enough, whether the plan reads as balanced), with a precise "question".

Also write "description": the parsed scene description, an unambiguous restatement of the brief for a layout generator: the room, its openings, every furniture item by the name you use, the zones and modes, and the functional intent.)";

const char* kOutputFormat = R"(Output format: one JSON object and nothing else (no prose, no comments, no Markdown), with these keys:
- "format": "function2scene/constraints@1"
- "description": string
- "personas": [{"id", "body", "mobility", optional "height_m", optional "overrides": {param: number or [min, max]}}]
- "activities": [{"id", "personas": [ids], "objects": [item names], "sequence": [selectors, in order of use], "modes": [mode ids]}]
- "modes": [{"id", optional "states": {item: state}, optional "moves": [items]}]
- "clusters": [{"id", "anchor": item, "members": [items]}]
- "zones": [{"id", "cluster": cluster id, "size_m": [width, depth], "max_distance_m": number, optional "modes": [mode ids]}]
- "constraints": [{"id", "criterion", "kind", kind parameters..., optional "tier", optional "modes", optional "weight", optional "activity", optional "optional": true, "rule", "if_fail"}]

Rules:
- Every "id" is unique; name constraints "<criterion>-<short-name>" (e.g. "E1-door-desk").
- "criterion" is one of the 17 codes; leave "tier" out to use the criterion's default tier, give it only to deviate on purpose.
- "rule" states the requirement in one sentence (the RULE); "if_fail" says how to repair it (the IF FAIL action).
- Only the parameters listed for a kind are accepted; a parameter marked (required) must be given.
- Item names are lower_snake_case and the same everywhere (activities, clusters, selectors). Use door:<name> and window:<name> for openings.
- A mode's "states" may only name states the scene's items declare; "modes" of a constraint must be declared mode ids.
- Numbers are in metres and degrees.)";

}  // namespace

// ---------------------------------------------------------------------------
// Reference text generated from the tables.

std::string CriteriaReference() {
  std::ostringstream o;
  for (const auto& c : Criteria()) o << "- " << c << " " << CriterionTitle(c) << ": default tier T" << DefaultTier(c) << "\n";
  return o.str();
}

std::string KindReference() {
  std::ostringstream o;
  for (const auto& k : ConstraintKinds()) {
    o << "- " << k.name << " ["
      << (k.cls == KindClass::kNumeric ? "numeric" : k.cls == KindClass::kCheckOnly ? "numeric, check only" : "judged after solving")
      << (k.criteria.empty() ? "" : "; " + Join(k.criteria, ", ")) << "]: " << k.summary << "\n";
    for (const auto& p : k.params) {
      o << "    " << p.name << ": " << ParamTypeText(p);
      if (p.required) o << " (required)";
      else if (p.type == ParamType::kNumber && p.has_default) o << " (default " << Num(p.default_number) << ")";
      else if (p.type == ParamType::kBool && p.has_default) o << " (default " << p.default_text << ")";
      else if (!p.default_text.empty()) o << " (default " << p.default_text << ")";
      else o << " (optional)";
      o << "\n";
    }
  }
  return o.str();
}

std::string PersonaReference() {
  std::ostringstream o;
  o << "bodies: " << Join(kBodies, ", ") << "; mobilities: " << Join(kMobilities, ", ") << "\n";
  o << "parameters (refer to them as \"persona:<id>.<param>\"; \"persona:*.<param>\" takes the most demanding value over "
       "the personas of the constraint's activity; a range parameter takes \".min\" or \".max\" where a number is needed):\n";
  for (const auto& p : PersonaParameters())
    o << "- " << p.name << (p.range ? " [min, max]" : "") << ": " << p.doc << "\n";
  return o.str();
}

std::string SelectorReference() {
  return "an item name; \"all\"; \"floor\" (floor items); \"wall\" (wall items); \"category:<c>\" (bed, sofa, chair, desk, "
         "table, storage, screen, rug, lamp, plant, curtain, ...); \"cluster:<id>\"; \"zone:<id>\"; \"door:<name>\" (its "
         "approach point); \"window:<name>\"; \"point:[x, z]\". A selector that matches nothing is an error unless the "
         "constraint has \"optional\": true.\n";
}

Json ConstraintFileSchema() {
  auto str = [] { return Json{{"type", "string"}}; };
  auto strs = [] { return Json{{"type", "array"}, {"items", {{"type", "string"}}}}; };
  auto obj = [](Json props, std::vector<std::string> required) {
    return Json{{"type", "object"}, {"properties", std::move(props)}, {"required", std::move(required)}};
  };
  Json persona = obj({{"id", str()},
                      {"body", {{"type", "string"}, {"enum", kBodies}}},
                      {"mobility", {{"type", "string"}, {"enum", kMobilities}}},
                      {"height_m", {{"type", "number"}}},
                      {"overrides", {{"type", "object"}}}},
                     {"id"});
  Json activity = obj({{"id", str()}, {"personas", strs()}, {"objects", strs()}, {"sequence", strs()}, {"modes", strs()}},
                      {"id", "objects"});
  Json mode = obj({{"id", str()}, {"states", {{"type", "object"}, {"additionalProperties", {{"type", "string"}}}}}, {"moves", strs()}},
                  {"id"});
  Json cluster = obj({{"id", str()}, {"anchor", str()}, {"members", strs()}}, {"id", "anchor", "members"});
  Json zone = obj({{"id", str()},
                   {"cluster", str()},
                   {"size_m", {{"type", "array"}, {"items", {{"type", "number"}}}}},
                   {"max_distance_m", {{"type", "number"}}},
                   {"modes", strs()}},
                  {"id", "cluster"});
  Json constraint = obj({{"id", str()},
                         {"criterion", {{"type", "string"}, {"enum", Criteria()}}},
                         {"kind", {{"type", "string"}, {"enum", KindNames()}}},
                         {"tier", {{"type", "integer"}, {"minimum", 1}, {"maximum", 6}}},
                         {"rule", str()},
                         {"if_fail", str()}},
                        {"id", "criterion", "kind", "rule"});
  auto arr = [](Json items) { return Json{{"type", "array"}, {"items", std::move(items)}}; };
  Json root = obj({{"format", {{"type", "string"}, {"enum", {kFormat}}}},
                   {"description", str()},
                   {"personas", arr(persona)},
                   {"activities", arr(activity)},
                   {"modes", arr(mode)},
                   {"clusters", arr(cluster)},
                   {"zones", arr(zone)},
                   {"constraints", arr(constraint)}},
                  {"format", "description", "personas", "activities", "modes", "constraints"});
  root["additionalProperties"] = false;
  return root;
}

namespace {

// One array element on one line, its "name" or "id" first (nlohmann sorts
// object keys, which buries the name at the end).
std::string ElementLine(const Json& e) {
  if (!e.is_object()) return e.dump();
  const char* first = e.contains("name") ? "name" : e.contains("id") ? "id" : nullptr;
  if (!first) return e.dump();
  std::string out = "{" + Json(first).dump() + ":" + e[first].dump();
  for (auto it = e.begin(); it != e.end(); ++it)
    if (it.key() != first) out += "," + Json(it.key()).dump() + ":" + it.value().dump();
  return out + "}";
}

}  // namespace

std::string PromptJson(const Json& j) {
  if (!j.is_object()) return j.dump();
  std::string out = "{\n";
  size_t i = 0;
  for (auto it = j.begin(); it != j.end(); ++it, ++i) {
    out += " " + Json(it.key()).dump() + ": ";
    if (it.value().is_array() && !it.value().empty() && (it.value()[0].is_object() || it.value()[0].is_array())) {
      out += "[\n";
      for (size_t k = 0; k < it.value().size(); ++k)
        out += "  " + ElementLine(it.value()[k]) + (k + 1 < it.value().size() ? ",\n" : "\n");
      out += " ]";
    } else {
      out += it.value().dump();
    }
    out += i + 1 < j.size() ? ",\n" : "\n";
  }
  return out + "}";
}

// ---------------------------------------------------------------------------
// The example.

std::string DefaultExampleDir() {
  std::vector<fs::path> candidates;
  std::string exe = ExeDir();
  if (!exe.empty()) {
    fs::path e(exe);
    candidates.push_back(e / "../examples/spare_room");
    candidates.push_back(e / "../../examples/spare_room");
    candidates.push_back(e / "../share/function2scene/examples/spare_room");
  }
  candidates.push_back(fs::path(F2S_DEFAULT_SOURCE_DIR) / "examples/spare_room");
  for (const auto& c : candidates)
    if (IsExampleDir(c)) return fs::weakly_canonical(c).string();
  std::string looked;
  for (const auto& c : candidates) looked += (looked.empty() ? "" : ", ") + c.lexically_normal().string();
  throw InputError("examples/spare_room", "",
                   "cannot find the one-shot example (brief.md and constraints.json); looked in " + looked +
                       "; pass --example DIR");
}

OneShotExample LoadOneShotExample(const std::string& dir) {
  OneShotExample ex;
  ex.dir = dir;
  if (!IsExampleDir(dir))
    throw InputError(dir, "", "not a one-shot example directory: expected brief.md and constraints.json in it");
  ex.brief = ReadText((fs::path(dir) / "brief.md").string());
  std::string cpath = (fs::path(dir) / "constraints.json").string();
  ex.constraints = ReadJsonFile(cpath);
  (void)ParseConstraints(ex.constraints, cpath);  // a broken example would teach the model errors
  ex.constraints.erase("scene");
  std::error_code ec;
  fs::path spath = fs::path(dir) / "scene.json";
  if (fs::is_regular_file(spath, ec)) ex.scene = ReadJsonFile(spath.string());
  return ex;
}

// ---------------------------------------------------------------------------
// Prompt.

namespace {

std::string SystemPrompt() {
  std::ostringstream o;
  o << kTaskDescription << "\n\n" << kOutputFormat << "\n\n";
  o << "The 17 criteria and their default tiers (T1 is satisfied first, T6 last):\n" << CriteriaReference() << "\n";
  o << "Constraint kinds and their parameters:\n" << KindReference() << "\n";
  o << "Judge tools of llm_check and vlm_check (judged on the solved layout, reported, never optimized):\n"
    << JudgeToolReference() << "\n";
  o << "Selectors (targets, a, b, from, to, doors, windows, screen, viewer, sequence):\n" << SelectorReference() << "\n";
  o << "Personas:\n" << PersonaReference() << "\n";
  o << "Scenes use metres, +X east, +Y up, +Z south, origin at the floor centre; facing is a compass bearing "
       "(0 north, 90 east, 180 south, 270 west).\n";
  return o.str();
}

std::string UserTurn(const std::string& brief, const std::optional<Json>& scene) {
  std::string s = "Design brief:\n\n" + brief + "\n";
  if (scene) {
    s += "\nThe scene (layout DSL) this brief is for. Use exactly its item, door, window and wall names, and only the "
         "states its items declare:\n" +
         scene->dump() + "\n";
  } else {
    s += "\nNo scene exists yet: choose lower_snake_case item names for every object the brief implies; the furniture "
         "step will create items with exactly these names.\n";
  }
  s += "\nAnswer with the constraint file (function2scene/constraints@1) as one JSON object.";
  return s;
}

}  // namespace

std::vector<ChatMessage> BuildParseMessages(const std::string& brief, const OneShotExample& example,
                                            const std::optional<Json>& scene_json) {
  std::vector<ChatMessage> m;
  m.push_back(ChatMessage::Text("system", SystemPrompt()));
  // The one-shot pair, shaped like the real turn: with the example's scene
  // only when the real brief comes with one.
  std::optional<Json> example_scene = scene_json ? example.scene : std::nullopt;
  m.push_back(ChatMessage::Text("user", UserTurn(example.brief, example_scene)));
  m.push_back(ChatMessage::Text("assistant", PromptJson(example.constraints)));
  m.push_back(ChatMessage::Text("user", UserTurn(brief, scene_json)));
  return m;
}

// ---------------------------------------------------------------------------
// Validation.

std::vector<std::string> ValidateConstraintJson(const Json& j, const std::string& label, const Scene* scene,
                                                int max_errors, ConstraintSet* out) {
  std::vector<std::string> errors;
  auto check = [&](const Json& doc, ConstraintSet* set) {
    ConstraintSet s = ParseConstraints(doc, label);
    if (scene) BindToScene(&s, *scene);
    if (set) *set = std::move(s);
  };
  std::string first_pointer;
  try {
    check(j, out);
    return errors;
  } catch (const InputError& e) {
    errors.push_back(e.what());
    first_pointer = e.pointer();
  }
  // One error per constraint: check each entry alone against the rest of the
  // file (which must itself be valid for that to mean anything).
  if (first_pointer.rfind("/constraints/", 0) != 0 || !j.is_object() || !j.contains("constraints") ||
      !j["constraints"].is_array())
    return errors;
  Json base = j;
  base["constraints"] = Json::array();
  try {
    check(base, nullptr);
  } catch (const InputError&) {
    return errors;
  }
  std::set<std::string> seen(errors.begin(), errors.end());
  const Json& list = j["constraints"];
  for (size_t i = 0; i < list.size() && int(errors.size()) < max_errors; ++i) {
    Json one = base;
    one["constraints"].push_back(list[i]);
    try {
      check(one, nullptr);
    } catch (const InputError& e) {
      std::string ptr = e.pointer();
      const std::string zero = "/constraints/0";
      if (ptr.rfind(zero, 0) == 0) ptr = "/constraints/" + std::to_string(i) + ptr.substr(zero.size());
      std::string msg = (label.empty() ? std::string("<input>") : label) + ": at " + (ptr.empty() ? "/" : ptr) + ": " + e.detail();
      if (seen.insert(msg).second) errors.push_back(msg);
    }
  }
  return errors;
}

// ---------------------------------------------------------------------------
// The parse.

ParseResult ParseBrief(LlmClient& client, const std::string& brief, const ParseOptions& options) {
  if (brief.find_first_not_of(" \t\r\n") == std::string::npos)
    throw InputError(options.brief_path, "", "the brief is empty");
  const OneShotExample example = LoadOneShotExample(options.example_dir.empty() ? DefaultExampleDir() : options.example_dir);
  std::optional<Json> scene_json;
  std::optional<Scene> scene;
  if (!options.scene_path.empty()) {
    scene_json = ReadJsonFile(options.scene_path);
    scene = SceneFromJson(*scene_json, options.scene_path);
  }
  const std::string label = options.output_path.empty() ? std::string("constraints (model answer)") : options.output_path;
  const std::string out_dir = options.output_path.empty() ? std::string(".") : fs::path(options.output_path).parent_path().string();

  ChatRequest request;
  request.purpose = "parse brief";
  request.json_schema = ConstraintFileSchema();
  request.schema_name = "function2scene_constraints";
  AskOptions ask;
  ask.what = "constraint file";
  ask.label = label;
  ask.repair_rounds = options.repair_rounds;
  if (!options.output_path.empty()) ask.raw_answer_path = options.output_path + ".raw.txt";

  ConstraintSet set;
  auto validate = [&](Json* doc) {
    // Normalize what the model cannot know: where the files are.
    if (!doc->contains("format")) (*doc)["format"] = kFormat;
    doc->erase("scene");
    doc->erase("brief");
    if (!options.scene_path.empty()) (*doc)["scene"] = RelativeTo(options.scene_path, out_dir);
    if (!options.brief_path.empty()) (*doc)["brief"] = RelativeTo(options.brief_path, out_dir);
    return ValidateConstraintJson(*doc, label, scene ? &*scene : nullptr, options.max_reported_errors, &set);
  };
  AskResult a = AskJson(client, BuildParseMessages(brief, example, scene_json), request, validate, ask);
  ParseResult result;
  result.constraints = std::move(a.value);
  result.set = std::move(set);
  result.rounds = a.rounds;
  result.repaired = std::move(a.repaired);
  return result;
}

}  // namespace f2s::llm
