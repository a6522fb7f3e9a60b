// The real `cogddn` as a new user meets it: unknown words, contradictory or malformed flags,
// --quiet, and runs that cannot be made (which must leave no folder behind).
#include <gtest/gtest.h>

#include <filesystem>

#include "tests/child_process.h"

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
  const std::string out = fresh_out("moon");
  expect_refused(run({"run", "--seed", "3", "--demand", "I want to fly to the moon", "--primitives",
                      "--out", out}),
                 "nothing in the category table satisfies");
  EXPECT_FALSE(fs::exists(out));
  const Outcome with_goals =
      run({"run", "--seed", "3", "--demand", "I want to fly to the moon", "--goals", "Television",
           "--primitives", "--max-steps", "2", "--quiet", "--out", out});
  EXPECT_EQ(with_goals.code, 0) << with_goals.output;
  fs::remove_all(out);
}

}  // namespace
}  // namespace cogddn
