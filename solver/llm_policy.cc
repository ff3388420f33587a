#include "solver/llm_policy.h"

#include <cmath>
#include <sstream>

#include "checks/check_util.h"
#include "llm/json_extract.h"

namespace f2s {

namespace {

double R3(double v) { return std::round(v * 1000.0) / 1000.0; }
Json P(const Vec2& v) { return Json::array({R3(v.x()), R3(v.y())}); }

const char* ToString(OpeningKind k) {
  switch (k) {
    case OpeningKind::kDoor: return "door";
    case OpeningKind::kWindow: return "window";
    case OpeningKind::kOpening: return "opening";
  }
  return "?";
}

std::string SystemPrompt(const LlmPolicyOptions& o) {
  std::ostringstream s;
  s << "You are the refinement step of Function2Scene, an interior-design agent that checks a furniture layout "
       "against functional design constraints one at a time, in priority order, and repairs each failing one with a "
       "targeted local adjustment.\n\n"
       "Conventions: metres; +X east, +Y up, +Z south; `facing` is a compass bearing of an item's front (0 north = -Z, "
       "90 east = +X, 180 south, 270 west). Each item is given by the centre of its footprint in this mode, its "
       "footprint size [width, depth] in its own frame (width across its front), its bottom and top heights and its "
       "facing.\n\n"
       "A move translates ONE item by dx (east) and dz (south) metres and turns it by rotate_deg degrees clockwise seen "
       "from above (facing increases). Items standing on it ride along. Bounds: |dx| and |dz| at most "
    << Fmt(o.limits.max_step_m, 2) << " m, |rotate_deg| at most " << Fmt(o.limits.max_rotate_deg, 0)
    << "; fixed items cannot move. Make the smallest local change that makes this constraint pass. After your move "
       "the constraint is re-checked; a move that breaks an already satisfied constraint of higher priority (a lower "
       "tier number) is undone and the constraint skipped, and a move that makes the measured violation worse is "
       "undone. Follow the constraint's IF FAIL guidance where it applies.\n\n"
    << DesignStandardsText(o.standards)
    << "\n\nAnswer with one JSON object and nothing else: {\"item\": \"<name of the item to move>\", \"dx\": <number>, "
       "\"dz\": <number>, \"rotate_deg\": <number>, \"reason\": \"<one sentence>\"}. If no single local move of one "
       "item can help (the item must be replaced or resized), answer with \"item\": \"\" and say why in reason.";
  return s.str();
}

Json ItemsJson(const CheckContext& ctx) {
  Json items = Json::array();
  for (const auto& g : ctx.layout.items) {
    const Item& it = ctx.scene.furniture[g.index];
    Json j = {{"name", it.name},
              {"category", it.category},
              {"placement", it.placement.ToString()},
              {"orientation", ToString(it.orientation)},
              {"center", P(g.box.pose.center())},
              {"footprint", {R3(2 * g.box.half_w), R3(2 * g.box.half_d)}},
              {"bottom", R3(g.bottom)},
              {"top", R3(g.top)},
              {"facing", R3(NormalizeBearing(g.facing))}};
    if (it.fixed) j["fixed"] = true;
    items.push_back(j);
  }
  return items;
}

Json RoomJson(const CheckContext& ctx) {
  Json floor = Json::array();
  for (const auto& v : ctx.room.floor.vertices()) floor.push_back(P(v));
  Json walls = Json::array();
  for (const auto& w : ctx.room.walls)
    walls.push_back({{"name", w.name}, {"from", P(w.start)}, {"to", P(w.end)}, {"inward_facing", R3(w.facing)}});
  Json openings = Json::array();
  for (const auto& o : ctx.room.openings) {
    Json j = {{"name", o.name}, {"kind", ToString(o.kind)}, {"wall", ctx.room.walls[o.wall].name},
              {"center", P(ctx.room.OpeningCenter(o))}, {"width", R3(o.width)}, {"bottom", R3(o.bottom)},
              {"top", R3(o.top)}};
    if (o.kind == OpeningKind::kDoor) j["swing"] = ToString(o.swing);
    openings.push_back(j);
  }
  Json heat = Json::array();
  for (const auto& h : ctx.room.heat_sources)
    heat.push_back({{"name", h.name}, {"vent", h.vent}, {"center", P(h.footprint.pose.center())}});
  Json room = {{"floor_polygon", floor}, {"walls", walls}, {"openings", openings},
               {"ceiling_height", R3(ctx.room.ceiling_height)}};
  if (!heat.empty()) room["heat_sources"] = heat;
  return room;
}

// Measurements as the check produced them, numbers rounded so that equal
// layouts give equal prompts (and equal digests).
Json Rounded(const Json& j) {
  if (j.is_number_float()) return R3(j.get<double>());
  if (j.is_array() || j.is_object()) {
    Json out = j;
    for (auto it = out.begin(); it != out.end(); ++it) *it = Rounded(*it);
    return out;
  }
  return j;
}

class LlmPolicy : public RepairPolicy {
 public:
  LlmPolicy(ChatBackend& chat, const LlmPolicyOptions& o) : chat_(chat), opt_(o) {}
  std::string name() const override { return "llm"; }

  std::optional<RepairMove> Propose(const RepairRequest& req, std::string* why) override {
    llm::ChatRequest cr = LlmRepairRequest(req, opt_);
    Json context = {{"constraint", req.constraint.id}, {"mode", req.ctx.mode.id}, {"attempt", int(req.history.size())}};
    llm::ChatResponse resp = chat_.Chat(cr, context);
    ++calls_;
    prompt_tokens_ += resp.prompt_tokens;
    completion_tokens_ += resp.completion_tokens;
    std::optional<RepairMove> m = ParseLlmMove(resp.content, why);
    if (m) m->mode = req.ctx.mode.id;
    return m;
  }
  int calls() const override { return calls_; }
  long long prompt_tokens() const override { return prompt_tokens_; }
  long long completion_tokens() const override { return completion_tokens_; }

 private:
  ChatBackend& chat_;
  LlmPolicyOptions opt_;
  int calls_ = 0;
  long long prompt_tokens_ = 0, completion_tokens_ = 0;
};

}  // namespace

llm::ChatRequest LlmRepairRequest(const RepairRequest& req, const LlmPolicyOptions& o) {
  const Constraint& c = req.constraint;
  Json constraint = {{"id", c.id}, {"criterion", c.criterion}, {"tier", c.tier}, {"kind", c.kind},
                     {"mode", req.ctx.mode.id}, {"rule", c.rule}, {"if_fail", c.if_fail}};
  Json params = Json::object();
  if (c.raw.is_object())
    for (auto it = c.raw.begin(); it != c.raw.end(); ++it)
      if (it.key() != "id" && it.key() != "criterion" && it.key() != "rule" && it.key() != "if_fail" && it.key() != "kind")
        params[it.key()] = it.value();
  constraint["parameters"] = params;
  Json attempts = Json::array();
  size_t first = req.history.size() > size_t(o.history_limit) ? req.history.size() - o.history_limit : 0;
  for (size_t k = first; k < req.history.size(); ++k) {
    const auto& a = req.history[k];
    Json mv = {{"item", a.move.item}, {"dx", R3(a.move.dx)}, {"dz", R3(a.move.dz)}, {"rotate_deg", R3(a.move.rotate_deg)}};
    Json j = {{"move", mv}, {"outcome", ToString(a.outcome)}, {"violation_before", R3(a.violation_before)},
              {"violation_after", R3(a.violation_after)}};
    if (!a.note.empty()) j["note"] = a.note;
    attempts.push_back(j);
  }
  Json user = {{"constraint", constraint},
               {"measurement", Rounded(ToJson(req.result))},
               {"room", RoomJson(req.ctx)},
               {"items", ItemsJson(req.ctx)},
               {"previous_attempts", attempts}};
  std::string text =
      "This constraint fails in mode \"" + req.ctx.mode.id +
      "\". The exact measurement is under \"measurement\" (measured against threshold, margin < 0 is the "
      "violation; offenders are the items to blame; data holds kind-specific detail such as penetration depths, "
      "the path's bottleneck point or a clearance box). Propose one move.\n\n" +
      user.dump(1, ' ', false, Json::error_handler_t::replace);
  llm::ChatRequest r;
  r.messages.push_back(llm::ChatMessage::Text("system", SystemPrompt(o)));
  r.messages.push_back(llm::ChatMessage::Text("user", text));
  Json num = {{"type", "number"}};
  r.json_schema = Json{{"type", "object"},
                       {"properties",
                        {{"item", {{"type", "string"}}}, {"dx", num}, {"dz", num}, {"rotate_deg", num}, {"reason", {{"type", "string"}}}}},
                       {"required", {"item", "dx", "dz", "rotate_deg", "reason"}},
                       {"additionalProperties", false}};
  r.schema_name = "repair_move";
  r.strict_schema = true;
  r.max_tokens = o.max_tokens;
  r.purpose = "repair move";
  return r;
}

std::optional<RepairMove> ParseLlmMove(const std::string& answer, std::string* why) {
  RepairMove m;
  Json j;
  try {
    j = llm::ExtractJson(answer, "llm answer");
  } catch (const std::exception& e) {
    m.invalid = std::string("the answer is not a JSON move: ") + e.what();
    return m;
  }
  if (!j.is_object()) {
    m.invalid = "the answer is not a JSON object";
    return m;
  }
  if (!j.contains("item") || !j["item"].is_string()) {
    m.invalid = "the answer has no string \"item\"";
    return m;
  }
  m.item = j["item"].get<std::string>();
  m.description = j.contains("reason") && j["reason"].is_string() ? j["reason"].get<std::string>() : "";
  if (m.item.empty()) {
    *why = "the model proposes no local move" + (m.description.empty() ? std::string() : ": " + m.description);
    return std::nullopt;
  }
  for (const char* key : {"dx", "dz", "rotate_deg"}) {
    if (!j.contains(key)) continue;  // absent: 0
    if (!j[key].is_number()) {
      m.invalid = std::string("\"") + key + "\" is not a number";
      return m;
    }
  }
  m.dx = j.value("dx", 0.0);
  m.dz = j.value("dz", 0.0);
  m.rotate_deg = j.value("rotate_deg", 0.0);
  if (m.description.empty()) m.description = "llm move of " + m.item;
  return m;
}

std::unique_ptr<RepairPolicy> MakeLlmPolicy(ChatBackend& chat, const LlmPolicyOptions& options) {
  return std::make_unique<LlmPolicy>(chat, options);
}

}  // namespace f2s
