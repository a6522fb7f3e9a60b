// Categories a demand rules out by name, and that nothing else is ruled out.
#include "core/match/negation.h"

#include <gtest/gtest.h>

#include "core/match/wordnet.h"

namespace cogddn::core {
namespace {

std::vector<std::string> ruled_out(const std::string& demand) {
  auto wordnet = WordNet::open();
  EXPECT_TRUE(wordnet.ok()) << wordnet.error().message();
  static const NegationParser parser(CategoryTable::builtin(), wordnet.ok() ? *wordnet : nullptr);
  std::vector<std::string> names;
  for (int c : parser.parse(demand).categories)
    names.push_back(CategoryTable::builtin().at(c).name);
  return names;
}

using Names = std::vector<std::string>;

TEST(Negation, ACategoryNamedAfterANegationIsRuledOut) {
  EXPECT_EQ(ruled_out("I want to sit down, but not on the bed."), Names{"Bed"});
  EXPECT_EQ(ruled_out("Something to sit on that isn't the bed"), Names{"Bed"});
  EXPECT_EQ(ruled_out("Anything but the couch, please."), Names{"Sofa"});  // a WordNet synonym
  EXPECT_EQ(ruled_out("Somewhere to rest other than the sofa or the armchair"),
            (Names{"Sofa", "ArmChair"}));
  EXPECT_EQ(ruled_out("I'd like a drink, just not from a mugs"), Names{"Mug"});  // lemma
}

TEST(Negation, TheLongestNameWinsAndTheScopeEndsWithTheClause) {
  EXPECT_EQ(ruled_out("Not the dog bed, the dog is sleeping there."), Names{"DogBed"});
  EXPECT_EQ(ruled_out("I don't want to stand, and the chair is fine."), Names{});
  EXPECT_EQ(ruled_out("I'm not tired so the bed can wait"), Names{});
}

TEST(Negation, NegatedStatesAndLeadingNoRuleOutNothing) {
  EXPECT_EQ(ruled_out("I can't sleep."), Names{});
  EXPECT_EQ(ruled_out("No, I need a pen."), Names{});
  EXPECT_EQ(ruled_out("I am thirsty"), Names{});
}

TEST(Negation, TheRestDropsOnlyTheWordsThatNamedTheCategory) {
  auto wordnet = WordNet::open();
  ASSERT_TRUE(wordnet.ok());
  const NegationParser parser(CategoryTable::builtin(), *wordnet);
  EXPECT_EQ(parser.parse("Somewhere to sit that isn't the bed.").rest,
            "somewhere to sit that is not the");
  EXPECT_EQ(parser.parse("Somewhere to sit.").rest, "");
}

}  // namespace
}  // namespace cogddn::core
