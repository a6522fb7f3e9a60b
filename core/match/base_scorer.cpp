#include "core/match/base_scorer.h"

#include <algorithm>

#include "core/common/binary_io.h"
#include "core/match/text.h"

namespace cogddn::core {

std::string category_description(const Category& category,
                                 const std::vector<std::string>& attributes) {
  std::string text = split_camel_case(category.name);
  for (const std::string& a : attributes) text += ". " + a;
  return text;
}

BaseScorer BaseScorer::train(const ScorerData& data, const std::vector<size_t>& rows,
                             TextFeaturizer featurizer, const BaseScorerOptions& options) {
  BaseScorer s;
  s.options_ = options;
  s.classes_ = int(data.description_terms.size());
  std::vector<TermBag> vocabulary_documents;
  for (size_t r : rows) vocabulary_documents.push_back(data.instruction_terms[r]);
  vocabulary_documents.insert(vocabulary_documents.end(), data.description_terms.begin(),
                              data.description_terms.end());
  featurizer.fit(vocabulary_documents);
  s.featurizer_ = std::move(featurizer);

  std::vector<LabelledVector> examples;
  s.postings_.resize(s.featurizer_.dimension());
  for (size_t r : rows) {
    LabelledVector ex;
    ex.features = s.featurizer_.vectorize(data.instruction_terms[r]);
    ex.labels = data.labels[r];
    const auto doc = uint32_t(s.instruction_labels_.size());
    for (const auto& [f, value] : ex.features) s.postings_[f].emplace_back(doc, value);
    s.instruction_labels_.push_back(ex.labels);
    examples.push_back(std::move(ex));
  }
  for (size_t c = 0; c < data.description_terms.size(); ++c) {
    s.descriptions_.push_back(s.featurizer_.vectorize(data.description_terms[c]));
    if (options.category_example_weight > 0)
      examples.push_back({s.descriptions_.back(), {int(c)}, options.category_example_weight});
  }
  s.attribute_postings_.resize(s.featurizer_.dimension());
  for (size_t c = 0; c < data.attribute_terms.size(); ++c)
    for (size_t a = 0; a < data.attribute_terms[c].size(); ++a) {
      const SparseVector x = s.featurizer_.vectorize(data.attribute_terms[c][a]);
      const auto slot = uint32_t(s.attribute_of_.size());
      s.attribute_of_.emplace_back(int(c), int(a));
      for (const auto& [f, value] : x) s.attribute_postings_[f].emplace_back(slot, value);
      if (options.attribute_example_weight > 0)
        examples.push_back({x, {int(c)}, options.attribute_example_weight});
    }
  s.linear_ = LinearModel::train(examples, s.featurizer_.dimension(), s.classes_, options.linear);
  return s;
}

namespace {

void write_postings(BinaryWriter& w,
                    const std::vector<std::vector<std::pair<uint32_t, float>>>& p) {
  w.pod(uint64_t(p.size()));
  for (const auto& list : p) write_sparse(w, list);
}

std::vector<std::vector<std::pair<uint32_t, float>>> read_postings(BinaryReader& r) {
  std::vector<std::vector<std::pair<uint32_t, float>>> p(size_t(r.pod<uint64_t>()));
  for (auto& list : p) list = read_sparse(r);
  return p;
}

}  // namespace

void BaseScorer::save(BinaryWriter& w) const {
  w.pod(options_);
  featurizer_.save(w);
  linear_.save(w);
  write_postings(w, postings_);
  w.pod(uint64_t(instruction_labels_.size()));
  for (const std::vector<int>& labels : instruction_labels_) w.pods(labels);
  write_postings(w, descriptions_);
  write_postings(w, attribute_postings_);
  w.pod(uint64_t(attribute_of_.size()));
  for (const auto& [c, a] : attribute_of_) w.pod(c), w.pod(a);
  w.pod(classes_);
}

void BaseScorer::load(BinaryReader& r, const WordNet* wordnet) {
  options_ = r.pod<BaseScorerOptions>();
  featurizer_.load(r, wordnet);
  linear_.load(r);
  postings_ = read_postings(r);
  instruction_labels_.resize(size_t(r.pod<uint64_t>()));
  for (std::vector<int>& labels : instruction_labels_) labels = r.pods<int>();
  descriptions_ = read_postings(r);
  attribute_postings_ = read_postings(r);
  attribute_of_.resize(size_t(r.pod<uint64_t>()));
  for (auto& [c, a] : attribute_of_) c = r.pod<int>(), a = r.pod<int>();
  classes_ = r.pod<int>();
}

CategoryEvidence BaseScorer::evidence(const TermBag& terms) const {
  CategoryEvidence e = evidence(vectorize(terms));
  e.unknown = featurizer_.unknown_share(terms);
  return e;
}

CategoryEvidence BaseScorer::evidence(const SparseVector& demand) const {
  const size_t n = size_t(classes_);
  CategoryEvidence e;
  e.linear = linear_.scores(demand);
  e.neighbour_max.assign(n, 0.0);
  e.neighbour_vote.assign(n, 0.0);
  e.description.assign(n, 0.0);
  e.attribute.assign(n, 0.0);
  e.attribute_index.assign(n, -1);

  std::vector<double> similarity(instruction_labels_.size(), 0.0);
  for (const auto& [f, value] : demand)
    for (const auto& [doc, doc_value] : postings_[f]) similarity[doc] += double(value) * doc_value;
  std::vector<std::pair<double, uint32_t>> ranked;
  for (size_t i = 0; i < similarity.size(); ++i) {
    if (similarity[i] <= 0) continue;
    ranked.emplace_back(similarity[i], uint32_t(i));
    for (int c : instruction_labels_[i])
      e.neighbour_max[size_t(c)] = std::max(e.neighbour_max[size_t(c)], similarity[i]);
  }
  const size_t votes = std::min(ranked.size(), size_t(std::max(1, options_.neighbour_votes)));
  std::partial_sort(ranked.begin(), ranked.begin() + long(votes), ranked.end(),
                    [](const auto& a, const auto& b) {
                      return a.first != b.first ? a.first > b.first : a.second < b.second;
                    });
  double total = 0;
  for (size_t k = 0; k < votes; ++k) total += ranked[k].first;
  if (total > 0)
    for (size_t k = 0; k < votes; ++k)
      for (int c : instruction_labels_[ranked[k].second])
        e.neighbour_vote[size_t(c)] += ranked[k].first / total;
  for (size_t c = 0; c < n; ++c) e.description[c] = dot(demand, descriptions_[c]);
  std::vector<double> cosine(attribute_of_.size(), 0.0);
  for (const auto& [f, value] : demand)
    for (const auto& [slot, slot_value] : attribute_postings_[f])
      cosine[slot] += double(value) * slot_value;
  for (size_t slot = 0; slot < cosine.size(); ++slot) {
    const auto [c, a] = attribute_of_[slot];
    if (cosine[slot] > e.attribute[size_t(c)]) {
      e.attribute[size_t(c)] = cosine[slot];
      e.attribute_index[size_t(c)] = a;
    }
  }
  return e;
}

}  // namespace cogddn::core
