// docs/format.md is the format reference: its persona table, kinds table and
// default tiers must say what the code does.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "dsl/constraint_kinds.h"
#include "dsl/persona_table.h"
#include "tests/dsl/test_support.h"

namespace f2s {
namespace {

std::string Doc() {
  std::ifstream in(f2s_test::SourcePath("docs/format.md"));
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The text of the section starting at `heading` up to the next heading of
// the same or a higher level.
std::string Section(const std::string& doc, const std::string& heading) {
  auto start = doc.find(heading);
  if (start == std::string::npos) return "";
  auto end = doc.find("\n### ", start + heading.size());
  auto end2 = doc.find("\n## ", start + heading.size());
  return doc.substr(start, std::min(end, end2) - start);
}

// Cells of a Markdown table row ("\\|" is a literal bar inside a cell).
std::vector<std::string> Cells(const std::string& row) {
  std::vector<std::string> raw(1);
  for (size_t i = 0; i < row.size(); ++i) {
    if (row[i] == '\\' && i + 1 < row.size() && row[i + 1] == '|') {
      raw.back() += '|';
      ++i;
    } else if (row[i] == '|') {
      raw.emplace_back();
    } else {
      raw.back() += row[i];
    }
  }
  std::vector<std::string> out;
  for (size_t k = 1; k + 1 < raw.size(); ++k) {  // between the first and the last bar
    const std::string& cell = raw[k];
    auto a = cell.find_first_not_of(' '), b = cell.find_last_not_of(' ');
    out.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
  }
  return out;
}

// The table row whose first cell is `key` (in backticks).
std::string Row(const std::string& section, const std::string& key) {
  std::stringstream ss(section);
  std::string line;
  while (std::getline(ss, line))
    if (line.rfind("| `" + key + "` |", 0) == 0) return line;
  return "";
}

ParamValue ParseCell(const std::string& cell) {
  if (cell.front() == '[') {
    double lo = 0, hi = 0;
    EXPECT_EQ(std::sscanf(cell.c_str(), "[%lf, %lf]", &lo, &hi), 2) << cell;
    return {lo, hi, true};
  }
  double v = std::stod(cell);
  return {v, v, false};
}

TEST(FormatDoc, PersonaTableMatchesTheCode) {
  std::string table = Section(Doc(), "### 6.2 The table");
  ASSERT_FALSE(table.empty());
  const std::vector<std::pair<std::string, std::string>> columns = {
      {"adult", "none"}, {"child", "none"}, {"senior", "none"},
      {"adult", "wheelchair"}, {"adult", "walker"}, {"adult", "cane"}};
  for (const auto& info : PersonaParameters()) {
    std::string row = Row(table, info.name);
    ASSERT_FALSE(row.empty()) << "no row for " << info.name;
    auto cells = Cells(row);
    ASSERT_EQ(cells.size(), 1 + columns.size()) << row;
    for (size_t k = 0; k < columns.size(); ++k) {
      ParamValue code = BaseParameters(columns[k].first, columns[k].second, 0).at(info.name);
      ParamValue base = BaseParameters(columns[k].first, "none", 0).at(info.name);
      const std::string& cell = cells[k + 1];
      SCOPED_TRACE(info.name + " / " + columns[k].first + "/" + columns[k].second + ": " + cell);
      if (cell == "—") {  // the mobility keeps the body's value
        ASSERT_GE(k, 3u);
        EXPECT_EQ(code.lo, base.lo);
        EXPECT_EQ(code.hi, base.hi);
        continue;
      }
      ParamValue doc = ParseCell(cell);
      EXPECT_EQ(doc.is_range, info.range);
      EXPECT_NEAR(doc.lo, code.lo, 5e-4);
      EXPECT_NEAR(doc.hi, code.hi, 5e-4);
      // A mobility column gives a value only where the mobility changes it.
      if (k >= 3) {
        EXPECT_TRUE(code.lo != base.lo || code.hi != base.hi);
      }
    }
  }
  // Parameter kinds and their "most demanding" rule.
  std::string params = Section(Doc(), "### 6.1 Parameters");
  for (const auto& info : PersonaParameters()) {
    auto cells = Cells(Row(params, info.name));
    ASSERT_GE(cells.size(), 3u) << info.name;
    EXPECT_EQ(cells[1], info.range ? "range" : "number") << info.name;
    const char* rule = info.demanding == Demanding::kMax ? "largest" : info.demanding == Demanding::kMin ? "smallest" : "intersection";
    EXPECT_EQ(cells[2], rule) << info.name;
  }
}

TEST(FormatDoc, KindsTableMatchesTheCode) {
  std::string table = Section(Doc(), "### 8.2 Kinds");
  ASSERT_FALSE(table.empty());
  for (const auto& kind : ConstraintKinds()) {
    std::string row = Row(table, kind.name);
    ASSERT_FALSE(row.empty()) << "no row for kind " << kind.name;
    auto cells = Cells(row);
    ASSERT_EQ(cells.size(), 5u) << row;
    const char* cls = kind.cls == KindClass::kNumeric ? "numeric" : kind.cls == KindClass::kCheckOnly ? "check only" : "judged";
    EXPECT_EQ(cells[1], cls) << kind.name;
    const std::string& params = cells[3];
    for (const auto& p : kind.params) {
      SCOPED_TRACE(kind.name + "." + p.name);
      auto at = params.find("`" + p.name + "`");
      ASSERT_NE(at, std::string::npos) << params;
      std::string text = params.substr(at, params.find(';', at) - at);
      if (p.required) {
        EXPECT_NE(text.find("req."), std::string::npos) << text;
      }
      if (p.has_default && p.type == ParamType::kNumber) {
        std::smatch m;
        ASSERT_TRUE(std::regex_search(text, m, std::regex("= ([0-9.]+)"))) << text;
        EXPECT_NEAR(std::stod(m[1]), p.default_number, 1e-12) << text;
      }
      if (p.has_default && p.type == ParamType::kBool) {
        EXPECT_NE(text.find(p.default_number != 0 ? "= true" : "= false"), std::string::npos) << text;
      }
      if (p.type == ParamType::kEnum) {
        for (const auto& v : p.values) EXPECT_NE(text.find("`" + v + "`"), std::string::npos) << v << " in " << text;
        if (!p.default_text.empty()) {
          EXPECT_NE(text.find("= `" + p.default_text + "`"), std::string::npos) << text;
        }
      }
    }
  }
}

TEST(FormatDoc, DefaultTiersMatchTheCode) {
  std::string table = Section(Doc(), "### 8.1 Common fields");
  for (const auto& c : Criteria()) {
    std::stringstream ss(table);
    std::string line;
    int tier = 0;
    while (std::getline(ss, line))
      if (line.rfind("| T", 0) == 0 && std::regex_search(line, std::regex("[ |,]" + c + " "))) tier = line[3] - '0';
    EXPECT_EQ(tier, DefaultTier(c)) << c;
  }
}

}  // namespace
}  // namespace f2s
