// Demand text -> sparse TF-IDF vector. A demand's terms are its content lemmas, the bigrams
// of consecutive content lemmas, and (with WordNet) the lemmas of words WordNet relates to
// them at lower weights, so "blossoms" activates the "flower" feature training learned.
// The vocabulary and document frequencies come from the training texts only.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace cogddn::core {

class BinaryReader;
class BinaryWriter;
class WordNet;

// (feature id, value), ids ascending.
using SparseVector = std::vector<std::pair<uint32_t, float>>;
// A text's weighted terms before any vocabulary: (term, weight in (0, 1]), terms ascending.
using TermBag = std::vector<std::pair<std::string, double>>;

// Sparse vectors in a cache file (binary_io.h).
void write_sparse(BinaryWriter& w, const SparseVector& v);
SparseVector read_sparse(BinaryReader& r);

// Dot product of two id-sorted sparse vectors.
double dot(const SparseVector& a, const SparseVector& b);

// How text becomes terms; weights are per occurrence and combine by maximum.
struct FeatureOptions {
  bool lemmas = true;      // WordNet base forms; off: the lower-case token itself
  bool stop_words = true;  // drop function words (text.h)
  bool bigrams = true;     // consecutive content lemmas ("hold flower")
  double bigram_weight = 1.0;
  // WordNet expansion (needs a WordNet); 0 turns a group off
  int wordnet_senses = 2;
  double synonym_weight = 0.5;
  double similar_weight = 0.0;  // similar-to, verb group, see-also ("thirsty" -> "dry": off, CV)
  double derived_weight = 0.4;  // derivationally related forms
  double hypernym_weight = 0.3;
  double gloss_weight = 0.2;
};

class TextFeaturizer {
 public:
  // `wordnet` may be null (no lemmas, no expansion); it is process-wide and outlives this.
  TextFeaturizer(const FeatureOptions& options, const WordNet* wordnet)
      : options_(options), wordnet_(wordnet) {}
  TextFeaturizer() = default;

  // The weighted terms of a text; expensive the first time a word is met (WordNet).
  TermBag terms(std::string_view text) const;
  // The content lemmas of a text, in order (what bigrams and explanations use).
  std::vector<std::string> content_lemmas(std::string_view text) const;

  // Builds the vocabulary and IDF from the term bags of the training texts.
  void fit(const std::vector<TermBag>& documents);
  // TF-IDF over the fitted vocabulary, L2-normalised; terms training never saw are dropped.
  SparseVector vectorize(const TermBag& terms) const;
  SparseVector vectorize(std::string_view text) const { return vectorize(terms(text)); }
  // The share of a text's content-word mass (TF-IDF, squared) in words no training text used
  // as a word of its own (a word only a WordNet neighbour brought in counts as unknown):
  // 0.5 for "fly to the moon", whose "moon" nothing in a house says.
  double unknown_share(const TermBag& terms) const;

  size_t dimension() const { return idf_.size(); }

  // The fitted vocabulary and options, for the matcher's cache; `wordnet` as the constructor's.
  void save(BinaryWriter& w) const;
  void load(BinaryReader& r, const WordNet* wordnet);

 private:
  FeatureOptions options_;
  const WordNet* wordnet_ = nullptr;
  std::map<std::string, uint32_t, std::less<>> vocabulary_;
  std::vector<float> idf_;
  std::vector<uint8_t> word_;  // per vocabulary term: a training text used it as a word
  float unseen_idf_ = 1;       // the IDF of a term no training document has
};

}  // namespace cogddn::core
