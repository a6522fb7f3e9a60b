// The openai reasoner against a chat-completions server in the test process: the request
// it sends (protocol, image, schema, sampling), whole episodes in the FakeEnvironment with
// every role on the model, repair of malformed replies, truncated replies, the json_schema
// fallback, rate limits, the builtin fallback and clean failure, the key kept out of every
// trace, and the expert annotator.
#include "core/reason/openai/openai_reasoner.h"

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "core/kb/sharegpt_export.h"
#include "core/loop/cogddn_agent.h"
#include "core/loop/episode_runner.h"
#include "core/perception/perception.h"
#include "core/reason/builtin/builtin_reasoner.h"
#include "core/reason/openai/expert_annotator.h"
#include "core/reason/openai/prompt_inputs.h"
#include "core/reason/openai/reasoner_factory.h"
#include "core/reason/openai/usage.h"
#include "core/runtime/agent_config.h"
#include "core/runtime/agent_factory.h"
#include "core/session/run_writer.h"
#include "tests/core/fake_environment.h"
#include "tests/core/openai_server_shapes.h"
#include "tests/core/openai_test_server.h"
#include "tests/core/openai_test_support.h"

namespace cogddn::core {
namespace {

namespace fs = std::filesystem;
namespace shapes = test::shapes;
using test::FakeEnvironment;
using test::SceneBox;
using test::ScriptedReply;
using test::SyntheticScene;
using test::TestModelServer;

SceneBox mug_at(double x, double z) {
  return {7, InstanceKind::Object, "Mug", {x, 0.8, z}, {0.3, 0.3, 0.3}, 0};
}

std::shared_ptr<Reasoner> builtin() {
  auto m = shared_matcher("");
  EXPECT_TRUE(m.ok());
  return std::make_shared<BuiltinReasoner>(*m);
}

std::shared_ptr<Reasoner> openai(const ModelBackendSettings& s) {
  auto r = make_reasoner("openai", s, builtin());
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message());
  return r.ok() ? *r : nullptr;
}

// One view of a scene with its (oracle) detections and free space, for direct role calls.
struct View1 {
  Observation obs;
  std::vector<Detection> dets;
  FreeSpaceProfile fs;
  View view() const { return {obs, dets, fs}; }
};

View1 look(const SyntheticScene& scene, Pose pose) {
  FakeEnvironment env(scene);
  env.reset(pose);
  View1 v;
  v.obs = env.observe();
  PerceptionSpec spec;
  spec.mode = PerceptionSpec::Mode::Oracle;
  v.dets = Perception(spec).detect(v.obs, 1);
  v.fs = free_space_profile(*v.obs.frame, pose.horizon_deg, 1.576);
  return v;
}

// The agent of a whole episode: oracle perception, the model's matcher.
CogDdnAgent model_agent(const ModelBackendSettings& s) {
  CogDdnSpec spec;
  spec.perception.mode = PerceptionSpec::Mode::Oracle;
  return CogDdnAgent(spec, openai(s), KbSnapshot{});
}

const std::string kDemand = "I would like a cup of coffee";

// One explore decision, the reasoner's first, in an empty synthetic room.
Thought explore_empty_room(Reasoner& reasoner) {
  const View1 v = look(SyntheticScene{}, Pose{{0, 0}, 0, 30});
  ShortTermMemory memory;
  const std::vector<KbMatch> none;
  const std::vector<std::string> candidates;
  return reasoner.explore({kDemand, v.view(), memory, false, nullptr, none, candidates});
}

EpisodeOutcome run_mug_episode(Agent& agent, int max_steps = 40,
                               const StepCallback& on_step = nullptr) {
  SyntheticScene scene;
  scene.boxes.push_back(mug_at(0.4, 3.0));
  FakeEnvironment env(scene);
  test::BoxOracle oracle({{"Mug|1", "Mug", {0.4, 0.8, 3.0}, {0.3, 0.3, 0.3}, 7}});
  EpisodeSpec spec;
  spec.id = "mug";
  spec.demand = kDemand;
  spec.goal_categories = {"Mug"};
  spec.start = Pose{{0, 0}, 180, 0};  // facing away: the mug must be found first
  spec.max_steps = max_steps;
  return run_episode(env, agent, oracle, spec, 11, on_step);
}

// A server playing every role (vLLM's shapes unless told otherwise).
void play_roles(
    TestModelServer& server, std::function<ScriptedReply(const std::string&)> shape =
                                 [](const std::string& c) { return shapes::vllm_reply(c); }) {
  server.set_responder([shape](const Json& req) { return shape(test::scripted_answer(req)); });
}

TEST(OpenAiRequest, FollowsTheChatCompletionsProtocol) {
  TestModelServer server;
  play_roles(server);
  ModelBackendSettings s = test::test_settings(server, "Qwen/Qwen2-VL-7B-Instruct");
  s.model.temperature = 0.7;
  s.model.max_tokens = 321;
  auto reasoner = openai(s);
  SyntheticScene scene;
  scene.boxes.push_back(mug_at(0.3, 2.5));
  const View1 v = look(scene, Pose{{0, 0}, 0, 0});
  ASSERT_EQ(v.dets.size(), 1u);
  const View view = v.view();
  const MatchOutput m = reasoner->match({kDemand, view});
  ASSERT_FALSE(m.failed);
  ASSERT_EQ(m.matched.size(), 1u);
  EXPECT_EQ(m.matched[0].category, "Mug");

  ASSERT_EQ(server.request_count(), 1u);
  const Json req = server.requests()[0].json;
  EXPECT_EQ(req["model"], "Qwen/Qwen2-VL-7B-Instruct");
  EXPECT_DOUBLE_EQ(req["temperature"].get<double>(), 0.7);
  EXPECT_EQ(req["max_tokens"], 321);
  EXPECT_EQ(req["stream"], false);
  ASSERT_EQ(req["messages"].size(), 2u);
  EXPECT_EQ(req["messages"][0]["role"], "system");
  EXPECT_EQ(req["messages"][1]["role"], "user");
  const Json& content = req["messages"][1]["content"];
  ASSERT_EQ(content.size(), 2u);
  EXPECT_EQ(content[0]["type"], "image_url");
  EXPECT_EQ(content[1]["type"], "text");
  const std::string url = content[0]["image_url"]["url"];
  const std::string prefix = "data:image/png;base64,";
  ASSERT_EQ(url.rfind(prefix, 0), 0u);
  auto png = decode_png(test::base64_decode(url.substr(prefix.size())), "image part");
  ASSERT_TRUE(png.ok()) << png.error().message();
  EXPECT_EQ(png->width, v.obs.frame->width);
  EXPECT_EQ(png->height, v.obs.frame->height);
  EXPECT_EQ(png->pixels, v.obs.frame->rgb) << "the frame as rendered, losslessly";
  const std::string text = content[1]["text"];
  EXPECT_NE(text.find("Demand: " + kDemand), std::string::npos);
  EXPECT_NE(text.find("1. Mug: distance"), std::string::npos) << text;
  EXPECT_NE(text.find("centre x="), std::string::npos) << "detections carry their 3D position";
  // Structured output: the role's strict schema.
  const Json& rf = req["response_format"];
  EXPECT_EQ(rf["type"], "json_schema");
  EXPECT_EQ(rf["json_schema"]["name"], "cogddn_match");
  EXPECT_EQ(rf["json_schema"]["strict"], true);
  EXPECT_EQ(rf["json_schema"]["schema"]["required"],
            Json::array({"attributes", "candidates", "explanation", "matched"}));
  // The exchange references the image instead of inlining it.
  ASSERT_EQ(m.exchanges.size(), 1u);
  EXPECT_EQ(m.exchanges[0].prompt.find("base64"), std::string::npos);
  EXPECT_NE(m.exchanges[0].prompt.find("<image: 120x120 PNG>"), std::string::npos);
  EXPECT_EQ(m.exchanges[0].prompt_tokens, 812);
  EXPECT_EQ(m.exchanges[0].completion_tokens, 64);
}

TEST(OpenAiRequest, SendsEachRolesImageSizeAndPrompt) {
  TestModelServer server;
  play_roles(server);
  ModelBackendSettings s = test::test_settings(server);
  s.roles["explore"].image_px = 64;
  s.roles["explore"].max_tokens = 200;
  auto reasoner = openai(s);
  const View1 v = look(SyntheticScene{}, Pose{{0, 0}, 0, 30});
  const View view = v.view();
  ShortTermMemory memory;
  memory.record(Action::RotateLeft, true);
  memory.record(Action::RotateLeft, true);
  memory.record(Action::MoveAhead, false);
  const std::vector<KbMatch> no_examples;
  const std::vector<std::string> candidates = {"Mug", "Cup"};
  const Thought t =
      reasoner->explore({kDemand, view, memory, true, nullptr, no_examples, candidates});
  ASSERT_FALSE(t.failed) << t.description;
  EXPECT_EQ(t.decision,
            (std::vector<Action>{Action::RotateRight, Action::RotateRight, Action::RotateRight}));
  const Json req = server.requests().back().json;
  EXPECT_EQ(req["max_tokens"], 200);
  EXPECT_EQ(req["response_format"]["json_schema"]["name"], "cogddn_explore");
  auto png = decode_png(test::base64_decode(test::image_url(req).substr(22)), "image");
  ASSERT_TRUE(png.ok());
  EXPECT_EQ(png->width, 64);
  EXPECT_EQ(png->height, 64);
  const std::string text = test::user_text(req);
  EXPECT_NE(text.find("Short-term memory (oldest first): RotateLeft x2, MoveAhead (blocked)"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("Obstacle flag (the last MoveAhead was blocked): yes"), std::string::npos);
  EXPECT_NE(text.find("Objects that would satisfy it: Mug, Cup"), std::string::npos);
  EXPECT_NE(text.find("Free floor ahead"), std::string::npos);
}

TEST(OpenAiRequest, RetrievedExperiencesAreShownAsWorkedExamples) {
  TestModelServer server;
  play_roles(server);
  auto reasoner = openai(test::test_settings(server));
  SyntheticScene scene;
  scene.boxes.push_back(mug_at(0.3, 2.5));
  const View1 v = look(scene, Pose{{0, 0}, 0, 0});
  const View view = v.view();
  auto entry = std::make_shared<KbEntry>();
  entry->id = 42;
  entry->source = KbSource::Reflection;
  entry->demand = "I need a drink";
  entry->situation.process = KbProcess::Exploit;
  entry->situation.target_categories = {"Mug"};
  entry->description = "A chair stands between me and the mug.";
  entry->reasoning = "Going straight hits the chair; turn left first.";
  entry->decision = {Action::RotateLeft};
  const std::vector<KbMatch> examples = {{entry, 0.12}};
  const std::vector<Match> matched = {{0, "Mug", 1.0}};
  TargetEstimate target{
      "Mug", v.dets[0].bearing_deg, v.dets[0].distance_m, 0.8, true, v.dets[0].box, 0};
  ShortTermMemory memory;
  const Thought t =
      reasoner->exploit({kDemand, view, matched, target, memory, false, nullptr, examples, true});
  ASSERT_FALSE(t.failed);
  const std::string text = test::user_text(server.requests().back().json);
  EXPECT_NE(text.find("Example 1 (reflection experience, situation distance 0.12)"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("Reasoning: Going straight hits the chair; turn left first."),
            std::string::npos);
  EXPECT_NE(text.find("Target: Mug: distance"), std::string::npos);
  EXPECT_NE(text.find("in view as object 1"), std::string::npos);
}

TEST(OpenAiReasoner, AValidReplyDrivesAWholeEpisode) {
  for (auto shape : std::vector<std::function<ScriptedReply(const std::string&)>>{
           [](const std::string& c) { return shapes::vllm_reply(c); },
           [](const std::string& c) { return shapes::llamacpp_reply(c); },
           [](const std::string& c) { return shapes::ollama_reply(c); },
           [](const std::string& c) { return shapes::openai_reply(c); }}) {
    TestModelServer server;
    play_roles(server, shape);
    CogDdnAgent agent = model_agent(test::test_settings(server));
    const EpisodeOutcome out = run_mug_episode(agent);
    EXPECT_TRUE(out.score.navigation_success)
        << failure_reason_name(out.failure) << " after " << out.steps;
    EXPECT_TRUE(out.score.selection_success) << "Done carries the model's selected object";
    ASSERT_FALSE(out.records.empty());
    EXPECT_EQ(out.records.back().action, Action::Done);
    std::set<std::string> roles;
    for (const test::RecordedRequest& r : server.requests())
      roles.insert(test::request_role(r.json));
    EXPECT_TRUE(roles.count("match") && roles.count("explore") && roles.count("exploit"));
    bool saw_explore = false, saw_exploit = false;
    for (const StepRecord& r : out.records) {
      saw_explore = saw_explore || r.process == StepProcess::Explore;
      saw_exploit = saw_exploit || r.process == StepProcess::Exploit;
      for (const Exchange& e : r.thought.exchanges) {
        EXPECT_EQ(e.model, "test-vlm");
        EXPECT_FALSE(e.fallback);
        EXPECT_TRUE(e.error.empty()) << e.error;
      }
    }
    EXPECT_TRUE(saw_explore && saw_exploit);
    const UsageTotals u = sum_usage(out);
    EXPECT_EQ(u.total.calls, long(server.request_count()));
    EXPECT_GT(u.total.prompt_tokens, 0);
    EXPECT_GT(u.by_role.at("exploit").calls, 0);
    EXPECT_EQ(u.total.fallbacks, 0);
  }
}

TEST(OpenAiReasoner, ReflectionSeesTheSnapshotBeforeTheHindranceAndItsCorrectionIsStored) {
  TestModelServer server;
  play_roles(server);
  CogDdnSpec spec;
  spec.perception.mode = PerceptionSpec::Mode::Oracle;
  CogDdnAgent agent(spec, openai(test::test_settings(server)), KbSnapshot{});
  SyntheticScene scene;
  scene.boxes.push_back(mug_at(0.4, 3.0));
  FakeEnvironment env(scene);
  env.hidden.push_back({{-1.0, 1.0}, {1.5, 1.0}});  // glass: depth cannot see it
  env.reset({{0, 0}, 0, 0});
  agent.reset(kDemand, 3);
  std::vector<StepRecord> records;
  for (int i = 0; i < 12; ++i) {
    StepRecord r = agent.decide(env.observe());
    ASSERT_TRUE(r.action) << r.thought.description;
    const ActResult res = env.act(*r.action);
    r.action_success = res.success;
    agent.observe_result(r, res);
    records.push_back(r);
    if (r.process == StepProcess::Reflect) break;
  }
  ASSERT_GE(records.size(), 2u);
  const StepRecord& reflect = records.back();
  ASSERT_EQ(reflect.process, StepProcess::Reflect)
      << "a blocked approach calls the analytic process";
  const StepRecord& blocked = records[records.size() - 2];
  EXPECT_EQ(blocked.action, Action::MoveAhead);
  EXPECT_FALSE(blocked.action_success);
  EXPECT_EQ(reflect.thought.decision, (std::vector<Action>{Action::RotateLeft, Action::MoveAhead}));
  EXPECT_EQ(reflect.action, Action::RotateLeft);
  EXPECT_EQ(reflect.queue, std::vector<Action>{Action::MoveAhead});
  EXPECT_EQ(reflect.kb_written.size(), 1u) << "the corrected experience goes to the knowledge base";
  ASSERT_FALSE(reflect.thought.exchanges.empty());
  EXPECT_EQ(reflect.thought.exchanges.back().role, "reflect");
  Json req;
  for (const test::RecordedRequest& r : server.requests())
    if (test::request_role(r.json) == "reflect") req = r.json;
  ASSERT_FALSE(req.is_null());
  const std::string text = test::user_text(req);
  EXPECT_NE(text.find("Hindrance: blocked-move: MoveAhead toward the target was blocked"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("The decision that failed (exploit):"), std::string::npos);
  EXPECT_NE(text.find("Decision: MoveAhead"), std::string::npos);
  EXPECT_NE(text.find("Description: " + blocked.thought.description), std::string::npos);
  EXPECT_NE(text.find("Target at the time: Mug: distance"), std::string::npos);
  // The image is the snapshot the failed decision was made on.
  auto png = decode_png(test::base64_decode(test::image_url(req).substr(22)), "image");
  ASSERT_TRUE(png.ok());
  ASSERT_TRUE(blocked.frame);
  EXPECT_EQ(png->pixels, blocked.frame->rgb);
  EXPECT_EQ(
      req["response_format"]["json_schema"]["schema"]["properties"]["decision"]["items"]["enum"]
          .size(),
      5u)
      << "no Done in a correction";
}

TEST(OpenAiReasoner, CodeFencedJsonIsAcceptedAndMalformedJsonIsRepairedOnce) {
  TestModelServer server;
  const std::string valid =
      R"({"description": "Open floor.", "reasoning": "Go on.", "decision": ["MoveAhead"]})";
  server.push(shapes::ollama_reply("Here you go:\n```json\n" + valid + "\n```"));
  server.push(shapes::ollama_reply("{description: 'Open floor', decision: MoveAhead"));
  server.push(shapes::ollama_reply(valid));
  auto reasoner = openai(test::test_settings(server));
  const Thought fenced = explore_empty_room(*reasoner);
  ASSERT_FALSE(fenced.failed);
  EXPECT_EQ(fenced.decision, std::vector<Action>{Action::MoveAhead});
  EXPECT_EQ(server.request_count(), 1u) << "a fenced reply needs no repair";

  const Thought repaired = explore_empty_room(*reasoner);
  ASSERT_FALSE(repaired.failed);
  EXPECT_EQ(repaired.decision, std::vector<Action>{Action::MoveAhead});
  ASSERT_EQ(server.request_count(), 3u);
  ASSERT_EQ(repaired.exchanges.size(), 2u);
  EXPECT_NE(repaired.exchanges[0].error.find("unusable reply"), std::string::npos)
      << repaired.exchanges[0].error;
  EXPECT_TRUE(repaired.exchanges[1].error.empty());
  const Json repair = server.requests()[2].json;
  const Json& msgs = repair["messages"];
  ASSERT_EQ(msgs.size(), 4u);
  EXPECT_EQ(msgs[2]["role"], "assistant");
  EXPECT_EQ(msgs[2]["content"], "{description: 'Open floor', decision: MoveAhead");
  EXPECT_EQ(msgs[3]["role"], "user");
  EXPECT_NE(msgs[3]["content"].get<std::string>().find("could not be used: reply: invalid JSON"),
            std::string::npos)
      << msgs[3]["content"];
}

TEST(OpenAiReasoner, AnActionOutsideTheActionSpaceIsSentBackForRepair) {
  TestModelServer server;
  server.push(shapes::vllm_reply(R"({"description": "d", "reasoning": "r", "decision": ["Fly"]})"));
  server.push(
      shapes::vllm_reply(R"({"description": "d", "reasoning": "r", "decision": ["Teleport"]})"));
  ModelBackendSettings s = test::test_settings(server);
  s.fallback = ModelFallback::Fail;
  auto reasoner = openai(s);
  const Thought t = explore_empty_room(*reasoner);
  EXPECT_TRUE(t.failed) << "only one repair";
  EXPECT_TRUE(t.decision.empty());
  EXPECT_EQ(server.request_count(), 2u);
  EXPECT_NE(test::user_text(server.requests()[1].json).size(), 0u);
  const std::string repair = server.requests()[1].json["messages"].back()["content"];
  EXPECT_NE(repair.find("\"Fly\" is not an action the explore role may take"), std::string::npos)
      << repair;
  EXPECT_NE(t.description.find("still unusable"), std::string::npos) << t.description;
}

TEST(OpenAiReasoner, GarbageRepliesFallBackToTheBuiltinMarkedInTheTrace) {
  const View1 v = look(SyntheticScene{}, Pose{{0, 0}, 0, 30});
  const View view = v.view();
  ShortTermMemory memory;
  const std::vector<KbMatch> none;
  const std::vector<std::string> candidates;
  {
    // A proxy's HTML page with status 200: not a completion, so no repair is asked for.
    TestModelServer server;
    server.set_responder([](const Json&) {
      return ScriptedReply{200, "<html><body>Gateway says hello</body></html>", {}, false};
    });
    auto reasoner = openai(test::test_settings(server));
    const Thought t = reasoner->explore({kDemand, view, memory, false, nullptr, none, candidates});
    EXPECT_FALSE(t.failed);
    ASSERT_FALSE(t.decision.empty()) << "the builtin reasoner decided";
    ASSERT_EQ(t.exchanges.size(), 2u);
    EXPECT_NE(t.exchanges[0].error.find("not JSON"), std::string::npos) << t.exchanges[0].error;
    EXPECT_EQ(t.exchanges[1].model, "builtin");
    EXPECT_TRUE(t.exchanges[1].fallback);
    EXPECT_EQ(server.request_count(), 1u);
  }
  {
    // A model that answers in prose, also after the repair request.
    TestModelServer server;
    server.set_responder(
        [](const Json&) { return shapes::ollama_reply("I think the robot should look around."); });
    auto reasoner = openai(test::test_settings(server));
    const Thought t = reasoner->explore({kDemand, view, memory, false, nullptr, none, candidates});
    EXPECT_FALSE(t.failed);
    ASSERT_FALSE(t.decision.empty());
    EXPECT_EQ(server.request_count(), 2u) << "the reply and one repair";
    ASSERT_EQ(t.exchanges.size(), 3u);
    EXPECT_TRUE(t.exchanges[2].fallback);
    EXPECT_NE(t.exchanges[2].error.find("still unusable"), std::string::npos)
        << t.exchanges[2].error;
    const Json j = step_record_to_json([&] {
      StepRecord r;
      r.thought = t;
      return r;
    }());
    EXPECT_EQ(j["thought"]["exchanges"][2]["fallback"], true);
  }
  for (const int status : {200, 503}) {
    // Bytes that are not UTF-8, as a broken proxy may send: the errors that quote them must
    // still be writable to the trace.
    TestModelServer server;
    server.set_responder([status](const Json&) {
      return ScriptedReply{status, "\x8e\xff{\"error\": \"\xc3(\"}", {}, false};
    });
    auto reasoner = openai(test::test_settings(server));
    const Thought t = reasoner->explore({kDemand, view, memory, false, nullptr, none, candidates});
    ASSERT_FALSE(t.decision.empty()) << status;
    ASSERT_FALSE(t.exchanges.empty());
    EXPECT_FALSE(t.exchanges[0].error.empty()) << status;
    StepRecord r;
    r.thought = t;
    EXPECT_NO_THROW((void)step_record_to_json(r).dump()) << status << ": " << t.exchanges[0].error;
  }
}

// A retry that worked still leaves its trace: the exchange lists both HTTP requests, and the
// trace line keeps them.
TEST(OpenAiReasoner, EveryAttemptOfAnExchangeIsInTheStepRecord) {
  TestModelServer server;
  server.push(shapes::llamacpp_error(503, "Loading model", "unavailable_error"));
  server.push(shapes::llamacpp_reply(
      R"({"description": "A sofa.", "reasoning": "r", "decision": ["RotateLeft"]})"));
  auto reasoner = openai(test::test_settings(server));
  const Thought t = explore_empty_room(*reasoner);
  ASSERT_FALSE(t.failed) << t.description;
  ASSERT_EQ(t.exchanges.size(), 1u);
  const std::vector<ModelAttempt>& attempts = t.exchanges[0].attempts;
  ASSERT_EQ(attempts.size(), 2u);
  EXPECT_EQ(attempts[0].status, 503);
  EXPECT_NE(attempts[0].error.find("Loading model"), std::string::npos) << attempts[0].error;
  EXPECT_EQ(attempts[1].status, 200);
  EXPECT_TRUE(attempts[1].error.empty());
  StepRecord r;
  r.thought = t;
  const Json j = step_record_to_json(r);
  ASSERT_EQ(j["thought"]["exchanges"][0]["attempts"].size(), 2u);
  EXPECT_EQ(j["thought"]["exchanges"][0]["attempts"][0]["status"], 503);
  auto back = step_record_from_json(JsonView(j, "record"));
  ASSERT_TRUE(back) << back.error().message();
  const std::vector<ModelAttempt>& read = back->thought.exchanges[0].attempts;
  ASSERT_EQ(read.size(), 2u);
  EXPECT_EQ(read[0].error, attempts[0].error);
  EXPECT_EQ(read[1].status, 200);
  EXPECT_DOUBLE_EQ(read[0].latency_ms, attempts[0].latency_ms);
}

TEST(OpenAiReasoner, ATruncatedReplyIsAskedForAgainWithMoreTokens) {
  TestModelServer server;
  server.push(shapes::llamacpp_reply(R"({"description": "The room is large and has a sof)",
                                     "length", 600, 300));
  server.push(shapes::llamacpp_reply(
      R"({"description": "A sofa.", "reasoning": "r", "decision": ["RotateLeft"]})"));
  auto reasoner = openai(test::test_settings(server));
  const Thought t = explore_empty_room(*reasoner);
  ASSERT_FALSE(t.failed) << t.description;
  EXPECT_EQ(t.decision, std::vector<Action>{Action::RotateLeft});
  ASSERT_EQ(server.request_count(), 2u);
  EXPECT_EQ(server.requests()[0].json["max_tokens"], 300);
  EXPECT_EQ(server.requests()[1].json["max_tokens"], 600);
  ASSERT_EQ(t.exchanges.size(), 2u);
  EXPECT_NE(t.exchanges[0].error.find("finish_reason \"length\""), std::string::npos);
  EXPECT_EQ(t.exchanges[0].completion_tokens, 300) << "the truncated call's tokens are counted too";
}

TEST(OpenAiReasoner, AServerWithoutJsonSchemaGetsJsonObjectAndIsRemembered) {
  TestModelServer server;
  server.set_responder([](const Json& req) {
    if (req.contains("response_format") && req["response_format"]["type"] == "json_schema")
      return shapes::llamacpp_rejects_json_schema();
    return shapes::llamacpp_reply(test::scripted_answer(req));
  });
  auto reasoner = openai(test::test_settings(server));
  const Thought first = explore_empty_room(*reasoner);
  ASSERT_FALSE(first.failed) << first.description;
  ASSERT_EQ(server.request_count(), 2u);
  EXPECT_EQ(server.requests()[0].json["response_format"]["type"], "json_schema");
  const Json second = server.requests()[1].json;
  EXPECT_EQ(second["response_format"], Json({{"type", "json_object"}}));
  EXPECT_NE(test::system_text(second).find("follows this JSON schema"), std::string::npos);
  EXPECT_NE(test::system_text(second).find("\"decision\""), std::string::npos);
  EXPECT_NE(first.exchanges[0].error.find("json_object"), std::string::npos);
  // Remembered: the next request (even from another role's reasoner) goes straight to json_object.
  auto other = openai(test::test_settings(server));
  const Thought again = explore_empty_room(*other);
  ASSERT_FALSE(again.failed);
  ASSERT_EQ(server.request_count(), 3u);
  EXPECT_EQ(server.requests()[2].json["response_format"]["type"], "json_object");
  EXPECT_EQ(again.exchanges.size(), 1u);
}

TEST(OpenAiReasoner, ARateLimitIsWaitedOutAndThenAnswered) {
  TestModelServer server;
  server.push(shapes::openai_rate_limited("0.2"));
  server.push(
      shapes::openai_reply(R"({"description": "d", "reasoning": "r", "decision": ["MoveAhead"]})"));
  auto reasoner = openai(test::test_settings(server));
  const Thought t = explore_empty_room(*reasoner);
  ASSERT_FALSE(t.failed) << t.description;
  ASSERT_EQ(t.exchanges.size(), 1u) << "retries of one request are one exchange";
  EXPECT_GE(t.exchanges[0].latency_ms, 195) << "the wait is part of the call's latency";
  EXPECT_EQ(server.request_count(), 2u);
}

TEST(OpenAiReasoner, AfterTheRetryBudgetTheBuiltinAnswersAndTheTraceSaysSo) {
  TestModelServer server;
  server.set_responder([](const Json&) {
    return shapes::vllm_flat_error(503, "Service Unavailable", "ServiceUnavailableError");
  });
  ModelBackendSettings s = test::test_settings(server);
  s.connection.max_retries = 1;
  CogDdnAgent agent = model_agent(s);
  const EpisodeOutcome out = run_mug_episode(agent, 30);
  ASSERT_FALSE(out.records.empty());
  EXPECT_NE(out.failure, FailureReason::AgentFailed)
      << "the builtin reasoner keeps the episode going";
  EXPECT_GT(out.steps, 1);
  const StepRecord& first = out.records.front();
  ASSERT_GE(first.thought.exchanges.size(), 2u);
  const Exchange& model = first.thought.exchanges[0];
  EXPECT_EQ(model.model, "test-vlm");
  EXPECT_FALSE(model.fallback);
  EXPECT_NE(model.error.find("Service Unavailable"), std::string::npos) << model.error;
  EXPECT_NE(model.error.find("after 2 attempts"), std::string::npos) << model.error;
  const Exchange& fallback = first.thought.exchanges[1];
  EXPECT_EQ(fallback.model, "builtin");
  EXPECT_TRUE(fallback.fallback);
  EXPECT_NE(fallback.error.find("Service Unavailable"), std::string::npos);
  // Trace JSON keeps the marks.
  const Json j = step_record_to_json(first);
  EXPECT_EQ(j["thought"]["exchanges"][1]["fallback"], true);
  EXPECT_GT(sum_usage(out).total.fallbacks, 0);
  EXPECT_GT(sum_usage(out).total.failed_calls, 0);
}

TEST(OpenAiReasoner, WithFallbackFailTheEpisodeEndsWithAnAgentFailure) {
  {
    // The matcher's model is down (the others answer): the first step has no action.
    TestModelServer server;
    server.set_responder([](const Json& req) {
      if (test::request_role(req) == "match")
        return shapes::llamacpp_error(503, "Loading model", "unavailable_error");
      return shapes::llamacpp_reply(test::scripted_answer(req));
    });
    ModelBackendSettings s = test::test_settings(server);
    s.fallback = ModelFallback::Fail;
    s.connection.max_retries = 1;
    CogDdnAgent agent = model_agent(s);
    const EpisodeOutcome out = run_mug_episode(agent);
    ASSERT_EQ(out.records.size(), 1u);
    EXPECT_FALSE(out.records[0].action);
    EXPECT_TRUE(out.records[0].thought.failed);
    EXPECT_EQ(out.failure, FailureReason::AgentFailed);
    EXPECT_EQ(out.steps, 0);
    EXPECT_NE(out.records[0].thought.description.find("Loading model"), std::string::npos);
    for (const Exchange& e : out.records[0].thought.exchanges) EXPECT_EQ(e.role, "match");
    for (const test::RecordedRequest& r : server.requests())
      EXPECT_EQ(test::request_role(r.json), "match");
  }
  {
    // Matching works but exploration's model times out.
    TestModelServer server;
    server.set_responder([](const Json& req) {
      if (test::request_role(req) == "explore") return ScriptedReply{200, "", {}, /*hang=*/true};
      return shapes::vllm_reply(test::scripted_answer(req));
    });
    ModelBackendSettings s = test::test_settings(server);
    s.fallback = ModelFallback::Fail;
    s.connection.max_retries = 0;
    s.connection.read_timeout_s = 0.3;
    CogDdnAgent agent = model_agent(s);
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<Json> trace;  // what a run directory's trace.jsonl would hold
    const EpisodeOutcome out = run_mug_episode(agent, 40, [&](const StepRecord& r) {
      trace.push_back(step_record_to_json(r));
      return true;
    });
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 10.0);
    ASSERT_EQ(out.records.size(), 1u);
    EXPECT_EQ(out.failure, FailureReason::AgentFailed);
    EXPECT_NE(out.records[0].thought.description.find("read timeout"), std::string::npos)
        << out.records[0].thought.description;
    ASSERT_EQ(trace.size(), 1u) << "the failing step reaches the trace, with why it failed";
    EXPECT_EQ(trace[0]["thought"]["failed"], true);
    EXPECT_NE(trace[0].dump().find("read timeout"), std::string::npos);
  }
}

TEST(OpenAiReasoner, TheKeyNeverAppearsInAnyTraceLogExchangeOrError) {
  const std::string key = "sk-cogddn-DO-NOT-LEAK-7f3a9c2e51b8";
  test::ScopedEnv env("COGDDN_LEAK_TEST_KEY", key);
  TestModelServer server;
  std::atomic<int> calls{0};
  server.set_responder([&](const Json& req) {
    const int call = ++calls;
    // A careless server: echoes the key in errors and in some replies.
    if (call % 5 == 1)
      return shapes::openai_error(500, "upstream rejected Bearer " + key, "server_error", "");
    if (call % 5 == 2)
      return shapes::openai_error(401, "Incorrect API key provided: " + key + ".",
                                  "invalid_request_error", "invalid_api_key");
    std::string answer = test::scripted_answer(req);
    if (call % 5 == 3) answer = "<think>key " + key + "</think>" + answer;
    return shapes::openai_reply(answer);
  });
  AgentConfig config;
  config.reasoner = "openai";
  config.model_backend = test::test_settings(server, "gpt-4o");
  config.model_backend.model.api_key_env = "COGDDN_LEAK_TEST_KEY";
  config.model_backend.connection.max_retries = 1;
  config.perception.mode = PerceptionSpec::Mode::Oracle;
  const std::string dir =
      (fs::temp_directory_path() / ("cogddn_leak_" + std::to_string(::getpid()))).string();
  fs::remove_all(dir);
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  auto agent = make_agent(
      config,
      AgentContext{kDemand, {"Mug"}, nullptr, {}, "leak", dir + "/frames/", 1.576, "gen:0"});
  ASSERT_TRUE(agent.ok()) << agent.error().message();
  auto writer = RunWriter::create(dir);
  ASSERT_TRUE(writer.ok());
  ASSERT_TRUE((*writer)->write_header({{"config", agent_config_to_json(config)}}).ok());
  SyntheticScene scene;
  scene.boxes.push_back(mug_at(0.4, 3.0));
  FakeEnvironment fenv(scene);
  test::BoxOracle oracle({{"Mug|1", "Mug", {0.4, 0.8, 3.0}, {0.3, 0.3, 0.3}, 7}});
  EpisodeSpec spec{"leak", "", kDemand, {"Mug"}, Pose{{0, 0}, 180, 0}, 40};
  const EpisodeOutcome out = run_episode(fenv, **agent, oracle, spec, 5, [&](const StepRecord& r) {
    if (r.frame) (*writer)->write_frame(r.step, *r.frame);
    (*writer)->write_step(r);
    return true;
  });
  (*writer)->finish({{"outcome", {{"usage", usage_to_json(sum_usage(out))}}}});
  const std::string logs =
      testing::internal::GetCapturedStdout() + testing::internal::GetCapturedStderr();
  ASSERT_GT(out.records.size(), 3u);
  EXPECT_GT(sum_usage(out).total.failed_calls, 0) << "the echoing errors were exercised";
  // The key reached the server, in the header only...
  for (const test::RecordedRequest& r : server.requests()) {
    EXPECT_EQ(r.headers.find("Authorization")->second, "Bearer " + key);
    EXPECT_EQ(r.body.find(key), std::string::npos);
  }
  // ...and nowhere else: exchanges, thoughts, the run directory, the logs.
  size_t exchanges = 0;
  for (const StepRecord& r : out.records) {
    EXPECT_EQ(step_record_to_json(r).dump().find(key), std::string::npos) << "step " << r.step;
    for (const Exchange& e : r.thought.exchanges) {
      ++exchanges;
      for (const std::string* s : {&e.prompt, &e.reply, &e.error, &e.model})
        EXPECT_EQ(s->find(key), std::string::npos) << *s;
    }
  }
  EXPECT_GT(exchanges, 5u);
  EXPECT_EQ(logs.find(key), std::string::npos);
  size_t files = 0;
  for (const auto& f : fs::recursive_directory_iterator(dir)) {
    if (!f.is_regular_file()) continue;
    std::ifstream in(f.path(), std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    EXPECT_EQ(ss.str().find(key), std::string::npos) << f.path();
    ++files;
  }
  EXPECT_GE(files, 3u);  // run.json, trace.jsonl, frames
  fs::remove_all(dir);
}

TEST(OpenAiReasoner, NothingInViewReusesTheDemandsAttributesWithoutACall) {
  TestModelServer server;
  play_roles(server);
  auto reasoner = openai(test::test_settings(server));
  const View1 empty = look(SyntheticScene{}, Pose{{0, 0}, 0, 30});
  const View view = empty.view();
  const MatchOutput first = reasoner->match({kDemand, view});
  ASSERT_FALSE(first.failed);
  EXPECT_EQ(first.candidates, (std::vector<std::string>{"Mug", "Cup"}));
  EXPECT_EQ(server.request_count(), 1u);
  const MatchOutput second = reasoner->match({kDemand, view});
  EXPECT_EQ(second.candidates, first.candidates);
  EXPECT_TRUE(second.matched.empty());
  EXPECT_TRUE(second.exchanges.empty());
  EXPECT_EQ(server.request_count(), 1u);
  const std::string other = "I want to relax";
  reasoner->match({other, view});
  EXPECT_EQ(server.request_count(), 2u) << "a new demand is asked about";
}

TEST(OpenAiReasoner, AModelFineTunedOnTheExportIsAskedAsItWasTrained) {
  TestModelServer server;
  server.push(shapes::vllm_reply(
      "Description: The mug is straight ahead, close.\nReasoning: It is within reach.\n"
      "Decision: Done\nBox: [50, 40, 70, 60]"));
  ModelBackendSettings s = test::test_settings(server, "gpt-4o");
  s.roles["exploit"].model = "cogddn-exploit-sft";
  s.roles["exploit"].prompt_style = PromptStyle::ShareGpt;
  auto reasoner = openai(s);
  SyntheticScene scene;
  scene.boxes.push_back(mug_at(0.0, 1.0));
  const View1 v = look(scene, Pose{{0, 0}, 0, 30});
  ASSERT_FALSE(v.dets.empty());
  const View view = v.view();
  const std::vector<Match> matched = {{0, "Mug", 1.0}};
  const TargetEstimate target{
      "Mug", v.dets[0].bearing_deg, v.dets[0].distance_m, 0.8, true, v.dets[0].box, 0};
  ShortTermMemory memory;
  const std::vector<KbMatch> none;
  const Thought t =
      reasoner->exploit({kDemand, view, matched, target, memory, false, nullptr, none, true});
  ASSERT_FALSE(t.failed) << t.description;
  EXPECT_EQ(t.decision, std::vector<Action>{Action::Done});
  ASSERT_TRUE(t.selected_box);
  EXPECT_EQ(*t.selected_box, (PixelBox{50, 40, 70, 60}));
  const Json req = server.requests()[0].json;
  EXPECT_EQ(req["model"], "cogddn-exploit-sft");
  EXPECT_FALSE(req.contains("response_format"))
      << "the fine-tuned model answers in its trained layout";
  ASSERT_EQ(req["messages"].size(), 1u) << "no system prompt: the export has none";
  const std::string text = test::user_text(req);
  EXPECT_EQ(text.rfind("Demand: " + kDemand + "\nProcess: exploit\nTarget: Mug\n", 0), 0u) << text;
  EXPECT_NE(text.find("Give the scene description, your reasoning and the decision."),
            std::string::npos);
}

TEST(ExpertAnnotator, WritesDescriptionAndReasoningFromTheFrameTargetAndAction) {
  TestModelServer server;
  play_roles(server, [](const std::string& c) { return shapes::openai_reply(c); });
  ModelBackendSettings s = test::test_settings(server, "gpt-4o");
  auto annotator = ExpertAnnotator::create(s);
  ASSERT_TRUE(annotator.ok()) << annotator.error().message();
  SyntheticScene scene;
  scene.boxes.push_back(mug_at(0.2, 2.0));
  const View1 v = look(scene, Pose{{0, 0}, 0, 0});
  ASSERT_FALSE(v.dets.empty());
  auto a = annotate_expert_step(**annotator, *v.obs.frame, kDemand, detection_text(v.dets[0]),
                                {Action::MoveAhead});
  ASSERT_TRUE(a.ok()) << a.error().message();
  EXPECT_NE(a->description.find("mug"), std::string::npos);
  EXPECT_FALSE(a->reasoning.empty());
  ASSERT_EQ(a->exchanges.size(), 1u);
  EXPECT_EQ(a->exchanges[0].role, "annotate");
  const Json req = server.requests()[0].json;
  EXPECT_EQ(req["response_format"]["json_schema"]["name"], "cogddn_annotate");
  EXPECT_FALSE(test::image_url(req).empty());
  const std::string text = test::user_text(req);
  EXPECT_NE(text.find("Next action: MoveAhead"), std::string::npos) << text;
  EXPECT_NE(text.find("Target: Mug: distance"), std::string::npos);
}

TEST(ExpertAnnotator, ReportsAServerThatStaysDown) {
  TestModelServer server;
  server.set_responder(
      [](const Json&) { return shapes::ollama_error(500, "llama runner process has terminated"); });
  ModelBackendSettings s = test::test_settings(server, "llava");
  s.connection.max_retries = 1;
  auto annotator = ExpertAnnotator::create(s);
  ASSERT_TRUE(annotator.ok());
  const View1 v = look(SyntheticScene{}, Pose{{0, 0}, 0, 0});
  auto a = annotate_expert_step(**annotator, *v.obs.frame, kDemand, "Mug", {Action::RotateLeft});
  ASSERT_FALSE(a.ok());
  EXPECT_NE(a.error().message().find("llama runner process has terminated"), std::string::npos)
      << a.error().message();
  ModelBackendSettings unnamed = s;
  unnamed.model.model.clear();
  EXPECT_FALSE(ExpertAnnotator::create(unnamed).ok());
}

TEST(ResponseCache, ASecondRunOfTheSameEpisodeAsksTheServerNothing) {
  const std::string dir =
      (fs::temp_directory_path() / ("cogddn_replay_" + std::to_string(::getpid()))).string();
  fs::remove_all(dir);
  TestModelServer server;
  play_roles(server);
  ModelBackendSettings s = test::test_settings(server);
  s.cache_dir = dir;
  CogDdnAgent first = model_agent(s);
  const EpisodeOutcome a = run_mug_episode(first);
  const size_t asked = server.request_count();
  ASSERT_GT(asked, 3u);
  CogDdnAgent second = model_agent(s);
  const EpisodeOutcome b = run_mug_episode(second);
  EXPECT_EQ(server.request_count(), asked) << "every reply came from the cache";
  ASSERT_EQ(a.records.size(), b.records.size());
  for (size_t i = 0; i < a.records.size(); ++i) EXPECT_EQ(a.records[i].action, b.records[i].action);
  const UsageTotals u = sum_usage(b);
  EXPECT_EQ(u.total.calls, 0);
  EXPECT_EQ(u.total.cached_calls, long(asked));
  EXPECT_EQ(u.total.prompt_tokens, 0) << "cached replies cost nothing again";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace cogddn::core
