// The HTML reports: one self-contained file with the plans, the
// constraints by tier, the convergence plots and the statistics.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "render/html_report.h"
#include "tests/render/render_test_support.h"

namespace {

using namespace f2s_render_test;

size_t Count(const std::string& s, const std::string& what) {
  size_t n = 0;
  for (size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + what.size())) ++n;
  return n;
}

// A solve result made by hand: the box moved out of the sofa, a trace of
// two tiers with two outer iterations each.
struct FakeSolve {
  Case input;
  f2s::SolveResult result;
};

FakeSolve MakeFakeSolve() {
  f2s::Json furn = TestFurniture();
  furn[4]["location"] = {1.3, 0.2, -0.3};  // overlapping the sofa
  FakeSolve f{MakeCase(furn), {}};
  f2s::SolveResult& r = f.result;
  r.before = f2s::Evaluate(f.input.scene, f.input.room, f.input.set);
  r.scene = f.input.scene;
  r.scene.FindItem("box")->location = Eigen::Vector3d(-0.2, 0.2, 1.2);
  r.after = f2s::Evaluate(r.scene, f.input.room, f.input.set);
  double cost = 100;
  for (int tier : {1, 2})
    for (int outer = 0; outer < 2; ++outer)
      for (int it = 0; it < 6; ++it) {
        r.trace.push_back({tier, outer, it, cost, 0.001 * it});
        cost *= 0.5;
      }
  f2s::TierRecord t1;
  t1.tier = 1;
  t1.iterations = 12;
  t1.terms = 9;
  t1.cost_before = 100;
  t1.cost_after = 0.05;
  f2s::TierRecord t2 = t1;
  t2.tier = 2;
  t2.accepted = false;
  r.tiers = {t1, t2};
  r.time_s = 0.25;
  r.restarts_used = 2;
  return f;
}

TEST(SolveReportHtml, SelfContainedWithEverySection) {
  FakeSolve f = MakeFakeSolve();
  std::string html = f2s::render::SolveReportHtml(f.input.scene, f.input.room, f.input.set, f.result,
                                                  {"", "scene <1>.json", "constraints.json"});
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(html.find("</html>"), std::string::npos);
  // Self-contained: no scripts, no external resources.
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_EQ(html.find("src="), std::string::npos);
  std::regex external(R"((href|src)\s*=\s*"(https?:)?//)");
  EXPECT_FALSE(std::regex_search(html, external));
  EXPECT_NE(html.find("scene &lt;1&gt;.json"), std::string::npos);
  for (const char* id : {"id=\"summary\"", "id=\"plans\"", "id=\"constraints\"", "id=\"convergence\"", "id=\"stats\""})
    EXPECT_NE(html.find(id), std::string::npos) << id;
  // Before and after plans for both modes, inline.
  EXPECT_EQ(Count(html, "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"560\""), 4u);
  EXPECT_EQ(Count(html, "class=\"plan before\""), 2u);
  EXPECT_EQ(Count(html, "class=\"plan after\""), 2u);
  EXPECT_EQ(html.find("<?xml"), std::string::npos);
  // One convergence chart per tier in the trace.
  EXPECT_EQ(Count(html, "class=\"f2s-chart\""), 2u);
  EXPECT_EQ(Count(html, "class=\"convergence tier-"), 2u);
  // Constraints grouped by tier; the overlap fixed: a failing "before" and
  // a passing "after" in an improved row.
  EXPECT_NE(html.find("class=\"constraints tier-1\""), std::string::npos);
  EXPECT_NE(html.find("class=\"constraints tier-2\""), std::string::npos);
  std::regex improved(R"(<tr class="row-pass improved"><td><code>S1-overlap</code>)");
  EXPECT_TRUE(std::regex_search(html, improved));
  // Statistics: both tier records, the rolled-back one marked.
  EXPECT_NE(html.find("rolled back"), std::string::npos);
  EXPECT_NE(html.find("restarts"), std::string::npos);
}

TEST(SolveReportHtml, EmbeddedSvgIsWellFormed) {
  FakeSolve f = MakeFakeSolve();
  std::string html = f2s::render::SolveReportHtml(f.input.scene, f.input.room, f.input.set, f.result);
  // Every inline <svg>...</svg> parses as XML on its own.
  size_t n = 0;
  for (size_t p = html.find("<svg "); p != std::string::npos; p = html.find("<svg ", p + 1)) {
    size_t e = html.find("</svg>", p);
    ASSERT_NE(e, std::string::npos);
    std::string svg = html.substr(p, e + 6 - p);
    XmlParser parser(svg);
    EXPECT_TRUE(parser.Parse()) << parser.error();
    ++n;
  }
  EXPECT_EQ(n, 6u);  // 4 plans + 2 charts
}

TEST(SolveReportHtml, WrittenWholeOrNotAtAll) {
  FakeSolve f = MakeFakeSolve();
  std::string path = ::testing::TempDir() + "/report_test.html";
  f2s::render::WriteSolveReportHtml(path, f.input.scene, f.input.room, f.input.set, f.result);
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_NE(ss.str().find("</html>"), std::string::npos);
  EXPECT_ANY_THROW(f2s::render::WriteSolveReportHtml(::testing::TempDir() + "/missing/dir/r.html", f.input.scene,
                                                     f.input.room, f.input.set, f.result));
}

TEST(ConvergenceChart, OneLinePerSolveAndOuterMarks) {
  std::vector<f2s::IterationRecord> trace;
  for (int outer = 0; outer < 3; ++outer)
    for (int it = 0; it < 5; ++it) trace.push_back({1, outer, it, 1000.0 / (1 + it + 10 * outer), 0});
  std::string svg = f2s::render::ConvergenceChartSvg(trace, 1);
  XmlParser p(svg);
  auto root = p.Parse();
  ASSERT_TRUE(root) << p.error();
  EXPECT_EQ(root->All("g", "series").size(), 3u);
  EXPECT_EQ(root->All("polyline").size(), 3u);
  // A tier without records still draws a frame and says so.
  std::string empty = f2s::render::ConvergenceChartSvg(trace, 4);
  EXPECT_NE(empty.find("no iterations recorded"), std::string::npos);
}

TEST(ComparisonReportHtml, TwoMethodsSideBySide) {
  FakeSolve f = MakeFakeSolve();
  f2s::render::ComparisonCase c;
  c.name = "test room";
  c.input = &f.input.scene;
  c.room = &f.input.room;
  c.constraints = &f.input.set;
  c.methods.push_back(f2s::render::MethodResultFromSolve("solver", f.result));
  f2s::render::MethodResult repair;
  repair.method = "repair";
  repair.scene = f.input.scene;  // the repair loop changed nothing here
  repair.evaluation = f.result.before;
  repair.time_s = 1.5;
  repair.stats = {{"LLM calls", "0"}, {"accepted repairs", "0"}};
  c.methods.push_back(repair);
  std::string html = f2s::render::ComparisonReportHtml({c}, {"Solver vs repair", "", ""});
  EXPECT_NE(html.find("<title>Solver vs repair</title>"), std::string::npos);
  EXPECT_NE(html.find("id=\"overview\""), std::string::npos);
  EXPECT_NE(html.find("test room"), std::string::npos);
  // Per mode: one plan per method side by side, plus the folded input plan.
  EXPECT_EQ(Count(html, "class=\"plan method\""), 4u);
  EXPECT_EQ(Count(html, "class=\"plan input\""), 2u);
  EXPECT_NE(html.find("LLM calls"), std::string::npos);
  // The last two columns compared: the repair broke what the solver fixed.
  std::regex regressed(R"(<tr class="row-fail regressed"><td><code>S1-overlap</code>)");
  EXPECT_TRUE(std::regex_search(html, regressed));
  // The per-case filter has its own id and CSS rule.
  EXPECT_NE(html.find("id=\"case-1-only-failing\""), std::string::npos);
  EXPECT_NE(html.find("#case-1-only-failing:checked"), std::string::npos);
  // And written to a file as a whole.
  std::string path = ::testing::TempDir() + "/comparison_test.html";
  f2s::render::WriteComparisonReportHtml(path, {c}, {"Solver vs repair", "", ""});
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(ss.str(), html);
}

}  // namespace
