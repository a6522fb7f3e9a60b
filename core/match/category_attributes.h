// The phrases the matcher's attribute route compares a demand with, per category: the category
// table's own affordances, then the plainer ones of assets/attributes.json ("lets daylight
// in", "holds liquids"), which the team wrote so that a demand in everyday words reaches a
// category even when no training instruction used them.
#pragma once

#include <string>
#include <vector>

#include "core/catalog/category_table.h"
#include "core/common/result.h"

namespace cogddn::core {

// Per category, in table order. `extra` false: the table's affordances only. An error names
// the file and entry (malformed JSON, an unknown category, a phrase that is not a string).
Result<std::vector<std::vector<std::string>>> category_attributes(const CategoryTable& table,
                                                                  bool extra = true);

}  // namespace cogddn::core
