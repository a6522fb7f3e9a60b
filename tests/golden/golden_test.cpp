// Behaviour pinned by golden files made before the step-loop redesign (tests/golden/README.md):
// an evaluation's results byte for byte, and one run's records through `cogddn run` and
// through a core::Session, which must take the same steps.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/loop/step_record.h"
#include "core/session/session.h"
#include "sim/env/run_factory.h"
#include "tests/child_process.h"

namespace cogddn {
namespace {

namespace fs = std::filesystem;

const std::string kGolden = std::string(COGDDN_SOURCE_DIR) + "/tests/golden/";

// A fresh, empty scratch folder for one test.
std::string scratch(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("cogddn-golden-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

// A trace line without what depends on the machine (timings, latencies).
core::Json without_timings(core::Json record) {
  record.erase("timings_ms");
  if (record.contains("thought") && record["thought"].contains("exchanges"))
    for (core::Json& e : record["thought"]["exchanges"]) e.erase("latency_ms");
  return record;
}

std::vector<core::Json> read_lines(const std::string& path) {
  std::vector<core::Json> out;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) out.push_back(without_timings(core::Json::parse(line)));
  return out;
}

void expect_same_records(const std::vector<core::Json>& got, const std::vector<core::Json>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (size_t i = 0; i < want.size(); ++i)
    ASSERT_EQ(got[i], want[i]) << "record " << i << " differs";
}

TEST(Golden, EvaluationReproducesItsResultsByteForByte) {
  const std::string out = scratch("eval") + "/eval";
  const int rc =
      test::run_to_end({COGDDN_EXE, "eval", "--perception", "noisy", "--seed", "5", "--episodes",
                        "3", "--reflection-rounds", "2", "--jobs", "1", "--primitives",
                        "--solvable-only", "--hidden-objects", "none", "--quiet", "--out", out},
                       out + ".log");
  ASSERT_EQ(rc, 0) << test::read_file_text(out + ".log");
  // The houses are version 1's byte for byte; only their references now say so.
  std::string got = test::read_file_text(out + "/results.jsonl");
  for (size_t at; (at = got.find(":nohidden\"")) != std::string::npos;) got.erase(at, 9);
  const std::string want = test::read_file_text(kGolden + "eval_noisy_seed5_results.jsonl");
  ASSERT_FALSE(want.empty());
  EXPECT_TRUE(got == want)
      << "results.jsonl differs from tests/golden/eval_noisy_seed5_results.jsonl";
}

TEST(Golden, CliRunReproducesItsTrace) {
  const std::string out = scratch("run") + "/run";
  const int rc = test::run_to_end(
      {COGDDN_EXE, "run", "--seed", "7", "--demand", "I am thirsty", "--perception", "noisy",
       "--primitives", "--hidden-objects", "none", "--quiet", "--max-steps", "40", "--out", out},
      out + ".log");
  ASSERT_EQ(rc, 0) << test::read_file_text(out + ".log");
  expect_same_records(read_lines(out + "/trace.jsonl"),
                      read_lines(kGolden + "run_noisy_seed7_trace.jsonl"));
}

TEST(Golden, SessionTakesTheSameStepsAsTheCliRun) {
  sim::RunFactorySpec fspec;
  fspec.mesh_models = false;
  auto factory = sim::RunFactory::create(fspec);
  ASSERT_TRUE(factory.ok()) << factory.error().message();
  sim::RunRequest req;
  req.house = "gen:7:nohidden";
  req.demand = "I am thirsty";
  req.max_steps = 40;
  req.seed = 7;
  req.agent.perception.mode = core::PerceptionSpec::Mode::Noisy;
  auto prepared = (*factory)->prepare(req, sim::KbBinding::none());
  ASSERT_TRUE(prepared.ok()) << prepared.error().message();
  core::Session session(std::move(prepared->parts));
  const core::CommandResult r = session.execute(core::Command::run());
  ASSERT_TRUE(r.ok()) << r.message;
  ASSERT_EQ(session.status().state, core::RunState::Finished);
  std::vector<core::Json> got;
  // The session's last record is the final observation, which no decision follows.
  for (const core::StepRecord& rec : session.records(0, session.record_count() - 1))
    got.push_back(without_timings(core::step_record_to_json(rec)));
  expect_same_records(got, read_lines(kGolden + "run_noisy_seed7_trace.jsonl"));
}

}  // namespace
}  // namespace cogddn
