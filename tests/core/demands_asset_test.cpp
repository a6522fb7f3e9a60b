// assets/demands.json: the project's own demand set. Coverage, split sizes, and that it is
// the team's own writing.
//
// Originality rule (strict): after the matcher's tokenisation (lower case, contractions
// expanded, punctuation dropped), an instruction of ours
//   1. is not equal to any DDN instruction (train or validation);
//   2. shares no word 4-gram with any DDN instruction when that 4-gram holds two or more
//      content words (words outside the matcher's stop-word list, and not "somewhere",
//      which the matcher keeps because it asks for a place): request frames such as
//      "i want to make" or "i need somewhere to" are common English, "to make a sandwich"
//      is borrowed text;
//   3. shares at most two word 4-grams of any kind with any single DDN instruction.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "core/common/json_view.h"
#include "core/match/instruction_set.h"
#include "core/match/text.h"
#include "tests/test_paths.h"

namespace cogddn::core {
namespace {

using Gram = std::vector<std::string>;

std::set<Gram> four_grams(const std::string& text) {
  const std::vector<std::string> w = tokenize(text);
  std::set<Gram> out;
  for (size_t i = 0; i + 4 <= w.size(); ++i)
    out.insert(Gram(w.begin() + long(i), w.begin() + long(i) + 4));
  return out;
}

std::string normalised(const std::string& text) {
  std::string out;
  for (const std::string& w : tokenize(text)) out += w + " ";
  return out;
}

InstructionSet load_part(const std::string& part) {
  auto set = InstructionSet::load(test::asset("demands.json:" + part), CategoryTable::builtin());
  EXPECT_TRUE(set.ok()) << set.error().message();
  return set.ok() ? *set : InstructionSet();
}

TEST(DemandsAsset, SplitSizes) {
  const InstructionSet seen = load_part("seen"), unseen = load_part("unseen");
  EXPECT_GE(seen.size() + unseen.size(), 400u);
  EXPECT_GE(seen.size(), 300u);
  EXPECT_GE(unseen.size(), 100u);
  std::set<std::string> seen_texts;
  for (const Instruction& ins : seen.items()) seen_texts.insert(normalised(ins.text));
  for (const Instruction& ins : unseen.items())
    EXPECT_FALSE(seen_texts.count(normalised(ins.text))) << "in both parts: " << ins.text;
}

TEST(DemandsAsset, EveryCategoryIsCoveredInBothParts) {
  for (const std::string part : {"seen", "unseen"}) {
    std::map<std::string, int> count;
    const InstructionSet set = load_part(part);
    for (const Instruction& ins : set.items())
      for (const std::string& c : ins.categories) count[c]++;
    for (const Category& c : CategoryTable::builtin().all())
      EXPECT_GT(count[c.name], 0) << c.name << " has no instruction in " << part;
  }
}

TEST(DemandsAsset, NoInstructionIsANearCopyOfADdnInstruction) {
  COGDDN_NEEDS_SHARED_DATA();
  std::vector<std::pair<std::string, std::set<Gram>>> ddn;
  std::set<std::string> ddn_texts;
  for (const char* file : {"ddn/instruction_train_check.json", "ddn/instruction_val_check.json"}) {
    auto json = read_json_file(test::shared_data(file));
    ASSERT_TRUE(json.ok()) << json.error().message();
    for (auto it = json->begin(); it != json->end(); ++it) {
      ddn.emplace_back(it.key(), four_grams(it.key()));
      ddn_texts.insert(normalised(it.key()));
    }
  }
  ASSERT_EQ(ddn.size(), 1692u + 241u);
  auto content_words = [](const Gram& g) {
    int n = 0;
    for (const std::string& w : g) n += !is_stop_word(w) && w != "somewhere";
    return n;
  };
  auto check = [&](const std::string& ours_text) {
    EXPECT_FALSE(ddn_texts.count(normalised(ours_text)))
        << "copies a DDN instruction: " << ours_text;
    const std::set<Gram> ours = four_grams(ours_text);
    for (const auto& [text, theirs] : ddn) {
      int shared = 0;
      for (const Gram& g : ours) {
        if (!theirs.count(g)) continue;
        ++shared;
        EXPECT_LT(content_words(g), 2)
            << "\"" << ours_text << "\" borrows \"" << g[0] << " " << g[1] << " " << g[2] << " "
            << g[3] << "\" from \"" << text << "\"";
      }
      EXPECT_LE(shared, 2) << "\"" << ours_text << "\" shares " << shared << " 4-grams with \""
                           << text << "\"";
    }
  };
  size_t outside = 0;
  for (const std::string part : {"seen", "unseen"}) {
    const InstructionSet set = load_part(part);
    for (const Instruction& ins : set.items()) check(ins.text);
    // The demands nothing in a house satisfies are the team's own writing too.
    for (const std::string& text : set.outside()) check(text);
    outside += set.outside().size();
  }
  EXPECT_GT(outside, 0u);
}

TEST(DemandsAsset, IsTheDefaultTrainingData) {
  auto set = InstructionSet::builtin_seen(CategoryTable::builtin());
  ASSERT_TRUE(set.ok()) << set.error().message();
  EXPECT_EQ(set->size(), load_part("seen").size());
}

}  // namespace
}  // namespace cogddn::core
