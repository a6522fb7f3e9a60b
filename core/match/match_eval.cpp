#include "core/match/match_eval.h"

#include <algorithm>
#include <numeric>
#include <span>

#include "core/common/rng.h"

namespace cogddn::core {

namespace {

bool is_answer(const Instruction& ins, std::string_view category) {
  return std::find(ins.categories.begin(), ins.categories.end(), category) != ins.categories.end();
}

std::vector<size_t> ranking(const std::vector<double>& scores) {
  std::vector<size_t> order(scores.size());
  std::iota(order.begin(), order.end(), size_t(0));
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return scores[a] > scores[b]; });
  return order;
}

FeatureOptions plain_words() {
  FeatureOptions o;
  o.lemmas = false;
  o.stop_words = false;
  o.bigrams = false;
  o.wordnet_senses = 0;
  return o;
}

}  // namespace

void MatchCounts::add(const MatchCounts& o) {
  demands += o.demands;
  top1_right += o.top1_right;
  recall_at_3_sum += o.recall_at_3_sum;
  negatives += o.negatives;
  positives += o.positives;
  refusals += o.refusals;
  right_refusals += o.right_refusals;
  positives_matched_right += o.positives_matched_right;
  threshold_sum += o.threshold_sum;
  models += o.models;
  outside += o.outside;
  outside_refused += o.outside_refused;
}

MatchCounts evaluate_scorer(const CategoryScorer& score, double threshold,
                            const std::vector<Instruction>& train,
                            const std::vector<Instruction>& test, const CategoryTable& table,
                            const RefusalCaseOptions& refusal,
                            const std::vector<std::string>& outside) {
  MatchCounts m;
  for (const std::string& demand : outside) {
    const std::vector<double> s = score(demand);
    m.outside++;
    if (s.empty() || *std::max_element(s.begin(), s.end()) < threshold) m.outside_refused++;
  }
  m.threshold_sum = threshold;
  m.models = 1;
  std::vector<std::vector<double>> scores;
  for (const Instruction& ins : test) {
    scores.push_back(score(ins.text));
    const std::vector<size_t> order = ranking(scores.back());
    m.demands++;
    if (!order.empty() && is_answer(ins, table.at(int(order[0])).name)) m.top1_right++;
    size_t hits = 0;
    for (size_t k = 0; k < 3 && k < order.size(); ++k)
      hits += is_answer(ins, table.at(int(order[k])).name);
    m.recall_at_3_sum += double(hits) / double(std::min<size_t>(3, ins.categories.size()));
  }
  for (const RefusalCase& rc : build_refusal_cases(test, train, table, refusal)) {
    const std::vector<double>& s = scores[rc.instruction];
    double best = -1;
    std::string best_name;
    for (const std::string& name : rc.visible) {
      const double v = s[size_t(table.find(name)->index)];
      if (v > best) best = v, best_name = name;
    }
    const bool refused = best < threshold;
    if (refused) m.refusals++;
    if (rc.should_match) {
      m.positives++;
      if (!refused && is_answer(test[rc.instruction], best_name)) m.positives_matched_right++;
    } else {
      m.negatives++;
      if (refused) m.right_refusals++;
    }
  }
  return m;
}

MatchCounts evaluate_matcher(const DemandMatcher& matcher, const std::vector<Instruction>& train,
                             const std::vector<Instruction>& test, const CategoryTable& table,
                             const RefusalCaseOptions& refusal,
                             const std::vector<std::string>& outside) {
  auto score = [&](std::string_view demand) {
    std::vector<double> s(table.size(), 0.0);
    for (const CategoryScore& c : matcher.analyze(demand).ranked)
      s[size_t(table.find(c.category)->index)] = c.score;
    return s;
  };
  return evaluate_scorer(score, matcher.threshold(), train, test, table, refusal, outside);
}

Result<TfidfNearestNeighbour> TfidfNearestNeighbour::train(const std::vector<Instruction>& train,
                                                           const CategoryTable& table,
                                                           const RefusalCaseOptions& refusal) {
  if (train.size() < 2) return Error{"tfidf baseline", "needs at least 2 training instructions"};
  TfidfNearestNeighbour b;
  b.classes_ = table.size();
  b.featurizer_ = TextFeaturizer(plain_words(), nullptr);
  std::vector<TermBag> docs;
  for (const Instruction& ins : train) docs.push_back(b.featurizer_.terms(ins.text));
  b.featurizer_.fit(docs);
  for (size_t i = 0; i < train.size(); ++i) {
    b.vectors_.push_back(b.featurizer_.vectorize(docs[i]));
    std::vector<int> labels;
    for (const std::string& name : train[i].categories) {
      const Category* c = table.find(name);
      if (!c) return Error{"\"" + train[i].text + "\"", "unknown category \"" + name + "\""};
      labels.push_back(c->index);
    }
    b.labels_.push_back(std::move(labels));
  }
  // leave-one-out scores of the training instructions pick the threshold
  std::vector<std::vector<double>> heldout;
  for (size_t i = 0; i < train.size(); ++i) heldout.push_back(b.scores_of(b.vectors_[i], i));
  std::vector<double> negative, positive;
  for (const RefusalCase& rc : build_refusal_cases(train, train, table, refusal)) {
    double best = 0;
    for (const std::string& name : rc.visible)
      best = std::max(best, heldout[rc.instruction][size_t(table.find(name)->index)]);
    (rc.should_match ? positive : negative).push_back(best);
  }
  b.threshold_ = choose_threshold(negative, positive);
  return b;
}

std::vector<double> TfidfNearestNeighbour::scores_of(const SparseVector& x, size_t skip) const {
  std::vector<double> s(classes_, 0.0);
  for (size_t i = 0; i < vectors_.size(); ++i) {
    if (i == skip) continue;
    const double sim = dot(x, vectors_[i]);
    for (int c : labels_[i]) s[size_t(c)] = std::max(s[size_t(c)], sim);
  }
  return s;
}

std::vector<double> TfidfNearestNeighbour::scores(std::string_view demand) const {
  return scores_of(featurizer_.vectorize(demand), vectors_.size());
}

Result<MatchCounts> evaluate(MatchMethod method, const InstructionSet& train,
                             const InstructionSet& test, const CategoryTable& table,
                             const MatcherOptions& options) {
  if (method == MatchMethod::TfidfBaseline) {
    auto b = TfidfNearestNeighbour::train(train.items(), table, options.refusal);
    if (!b) return b.error().within(train.source());
    const TfidfNearestNeighbour& baseline = *b;
    auto score = [&](std::string_view d) { return baseline.scores(d); };
    return evaluate_scorer(score, baseline.threshold(), train.items(), test.items(), table,
                           options.refusal, test.outside());
  }
  auto m = DemandMatcher::train(train, table, options);
  if (!m) return m.error();
  return evaluate_matcher(*m, train.items(), test.items(), table, options.refusal, test.outside());
}

Result<MatchCounts> cross_validate(MatchMethod method, const InstructionSet& data, int folds,
                                   const CategoryTable& table, const MatcherOptions& options) {
  if (folds < 2 || size_t(folds) > data.size())
    return Error{data.source(), "cross-validation needs 2 to " + std::to_string(data.size()) +
                                    " folds, got " + std::to_string(folds)};
  std::vector<size_t> order(data.size());
  std::iota(order.begin(), order.end(), size_t(0));
  Rng rng(derive_seed(options.seed, hash_string("cross-validation")));
  rng.shuffle(std::span<size_t>(order));
  MatchCounts total;
  for (int f = 0; f < folds; ++f) {
    std::vector<Instruction> train, test;
    for (size_t k = 0; k < order.size(); ++k)
      (int(k % size_t(folds)) == f ? test : train).push_back(data.items()[order[k]]);
    const std::string name = data.source() + " fold " + std::to_string(f + 1);
    auto counts = evaluate(method, InstructionSet(std::move(train), name + " train"),
                           InstructionSet(std::move(test), name + " test"), table, options);
    if (!counts) return counts.error();
    total.add(*counts);
  }
  return total;
}

}  // namespace cogddn::core
