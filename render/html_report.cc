#include "render/html_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "dsl/scene_io.h"
#include "render/chart.h"
#include "render/plan.h"

namespace f2s::render {

std::string HtmlEscape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

namespace {

const char* kCss = R"css(
:root { --ink:#222; --muted:#666; --line:#ddd; --pass:#1a7f37; --fail:#c62828; --skip:#8a8a8a; --bg:#fafafa; }
* { box-sizing: border-box; }
body { font: 14px/1.45 "DejaVu Sans", Verdana, Arial, sans-serif; color: var(--ink); margin: 0; background: var(--bg); }
header, section, footer { max-width: 1280px; margin: 0 auto; padding: 12px 24px; }
header { border-bottom: 1px solid var(--line); background: #fff; max-width: none; }
header h1 { margin: 2px 0; font-size: 21px; }
header { padding: 8px 24px; }
h2 { font-size: 18px; margin: 14px 0 8px; border-bottom: 1px solid var(--line); padding-bottom: 4px; }
h3 { font-size: 15px; margin: 16px 0 6px; }
td:first-child code { white-space: nowrap; }
code { font-family: "DejaVu Sans Mono", Menlo, Consolas, monospace; font-size: 12.5px; }
.sources { color: var(--muted); margin: 2px 0; }
.summary { display: flex; flex-wrap: wrap; gap: 16px; align-items: flex-start; }
.summary table { margin: 0; }
.cards { display: flex; flex-wrap: wrap; gap: 10px; margin: 0 0 8px; }
.summary .cards { display: grid; grid-template-columns: repeat(3, minmax(140px, 1fr)); }
.card { background: #fff; border: 1px solid var(--line); border-radius: 6px; padding: 8px 14px; min-width: 150px; }
.card .v { font-size: 20px; font-weight: bold; }
.card .k { color: var(--muted); font-size: 12px; }
.card.good .v { color: var(--pass); } .card.bad .v { color: var(--fail); }
table { border-collapse: collapse; background: #fff; margin: 6px 0 12px; font-size: 13px; }
table.tiers { font-size: 12.5px; }
table.tiers td, table.tiers th { padding: 1px 7px; }
th, td { border: 1px solid var(--line); padding: 3px 7px; text-align: left; vertical-align: top; }
th { background: #f1f1f1; font-weight: bold; }
td.num, th.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
.badge { display: inline-block; padding: 0 6px; border-radius: 8px; font-size: 11.5px; font-weight: bold; color: #fff; }
.badge.pass { background: var(--pass); } .badge.fail { background: var(--fail); } .badge.skipped { background: var(--skip); }
tr.improved td.after { background: #e8f5e9; } tr.regressed td.after { background: #ffebee; }
.muted { color: var(--muted); }
.plans { display: flex; flex-wrap: wrap; gap: 14px; align-items: flex-start; }
.plans figure { margin: 0; background: #fff; border: 1px solid var(--line); border-radius: 6px; padding: 6px; flex: 1 1 420px; max-width: 640px; }
.plans figcaption { font-weight: bold; margin: 2px 4px 6px; }
.plans svg, .charts svg { width: 100%; height: auto; display: block; }
.charts { display: flex; flex-wrap: wrap; gap: 14px; }
.charts figure { margin: 0; background: #fff; border: 1px solid var(--line); border-radius: 6px; padding: 6px; flex: 0 1 480px; }
.charts figcaption { color: var(--muted); font-size: 12px; margin: 4px; }
.filter { margin: 6px 0; color: var(--muted); }
#only-failing:checked ~ table tr.row-pass, #only-failing:checked ~ table tr.row-skipped { display: none; }
details > summary { cursor: pointer; color: var(--muted); margin: 6px 0; }
footer { color: var(--muted); font-size: 12px; border-top: 1px solid var(--line); margin-top: 24px; }
)css";

std::string Num(double v, int precision = 3) {
  if (!std::isfinite(v)) return v > 0 ? "\xE2\x88\x9E" : v < 0 ? "-\xE2\x88\x9E" : "n/a";
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", precision, v);
  std::string s = buf;
  if (s.size() > 1 && s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s = s.substr(1);
  return s;
}

std::string Sci(double v) {
  char buf[48];
  if (v != 0 && (std::fabs(v) >= 1e4 || std::fabs(v) < 1e-3)) std::snprintf(buf, sizeof buf, "%.3e", v);
  else std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

std::string Badge(CheckStatus s) {
  std::string n = ToString(s);
  return "<span class=\"badge " + n + "\">" + n + "</span>";
}

std::string UnitSuffix(const std::string& unit) {
  if (unit.empty() || unit == "ratio" || unit == "count") return unit.empty() ? "" : " " + unit;
  if (unit == "m2") return " m\xC2\xB2";
  if (unit == "deg") return "\xC2\xB0";
  return " " + unit;
}

std::string Threshold(const CheckResult& r) {
  if (r.status == CheckStatus::kSkipped && r.threshold == 0 && r.threshold_hi == 0) return "";
  if (r.relation == "in") return "in [" + Num(r.threshold) + ", " + Num(r.threshold_hi) + "]" + UnitSuffix(r.unit);
  if (r.relation == "min") return "as small as possible";
  std::string rel = r.relation == "<=" ? "\xE2\x89\xA4" : r.relation == ">=" ? "\xE2\x89\xA5" : r.relation;
  return rel + " " + Num(r.threshold) + UnitSuffix(r.unit);
}

std::string Measured(const CheckResult* r) {
  if (!r) return "<span class=\"muted\">\xE2\x80\x94</span>";
  if (r->status == CheckStatus::kSkipped) return Badge(r->status);
  return Num(r->measured) + UnitSuffix(r->unit) + " " + Badge(r->status);
}

std::string Join(const std::vector<std::string>& v, const std::string& sep = ", ") {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
  return s;
}

using Key = std::pair<std::string, std::string>;  // (constraint id, mode)

std::map<Key, const CheckResult*> Index(const Evaluation& e) {
  std::map<Key, const CheckResult*> m;
  for (const auto& r : e.results) m[{r.id, r.mode}] = &r;
  return m;
}

// Every (constraint, mode) in the order the evaluations list them.
std::vector<Key> Keys(const std::vector<const Evaluation*>& evals) {
  std::vector<Key> keys;
  std::set<Key> seen;
  for (const auto* e : evals)
    for (const auto& r : e->results)
      if (seen.insert({r.id, r.mode}).second) keys.push_back({r.id, r.mode});
  return keys;
}

const CheckResult* Any(const std::vector<std::map<Key, const CheckResult*>>& idx, const Key& k) {
  for (const auto& m : idx) {
    auto it = m.find(k);
    if (it != m.end()) return it->second;
  }
  return nullptr;
}

std::string TierCriteria(const std::vector<const Evaluation*>& evals, int tier) {
  std::set<std::string> c;
  for (const auto* e : evals)
    for (const auto& r : e->results)
      if (r.tier == tier) c.insert(r.criterion);
  return Join(std::vector<std::string>(c.begin(), c.end()));
}

std::string TierCell(const TierSummary& t) {
  std::string s = std::to_string(t.passed) + "/" + std::to_string(t.passed + t.failed);
  if (t.failed) s = "<b style=\"color:var(--fail)\">" + s + "</b>";
  if (t.skipped) s += " <span class=\"muted\">(" + std::to_string(t.skipped) + " judged)</span>";
  return s;
}

std::string Card(const std::string& value, const std::string& key, const std::string& cls = "") {
  return "<div class=\"card " + cls + "\"><div class=\"v\">" + value + "</div><div class=\"k\">" + key + "</div></div>";
}

std::string Page(const std::string& title, const std::string& body) {
  std::ostringstream s;
  s << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
    << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
    << "<meta name=\"generator\" content=\"f2s 0.1.0\">\n"
    << "<title>" << HtmlEscape(title) << "</title>\n<style>" << kCss << "</style>\n</head>\n<body>\n"
    << body << "<footer>Generated by f2s 0.1.0 (function2scene). Plans: north (\xE2\x88\x92Z) up, east (+X) right; "
    << "red outlines mark the offenders of failing constraints. Hover a shape for its details.</footer>\n"
    << "</body>\n</html>\n";
  return s.str();
}

std::string PlanSvg(const Scene& scene, const RoomModel& room, const ConstraintSet& set, const Evaluation& e,
                    const std::string& mode, int width, int max_failures, const std::string& what) {
  PlanOptions o;
  o.width_px = width;
  o.max_failures_listed = max_failures;
  o.title = what + " \xE2\x80\x94 mode " + mode;
  PlanInput in{&scene, &room, &set, &e};
  return RenderPlanSvg(in, mode, o, false);
}

// Per-(constraint, mode) rows of one tier, one column per evaluation.
std::string ConstraintTable(const ConstraintSet& set, const std::vector<const Evaluation*>& evals,
                            const std::vector<std::string>& names, int tier, bool compare_last_two) {
  std::vector<std::map<Key, const CheckResult*>> idx;
  for (const auto* e : evals) idx.push_back(Index(*e));
  std::vector<Key> keys;
  for (const auto& k : Keys(evals)) {
    const CheckResult* r = Any(idx, k);
    if (r && r->tier == tier) keys.push_back(k);
  }
  if (keys.empty()) return "";
  // A constraint's modes next to each other, in the file's order.
  auto rank = [&](const Key& k) {
    int ci = int(set.constraints.size()), mi = int(set.modes.size());
    for (size_t i = 0; i < set.constraints.size(); ++i)
      if (set.constraints[i].id == k.first) { ci = int(i); break; }
    for (size_t i = 0; i < set.modes.size(); ++i)
      if (set.modes[i].id == k.second) { mi = int(i); break; }
    return std::make_pair(ci, mi);
  };
  std::stable_sort(keys.begin(), keys.end(), [&](const Key& a, const Key& b) { return rank(a) < rank(b); });
  std::map<std::string, const Constraint*> by_id;
  for (const auto& c : set.constraints) by_id[c.id] = &c;
  std::ostringstream s;
  s << "<table class=\"constraints tier-" << tier << "\">\n<thead><tr><th>constraint</th><th>criterion</th><th>kind</th>"
    << "<th>mode</th><th>threshold</th>";
  for (const auto& n : names) s << "<th class=\"num\">" << HtmlEscape(n) << "</th>";
  s << "<th>offenders</th><th>detail</th></tr></thead>\n<tbody>\n";
  for (const auto& k : keys) {
    const CheckResult* last = idx.back().count(k) ? idx.back().at(k) : nullptr;
    const CheckResult* any = Any(idx, k);
    CheckStatus st = last ? last->status : any->status;
    std::string cls = std::string("row-") + ToString(st);
    if (compare_last_two && idx.size() >= 2) {
      const CheckResult* prev = idx[idx.size() - 2].count(k) ? idx[idx.size() - 2].at(k) : nullptr;
      if (prev && last && prev->fail() && last->pass()) cls += " improved";
      if (prev && last && prev->pass() && last->fail()) cls += " regressed";
    }
    auto c = by_id.find(k.first);
    std::string rule = c != by_id.end() ? c->second->rule : "";
    s << "<tr class=\"" << cls << "\"><td><code" << (rule.empty() ? "" : " title=\"" + HtmlEscape(rule) + "\"") << ">"
      << HtmlEscape(k.first) << "</code></td><td>" << HtmlEscape(any->criterion) << "</td><td>" << HtmlEscape(any->kind)
      << "</td><td>" << HtmlEscape(k.second) << "</td><td class=\"num\">" << HtmlEscape(Threshold(*any)) << "</td>";
    for (size_t i = 0; i < idx.size(); ++i) {
      auto it = idx[i].find(k);
      s << "<td class=\"num" << (i + 1 == idx.size() ? " after" : "") << "\">" << Measured(it == idx[i].end() ? nullptr : it->second)
        << "</td>";
    }
    const CheckResult* shown = last ? last : any;
    s << "<td>" << HtmlEscape(Join(shown->offenders)) << "</td><td>" << HtmlEscape(shown->detail) << "</td></tr>\n";
  }
  s << "</tbody>\n</table>\n";
  return s.str();
}

std::string ConstraintsSection(const ConstraintSet& set, const std::vector<const Evaluation*>& evals,
                               const std::vector<std::string>& names, bool compare_last_two, const std::string& id) {
  std::ostringstream s;
  s << "<section id=\"" << id << "\">\n<h2>Constraints by tier</h2>\n";
  s << "<input type=\"checkbox\" id=\"only-failing\"><label class=\"filter\" for=\"only-failing\"> show failing only</label>\n";
  for (int t = 1; t <= 6; ++t) {
    std::string table = ConstraintTable(set, evals, names, t, compare_last_two);
    if (table.empty()) continue;
    std::string crit = TierCriteria(evals, t);
    s << "<h3>T" << t << (crit.empty() ? "" : " \xE2\x80\x94 " + HtmlEscape(crit)) << "</h3>\n" << table;
  }
  s << "</section>\n";
  return s.str();
}

std::string TierSummaryTable(const std::vector<const Evaluation*>& evals, const std::vector<std::string>& names,
                             const std::vector<double>* times) {
  std::ostringstream s;
  s << "<table class=\"tiers\">\n<thead><tr><th>tier</th>";
  for (const auto& n : names) s << "<th class=\"num\">" << HtmlEscape(n) << "</th>";
  s << "</tr></thead>\n<tbody>\n";
  for (int t = 1; t <= 6; ++t) {
    bool any = false;
    for (const auto* e : evals) any = any || e->tiers[t].passed + e->tiers[t].failed + e->tiers[t].skipped > 0;
    if (!any) continue;
    s << "<tr><td>T" << t << "</td>";
    for (const auto* e : evals) s << "<td class=\"num\">" << TierCell(e->tiers[t]) << "</td>";
    s << "</tr>\n";
  }
  s << "<tr><td>numeric passed</td>";
  for (const auto* e : evals) s << "<td class=\"num\">" << e->numeric_passed() << "/" << e->numeric_total() << "</td>";
  s << "</tr>\n<tr><td>T1 holds</td>";
  for (const auto* e : evals) s << "<td class=\"num\">" << (e->t1_all_pass() ? "yes" : "<b style=\"color:var(--fail)\">no</b>") << "</td>";
  s << "</tr>\n";
  if (times) {
    s << "<tr><td>time</td>";
    for (double t : *times) s << "<td class=\"num\">" << (t < 0 ? "" : Num(t, 2) + " s") << "</td>";
    s << "</tr>\n";
  }
  s << "</tbody>\n</table>\n";
  return s.str();
}

std::string TierRecordsTable(const std::vector<TierRecord>& tiers) {
  std::ostringstream s;
  s << "<table class=\"solve-stats\">\n<thead><tr><th>tier</th><th class=\"num\">terms</th><th class=\"num\">iterations</th>"
    << "<th class=\"num\">residual evaluations</th><th class=\"num\">cost before</th><th class=\"num\">cost after</th>"
    << "<th class=\"num\">time</th><th>accepted</th><th>failures after (T1\xE2\x80\xA6T6)</th></tr></thead>\n<tbody>\n";
  for (const auto& t : tiers) {
    std::vector<std::string> f;
    for (int k = 1; k <= 6; ++k) f.push_back(std::to_string(t.failures_after[k]));
    s << "<tr><td>T" << t.tier << "</td><td class=\"num\">" << t.terms << "</td><td class=\"num\">" << t.iterations
      << "</td><td class=\"num\">" << t.residual_evaluations << "</td><td class=\"num\">" << Sci(t.cost_before)
      << "</td><td class=\"num\">" << Sci(t.cost_after) << "</td><td class=\"num\">" << Num(t.time_s, 3) << " s</td><td>"
      << (t.accepted ? "yes" : "<b style=\"color:var(--fail)\">rolled back</b>") << "</td><td><code>" << Join(f, " ")
      << "</code></td></tr>\n";
  }
  s << "</tbody>\n</table>\n";
  return s.str();
}

std::string ConvergenceFigures(const std::vector<IterationRecord>& trace, int width) {
  std::set<int> tiers;
  for (const auto& r : trace) tiers.insert(r.tier);
  if (tiers.empty()) return "<p class=\"muted\">No iterations were recorded.</p>\n";
  std::ostringstream s;
  s << "<div class=\"charts\">\n";
  for (int t : tiers) {
    int solves = 0, iters = 0;
    int prev = -1;
    for (const auto& r : trace)
      if (r.tier == t) {
        if (r.iteration <= prev || prev < 0) ++solves;
        prev = r.iteration;
        ++iters;
      }
    s << "<figure class=\"convergence tier-" << t << "\">" << ConvergenceChartSvg(trace, t, width, 240)
      << "<figcaption>T" << t << ": " << iters << " iterations in " << solves << (solves == 1 ? " solve" : " solves")
      << "; dashed lines mark outer iterations (re-planned paths, raised multipliers).</figcaption></figure>\n";
  }
  s << "</div>\n";
  return s.str();
}

std::vector<std::string> AllModes(const ConstraintSet& set) {
  std::vector<std::string> m;
  for (const auto& x : set.modes) m.push_back(x.id);
  return m;
}

}  // namespace

std::string ConvergenceChartSvg(const std::vector<IterationRecord>& trace, int tier, int width, int height) {
  static const Rgba palette[] = {Rgba::Hex("#0072b2"), Rgba::Hex("#d55e00"), Rgba::Hex("#009e73"),
                                 Rgba::Hex("#cc79a7"), Rgba::Hex("#e69f00"), Rgba::Hex("#56b4e9")};
  ChartSpec spec;
  spec.title = "T" + std::to_string(tier) + " cost per iteration";
  spec.x_label = "iteration (cumulative in the tier)";
  spec.y_label = "cost";
  spec.width = width;
  spec.height = height;
  double lo = 1e300, hi = 0;
  int x = 0, prev_iter = -1, prev_outer = -1;
  ChartSeries* cur = nullptr;
  for (const auto& r : trace) {
    if (r.tier != tier) continue;
    if (r.outer != prev_outer) {
      if (prev_outer >= 0) spec.x_marks.push_back(x - 0.5);
      cur = nullptr;
    }
    if (!cur || r.iteration <= prev_iter) {
      ChartSeries s;
      s.name = "outer " + std::to_string(r.outer);
      s.color = palette[std::max(0, r.outer) % 6];
      spec.series.push_back(s);
      cur = &spec.series.back();
    }
    cur->points.emplace_back(double(x), r.cost);
    if (r.cost > 0) lo = std::min(lo, r.cost);
    hi = std::max(hi, r.cost);
    prev_iter = r.iteration;
    prev_outer = r.outer;
    ++x;
  }
  spec.log_y = hi > 0 && lo < 1e300 && hi / lo > 50;
  spec.empty_text = "no iterations recorded for this tier";
  return LineChartSvg(spec);
}

std::string SolveReportHtml(const Scene& input, const RoomModel& room, const ConstraintSet& set,
                            const SolveResult& r, const ReportSources& src) {
  std::string title = src.title.empty() ? "Solve report" : src.title;
  std::ostringstream b;
  b << "<header>\n<h1>" << HtmlEscape(title) << "</h1>\n";
  if (!src.scene.empty()) b << "<p class=\"sources\">scene <code>" << HtmlEscape(src.scene) << "</code>";
  if (!src.constraints.empty()) b << " \xC2\xB7 constraints <code>" << HtmlEscape(src.constraints) << "</code>";
  if (!src.scene.empty()) b << "</p>\n";
  b << "</header>\n";

  // Summary.
  // Compact, so that the first plans show without scrolling.
  b << "<section id=\"summary\">\n<h2>Summary</h2>\n<div class=\"summary\">\n<div class=\"cards\">\n";
  b << Card(r.after.t1_all_pass() ? "holds" : "fails", "T1 (hard) after", r.after.t1_all_pass() ? "good" : "bad");
  b << Card(std::to_string(r.before.numeric_passed()) + " \xE2\x86\x92 " + std::to_string(r.after.numeric_passed()) + " / " +
                std::to_string(r.after.numeric_total()),
            "numeric checks passing");
  b << Card(Num(r.time_s, 2) + " s", "solve time" + std::string(r.timed_out ? " (time limit reached)" : ""), r.timed_out ? "bad" : "");
  b << Card(std::to_string(r.restarts_used), "restarts");
  int iters = 0;
  for (const auto& t : r.tiers) iters += t.iterations;
  b << Card(std::to_string(iters), "solver iterations");
  b << "</div>\n" << TierSummaryTable({&r.before, &r.after}, {"before", "after"}, nullptr) << "</div>\n</section>\n";

  // Plans.
  b << "<section id=\"plans\">\n<h2>Plans, before and after</h2>\n";
  for (const auto& m : AllModes(set)) {
    b << "<h3>mode " << HtmlEscape(m) << "</h3>\n<div class=\"plans mode-" << HtmlEscape(m) << "\">\n";
    b << "<figure class=\"plan before\">\n" << PlanSvg(input, room, set, r.before, m, 560, 8, "before") << "</figure>\n";
    b << "<figure class=\"plan after\">\n" << PlanSvg(r.scene, room, set, r.after, m, 560, 8, "after") << "</figure>\n";
    b << "</div>\n";
  }
  b << "</section>\n";

  b << ConstraintsSection(set, {&r.before, &r.after}, {"before", "after"}, true, "constraints");

  b << "<section id=\"convergence\">\n<h2>Convergence per tier</h2>\n" << ConvergenceFigures(r.trace, 460) << "</section>\n";

  b << "<section id=\"stats\">\n<h2>Solve statistics</h2>\n" << TierRecordsTable(r.tiers);
  b << "<p class=\"muted\">" << r.tiers.size() << " tiers, " << r.trace.size() << " recorded iterations, "
    << r.restarts_used << " restarts, " << Num(r.time_s, 3) << " s in all" << (r.timed_out ? "; the time limit was reached" : "")
    << ". A tier is rolled back when it makes an earlier tier worse.</p>\n</section>\n";
  return Page(title, b.str());
}

void WriteSolveReportHtml(const std::string& path, const Scene& input, const RoomModel& room, const ConstraintSet& set,
                          const SolveResult& result, const ReportSources& sources) {
  WriteFileAtomically(path, SolveReportHtml(input, room, set, result, sources));
}

MethodResult MethodResultFromSolve(const std::string& method, const SolveResult& r) {
  MethodResult m;
  m.method = method;
  m.scene = r.scene;
  m.evaluation = r.after;
  m.time_s = r.time_s;
  m.tiers = r.tiers;
  m.trace = r.trace;
  m.stats.push_back({"restarts", std::to_string(r.restarts_used)});
  m.stats.push_back({"time limit reached", r.timed_out ? "yes" : "no"});
  return m;
}

std::string ComparisonReportHtml(const std::vector<ComparisonCase>& cases, const ReportSources& src) {
  std::string title = src.title.empty() ? "Comparison report" : src.title;
  std::ostringstream b;
  b << "<header>\n<h1>" << HtmlEscape(title) << "</h1>\n<p class=\"sources\">" << cases.size()
    << (cases.size() == 1 ? " case" : " cases") << "</p>\n</header>\n";

  // Overview: one row per case and method.
  b << "<section id=\"overview\">\n<h2>Overview</h2>\n<table class=\"overview\">\n<thead><tr><th>case</th><th>method</th>"
    << "<th>T1 holds</th><th class=\"num\">numeric passed</th>";
  for (int t = 1; t <= 6; ++t) b << "<th class=\"num\">T" << t << " failing</th>";
  b << "<th class=\"num\">time</th></tr></thead>\n<tbody>\n";
  for (const auto& c : cases)
    for (const auto& m : c.methods) {
      const Evaluation& e = m.evaluation;
      b << "<tr><td>" << HtmlEscape(c.name) << "</td><td>" << HtmlEscape(m.method) << "</td><td>"
        << (e.t1_all_pass() ? "yes" : "<b style=\"color:var(--fail)\">no</b>") << "</td><td class=\"num\">" << e.numeric_passed()
        << "/" << e.numeric_total() << "</td>";
      for (int t = 1; t <= 6; ++t) b << "<td class=\"num\">" << e.tiers[t].failed << "</td>";
      b << "<td class=\"num\">" << Num(m.time_s, 2) << " s</td></tr>\n";
    }
  b << "</tbody>\n</table>\n</section>\n";

  int k = 0;
  for (const auto& c : cases) {
    ++k;
    std::string sid = "case-" + std::to_string(k);
    b << "<section class=\"case\" id=\"" << sid << "\">\n<h2>" << HtmlEscape(c.name.empty() ? sid : c.name) << "</h2>\n";
    if (!c.input || !c.room || !c.constraints) {
      b << "<p class=\"muted\">incomplete case (no input scene, room or constraints)</p>\n</section>\n";
      continue;
    }
    Evaluation input_eval;
    const Evaluation* ie = c.input_evaluation;
    if (!ie) {
      input_eval = Evaluate(*c.input, *c.room, *c.constraints);
      ie = &input_eval;
    }
    std::vector<const Evaluation*> evals = {ie};
    std::vector<std::string> names = {"input"};
    std::vector<double> times = {-1};
    for (const auto& m : c.methods) {
      evals.push_back(&m.evaluation);
      names.push_back(m.method);
      times.push_back(m.time_s);
    }
    b << TierSummaryTable(evals, names, &times);
    // Further figures per method.
    std::vector<std::string> stat_keys;
    for (const auto& m : c.methods)
      for (const auto& [key, v] : m.stats)
        if (std::find(stat_keys.begin(), stat_keys.end(), key) == stat_keys.end()) stat_keys.push_back(key);
    if (!stat_keys.empty()) {
      b << "<table class=\"method-stats\">\n<thead><tr><th></th>";
      for (const auto& m : c.methods) b << "<th class=\"num\">" << HtmlEscape(m.method) << "</th>";
      b << "</tr></thead>\n<tbody>\n";
      for (const auto& key : stat_keys) {
        b << "<tr><td>" << HtmlEscape(key) << "</td>";
        for (const auto& m : c.methods) {
          std::string v;
          for (const auto& [kk, vv] : m.stats)
            if (kk == key) v = vv;
          b << "<td class=\"num\">" << HtmlEscape(v) << "</td>";
        }
        b << "</tr>\n";
      }
      b << "</tbody>\n</table>\n";
    }
    // Plans side by side per mode; the input folded away.
    for (const auto& mode : AllModes(*c.constraints)) {
      b << "<h3>mode " << HtmlEscape(mode) << "</h3>\n<div class=\"plans mode-" << HtmlEscape(mode) << "\">\n";
      for (const auto& m : c.methods)
        b << "<figure class=\"plan method\">\n"
          << PlanSvg(m.scene, *c.room, *c.constraints, m.evaluation, mode, 560, 8, m.method) << "</figure>\n";
      b << "</div>\n<details><summary>input plan, mode " << HtmlEscape(mode) << "</summary>\n<div class=\"plans\">"
        << "<figure class=\"plan input\">\n"
        << PlanSvg(*c.input, *c.room, *c.constraints, *ie, mode, 560, 8, "input") << "</figure></div>\n</details>\n";
    }
    // Constraints, one column per method (the last two compared).
    std::string cons = ConstraintsSection(*c.constraints, evals, names, c.methods.size() == 2, sid + "-constraints");
    // Each case has its own filter box: ids must be unique in the page.
    std::string box_id = sid + "-only-failing";
    for (size_t p = cons.find("only-failing"); p != std::string::npos; p = cons.find("only-failing", p + box_id.size()))
      cons.replace(p, 12, box_id);
    b << cons;
    bool any_trace = false;
    for (const auto& m : c.methods) any_trace = any_trace || !m.trace.empty();
    if (any_trace) {
      b << "<h3>Convergence</h3>\n";
      for (const auto& m : c.methods)
        if (!m.trace.empty()) b << "<p><b>" << HtmlEscape(m.method) << "</b></p>\n" << ConvergenceFigures(m.trace, 400);
    }
    for (const auto& m : c.methods)
      if (!m.tiers.empty()) b << "<h3>Tiers, " << HtmlEscape(m.method) << "</h3>\n" << TierRecordsTable(m.tiers);
    b << "</section>\n";
  }
  std::string body = b.str();
  // The CSS rule names the single-report filter id; add one per case.
  std::string extra;
  for (int i = 1; i <= k; ++i) {
    std::string id = "#case-" + std::to_string(i) + "-only-failing:checked";
    extra += id + " ~ table tr.row-pass, " + id + " ~ table tr.row-skipped { display: none; }\n";
  }
  std::string page = Page(title, body);
  if (!extra.empty()) {
    size_t at = page.find("</style>");
    page.insert(at, extra);
  }
  return page;
}

void WriteComparisonReportHtml(const std::string& path, const std::vector<ComparisonCase>& cases,
                               const ReportSources& sources) {
  WriteFileAtomically(path, ComparisonReportHtml(cases, sources));
}

}  // namespace f2s::render
