// Measuring demand matchers (docs/matching.md defines every figure):
//   top-1       share of test demands whose top-ranked category is one of their answers
//   recall@3    mean over demands of |top 3 and answers| / min(3, |answers|)
//   refusal     on the cases of refusal_cases.h: precision = right refusals / refusals,
//               recall = right refusals / negatives; matched-right = share of positives
//               whose best visible category is an answer and clears the threshold.
// Also the reference baseline: plain TF-IDF nearest neighbour (lower-case words, no
// lemmas, no WordNet), its threshold chosen leave-one-out on the training data.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "core/catalog/category_table.h"
#include "core/common/result.h"
#include "core/match/demand_matcher.h"
#include "core/match/features.h"
#include "core/match/instruction_set.h"
#include "core/match/refusal_cases.h"

namespace cogddn::core {

// Counts, so that folds add up before the ratios are taken.
struct MatchCounts {
  size_t demands = 0;
  size_t top1_right = 0;
  double recall_at_3_sum = 0;
  size_t negatives = 0, positives = 0;
  size_t refusals = 0, right_refusals = 0;
  size_t positives_matched_right = 0;
  double threshold_sum = 0;  // of the models measured (one, or one per fold)
  size_t models = 0;
  // the test set's outside demands (nothing satisfies them) and how many were refused, the
  // whole category table in view
  size_t outside = 0, outside_refused = 0;

  double top1() const { return demands ? double(top1_right) / double(demands) : 0; }
  double recall_at_3() const { return demands ? recall_at_3_sum / double(demands) : 0; }
  double refusal_precision() const {
    return refusals ? double(right_refusals) / double(refusals) : 0;
  }
  double refusal_recall() const {
    return negatives ? double(right_refusals) / double(negatives) : 0;
  }
  double matched_right() const {
    return positives ? double(positives_matched_right) / double(positives) : 0;
  }
  double threshold() const { return models ? threshold_sum / double(models) : 0; }
  double outside_refusal() const { return outside ? double(outside_refused) / double(outside) : 0; }
  void add(const MatchCounts& other);
};

// Category scores in table order for a demand.
using CategoryScorer = std::function<std::vector<double>(std::string_view)>;

// Scores `test` with `score` and the refusal cases built against `train`; `outside`: demands
// nothing satisfies, each refused when no category reaches the threshold.
MatchCounts evaluate_scorer(const CategoryScorer& score, double threshold,
                            const std::vector<Instruction>& train,
                            const std::vector<Instruction>& test, const CategoryTable& table,
                            const RefusalCaseOptions& refusal = {},
                            const std::vector<std::string>& outside = {});

// The learned matcher on `test` (its threshold and calibrated scores).
MatchCounts evaluate_matcher(const DemandMatcher& matcher, const std::vector<Instruction>& train,
                             const std::vector<Instruction>& test, const CategoryTable& table,
                             const RefusalCaseOptions& refusal = {},
                             const std::vector<std::string>& outside = {});

// The reference baseline: a category scores the best cosine of a training instruction
// that lists it, over plain TF-IDF of lower-case words.
class TfidfNearestNeighbour {
 public:
  // Also picks the refusal threshold, leave-one-out on `train`.
  static Result<TfidfNearestNeighbour> train(const std::vector<Instruction>& train,
                                             const CategoryTable& table,
                                             const RefusalCaseOptions& refusal = {});
  std::vector<double> scores(std::string_view demand) const;
  double threshold() const { return threshold_; }

 private:
  std::vector<double> scores_of(const SparseVector& x, size_t skip) const;

  TextFeaturizer featurizer_;
  std::vector<SparseVector> vectors_;
  std::vector<std::vector<int>> labels_;
  size_t classes_ = 0;
  double threshold_ = 0.5;
};

// Which matcher `evaluate` measures.
enum class MatchMethod { Learned, TfidfBaseline };

// Trains the method on `train` and measures it on `test`.
Result<MatchCounts> evaluate(MatchMethod method, const InstructionSet& train,
                             const InstructionSet& test, const CategoryTable& table,
                             const MatcherOptions& options = {});
// K-fold cross-validation inside `data`: each fold is measured by a model trained on the
// other folds (how the defaults were tuned without touching any test file).
Result<MatchCounts> cross_validate(MatchMethod method, const InstructionSet& data, int folds,
                                   const CategoryTable& table, const MatcherOptions& options = {});

}  // namespace cogddn::core
