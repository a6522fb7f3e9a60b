// Instruction -> categories data that the demand matcher trains and is evaluated on.
// Two file shapes are read:
//   DDN format    {"I need something to hold flowers.": ["Vase"], ...}
//   demands.json  {"version": 1, "seen": {instruction: [Category, ...]}, "unseen": {...},
//                  "outside": {"seen": [demand, ...], "unseen": [...]}}
// "outside" (optional) lists demands nothing in a house satisfies ("I want to climb a
// mountain"): training calibrates refusal on the seen ones, evaluation counts how many of the
// unseen ones are refused.
// A file spec may name a part: "demands.json:seen", "demands.json:unseen". Every category
// must be in the category table; errors name the file and the entry.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/catalog/category_table.h"
#include "core/common/result.h"

namespace cogddn::core {

// One demand and the categories that satisfy it (table names, no duplicates, never empty).
struct Instruction {
  std::string text;
  std::vector<std::string> categories;
};

class InstructionSet {
 public:
  InstructionSet() = default;
  InstructionSet(std::vector<Instruction> items, std::string source,
                 std::vector<std::string> outside = {})
      : items_(std::move(items)), source_(std::move(source)), outside_(std::move(outside)) {}

  // Loads "path" or "path:seen" / "path:unseen". A demands.json file needs its part named;
  // a DDN file has no parts.
  static Result<InstructionSet> load(const std::string& spec, const CategoryTable& table);
  // Parses file text; `part` picks "seen"/"unseen" of a demands.json document.
  static Result<InstructionSet> parse(std::string_view json_text, const std::string& source,
                                      const std::optional<std::string>& part,
                                      const CategoryTable& table);
  // The default training data: assets/demands.json's seen part.
  static Result<InstructionSet> builtin_seen(const CategoryTable& table);

  const std::vector<Instruction>& items() const { return items_; }
  size_t size() const { return items_.size(); }
  bool empty() const { return items_.empty(); }
  // Where the items came from ("demands.json:seen"), for messages and reports.
  const std::string& source() const { return source_; }
  // Demands nothing in a house satisfies, to be refused (demands.json's "outside" part).
  const std::vector<std::string>& outside() const { return outside_; }

 private:
  std::vector<Instruction> items_;
  std::string source_;
  std::vector<std::string> outside_;
};

// Splits "file.json:seen" into the path and the part; no part when the suffix is not one.
std::pair<std::string, std::optional<std::string>> split_part_spec(const std::string& spec);

}  // namespace cogddn::core
