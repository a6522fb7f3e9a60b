// Model backend settings (JSON, per-role overrides, validation), the prompt templates, and
// how make_agent / make_reasoner wire builtin, openai and mixed roles.
#include "core/reason/openai/model_settings.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/reason/builtin/builtin_reasoner.h"
#include "core/reason/openai/openai_reasoner.h"
#include "core/reason/openai/prompts.h"
#include "core/reason/openai/reasoner_factory.h"
#include "core/reason/openai/role_router.h"
#include "core/runtime/agent_config.h"
#include "core/runtime/agent_factory.h"
#include "tests/core/openai_test_support.h"

namespace cogddn::core {
namespace {

namespace fs = std::filesystem;

Result<ModelBackendSettings> from_text(const std::string& text) {
  auto j = parse_json_text(text, "test");
  EXPECT_TRUE(j.ok());
  return model_backend_from_json(JsonView(*j, "model_backend"));
}

TEST(ModelSettings, RolesOverrideTheDefaults) {
  auto s = from_text(
      R"({"base_url": "https://api.openai.com/v1/", "model": "gpt-4o", "api_key_env": "OPENAI_API_KEY",
                         "temperature": 0.3,
                         "roles": {"match": {"base_url": "http://127.0.0.1:8000/v1", "model": "qwen2-vl-7b-match",
                                             "api_key_env": ""},
                                   "exploit": {"reasoner": "builtin"}}})");
  ASSERT_TRUE(s.ok()) << s.error().message();
  EXPECT_EQ(s->model.base_url, "https://api.openai.com/v1") << "a trailing slash is dropped";
  const RoleChoice explore = resolve_role(*s, "openai", "explore");
  EXPECT_EQ(explore.reasoner, "openai");
  EXPECT_EQ(explore.model.model, "gpt-4o");
  EXPECT_DOUBLE_EQ(explore.model.temperature, 0.3);
  const RoleChoice match = resolve_role(*s, "openai", "match");
  EXPECT_EQ(match.model.model, "qwen2-vl-7b-match");
  EXPECT_EQ(match.model.api_key_env, "");
  EXPECT_DOUBLE_EQ(match.model.temperature, 0.3) << "what a role does not set is inherited";
  EXPECT_EQ(resolve_role(*s, "openai", "exploit").reasoner, "builtin");
  EXPECT_FALSE(any_model_role(*s, "builtin"))
      << "roles without a reasoner of their own follow --reasoner";
  EXPECT_TRUE(validate(*s, "openai").ok());
}

TEST(ModelSettings, ErrorsNameTheFieldAndWhatIsAllowed) {
  auto role = from_text(R"({"roles": {"navigate": {}}})");
  ASSERT_FALSE(role.ok());
  EXPECT_EQ(role.error().where, "model_backend.roles");
  EXPECT_NE(role.error().what.find("match, explore, exploit or reflect"), std::string::npos);
  auto temp = from_text(R"({"roles": {"explore": {"temperature": 5}}})");
  ASSERT_FALSE(temp.ok());
  EXPECT_EQ(temp.error().where, "model_backend.roles.explore.temperature");
  auto typo = from_text(R"({"modle": "x"})");
  ASSERT_FALSE(typo.ok());
  EXPECT_NE(typo.error().what.find("\"modle\""), std::string::npos);
  auto url = from_text(R"({"base_url": "localhost:8000"})");
  ASSERT_FALSE(url.ok());
  EXPECT_NE(url.error().what.find("http://"), std::string::npos);
  auto fallback = from_text(R"({"fallback": "retry"})");
  ASSERT_FALSE(fallback.ok());
  EXPECT_NE(fallback.error().what.find("builtin or fail"), std::string::npos);
  // An openai role needs a model name.
  ModelBackendSettings no_model;
  const Status st = validate(no_model, "openai");
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message().find("--model"), std::string::npos);
  EXPECT_TRUE(validate(no_model, "builtin").ok());
  EXPECT_FALSE(validate(no_model, "gpt").ok());
}

TEST(ModelSettings, RoundTripsThroughTheAgentConfigJson) {
  AgentConfig c;
  c.reasoner = "openai";
  c.model_backend.model.model = "Qwen/Qwen2-VL-7B-Instruct";
  c.model_backend.model.image_px = 448;
  c.model_backend.fallback = ModelFallback::Fail;
  c.model_backend.cache_dir = "cache";
  c.model_backend.roles["exploit"].model = "cogddn-exploit";
  c.model_backend.roles["exploit"].prompt_style = PromptStyle::ShareGpt;
  const Json j = agent_config_to_json(c);
  ASSERT_TRUE(j.contains("model_backend"));
  EXPECT_EQ(j["model_backend"]["api_key_env"], "") << "only the variable's name is ever written";
  auto back = agent_config_from_json(JsonView(j, ""));
  ASSERT_TRUE(back.ok()) << back.error().message();
  EXPECT_EQ(agent_config_to_json(*back), j);
  EXPECT_EQ(resolve_role(back->model_backend, back->reasoner, "exploit").model.prompt_style,
            PromptStyle::ShareGpt);
  // A builtin agent's provenance is unchanged by the backend settings.
  EXPECT_FALSE(agent_config_to_json(AgentConfig{}).contains("model_backend"));
}

TEST(ModelSettings, AReasonerConfigFileMayChooseTheReasoner) {
  auto j = parse_json_text(
      R"({"reasoner": "openai", "model": "llava", "roles": {"reflect": {"reasoner": "builtin"}}})",
      "f");
  ASSERT_TRUE(j.ok());
  std::string reasoner = "builtin";
  ModelBackendSettings s;
  ASSERT_TRUE(apply_reasoner_config(JsonView(*j, ""), reasoner, s).ok());
  EXPECT_EQ(reasoner, "openai");
  EXPECT_EQ(s.model.model, "llava");
  EXPECT_EQ(resolve_role(s, reasoner, "reflect").reasoner, "builtin");
  auto bad = parse_json_text(R"({"reasoner": "gpt4"})", "f");
  EXPECT_FALSE(apply_reasoner_config(JsonView(*bad, ""), reasoner, s).ok());
  EXPECT_EQ(reasoner, "openai") << "a failed read changes nothing";
}

TEST(PromptTemplates, TheShippedTemplatesLoadAndRender) {
  auto set = PromptSet::load("");
  ASSERT_TRUE(set.ok()) << set.error().message();
  for (const char* role : {"match", "explore", "exploit", "reflect", "annotate"}) {
    EXPECT_FALSE((*set)->get(role).system.empty()) << role;
    EXPECT_FALSE((*set)->get(role).user.empty()) << role;
  }
  const std::string user = render_prompt(
      (*set)->get("annotate").user,
      {{"demand", "I am thirsty"}, {"target", "Mug"}, {"expert_decision", "MoveAhead"}});
  EXPECT_NE(user.find("Demand: I am thirsty"), std::string::npos);
  EXPECT_EQ(user.find("{{"), std::string::npos);
}

TEST(PromptTemplates, AnUnknownPlaceholderIsAnErrorNamingFileAndLine) {
  auto t = parse_prompt_template(
      "# comment\n[system]\nYou help.\n[user]\nDemand: {{demand}}\nSeen: {{detectoins}}\n",
      "explore", "explore.txt");
  ASSERT_FALSE(t.ok());
  EXPECT_EQ(t.error().where, "explore.txt: line 6");
  EXPECT_NE(t.error().what.find("{{detectoins}}"), std::string::npos);
  EXPECT_FALSE(parse_prompt_template("[system]\nonly a system part\n", "explore", "x.txt").ok());
  EXPECT_FALSE(
      parse_prompt_template("text before a section\n[user]\nhi\n", "explore", "x.txt").ok());
  auto ok = parse_prompt_template("[user]\n{{demand}}\n", "match", "m.txt");
  ASSERT_TRUE(ok.ok());
  EXPECT_EQ(ok->system, "");
}

TEST(PromptTemplates, AUsersTemplateDirectoryReplacesTheShippedOne) {
  const fs::path dir = fs::temp_directory_path() / ("cogddn_prompts_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  for (const char* role : {"match", "explore", "exploit", "reflect", "annotate", "repair"})
    fs::copy_file(assets_dir() + "/prompts/" + role + ".txt", dir / (std::string(role) + ".txt"),
                  fs::copy_options::overwrite_existing);
  std::ofstream(dir / "explore.txt") << "[user]\nLook for {{candidates}}. {{bogus}}\n";
  auto set = PromptSet::load(dir.string());
  ASSERT_FALSE(set.ok());
  EXPECT_NE(set.error().message().find("explore.txt: line 2"), std::string::npos)
      << set.error().message();
  std::ofstream(dir / "explore.txt") << "[user]\nLook for {{candidates}}.\n";
  set = PromptSet::load(dir.string());
  ASSERT_TRUE(set.ok()) << set.error().message();
  EXPECT_EQ((*set)->get("explore").user, "Look for {{candidates}}.");
  fs::remove_all(dir);
}

std::shared_ptr<Reasoner> builtin_reasoner() {
  auto m = shared_matcher("");
  EXPECT_TRUE(m.ok());
  return std::make_shared<BuiltinReasoner>(*m);
}

TEST(MakeReasoner, BuiltinStaysTheDefaultAndRolesCanBeMixed) {
  const auto builtin = builtin_reasoner();
  auto plain = make_reasoner("builtin", ModelBackendSettings{}, builtin);
  ASSERT_TRUE(plain.ok());
  EXPECT_EQ(plain->get(), builtin.get());

  test::TestModelServer server;
  ModelBackendSettings s = test::test_settings(server, "gpt-4o");
  s.roles["match"].model = "qwen2-vl-match";
  s.roles["exploit"].model = "qwen2-vl-exploit";
  s.roles["reflect"].reasoner = "builtin";
  auto mixed = make_reasoner("openai", s, builtin);
  ASSERT_TRUE(mixed.ok()) << mixed.error().message();
  EXPECT_EQ((*mixed)->name(),
            "match=openai:qwen2-vl-match explore=openai:gpt-4o exploit=openai:qwen2-vl-exploit "
            "reflect=builtin");
  const auto* router = dynamic_cast<const RoleRouter*>(mixed->get());
  ASSERT_NE(router, nullptr);
  EXPECT_EQ(router->routes().reflect.get(), builtin.get());
  EXPECT_NE(dynamic_cast<const OpenAiReasoner*>(router->routes().exploit.get()), nullptr);

  auto all = make_reasoner("openai", test::test_settings(server, "gpt-4o"), builtin);
  ASSERT_TRUE(all.ok());
  EXPECT_EQ((*all)->name(), "openai:gpt-4o");
}

TEST(MakeReasoner, AMissingKeyVariableFailsAtStartNotMidEpisode) {
  ::unsetenv("COGDDN_UNSET_KEY_FOR_TEST");
  test::TestModelServer server;
  ModelBackendSettings s = test::test_settings(server);
  s.roles["explore"].api_key_env = "COGDDN_UNSET_KEY_FOR_TEST";
  auto r = make_reasoner("openai", s, builtin_reasoner());
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message().find("roles.explore"), std::string::npos) << r.error().message();
  EXPECT_NE(r.error().message().find("COGDDN_UNSET_KEY_FOR_TEST"), std::string::npos);
}

TEST(MakeAgent, BuildsAnOpenAiAgentFromItsConfig) {
  test::TestModelServer server;
  AgentConfig c;
  c.reasoner = "openai";
  c.model_backend = test::test_settings(server);
  auto agent =
      make_agent(c, AgentContext{"I am thirsty", {"Mug"}, nullptr, {}, "e1", "", 1.576, "gen:0"});
  ASSERT_TRUE(agent.ok()) << agent.error().message();
  const auto* cog = dynamic_cast<const CogDdnAgent*>(agent->get());
  ASSERT_NE(cog, nullptr);
  EXPECT_EQ(cog->modality(), "RGB-D + detections");
  c.model_backend.model.model.clear();
  auto none =
      make_agent(c, AgentContext{"I am thirsty", {"Mug"}, nullptr, {}, "e1", "", 1.576, "gen:0"});
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.error().message().find("names no model"), std::string::npos);
}

TEST(ResponseCacheDefault, EvaluationsCacheUnlessTheSettingsAlreadyDecide) {
  {
    test::ScopedEnv xdg("XDG_CACHE_HOME", "/tmp/cogddn-xdg-test");
    EXPECT_EQ(default_model_cache_dir(), "/tmp/cogddn-xdg-test/cogddn/model_replies");
  }
  ModelBackendSettings unset;  // run and serve leave it unset: no cache
  ASSERT_FALSE(unset.cache_dir);
  use_default_cache(unset, "/tmp/replies");
  EXPECT_EQ(unset.cache_dir, std::optional<std::string>("/tmp/replies"));
  ModelBackendSettings off;
  off.cache_dir = "";  // --model-cache off
  use_default_cache(off, "/tmp/replies");
  EXPECT_EQ(off.cache_dir, std::optional<std::string>(""));
  ModelBackendSettings chosen;
  chosen.cache_dir = "/data/mine";
  use_default_cache(chosen, "/tmp/replies");
  EXPECT_EQ(chosen.cache_dir, std::optional<std::string>("/data/mine"));
}

}  // namespace
}  // namespace cogddn::core
