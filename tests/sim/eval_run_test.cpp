// Whole evaluations (sim/eval/evaluation.h, merge.h): results do not depend on the number
// of workers (with reflection rounds too), shards merge into the single run, an episodes
// file reproduces the episodes, a resume continues an interrupted run exactly, and the
// Random agent lands where DDN's Random row does. Small two-room houses, primitives only.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/kb/entry_json.h"
#include "core/kb/snapshot.h"
#include "core/kb/store.h"
#include "sim/eval/eval_kb.h"
#include "sim/eval/evaluation.h"
#include "sim/eval/merge.h"

namespace cogddn::sim {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("cogddn_eval_run_" + name);
  fs::remove_all(dir);
  return dir;
}

EvalConfig small_config(const fs::path& out, int jobs) {
  EvalConfig c;
  c.seen_scenes = "gen:0-5:2";
  c.unseen_scenes = "gen:100000-100005:2";
  c.cells = {"seen-seen", "unseen-unseen"};
  c.episodes_per_cell = 3;
  c.max_steps = 40;
  c.primitives = true;
  c.seed = 21;
  c.jobs = jobs;
  c.out_dir = out.string();
  return c;
}

core::Result<std::unique_ptr<Evaluation>> run_to_end(const EvalConfig& c) {
  auto e = Evaluation::start(c);
  if (!e) return e.error();
  (*e)->wait();
  const EvalProgress p = (*e)->progress();
  if (p.state != EvalState::Finished)
    return core::Error{c.out_dir, std::string(eval_state_name(p.state)) + ": " + p.error};
  return e;
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Everything an episode wrote to the knowledge base, by episode, independent of the order
// the log lines were appended in.
std::string logged_writes(const fs::path& dir) {
  auto writes = read_kb_writes((dir / "kb_writes.jsonl").string());
  EXPECT_TRUE(writes.ok());
  core::Json j = core::Json::object();
  for (const auto& [index, logged] : *writes) {
    core::Json entries = core::Json::array();
    for (const core::KbEntry& e : logged.entries) {
      core::Json entry = core::kb_entry_to_json(e);
      for (const char* clock : {"created_ms", "updated_ms"}) entry.erase(clock);
      entries.push_back(entry);
    }
    j[std::to_string(index)] = {{"round", logged.round}, {"entries", entries}};
  }
  return j.dump();
}

std::string kb_fingerprint(const fs::path& file) {
  core::KbOpenOptions options;
  options.create_if_missing = false;
  auto store = core::KbStore::open(file.string(), options);
  EXPECT_TRUE(store.ok()) << file;
  if (!store.ok()) return "";
  auto snap = core::KbSnapshot::load(**store);
  EXPECT_TRUE(snap.ok());
  return snap.ok() ? snap->fingerprint() + "/" + std::to_string(snap->size()) : "";
}

// The part of a summary that must not depend on how the work was spread.
core::Json metrics_of(const fs::path& dir) {
  auto s = core::read_json_file((dir / "summary.json").string());
  EXPECT_TRUE(s.ok()) << dir;
  if (!s.ok()) return {};
  return {{"cells", (*s)["cells"]},       {"overall", (*s)["overall"]},
          {"rounds", (*s)["rounds"]},     {"by_category", (*s)["by_category"]},
          {"protocol", (*s)["protocol"]}, {"rejected", (*s)["rejected_draws"]}};
}

TEST(EvalRun, TwoWorkersGiveTheResultsOfOneAlsoOverReflectionRounds) {
  const fs::path one = scratch("jobs1"), two = scratch("jobs2");
  EvalConfig c1 = small_config(one, 1), c2 = small_config(two, 2);
  c1.reflection_rounds = c2.reflection_rounds = 2;
  auto a = run_to_end(c1);
  ASSERT_TRUE(a.ok()) << a.error().message();
  auto b = run_to_end(c2);
  ASSERT_TRUE(b.ok()) << b.error().message();
  ASSERT_EQ((*a)->results().size(), 12u);
  EXPECT_EQ(read_text(one / "results.jsonl"), read_text(two / "results.jsonl"));
  EXPECT_EQ(metrics_of(one), metrics_of(two));
  EXPECT_EQ(logged_writes(one), logged_writes(two));
  EXPECT_EQ(kb_fingerprint(one / "kb.sqlite"), kb_fingerprint(two / "kb.sqlite"));
  EXPECT_TRUE(fs::exists(one / "reflection.png"));

  // Round 2 read what round 1 wrote, and each result counts the entries its episode logged.
  auto writes = read_kb_writes((one / "kb_writes.jsonl").string());
  ASSERT_TRUE(writes.ok());
  long round1_entries = 0, logged_total = 0, counted_total = 0;
  for (const core::EpisodeResult& r : (*a)->results()) {
    const size_t logged = writes->at(r.episode.index).entries.size();
    EXPECT_EQ(size_t(r.kb_written), logged) << r.episode.spec.id;
    if (r.episode.round == 1) round1_entries += long(logged);
    logged_total += long(logged);
    counted_total += r.kb_written;
  }
  EXPECT_GT(logged_total, 0);  // else the counts above check nothing
  EXPECT_EQ(counted_total, logged_total);
  const core::Json summary = (*a)->summary_json();
  // What the episodes were, per cell: shares, distances, NSR by distance, categories.
  for (const char* cell : {"seen-seen", "unseen-unseen"}) {
    SCOPED_TRACE(cell);
    const core::Json& p = summary["protocol"]["cells"][cell];
    EXPECT_EQ(p["episodes"], 6);  // 3 per round
    const double solvable = p["solvable_share"], in_view = p["start_satisfied_share"];
    EXPECT_GE(solvable, 0);
    EXPECT_LE(solvable, 1);
    EXPECT_LE(in_view, solvable);
    long binned = p["geodesic_m"]["unreachable"];
    for (const core::Json& bin : p["geodesic_m"]["histogram"])
      binned += bin["episodes"].get<long>();
    EXPECT_EQ(binned, 6);
    EXPECT_LE(p["geodesic_m"]["median"].get<double>(), p["geodesic_m"]["p90"].get<double>());
    EXPECT_FALSE(p["by_category"].empty());
  }
  EXPECT_EQ(summary["modality"], "depth + detections");
  EXPECT_NE(read_text(one / "summary.md").find("## Episodes"), std::string::npos);
  ASSERT_EQ(summary["kb"]["rounds"].size(), 2u);
  EXPECT_EQ(summary["kb"]["rounds"][0]["entries"], 0);
  EXPECT_EQ(summary["kb"]["rounds"][1]["entries"], round1_entries);
  fs::remove_all(one);
  fs::remove_all(two);
}

TEST(EvalRun, ShardsMergeIntoTheSingleRun) {
  const fs::path whole = scratch("whole"), s0 = scratch("shard0"), s1 = scratch("shard1"),
                 merged = scratch("merged");
  auto single = run_to_end(small_config(whole, 1));
  ASSERT_TRUE(single.ok()) << single.error().message();
  std::vector<std::string> files;
  size_t shard_results = 0;
  for (int i = 0; i < 2; ++i) {
    EvalConfig c = small_config(i ? s1 : s0, 1);
    c.shard_index = i;
    c.shard_count = 2;
    auto shard = run_to_end(c);
    ASSERT_TRUE(shard.ok()) << shard.error().message();
    for (const core::EpisodeResult& r : (*shard)->results()) EXPECT_EQ(r.episode.index % 2, i);
    shard_results += (*shard)->results().size();
    files.push_back(((i ? s1 : s0) / "results.jsonl").string());
  }
  EXPECT_EQ(shard_results, 6u);
  auto out = merge_shards({files, merged.string(), (merged / "kb.sqlite").string()});
  ASSERT_TRUE(out.ok()) << out.error().message();
  EXPECT_TRUE(out->complete);
  EXPECT_EQ(out->shards, 2u);
  EXPECT_EQ(read_text(merged / "results.jsonl"), read_text(whole / "results.jsonl"));
  EXPECT_EQ(metrics_of(merged), metrics_of(whole));
  EXPECT_EQ(kb_fingerprint(merged / "kb.sqlite"), kb_fingerprint(whole / "kb.sqlite"));
  auto summary = core::read_json_file((merged / "summary.json").string());
  ASSERT_TRUE(summary.ok());
  EXPECT_EQ((*summary)["kb"]["file"], (merged / "kb.sqlite").string());
  EXPECT_EQ((*summary)["kb"]["entries_after"], (*single)->summary_json()["kb"]["entries_after"]);

  // One shard alone is reported as partial; shards of different settings do not merge.
  auto partial = merge_shards({{files[0]}, (merged / "partial").string(), ""});
  ASSERT_TRUE(partial.ok()) << partial.error().message();
  EXPECT_FALSE(partial->complete);
  EXPECT_EQ(partial->summary.state, EvalState::Partial);
  auto mixed = merge_shards(
      {{files[0], (whole / "results.jsonl").string()}, (merged / "mixed").string(), ""});
  ASSERT_FALSE(mixed.ok());
  EXPECT_NE(mixed.error().message().find("other settings"), std::string::npos)
      << mixed.error().message();
  for (const fs::path& p : {whole, s0, s1, merged}) fs::remove_all(p);
}

TEST(EvalRun, AnEpisodesFileRunsExactlyThoseEpisodesForAnotherAgent) {
  const fs::path first = scratch("paired_a"), second = scratch("paired_b");
  EvalConfig a = small_config(first, 1);
  a.episodes_out = (first.string() + "_episodes.json");
  a.agent.agent = "oracle";
  ASSERT_TRUE(run_to_end(a).ok());
  EvalConfig b = small_config(second, 1);
  b.episodes_file = a.episodes_out;
  b.seed = 999;  // ignored: the file decides
  b.seen_scenes = b.unseen_scenes = "gen:7";
  b.agent.agent = "random";
  auto run_b = run_to_end(b);
  ASSERT_TRUE(run_b.ok()) << run_b.error().message();
  auto episodes_a = core::read_episode_set(a.episodes_out);
  ASSERT_TRUE(episodes_a.ok());
  const std::vector<core::EvalEpisode> episodes_b = (*run_b)->episodes();
  ASSERT_EQ(episodes_b.size(), episodes_a->episodes.size());
  for (size_t i = 0; i < episodes_b.size(); ++i)
    EXPECT_EQ(core::eval_episode_to_json(episodes_b[i]),
              core::eval_episode_to_json(episodes_a->episodes[i]));
  for (const core::EpisodeResult& r : (*run_b)->results())
    EXPECT_EQ(r.memory_mode, "none");  // the random agent ran
  fs::remove(a.episodes_out);
  fs::remove_all(first);
  fs::remove_all(second);
}

TEST(EvalRun, ResumeContinuesAnInterruptedRunExactly) {
  const fs::path whole = scratch("resume_whole"), cut = scratch("resume_cut");
  ASSERT_TRUE(run_to_end(small_config(whole, 1)).ok());
  ASSERT_TRUE(run_to_end(small_config(cut, 1)).ok());
  // As a run killed after two episodes leaves it: two results, the third cut mid-line.
  std::istringstream lines(read_text(cut / "results.jsonl"));
  std::string l1, l2, l3;
  std::getline(lines, l1);
  std::getline(lines, l2);
  std::getline(lines, l3);
  {
    std::ofstream out(cut / "results.jsonl", std::ios::trunc);
    out << l1 << "\n" << l2 << "\n" << l3.substr(0, l3.size() / 2);
  }
  fs::remove(cut / "summary.json");

  EvalConfig again = small_config(cut, 2);  // the worker count may change on resume
  auto refused = Evaluation::start(again);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message().find("--resume"), std::string::npos)
      << refused.error().message();
  again.resume = true;
  again.seed = 22;
  refused = Evaluation::start(again);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message().find("\"seed\" differs"), std::string::npos)
      << refused.error().message();
  again.seed = 21;
  auto resumed = Evaluation::start(again);
  ASSERT_TRUE(resumed.ok()) << resumed.error().message();
  (*resumed)->wait();
  EXPECT_EQ((*resumed)->progress().state, EvalState::Finished) << (*resumed)->progress().error;
  EXPECT_EQ(read_text(cut / "results.jsonl"), read_text(whole / "results.jsonl"));
  EXPECT_EQ(metrics_of(cut), metrics_of(whole));
  fs::remove_all(whole);
  fs::remove_all(cut);
}

TEST(EvalRun, RandomAgentSucceedsRarelyAsDdnsRandomRow) {
  // 200 episodes, 50 per cell; the paper reports 4 to 5 % for Random.
  const fs::path out = scratch("random");
  EvalConfig c;
  c.seen_scenes = "gen:0-39";
  c.unseen_scenes = "gen:100000-100039";
  c.episodes_per_cell = 50;
  c.primitives = true;
  c.jobs = 2;
  c.out_dir = out.string();
  c.agent.agent = "random";
  auto e = run_to_end(c);
  ASSERT_TRUE(e.ok()) << e.error().message();
  const core::EvalMetrics m = core::aggregate((*e)->results());
  EXPECT_EQ(m.overall.episodes, 200);
  EXPECT_EQ(m.cells.size(), 4u);
  EXPECT_GE(m.overall.nsr.value, 0.01);
  EXPECT_LE(m.overall.nsr.value, 0.10);
  EXPECT_LE(m.overall.ssr.value, m.overall.nsr.value);
  EXPECT_LE(m.overall.spl.value, m.overall.nsr.value);
  fs::remove_all(out);
}

TEST(EvalRun, BadConfigurationsSayWhatIsWrong) {
  EvalConfig c = small_config(scratch("bad"), 1);
  c.reflection_rounds = 2;
  c.shard_count = 2;
  auto e = Evaluation::start(c);
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.error().message().find("cannot be sharded"), std::string::npos)
      << e.error().message();
  c = small_config(scratch("bad"), 1);
  c.cells = {"seen-sideways"};
  e = Evaluation::start(c);
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.error().message().find("cells[0]"), std::string::npos) << e.error().message();
  c = small_config(scratch("bad"), 1);
  c.unseen_instructions = "/no/such/instructions.json";
  e = Evaluation::start(c);
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.error().message().find("unseen instructions"), std::string::npos)
      << e.error().message();
  c = small_config(scratch("bad"), 1);
  c.episodes_file = "/no/such/episodes.json";
  e = Evaluation::start(c);
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.error().message().find("/no/such/episodes.json"), std::string::npos)
      << e.error().message();
  fs::remove_all(scratch("bad"));
}

}  // namespace
}  // namespace cogddn::sim
