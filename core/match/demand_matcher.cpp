// [SECTION] training: folds, calibration, threshold
// [SECTION] analysis: scores and attributes
// [SECTION] matching: the visible categories, refusal and the explanation
#include "core/match/demand_matcher.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <mutex>
#include <numeric>
#include <span>
#include <thread>

#include "core/common/rng.h"
#include "core/match/category_attributes.h"
#include "core/match/wordnet.h"

namespace cogddn::core {

struct DemandMatcher::Cache {
  static constexpr size_t kCapacity = 16;
  std::mutex mutex;
  std::deque<std::pair<std::string, DemandAnalysis>> recent;  // most recent first
};

namespace {

std::string format_score(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", s);
  return buf;
}

// What the gate reads of a demand: its best calibrated score (as a logit), the share of its
// words no training text used, and its best nearest-instruction cosine.
CalibrationRow gate_row(const std::vector<CalibrationRow>& rows, const std::vector<double>& p) {
  CalibrationRow g{};
  if (rows.empty()) return g;
  const size_t best = size_t(std::max_element(p.begin(), p.end()) - p.begin());
  const double q = std::clamp(p[best], 1e-6, 1 - 1e-6);
  double neighbour = 0;
  for (const CalibrationRow& row : rows) neighbour = std::max(neighbour, row[kNeighbourMaxFeature]);
  g[0] = std::log(q / (1 - q));
  g[1] = rows[best][kUnknownShareFeature];
  g[2] = neighbour;
  return g;
}

// The share of held-out demands of the house the gate may refuse as from outside: a choice of
// what a user may bear (one in twenty), not a value fitted to any test set.
constexpr double kGateHouseRefusals = 0.05;

bool is_answer(const Instruction& ins, std::string_view category) {
  return std::find(ins.categories.begin(), ins.categories.end(), category) != ins.categories.end();
}

}  // namespace

// [SECTION] training ------------------------------------------------------------------

Result<DemandMatcher> DemandMatcher::train(const InstructionSet& train, const CategoryTable& table,
                                           const MatcherOptions& opts) {
  const std::string source = train.source().empty() ? "training data" : train.source();
  if (table.size() == 0) return Error{source, "the category table is empty"};
  if (train.size() < 4)
    return Error{source, "needs at least 4 instructions to train and calibrate, has " +
                             std::to_string(train.size())};
  ScorerData data;
  for (size_t i = 0; i < train.size(); ++i) {
    const Instruction& ins = train.items()[i];
    if (ins.categories.empty())
      return Error{source + ": \"" + ins.text + "\"", "lists no category"};
    std::vector<int> labels;
    for (const std::string& name : ins.categories) {
      const Category* c = table.find(name);
      if (!c) return Error{source + ": \"" + ins.text + "\"", "unknown category \"" + name + "\""};
      labels.push_back(c->index);
    }
    data.labels.push_back(std::move(labels));
  }

  const WordNet* wordnet = nullptr;
  if (opts.use_wordnet) {
    auto wn = WordNet::open();
    if (!wn) return wn.error();
    wordnet = *wn;
  }
  FeatureOptions features = opts.features;
  if (!wordnet) features.lemmas = false;
  const TextFeaturizer featurizer(features, wordnet);
  const NegationParser negation(table, wordnet);
  // as at answer time, the words that name a ruled-out category teach nothing
  for (const Instruction& ins : train.items()) {
    const Exclusion ex = negation.parse(ins.text);
    data.instruction_terms.push_back(featurizer.terms(ex.categories.empty() ? ins.text : ex.rest));
  }
  // demands nothing satisfies: never training examples, only the gate's and the threshold's
  std::vector<TermBag> outside_terms;
  if (opts.refusal_gate)
    for (const std::string& text : train.outside()) {
      const Exclusion ex = negation.parse(text);
      outside_terms.push_back(featurizer.terms(ex.categories.empty() ? text : ex.rest));
    }
  auto attributes = category_attributes(table, opts.extra_attributes);
  if (!attributes) return attributes.error();
  for (const Category& c : table.all()) {
    const std::vector<std::string>& phrases = (*attributes)[size_t(c.index)];
    data.description_terms.push_back(featurizer.terms(category_description(c, phrases)));
    data.attribute_terms.emplace_back();
    for (const std::string& a : phrases) data.attribute_terms.back().push_back(featurizer.terms(a));
  }

  DemandMatcher m;
  m.options_ = opts;
  for (const Category& c : table.all()) {
    m.names_.push_back(c.name);
    m.index_.emplace(c.name, size_t(c.index));
  }

  // held-out folds: every instruction is scored once by a model that never saw it
  const size_t n = train.size();
  const int folds = std::clamp(opts.calibration_folds, 2, int(n));
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), size_t(0));
  Rng rng(derive_seed(opts.seed, hash_string("folds")));
  rng.shuffle(std::span<size_t>(order));
  std::vector<int> fold_of(n);
  for (size_t k = 0; k < n; ++k) fold_of[order[k]] = int(k % size_t(folds));

  // The fold models and the model that answers (all the data) are independent: one thread
  // each. Every fold writes only its own instructions' rows.
  std::vector<std::vector<CalibrationRow>> heldout_rows(n), outside_rows(outside_terms.size());
  std::vector<size_t> every(n);
  std::iota(every.begin(), every.end(), size_t(0));
  std::thread answering(
      [&] { m.scorer_ = BaseScorer::train(data, every, featurizer, opts.scorer); });
  std::vector<std::thread> fold_threads;
  for (int f = 0; f < folds; ++f)
    fold_threads.emplace_back([&, f] {
      std::vector<size_t> rows, held;
      for (size_t i = 0; i < n; ++i) (fold_of[i] == f ? held : rows).push_back(i);
      const BaseScorer scorer = BaseScorer::train(data, rows, featurizer, opts.scorer);
      for (size_t i : held)
        heldout_rows[i] = calibration_rows(scorer.evidence(data.instruction_terms[i]));
      for (size_t j = size_t(f); j < outside_terms.size(); j += size_t(folds))
        outside_rows[j] = calibration_rows(scorer.evidence(outside_terms[j]));
    });
  for (std::thread& t : fold_threads) t.join();
  answering.join();
  std::vector<CalibrationRow> all_rows;
  std::vector<uint8_t> labels;
  for (size_t i = 0; i < n; ++i)
    for (size_t c = 0; c < heldout_rows[i].size(); ++c) {
      all_rows.push_back(heldout_rows[i][c]);
      labels.push_back(is_answer(train.items()[i], m.names_[c]) ? 1 : 0);
    }
  m.calibrator_ = Calibrator::fit(all_rows, labels);

  // the threshold that best separates held-out refusal cases
  std::vector<std::vector<double>> heldout_p(n);
  size_t top1 = 0;
  for (size_t i = 0; i < n; ++i) {
    for (const CalibrationRow& row : heldout_rows[i])
      heldout_p[i].push_back(m.calibrator_.probability(row));
    const size_t best =
        size_t(std::max_element(heldout_p[i].begin(), heldout_p[i].end()) - heldout_p[i].begin());
    if (is_answer(train.items()[i], m.names_[best])) ++top1;
  }
  // the gate: held-out demands of the house against the outside demands, the two weighing
  // the same (answering, a refused demand's scores are scaled under the threshold, order
  // kept; here, choosing the threshold, they count as zero)
  std::vector<std::vector<double>> outside_p(outside_rows.size());
  for (size_t j = 0; j < outside_rows.size(); ++j)
    for (const CalibrationRow& row : outside_rows[j])
      outside_p[j].push_back(m.calibrator_.probability(row));
  if (!outside_rows.empty()) {
    std::vector<CalibrationRow> gate_rows;
    std::vector<uint8_t> gate_labels;
    for (size_t i = 0; i < n; ++i) {
      gate_rows.push_back(gate_row(heldout_rows[i], heldout_p[i]));
      gate_labels.push_back(1);
    }
    const size_t copies = std::max<size_t>(1, n / outside_rows.size());
    for (size_t j = 0; j < outside_rows.size(); ++j)
      for (size_t k = 0; k < copies; ++k) {
        gate_rows.push_back(gate_row(outside_rows[j], outside_p[j]));
        gate_labels.push_back(0);
      }
    m.gate_ = Calibrator::fit(gate_rows, gate_labels);
    m.gated_ = true;
    std::vector<double> gate_in, gate_out;
    for (size_t i = 0; i < n; ++i)
      gate_in.push_back(m.gate_.probability(gate_row(heldout_rows[i], heldout_p[i])));
    for (size_t j = 0; j < outside_rows.size(); ++j)
      gate_out.push_back(m.gate_.probability(gate_row(outside_rows[j], outside_p[j])));
    // Refusing a demand of the house costs a user more than matching one from outside, so
    // the threshold lets at most kGateHouseRefusals of the held-out house demands through.
    std::vector<double> sorted_in = gate_in;
    std::sort(sorted_in.begin(), sorted_in.end());
    m.gate_threshold_ = sorted_in[size_t(kGateHouseRefusals * double(sorted_in.size()))];
    // a demand under the gate's threshold is refused (no score counts); the rest keep theirs
    auto apply = [&](double g, std::vector<double>& p) {
      if (g < m.gate_threshold_) std::fill(p.begin(), p.end(), 0.0);
    };
    for (size_t i = 0; i < n; ++i) apply(gate_in[i], heldout_p[i]);
    for (size_t j = 0; j < outside_rows.size(); ++j) apply(gate_out[j], outside_p[j]);
  }
  std::vector<double> negative, positive;
  const auto cases = build_refusal_cases(train.items(), train.items(), table, opts.refusal);
  for (const RefusalCase& rc : cases) {
    double best = 0;
    for (const std::string& name : rc.visible)
      best = std::max(best, heldout_p[rc.instruction][m.index_.at(name)]);
    (rc.should_match ? positive : negative).push_back(best);
  }
  // an outside demand is refused when no category of the whole table reaches the threshold
  std::vector<double> outside_best;
  for (const std::vector<double>& p : outside_p)
    outside_best.push_back(p.empty() ? 0 : *std::max_element(p.begin(), p.end()));
  negative.insert(negative.end(), outside_best.begin(), outside_best.end());
  m.threshold_ = choose_threshold(negative, positive);
  size_t right_neg = 0, right_pos = 0;
  for (double s : negative) right_neg += s < m.threshold_;
  for (double s : positive) right_pos += s >= m.threshold_;
  m.training_ = {n, outside_rows.size(), folds, double(top1) / double(n),
                 0.5 * (double(right_neg) / double(std::max<size_t>(1, negative.size())) +
                        double(right_pos) / double(std::max<size_t>(1, positive.size())))};

  m.attributes_of_.resize(table.size());
  std::map<std::string, size_t> attribute_index;
  for (const Category& c : table.all())
    for (const std::string& a : (*attributes)[size_t(c.index)]) {
      auto [it, added] = attribute_index.emplace(a, m.attributes_.size());
      if (added) m.attributes_.push_back({a, m.scorer_.vectorize(featurizer.terms(a))});
      m.attributes_of_[size_t(c.index)].push_back(it->second);
    }
  m.negation_ = negation;
  m.new_cache();
  return m;
}

void DemandMatcher::new_cache() {
  cache_ = std::make_shared<Cache>();
}

// [SECTION] analysis ------------------------------------------------------------------

DemandMatcher::Scored DemandMatcher::score(std::string_view demand) const {
  // a category the demand rules out by name neither scores nor lends its words
  Exclusion ex = negation_.parse(demand);
  const std::string_view text = ex.categories.empty() ? demand : std::string_view(ex.rest);
  const CategoryEvidence evidence = scorer_.evidence(scorer_.featurizer().terms(text));
  Scored s;
  const std::vector<CalibrationRow> rows = calibration_rows(evidence);
  for (const CalibrationRow& row : rows) s.probability.push_back(calibrator_.probability(row));
  if (gated_) {
    const double g = gate_.probability(gate_row(rows, s.probability));
    s.in_house = g;
    s.outside = g < gate_threshold_;
    // refused as a demand from outside a house: the order stays, every score under threshold
    const double best = *std::max_element(s.probability.begin(), s.probability.end());
    if (s.outside && best >= 0.99 * threshold_)
      for (double& p : s.probability) p *= 0.99 * threshold_ / best;
  }
  for (int c : ex.categories) s.probability[size_t(c)] = 0;
  s.attribute = evidence.attribute_index;
  s.excluded = std::move(ex.categories);
  return s;
}

DemandAnalysis DemandMatcher::analyze_uncached(std::string_view demand) const {
  const Scored scored = score(demand);
  const std::vector<double>& p = scored.probability;
  DemandAnalysis a;
  std::vector<size_t> order(p.size());
  std::iota(order.begin(), order.end(), size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](size_t x, size_t y) { return p[x] > p[y]; });
  for (size_t c : order) {
    const int att = scored.attribute[c];
    a.ranked.push_back(
        {names_[c], p[c],
         att < 0 ? std::string() : attributes_[attributes_of_[c][size_t(att)]].text});
  }
  for (int c : scored.excluded) a.excluded.push_back(names_[size_t(c)]);
  a.in_house = scored.in_house;
  a.outside = scored.outside;
  if (order.empty()) return a;

  // P: the affordances shared by the leading candidates, weighted by their scores and by
  // how much the demand's own words echo them
  const SparseVector x = scorer_.vectorize(scorer_.featurizer().terms(demand));
  const double top = p[order.front()];
  std::map<size_t, double> weight;
  for (size_t c : order) {
    if (p[c] < 0.5 * top) break;
    for (size_t att : attributes_of_[c])
      weight[att] += p[c] * (1 + 2 * dot(x, attributes_[att].vector));
  }
  std::vector<std::pair<double, size_t>> ranked;
  for (const auto& [att, w] : weight) ranked.emplace_back(-w, att);
  std::sort(ranked.begin(), ranked.end());
  for (const auto& [neg_w, att] : ranked) {
    if (int(a.attributes.size()) >= options_.max_attributes) break;
    if (-neg_w < 0.3 * -ranked.front().first) break;
    a.attributes.push_back(attributes_[att].text);
  }
  return a;
}

DemandAnalysis DemandMatcher::analyze(std::string_view demand) const {
  {
    std::lock_guard<std::mutex> lock(cache_->mutex);
    for (const auto& [text, analysis] : cache_->recent)
      if (text == demand) return analysis;
  }
  DemandAnalysis a = analyze_uncached(demand);
  std::lock_guard<std::mutex> lock(cache_->mutex);
  cache_->recent.emplace_front(std::string(demand), a);
  if (cache_->recent.size() > Cache::kCapacity) cache_->recent.pop_back();
  return a;
}

// [SECTION] matching ------------------------------------------------------------------

MatchResult DemandMatcher::match(std::string_view demand,
                                 const std::vector<std::string>& visible_categories) const {
  MatchResult r;
  r.analysis = analyze(demand);
  std::map<std::string_view, const CategoryScore*> score_of;
  for (const CategoryScore& s : r.analysis.ranked) score_of[s.category] = &s;

  const MatchedObject* closest = nullptr;
  std::vector<MatchedObject> in_view;
  for (size_t i = 0; i < visible_categories.size(); ++i) {
    auto it = score_of.find(visible_categories[i]);
    if (it == score_of.end()) continue;
    in_view.push_back({i, visible_categories[i], it->second->score});
  }
  std::stable_sort(
      in_view.begin(), in_view.end(),
      [](const MatchedObject& a, const MatchedObject& b) { return a.score > b.score; });
  for (const MatchedObject& o : in_view)
    if (o.score >= threshold_) r.matched.push_back(o);
  if (!in_view.empty()) closest = &in_view.front();

  std::string implies;
  for (size_t k = 0; k < r.analysis.attributes.size(); ++k)
    implies += (k ? "; " : "") + r.analysis.attributes[k];
  const std::string wanted = r.analysis.ranked.empty()
                                 ? std::string("nothing")
                                 : r.analysis.ranked.front().category + " (" +
                                       format_score(r.analysis.ranked.front().score) + ")";
  if (!r.matched.empty()) {
    std::string fits;
    for (size_t k = 0; k < r.matched.size() && k < 3; ++k) {
      const std::string& via = score_of.at(r.matched[k].category)->attribute;
      fits += (k ? (k + 1 == std::min<size_t>(r.matched.size(), 3) ? " and " : ", ") : "") +
              r.matched[k].category + " (" + format_score(r.matched[k].score) +
              (via.empty() ? "" : ": " + via) + ")";
    }
    r.explanation = "The demand implies " +
                    (implies.empty() ? std::string("no listed affordance") : implies) +
                    ". In view, " + fits + (r.matched.size() == 1 ? " fits" : " fit") +
                    " (threshold " + format_score(threshold_) + ").";
  } else if (r.analysis.outside) {
    r.explanation =
        "Nothing in a house fits: the demand reads as one from outside a house "
        "(in-house " +
        format_score(r.analysis.in_house) + ", under " + format_score(gate_threshold_) +
        "); the closest category is " + wanted + ".";
  } else if (closest) {
    r.explanation = "Nothing in view fits: the closest, " + closest->category + ", scores " +
                    format_score(closest->score) + ", under the threshold " +
                    format_score(threshold_) + "; the demand calls for " + wanted + ".";
  } else {
    r.explanation = "Nothing known is in view; the demand calls for " + wanted + ".";
  }
  if (!r.analysis.excluded.empty()) {
    std::string names;
    for (size_t k = 0; k < r.analysis.excluded.size(); ++k)
      names += (k ? ", " : "") + r.analysis.excluded[k];
    r.explanation += " It rules out " + names + ".";
  }
  return r;
}

}  // namespace cogddn::core
