#include "core/match/text.h"

#include <algorithm>
#include <array>
#include <cctype>

namespace cogddn::core {

namespace {

bool is_word_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0;
}
char lower(char c) {
  return char(std::tolower(static_cast<unsigned char>(c)));
}

// Contractions as they are typed, with and without the apostrophe a phone drops.
struct Contraction {
  std::string_view written;
  std::string_view expanded;
};
constexpr Contraction kContractions[] = {
    {"i'm", "i am"},         {"im", "i am"},          {"can't", "can not"},
    {"cant", "can not"},     {"won't", "will not"},   {"wont", "will not"},
    {"don't", "do not"},     {"dont", "do not"},      {"doesn't", "does not"},
    {"doesnt", "does not"},  {"didn't", "did not"},   {"didnt", "did not"},
    {"isn't", "is not"},     {"aren't", "are not"},   {"wasn't", "was not"},
    {"haven't", "have not"}, {"i've", "i have"},      {"ive", "i have"},
    {"i'd", "i would"},      {"i'll", "i will"},      {"it's", "it is"},
    {"that's", "that is"},   {"there's", "there is"}, {"let's", "let us"},
    {"we're", "we are"},     {"you're", "you are"},   {"they're", "they are"},
    {"what's", "what is"},
};

// Sorted for binary search; function words, pronouns, auxiliaries and the framing words
// of a request ("i need something to ..."), none of which tells objects apart.
constexpr std::array<std::string_view, 95> kStopWords = {
    "a",        "about", "after", "all",    "also",    "am",     "an",    "and",     "any",
    "anything", "are",   "as",    "at",     "be",      "been",   "being", "but",     "by",
    "can",      "could", "did",   "do",     "does",    "doing",  "for",   "from",    "get",
    "going",    "got",   "had",   "has",    "have",    "having", "he",    "her",     "here",
    "him",      "his",   "how",   "i",      "if",      "in",     "into",  "is",      "it",
    "its",      "just",  "let",   "like",   "looking", "may",    "me",    "might",   "mine",
    "more",     "must",  "my",    "myself", "need",    "of",     "or",    "our",     "please",
    "really",   "s",     "shall", "she",    "should",  "so",     "some",  "someone", "something",
    "that",     "the",   "their", "them",   "then",    "there",  "these", "they",    "this",
    "those",    "to",    "us",    "very",   "want",    "was",    "we",    "were",    "what",
    "which",    "will",  "with",  "would",  "you",
};

void append_token(std::string token, std::vector<std::string>& out) {
  if (token.empty()) return;
  for (const Contraction& c : kContractions) {
    if (token != c.written) continue;
    const size_t space = c.expanded.find(' ');
    out.emplace_back(c.expanded.substr(0, space));
    out.emplace_back(c.expanded.substr(space + 1));
    return;
  }
  // possessive and remaining clitics carry nothing ("mom's", "we'd")
  const size_t apostrophe = token.find('\'');
  if (apostrophe != std::string::npos) token.resize(apostrophe);
  if (!token.empty()) out.push_back(std::move(token));
}

}  // namespace

std::vector<std::string> tokenize(std::string_view text) {
  std::vector<std::string> out;
  std::string token;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    // an apostrophe (ASCII or the UTF-8 right single quote) inside a word stays in it
    const bool ascii_quote = c == '\'';
    const bool utf8_quote = i + 2 < text.size() && (unsigned char)c == 0xE2 &&
                            (unsigned char)text[i + 1] == 0x80 &&
                            (unsigned char)text[i + 2] == 0x99;
    if (is_word_char(c)) {
      token += lower(c);
    } else if ((ascii_quote || utf8_quote) && !token.empty()) {
      token += '\'';
      if (utf8_quote) i += 2;
    } else {
      append_token(std::move(token), out);
      token.clear();
    }
  }
  append_token(std::move(token), out);
  return out;
}

bool is_stop_word(std::string_view word) {
  return std::binary_search(kStopWords.begin(), kStopWords.end(), word);
}

std::string split_camel_case(std::string_view name) {
  std::string out;
  for (size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    const bool upper = std::isupper(static_cast<unsigned char>(c)) != 0;
    if (upper && i > 0) {
      const bool prev_lower = std::islower(static_cast<unsigned char>(name[i - 1])) != 0;
      const bool next_lower =
          i + 1 < name.size() && std::islower(static_cast<unsigned char>(name[i + 1])) != 0;
      const bool prev_upper = std::isupper(static_cast<unsigned char>(name[i - 1])) != 0;
      // a word starts after a lower-case letter, or at the last capital of an acronym
      if (prev_lower || (prev_upper && next_lower)) out += ' ';
    }
    out += lower(c);
  }
  return out;
}

}  // namespace cogddn::core
