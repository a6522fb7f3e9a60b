// Demand matching (the CogDDN loop, step 3): from a demand, the affordance attributes it
// implies (P) and a calibrated score for every category (T); given the categories in view,
// the matched objects (O_m) or a refusal. A learned linear matcher with WordNet expansion,
// not a language model: trained at start-up from instruction -> categories data (DDN
// format or assets/demands.json), calibrated and thresholded on held-out folds of that data.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/catalog/category_table.h"
#include "core/common/result.h"
#include "core/match/base_scorer.h"
#include "core/match/calibration.h"
#include "core/match/features.h"
#include "core/match/instruction_set.h"
#include "core/match/negation.h"
#include "core/match/refusal_cases.h"

namespace cogddn::core {

// Defaults were chosen by cross-validation on DDN's training instructions (docs/matching.md).
struct MatcherOptions {
  bool use_wordnet = true;  // lemmas and related words; off: lower-case tokens only
  FeatureOptions features;
  BaseScorerOptions scorer;
  int calibration_folds = 2;  // held-out folds that fit the calibration and the threshold
  RefusalCaseOptions refusal;
  int max_attributes = 4;
  bool extra_attributes = true;  // assets/attributes.json beside the table's affordances
  // With outside demands in the training set (nothing in a house satisfies them): a gate,
  // the probability that a demand is one of the house at all, trained on held-out demands of
  // the house against them; a demand under its threshold (the gate's value of the lowest 5 %
  // of those held-out demands) is refused: its scores are capped under the matching threshold.
  bool refusal_gate = true;
  // (a new field must join the matcher cache key, matcher_cache.cpp)
  uint64_t seed = 1;  // fold assignment and SGD order
};

// score in [0, 1]: the calibrated probability that the category satisfies the demand.
struct CategoryScore {
  std::string category;
  double score = 0;
  std::string attribute;  // the category's affordance closest to the demand's words ("": none)
};

struct DemandAnalysis {
  std::vector<std::string> attributes;  // P: affordances of the categories the demand implies
  std::vector<CategoryScore> ranked;    // T: every category, best first
  std::vector<std::string> excluded;    // categories the demand rules out by name ("not the bed")
  double in_house = 1;                  // the gate: the probability the demand is one of a house
  bool outside = false;                 // under the gate's threshold: refused, whatever is in view
};

struct MatchedObject {
  size_t detection_index = 0;
  std::string category;
  double score = 0;
};

struct MatchResult {
  DemandAnalysis analysis;
  std::vector<MatchedObject> matched;  // O_m: best first; empty = refused
  std::string explanation;             // why these, or why nothing in view fits
};

// What training measured on its own held-out folds.
struct MatcherTraining {
  size_t instructions = 0;
  size_t outside = 0;  // demands nothing satisfies, in calibration and threshold
  int folds = 0;
  double heldout_top1 = 0;               // top-ranked category is an answer
  double heldout_balanced_accuracy = 0;  // of refusing vs matching at the threshold
};

class DemandMatcher {
 public:
  // Trains, calibrates and picks the threshold; an error when the data is too small
  // (fewer than 4 instructions), names a category the table lacks, or WordNet is missing.
  static Result<DemandMatcher> train(const InstructionSet& train, const CategoryTable& table,
                                     const MatcherOptions& opts = {});
  // As train(), but reuses what this same build trained on the same data, table and options
  // before (a file in matcher_cache_dir()): training on thousands of instructions takes
  // seconds, and every process that runs an agent needs the matcher.
  static Result<DemandMatcher> train_cached(const InstructionSet& train, const CategoryTable& table,
                                            const MatcherOptions& opts = {});

  // The attributes and every category's score. Remembers the last few demands, so calling
  // it (or match()) every step with the same demand costs a lookup. Thread-safe.
  DemandAnalysis analyze(std::string_view demand) const;
  // Objects in view (index i = detection i) whose category scores at least threshold(),
  // best first; none when nothing in view fits. Unknown category names never match.
  MatchResult match(std::string_view demand,
                    const std::vector<std::string>& visible_categories) const;
  // The calibrated score a category needs to be matched.
  double threshold() const { return threshold_; }
  // The gate's probability under which a demand is refused as one from outside a house
  // (0: no gate, the training set had no outside demands).
  double gate_threshold() const { return gated_ ? gate_threshold_ : 0; }
  const MatcherTraining& training() const { return training_; }

 private:
  struct Cache;
  struct Attribute {
    std::string text;
    SparseVector vector;
  };

  struct Scored {
    std::vector<double> probability;  // per category, table order
    std::vector<int> attribute;       // the closest affordance of each (-1: none)
    std::vector<int> excluded;        // ruled out by name; their probability is 0
    double in_house = 1;
    bool outside = false;
  };
  Scored score(std::string_view demand) const;
  std::string save() const;
  void new_cache();  // an empty cache of recent analyses
  static DemandMatcher load(std::string_view bytes, const CategoryTable& table);
  DemandAnalysis analyze_uncached(std::string_view demand) const;

  MatcherOptions options_;
  std::vector<std::string> names_;                  // table order
  std::vector<std::vector<size_t>> attributes_of_;  // category -> indices into attributes_
  std::vector<Attribute> attributes_;
  std::map<std::string, size_t, std::less<>> index_;  // category name -> table index
  BaseScorer scorer_;
  NegationParser negation_;
  Calibrator calibrator_;
  bool gated_ = false;
  Calibrator gate_;  // over gate_row(): is the demand one of the house
  double gate_threshold_ = 0;
  double threshold_ = 0.5;
  MatcherTraining training_;
  std::shared_ptr<Cache> cache_;
};

// Where train_cached keeps trained matchers: $COGDDN_MATCHER_CACHE ("off": nowhere), else
// $XDG_CACHE_HOME/cogddn/matcher, else ~/.cache/cogddn/matcher.
std::string matcher_cache_dir();

}  // namespace cogddn::core
