#include "core/match/negation.h"

#include <algorithm>
#include <array>

#include "core/match/text.h"
#include "core/match/wordnet.h"

namespace cogddn::core {

namespace {

// Where a negation's scope ends: the next clause. "or" and "nor" keep it open ("not the
// sofa or the bed").
bool ends_scope(std::string_view w) {
  static constexpr std::array<std::string_view, 7> kBoundaries = {"and", "because", "but",  "since",
                                                                  "so",  "though",  "while"};
  return std::find(kBoundaries.begin(), kBoundaries.end(), w) != kBoundaries.end();
}

// How many words at `i` open a negation (0: none). "but" negates only after an
// all-quantifier ("anything but"); "no" not at a clause's start ("No, I need a pen").
size_t cue_length(const std::vector<std::string>& w, size_t i) {
  const std::string& a = w[i];
  const std::string b = i + 1 < w.size() ? w[i + 1] : "";
  if (a == "not" || a == "never" || a == "without" || a == "except" || a == "excluding") return 1;
  if (a == "no" && i > 0) return 1;
  if ((a == "other" || a == "rather") && b == "than") return 2;
  if ((a == "instead" && b == "of") || (a == "apart" && b == "from")) return 2;
  if (a == "but" && i > 0 &&
      (w[i - 1] == "anything" || w[i - 1] == "everything" || w[i - 1] == "all"))
    return 1;
  return 0;
}

// Clauses of a text: punctuation separates them.
std::vector<std::string> clauses(std::string_view text) {
  std::vector<std::string> out(1);
  for (char c : text) {
    if (c == ',' || c == ';' || c == '.' || c == '!' || c == '?' || c == ':')
      out.emplace_back();
    else
      out.back() += c;
  }
  return out;
}

}  // namespace

NegationParser::NegationParser(const CategoryTable& table, const WordNet* wordnet)
    : wordnet_(wordnet) {
  auto lemma = [&](const std::string& w) { return wordnet ? wordnet->lemma(w) : w; };
  for (const Category& c : table.all()) {
    const std::vector<std::string> words = tokenize(split_camel_case(c.name));
    std::string joined;
    for (const std::string& w : words) joined += w;
    std::vector<std::vector<std::string>> forms;
    if (words.size() <= 2) {
      std::vector<std::string> lemmas;
      for (const std::string& w : words) lemmas.push_back(lemma(w));
      forms.push_back(lemmas);
    }
    if (words.size() > 1) forms.push_back({lemma(joined)});
    if (wordnet && words.size() == 1)
      for (const std::string& synonym : wordnet->relations(words[0], 2).synonyms) {
        const std::vector<std::string> parts = tokenize(synonym);
        if (parts.empty() || parts.size() > 2) continue;
        std::vector<std::string> lemmas;
        for (const std::string& w : parts) lemmas.push_back(lemma(w));
        forms.push_back(lemmas);
      }
    for (auto& f : forms) names_.push_back({std::move(f), c.index});
  }
  // longer names first, so "dog bed" is DogBed and not Bed
  std::stable_sort(names_.begin(), names_.end(),
                   [](const Name& a, const Name& b) { return a.words.size() > b.words.size(); });
}

Exclusion NegationParser::parse(std::string_view demand) const {
  constexpr size_t kScopeWords = 6;
  Exclusion out;
  std::vector<std::string> kept;
  bool dropped = false;
  for (const std::string& clause : clauses(demand)) {
    const std::vector<std::string> w = tokenize(clause);
    std::vector<std::string> lemma(w);  // each token's base form, looked up once
    if (wordnet_)
      for (std::string& l : lemma) l = wordnet_->lemma(l);
    std::vector<bool> drop(w.size(), false);
    for (size_t i = 0; i < w.size(); ++i) {
      const size_t cue = cue_length(w, i);
      if (!cue) continue;
      for (size_t j = i + cue; j < w.size() && j < i + cue + kScopeWords && !ends_scope(w[j]);) {
        size_t matched = 0;
        for (const Name& name : names_) {
          if (j + name.words.size() > w.size()) continue;
          bool same = true;
          for (size_t k = 0; k < name.words.size() && same; ++k) {
            same = w[j + k] == name.words[k] || lemma[j + k] == name.words[k];
          }
          if (!same) continue;
          if (std::find(out.categories.begin(), out.categories.end(), name.category) ==
              out.categories.end())
            out.categories.push_back(name.category);
          matched = name.words.size();
          break;
        }
        if (!matched) {
          ++j;
          continue;
        }
        for (size_t k = 0; k < matched; ++k) drop[j + k] = true;
        j += matched;
      }
    }
    for (size_t i = 0; i < w.size(); ++i) {
      if (drop[i])
        dropped = true;
      else
        kept.push_back(w[i]);
    }
  }
  if (dropped)
    for (const std::string& w : kept) out.rest += (out.rest.empty() ? "" : " ") + w;
  return out;
}

}  // namespace cogddn::core
