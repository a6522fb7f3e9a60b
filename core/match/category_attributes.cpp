#include "core/match/category_attributes.h"

#include <algorithm>

#include "core/common/json_view.h"

namespace cogddn::core {

Result<std::vector<std::vector<std::string>>> category_attributes(const CategoryTable& table,
                                                                  bool extra) {
  std::vector<std::vector<std::string>> out;
  for (const Category& c : table.all()) out.push_back(c.affordances);
  if (!extra) return out;
  const std::string path = assets_dir() + "/attributes.json";
  auto json = read_json_file(path);
  if (!json) return json.error();
  try {
    const JsonView doc(*json, path);
    if (doc["version"].integer() != 1) doc["version"].fail("unsupported version");
    const JsonView attributes = doc["attributes"];
    if (!attributes.is_object()) attributes.fail("expected an object {Category: [phrase, ...]}");
    for (auto it = attributes.raw().begin(); it != attributes.raw().end(); ++it) {
      const JsonView phrases = attributes[it.key().c_str()];
      const Category* c = table.find(it.key());
      if (!c) phrases.fail("unknown category");
      std::vector<std::string>& list = out[size_t(c->index)];
      for (size_t k = 0; k < phrases.size(); ++k) {
        const std::string phrase = phrases.at(k).str();
        if (std::find(list.begin(), list.end(), phrase) == list.end()) list.push_back(phrase);
      }
    }
  } catch (const JsonError& e) {
    return e.error();
  }
  return out;
}

}  // namespace cogddn::core
