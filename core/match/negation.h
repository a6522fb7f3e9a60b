// Categories a demand rules out by naming them after a negation: "somewhere to sit that
// isn't the bed", "anything but the couch", "not on the sofa or the chair". Only a category
// named in the negation's scope is ruled out; a negated state ("I can't sleep") rules out
// nothing, because the matcher cannot tell what it asks for instead.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/catalog/category_table.h"

namespace cogddn::core {

class WordNet;

struct Exclusion {
  std::vector<int> categories;  // table indices of the categories ruled out, in mention order
  std::string rest;  // the demand without the words that named them ("" when none was named)
};

class NegationParser {
 public:
  // Names come from the table (CamelCase split, "ArmChair" also as "armchair") and, with a
  // WordNet, from the synonyms of one-word names ("couch" for Sofa).
  NegationParser(const CategoryTable& table, const WordNet* wordnet);
  NegationParser() = default;

  Exclusion parse(std::string_view demand) const;

 private:
  struct Name {
    std::vector<std::string> words;  // lemmas, one or two
    int category = -1;
  };
  std::vector<Name> names_;
  const WordNet* wordnet_ = nullptr;
};

}  // namespace cogddn::core
