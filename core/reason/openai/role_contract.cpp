#include "core/reason/openai/role_contract.h"

namespace cogddn::core {

namespace {

const std::vector<Action> kMoves = {Action::MoveAhead, Action::RotateLeft, Action::RotateRight,
                                    Action::LookUp, Action::LookDown};

Json text_property() {
  return {{"type", "string"}};
}

Json action_names(const std::vector<Action>& allowed) {
  Json names = Json::array();
  for (Action a : allowed) names.push_back(std::string(action_name(a)));
  return names;
}

Json strict_object(Json properties) {
  Json required = Json::array();
  for (const auto& [name, _] : properties.items()) required.push_back(name);
  return {{"type", "object"},
          {"properties", std::move(properties)},
          {"required", std::move(required)},
          {"additionalProperties", false}};
}

}  // namespace

ThoughtContract explore_contract(int detections) {
  return {"explore", kMoves, 8, false, detections};
}

ThoughtContract exploit_contract(int detections, bool single_action) {
  std::vector<Action> all(kAllActions.begin(), kAllActions.end());
  return {"exploit", all, single_action ? 1 : 8, true, detections};
}

ThoughtContract reflect_contract(int detections) {
  return {"reflect", kMoves, 6, false, detections};
}

Json thought_schema(const ThoughtContract& c) {
  Json properties = {
      {"description", text_property()},
      {"reasoning", text_property()},
      {"decision",
       {{"type", "array"}, {"items", {{"type", "string"}, {"enum", action_names(c.allowed)}}}}}};
  if (c.selects_object)
    properties["selected_object"] = {{"type", Json::array({"integer", "null"})}};
  return strict_object(std::move(properties));
}

Json match_schema(const CategoryTable& table) {
  Json names = Json::array();
  for (const Category& cat : table.all()) names.push_back(cat.name);
  return strict_object(
      {{"attributes", {{"type", "array"}, {"items", text_property()}}},
       {"candidates", {{"type", "array"}, {"items", {{"type", "string"}, {"enum", names}}}}},
       {"matched", {{"type", "array"}, {"items", {{"type", "integer"}}}}},
       {"explanation", text_property()}});
}

Json annotation_schema() {
  return strict_object({{"description", text_property()}, {"reasoning", text_property()}});
}

Json json_schema_format(const std::string& role, const Json& schema) {
  return {{"type", "json_schema"},
          {"json_schema", {{"name", "cogddn_" + role}, {"strict", true}, {"schema", schema}}}};
}

}  // namespace cogddn::core
