#include "design/design.h"

#include "solver/solve_report.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "checks/check_util.h"
#include "dsl/constraints_io.h"
#include "dsl/implicit_constraints.h"
#include "dsl/input_error.h"
#include "dsl/room.h"
#include "dsl/scene_io.h"
#include "llm/ask.h"
#include "llm/parse.h"
#include "render/html_report.h"
#include "render/plan.h"

namespace f2s::design {

namespace fs = std::filesystem;

namespace {

std::string ReadText(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot read the " + what);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string OneLine(std::string s) {
  for (auto& ch : s)
    if (ch == '\n' || ch == '\r') ch = ' ';
  return s;
}

std::string FileName(const std::string& path) { return fs::path(path).filename().string(); }

// A mode id as part of a file name.
std::string SafeName(const std::string& s) {
  std::string out;
  for (char ch : s) out += (std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '_') ? ch : '_';
  return out.empty() ? std::string("mode") : out;
}

llm::Usage Minus(const llm::Usage& after, const llm::Usage& before) {
  llm::Usage d;
  d.calls = after.calls - before.calls;
  d.failed_calls = after.failed_calls - before.failed_calls;
  d.http_requests = after.http_requests - before.http_requests;
  d.retries = after.retries - before.retries;
  d.prompt_tokens = after.prompt_tokens - before.prompt_tokens;
  d.completion_tokens = after.completion_tokens - before.completion_tokens;
  d.usage_missing = after.usage_missing && !before.usage_missing;
  return d;
}

// Runs the steps, each with its name for errors and its share of the usage.
class Pipeline {
 public:
  Pipeline(llm::LlmClient& client, const DesignOptions& o, DesignResult* r) : client_(client), o_(o), r_(r) {}

  template <class F>
  void Step(const char* name, F&& f) {
    const llm::Usage before = client_.usage();
    try {
      f();
    } catch (const llm::AnswerFailure& e) {
      Fail(name, e.what(), true, before);
    } catch (const llm::LlmError& e) {
      Fail(name, e.what(), true, before);
    } catch (const std::exception& e) {
      Fail(name, e.what(), false, before);
    }
    r_->step_usage.push_back({name, Minus(client_.usage(), before)});
  }

  void Wrote(const std::string& path) { written_.push_back(FileName(path)); }
  void Log(const std::string& line) const {
    if (o_.log) *o_.log << "design: " << line << "\n" << std::flush;
  }

 private:
  [[noreturn]] void Fail(const char* step, const std::string& what, bool llm, const llm::Usage& before) {
    r_->step_usage.push_back({step, Minus(client_.usage(), before)});
    std::string kept = "nothing written";
    if (!written_.empty()) {
      kept = "kept ";
      for (size_t i = 0; i < written_.size(); ++i) kept += (i ? ", " : "") + written_[i];
    }
    throw DesignError(OneLine("design step \"" + std::string(step) + "\" failed: " + what + " (llm: " +
                              client_.usage().Summary() + "); " + kept + " in " + o_.out_dir),
                      step, llm);
  }

  llm::LlmClient& client_;
  const DesignOptions& o_;
  DesignResult* r_;
  std::vector<std::string> written_;
};

int CountType(const Json& structure, const std::string& type) {
  int n = 0;
  if (structure.contains("room_structure") && structure["room_structure"].is_array())
    for (const auto& e : structure["room_structure"])
      if (e.is_object() && e.value("type", "") == type) ++n;
  return n;
}

std::string JudgesHtml(const std::vector<DesignJudgement>& judges) {
  std::ostringstream h;
  h << "<section id=\"judges\">\n<h2>Judged constraints (LLM/VLM)</h2>\n";
  if (judges.empty()) {
    h << "<p>The constraint file has no llm_check or vlm_check.</p>\n</section>\n";
    return h.str();
  }
  h << "<table>\n<tr><th>id</th><th>tier</th><th>tool</th><th>mode</th><th>status</th><th>verdict</th>"
       "<th>explanation</th></tr>\n";
  for (const auto& j : judges) {
    const auto& r = j.result;
    h << "<tr><td>" << render::HtmlEscape(r.id) << "</td><td>T" << r.tier << "</td><td>" << render::HtmlEscape(r.tool)
      << "</td><td>" << render::HtmlEscape(j.mode.empty() ? "all" : j.mode) << "</td><td>"
      << render::HtmlEscape(llm::ToString(r.status)) << "</td><td>" << render::HtmlEscape(r.verdict) << "</td><td>"
      << render::HtmlEscape(r.explanation) << "</td></tr>\n";
  }
  h << "</table>\n</section>\n";
  return h.str();
}

// The files this run will write, removed first so that a failure never
// leaves a file of an earlier run next to this run's files.
void RemoveStale(const DesignFiles& f, bool keep_room) {
  std::vector<std::string> paths = {f.draft, f.constraints, f.solved, f.judges, f.report, f.html, f.plan};
  if (!keep_room) {
    paths.push_back(f.shell);
    paths.push_back(f.structure);
  }
  std::error_code ec;
  for (const auto& p : paths) {
    fs::remove(p, ec);
    fs::remove(p + ".raw.txt", ec);
  }
  const fs::path dir = fs::path(f.plan).parent_path();
  for (const auto& e : fs::directory_iterator(dir.empty() ? fs::path(".") : dir, ec)) {
    const std::string n = e.path().filename().string();
    if (n.size() > 9 && n.rfind("plan.", 0) == 0 && n.substr(n.size() - 4) == ".png") fs::remove(e.path(), ec);
  }
}

}  // namespace

DesignFiles DesignFiles::In(const std::string& out_dir) {
  auto p = [&](const char* name) { return (fs::path(out_dir) / name).string(); };
  DesignFiles f;
  f.shell = p("shell.json");
  f.structure = p("structure.json");
  f.draft = p("draft.json");
  f.constraints = p("constraints.json");
  f.solved = p("solved.json");
  f.judges = p("judges.json");
  f.report = p("report.json");
  f.html = p("report.html");
  f.plan = p("plan.png");
  return f;
}

Json DesignJudgement::ToJson() const {
  Json j = result.ToJson();
  if (!mode.empty()) j["mode"] = mode;
  return j;
}


Json DesignReport(const DesignResult& r, const llm::LlmClient& client, const DesignOptions& o) {
  Json j = r.solve ? f2s::SolveReportJson(*r.solve, FileName(r.files.draft), FileName(r.files.constraints)) : Json::object();
  Json judges = Json::array();
  int passed = 0, failed = 0, skipped = 0, errors = 0;
  for (const auto& d : r.judges) {
    judges.push_back(d.ToJson());
    switch (d.result.status) {
      case llm::JudgeStatus::kPass: ++passed; break;
      case llm::JudgeStatus::kFail: ++failed; break;
      case llm::JudgeStatus::kSkipped: ++skipped; break;
      case llm::JudgeStatus::kError: ++errors; break;
    }
  }
  j["judges"] = judges;
  j["judges_summary"] = {{"total", r.judges.size()}, {"passed", passed}, {"failed", failed},
                         {"skipped", skipped}, {"errors", errors}};
  Json llm = client.usage().ToJson();
  llm["model"] = client.config().model;
  llm["endpoint"] = client.EndpointForDisplay();
  Json steps = Json::array();
  for (const auto& s : r.step_usage) {
    Json u = s.usage.ToJson();
    u["step"] = s.step;
    steps.push_back(u);
  }
  llm["steps"] = steps;
  j["llm"] = llm;
  Json files = {{"shell", FileName(r.files.shell)}, {"structure", FileName(r.files.structure)},
                {"draft", FileName(r.files.draft)}, {"constraints", FileName(r.files.constraints)},
                {"solved", FileName(r.files.solved)}, {"judges", FileName(r.files.judges)},
                {"report", FileName(r.files.report)}, {"html", FileName(r.files.html)},
                {"plan", FileName(r.files.plan)}};
  Json mode_plans = Json::array();
  for (const auto& p : r.files.mode_plans) mode_plans.push_back(FileName(p));
  files["mode_plans"] = mode_plans;
  j["design"] = {{"brief", o.brief_path},
                 {"room_description", o.room_path.empty() ? o.brief_path : o.room_path},
                 {"resumed_from", o.resume_from},
                 {"shape", llm::ToString(r.shape.shape)},
                 {"shape_cue", r.shape.cue},
                 {"furniture_items", r.furniture_items},
                 {"constraints", r.constraints},
                 {"seed", o.seed},
                 {"time_limit_s", o.time_limit_s},
                 {"threads", o.threads},
                 {"files", files}};
  j["exact_t1_pass"] = r.exact_t1_pass;
  j["judged_t1_pass"] = r.judged_t1_pass;
  j["t1_all_pass"] = r.exact_t1_pass && r.judged_t1_pass;
  j["exit_code"] = r.exit_code;
  return j;
}

DesignResult RunDesign(llm::LlmClient& client, const DesignOptions& o) {
  if (o.pause && !o.resume_from.empty()) throw DesignError("--pause and --resume exclude each other", "", false);
  if (o.out_dir.empty()) throw DesignError("no output directory", "", false);
  std::error_code ec;
  if (!fs::is_directory(o.out_dir, ec))
    throw DesignError(o.out_dir + ": the output directory does not exist", "", false);

  DesignResult res;
  res.files = DesignFiles::In(o.out_dir);
  const DesignFiles& f = res.files;
  Pipeline p(client, o, &res);

  // Inputs, before any call is paid for.
  std::string brief, room_text;
  try {
    brief = ReadText(o.brief_path, "brief");
    room_text = o.room_path.empty() ? brief : ReadText(o.room_path, "room description");
    if (!o.resume_from.empty() && !fs::exists(o.resume_from, ec))
      throw InputError(o.resume_from, "", "cannot read the reviewed structure");
  } catch (const InputError& e) {
    throw DesignError(OneLine(e.what()), "", false);
  }
  // The furniture draft reads the room and what happens in it.
  const std::string furniture_text = o.room_path.empty() ? brief : room_text + "\n\nDesign brief:\n" + brief;
  RemoveStale(f, !o.resume_from.empty());

  // 1-2. Shell and structure (or the reviewed structure).
  Json structure;
  if (o.resume_from.empty()) {
    Json shell;
    res.shape = o.shape ? llm::ShapeCue{*o.shape, "given"} : llm::ClassifyRoomShape(room_text);
    p.Step(kStepShell, [&] {
      res.shell = llm::GenerateShellParams(client, room_text, res.shape.shape, f.shell + ".raw.txt", o.repair_rounds);
      shell = llm::BuildShell(res.shell);
      WriteFileAtomically(f.shell, llm::PromptJson(shell) + "\n");
    });
    p.Wrote(f.shell);
    std::ostringstream s;
    s << "room: " << llm::ToString(res.shape.shape) << (res.shape.cue.empty() ? "" : " (cue: \"" + res.shape.cue + "\")")
      << ", " << res.shell.width_m << " x " << res.shell.depth_m << " m, ceiling " << res.shell.height_m
      << " m; wrote " << f.shell;
    p.Log(s.str());
    p.Step(kStepStructure, [&] {
      structure = llm::GenerateStructure(client, room_text, shell, f.structure + ".raw.txt", o.repair_rounds, o.example_dir);
      WriteFileAtomically(f.structure, llm::PromptJson(structure) + "\n");
    });
    p.Wrote(f.structure);
    p.Log("wrote " + f.structure + ": " + std::to_string(CountType(structure, "door")) + " doors, " +
          std::to_string(CountType(structure, "window")) + " windows");
    if (o.pause) {
      res.paused = true;
      return res;
    }
  } else {
    p.Step(kStepStructure, [&] {
      // The reviewed structure: whatever the reviewer changed must still hold.
      structure = ReadJsonFile(o.resume_from);
      if (structure.is_object() && !structure.contains("furniture")) structure["furniture"] = Json::array();
      Scene s = SceneFromJson(structure, o.resume_from);
      auto errors = llm::ValidateOpeningGeometry(s, o.resume_from);
      if (!errors.empty()) {
        std::string first;
        for (size_t i = 0; i < errors.size() && i < 3; ++i) first += (i ? "; " : "") + errors[i];
        throw InputError(o.resume_from, "", "the reviewed structure is invalid: " + first);
      }
      RoomModel room = BuildRoom(s, o.resume_from);
      res.shape = {room.shape == "L-shape" ? llm::RoomShape::kLShape : llm::RoomShape::kRectangle,
                   "from the structure file"};
      if (!fs::exists(f.structure, ec) || !fs::equivalent(o.resume_from, f.structure, ec))
        WriteFileAtomically(f.structure, llm::PromptJson(structure) + "\n");
    });
    if (fs::exists(f.shell, ec)) p.Wrote(f.shell);
    p.Wrote(f.structure);
    p.Log("resumed from the reviewed structure " + o.resume_from);
  }

  // 3. Furniture draft.
  p.Step(kStepFurniture, [&] {
    Json scene = llm::DraftFurniture(client, furniture_text, structure, nullptr, o.example_dir, f.draft + ".raw.txt",
                                     o.repair_rounds);
    res.furniture_items = int(scene["furniture"].size());
    WriteFileAtomically(f.draft, llm::PromptJson(scene) + "\n");
  });
  p.Wrote(f.draft);
  p.Log("wrote " + f.draft + ": " + std::to_string(res.furniture_items) + " furniture items (a first draft)");

  // 4. Constraints, bound to the draft so every selector names what exists.
  p.Step(kStepConstraints, [&] {
    llm::ParseOptions po;
    po.example_dir = o.example_dir;
    po.scene_path = f.draft;
    po.output_path = f.constraints;
    po.brief_path = o.brief_path;
    po.repair_rounds = o.repair_rounds;
    llm::ParseResult pr = llm::ParseBrief(client, brief, po);
    res.constraints = int(pr.set.constraints.size());
    WriteFileAtomically(f.constraints, pr.constraints.dump(1) + "\n");
  });
  p.Wrote(f.constraints);
  p.Log("wrote " + f.constraints + ": " + std::to_string(res.constraints) + " constraints, bound to " +
        FileName(f.draft));

  // 5. Solve, from the files as written (what a later `f2s solve` would read).
  Scene draft;
  RoomModel room;
  ConstraintSet set;
  p.Step(kStepSolve, [&] {
    draft = LoadScene(f.draft);
    room = BuildRoom(draft, f.draft);
    set = LoadConstraints(f.constraints);
    BindToScene(&set, draft);
    AddImplicitConstraints(&set);
    SolveOptions so;
    so.seed = o.seed;
    so.time_limit_s = o.time_limit_s;
    so.threads = o.threads;
    so.starts = kCommandStarts;  // as f2s solve
    so.verbose = o.solver_progress;
    p.Log("solving: " + std::to_string(draft.furniture.size()) + " items, " + std::to_string(set.constraints.size()) +
          " constraints (implicit T1 included), at most " + Fmt(o.time_limit_s, 1) + " s");
    SolveResult r = SolveLayout(draft, room, set, so);
    r.scene.description = SolvedSceneDescription(r.after, set);
    WriteScene(r.scene, f.solved);
    res.solve = std::move(r);
  });
  p.Wrote(f.solved);
  const SolveResult& solved = *res.solve;
  res.exact_t1_pass = solved.after.t1_all_pass();
  p.Log("wrote " + f.solved + " in " + Fmt(solved.time_s, 2) + " s: " + std::to_string(solved.after.numeric_passed()) +
        "/" + std::to_string(solved.after.numeric_total()) + " numeric checks pass; " +
        (res.exact_t1_pass ? "every numeric T1 check holds in every mode" : "some numeric T1 check fails"));

  // 6. Judges: llm_check once, vlm_check once per mode on that mode's plan.
  p.Step(kStepJudges, [&] {
    std::map<std::string, std::string> pngs;  // mode -> PNG bytes
    auto plan_of = [&](const std::string& mode) -> const std::string& {
      auto it = pngs.find(mode);
      if (it != pngs.end()) return it->second;
      render::PlanOptions po;
      po.width_px = o.plan_width_px;
      std::string png = render::RenderPlanPng(render::PlanInput{&solved.scene, &room, &set, &solved.after}, mode, po);
      const std::string path = (fs::path(o.out_dir) / ("plan." + SafeName(mode) + ".png")).string();
      WriteFileAtomically(path, png);
      res.files.mode_plans.push_back(path);
      return pngs.emplace(mode, std::move(png)).first->second;
    };
    for (const auto& c : set.constraints) {
      if (c.kind == "llm_check") {
        res.judges.push_back({llm::JudgeConstraint(&client, c, set, solved.scene, std::nullopt), ""});
      } else if (c.kind == "vlm_check") {
        for (const auto& m : set.modes) {
          if (!c.InMode(m.id)) continue;
          res.judges.push_back({llm::JudgeConstraint(&client, c, set, solved.scene, plan_of(m.id)), m.id});
        }
      }
    }
    Json list = Json::array();
    for (const auto& d : res.judges) list.push_back(d.ToJson());
    WriteFileAtomically(f.judges, Json{{"scene", FileName(f.solved)}, {"constraints", FileName(f.constraints)},
                                       {"judges", list}}.dump(1) + "\n");
  });
  for (const auto& mp : res.files.mode_plans) p.Wrote(mp);
  p.Wrote(f.judges);
  int passed = 0, failed = 0;
  std::string first_error;
  res.judged_t1_pass = true;
  for (const auto& d : res.judges) {
    const auto& j = d.result;
    if (j.status == llm::JudgeStatus::kPass) ++passed;
    if (j.status == llm::JudgeStatus::kFail) ++failed;
    if (j.status == llm::JudgeStatus::kError) {
      ++res.judge_errors;
      if (first_error.empty()) first_error = j.id + (d.mode.empty() ? "" : " [" + d.mode + "]") + ": " + j.explanation;
    }
    if (j.tier == 1 && j.status != llm::JudgeStatus::kPass) res.judged_t1_pass = false;
  }
  p.Log("judged " + std::to_string(res.judges.size()) + " (" + std::to_string(passed) + " pass, " +
        std::to_string(failed) + " fail, " + std::to_string(res.judge_errors) + " errors); wrote " + f.judges);

  res.exit_code = res.judge_errors > 0 ? 2 : (res.exact_t1_pass && res.judged_t1_pass ? 0 : 1);
  if (res.judge_errors > 0)
    res.error = OneLine("design step \"judges\" failed: " + std::to_string(res.judge_errors) + " of " +
                        std::to_string(res.judges.size()) + " judge calls failed (first: " + first_error +
                        ") (llm: " + client.usage().Summary() + "); every file is written, " + FileName(f.report) +
                        " records the errors");

  // 7. Reports: the plan, the HTML, then report.json (which lists the files).
  p.Step(kStepReports, [&] {
    render::PlanOptions po;
    po.width_px = o.plan_width_px;
    WriteFileAtomically(f.plan, render::RenderPlanPng(render::PlanInput{&solved.scene, &room, &set, &solved.after}, "", po));
    std::string html = render::SolveReportHtml(draft, room, set, solved,
                                               {"Design report", FileName(f.draft), FileName(f.constraints)});
    const size_t body = html.rfind("</body>");
    html.insert(body == std::string::npos ? html.size() : body, JudgesHtml(res.judges));
    WriteFileAtomically(f.html, html);
    res.report = DesignReport(res, client, o);
    WriteFileAtomically(f.report, res.report.dump(1) + "\n");
  });
  p.Log("wrote " + f.plan + ", " + f.html + " and " + f.report);

  return res;
}

}  // namespace f2s::design
