// Reading model replies against each role's contract: fences and prose stripped, fields
// checked, actions outside the action space rejected, object numbers checked.
#include "core/reason/openai/reply_parser.h"

#include <gtest/gtest.h>

#include "core/reason/openai/role_contract.h"

namespace cogddn::core {
namespace {

TEST(ExtractJsonText, StripsFencesThinkBlocksAndProse) {
  EXPECT_EQ(extract_json_text("```json\n{\"a\": 1}\n```"), "{\"a\": 1}");
  EXPECT_EQ(extract_json_text("```\n{\"a\": 1}\n```\nHope this helps!"), "{\"a\": 1}");
  EXPECT_EQ(extract_json_text("Sure! Here is the answer: {\"a\": {\"b\": \"}\"}} Done."),
            "{\"a\": {\"b\": \"}\"}}");
  EXPECT_EQ(extract_json_text("<think>the user wants {x}</think>\n{\"a\": 2}"), "{\"a\": 2}");
  EXPECT_EQ(extract_json_text("  no json here "), "no json here");
}

TEST(ParseThoughtReply, ReadsAValidExploreReply) {
  auto t = parse_thought_reply(
      R"({"description": "A hallway.", "reasoning": "Open floor ahead.", "decision": ["MoveAhead", "RotateLeft"]})",
      explore_contract(0));
  ASSERT_TRUE(t.ok()) << t.error().message();
  EXPECT_EQ(t->description, "A hallway.");
  EXPECT_EQ(t->decision, (std::vector<Action>{Action::MoveAhead, Action::RotateLeft}));
  EXPECT_FALSE(t->selected_object);
}

TEST(ParseThoughtReply, RejectsActionsOutsideTheRolesActionSpace) {
  auto jump = parse_thought_reply(R"({"description": "d", "reasoning": "r", "decision": ["Jump"]})",
                                  explore_contract(0));
  ASSERT_FALSE(jump.ok());
  EXPECT_NE(jump.error().message().find("\"Jump\" is not an action"), std::string::npos)
      << jump.error().message();
  EXPECT_NE(jump.error().message().find("MoveAhead, RotateLeft"), std::string::npos)
      << "lists what is allowed";
  // Done is an action, but not one exploration may take (nothing has matched).
  auto done = parse_thought_reply(R"({"description": "d", "reasoning": "r", "decision": ["Done"]})",
                                  explore_contract(0));
  ASSERT_FALSE(done.ok());
  EXPECT_NE(done.error().message().find("decision[0]"), std::string::npos);
  auto reflect_done = parse_thought_reply(
      R"({"description": "d", "reasoning": "r", "decision": ["RotateLeft", "Done"]})",
      reflect_contract(0));
  EXPECT_FALSE(reflect_done.ok());
}

TEST(ParseThoughtReply, NamesMissingFieldsAndEmptyDecisions) {
  auto missing = parse_thought_reply(R"({"description": "d", "decision": ["MoveAhead"]})",
                                     explore_contract(0));
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message().find("reasoning"), std::string::npos);
  auto empty = parse_thought_reply(R"({"description": "d", "reasoning": "r", "decision": []})",
                                   explore_contract(0));
  ASSERT_FALSE(empty.ok());
  EXPECT_NE(empty.error().message().find("empty"), std::string::npos);
  auto not_json = parse_thought_reply("I would move ahead.", explore_contract(0));
  EXPECT_FALSE(not_json.ok());
  auto truncated = parse_thought_reply(R"({"description": "A long descr)", explore_contract(0));
  EXPECT_FALSE(truncated.ok());
}

TEST(ParseThoughtReply, ExploitKeepsOneActionAndChecksTheSelectedObject) {
  const ThoughtContract c = exploit_contract(/*detections=*/2, /*single_action=*/true);
  auto t = parse_thought_reply(
      R"({"description": "d", "reasoning": "r", "decision": ["MoveAhead", "MoveAhead"], "selected_object": null})",
      c);
  ASSERT_TRUE(t.ok()) << t.error().message();
  EXPECT_EQ(t->decision.size(), 1u) << "exploit decides a single action";
  auto done = parse_thought_reply(
      R"({"description": "d", "reasoning": "r", "decision": ["Done"], "selected_object": 2})", c);
  ASSERT_TRUE(done.ok());
  EXPECT_EQ(done->selected_object, 1) << "numbers in prompts start at 1";
  auto bad = parse_thought_reply(
      R"({"description": "d", "reasoning": "r", "decision": ["Done"], "selected_object": 3})", c);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message().find("numbered 1 to 2"), std::string::npos)
      << bad.error().message();
  // The sequence ablation keeps up to eight.
  auto seq = parse_thought_reply(
      R"({"description": "d", "reasoning": "r", "decision": ["MoveAhead", "MoveAhead", "Done"],
                                     "selected_object": 1})",
      exploit_contract(2, false));
  ASSERT_TRUE(seq.ok());
  EXPECT_EQ(seq->decision.size(), 3u);
}

TEST(ParseThoughtReply, AcceptsCommonSpellingsOfActions) {
  auto t = parse_thought_reply(
      R"({"description": "d", "reasoning": "r", "decision": ["move_ahead", "Rotate Right"]})",
      explore_contract(0));
  ASSERT_TRUE(t.ok()) << t.error().message();
  EXPECT_EQ(t->decision, (std::vector<Action>{Action::MoveAhead, Action::RotateRight}));
}

TEST(ParseSharegptThought, ReadsTheKnowledgeBaseExportLayout) {
  const ThoughtContract c = exploit_contract(1, true);
  auto t = parse_sharegpt_thought(
      "Description: The mug is on the table ahead.\nReasoning: It is within reach.\nDecision: "
      "Done\nBox: [10, 20, 30, 40]",
      c);
  ASSERT_TRUE(t.ok()) << t.error().message();
  EXPECT_EQ(t->decision, std::vector<Action>{Action::Done});
  ASSERT_TRUE(t->box);
  EXPECT_EQ(*t->box, (PixelBox{10, 20, 30, 40}));
  auto bad =
      parse_sharegpt_thought("Description: x\nReasoning: y\nDecision: Done", explore_contract(0));
  EXPECT_FALSE(bad.ok()) << "Done is outside explore's action space";
}

TEST(ParseMatchReply, MapsCandidatesToCategoriesAndChecksObjectNumbers) {
  const CategoryTable& table = CategoryTable::builtin();
  auto m = parse_match_reply(
      R"({"attributes": ["holds liquid"], "candidates": ["mug", "Coffee Machine", "Teapot-ish", "Mug"], "matched": [2, 1, 2], "explanation": "e"})",
      3, table);
  ASSERT_TRUE(m.ok()) << m.error().message();
  EXPECT_EQ(m->candidates, (std::vector<std::string>{"Mug", "CoffeeMachine"}))
      << "unknown names dropped, repeats too";
  EXPECT_EQ(m->matched, (std::vector<size_t>{1, 0}));
  auto out_of_range = parse_match_reply(
      R"({"attributes": [], "candidates": [], "matched": [4], "explanation": ""})", 3, table);
  ASSERT_FALSE(out_of_range.ok());
  EXPECT_NE(out_of_range.error().message().find("matched[0]"), std::string::npos);
  auto nothing_in_view = parse_match_reply(
      R"({"attributes": [], "candidates": [], "matched": [1], "explanation": ""})", 0, table);
  ASSERT_FALSE(nothing_in_view.ok());
  EXPECT_NE(nothing_in_view.error().message().find("use []"), std::string::npos);
}

TEST(RoleSchemas, AreStrictAndListTheActionSpace) {
  const Json s = thought_schema(exploit_contract(2, true));
  EXPECT_EQ(s["additionalProperties"], false);
  EXPECT_EQ(s["required"].size(), 4u);
  EXPECT_EQ(s["properties"]["decision"]["items"]["enum"].size(), 6u);
  EXPECT_EQ(s["properties"]["selected_object"]["type"], Json::array({"integer", "null"}));
  EXPECT_EQ(thought_schema(explore_contract(0))["properties"]["decision"]["items"]["enum"].size(),
            5u);
  const Json m = match_schema(CategoryTable::builtin());
  EXPECT_EQ(m["properties"]["candidates"]["items"]["enum"].size(), CategoryTable::builtin().size());
}

}  // namespace
}  // namespace cogddn::core
