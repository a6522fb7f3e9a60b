// The trained matcher's cache: what is read back answers exactly as what was trained, a
// damaged file is trained again, and other data gets another file.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>

#include "core/match/demand_matcher.h"

namespace cogddn::core {
namespace {

namespace fs = std::filesystem;

InstructionSet small_set(const std::string& extra) {
  return InstructionSet({{"I am thirsty", {"Cup", "Bottle"}},
                         {"I want to read a novel", {"Book"}},
                         {"Where can I sit down?", {"Chair", "Sofa"}},
                         {"The room is too dark", {"FloorLamp", "DeskLamp"}},
                         {"My hands are dirty", {"SoapBar", "Sink"}},
                         {extra, {"Television"}}},
                        "cache test set");
}

struct CacheDir {
  fs::path dir = fs::temp_directory_path() / ("cogddn-matcher-cache-" + std::to_string(::getpid()));
  CacheDir() {
    fs::remove_all(dir);
    ::setenv("COGDDN_MATCHER_CACHE", dir.c_str(), 1);
  }
  ~CacheDir() {
    ::unsetenv("COGDDN_MATCHER_CACHE");
    fs::remove_all(dir);
  }
  size_t files() const {
    size_t n = 0;
    for (const auto& e : fs::directory_iterator(dir)) n += e.path().extension() == ".matcher";
    return n;
  }
};

void expect_same_answers(const DemandMatcher& a, const DemandMatcher& b) {
  EXPECT_EQ(a.threshold(), b.threshold());
  for (const char* demand : {"I could drink a lake", "Something with a lampshade",
                             "I want to sit, but not on the sofa", "Where is the telly?"}) {
    const MatchResult x = a.match(demand, {"Cup", "Sofa", "Chair", "FloorLamp"});
    const MatchResult y = b.match(demand, {"Cup", "Sofa", "Chair", "FloorLamp"});
    ASSERT_EQ(x.analysis.ranked.size(), y.analysis.ranked.size());
    for (size_t k = 0; k < x.analysis.ranked.size(); ++k) {
      EXPECT_EQ(x.analysis.ranked[k].category, y.analysis.ranked[k].category) << demand;
      EXPECT_EQ(x.analysis.ranked[k].score, y.analysis.ranked[k].score) << demand;
    }
    EXPECT_EQ(x.explanation, y.explanation);
    EXPECT_EQ(x.analysis.attributes, y.analysis.attributes);
  }
}

TEST(MatcherCache, WhatIsReadBackAnswersExactlyAsWhatWasTrained) {
  CacheDir cache;
  const InstructionSet set = small_set("I want to watch the news");
  auto trained = DemandMatcher::train(set, CategoryTable::builtin());
  ASSERT_TRUE(trained.ok()) << trained.error().message();
  auto first = DemandMatcher::train_cached(set, CategoryTable::builtin());
  ASSERT_TRUE(first.ok()) << first.error().message();
  ASSERT_EQ(cache.files(), 1u);
  auto second = DemandMatcher::train_cached(set, CategoryTable::builtin());
  ASSERT_TRUE(second.ok()) << second.error().message();
  EXPECT_EQ(cache.files(), 1u);
  expect_same_answers(*trained, *first);
  expect_same_answers(*trained, *second);

  // other data, another file
  ASSERT_TRUE(
      DemandMatcher::train_cached(small_set("Put the match on"), CategoryTable::builtin()).ok());
  EXPECT_EQ(cache.files(), 2u);
}

TEST(MatcherCache, ADamagedFileIsTrainedAgainAndReplaced) {
  CacheDir cache;
  const InstructionSet set = small_set("I want to watch the news");
  ASSERT_TRUE(DemandMatcher::train_cached(set, CategoryTable::builtin()).ok());
  fs::path file;
  for (const auto& e : fs::directory_iterator(cache.dir)) file = e.path();
  const auto size = fs::file_size(file);
  fs::resize_file(file, size / 2);
  auto again = DemandMatcher::train_cached(set, CategoryTable::builtin());
  ASSERT_TRUE(again.ok()) << again.error().message();
  EXPECT_EQ(cache.files(), 1u);
  EXPECT_EQ(fs::file_size(file), size);
  auto trained = DemandMatcher::train(set, CategoryTable::builtin());
  ASSERT_TRUE(trained.ok());
  expect_same_answers(*trained, *again);
}

TEST(MatcherCache, OffMeansNoFile) {
  CacheDir cache;
  ::setenv("COGDDN_MATCHER_CACHE", "off", 1);
  EXPECT_EQ(matcher_cache_dir(), "");
  ASSERT_TRUE(DemandMatcher::train_cached(small_set("x y z"), CategoryTable::builtin()).ok());
  EXPECT_FALSE(fs::exists(cache.dir));
}

}  // namespace
}  // namespace cogddn::core
