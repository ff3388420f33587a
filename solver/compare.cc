#include "solver/compare.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "checks/check_util.h"
#include "dsl/constraints_io.h"
#include "dsl/input_error.h"
#include "dsl/scene_io.h"
#include "solver/lexicographic.h"

namespace f2s {

namespace fs = std::filesystem;

namespace {

Json TiersJson(const Evaluation& e) {
  Json t = Json::object();
  for (int k = 1; k <= 6; ++k)
    t["T" + std::to_string(k)] = {{"passed", e.tiers[k].passed}, {"failed", e.tiers[k].failed}, {"skipped", e.tiers[k].skipped}};
  return t;
}

Json SolverReport(const SolveResult& r, const CompareCase& c, unsigned seed) {
  Json tiers = Json::array();
  for (const auto& t : r.tiers)
    tiers.push_back({{"tier", t.tier}, {"terms", t.terms}, {"iterations", t.iterations},
                     {"residual_evaluations", t.residual_evaluations}, {"cost_before", t.cost_before},
                     {"cost_after", t.cost_after}, {"time_s", t.time_s}, {"build_s", t.build_s}, {"check_s", t.check_s},
                     {"accepted", t.accepted}});
  return {{"format", "function2scene/report@1"}, {"scene", c.dir + "/scene.json"},
          {"constraints", c.dir + "/constraints.json"}, {"method", "solver"}, {"seed", seed},
          {"before", ToJson(r.before)}, {"after", ToJson(r.after)}, {"tiers", tiers}, {"time_s", r.time_s},
          {"starts", {{"run", r.starts_run}, {"chosen", r.start_chosen}}}, {"restarts", r.restarts_used},
          {"search_trials", r.search_trials}, {"search_accepted", r.search_accepted}, {"timed_out", r.timed_out}};
}

double PassRate(int passed, int failed) { return passed + failed > 0 ? double(passed) / (passed + failed) : 1.0; }

std::string Pct(double v) { return Fmt(100.0 * v, 1) + "%"; }

std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string o = "\"";
  for (char ch : s) o += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return o + "\"";
}

std::string XmlEscape(const std::string& s) {
  std::string o;
  for (char ch : s) {
    switch (ch) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += ch;
    }
  }
  return o;
}

// One colour per series name, the same in every plot.
std::string SeriesColor(const std::string& name, size_t index) {
  if (name == "input") return "#9e9e9e";
  if (name == "solver") return "#1f77b4";
  if (name == "repair") return "#ff7f0e";
  if (name == "repair-llm") return "#2ca02c";
  const char* more[] = {"#d62728", "#9467bd", "#8c564b", "#e377c2"};
  return more[index % 4];
}

// A grouped bar chart: one group per category, one bar per series.
std::string BarChartSvg(const std::string& title, const std::string& y_label, const std::vector<std::string>& categories,
                        const std::vector<std::pair<std::string, std::vector<double>>>& series, bool log_y, double y_max_hint,
                        const std::string& value_format) {
  const int W = std::max(520, 90 + int(categories.size()) * (24 + 16 * int(series.size()))), H = 340;
  const double left = 64, right = 16, top = 40, bottom = 92;
  double ymax = y_max_hint, ymin = 0;
  double vmin = 1e30, vmax = 0;
  for (const auto& s : series)
    for (double v : s.second)
      if (v > 0) { vmin = std::min(vmin, v); vmax = std::max(vmax, v); }
  if (log_y) {
    if (vmax <= 0) { vmin = 0.01; vmax = 1; }
    ymin = std::pow(10.0, std::floor(std::log10(vmin)));
    ymax = std::pow(10.0, std::ceil(std::log10(vmax)));
    if (ymax <= ymin) ymax = ymin * 10;
  } else if (ymax <= 0) {
    ymax = vmax > 0 ? vmax * 1.1 : 1;
  }
  auto Y = [&](double v) {
    double f = log_y ? (std::log10(std::max(v, ymin)) - std::log10(ymin)) / (std::log10(ymax) - std::log10(ymin))
                     : (v - ymin) / (ymax - ymin);
    return top + (H - top - bottom) * (1.0 - std::clamp(f, 0.0, 1.0));
  };
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H << "\" viewBox=\"0 0 " << W << " "
    << H << "\" font-family=\"DejaVu Sans, Verdana, sans-serif\" font-size=\"11\">\n";
  s << "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
  s << "<text x=\"" << W / 2 << "\" y=\"20\" text-anchor=\"middle\" font-size=\"14\" font-weight=\"bold\">" << XmlEscape(title)
    << "</text>\n";
  // Grid and y ticks.
  std::vector<double> ticks;
  if (log_y) {
    for (double t = ymin; t <= ymax * 1.0001; t *= 10) ticks.push_back(t);
  } else {
    for (int k = 0; k <= 5; ++k) ticks.push_back(ymin + (ymax - ymin) * k / 5.0);
  }
  for (double t : ticks) {
    double y = Y(t);
    s << "<line x1=\"" << left << "\" y1=\"" << y << "\" x2=\"" << W - right << "\" y2=\"" << y
      << "\" stroke=\"#e0e0e0\"/>\n";
    std::ostringstream lab;
    if (log_y) lab << (t >= 1 ? Fmt(t, 0) : Fmt(t, int(std::ceil(-std::log10(t)))));
    else lab << Fmt(t, value_format == "%" ? 0 : 2) << (value_format == "%" ? "%" : "");
    s << "<text x=\"" << left - 6 << "\" y=\"" << y + 4 << "\" text-anchor=\"end\">" << lab.str() << "</text>\n";
  }
  s << "<text x=\"14\" y=\"" << (top + H - bottom) / 2 << "\" text-anchor=\"middle\" transform=\"rotate(-90 14 "
    << (top + H - bottom) / 2 << ")\">" << XmlEscape(y_label) << "</text>\n";
  double group_w = (W - left - right) / std::max<size_t>(1, categories.size());
  double bar_w = std::min(22.0, (group_w - 10) / std::max<size_t>(1, series.size()));
  for (size_t ci = 0; ci < categories.size(); ++ci) {
    double gx = left + ci * group_w + 0.5 * (group_w - bar_w * series.size());
    for (size_t si = 0; si < series.size(); ++si) {
      double v = ci < series[si].second.size() ? series[si].second[ci] : 0;
      double y = Y(v), y0 = Y(log_y ? ymin : 0.0);
      s << "<rect x=\"" << gx + si * bar_w << "\" y=\"" << std::min(y, y0) << "\" width=\"" << bar_w - 2 << "\" height=\""
        << std::fabs(y0 - y) << "\" fill=\"" << SeriesColor(series[si].first, si) << "\"><title>" << XmlEscape(series[si].first) << ", "
        << XmlEscape(categories[ci]) << ": " << (value_format == "%" ? Pct(v / 100.0) : Fmt(v, 3) + " s")
        << "</title></rect>\n";
    }
    double cx = left + (ci + 0.5) * group_w, cy = H - bottom + 14;
    s << "<text x=\"" << cx << "\" y=\"" << cy << "\" text-anchor=\"end\" transform=\"rotate(-30 " << cx << " " << cy << ")\">"
      << XmlEscape(categories[ci]) << "</text>\n";
  }
  s << "<line x1=\"" << left << "\" y1=\"" << Y(log_y ? ymin : 0.0) << "\" x2=\"" << W - right << "\" y2=\""
    << Y(log_y ? ymin : 0.0) << "\" stroke=\"#333\"/>\n";
  // Legend.
  double lx = left;
  for (size_t si = 0; si < series.size(); ++si) {
    s << "<rect x=\"" << lx << "\" y=\"28\" width=\"10\" height=\"10\" fill=\"" << SeriesColor(series[si].first, si) << "\"/>";
    s << "<text x=\"" << lx + 14 << "\" y=\"37\">" << XmlEscape(series[si].first) << "</text>\n";
    lx += 24 + 7.0 * series[si].first.size();
  }
  s << "</svg>\n";
  return s.str();
}

const MethodRun* FindRun(const CompareResult& r, const std::string& c, const std::string& method, unsigned seed) {
  for (const auto& run : r.runs)
    if (run.case_name == c && run.method == method && run.seed == seed) return &run;
  return nullptr;
}

}  // namespace

CompareCase LoadCompareCase(const std::string& dir) {
  CompareCase c;
  c.dir = dir;
  fs::path p(dir);
  c.name = (p.filename().empty() ? p.parent_path().filename() : p.filename()).string();
  std::string scene = (p / "scene.json").string(), cons = (p / "constraints.json").string();
  if (!fs::exists(scene)) throw InputError(scene, "", "a compare case needs scene.json and constraints.json");
  if (!fs::exists(cons)) throw InputError(cons, "", "a compare case needs scene.json and constraints.json");
  c.scene = LoadScene(scene);
  c.room = BuildRoom(c.scene, scene);
  c.set = LoadConstraints(cons);
  BindToScene(&c.set, c.scene);
  return c;
}

std::string RunStem(const MethodRun& run) { return run.method + "-s" + std::to_string(run.seed); }

CompareResult RunCompare(const std::vector<CompareCase>& cases, const CompareOptions& opt) {
  CompareResult res;
  res.seeds = std::max(1, opt.seeds);
  res.options = opt;
  res.methods = {"solver", "repair"};
  if (opt.llm) res.methods.push_back("repair-llm");
  auto progress = [&](const MethodRun& r) {
    if (!opt.progress) return;
    std::ostringstream s;
    s << r.case_name << " seed " << r.seed << " " << r.method << ": T1 fails " << r.after.tiers[1].failed << ", numeric "
      << r.after.numeric_passed() << "/" << r.after.numeric_total() << ", " << Fmt(r.time_s, 2) << " s";
    opt.progress(s.str());
  };
  for (const auto& c : cases) {
    res.cases.push_back(c.name);
    for (int k = 0; k < res.seeds; ++k) {
      unsigned seed = unsigned(k + 1);
      {
        SolveOptions so = opt.solve;
        so.seed = seed;
        SolveResult sr = SolveLayout(c.scene, c.room, c.set, so);
        MethodRun m;
        m.case_name = c.name;
        m.method = "solver";
        m.seed = seed;
        m.scene = sr.scene;
        m.before = sr.before;
        m.after = sr.after;
        m.time_s = sr.time_s;
        m.timed_out = sr.timed_out;
        m.tiers = sr.tiers;
        m.trace = sr.trace;
        m.report = SolverReport(sr, c, seed);
        progress(m);
        res.runs.push_back(std::move(m));
      }
      auto repair = [&](RepairPolicy& policy, const std::string& method) {
        RepairResult rr = RepairLayout(c.scene, c.room, c.set, policy, opt.repair);
        MethodRun m;
        m.case_name = c.name;
        m.method = method;
        m.seed = seed;
        m.scene = rr.scene;
        m.before = rr.before;
        m.after = rr.after;
        m.time_s = rr.time_s;
        m.timed_out = rr.timed_out;
        m.check_evaluations = rr.check_evaluations;
        m.actions = rr.actions;
        m.llm_calls = rr.llm_calls;
        m.prompt_tokens = rr.prompt_tokens;
        m.completion_tokens = rr.completion_tokens;
        m.report = RepairReport(rr, c.dir + "/scene.json", c.dir + "/constraints.json");
        m.report["seed"] = seed;
        progress(m);
        res.runs.push_back(std::move(m));
      };
      {
        auto policy = MakeScriptedPolicy(opt.scripted);
        repair(*policy, "repair");
      }
      if (opt.llm) {
        auto policy = MakeLlmPolicy(*opt.llm, opt.llm_options);
        repair(*policy, "repair-llm");
      }
    }
    for (size_t mi = 1; mi < res.methods.size(); ++mi) {
      CaseVerdict v;
      v.case_name = c.name;
      v.other = res.methods[mi];
      for (int k = 0; k < res.seeds; ++k) {
        const MethodRun* s = FindRun(res, c.name, "solver", unsigned(k + 1));
        const MethodRun* o = FindRun(res, c.name, v.other, unsigned(k + 1));
        TierScore ss = TierScore::Of(s->after), os = TierScore::Of(o->after);
        if (ss.BetterThan(os)) { v.solver_better++; v.per_seed.push_back("solver"); }
        else if (os.BetterThan(ss)) { v.other_better++; v.per_seed.push_back(v.other); }
        else { v.ties++; v.per_seed.push_back("tie"); }
      }
      v.verdict = v.solver_better == res.seeds ? "solver" : v.other_better == res.seeds ? v.other
                  : v.ties == res.seeds ? "tie" : "mixed";
      res.verdicts.push_back(v);
    }
  }
  return res;
}

namespace {

struct Aggregate {
  std::array<int, 7> passed{}, failed{};
  int numeric_passed = 0, numeric_total = 0, runs = 0, t1_clean = 0;
  double time_s = 0;
  long long checks = 0;
  bool checks_counted = true;
  int llm_calls = 0;
  long long tokens = 0;
};

Aggregate Aggregated(const CompareResult& r, const std::string& method, bool before) {
  Aggregate a;
  for (const auto& run : r.runs) {
    if (run.method != method) continue;
    const Evaluation& e = before ? run.before : run.after;
    for (int t = 1; t <= 6; ++t) { a.passed[t] += e.tiers[t].passed; a.failed[t] += e.tiers[t].failed; }
    a.numeric_passed += e.numeric_passed();
    a.numeric_total += e.numeric_total();
    a.runs++;
    a.t1_clean += e.t1_all_pass();
    a.time_s += run.time_s;
    if (run.check_evaluations < 0) a.checks_counted = false;
    else a.checks += run.check_evaluations;
    a.llm_calls += run.llm_calls;
    a.tokens += run.prompt_tokens + run.completion_tokens;
  }
  return a;
}

std::string TierCell(const Evaluation& b, const Evaluation& a, int t) {
  int total = a.tiers[t].passed + a.tiers[t].failed;
  if (total == 0 && b.tiers[t].passed + b.tiers[t].failed == 0) return "-";
  return std::to_string(b.tiers[t].passed) + "→" + std::to_string(a.tiers[t].passed) + "/" + std::to_string(total);
}

}  // namespace

std::string CompareMarkdown(const CompareResult& r) {
  std::ostringstream s;
  const auto& o = r.options;
  s << "# f2s compare: numeric solver vs the paper's repair loop\n\n";
  s << r.cases.size() << " cases, " << r.seeds << " seed" << (r.seeds > 1 ? "s" : "") << ". Solver: time limit "
    << Fmt(o.solve.time_limit_s, 0) << " s, " << o.solve.threads << " thread(s), " << o.solve.starts
    << (o.solve.starts == 1 ? " start" : " starts") << " per run, seeds 1.." << r.seeds
    << ". Repair loop: at most " << o.repair.max_actions_per_constraint << " actions per (constraint, mode), "
    << o.repair.max_total_actions << " in all, protecting "
    << (o.repair.protect == RepairProtect::kLowerTier ? "satisfied constraints of lower tier numbers" : "every satisfied earlier constraint")
    << "; the scripted policy is deterministic, so its rows differ across seeds only in time.\n\n";
  s << "Every figure comes from the exact checks of each run's output scene (`runs/<case>/<method>-s<seed>.scene.json`, "
       "report beside it). Tier cells read passed before → passed after / checked (constraint × mode, judged kinds "
       "excluded).\n\n";
  s << "## Per method (all cases and seeds)\n\n";
  s << "| method | runs | T1 | T2 | T3 | T4 | T5 | T6 | numeric passed | runs with T1 clean | wall time (s) | exact checks | LLM calls | tokens |\n";
  s << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  {
    Aggregate in = Aggregated(r, "solver", true);
    s << "| input | " << in.runs;
    for (int t = 1; t <= 6; ++t) s << " | " << in.passed[t] << "/" << in.passed[t] + in.failed[t];
    s << " | " << Pct(double(in.numeric_passed) / std::max(1, in.numeric_total)) << " | " << in.t1_clean << " | | | | |\n";
  }
  for (const auto& m : r.methods) {
    Aggregate a = Aggregated(r, m, false);
    s << "| " << m << " | " << a.runs;
    for (int t = 1; t <= 6; ++t) s << " | " << a.passed[t] << "/" << a.passed[t] + a.failed[t];
    s << " | " << Pct(double(a.numeric_passed) / std::max(1, a.numeric_total)) << " | " << a.t1_clean << " | "
      << Fmt(a.time_s, 2) << " | " << (a.checks_counted ? std::to_string(a.checks) : "not counted") << " | " << a.llm_calls
      << " | " << a.tokens << " |\n";
  }
  Aggregate sa = Aggregated(r, "solver", false), ra = Aggregated(r, "repair", false);
  s << "\nSolver time / scripted repair time, summed over all runs: " << Fmt(sa.time_s, 2) << " s / " << Fmt(ra.time_s, 2)
    << " s = " << Fmt(ra.time_s > 0 ? sa.time_s / ra.time_s : 0.0, 2) << ".\n\n";
  s << "## Lexicographic verdict per case\n\n";
  s << "TierScore on the after-evaluations: fewer T1 failures wins, then less T1 violation, then T2, and so on.\n\n";
  s << "| case | against | solver better | tie | other better | verdict |\n|---|---|---|---|---|---|\n";
  std::map<std::string, std::array<int, 4>> tally;  // other -> solver, tie, other, mixed
  for (const auto& v : r.verdicts) {
    s << "| " << v.case_name << " | " << v.other << " | " << v.solver_better << " | " << v.ties << " | " << v.other_better
      << " | " << v.verdict << " |\n";
    auto& t = tally[v.other];
    t[v.verdict == "solver" ? 0 : v.verdict == "tie" ? 1 : v.verdict == v.other ? 2 : 3]++;
  }
  for (const auto& [other, t] : tally)
    s << "\nSolver vs " << other << ": solver better on " << t[0] << " of " << r.cases.size() << " cases, tie on " << t[1]
      << ", " << other << " better on " << t[2] << ", mixed over seeds on " << t[3] << ".\n";
  s << "\n## Runs\n\n";
  s << "| case | seed | method | T1 | T2 | T3 | T4 | T5 | T6 | numeric passed | T1 fails left | time (s) | exact checks | actions | LLM calls | tokens |\n";
  s << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& run : r.runs) {
    s << "| " << run.case_name << " | " << run.seed << " | " << run.method;
    for (int t = 1; t <= 6; ++t) s << " | " << TierCell(run.before, run.after, t);
    s << " | " << run.after.numeric_passed() << "/" << run.after.numeric_total() << " ("
      << Pct(double(run.after.numeric_passed()) / std::max(1, run.after.numeric_total())) << ") | "
      << run.after.tiers[1].failed << " | " << Fmt(run.time_s, 3) << (run.timed_out ? " (limit)" : "") << " | "
      << (run.check_evaluations < 0 ? std::string("-") : std::to_string(run.check_evaluations)) << " | "
      << (run.actions < 0 ? std::string("-") : std::to_string(run.actions)) << " | " << run.llm_calls << " | "
      << run.prompt_tokens + run.completion_tokens << " |\n";
  }
  s << "\nPlots: `pass_rate.svg` (pass rate per tier), `time.svg` (wall time per case).\n";
  return s.str();
}

std::string CompareCsv(const CompareResult& r) {
  std::ostringstream s;
  s << "case,seed,method";
  for (const char* when : {"before", "after"})
    for (int t = 1; t <= 6; ++t) s << ",t" << t << "_passed_" << when << ",t" << t << "_failed_" << when;
  s << ",numeric_passed,numeric_total,numeric_share,t1_failures_left,t1_violation_left,time_s,check_evaluations,actions,"
       "llm_calls,prompt_tokens,completion_tokens,timed_out\n";
  for (const auto& run : r.runs) {
    s << CsvField(run.case_name) << "," << run.seed << "," << run.method;
    for (const Evaluation* e : {&run.before, &run.after})
      for (int t = 1; t <= 6; ++t) s << "," << e->tiers[t].passed << "," << e->tiers[t].failed;
    double share = double(run.after.numeric_passed()) / std::max(1, run.after.numeric_total());
    s << "," << run.after.numeric_passed() << "," << run.after.numeric_total() << "," << Fmt(share, 4) << ","
      << run.after.tiers[1].failed << "," << Fmt(run.after.violation_by_tier()[1], 6) << "," << Fmt(run.time_s, 4) << ","
      << run.check_evaluations << "," << run.actions << "," << run.llm_calls << "," << run.prompt_tokens << ","
      << run.completion_tokens << "," << (run.timed_out ? 1 : 0) << "\n";
  }
  return s.str();
}

Json CompareJson(const CompareResult& r) {
  Json runs = Json::array();
  for (const auto& run : r.runs) {
    Json tiers = Json::array();
    for (const auto& t : run.tiers)
      tiers.push_back({{"tier", t.tier}, {"time_s", t.time_s}, {"build_s", t.build_s}, {"check_s", t.check_s},
                       {"iterations", t.iterations}, {"accepted", t.accepted}});
    TierScore sc = TierScore::Of(run.after);
    Json j = {{"case", run.case_name}, {"seed", run.seed}, {"method", run.method},
              {"before", TiersJson(run.before)}, {"after", TiersJson(run.after)},
              {"numeric_passed", run.after.numeric_passed()}, {"numeric_total", run.after.numeric_total()},
              {"t1_failures_left", run.after.tiers[1].failed},
              {"tier_failures", std::vector<int>(sc.failures.begin() + 1, sc.failures.end())},
              {"tier_violation", std::vector<double>(sc.violation.begin() + 1, sc.violation.end())},
              {"time_s", run.time_s}, {"timed_out", run.timed_out},
              {"check_evaluations", run.check_evaluations < 0 ? Json(nullptr) : Json(run.check_evaluations)},
              {"actions", run.actions < 0 ? Json(nullptr) : Json(run.actions)},
              {"llm_calls", run.llm_calls}, {"prompt_tokens", run.prompt_tokens},
              {"completion_tokens", run.completion_tokens},
              {"scene_file", "runs/" + run.case_name + "/" + RunStem(run) + ".scene.json"},
              {"report_file", "runs/" + run.case_name + "/" + RunStem(run) + ".report.json"}};
    if (!tiers.empty()) j["solver_tiers"] = tiers;
    runs.push_back(j);
  }
  Json verdicts = Json::array();
  for (const auto& v : r.verdicts)
    verdicts.push_back({{"case", v.case_name}, {"against", v.other}, {"solver_better", v.solver_better}, {"ties", v.ties},
                        {"other_better", v.other_better}, {"per_seed", v.per_seed}, {"verdict", v.verdict}});
  const auto& o = r.options;
  return {{"format", "function2scene/compare@1"},
          {"cases", r.cases},
          {"methods", r.methods},
          {"seeds", r.seeds},
          {"options",
           {{"solver_time_limit_s", o.solve.time_limit_s}, {"solver_threads", o.solve.threads},
            {"solver_starts", o.solve.starts},
            {"repair_max_actions_per_constraint", o.repair.max_actions_per_constraint},
            {"repair_max_total_actions", o.repair.max_total_actions},
            {"repair_protect", o.repair.protect == RepairProtect::kLowerTier ? "lower_tier" : "earlier"}}},
          {"runs", runs},
          {"verdicts", verdicts}};
}

std::string PassRateSvg(const CompareResult& r) {
  std::vector<std::string> cats = {"T1", "T2", "T3", "T4", "T5", "T6"};
  std::vector<std::pair<std::string, std::vector<double>>> series;
  auto add = [&](const std::string& name, const std::string& method, bool before) {
    Aggregate a = Aggregated(r, method, before);
    std::vector<double> v;
    for (int t = 1; t <= 6; ++t) v.push_back(100.0 * PassRate(a.passed[t], a.failed[t]));
    series.push_back({name, v});
  };
  add("input", "solver", true);
  for (const auto& m : r.methods) add(m, m, false);
  return BarChartSvg("Pass rate per tier (all cases and seeds)", "checks passed", cats, series, false, 100.0, "%");
}

std::string TimeSvg(const CompareResult& r) {
  std::vector<std::pair<std::string, std::vector<double>>> series;
  for (const auto& m : r.methods) {
    std::vector<double> v;
    for (const auto& c : r.cases) {
      double t = 0;
      int n = 0;
      for (const auto& run : r.runs)
        if (run.case_name == c && run.method == m) { t += run.time_s; ++n; }
      v.push_back(n ? t / n : 0);
    }
    series.push_back({m, v});
  }
  return BarChartSvg("Wall time per case (mean over seeds)", "seconds (log scale)", r.cases, series, true, 0, "s");
}

void WriteCompareResults(const CompareResult& r, const std::string& dir) {
  // Everything rendered first, so that a failure leaves no half-written set.
  std::vector<std::pair<std::string, std::string>> files = {
      {"results.md", CompareMarkdown(r)},
      {"results.csv", CompareCsv(r)},
      {"results.json", CompareJson(r).dump(1) + "\n"},
      {"pass_rate.svg", PassRateSvg(r)},
      {"time.svg", TimeSvg(r)},
  };
  for (const auto& run : r.runs) {
    std::string stem = "runs/" + run.case_name + "/" + RunStem(run);
    files.push_back({stem + ".scene.json", SceneToJson(run.scene).dump(2) + "\n"});
    files.push_back({stem + ".report.json", run.report.dump(1) + "\n"});
  }
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InputError(dir, "", "cannot create the results directory: " + ec.message());
  for (const auto& c : r.cases) {
    fs::create_directories(fs::path(dir) / "runs" / c, ec);
    if (ec) throw InputError(dir, "", "cannot create runs/" + c + ": " + ec.message());
  }
  for (const auto& [name, text] : files) WriteFileAtomically((fs::path(dir) / name).string(), text);
}

}  // namespace f2s
