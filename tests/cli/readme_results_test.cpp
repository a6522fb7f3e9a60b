// The README's results section is what scripts/paper_table.sh wrote: it equals
// results/table.md, and every number in its tables is the committed results/summary.json's
// (formatted as the script formats it). Editing either by hand makes this fail.
#include <gtest/gtest.h>

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/child_process.h"

namespace cogddn {
namespace {

using Json = nlohmann::json;

const std::string kRoot = COGDDN_SOURCE_DIR;
const std::vector<std::string> kCells = {"seen-seen", "seen-unseen", "unseen-seen",
                                         "unseen-unseen"};

std::string pct(double fraction) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", 100 * fraction);
  return text;
}

// The README's generated section `name`, between its markers.
std::string readme_section(const std::string& name = "paper-table") {
  const std::string readme = test::read_file_text(kRoot + "/README.md");
  const std::string begin = "<!-- " + name + ":begin -->\n", end = "<!-- " + name + ":end -->";
  const size_t a = readme.find(begin), b = readme.find(end);
  if (a == std::string::npos || b == std::string::npos || b < a) return "";
  return readme.substr(a + begin.size(), b - a - begin.size());
}

// The cells of the table line whose first cell is `label`; empty when there is none.
std::vector<std::string> line_cells(const std::string& section, const std::string& label) {
  const size_t at = section.find("\n| " + label + " |");
  if (at == std::string::npos) return {};
  const std::string line = section.substr(at + 1, section.find('\n', at + 1) - at - 1);
  std::vector<std::string> cells;
  std::stringstream parts(line.substr(1));
  for (std::string cell; std::getline(parts, cell, '|');) {
    const size_t lo = cell.find_first_not_of(' '), hi = cell.find_last_not_of(' ');
    cells.push_back(lo == std::string::npos ? "" : cell.substr(lo, hi - lo + 1));
  }
  return cells;
}

// NSR, SPL and SSR of each cell, as the table shows them.
std::vector<std::string> expected_numbers(const Json& row) {
  std::vector<std::string> out;
  for (const std::string& cell : kCells) {
    if (!row["cells"].contains(cell)) {
      out.insert(out.end(), {"-", "-", "-"});
      continue;
    }
    const Json& c = row["cells"][cell];
    for (const char* m : {"nsr", "spl", "ssr"}) out.push_back(pct(c[m].get<double>()));
  }
  return out;
}

void expect_row(const std::string& section, const Json& row, size_t first_number) {
  const std::string label = row["label"];
  const std::vector<std::string> cells = line_cells(section, label);
  ASSERT_EQ(cells.size(), first_number + 12) << "the README has no full line for " << label;
  const std::vector<std::string> want = expected_numbers(row);
  for (size_t i = 0; i < want.size(); ++i)
    EXPECT_EQ(cells[first_number + i], want[i]) << label << ", column " << first_number + i;
}

TEST(ReadmeResults, TheSectionIsTheGeneratedTable) {
  const std::string section = readme_section();
  ASSERT_FALSE(section.empty()) << "README.md lacks the paper-table markers";
  EXPECT_EQ(section, test::read_file_text(kRoot + "/results/table.md"))
      << "README.md's results section differs from results/table.md: run scripts/paper_table.sh";
}

TEST(ReadmeResults, EveryNumberIsTheCommittedSummarys) {
  const std::string section = readme_section();
  const std::string text = test::read_file_text(kRoot + "/results/summary.json");
  ASSERT_FALSE(text.empty()) << "no results/summary.json";
  const Json summary = Json::parse(text);
  // The main table comes first; the ablations repeat the CogDDN label in their own table.
  const size_t split = section.find("\nAblations");
  ASSERT_NE(split, std::string::npos) << "no ablations table";
  const std::string main_table = section.substr(0, split), ablations = section.substr(split);
  int rows = 0;
  for (const Json& row : summary["paper"]) {
    expect_row(main_table, row, 2);
    ++rows;
  }
  for (const Json& row : summary["main"]) {
    expect_row(main_table, row, 2);
    ++rows;
  }
  for (const Json& row : summary["ablations"]) {
    expect_row(ablations, row, 1);
    ++rows;
  }
  EXPECT_GE(rows, 3 + 4 + 2);
  for (const Json& round : summary["reflection"]["rounds"]) {
    const std::vector<std::string> cells =
        line_cells(section, std::to_string(round["round"].get<int>()));
    ASSERT_EQ(cells.size(), 5u) << "reflection round " << round["round"];
    const Json& o = round["overall"];
    EXPECT_EQ(cells[1], std::to_string(o["episodes"].get<long>()));
    EXPECT_EQ(cells[2], pct(o["nsr"]));
    EXPECT_EQ(cells[3], pct(o["spl"]));
    EXPECT_EQ(cells[4], pct(o["ssr"]));
  }
  const Json& real = summary["real_houses"]["cells"]["unseen-unseen"];
  const std::string line = std::to_string(real["episodes"].get<long>()) + " episodes, NSR " +
                           pct(real["nsr"]) + ", SPL " + pct(real["spl"]) + ", SSR " +
                           pct(real["ssr"]);
  EXPECT_NE(section.find(line), std::string::npos) << "real houses: " << line;
}

std::string signed_pct(double fraction) {
  char text[32];
  std::snprintf(text, sizeof text, "%+.1f", 100 * fraction);
  return text;
}

std::string ci_text(const Json& r) {
  return signed_pct(r["diff"]) + " [" + signed_pct(r["ci"][0]) + ", " + signed_pct(r["ci"][1]) +
         "]";
}

// The reflection study's section is results/reflection_study/table.md, and its curve,
// paired comparisons and lesson ablations are the committed summary's.
TEST(ReadmeResults, TheReflectionStudyIsTheCommittedOne) {
  const std::string section = readme_section("reflection-study");
  ASSERT_FALSE(section.empty()) << "README.md lacks the reflection-study section";
  EXPECT_EQ(section, test::read_file_text(kRoot + "/results/reflection_study/table.md"))
      << "run scripts/reflection_study.sh";
  const Json s =
      Json::parse(test::read_file_text(kRoot + "/results/reflection_study/summary.json"));
  for (const Json& p : s["curve"]) {
    const std::vector<std::string> cells =
        line_cells(section, std::to_string(p["round"].get<int>()));
    ASSERT_EQ(cells.size(), 7u) << "round " << p["round"];
    EXPECT_EQ(cells[1], std::to_string(p["test"]["kb_entries"].get<long>()));
    EXPECT_EQ(cells[4], pct(p["test"]["nsr"]));
    EXPECT_EQ(cells[5], pct(p["test"]["spl"]));
    EXPECT_EQ(cells[6], pct(p["test"]["ssr"]));
  }
  for (const char* key : {"after_vs_before", "after_vs_no_kb"}) {
    const Json& c = s[key];
    for (const char* metric : {"SPL", "NSR"}) {
      std::string lower = metric;
      for (char& ch : lower) ch = char(std::tolower(ch));
      const Json& r = c[lower];
      const std::string want = "| " + std::string(metric) + " | " + pct(r["before"]) + " | " +
                               pct(r["after"]) + " | " + signed_pct(r["diff"]) + " [" +
                               signed_pct(r["ci"][0]) + ", " + signed_pct(r["ci"][1]) + "] |";
      EXPECT_NE(section.find(want), std::string::npos) << key << ": " << want;
    }
  }
  for (const Json& a : s.value("lesson_ablations", Json::array())) {
    const std::string label =
        a["what"].get<std::string>() + " (`" + a["flag"].get<std::string>() + "`)";
    const std::vector<std::string> cells = line_cells(section, label);
    ASSERT_EQ(cells.size(), 8u) << "no full line for " << label;
    EXPECT_EQ(cells[1], pct(a["spl"]["before"])) << label;
    EXPECT_EQ(cells[2], pct(a["spl"]["after"])) << label;
    EXPECT_EQ(cells[3], ci_text(a["spl"])) << label;
    EXPECT_EQ(cells[6], ci_text(a["nsr"])) << label;
  }
}

// Each replicate (another draw of the rounds' training episodes) has its line under the main
// study, and so does the main study itself, with the SPL curve and the paired differences.
TEST(ReadmeResults, TheReflectionStudyReplicatesAreTheCommittedOnes) {
  const std::string section = readme_section("reflection-study");
  const std::string dir = kRoot + "/results/reflection_study/replicates";
  std::vector<Json> studies = {
      Json::parse(test::read_file_text(kRoot + "/results/reflection_study/summary.json"))};
  // Only draws run with the study's own agent are listed (reflection_study.py).
  const Json agent = studies[0].value("agent_commit", Json());
  if (std::filesystem::is_directory(dir))
    for (const auto& f : std::filesystem::directory_iterator(dir))
      if (f.path().extension() == ".json") {
        Json r = Json::parse(test::read_file_text(f.path().string()));
        if (r.value("agent_commit", Json()) == agent) studies.push_back(std::move(r));
      }
  if (studies.size() == 1) GTEST_SKIP() << "no replicates committed";
  for (const Json& s : studies) {
    const std::string seed = std::to_string(s["train_seed"].get<int>());
    const std::vector<std::string> cells = line_cells(section, seed);
    ASSERT_EQ(cells.size(), s["curve"].size() + 6) << "no full line for training seed " << seed;
    for (size_t r = 0; r < s["curve"].size(); ++r)
      EXPECT_EQ(cells[1 + r], pct(s["curve"][r]["test"]["spl"])) << seed << ", round " << r;
    const size_t k = s["curve"].size() + 1;
    EXPECT_EQ(cells[k], ci_text(s["after_vs_before"]["spl"])) << seed;
    EXPECT_EQ(cells[k + 1].substr(0, ci_text(s["after_vs_before"]["nsr"]).size()),
              ci_text(s["after_vs_before"]["nsr"]))
        << seed;
    EXPECT_EQ(cells[k + 2], ci_text(s["after_vs_no_kb"]["spl"])) << seed;
    for (const Json& a : s.value("lesson_ablations", Json::array())) {
      if (a["lesson"] != "holder") continue;
      EXPECT_EQ(cells[k + 3], ci_text(a["spl"])) << seed;
      EXPECT_EQ(cells[k + 4].substr(0, ci_text(a["nsr"]).size()), ci_text(a["nsr"])) << seed;
    }
  }
}

}  // namespace
}  // namespace cogddn
