// The real `cogddn` as a new user meets it: unknown words, contradictory or malformed flags,
// --quiet, and runs that cannot be made (which must leave no folder behind).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/common/json_view.h"

#include "tests/child_process.h"
#include "tests/test_paths.h"

namespace cogddn {
namespace {

namespace fs = std::filesystem;

struct Outcome {
  int code = 0;
  std::string output;  // stdout and stderr
};

Outcome run(std::vector<std::string> args) {
  static int n = 0;
  const std::string log = (fs::temp_directory_path() / ("cogddn-cli-" + std::to_string(::getpid()) +
                                                        "-" + std::to_string(n++) + ".log"))
                              .string();
  args.insert(args.begin(), COGDDN_EXE);
  Outcome o;
  o.code = test::run_to_end(args, log);
  o.output = test::read_file_text(log);
  fs::remove(log);
  return o;
}

// A fresh folder for a run's --out that does not exist yet.
std::string fresh_out(const std::string& name) {
  const fs::path p =
      fs::temp_directory_path() / ("cogddn-cli-out-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(p);
  return p.string();
}

void expect_refused(const Outcome& o, const std::string& says) {
  EXPECT_NE(o.code, 0) << o.output;
  EXPECT_NE(o.output.find(says), std::string::npos) << "expected \"" << says << "\" in:\n"
                                                    << o.output;
}

TEST(Cli, AnUnknownOptionOrCommandIsNamedAndTheCommandsListed) {
  const Outcome option = run({"--bogus"});
  expect_refused(option, "unknown option \"--bogus\"");
  EXPECT_NE(option.output.find("run"), std::string::npos);
  const Outcome command = run({"frobnicate"});
  expect_refused(command, "unknown command \"frobnicate\"");
  EXPECT_NE(command.output.find("house, match, kb, run, serve, eval, report"), std::string::npos)
      << command.output;
  expect_refused(run({}), "give a command: house, match");
}

TEST(Cli, RunRefusesANegativeSeed) {
  expect_refused(run({"run", "--seed", "-3", "--demand", "I am thirsty"}), "--seed");
}

TEST(Cli, RunRefusesASeedAndAHouseTogether) {
  expect_refused(run({"run", "--seed", "1", "--house", "gen:2", "--demand", "I am thirsty"}),
                 "excludes");
}

TEST(Cli, RunRefusesAStartWithTheWrongNumberOfValues) {
  expect_refused(run({"run", "--start", "1,2,3,4,5", "--demand", "I am thirsty"}),
                 "--start: expected x,z or x,z,yaw,horizon, got 5 values");
  expect_refused(run({"run", "--start", "1,2,3", "--demand", "I am thirsty"}), "got 3 values");
  expect_refused(run({"run", "--start", "1,north", "--demand", "I am thirsty"}),
                 "\"north\" is not a number");
}

TEST(Cli, QuietPrintsOnlyTheOutcome) {
  const std::string out = fresh_out("quiet");
  const Outcome o = run({"run", "--seed", "3", "--demand", "I am thirsty", "--primitives",
                         "--max-steps", "3", "--quiet", "--out", out});
  ASSERT_EQ(o.code, 0) << o.output;
  EXPECT_EQ(o.output.find("agent {"), std::string::npos) << o.output;
  EXPECT_EQ(o.output.find("house gen:3"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("after 3 steps"), std::string::npos) << o.output;
  fs::remove_all(out);
}

TEST(Cli, ARunThatCannotBeMadeLeavesNoFolder) {
  const std::string out = fresh_out("failed");
  expect_refused(run({"run", "--seed", "3", "--demand", "I am thirsty", "--primitives", "--start",
                      "-50,-50", "--out", out}),
                 "start");
  EXPECT_FALSE(fs::exists(out)) << out << " was left behind";
  expect_refused(run({"run", "--seed", "3", "--demand", "I am thirsty", "--primitives", "--goals",
                      "Unicorn", "--out", out}),
                 "Unicorn");
  EXPECT_FALSE(fs::exists(out)) << out << " was left behind";
}

TEST(Cli, ADemandNothingSatisfiesIsRefusedUnlessGoalsAreGiven) {
  const std::string out = fresh_out("horse");
  expect_refused(run({"run", "--seed", "3", "--demand", "I want to ride a horse", "--primitives",
                      "--out", out}),
                 "nothing in the category table satisfies");
  EXPECT_FALSE(fs::exists(out));
  const Outcome with_goals =
      run({"run", "--seed", "3", "--demand", "I want to ride a horse", "--goals", "Television",
           "--primitives", "--max-steps", "2", "--quiet", "--out", out});
  EXPECT_EQ(with_goals.code, 0) << with_goals.output;
  fs::remove_all(out);
}

TEST(LearnedPerception, RunsAnEpisodeFromRgbAloneWithTheShippedModel) {
  const std::string out = fresh_out("learned");
  const Outcome o = run({"run", "--seed", "7", "--demand", "I am thirsty", "--perception",
                         "learned", "--max-steps", "8", "--quiet", "--out", out});
  ASSERT_EQ(o.code, 0) << o.output;
  // The shipped model was trained on this build's houses and category table: no warning.
  EXPECT_EQ(o.output.find("warning"), std::string::npos) << o.output;
  const std::string trace = test::read_file_text(out + "/trace.jsonl");
  EXPECT_NE(trace.find("\"modality\":\"RGB (learned detector)\""), std::string::npos);
  EXPECT_NE(trace.find("\"score\":"), std::string::npos) << "no scored detection in 8 steps";
  fs::remove_all(out);
}

TEST(LearnedPerception, TheFingerprintCheckComparesTheHousesTheRunUses) {
  // Without hidden objects the run's houses are generator version 1's, which the shipped
  // model was not trained on: the warning says so (and only then, per the test above).
  const std::string out = fresh_out("learned-v1");
  const Outcome o =
      run({"run", "--seed", "7", "--demand", "I am thirsty", "--perception", "learned",
           "--hidden-objects", "none", "--max-steps", "2", "--quiet", "--out", out});
  ASSERT_EQ(o.code, 0) << o.output;
  EXPECT_NE(o.output.find("generator version: trained on houses of version"), std::string::npos)
      << o.output;
  fs::remove_all(out);
}

TEST(LearnedPerception, AKbBuildWithTheLearnedDetectorTagsItsEntriesWithTheModality) {
  const std::string dir = fresh_out("learned-kb");
  fs::create_directories(dir);
  const std::string kb = dir + "/kb.sqlite";
  const Outcome built = run({"kb", "build", "--kb", kb, "--episodes", "3", "--scenes", "0-9",
                             "--perception", "learned", "--modality", "rgb", "--no-frames"});
  ASSERT_EQ(built.code, 0) << built.output;
  const Outcome listed = run({"kb", "list", "--kb", kb, "--json"});
  ASSERT_EQ(listed.code, 0) << listed.output;
  EXPECT_NE(listed.output.find("\"perception\": \"RGB\""), std::string::npos) << listed.output;
  EXPECT_EQ(listed.output.find("exact ids"), std::string::npos) << listed.output;
  expect_refused(run({"kb", "build", "--kb", kb, "--episodes", "1", "--modality", "rgbd"}),
                 "--perception learned only");
  fs::remove_all(dir);
}

// perception eval takes scenes as cogddn eval does: here a folder of real ProcTHOR houses.
TEST(PerceptionEval, MeasuresOnAFolderOfProcthorHouses) {
  COGDDN_NEEDS_SHARED_DATA();
  const std::string out = fresh_out("perception-eval-real");
  const std::string houses = test::shared_data("procthor/houses/zhiyuan-gao_procthor/houses_20");
  const Outcome o = run({"perception", "eval", "--scenes", houses, "--asset-db",
                         test::shared_data("procthor/databases/asset-database.json"), "--frames",
                         "40", "--modes", "oracle", "--out", out});
  ASSERT_EQ(o.code, 0) << o.output;
  auto j = core::read_json_file(out + "/perception_eval.json");
  ASSERT_TRUE(j.ok()) << j.error().message();
  EXPECT_EQ((*j)["frames"], 40);
  EXPECT_EQ((*j)["scenes"], houses);
  EXPECT_GE((*j)["houses"].get<int>(), 1);
  EXPECT_DOUBLE_EQ((*j)["mean_ap50"].get<double>(), 1.0);  // oracle: every box exact
  expect_refused(run({"perception", "eval", "--scenes", out + "/nowhere", "--out", out + "/x"}),
                 "nowhere");
  fs::remove_all(out);
}

TEST(LearnedPerception, AFolderThatHoldsNoModelIsRefusedNamingWhatIsWrong) {
  const std::string dir = fresh_out("bad-model");
  expect_refused(run({"run", "--seed", "7", "--demand", "I am thirsty", "--perception", "learned",
                      "--detector", dir}),
                 "is not a folder");
  fs::create_directories(dir);
  for (const char* file : {"model.cfg", "model_card.json"})
    fs::copy_file(fs::path(COGDDN_ASSETS_DIR) / "perception/detector" / file, fs::path(dir) / file);
  {
    // Half the shipped weights: the file ends inside a layer.
    const std::string weights =
        test::read_file_text(std::string(COGDDN_ASSETS_DIR) + "/perception/detector/model.weights");
    std::ofstream(fs::path(dir) / "model.weights", std::ios::binary)
        << weights.substr(0, weights.size() / 2);
  }
  expect_refused(run({"run", "--seed", "7", "--demand", "I am thirsty", "--perception", "learned",
                      "--detector", dir}),
                 "ends inside layer");
  expect_refused(run({"run", "--seed", "7", "--demand", "I am thirsty", "--modality", "rgb"}),
                 "--perception learned only");
  fs::remove_all(dir);
}

TEST(LearnedPerception, AModelTrainedOnOtherHousesRunsWithAWarningThatSaysWhatDiffers) {
  const std::string dir = fresh_out("other-houses");
  fs::create_directories(dir);
  const fs::path shipped = fs::path(COGDDN_ASSETS_DIR) / "perception/detector";
  for (const char* file : {"model.cfg", "model.weights"})
    fs::copy_file(shipped / file, fs::path(dir) / file);
  auto card = core::read_json_file((shipped / "model_card.json").string());
  ASSERT_TRUE(card.ok()) << card.error().message();
  (*card)["fingerprints"]["generator_version"] = 1;
  std::ofstream(fs::path(dir) / "model_card.json") << card->dump();
  const Outcome o =
      run({"run", "--seed", "7", "--demand", "I am thirsty", "--perception", "learned",
           "--detector", dir, "--max-steps", "2", "--quiet", "--out", dir + "/run"});
  ASSERT_EQ(o.code, 0) << o.output;
  EXPECT_NE(o.output.find("warning: the detector in " + dir), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("trained on houses of version 1, running version 2"), std::string::npos)
      << o.output;
  fs::remove_all(dir);
}

// The committed check set: 200 frames of ten unseen houses rendered from the seed, on which
// the shipped weights must score what their model card says (within 0.02).
TEST(LearnedPerception, TheShippedWeightsScoreTheirModelCardsFigureOnTheCheckSet) {
  auto card =
      core::read_json_file(std::string(COGDDN_ASSETS_DIR) + "/perception/detector/model_card.json");
  ASSERT_TRUE(card.ok()) << card.error().message();
  const core::Json& check = (*card)["quality"]["check_set"];
  const std::string out = fresh_out("check-set");
  std::vector<std::string> args = {"perception", "eval", "--modes", "learned", "--out", out};
  for (const core::Json& a : check["args"]) args.push_back(a.get<std::string>());
  const Outcome o = run(args);
  ASSERT_EQ(o.code, 0) << o.output;
  auto figures = core::read_json_file(out + "/perception_eval.json");
  ASSERT_TRUE(figures.ok()) << figures.error().message();
  EXPECT_EQ((*figures)["frames"].get<int>(), check["frames"].get<int>());
  EXPECT_NEAR((*figures)["mean_ap50"].get<double>(), check["mean_ap50"].get<double>(), 0.02);
  fs::remove_all(out);
}

}  // namespace
}  // namespace cogddn
