#include "core/reason/openai/reply_parser.h"

#include <algorithm>
#include <cctype>

#include "core/common/json_view.h"
#include "core/kb/sharegpt_export.h"

namespace cogddn::core {

namespace {

std::string trim(std::string_view s) {
  size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return std::string(s.substr(a, b - a));
}

// Removes every <think>...</think> block (reasoning models served by Ollama or llama.cpp);
// an unclosed one is removed to the end.
std::string without_think_blocks(std::string_view s) {
  std::string out;
  size_t at = 0;
  while (at < s.size()) {
    const size_t open = s.find("<think>", at);
    if (open == std::string_view::npos) {
      out.append(s.substr(at));
      break;
    }
    out.append(s.substr(at, open - at));
    const size_t close = s.find("</think>", open);
    if (close == std::string_view::npos) break;
    at = close + 8;
  }
  return out;
}

// The end of the JSON object that starts at `open` ("{"), honouring strings; npos if unclosed.
size_t matching_brace(std::string_view s, size_t open) {
  int depth = 0;
  bool in_string = false, escaped = false;
  for (size_t i = open; i < s.size(); ++i) {
    const char c = s[i];
    if (in_string) {
      if (escaped)
        escaped = false;
      else if (c == '\\')
        escaped = true;
      else if (c == '"')
        in_string = false;
      continue;
    }
    if (c == '"')
      in_string = true;
    else if (c == '{')
      ++depth;
    else if (c == '}' && --depth == 0)
      return i;
  }
  return std::string_view::npos;
}

std::string letters_lower(std::string_view s) {
  std::string out;
  for (char c : s)
    if (std::isalnum(static_cast<unsigned char>(c)))
      out += char(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::string allowed_text(const std::vector<Action>& allowed) {
  std::string out;
  for (Action a : allowed) out += (out.empty() ? "" : ", ") + std::string(action_name(a));
  return out;
}

// Checks and cuts a decision against the contract.
Status check_decision(std::vector<Action>& decision, const std::vector<std::string>& names,
                      const ThoughtContract& c) {
  decision.clear();
  for (size_t i = 0; i < names.size(); ++i) {
    const auto a = parse_action(names[i]);
    if (!a || std::find(c.allowed.begin(), c.allowed.end(), *a) == c.allowed.end())
      return Error{"decision[" + std::to_string(i) + "]",
                   "\"" + names[i] + "\" is not an action the " + c.role + " role may take (" +
                       allowed_text(c.allowed) + ")"};
    decision.push_back(*a);
  }
  if (decision.empty()) return Error{"decision", "is empty: give at least one action"};
  if (int(decision.size()) > c.max_actions) decision.resize(size_t(c.max_actions));
  return Ok{};
}

Result<Json> parse_object(std::string_view reply) {
  const std::string text = extract_json_text(reply);
  if (text.empty()) return Error{"reply", "is empty"};
  auto j = parse_json_text(text, "reply");
  if (!j) return j.error();
  if (!j->is_object()) return Error{"reply", "is not a JSON object"};
  return j;
}

std::vector<std::string> string_list(const JsonView& v) {
  std::vector<std::string> out;
  for (size_t i = 0; i < v.size(); ++i) out.push_back(v.at(i).str());
  return out;
}

}  // namespace

std::string extract_json_text(std::string_view reply) {
  std::string text = without_think_blocks(reply);
  const size_t fence = text.find("```");
  if (fence != std::string::npos) {
    size_t body = text.find('\n', fence);
    body = body == std::string::npos ? fence + 3 : body + 1;
    const size_t close = text.find("```", body);
    text = text.substr(body, close == std::string::npos ? std::string::npos : close - body);
  }
  const size_t open = text.find('{');
  if (open == std::string::npos) return trim(text);
  const size_t close = matching_brace(text, open);
  if (close == std::string::npos) return trim(text.substr(open));
  return text.substr(open, close - open + 1);
}

Result<ParsedThought> parse_thought_reply(std::string_view reply, const ThoughtContract& c) {
  auto j = parse_object(reply);
  if (!j) return j.error();
  ParsedThought t;
  try {
    const JsonView v(*j, "");
    t.description = v["description"].str();
    t.reasoning = v["reasoning"].str();
    const JsonView d = v["decision"];
    std::vector<std::string> names;
    if (d.raw().is_string())
      names = {d.str()};  // a lone action is accepted as a list of one
    else
      names = string_list(d);
    if (auto ok = check_decision(t.decision, names, c); !ok) return ok.error();
    if (c.selects_object)
      if (auto s = v.get("selected_object")) {
        const long n = s->integer();
        if (n < 1 || n > c.detections)
          s->fail("object " + std::to_string(n) +
                  " was not listed (the objects are numbered 1 to " + std::to_string(c.detections) +
                  ")");
        t.selected_object = int(n - 1);
      }
  } catch (const JsonError& e) {
    return e.error();
  }
  if (t.description.empty()) return Error{"description", "is empty"};
  if (t.reasoning.empty()) return Error{"reasoning", "is empty"};
  return t;
}

Result<ParsedThought> parse_sharegpt_thought(std::string_view reply, const ThoughtContract& c) {
  // The labelled lines may come fenced or after a <think> block, like JSON replies.
  std::string text = without_think_blocks(reply);
  if (const size_t fence = text.find("```"); fence != std::string::npos) {
    const size_t body = text.find('\n', fence);
    const size_t close = body == std::string::npos ? std::string::npos : text.find("```", body);
    if (body != std::string::npos)
      text = text.substr(body + 1, close == std::string::npos ? close : close - body - 1);
  }
  auto answer = parse_sharegpt_answer(trim(text));
  if (!answer) return answer.error();
  ParsedThought t;
  t.description = answer->description;
  t.reasoning = answer->reasoning;
  std::vector<std::string> names;
  for (Action a : answer->decision) names.emplace_back(action_name(a));
  if (auto ok = check_decision(t.decision, names, c); !ok) return ok.error();
  t.box = answer->done_box;
  return t;
}

Result<ParsedMatch> parse_match_reply(std::string_view reply, size_t detections,
                                      const CategoryTable& table) {
  auto j = parse_object(reply);
  if (!j) return j.error();
  ParsedMatch m;
  try {
    const JsonView v(*j, "");
    m.attributes = string_list(v["attributes"]);
    for (const std::string& name : string_list(v["candidates"])) {
      const std::string key = letters_lower(name);
      for (const Category& cat : table.all())
        if (letters_lower(cat.name) == key &&
            std::find(m.candidates.begin(), m.candidates.end(), cat.name) == m.candidates.end())
          m.candidates.push_back(cat.name);
    }
    const JsonView matched = v["matched"];
    for (size_t i = 0; i < matched.size(); ++i) {
      const long n = matched.at(i).integer();
      if (n < 1 || size_t(n) > detections)
        matched.at(i).fail(detections == 0
                               ? "no objects are in view, so nothing can be matched: use []"
                               : "object " + std::to_string(n) +
                                     " was not listed (the objects are numbered 1 to " +
                                     std::to_string(detections) + ")");
      if (std::find(m.matched.begin(), m.matched.end(), size_t(n - 1)) == m.matched.end())
        m.matched.push_back(size_t(n - 1));
    }
    if (auto e = v.get("explanation")) m.explanation = e->str();
  } catch (const JsonError& e) {
    return e.error();
  }
  return m;
}

Result<ParsedAnnotation> parse_annotation_reply(std::string_view reply) {
  auto j = parse_object(reply);
  if (!j) return j.error();
  ParsedAnnotation a;
  try {
    const JsonView v(*j, "");
    a.description = v["description"].str();
    a.reasoning = v["reasoning"].str();
  } catch (const JsonError& e) {
    return e.error();
  }
  if (trim(a.description).empty()) return Error{"description", "is empty"};
  if (trim(a.reasoning).empty()) return Error{"reasoning", "is empty"};
  return a;
}

}  // namespace cogddn::core
