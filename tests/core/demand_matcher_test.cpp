// The learned demand matcher: held-out phrasings, refusal, WordNet generalisation,
// calibrated scores, and the accuracy on DDN's validation split.
#include "core/match/demand_matcher.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "core/match/category_attributes.h"
#include "core/match/match_eval.h"
#include "core/match/text.h"
#include "tests/test_paths.h"

namespace cogddn::core {
namespace {

const CategoryTable& table() {
  return CategoryTable::builtin();
}

// Trained once on the default data (assets/demands.json:seen).
const DemandMatcher& default_matcher() {
  static const DemandMatcher m = [] {
    auto train = InstructionSet::builtin_seen(table());
    EXPECT_TRUE(train.ok()) << train.error().message();
    auto trained = DemandMatcher::train(*train, table());
    EXPECT_TRUE(trained.ok()) << trained.error().message();
    return *trained;
  }();
  return m;
}

// Trained once on DDN's training split.
const DemandMatcher& ddn_matcher() {
  static const DemandMatcher m = [] {
    auto train =
        InstructionSet::load(test::shared_data("ddn/instruction_train_check.json"), table());
    EXPECT_TRUE(train.ok()) << train.error().message();
    auto trained = DemandMatcher::train(*train, table());
    EXPECT_TRUE(trained.ok()) << trained.error().message();
    return *trained;
  }();
  return m;
}

bool contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

// True when no training file holds the text (after tokenisation).
bool in_any_training_file(const std::string& text) {
  std::string wanted;
  for (const std::string& w : tokenize(text)) wanted += w + " ";
  std::vector<std::string> specs = {test::asset("demands.json:seen"),
                                    test::asset("demands.json:unseen")};
  if (test::has_shared_data()) {
    specs.push_back(test::shared_data("ddn/instruction_train_check.json"));
    specs.push_back(test::shared_data("ddn/instruction_val_check.json"));
  }
  for (const std::string& spec : specs) {
    auto set = InstructionSet::load(spec, table());
    EXPECT_TRUE(set.ok());
    if (!set) continue;
    for (const Instruction& ins : set->items()) {
      std::string have;
      for (const std::string& w : tokenize(ins.text)) have += w + " ";
      if (have == wanted) return true;
    }
  }
  return false;
}

struct HeldOut {
  std::string demand;
  std::vector<std::string> answers;
};

// Written for this test; none is in any training file (checked below).
const std::vector<HeldOut> kHeldOut = {
    {"My mouth is so dry, I could use some juice.", {"Cup", "Bottle", "Mug"}},
    {"The washing is wet and it is pouring outside.", {"ClothesDryer"}},
    {"Someone should sweep up the crumbs under the sofa.", {"VacuumCleaner"}},
    {"I would like to read a thriller tonight.", {"Book"}},
    {"I feel like frying a couple of eggs.", {"Pan", "Egg"}},
    {"My nose is running all the time.", {"TissueBox"}},
    {"The lamp by the bed needs somewhere to stand.", {"SideTable"}},
};

// Situational phrasings are hard for a matcher trained on 349 instructions: the measured
// level (6 of 7 with an answer in the top 3) is asserted, not a wish.
TEST(DemandMatcher, HeldOutPhrasingsFindTheRightCategory) {
  int in_top3 = 0;
  std::string report;
  for (const HeldOut& h : kHeldOut) {
    ASSERT_FALSE(in_any_training_file(h.demand)) << h.demand;
    const DemandAnalysis a = default_matcher().analyze(h.demand);
    ASSERT_GE(a.ranked.size(), 3u);
    bool found = false;
    for (size_t k = 0; k < 3; ++k) found |= contains(h.answers, a.ranked[k].category);
    in_top3 += found;
    report += h.demand + " -> " + a.ranked[0].category + ", " + a.ranked[1].category + ", " +
              a.ranked[2].category + (found ? "\n" : "  (missed)\n");
  }
  EXPECT_GE(in_top3, 6) << report;
}

TEST(DemandMatcher, RefusesFlowersWithoutAVaseAndAcceptsWithOne) {
  const std::string demand = "I need something to hold my flowers";
  std::vector<const DemandMatcher*> matchers = {&default_matcher()};
  if (test::has_shared_data()) matchers.push_back(&ddn_matcher());
  for (const DemandMatcher* m : matchers) {
    const MatchResult refused = m->match(demand, {"Mug", "Sofa", "Book", "Laptop", "Cup"});
    EXPECT_TRUE(refused.matched.empty()) << refused.explanation;
    EXPECT_NE(refused.explanation.find("Nothing in view fits"), std::string::npos)
        << refused.explanation;
    EXPECT_NE(refused.explanation.find("Vase"), std::string::npos) << refused.explanation;

    const MatchResult accepted = m->match(demand, {"Mug", "Vase", "Sofa"});
    ASSERT_FALSE(accepted.matched.empty()) << accepted.explanation;
    EXPECT_EQ(accepted.matched.front().category, "Vase");
    EXPECT_EQ(accepted.matched.front().detection_index, 1u);
    EXPECT_GE(accepted.matched.front().score, m->threshold());
    for (const MatchedObject& o : accepted.matched) EXPECT_NE(o.category, "Mug");
  }
}

// The gate, trained on the demand set's seen outside demands against its own held-out
// demands of the house, refuses held-out outside demands it never trained on. (Not every one:
// "I want to fly to the moon" still matches Newspaper, docs/matching.md's Known limits.)
TEST(DemandMatcher, RefusesDemandsFromOutsideTheHouseButNotTheHousesOwn) {
  const DemandMatcher& m = default_matcher();
  ASSERT_GT(m.gate_threshold(), 0);
  // the held-out outside demands (demands.json's unseen part): many are refused, each saying
  // why, with every score under the matching threshold
  auto held = InstructionSet::load(test::asset("demands.json:unseen"), table());
  ASSERT_TRUE(held.ok());
  ASSERT_GE(held->outside().size(), 10u);
  size_t refused = 0;
  for (const std::string& d : held->outside()) {
    const MatchResult r = m.match(d, {"Newspaper", "Toilet", "Sofa", "Cup", "Bed", "Laptop"});
    if (!r.analysis.outside) continue;
    ++refused;
    EXPECT_TRUE(r.matched.empty()) << d << ": " << r.explanation;
    EXPECT_NE(r.explanation.find("outside a house"), std::string::npos) << r.explanation;
    for (const CategoryScore& s : r.analysis.ranked) EXPECT_LT(s.score, m.threshold()) << d;
  }
  EXPECT_GE(double(refused), 0.4 * double(held->outside().size()));
  // demands of the house pass the gate, words it never saw in training too
  for (const char* demand :
       {"I need something to hold my flowers", "I'm thirsty", "Oh no, I'm bursting for a wee."}) {
    const DemandAnalysis a = m.analyze(demand);
    EXPECT_FALSE(a.outside) << demand;
    EXPECT_GE(a.ranked.front().score, m.threshold()) << demand;
  }
  // DDN's files have no outside demands: no gate
  if (test::has_shared_data()) {
    EXPECT_EQ(ddn_matcher().gate_threshold(), 0);
  }
}

TEST(DemandMatcher, MatchedObjectsAreBestFirstAndKeepDetectionIndices) {
  const MatchResult r = default_matcher().match("I'm thirsty, is there anything to drink from?",
                                                {"Sofa", "Cup", "Television", "Bottle", "Cup"});
  ASSERT_FALSE(r.matched.empty()) << r.explanation;
  for (size_t k = 1; k < r.matched.size(); ++k)
    EXPECT_GE(r.matched[k - 1].score, r.matched[k].score);
  for (const MatchedObject& o : r.matched) {
    EXPECT_TRUE(o.category == "Cup" || o.category == "Bottle") << o.category;
    EXPECT_TRUE(o.detection_index == 1 || o.detection_index == 3 || o.detection_index == 4);
  }
}

TEST(DemandMatcher, UnknownVisibleCategoriesNeverMatch) {
  const MatchResult r = default_matcher().match("I want a drink of water", {"Chalice", "Goblet"});
  EXPECT_TRUE(r.matched.empty());
  EXPECT_FALSE(r.explanation.empty());
}

TEST(DemandMatcher, ScoresAreProbabilitiesOverEveryCategoryBestFirst) {
  const DemandAnalysis a = default_matcher().analyze("My hands are dirty from the garden.");
  ASSERT_EQ(a.ranked.size(), table().size());
  std::set<std::string> names;
  for (size_t k = 0; k < a.ranked.size(); ++k) {
    EXPECT_GE(a.ranked[k].score, 0.0);
    EXPECT_LE(a.ranked[k].score, 1.0);
    if (k) {
      EXPECT_GE(a.ranked[k - 1].score, a.ranked[k].score);
    }
    names.insert(a.ranked[k].category);
  }
  EXPECT_EQ(names.size(), table().size());
  EXPECT_GT(default_matcher().threshold(), 0.0);
  EXPECT_LT(default_matcher().threshold(), 1.0);
}

TEST(DemandMatcher, AttributesComeFromTheLeadingCategoriesAffordances) {
  const DemandAnalysis a = default_matcher().analyze("I am thirsty");
  ASSERT_FALSE(a.attributes.empty());
  std::set<std::string> drink_affordances;
  for (const char* name :
       {"Cup", "Mug", "Bottle", "WineBottle", "Kettle", "CoffeeMachine", "Fridge"})
    for (const std::string& aff : table().find(name)->affordances) drink_affordances.insert(aff);
  EXPECT_TRUE(drink_affordances.count(a.attributes.front())) << a.attributes.front();
  auto attributes = category_attributes(table());
  ASSERT_TRUE(attributes.ok()) << attributes.error().message();
  for (const std::string& att : a.attributes) {
    bool known = false;
    for (const std::vector<std::string>& of : *attributes) known |= contains(of, att);
    EXPECT_TRUE(known) << att;
  }
}

TEST(DemandMatcher, RepeatedAnalysisIsIdentical) {
  const DemandAnalysis a = default_matcher().analyze("The carpet is dusty.");
  const DemandAnalysis b = default_matcher().analyze("The carpet is dusty.");
  ASSERT_EQ(a.ranked.size(), b.ranked.size());
  for (size_t k = 0; k < a.ranked.size(); ++k) {
    EXPECT_EQ(a.ranked[k].category, b.ranked[k].category);
    EXPECT_EQ(a.ranked[k].score, b.ranked[k].score);
  }
  EXPECT_EQ(a.attributes, b.attributes);
}

// A tiny training set in which "blossom" never occurs; WordNet relates it to "flower".
InstructionSet flower_set() {
  return InstructionSet({{"Where do the flowers go?", {"Vase"}},
                         {"Where do the books go?", {"ShelvingUnit"}},
                         {"Where do the shoes go?", {"Boots"}},
                         {"Where do the plates go?", {"DiningTable"}},
                         {"Where do the towels go?", {"TowelHolder"}},
                         {"Where do the pillows go?", {"Bed"}},
                         {"Where do the keys go?", {"KeyChain"}},
                         {"Where do the pens go?", {"Desk"}}},
                        "flower set");
}

// No training file or attribute says "icebox"; WordNet knows it as a refrigerator.
TEST(DemandMatcher, WordNetMakesAnUnseenSynonymCount) {
  auto seen = InstructionSet::builtin_seen(table());
  ASSERT_TRUE(seen.ok());
  for (const Instruction& ins : seen->items())
    ASSERT_EQ(ins.text.find("icebox"), std::string::npos);
  auto attributes = category_attributes(table());
  ASSERT_TRUE(attributes.ok()) << attributes.error().message();
  for (const std::vector<std::string>& of : *attributes)
    for (const std::string& a : of) ASSERT_EQ(a.find("icebox"), std::string::npos);

  MatcherOptions no_wordnet;
  no_wordnet.use_wordnet = false;
  auto without = DemandMatcher::train(*seen, table(), no_wordnet);
  ASSERT_TRUE(without.ok()) << without.error().message();

  const std::string demand = "Where is the icebox?";
  auto score_of = [](const DemandAnalysis& d, const std::string& name) {
    for (const CategoryScore& s : d.ranked)
      if (s.category == name) return s.score;
    return -1.0;
  };
  const DemandAnalysis a = default_matcher().analyze(demand);
  const DemandAnalysis b = without->analyze(demand);
  EXPECT_EQ(a.ranked.front().category, "Fridge");
  EXPECT_NE(b.ranked.front().category, "Fridge");
  EXPECT_GT(score_of(a, "Fridge"), score_of(b, "Fridge"));
}

TEST(DemandMatcher, TrainingErrorsNameTheProblem) {
  auto tiny =
      DemandMatcher::train(InstructionSet({{"I am cold", {"Boots"}}}, "tiny.json"), table());
  ASSERT_FALSE(tiny.ok());
  EXPECT_NE(tiny.error().message().find("tiny.json"), std::string::npos);
  EXPECT_NE(tiny.error().message().find("at least 4"), std::string::npos);

  InstructionSet bad({{"a", {"Cup"}}, {"b", {"Cup"}}, {"c", {"Cup"}}, {"I want tea", {"Samovar"}}},
                     "hand.json");
  auto unknown = DemandMatcher::train(bad, table());
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.error().message().find("hand.json: \"I want tea\""), std::string::npos)
      << unknown.error().message();
  EXPECT_NE(unknown.error().message().find("Samovar"), std::string::npos);
}

TEST(DemandMatcher, TrainingIsDeterministic) {
  const InstructionSet train = flower_set();
  auto a = DemandMatcher::train(train, table());
  auto b = DemandMatcher::train(train, table());
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a->threshold(), b->threshold());
  const DemandAnalysis x = a->analyze("Where do the mugs go?"),
                       y = b->analyze("Where do the mugs go?");
  for (size_t k = 0; k < x.ranked.size(); ++k) EXPECT_EQ(x.ranked[k].score, y.ranked[k].score);
}

// The attribute route: no training instruction holds a word of the demand, which only an
// attribute of one category shares (assets/attributes.json: FloorLamp "has a lampshade"). The
// matcher still finds the category and says which attribute carried it.
TEST(DemandMatcher, ADemandWhoseWordsNoInstructionUsedReachesItsCategoryThroughAnAttribute) {
  auto seen = InstructionSet::builtin_seen(table());
  ASSERT_TRUE(seen.ok());
  const std::string demand = "Something with a lampshade";
  std::vector<Instruction> kept;
  for (const Instruction& ins : seen->items()) {
    bool shares = false;
    for (const std::string& w : tokenize(ins.text)) shares |= w.rfind("lampshade", 0) == 0;
    if (!shares) kept.push_back(ins);
  }
  const InstructionSet train(kept, "demands.json:seen without lampshade");
  auto m = DemandMatcher::train(train, table());
  ASSERT_TRUE(m.ok()) << m.error().message();
  const DemandAnalysis a = m->analyze(demand);
  ASSERT_FALSE(a.ranked.empty());
  EXPECT_EQ(a.ranked.front().category, "FloorLamp");
  EXPECT_EQ(a.ranked.front().attribute, "has a lampshade");
  const MatchResult r = m->match(demand, {"Sofa", "FloorLamp"});
  ASSERT_FALSE(r.matched.empty()) << r.explanation;
  EXPECT_EQ(r.matched.front().category, "FloorLamp");
  EXPECT_NE(r.explanation.find("FloorLamp (0."), std::string::npos) << r.explanation;
  EXPECT_NE(r.explanation.find(": has a lampshade)"), std::string::npos) << r.explanation;

  // without the attribute file the same demand has far less to go on
  MatcherOptions table_only;
  table_only.extra_attributes = false;
  auto plain = DemandMatcher::train(train, table(), table_only);
  ASSERT_TRUE(plain.ok()) << plain.error().message();
  double with = 0, without = 0;
  for (const CategoryScore& c : a.ranked) with = c.category == "FloorLamp" ? c.score : with;
  for (const CategoryScore& c : plain->analyze(demand).ranked)
    without = c.category == "FloorLamp" ? c.score : without;
  EXPECT_GT(with, without);
}

// "somewhere" asks for a place, so it is a term, not a function word: with it dropped, this
// demand (in no training file) reached the cutlery ("eat") before any table.
TEST(DemandMatcher, SomewhereAsksForAPlace) {
  EXPECT_FALSE(is_stop_word("somewhere"));
  const std::string demand = "Find me somewhere to eat my meals.";
  EXPECT_FALSE(in_any_training_file(demand));
  const DemandAnalysis a = default_matcher().analyze(demand);
  ASSERT_FALSE(a.ranked.empty());
  EXPECT_EQ(a.ranked.front().category, "DiningTable");
}

// A category the demand rules out by name is never matched, and the explanation says so.
TEST(DemandMatcher, ACategoryRuledOutByNameIsNotMatched) {
  const std::string demand = "I want to sleep, but not in the bed.";
  const MatchResult plain = default_matcher().match("I want to sleep.", {"Bed", "Sofa"});
  ASSERT_FALSE(plain.matched.empty()) << plain.explanation;
  EXPECT_EQ(plain.matched.front().category, "Bed") << plain.explanation;
  const MatchResult r = default_matcher().match(demand, {"Bed", "Sofa"});
  EXPECT_EQ(r.analysis.excluded, std::vector<std::string>{"Bed"});
  ASSERT_FALSE(r.matched.empty()) << r.explanation;
  EXPECT_EQ(r.matched.front().category, "Sofa") << r.explanation;
  for (const MatchedObject& o : r.matched) EXPECT_NE(o.category, "Bed");
  EXPECT_NE(r.explanation.find("It rules out Bed."), std::string::npos) << r.explanation;
}

// The headline figure: trained on DDN train, measured on DDN validation (never tuned on).
TEST(DemandMatcher, DdnValidationSplitAccuracyAndRefusal) {
  COGDDN_NEEDS_SHARED_DATA();
  auto train = InstructionSet::load(test::shared_data("ddn/instruction_train_check.json"), table());
  auto val = InstructionSet::load(test::shared_data("ddn/instruction_val_check.json"), table());
  ASSERT_TRUE(train.ok() && val.ok());
  const MatchCounts learned =
      evaluate_matcher(ddn_matcher(), train->items(), val->items(), table());
  auto baseline = evaluate(MatchMethod::TfidfBaseline, *train, *val, table());
  ASSERT_TRUE(baseline.ok()) << baseline.error().message();
  EXPECT_EQ(learned.demands, 241u);
  EXPECT_GE(learned.top1(), 0.88);
  EXPECT_GT(learned.top1(), baseline->top1());
  EXPECT_GE(learned.recall_at_3(), baseline->recall_at_3());
  // refusal quality is not bought with accuracy
  EXPECT_GE(learned.refusal_precision(), baseline->refusal_precision());
  EXPECT_GE(learned.refusal_recall(), baseline->refusal_recall());
}

}  // namespace
}  // namespace cogddn::core
