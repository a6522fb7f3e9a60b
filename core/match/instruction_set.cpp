#include "core/match/instruction_set.h"

#include <algorithm>
#include <filesystem>

#include "core/common/json_view.h"

namespace cogddn::core {

namespace {

constexpr const char* kParts[] = {"seen", "unseen"};

bool is_demand_document(const Json& j) {
  return j.is_object() && (j.contains("seen") || j.contains("unseen")) && j.contains("version");
}

// Reads {instruction: [Category, ...]} at `v`; throws JsonError naming the entry.
std::vector<Instruction> read_mapping(const JsonView& v, const CategoryTable& table) {
  if (!v.is_object()) v.fail("expected an object {instruction: [Category, ...]}");
  std::vector<Instruction> out;
  for (auto it = v.raw().begin(); it != v.raw().end(); ++it) {
    const JsonView entry(it.value(), v.path() + "[\"" + it.key() + "\"]");
    Instruction ins;
    ins.text = it.key();
    if (ins.text.find_first_not_of(" \t\r\n") == std::string::npos)
      entry.fail("the instruction text is empty");
    if (!entry.is_array()) entry.fail("expected a list of categories");
    if (entry.size() == 0) entry.fail("lists no category");
    for (size_t i = 0; i < entry.size(); ++i) {
      const JsonView item = entry.at(i);
      const std::string name = item.str();
      if (!table.find(name)) item.fail("unknown category \"" + name + "\"");
      // DDN's own files repeat a category now and then; once is enough
      if (std::find(ins.categories.begin(), ins.categories.end(), name) == ins.categories.end())
        ins.categories.push_back(name);
    }
    out.push_back(std::move(ins));
  }
  return out;
}

}  // namespace

std::pair<std::string, std::optional<std::string>> split_part_spec(const std::string& spec) {
  const size_t colon = spec.rfind(':');
  if (colon == std::string::npos) return {spec, std::nullopt};
  const std::string suffix = spec.substr(colon + 1);
  for (const char* part : kParts)
    if (suffix == part) return {spec.substr(0, colon), suffix};
  return {spec, std::nullopt};
}

Result<InstructionSet> InstructionSet::parse(std::string_view json_text, const std::string& source,
                                             const std::optional<std::string>& part,
                                             const CategoryTable& table) {
  auto json = parse_json_text(json_text, source);
  if (!json) return json.error();
  const std::string label = part ? source + ":" + *part : source;
  try {
    const Json& root = *json;
    if (is_demand_document(root)) {
      const JsonView doc(root, "");
      const long version = doc["version"].integer();
      if (version != 1) doc["version"].fail("unsupported version " + std::to_string(version));
      if (!part)
        return Error{source, "a demand set has parts \"seen\" and \"unseen\": name one as " +
                                 std::filesystem::path(source).filename().string() + ":seen"};
      std::vector<std::string> outside;
      if (doc.has("outside") && doc["outside"].has(part->c_str())) {
        const JsonView list = doc["outside"][part->c_str()];
        if (!list.is_array()) list.fail("expected a list of demands");
        for (size_t i = 0; i < list.size(); ++i) outside.push_back(list.at(i).str());
      }
      return InstructionSet(read_mapping(doc[part->c_str()], table), label, std::move(outside));
    }
    if (part)
      return Error{source, "a DDN-format file has no part \"" + *part + "\"; drop the suffix"};
    return InstructionSet(read_mapping(JsonView(root, ""), table), label);
  } catch (const JsonError& e) {
    return e.error().within(source);
  }
}

Result<InstructionSet> InstructionSet::load(const std::string& spec, const CategoryTable& table) {
  auto [path, part] = split_part_spec(spec);
  auto text = read_text_file(path);
  if (!text) return text.error();
  return parse(*text, path, part, table);
}

Result<InstructionSet> InstructionSet::builtin_seen(const CategoryTable& table) {
  return load(assets_dir() + "/demands.json:seen", table);
}

}  // namespace cogddn::core
