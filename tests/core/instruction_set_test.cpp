// Loading instruction -> categories files: both shapes, parts, and errors that name the
// file and the entry.
#include "core/match/instruction_set.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tests/test_paths.h"

namespace cogddn::core {
namespace {

class InstructionSetFiles : public ::testing::Test {
 protected:
  std::string write(const std::string& name, const std::string& text) {
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / "cogddn_instruction_set_test";
    std::filesystem::create_directories(dir);
    const std::string path = (dir / name).string();
    std::ofstream(path) << text;
    return path;
  }
  const CategoryTable& table() { return CategoryTable::builtin(); }
};

TEST_F(InstructionSetFiles, LoadsDdnFormat) {
  const std::string path =
      write("ddn.json", R"({"I want juice.": ["Cup", "Bottle"], "Light please.": ["FloorLamp"]})");
  auto set = InstructionSet::load(path, table());
  ASSERT_TRUE(set.ok()) << set.error().message();
  ASSERT_EQ(set->size(), 2u);
  EXPECT_EQ(set->source(), path);
  EXPECT_EQ(set->items()[0].text, "I want juice.");
  EXPECT_EQ(set->items()[0].categories, (std::vector<std::string>{"Cup", "Bottle"}));
}

TEST_F(InstructionSetFiles, RepeatedCategoryInOneEntryCountsOnce) {
  const std::string path = write("repeat.json", R"({"I want juice.": ["Cup", "Cup", "Bottle"]})");
  auto set = InstructionSet::load(path, table());
  ASSERT_TRUE(set.ok()) << set.error().message();
  EXPECT_EQ(set->items()[0].categories, (std::vector<std::string>{"Cup", "Bottle"}));
}

TEST_F(InstructionSetFiles, DemandSetPartsAreChosenBySuffix) {
  const std::string path = write("demands.json", R"({"version": 1,
      "seen": {"I am parched.": ["Cup"], "It is dark.": ["FloorLamp"]},
      "unseen": {"My feet are cold.": ["Boots"]}})");
  auto seen = InstructionSet::load(path + ":seen", table());
  auto unseen = InstructionSet::load(path + ":unseen", table());
  ASSERT_TRUE(seen.ok()) << seen.error().message();
  ASSERT_TRUE(unseen.ok()) << unseen.error().message();
  EXPECT_EQ(seen->size(), 2u);
  EXPECT_EQ(unseen->size(), 1u);
  EXPECT_EQ(unseen->source(), path + ":unseen");
  EXPECT_EQ(unseen->items()[0].categories, std::vector<std::string>{"Boots"});
}

TEST_F(InstructionSetFiles, DemandSetWithoutPartIsAnError) {
  const std::string path =
      write("demands_nopart.json", R"({"version": 1, "seen": {"I am parched.": ["Cup"]}})");
  auto set = InstructionSet::load(path, table());
  ASSERT_FALSE(set.ok());
  EXPECT_NE(set.error().message().find(path), std::string::npos);
  EXPECT_NE(set.error().message().find(":seen"), std::string::npos);
}

TEST_F(InstructionSetFiles, UnknownCategoryNamesFileAndEntry) {
  const std::string path = write("bad_category.json", R"({"I want juice.": ["Cup", "Juicer"]})");
  auto set = InstructionSet::load(path, table());
  ASSERT_FALSE(set.ok());
  const std::string msg = set.error().message();
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_NE(msg.find("[\"I want juice.\"][1]"), std::string::npos) << msg;
  EXPECT_NE(msg.find("unknown category \"Juicer\""), std::string::npos) << msg;
}

TEST_F(InstructionSetFiles, ErrorInAPartNamesThePart) {
  const std::string path = write(
      "bad_part.json", R"({"version": 1, "seen": {"ok": ["Cup"]}, "unseen": {"Cold feet.": []}})");
  auto set = InstructionSet::load(path + ":unseen", table());
  ASSERT_FALSE(set.ok());
  const std::string msg = set.error().message();
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_NE(msg.find("unseen[\"Cold feet.\"]"), std::string::npos) << msg;
  EXPECT_NE(msg.find("lists no category"), std::string::npos) << msg;
}

TEST_F(InstructionSetFiles, NonListEntryIsAnError) {
  const std::string path = write("not_list.json", R"({"I want juice.": "Cup"})");
  auto set = InstructionSet::load(path, table());
  ASSERT_FALSE(set.ok());
  EXPECT_NE(set.error().message().find("[\"I want juice.\"]"), std::string::npos);
}

TEST_F(InstructionSetFiles, SyntaxErrorAndMissingFileNameTheFile) {
  const std::string broken = write("broken.json", R"({"I want juice.": ["Cup")");
  auto a = InstructionSet::load(broken, table());
  ASSERT_FALSE(a.ok());
  EXPECT_NE(a.error().message().find(broken), std::string::npos);
  auto b = InstructionSet::load("/nonexistent/instructions.json", table());
  ASSERT_FALSE(b.ok());
  EXPECT_NE(b.error().message().find("/nonexistent/instructions.json"), std::string::npos);
}

TEST_F(InstructionSetFiles, DdnFileHasNoParts) {
  COGDDN_NEEDS_SHARED_DATA();
  auto set =
      InstructionSet::load(test::shared_data("ddn/instruction_val_check.json:seen"), table());
  ASSERT_FALSE(set.ok());
  EXPECT_NE(set.error().message().find("no part"), std::string::npos);
}

TEST(InstructionSet, ReadsTheDdnSplits) {
  COGDDN_NEEDS_SHARED_DATA();
  auto train = InstructionSet::load(test::shared_data("ddn/instruction_train_check.json"),
                                    CategoryTable::builtin());
  auto val = InstructionSet::load(test::shared_data("ddn/instruction_val_check.json"),
                                  CategoryTable::builtin());
  ASSERT_TRUE(train.ok()) << train.error().message();
  ASSERT_TRUE(val.ok()) << val.error().message();
  EXPECT_EQ(train->size(), 1692u);
  EXPECT_EQ(val->size(), 241u);
}

TEST(InstructionSet, SplitsPartSuffix) {
  EXPECT_EQ(split_part_spec("a/b.json:seen"),
            std::make_pair(std::string("a/b.json"), std::optional<std::string>("seen")));
  EXPECT_EQ(split_part_spec("a/b.json:unseen").second, std::optional<std::string>("unseen"));
  EXPECT_EQ(split_part_spec("a/b.json").second, std::nullopt);
  EXPECT_EQ(split_part_spec("c:/b.json").first, "c:/b.json");
}

}  // namespace
}  // namespace cogddn::core
