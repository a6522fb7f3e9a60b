// The matcher's uncalibrated evidence for every category, from four sources trained on one
// instruction list: a linear classifier over the demand's features, its nearest training
// instructions, the similarity of the demand to each category's own description (name and
// affordances from the category table), and to its closest single affordance (the attribute
// route: a demand whose words no instruction used still reaches a category through what the
// category affords). The calibrator turns these into probabilities.
#pragma once

#include <vector>

#include "core/catalog/category_table.h"
#include "core/match/features.h"
#include "core/match/linear_model.h"

namespace cogddn::core {

struct BaseScorerOptions {
  LinearOptions linear;
  // category descriptions join training as examples of this weight (0: never)
  double category_example_weight = 0.5;
  // each attribute phrase joins training as an example of its category, at this weight
  double attribute_example_weight = 1.0;
  int neighbour_votes = 10;  // nearest instructions whose labels vote
};

// Training material with its text already turned into terms, so that cross-validation
// folds share the (WordNet-bound) term extraction.
struct ScorerData {
  std::vector<TermBag> instruction_terms;
  std::vector<std::vector<int>> labels;               // category indices of each instruction
  std::vector<TermBag> description_terms;             // one per category, in table order
  std::vector<std::vector<TermBag>> attribute_terms;  // each category's affordances
};

// Per-category evidence for one demand, each vector indexed like the category table.
struct CategoryEvidence {
  std::vector<double> linear;          // classifier score (logit or log-probability)
  std::vector<double> neighbour_max;   // best cosine of a training instruction with c
  std::vector<double> neighbour_vote;  // cosine-weighted share of the top votes for c
  std::vector<double> description;     // cosine with the category's own description
  std::vector<double> attribute;       // best cosine with one of the category's affordances
  std::vector<int> attribute_index;    // which affordance that was (-1: none shares a word)
  double unknown = 0;                  // the demand's unknown_share (features.h), all categories
};

class BaseScorer {
 public:
  // Trains on the instructions `rows` of `data`; `featurizer` brings the term options and
  // WordNet and is fitted here on those rows and the descriptions.
  static BaseScorer train(const ScorerData& data, const std::vector<size_t>& rows,
                          TextFeaturizer featurizer, const BaseScorerOptions& options);

  // Every category's evidence for a vectorised demand.
  CategoryEvidence evidence(const SparseVector& demand) const;
  // The same from the demand's terms, with the share of its words this scorer never saw.
  CategoryEvidence evidence(const TermBag& terms) const;
  // A demand's terms over this scorer's vocabulary.
  SparseVector vectorize(const TermBag& terms) const { return featurizer_.vectorize(terms); }
  const TextFeaturizer& featurizer() const { return featurizer_; }

  // Everything evidence() needs, for the matcher's cache.
  void save(BinaryWriter& w) const;
  void load(BinaryReader& r, const WordNet* wordnet);

 private:
  BaseScorerOptions options_;
  TextFeaturizer featurizer_;
  LinearModel linear_;
  // inverted index of training instructions: feature -> (instruction, value)
  std::vector<std::vector<std::pair<uint32_t, float>>> postings_;
  std::vector<std::vector<int>> instruction_labels_;
  std::vector<SparseVector> descriptions_;
  // inverted index of every category's attribute phrases: feature -> (slot, value); a slot
  // is one phrase, attribute_of_[slot] = (category, its index among the category's)
  std::vector<std::vector<std::pair<uint32_t, float>>> attribute_postings_;
  std::vector<std::pair<int, int>> attribute_of_;
  int classes_ = 0;
};

// The description text of a category: its name in words and its attributes
// (category_attributes.h).
std::string category_description(const Category& category,
                                 const std::vector<std::string>& attributes);

}  // namespace cogddn::core
