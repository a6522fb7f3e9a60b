#include "core/reason/openai/prompts.h"

#include <mutex>
#include <set>
#include <stdexcept>

#include "core/catalog/category_table.h"
#include "core/common/json_view.h"

namespace cogddn::core {

namespace {

const std::map<std::string, std::set<std::string>, std::less<>>& placeholders_by_role() {
  static const std::map<std::string, std::set<std::string>, std::less<>> kPlaceholders = {
      {"match", {"demand", "categories", "detections"}},
      {"explore",
       {"demand", "candidates", "detections", "free_space", "map", "memory", "obstacle", "examples",
        "actions"}},
      {"exploit",
       {"demand", "target", "detections", "free_space", "memory", "obstacle", "examples", "actions",
        "decision_rule", "decision_count"}},
      {"reflect",
       {"demand", "hindrance", "failed_process", "failed_description", "failed_reasoning",
        "failed_decision", "target_before", "detections_before", "free_space_before",
        "detections_now", "free_space_now", "memory", "actions"}},
      {"annotate", {"demand", "target", "expert_decision"}},
      {"repair", {"error", "format"}}};
  return kPlaceholders;
}

std::string trim_newlines(std::string s) {
  while (!s.empty() && (s.front() == '\n' || s.front() == '\r')) s.erase(s.begin());
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.pop_back();
  return s;
}

}  // namespace

Result<PromptTemplate> parse_prompt_template(std::string_view text, std::string_view role,
                                             const std::string& source) {
  const auto roles = placeholders_by_role();
  const auto known = roles.find(role);
  if (known == roles.end()) return Error{source, "no prompt role \"" + std::string(role) + "\""};
  PromptTemplate t;
  t.source = source;
  std::string* section = nullptr;
  bool has_user = false;
  size_t line_no = 0, at = 0;
  while (at <= text.size()) {
    size_t end = text.find('\n', at);
    if (end == std::string_view::npos) end = text.size();
    std::string line(text.substr(at, end - at));
    at = end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string where = source + ": line " + std::to_string(line_no);
    if (line == "[system]" || line == "[user]") {
      section = line == "[system]" ? &t.system : &t.user;
      if (!section->empty()) return Error{where, "a second " + line + " section"};
      has_user = has_user || line == "[user]";
      continue;
    }
    if (!section) {
      if (line.empty() || line[0] == '#') continue;
      return Error{where,
                   "text before the first [system] or [user] section (comments start with #)"};
    }
    for (size_t open = line.find("{{"); open != std::string::npos;
         open = line.find("{{", open + 2)) {
      const size_t close = line.find("}}", open);
      if (close == std::string::npos) return Error{where, "\"{{\" without a closing \"}}\""};
      const std::string name = line.substr(open + 2, close - open - 2);
      if (!known->second.count(name)) {
        std::string list;
        for (const std::string& k : known->second) list += (list.empty() ? "" : ", ") + k;
        return Error{where, "unknown placeholder {{" + name + "}} for the " + std::string(role) +
                                " prompt (known: " + list + ")"};
      }
    }
    *section += line + "\n";
  }
  if (!has_user) return Error{source, "no [user] section"};
  t.system = trim_newlines(t.system);
  t.user = trim_newlines(t.user);
  return t;
}

std::string render_prompt(const std::string& text, const PromptValues& values) {
  std::string out;
  size_t at = 0;
  while (true) {
    const size_t open = text.find("{{", at);
    if (open == std::string::npos) break;
    const size_t close = text.find("}}", open);
    if (close == std::string::npos) break;
    out.append(text, at, open - at);
    const std::string name = text.substr(open + 2, close - open - 2);
    auto it = values.find(name);
    if (it == values.end())
      throw std::invalid_argument("render_prompt: no value for {{" + name + "}}");
    out += it->second;
    at = close + 2;
  }
  out.append(text, at, std::string::npos);
  // An empty optional block (no map, no examples) leaves blank lines: fold runs of them.
  std::string folded;
  int newlines = 0;
  for (char c : out) {
    newlines = c == '\n' ? newlines + 1 : 0;
    if (newlines <= 2) folded += c;
  }
  while (!folded.empty() && (folded.back() == '\n' || folded.back() == ' ')) folded.pop_back();
  return folded;
}

Result<std::shared_ptr<const PromptSet>> PromptSet::load(const std::string& dir) {
  const std::string base = dir.empty() ? assets_dir() + "/prompts" : dir;
  auto set = std::shared_ptr<PromptSet>(new PromptSet());
  for (const auto& [role, _] : placeholders_by_role()) {
    const std::string path = base + "/" + role + ".txt";
    auto text = read_text_file(path);
    if (!text) return text.error();
    auto t = parse_prompt_template(*text, role, path);
    if (!t) return t.error();
    set->templates_[role] = std::move(t).value();
  }
  return std::shared_ptr<const PromptSet>(std::move(set));
}

const PromptTemplate& PromptSet::get(std::string_view name) const {
  auto it = templates_.find(name);
  if (it == templates_.end())
    throw std::invalid_argument("PromptSet::get: no template " + std::string(name));
  return it->second;
}

Result<std::shared_ptr<const PromptSet>> shared_prompt_set(const std::string& dir) {
  static std::mutex mu;
  static std::map<std::string, std::shared_ptr<const PromptSet>> loaded;
  std::lock_guard<std::mutex> lock(mu);
  if (auto it = loaded.find(dir); it != loaded.end()) return it->second;
  auto set = PromptSet::load(dir);
  if (!set) return set.error();
  loaded[dir] = *set;
  return *set;
}

}  // namespace cogddn::core
