#include "dsl/constraints_io.h"

#include <algorithm>
#include <cassert>
#include <filesystem>
#include <map>
#include <set>
#include <tuple>

#include "dsl/constraint_kinds.h"
#include "dsl/resolve.h"
#include "dsl/room.h"

namespace f2s {

double Constraint::Num(const std::string& key) const {
  auto it = numbers.find(key);
  assert(it != numbers.end());
  return it == numbers.end() ? 0.0 : it->second;
}
const std::vector<Selector>& Constraint::Sel(const std::string& key) const {
  static const std::vector<Selector> empty;
  auto it = selectors.find(key);
  return it == selectors.end() ? empty : it->second;
}
std::string Constraint::Str(const std::string& key, const std::string& def) const {
  auto it = strings.find(key);
  return it == strings.end() ? def : it->second;
}
bool Constraint::Flag(const std::string& key) const {
  auto it = flags.find(key);
  return it != flags.end() && it->second;
}
bool Constraint::InMode(const std::string& mode) const {
  return modes.empty() || std::find(modes.begin(), modes.end(), mode) != modes.end();
}

std::vector<std::string> Constraint::ClusterIds() const {
  std::vector<std::string> ids;
  if (!Str("cluster").empty()) ids.push_back(Str("cluster"));
  if (HasSel("targets"))
    for (const auto& s : Sel("targets"))
      if (s.kind == SelectorKind::kCluster && std::find(ids.begin(), ids.end(), s.name) == ids.end()) ids.push_back(s.name);
  return ids;
}

const Persona* ConstraintSet::FindPersona(const std::string& id) const {
  for (const auto& p : personas) if (p.id == id) return &p;
  return nullptr;
}
const Activity* ConstraintSet::FindActivity(const std::string& id) const {
  for (const auto& a : activities) if (a.id == id) return &a;
  return nullptr;
}
const Mode* ConstraintSet::FindMode(const std::string& id) const {
  for (const auto& m : modes) if (m.id == id) return &m;
  return nullptr;
}
const Cluster* ConstraintSet::FindCluster(const std::string& id) const {
  for (const auto& c : clusters) if (c.id == id) return &c;
  return nullptr;
}
const Zone* ConstraintSet::FindZone(const std::string& id) const {
  for (const auto& z : zones) if (z.id == id) return &z;
  return nullptr;
}

namespace {

const char* kFormat = "function2scene/constraints@1";

std::vector<std::string> Ids(const ConstraintSet& s, const std::string& what) {
  std::vector<std::string> out;
  if (what == "persona") for (const auto& p : s.personas) out.push_back(p.id);
  if (what == "mode") for (const auto& m : s.modes) out.push_back(m.id);
  if (what == "cluster") for (const auto& c : s.clusters) out.push_back(c.id);
  if (what == "zone") for (const auto& z : s.zones) out.push_back(z.id);
  if (what == "activity") for (const auto& a : s.activities) out.push_back(a.id);
  return out;
}

std::string UnknownRef(const ConstraintSet& s, const std::string& what, const std::string& id) {
  auto ids = Ids(s, what);
  std::string plural = what == "activity" ? "activities" : what + "s";
  return "unknown " + what + " \"" + id + "\"; " +
         (ids.empty() ? "the file declares no " + plural : "declared: " + JoinQuoted(ids));
}

std::string CheckedId(const JsonView& v, std::set<std::string>* seen) {
  std::string id = v.String();
  if (id.empty()) v.Fail("expected a non-empty id");
  if (!seen->insert(id).second) v.Fail("duplicate id \"" + id + "\"");
  return id;
}

// A key an entry (a constraint, persona, mode, activity, cluster or zone)
// does not take that reads as a parameter (a constraint kind's, a unit
// suffix, a bound) is an error: a misspelt `maximum_m` silently ignored
// would leave the constraint unbounded. Free text under a key the spec does
// not name (`note`, `source`) is ignored with a warning: the spec makes only
// unknown top-level keys and kinds errors, and a file valid under it must
// load.
bool ReadsAsParameter(const std::string& key) {
  for (const auto& k : ConstraintKinds())
    for (const auto& p : k.params)
      if (p.name == key) return true;
  auto ends = [&](const std::string& suffix) {
    return key.size() > suffix.size() && key.compare(key.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  for (const char* u : {"_m", "_m2", "_deg", "_ratio", "_percent", "_s"})
    if (ends(u)) return true;
  for (const char* w : {"min", "max", "angle", "width", "depth", "height", "distance", "tier", "mode", "target"})
    if (key.find(w) != std::string::npos) return true;
  return false;
}

// `what` names the entry in the messages ("kind \"near\"", "a persona").
void CheckEntryKeys(const JsonView& v, const std::vector<std::string>& accepted, const std::string& what,
                    std::vector<std::string>* warnings) {
  for (const std::string& k : v.UnknownKeys(accepted)) {
    const std::string msg = "unknown key \"" + k + "\" for " + what;
    if (ReadsAsParameter(k)) v.FailAt(k, msg + "; accepted keys: " + JoinQuoted(accepted));
    warnings->push_back(v.file() + ": at " + v.pointer() + "/" + k + ": " + msg +
                        " ignored (free text is kept under \"description\" or a \"_\" key)");
  }
}

Persona ParsePersona(const JsonView& v, std::vector<std::string>* warnings) {
  CheckEntryKeys(v, {"id", "body", "mobility", "height_m", "overrides", "description", "name"}, "a persona", warnings);
  Persona p;
  p.id = v.At("id").String();
  if (v.Has("body")) p.body = v.At("body").Enum(kBodies);
  if (v.Has("mobility")) p.mobility = v.At("mobility").Enum(kMobilities);
  if (v.Has("height_m")) {
    p.height_m = v.At("height_m").PositiveNumber();
    if (p.height_m < 0.5 || p.height_m > 2.5) v.At("height_m").Fail("expected a body height between 0.5 and 2.5 m");
  }
  p.params = BaseParameters(p.body, p.mobility, p.height_m);
  if (v.Has("overrides")) {
    auto ov = v.At("overrides");
    ov.ExpectObject();
    std::vector<std::string> names;
    for (const auto& info : PersonaParameters()) names.push_back(info.name);
    ov.ExpectKeys(names);
    for (auto it = ov.json().begin(); it != ov.json().end(); ++it) {
      if (!it.key().empty() && it.key()[0] == '_') continue;
      const ParamInfo* info = FindPersonaParameter(it.key());
      auto one = ov.At(it.key());
      if (info->range) {
        auto r = one.Numbers(2);
        if (r[0] > r[1]) one.Fail("expected [min, max] with min <= max");
        if (r[0] < 0) one.Fail("expected non-negative heights");
        p.params[it.key()] = {r[0], r[1], true};
      } else {
        double x = one.NonNegativeNumber();
        p.params[it.key()] = {x, x, false};
      }
    }
  }
  return p;
}

Selector ParseOneSelector(const JsonView& v) {
  Selector s;
  std::string err = ParseSelector(v.String(), &s);
  if (!err.empty()) v.Fail(err);
  return s;
}

std::vector<Selector> ParseSelectors(const JsonView& v) {
  std::vector<Selector> out;
  if (v.json().is_array()) {
    if (v.Size() == 0) v.Fail("expected at least one selector");
    for (size_t i = 0; i < v.Size(); ++i) out.push_back(ParseOneSelector(v.At(i)));
  } else {
    out.push_back(ParseOneSelector(v));
  }
  return out;
}

}  // namespace

std::string ResolvePersonaRef(const ConstraintSet& set, const std::string& ref, const std::string& activity,
                              ParamValue* out) {
  const std::string prefix = "persona:";
  if (ref.rfind(prefix, 0) != 0) return "expected a number or \"persona:<id>.<param>\", got \"" + ref + "\"";
  std::string body = ref.substr(prefix.size());
  auto dot = body.find('.');
  if (dot == std::string::npos) return "persona reference \"" + ref + "\" has no \".<param>\"";
  std::string who = body.substr(0, dot), param = body.substr(dot + 1);
  std::string part;
  for (const char* suffix : {".min", ".max"}) {
    std::string s(suffix);
    if (param.size() > s.size() && param.compare(param.size() - s.size(), s.size(), s) == 0) {
      part = s.substr(1);
      param = param.substr(0, param.size() - s.size());
      break;  // one suffix: "x.max.min" is an unknown parameter, not x.max
    }
  }
  const ParamInfo* info = FindPersonaParameter(param);
  if (!info) {
    std::vector<std::string> names;
    for (const auto& p : PersonaParameters()) names.push_back(p.name);
    return "unknown persona parameter \"" + param + "\"; accepted: " + JoinQuoted(names);
  }
  if (!part.empty() && !info->range) return "\"." + part + "\" applies only to range parameters; \"" + param + "\" is a number";
  std::vector<const Persona*> group;
  static const Persona kDefault = [] {
    Persona p;
    p.id = "default";
    p.params = BaseParameters("adult", "none", 0);
    return p;
  }();
  if (who == "*") {
    const Activity* act = activity.empty() ? nullptr : set.FindActivity(activity);
    if (act && !act->personas.empty()) {
      for (const auto& id : act->personas)
        if (const Persona* p = set.FindPersona(id)) group.push_back(p);
    } else {
      for (const auto& p : set.personas) group.push_back(&p);
    }
    if (group.empty()) group.push_back(&kDefault);
  } else {
    const Persona* p = set.FindPersona(who);
    if (!p) return UnknownRef(set, "persona", who);
    group.push_back(p);
  }
  ParamValue v = group[0]->params.at(param);
  for (size_t i = 1; i < group.size(); ++i) {
    const ParamValue& w = group[i]->params.at(param);
    switch (info->demanding) {
      case Demanding::kMax: v.lo = v.hi = std::max(v.lo, w.lo); break;
      case Demanding::kMin: v.lo = v.hi = std::min(v.lo, w.lo); break;
      case Demanding::kIntersect:
        v.lo = std::max(v.lo, w.lo);
        v.hi = std::min(v.hi, w.hi);
        if (v.lo > v.hi) v.hi = v.lo;  // disjoint ranges: the tightest common point
        break;
    }
  }
  if (part == "min") v = {v.lo, v.lo, false};
  if (part == "max") v = {v.hi, v.hi, false};
  *out = v;
  return "";
}

namespace {

// A `size_m` [width, depth]: two positive numbers, each may be a persona
// reference (the turning circle's diameter as a free area's side, say).
// `sources` gets "<key>[k]" -> the reference for each one that was.
std::pair<double, double> ParseSize(const JsonView& v, const ConstraintSet& set, const std::string& activity,
                                    const std::string& key, std::map<std::string, std::string>* sources) {
  if (!v.json().is_array() || v.Size() != 2)
    v.Fail("expected [width, depth]: 2 positive numbers or persona references, got " + v.json().dump());
  double d[2];
  for (size_t k = 0; k < 2; ++k) {
    auto e = v.At(k);
    if (e.json().is_string()) {
      ParamValue pv;
      std::string err = ResolvePersonaRef(set, e.String(), activity, &pv);
      if (!err.empty()) e.Fail(err);
      if (pv.is_range) e.Fail("\"" + e.String() + "\" is a range; use \".min\" or \".max\" for a number");
      d[k] = pv.value();
      if (sources) (*sources)[key + "[" + std::to_string(k) + "]"] = e.String();
    } else {
      d[k] = e.Number();
    }
    if (!(d[k] > 0)) e.Fail("expected a positive size, got " + e.json().dump());
  }
  return {d[0], d[1]};
}

}  // namespace

ConstraintSet ParseConstraints(const Json& j, const std::string& file) {
  JsonView root(j, file);
  root.ExpectKeys({"format", "scene", "personas", "activities", "modes", "clusters", "zones", "constraints",
                   "description", "brief"});
  ConstraintSet set;
  set.file = file;
  set.raw = j;
  std::string format = root.At("format").String();
  if (format != kFormat) root.At("format").Fail("expected \"" + std::string(kFormat) + "\", got \"" + format + "\"");
  if (root.Has("scene")) {
    std::string sp = root.At("scene").String();
    std::filesystem::path base = std::filesystem::path(file).parent_path();
    set.scene_path = std::filesystem::path(sp).is_absolute() ? sp : (base / sp).string();
  }

  std::set<std::string> seen;
  if (root.Has("personas")) {
    auto pv = root.At("personas");
    pv.ExpectArray();
    seen.clear();
    for (size_t i = 0; i < pv.Size(); ++i) {
      CheckedId(pv.At(i).At("id"), &seen);
      set.personas.push_back(ParsePersona(pv.At(i), &set.warnings));
    }
  }
  if (root.Has("modes")) {
    auto mv = root.At("modes");
    mv.ExpectArray();
    seen.clear();
    for (size_t i = 0; i < mv.Size(); ++i) {
      auto m = mv.At(i);
      CheckEntryKeys(m, {"id", "states", "moves", "description"}, "a mode", &set.warnings);
      Mode mode;
      mode.id = CheckedId(m.At("id"), &seen);
      if (m.Has("states")) {
        auto sv = m.At("states");
        sv.ExpectObject();
        for (auto it = sv.json().begin(); it != sv.json().end(); ++it) mode.states[it.key()] = sv.At(it.key()).String();
      }
      if (m.Has("moves")) mode.moves = m.At("moves").Strings();
      set.modes.push_back(mode);
    }
  }
  if (set.modes.empty()) {
    Mode m;
    m.id = "default";
    m.implicit = true;
    set.modes.push_back(m);
  }
  auto check_modes = [&](const JsonView& v) {
    auto list = v.Strings();
    for (size_t i = 0; i < list.size(); ++i)
      if (!set.FindMode(list[i])) (v.json().is_array() ? v.At(i) : v).Fail(UnknownRef(set, "mode", list[i]));
    return list;
  };
  if (root.Has("activities")) {
    auto av = root.At("activities");
    av.ExpectArray();
    seen.clear();
    for (size_t i = 0; i < av.Size(); ++i) {
      auto a = av.At(i);
      CheckEntryKeys(a, {"id", "personas", "objects", "sequence", "modes", "description"}, "an activity", &set.warnings);
      Activity act;
      act.id = CheckedId(a.At("id"), &seen);
      if (a.Has("personas")) {
        act.personas = a.At("personas").Strings();
        for (size_t k = 0; k < act.personas.size(); ++k)
          if (!set.FindPersona(act.personas[k])) a.At("personas").At(k).Fail(UnknownRef(set, "persona", act.personas[k]));
      }
      if (a.Has("objects")) act.objects = a.At("objects").Strings();
      if (a.Has("sequence")) act.sequence = ParseSelectors(a.At("sequence"));
      if (a.Has("modes")) act.modes = check_modes(a.At("modes"));
      set.activities.push_back(act);
    }
  }
  if (root.Has("clusters")) {
    auto cv = root.At("clusters");
    cv.ExpectArray();
    seen.clear();
    for (size_t i = 0; i < cv.Size(); ++i) {
      auto c = cv.At(i);
      CheckEntryKeys(c, {"id", "anchor", "members", "description"}, "a cluster", &set.warnings);
      Cluster cl;
      cl.id = CheckedId(c.At("id"), &seen);
      cl.anchor = c.At("anchor").String();
      if (c.Has("members")) cl.members = c.At("members").Strings();
      set.clusters.push_back(cl);
    }
  }
  if (root.Has("zones")) {
    auto zv = root.At("zones");
    zv.ExpectArray();
    seen.clear();
    for (size_t i = 0; i < zv.Size(); ++i) {
      auto z = zv.At(i);
      CheckEntryKeys(z, {"id", "cluster", "size_m", "max_distance_m", "modes", "anchor", "description"}, "a zone",
                     &set.warnings);
      Zone zone;
      zone.id = CheckedId(z.At("id"), &seen);
      zone.cluster = z.At("cluster").String();
      const Cluster* cl = set.FindCluster(zone.cluster);
      if (!cl) z.At("cluster").Fail(UnknownRef(set, "cluster", zone.cluster));
      zone.anchor = z.Has("anchor") ? z.At("anchor").String() : cl->anchor;
      if (z.Has("size_m")) {
        std::tie(zone.width, zone.depth) = ParseSize(z.At("size_m"), set, "", "size_m", nullptr);
      }
      if (z.Has("max_distance_m")) {
        // A number or a persona reference, as the zone's size_m sides.
        auto m = z.At("max_distance_m");
        if (m.json().is_string()) {
          ParamValue pv;
          std::string err = ResolvePersonaRef(set, m.String(), "", &pv);
          if (!err.empty()) m.Fail(err);
          if (pv.is_range) m.Fail("\"" + m.String() + "\" is a range; use \".min\" or \".max\" for a number");
          if (pv.value() < 0) m.Fail("expected a non-negative distance, got " + std::to_string(pv.value()));
          zone.max_distance = pv.value();
        } else {
          zone.max_distance = m.NonNegativeNumber();
        }
      }
      if (z.Has("modes")) zone.modes = check_modes(z.At("modes"));
      set.zones.push_back(zone);
    }
  }

  auto cv = root.At("constraints");
  cv.ExpectArray();
  seen.clear();
  for (size_t i = 0; i < cv.Size(); ++i) {
    auto c = cv.At(i);
    c.ExpectObject();
    Constraint con;
    con.pointer = c.pointer();
    con.raw = c.json();
    con.id = CheckedId(c.At("id"), &seen);
    con.kind = c.At("kind").String();
    const KindSpec* spec = FindKind(con.kind);
    if (!spec) c.At("kind").Fail("unknown kind \"" + con.kind + "\"; accepted kinds: " + JoinQuoted(KindNames()));
    std::vector<std::string> keys = CommonConstraintFields();
    for (const auto& p : spec->params) keys.push_back(p.name);
    CheckEntryKeys(c, keys, "kind \"" + con.kind + "\"", &set.warnings);
    con.criterion = c.At("criterion").String();
    if (DefaultTier(con.criterion) == 0)
      c.At("criterion").Fail("unknown criterion \"" + con.criterion + "\"; accepted: " + JoinQuoted(Criteria()));
    con.tier = DefaultTier(con.criterion);
    if (c.Has("tier")) {
      con.tier = c.At("tier").Int();
      if (con.tier < 1 || con.tier > 6) c.At("tier").Fail("expected a tier from 1 to 6, got " + std::to_string(con.tier));
    }
    if (c.Has("modes")) con.modes = check_modes(c.At("modes"));
    if (c.Has("weight")) con.weight = c.At("weight").PositiveNumber();
    if (c.Has("rule")) con.rule = c.At("rule").String();
    if (c.Has("if_fail")) con.if_fail = c.At("if_fail").String();
    if (c.Has("optional")) con.optional = c.At("optional").Bool();
    if (c.Has("activity")) {
      con.activity = c.At("activity").String();
      if (!set.FindActivity(con.activity)) c.At("activity").Fail(UnknownRef(set, "activity", con.activity));
    }
    for (const auto& p : spec->params) {
      if (!c.Has(p.name)) {
        if (p.required) c.Fail("kind \"" + con.kind + "\" requires \"" + p.name + "\"");
        if (p.has_default) {
          if (p.type == ParamType::kBool) con.flags[p.name] = p.default_number != 0;
          else con.numbers[p.name] = p.default_number;
        }
        if (p.type == ParamType::kEnum && !p.default_text.empty()) con.strings[p.name] = p.default_text;
        continue;
      }
      auto v = c.At(p.name);
      switch (p.type) {
        case ParamType::kNumber: {
          if (v.json().is_string()) {
            ParamValue pv;
            std::string err = ResolvePersonaRef(set, v.String(), con.activity, &pv);
            if (!err.empty()) v.Fail(err);
            if (pv.is_range)
              v.Fail("\"" + v.String() + "\" is a range; use \".min\" or \".max\" for a number");
            con.numbers[p.name] = pv.value();
            con.sources[p.name] = v.String();
          } else {
            double x = v.Number();
            bool signed_ok = p.name == "offset_m";
            if (!signed_ok && x < 0) v.Fail("expected a non-negative number, got " + v.json().dump());
            con.numbers[p.name] = x;
          }
          break;
        }
        case ParamType::kRange: {
          if (v.json().is_string()) {
            ParamValue pv;
            std::string err = ResolvePersonaRef(set, v.String(), con.activity, &pv);
            if (!err.empty()) v.Fail(err);
            con.ranges[p.name] = pv;
            con.sources[p.name] = v.String();
          } else {
            auto r = v.Numbers(2);
            if (r[0] > r[1]) v.Fail("expected [min, max] with min <= max");
            con.ranges[p.name] = {r[0], r[1], true};
          }
          break;
        }
        case ParamType::kSelector: con.selectors[p.name] = ParseSelectors(v); break;
        case ParamType::kBool: con.flags[p.name] = v.Bool(); break;
        case ParamType::kString: con.strings[p.name] = v.String(); break;
        case ParamType::kEnum: con.strings[p.name] = v.Enum(p.values); break;
        case ParamType::kPairs: {
          v.ExpectArray();
          for (size_t k = 0; k < v.Size(); ++k) {
            auto pair = v.At(k);
            if (!pair.json().is_array() || pair.Size() != 2) pair.Fail("expected a pair of item names [a, b]");
            con.allow_pairs.emplace_back(pair.At(size_t(0)).String(), pair.At(size_t(1)).String());
          }
          break;
        }
        case ParamType::kSize: con.sizes[p.name] = ParseSize(v, set, con.activity, p.name, &con.sources); break;
      }
    }
    // Kind-specific sanity that the table cannot express.
    if (con.HasNum("min_m") && con.HasNum("max_m") && con.Num("min_m") > con.Num("max_m"))
      c.At("min_m").Fail("min_m is larger than max_m");
    if (con.HasNum("angle_deg") && con.Num("angle_deg") > 180) c.At("angle_deg").Fail("expected an angle in [0, 180] degrees");
    if (con.kind == "cluster_coherent") {
      if (con.Str("cluster").empty() && !con.HasSel("targets"))
        c.Fail("cluster_coherent needs \"cluster\" or \"targets\": \"cluster:<id>\" or a list of them");
      if (con.HasSel("targets"))
        for (const auto& t : con.Sel("targets"))
          if (t.kind != SelectorKind::kCluster) c.At("targets").Fail("expected \"cluster:<id>\" selectors");
      for (const auto& cl : con.ClusterIds())
        if (!set.FindCluster(cl)) c.Fail(UnknownRef(set, "cluster", cl));
    }
    if (con.kind == "workflow" && !con.HasSel("sequence")) {
      const Activity* act = con.activity.empty() ? nullptr : set.FindActivity(con.activity);
      if (!act || act->sequence.empty())
        c.Fail("workflow needs \"sequence\" or an \"activity\" with a sequence");
      con.selectors["sequence"] = act->sequence;
    }
    if (con.kind == "zone_free" || con.kind == "zone_separation") {
      for (const char* key : {"targets", "a", "b"}) {
        if (!con.HasSel(key)) continue;
        for (const auto& s : con.Sel(key))
          if (s.kind != SelectorKind::kZone) c.At(key).Fail("expected \"zone:<id>\" selectors");
      }
    }
    for (const auto& p : con.strings)
      if (p.first == "persona" && !set.FindPersona(p.second)) c.At("persona").Fail(UnknownRef(set, "persona", p.second));
    // Internal references of selectors: clusters and zones must be declared.
    for (const auto& [key, sels] : con.selectors)
      for (size_t k = 0; k < sels.size(); ++k) {
        const Selector& s = sels[k];
        if (!c.Has(key)) continue;  // inherited (a workflow's activity sequence): checked there
        auto at = c.At(key);
        auto where = at.json().is_array() ? at.At(k) : at;
        if (s.kind == SelectorKind::kCluster && !set.FindCluster(s.name)) where.Fail(UnknownRef(set, "cluster", s.name));
        if (s.kind == SelectorKind::kZone && !set.FindZone(s.name)) where.Fail(UnknownRef(set, "zone", s.name));
      }
    set.constraints.push_back(con);
  }
  return set;
}

ConstraintSet LoadConstraints(const std::string& path) { return ParseConstraints(ReadJsonFile(path), path); }

void BindToScene(ConstraintSet* bound, const Scene& scene) {
  const RoomModel room = BuildRoom(scene, bound->scene_path.value_or("scene"));
  // A bare name that is no item but a door, threshold or window of the
  // scene selects that opening where an opening can stand (a path's or
  // sightline's end, a workflow step, the doors and windows of their
  // kinds): the spec's own workflow example writes "sequence":
  // ["door_main", "desk"].
  auto resolve = [&](Selector* s) {
    if (s->kind != SelectorKind::kItem || scene.ItemIndex(s->name) >= 0) return;
    if (const Opening* o = room.FindOpening(s->name))
      s->kind = o->kind == OpeningKind::kWindow ? SelectorKind::kWindow : SelectorKind::kDoor;
  };
  for (auto& a : bound->activities)
    for (auto& s : a.sequence) resolve(&s);
  for (auto& c : bound->constraints)
    for (auto& [key, sels] : c.selectors)
      if (key == "sequence" || key == "from" || key == "to" || key == "doors" || key == "windows")
        for (auto& s : sels) resolve(&s);
  const ConstraintSet& set = *bound;
  JsonView root(set.raw, set.file);
  auto item_exists = [&](const JsonView& v, const std::string& name) {
    if (scene.ItemIndex(name) < 0) v.Fail("\"" + name + "\" is not an item of the scene");
  };
  if (root.Has("modes")) {
    auto mv = root.At("modes");
    for (size_t i = 0; i < set.modes.size(); ++i) {
      const Mode& m = set.modes[i];
      for (const auto& [item, state] : m.states) {
        auto at = mv.At(i).At("states").At(item);
        const Item* it = scene.FindItem(item);
        if (!it) at.Fail("\"" + item + "\" is not an item of the scene");
        if (!it->states.count(state)) {
          std::vector<std::string> names;
          for (const auto& s : it->states) names.push_back(s.first);
          at.Fail("item \"" + item + "\" has no state \"" + state + "\"" +
                  (names.empty() ? std::string("; it declares no states") : "; its states: " + JoinQuoted(names)));
        }
      }
      for (size_t k = 0; k < m.moves.size(); ++k) {
        auto mvs = mv.At(i).At("moves");
        item_exists(mvs.json().is_array() ? mvs.At(k) : mvs, m.moves[k]);
      }
    }
  }
  if (root.Has("clusters")) {
    auto cv = root.At("clusters");
    for (size_t i = 0; i < set.clusters.size(); ++i) {
      item_exists(cv.At(i).At("anchor"), set.clusters[i].anchor);
      for (size_t k = 0; k < set.clusters[i].members.size(); ++k) {
        auto m = cv.At(i).At("members");
        item_exists(m.json().is_array() ? m.At(k) : m, set.clusters[i].members[k]);
      }
    }
  }
  if (root.Has("zones")) {
    auto zv = root.At("zones");
    for (size_t i = 0; i < set.zones.size(); ++i)
      if (zv.At(i).Has("anchor")) item_exists(zv.At(i).At("anchor"), set.zones[i].anchor);
  }
  if (root.Has("activities")) {
    auto av = root.At("activities");
    for (size_t i = 0; i < set.activities.size(); ++i) {
      const auto& a = set.activities[i];
      for (size_t k = 0; k < a.objects.size(); ++k) {
        auto o = av.At(i).At("objects");
        item_exists(o.json().is_array() ? o.At(k) : o, a.objects[k]);
      }
    }
  }
  auto cv = root.At("constraints");
  for (size_t i = 0; i < set.constraints.size(); ++i) {
    const Constraint& c = set.constraints[i];
    auto entry = cv.At(i);
    for (const auto& [key, sels] : c.selectors) {
      for (size_t k = 0; k < sels.size(); ++k) {
        const Selector& s = sels[k];
        auto at = entry.Has(key) ? entry.At(key) : entry;
        auto where = at.json().is_array() ? at.At(k) : at;
        bool matched = true;
        if (s.IsItemSet() || s.kind == SelectorKind::kZone) {
          matched = !ResolveItems(s, scene, set).empty();
          if (s.kind == SelectorKind::kItem && !matched && !c.optional)
            where.Fail("\"" + s.name + "\" is not an item of the scene (set \"optional\": true to allow this)");
        } else if (s.kind == SelectorKind::kDoor || s.kind == SelectorKind::kWindow) {
          const Opening* o = room.FindOpening(s.name);
          bool want_window = s.kind == SelectorKind::kWindow;
          if (!o || (o->kind == OpeningKind::kWindow) != want_window) {
            std::vector<std::string> names;
            for (const auto& op : room.openings)
              if ((op.kind == OpeningKind::kWindow) == want_window) names.push_back(op.name);
            where.Fail("\"" + s.name + "\" is not a " + (want_window ? "window" : "door or opening") +
                       " of the scene" + (names.empty() ? std::string("; it has none") : "; it has: " + JoinQuoted(names)));
          }
        }
        if (!matched && !c.optional)
          where.Fail("selector \"" + s.text + "\" matches nothing in the scene (set \"optional\": true to allow this)");
      }
    }
    for (const auto& [a, b] : c.allow_pairs) {
      if (scene.ItemIndex(a) < 0) entry.At("allow").Fail("\"" + a + "\" is not an item of the scene");
      if (scene.ItemIndex(b) < 0) entry.At("allow").Fail("\"" + b + "\" is not an item of the scene");
    }
    if (c.kind == "against_wall" && !c.Str("wall").empty()) {
      const StructureElement* w = scene.FindStructure(c.Str("wall"));
      if (!w || w->kind != StructureKind::kWall) entry.At("wall").Fail("\"" + c.Str("wall") + "\" is not a wall of the scene");
    }
  }
}

}  // namespace f2s
