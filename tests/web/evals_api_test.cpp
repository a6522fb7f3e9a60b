// /v1/evals through a real HTTP client: an evaluation started over HTTP runs to its results,
// can be cancelled, and refuses configurations (and file names) the server does not allow.
#include <chrono>
#include <thread>

#include "tests/web/web_test_support.h"

namespace cogddn::web {
namespace {

using test::expect_error;
using test::post_json;
using test::TempDir;
using test::TestServer;

core::Json small_eval(int episodes) {
  return {{"cells", {"unseen-unseen"}},
          {"episodes_per_cell", episodes},
          {"jobs", 1},
          {"max_steps", 8},
          {"seed", 3},
          {"agent", {{"perception", "oracle"}}}};
}

core::Json wait_until_over(httplib::Client& c, const std::string& id) {
  core::Json e;
  for (int i = 0; i < 1800; ++i) {
    e = test::body_json(c.Get(("/v1/evals/" + id).c_str()));
    if (e["progress"]["state"] != "running") return e;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ADD_FAILURE() << "the evaluation did not end: " << e.dump();
  return e;
}

TEST(EvalsApi, AnEvaluationRunsToItsResults) {
  TempDir dir;
  ServerSpec spec = test::test_spec(dir);
  spec.runs_dir = dir / "runs";
  TestServer s(spec);
  auto c = s.client();
  auto r = post_json(*c, "/v1/evals", small_eval(2));
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 202) << r->body;
  const core::Json started = test::body_json(r);
  const std::string id = started["id"];
  EXPECT_EQ(r->get_header_value("Location"), "/v1/evals/" + id);
  EXPECT_EQ(started["out_dir"], dir / "runs/evals/" + id);
  EXPECT_TRUE(started["config"]["primitives"].get<bool>());  // the server draws primitives

  const core::Json over = wait_until_over(*c, id);
  EXPECT_EQ(over["progress"]["state"], "finished") << over.dump();
  EXPECT_EQ(over["progress"]["done"], 2);
  EXPECT_EQ(over["progress"]["total"], 2);
  auto res = c->Get(("/v1/evals/" + id + "/results").c_str());
  ASSERT_TRUE(res);
  ASSERT_EQ(res->status, 200);
  const core::Json results = test::body_json(res);
  ASSERT_EQ(results["results"].size(), 2u);
  EXPECT_EQ(results["results"][0]["cell"], "unseen-unseen");
  EXPECT_EQ(results["summary"]["episodes"], 2);
  EXPECT_TRUE(results["summary"]["cells"].contains("unseen-unseen"));
  EXPECT_TRUE(std::filesystem::exists(dir / "runs/evals/" + id + "/results.jsonl"));
  const core::Json listed = test::body_json(c->Get("/v1/evals"));
  ASSERT_EQ(listed["evals"].size(), 1u);
  EXPECT_EQ(listed["evals"][0]["id"], id);
  // A finished evaluation cannot be cancelled; its results stay as they are.
  const core::Json late =
      expect_error(c->Post(("/v1/evals/" + id + "/cancel").c_str()), 409, "not_running");
  EXPECT_EQ(late["state"], "finished");
  EXPECT_EQ(test::body_json(c->Get(("/v1/evals/" + id).c_str()))["progress"]["state"], "finished");
}

TEST(EvalsApi, CancelStopsARunningEvaluation) {
  TempDir dir;
  TestServer s(test::test_spec(dir));
  auto c = s.client();
  auto r = post_json(*c, "/v1/evals", small_eval(200));
  ASSERT_EQ(r->status, 202) << r->body;
  const std::string id = test::body_json(r)["id"];
  auto cancel = c->Post(("/v1/evals/" + id + "/cancel").c_str());
  ASSERT_TRUE(cancel);
  EXPECT_EQ(cancel->status, 202);
  const core::Json over = wait_until_over(*c, id);
  EXPECT_EQ(over["progress"]["state"], "cancelled") << over.dump();
  EXPECT_LT(over["progress"]["done"].get<int>(), 200);
}

TEST(EvalsApi, BadConfigurationsAndServerFieldsAre422) {
  TempDir dir;
  ServerSpec spec = test::test_spec(dir);
  spec.max_evals = 1;
  TestServer s(spec);
  auto c = s.client();
  auto message = [&](const core::Json& body) {
    return expect_error(post_json(*c, "/v1/evals", body), 422, "invalid")
        .value("message", std::string());
  };
  core::Json zero = small_eval(1);
  zero["episodes_per_cell"] = 0;
  EXPECT_NE(message(zero).find("episodes_per_cell"), std::string::npos);
  core::Json cell = small_eval(1);
  cell["cells"] = {"kitchen"};
  EXPECT_NE(message(cell).find("kitchen"), std::string::npos);
  core::Json out = small_eval(1);
  out["out_dir"] = "/tmp/elsewhere";
  EXPECT_NE(message(out).find("out_dir"), std::string::npos);
  core::Json kb_path = small_eval(1);
  kb_path["kb_path"] = "/tmp/other.sqlite";
  EXPECT_NE(message(kb_path).find("kb_path"), std::string::npos);
  core::Json scenes = small_eval(1);
  scenes["unseen_scenes"] = "/etc";
  EXPECT_NE(message(scenes).find("unseen_scenes"), std::string::npos);
  core::Json jobs = small_eval(1);
  jobs["jobs"] = 64;
  EXPECT_NE(message(jobs).find("jobs"), std::string::npos);
  expect_error(c->Post("/v1/evals", "{,}", "application/json"), 400, "bad_request");
  expect_error(c->Get("/v1/evals/nope"), 404, "not_found");
  expect_error(c->Get("/v1/evals/nope/results"), 404, "not_found");
  expect_error(c->Post("/v1/evals/nope/cancel"), 404, "not_found");
  // One evaluation at a time on this server.
  auto first = post_json(*c, "/v1/evals", small_eval(200));
  ASSERT_EQ(first->status, 202) << first->body;
  expect_error(post_json(*c, "/v1/evals", small_eval(1)), 503, "too_many_evals");
  c->Post(("/v1/evals/" + test::body_json(first)["id"].get<std::string>() + "/cancel").c_str());
}

}  // namespace
}  // namespace cogddn::web
