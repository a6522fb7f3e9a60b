#include "core/match/features.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "core/common/binary_io.h"
#include "core/match/text.h"
#include "core/match/wordnet.h"

namespace cogddn::core {

namespace {

void add_term(std::map<std::string, double>& terms, const std::string& term, double weight) {
  if (weight <= 0 || term.empty()) return;
  double& w = terms[term];
  w = std::max(w, weight);
}

}  // namespace

void write_sparse(BinaryWriter& w, const SparseVector& v) {
  w.pod(uint64_t(v.size()));
  for (const auto& [id, value] : v) w.pod(id), w.pod(value);
}

SparseVector read_sparse(BinaryReader& r) {
  SparseVector v(size_t(r.pod<uint64_t>()));
  for (auto& [id, value] : v) id = r.pod<uint32_t>(), value = r.pod<float>();
  return v;
}

void TextFeaturizer::save(BinaryWriter& w) const {
  w.pod(options_);
  w.pod(uint64_t(vocabulary_.size()));
  for (const auto& [term, id] : vocabulary_) w.str(term), w.pod(id);
  w.pods(idf_);
  w.pods(word_);
  w.pod(unseen_idf_);
}

void TextFeaturizer::load(BinaryReader& r, const WordNet* wordnet) {
  options_ = r.pod<FeatureOptions>();
  wordnet_ = wordnet;
  vocabulary_.clear();
  for (auto n = r.pod<uint64_t>(); n > 0; --n) {
    std::string term = r.str();
    vocabulary_.emplace(std::move(term), r.pod<uint32_t>());
  }
  idf_ = r.pods<float>();
  word_ = r.pods<uint8_t>();
  unseen_idf_ = r.pod<float>();
}

double dot(const SparseVector& a, const SparseVector& b) {
  double sum = 0;
  size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (a[i].first == b[j].first)
      sum += double(a[i++].second) * double(b[j++].second);
    else if (a[i].first < b[j].first)
      ++i;
    else
      ++j;
  }
  return sum;
}

void TextFeaturizer::fit(const std::vector<TermBag>& documents) {
  vocabulary_.clear();
  idf_.clear();
  std::map<std::string, int> document_frequency;
  std::set<std::string> words;
  for (const TermBag& doc : documents)
    for (const auto& [term, weight] : doc) {
      document_frequency[term]++;
      if (weight >= 1 && term.find(' ') == std::string::npos) words.insert(term);
    }
  word_.clear();
  const double n = double(documents.size());
  for (const auto& [term, df] : document_frequency) {
    vocabulary_.emplace(term, uint32_t(idf_.size()));
    idf_.push_back(float(std::log((n + 1) / (df + 1)) + 1));
    word_.push_back(words.count(term) ? 1 : 0);
  }
  unseen_idf_ = float(std::log(n + 1) + 1);
}

std::vector<std::string> TextFeaturizer::content_lemmas(std::string_view text) const {
  std::vector<std::string> out;
  for (const std::string& token : tokenize(text)) {
    if (options_.stop_words && is_stop_word(token)) continue;
    std::string lemma = options_.lemmas && wordnet_ ? wordnet_->lemma(token) : token;
    if (options_.stop_words && is_stop_word(lemma)) continue;
    out.push_back(std::move(lemma));
  }
  return out;
}

TermBag TextFeaturizer::terms(std::string_view text) const {
  std::map<std::string, double> terms;
  const std::vector<std::string> lemmas = content_lemmas(text);
  for (const std::string& lemma : lemmas) add_term(terms, lemma, 1.0);
  if (options_.bigrams)
    for (size_t i = 1; i < lemmas.size(); ++i)
      add_term(terms, lemmas[i - 1] + " " + lemmas[i], options_.bigram_weight);
  if (!wordnet_ || options_.wordnet_senses <= 0) return TermBag(terms.begin(), terms.end());

  // related words are phrases ("drinking vessel"): each of their content lemmas counts
  // WordNet's own entries are base forms already; only phrases and glosses need lemmas
  auto add_related = [&](const std::vector<std::string>& phrases, double weight, bool base_forms) {
    if (weight <= 0) return;
    for (const std::string& phrase : phrases) {
      if (base_forms && phrase.find(' ') == std::string::npos) {
        if (!(options_.stop_words && is_stop_word(phrase))) add_term(terms, phrase, weight);
        continue;
      }
      for (const std::string& lemma : content_lemmas(phrase)) add_term(terms, lemma, weight);
    }
  };
  const std::set<std::string> unique(lemmas.begin(), lemmas.end());
  for (const std::string& lemma : unique) {
    const WordRelations rel = wordnet_->relations(lemma, options_.wordnet_senses);
    add_related(rel.synonyms, options_.synonym_weight, true);
    add_related(rel.similar, options_.similar_weight, true);
    add_related(rel.derived, options_.derived_weight, true);
    add_related(rel.hypernyms, options_.hypernym_weight, true);
    add_related(rel.gloss, options_.gloss_weight, false);
  }
  return TermBag(terms.begin(), terms.end());
}

double TextFeaturizer::unknown_share(const TermBag& terms) const {
  double unknown = 0, all = 0;
  for (const auto& [term, weight] : terms) {
    if (weight < 1 || term.find(' ') != std::string::npos) continue;  // a content word only
    auto it = vocabulary_.find(term);
    const double idf = it == vocabulary_.end() ? unseen_idf_ : idf_[it->second];
    all += idf * idf;
    if (it == vocabulary_.end() || !word_[it->second]) unknown += idf * idf;
  }
  return all > 0 ? unknown / all : 0;
}

SparseVector TextFeaturizer::vectorize(const TermBag& terms) const {
  SparseVector v;
  for (const auto& [term, weight] : terms) {
    auto it = vocabulary_.find(term);
    if (it == vocabulary_.end()) continue;
    v.emplace_back(it->second, float(weight * idf_[it->second]));
  }
  std::sort(v.begin(), v.end());
  double norm = 0;
  for (const auto& [id, value] : v) norm += double(value) * value;
  if (norm > 0) {
    const float inv = float(1 / std::sqrt(norm));
    for (auto& [id, value] : v) value *= inv;
  }
  return v;
}

}  // namespace cogddn::core
