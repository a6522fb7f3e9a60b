// `cogddn eval` killed with SIGKILL in the middle of an evaluation: every episode result and
// knowledge-base write it had finished is still on disk, and `--resume` ends with the same
// summary, results and knowledge base as a run that was never interrupted, also after a
// kill that cut a line in half and a second kill during the resume.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "core/common/json_view.h"
#include "core/kb/entry_json.h"
#include "core/kb/store.h"
#include "tests/child_process.h"
#include "tests/web/web_test_support.h"

namespace cogddn::test {
namespace {

using core::Json;
using web::test::TempDir;

// Small enough for the default suite, long enough (several seconds) to be killed mid-way.
std::vector<std::string> eval_argv(const std::string& out, bool resume = false) {
  std::vector<std::string> a = {COGDDN_EXE,     "eval",    "--cells",     "unseen-unseen",
                                "--episodes",   "6",       "--max-steps", "30",
                                "--seed",       "11",      "--jobs",      "1",
                                "--primitives", "--quiet", "--out",       out};
  if (resume) a.push_back("--resume");
  return a;
}

std::vector<std::string> lines_of(const std::string& path) {
  std::vector<std::string> out;
  std::istringstream in(read_file_text(path));
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// Lines ending in a newline: what a reader may rely on.
std::vector<std::string> whole_lines(const std::string& path) {
  const std::string text = read_file_text(path);
  std::vector<std::string> out = lines_of(path);
  if (!text.empty() && text.back() != '\n') out.pop_back();
  return out;
}

// The summary without what legitimately differs between two runs of the same evaluation
// (wall-clock timing, the output folder, the resume switch).
Json comparable_summary(const std::string& dir) {
  Json s = Json::parse(read_file_text(dir + "/summary.json"));
  s.erase("timing");
  s.erase("provenance");
  if (s.contains("kb")) s["kb"].erase("file");
  return s;
}

// results.jsonl by episode index, each line as JSON without its timings.
std::map<int64_t, Json> results_by_index(const std::string& dir) {
  std::map<int64_t, Json> out;
  for (const std::string& line : lines_of(dir + "/results.jsonl")) {
    Json r = Json::parse(line, nullptr, false);
    if (r.is_discarded()) continue;
    for (const char* timing : {"wall_ms", "episode_ms", "timing", "duration_ms"}) r.erase(timing);
    const int64_t index = r["episode"]["index"].get<int64_t>();
    EXPECT_EQ(out.count(index), 0u) << "episode " << index << " appears twice in " << dir;
    out[index] = r;
  }
  return out;
}

// The evaluation's own knowledge base, entries without store-assigned ids and times.
std::vector<Json> kb_entries(const std::string& dir) {
  auto kb = core::KbStore::open(dir + "/kb.sqlite");
  EXPECT_TRUE(kb.ok());
  if (!kb) return {};
  core::KbQuery q;
  q.limit = core::kMaxListLimit;
  auto page = (*kb)->list(q);
  EXPECT_TRUE(page.ok());
  std::vector<Json> out;
  for (const core::KbEntry& e : page->entries) {
    Json j = core::kb_entry_to_json(e);
    for (const char* k : {"id", "created_ms", "updated_ms", "frame_path"}) j.erase(k);
    out.push_back(j);
  }
  return out;
}

void expect_same_evaluation(const std::string& reference, const std::string& resumed) {
  EXPECT_EQ(comparable_summary(resumed), comparable_summary(reference));
  const auto a = results_by_index(reference), b = results_by_index(resumed);
  EXPECT_EQ(a.size(), 6u);
  EXPECT_EQ(b, a);
  const auto ka = kb_entries(reference), kb = kb_entries(resumed);
  EXPECT_FALSE(ka.empty())
      << "the reference wrote no knowledge-base entries: the test checks nothing";
  EXPECT_EQ(kb, ka);
}

// Kills the evaluation once `results.jsonl` holds at least `lines` whole lines; returns the
// whole lines it held just before the kill.
std::vector<std::string> kill_after_results(ChildProcess& p, const std::string& dir, size_t lines) {
  const std::string path = dir + "/results.jsonl";
  std::vector<std::string> seen;
  const bool ready = p.wait_until(
      [&] {
        seen = whole_lines(path);
        return seen.size() >= lines;
      },
      std::chrono::seconds(240));
  EXPECT_TRUE(ready) << "no results appeared: " << p.log();
  seen = whole_lines(path);
  EXPECT_TRUE(p.kill9()) << "the evaluation ended before it could be killed: " << p.log();
  return seen;
}

TEST(EvalCrash, KillNineLosesNoFinishedResultAndResumeEndsLikeAnUninterruptedRun) {
  TempDir tmp;
  const std::string reference = tmp / "reference", cut = tmp / "cut";
  ASSERT_EQ(run_to_end(eval_argv(reference), tmp / "reference.log"), 0)
      << read_file_text(tmp / "reference.log");

  ChildProcess p(eval_argv(cut), tmp / "cut.log");
  const std::vector<std::string> before = kill_after_results(p, cut, 2);
  ASSERT_GE(before.size(), 2u);

  // Every line finished before the kill is still there, whole and in place.
  const std::vector<std::string> after = lines_of(cut + "/results.jsonl");
  ASSERT_GE(after.size(), before.size());
  for (size_t i = 0; i < before.size(); ++i) EXPECT_EQ(after[i], before[i]) << "line " << i + 1;
  // Every finished episode's knowledge-base writes were logged before its result.
  std::map<int64_t, bool> logged;
  for (const std::string& line : whole_lines(cut + "/kb_writes.jsonl"))
    logged[Json::parse(line)["index"].get<int64_t>()] = true;
  for (const std::string& line : before) {
    const int64_t index = Json::parse(line)["episode"]["index"].get<int64_t>();
    EXPECT_TRUE(logged.count(index)) << "episode " << index << " has a result but no logged writes";
  }

  ASSERT_EQ(run_to_end(eval_argv(cut, true), tmp / "resume.log"), 0)
      << read_file_text(tmp / "resume.log");
  EXPECT_NE(read_file_text(tmp / "resume.log").find("6 episodes"), std::string::npos)
      << read_file_text(tmp / "resume.log");
  expect_same_evaluation(reference, cut);
}

// A kill can land between the write() calls of one long line. The resumed run appends after
// that fragment; killed again before it rewrites the file, the folder must still resume.
TEST(EvalCrash, ResumesAfterATornLastLineAndASecondKill) {
  TempDir tmp;
  const std::string reference = tmp / "reference", cut = tmp / "cut";
  ASSERT_EQ(run_to_end(eval_argv(reference), tmp / "reference.log"), 0)
      << read_file_text(tmp / "reference.log");

  {
    ChildProcess p(eval_argv(cut), tmp / "cut.log");
    kill_after_results(p, cut, 1);
  }
  // Cut both logs back to their first episode plus half of the second one's line, as a
  // kill inside a write() of the second episode leaves them.
  for (const char* log : {"/results.jsonl", "/kb_writes.jsonl"}) {
    const std::vector<std::string> whole = whole_lines(reference + log);
    ASSERT_GE(whole.size(), 2u) << log;
    const std::vector<std::string> kept = whole_lines(cut + log);
    ASSERT_GE(kept.size(), 1u) << log;
    ASSERT_EQ(kept[0], whole[0]) << log;
    std::ofstream out(cut + log, std::ios::binary | std::ios::trunc);
    out << kept[0] << "\n" << whole[1].substr(0, whole[1].size() / 2);
  }
  {
    ChildProcess p(eval_argv(cut, true), tmp / "resume1.log");
    const std::string path = cut + "/results.jsonl";
    const bool appended =
        p.wait_until([&] { return lines_of(path).size() >= 3; }, std::chrono::seconds(240));
    ASSERT_TRUE(appended) << p.log();
    ASSERT_TRUE(p.kill9()) << "the resumed evaluation ended before it could be killed: " << p.log();
  }
  ASSERT_EQ(run_to_end(eval_argv(cut, true), tmp / "resume2.log"), 0)
      << read_file_text(tmp / "resume2.log");
  expect_same_evaluation(reference, cut);
}

}  // namespace
}  // namespace cogddn::test
