// /v1/runs through a real HTTP client: creating runs from every house source, stepping by
// hand and by the agent, records and frames, run/pause/reset/delete, the live-run cap, idle
// expiry, run directories, and several clients stepping different runs at once.
#include <chrono>
#include <fstream>
#include <thread>

#include "core/common/image.h"
#include "sim/house/house_ref.h"
#include "sim/house/procthor_io.h"
#include "tests/web/web_test_support.h"

namespace cogddn::web {
namespace {

using test::expect_error;
using test::post_json;
using test::TempDir;
using test::TestServer;

core::Json thirsty(int max_steps = 30, int seed = 1) {
  return {{"house", {{"seed", seed}}},
          {"demand", "I am thirsty"},
          {"max_steps", max_steps},
          {"config", {{"perception", "oracle"}}}};
}

std::string create(httplib::Client& c, const core::Json& body) {
  auto r = post_json(c, "/v1/runs", body);
  EXPECT_TRUE(r);
  if (!r) return "";
  EXPECT_EQ(r->status, 201) << r->body;
  if (r->status != 201) return "";
  const core::Json j = test::body_json(r);
  EXPECT_EQ(r->get_header_value("Location"), "/v1/runs/" + j["id"].get<std::string>());
  return j["id"];
}

core::Json status(httplib::Client& c, const std::string& id) {
  auto r = c.Get(("/v1/runs/" + id).c_str());
  EXPECT_TRUE(r && r->status == 200);
  return test::body_json(r);
}

// Polls until `done` holds for the run's status (or a minute passes).
core::Json wait_for(httplib::Client& c, const std::string& id,
                    const std::function<bool(const core::Json&)>& done) {
  core::Json s;
  for (int i = 0; i < 600; ++i) {
    s = status(c, id);
    if (done(s)) return s;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ADD_FAILURE() << "timed out: " << s.dump();
  return s;
}

core::Image png_of(httplib::Client& c, const std::string& path) {
  auto r = c.Get(path.c_str());
  EXPECT_TRUE(r);
  if (!r) return {};
  EXPECT_EQ(r->status, 200) << path << ": " << r->body;
  EXPECT_EQ(r->get_header_value("Content-Type"), "image/png") << path;
  auto img = core::decode_png(std::vector<uint8_t>(r->body.begin(), r->body.end()), path);
  EXPECT_TRUE(img.ok()) << path;
  return img.ok() ? *img : core::Image{};
}

class RunsApi : public ::testing::Test {
 protected:
  void SetUp() override { server_ = std::make_unique<TestServer>(test::test_spec(dir_)); }
  TempDir dir_;
  std::unique_ptr<TestServer> server_;
};

TEST_F(RunsApi, StepZeroIsTheFirstObservationAndStepNFollowsTheNthAction) {
  auto c = server_->client();
  const std::string id = create(*c, thirsty());
  ASSERT_FALSE(id.empty());
  core::Json s = status(*c, id);
  EXPECT_EQ(s["state"], "ready");
  EXPECT_EQ(s["steps"], 0);
  EXPECT_EQ(s["episode"]["demand"], "I am thirsty");
  EXPECT_EQ(s["episode"]["house"], "gen:1");
  EXPECT_EQ(s["config"]["perception"], "oracle");
  EXPECT_EQ(s["config"]["memory"], "short");  // the server's default under the client's fields
  EXPECT_FALSE(s["episode"]["goal_categories"].empty());

  auto manual = post_json(*c, "/v1/runs/" + id + "/step", {{"action", "RotateLeft"}});
  ASSERT_TRUE(manual);
  ASSERT_EQ(manual->status, 200) << manual->body;
  core::Json m = test::body_json(manual);
  EXPECT_EQ(m["result"], "ok");
  EXPECT_EQ(m["steps"], core::Json::array({0}));
  EXPECT_EQ(m["records"][0]["action"], "RotateLeft");
  EXPECT_EQ(m["records"][0]["process"], "manual");
  EXPECT_EQ(m["status"]["steps"], 1);
  EXPECT_EQ(m["status"]["pose"]["yaw_deg"], (s["pose"]["yaw_deg"].get<int>() + 330) % 360);

  auto agent = post_json(*c, "/v1/runs/" + id + "/step", {{"auto", true}});
  ASSERT_TRUE(agent);
  ASSERT_EQ(agent->status, 200) << agent->body;
  core::Json a = test::body_json(agent);
  EXPECT_EQ(a["steps"], core::Json::array({1}));
  const core::Json& rec = a["records"][0];
  EXPECT_NE(rec["process"], "manual");
  EXPECT_FALSE(rec["thought"]["reasoning"].get<std::string>().empty());
  EXPECT_FALSE(rec["thought"]["decision"].empty());
  EXPECT_TRUE(rec["action"].is_string());
  EXPECT_EQ(a["status"]["steps"], 2);

  auto all = c->Get(("/v1/runs/" + id + "/steps").c_str());
  ASSERT_TRUE(all);
  const core::Json steps = test::body_json(all);
  EXPECT_EQ(steps["total"], 3);
  ASSERT_EQ(steps["steps"].size(), 3u);
  for (int n = 0; n < 3; ++n) EXPECT_EQ(steps["steps"][n]["step"], n);
  EXPECT_TRUE(steps["steps"][2]["action"].is_null());  // the current observation: not decided yet
  auto slice = test::body_json(c->Get(("/v1/runs/" + id + "/steps?from=1&to=2").c_str()));
  ASSERT_EQ(slice["steps"].size(), 1u);
  EXPECT_EQ(slice["steps"][0]["step"], 1);
  auto one = test::body_json(c->Get(("/v1/runs/" + id + "/steps/1").c_str()));
  EXPECT_EQ(one, rec);
}

TEST_F(RunsApi, FramesComeAsPngsForEveryStep) {
  auto c = server_->client();
  const std::string id = create(*c, thirsty());
  ASSERT_EQ(post_json(*c, "/v1/runs/" + id + "/step", {{"action", "RotateRight"}})->status, 200);
  ASSERT_EQ(post_json(*c, "/v1/runs/" + id + "/step", {{"auto", true}})->status, 200);
  const std::string base = "/v1/runs/" + id + "/steps/";
  const core::Image rgb0 = png_of(*c, base + "0/rgb.png"), rgb1 = png_of(*c, base + "1/rgb.png");
  ASSERT_FALSE(rgb0.empty());
  EXPECT_EQ(rgb0.channels, 3);
  EXPECT_EQ(rgb0.width, rgb1.width);
  EXPECT_NE(rgb0.pixels, rgb1.pixels);  // turned 30 degrees: another view
  EXPECT_EQ(png_of(*c, base + "1/depth.png").width, rgb0.width);
  EXPECT_EQ(png_of(*c, base + "1/ids.png").width, rgb0.width);
  const core::Image det = png_of(*c, base + "1/detections.png");
  EXPECT_EQ(det.width, 2 * rgb0.width);
  const core::Image map0 = png_of(*c, base + "0/topdown.png"),
                    map2 = png_of(*c, base + "2/topdown.png");
  ASSERT_FALSE(map0.empty());
  EXPECT_EQ(map0.width, map2.width);
  EXPECT_NE(map0.pixels, map2.pixels);  // the agent marker turned
  expect_error(c->Get((base + "3/rgb.png").c_str()), 404, "not_found");
  expect_error(c->Get((base + "x/rgb.png").c_str()), 404, "not_found");
  expect_error(c->Get((base + "1/normals.png").c_str()), 404, "not_found");
}

// Agent steps until something is detected (manual steps run no perception): that step, or -1
// after 25 steps without a detection.
int step_until_detected(httplib::Client& c, const std::string& id) {
  for (int i = 0; i < 25; ++i) {
    auto r = test::body_json(post_json(c, "/v1/runs/" + id + "/step", {{"auto", true}}));
    if (r["result"] != "ok") break;
    if (!r["records"][0]["detections"].empty()) return r["records"][0]["step"];
  }
  return -1;
}

TEST_F(RunsApi, TheDetectionsOverlayDrawsOnTheFrame) {
  auto c = server_->client();
  const std::string id = create(*c, thirsty(40, 2));
  const int step = step_until_detected(*c, id);
  ASSERT_GE(step, 0) << "nothing was detected in 25 steps";
  const std::string base = "/v1/runs/" + id + "/steps/" + std::to_string(step);
  const core::Image rgb = png_of(*c, base + "/rgb.png"), det = png_of(*c, base + "/detections.png");
  ASSERT_EQ(det.width, 2 * rgb.width);
  // Away from boxes the overlay is the frame scaled up; on a box outline it is not.
  const core::Json rec = test::body_json(c->Get(base.c_str()));
  const core::Json box = rec["detections"][0]["box"];
  const int x = box[0].get<int>() * 2, y = (box[1].get<int>() + box[3].get<int>());
  const uint8_t* on_edge = det.at(x, y);
  const uint8_t* src = rgb.at(box[0].get<int>(), y / 2);
  EXPECT_TRUE(on_edge[0] != src[0] || on_edge[1] != src[1] || on_edge[2] != src[2]);
}

// The truth overlay: the step's detections against the frame's exact ones. The server's
// default perception is noisy, so every detection is a true or a false positive, and what
// noisy dropped shows as a miss.
TEST_F(RunsApi, TheTruthComparesEveryDetectionWithTheFramesExactOnes) {
  auto c = server_->client();
  const std::string id = create(*c, thirsty(40, 2));
  const int step = step_until_detected(*c, id);
  ASSERT_GE(step, 0) << "nothing was detected in 25 steps";
  const std::string base = "/v1/runs/" + id + "/steps/" + std::to_string(step);
  const core::Json rec = test::body_json(c->Get(base.c_str()));
  const core::Json truth = test::body_json(c->Get((base + "/truth.json").c_str()));
  ASSERT_TRUE(truth.contains("items")) << truth.dump();
  int tp = 0, fp = 0, miss = 0;
  std::set<int> detections;
  for (const core::Json& item : truth["items"]) {
    const std::string kind = item["kind"];
    if (kind == "true_positive") {
      ++tp;
      EXPECT_GE(item["iou"].get<double>(), 0.5) << item.dump();
      EXPECT_LE(item["iou"].get<double>(), 1.0) << item.dump();
    }
    fp += kind == "false_positive";
    miss += kind == "miss";
    if (kind != "miss") {
      detections.insert(item["detection"].get<int>());
      EXPECT_EQ(item["category"], rec["detections"][item["detection"].get<int>()]["category"]);
    } else {
      EXPECT_GE(item["pixels"].get<int>(), truth["min_pixels"].get<int>()) << item.dump();
    }
  }
  EXPECT_EQ(truth["true_positives"], tp);
  EXPECT_EQ(truth["false_positives"], fp);
  EXPECT_EQ(truth["misses"], miss);
  EXPECT_GT(tp, 0) << truth.dump();
  // every detection is judged once, unless it matched an object too small to count
  EXPECT_LE(detections.size(), rec["detections"].size());
  EXPECT_EQ(size_t(tp + fp), detections.size());
  const core::Image rgb = png_of(*c, base + "/rgb.png"), img = png_of(*c, base + "/truth.png");
  EXPECT_EQ(img.width, 2 * rgb.width);
  expect_error(c->Get(("/v1/runs/" + id + "/steps/999/truth.json").c_str()), 404, "not_found");
}

TEST_F(RunsApi, AnUnknownActionIs422AndListsTheValidOnes) {
  auto c = server_->client();
  const std::string id = create(*c, thirsty());
  const core::Json e =
      expect_error(post_json(*c, "/v1/runs/" + id + "/step", {{"action", "Fly"}}), 422, "invalid");
  EXPECT_NE(e["message"].get<std::string>().find("MoveAhead"), std::string::npos);
  ASSERT_EQ(e["valid_actions"].size(), 6u);
  EXPECT_EQ(e["valid_actions"][0], "MoveAhead");
  expect_error(post_json(*c, "/v1/runs/" + id + "/step", core::Json::object()), 422, "invalid");
  expect_error(post_json(*c, "/v1/runs/" + id + "/step", {{"action", "MoveAhead"}, {"auto", true}}),
               422);
  expect_error(post_json(*c, "/v1/runs/" + id + "/step", {{"action", 3}}), 422);
  expect_error(
      post_json(*c, "/v1/runs/" + id + "/step", {{"action", "MoveAhead"}, {"box", {1, 2, 3, 4}}}),
      422);
  expect_error(post_json(*c, "/v1/runs/" + id + "/step", {{"speed", 2}}), 422);
  expect_error(c->Post(("/v1/runs/" + id + "/step").c_str(), "{\"action\":", "application/json"),
               400, "bad_request");
  EXPECT_EQ(status(*c, id)["steps"], 0);  // nothing was applied
}

TEST_F(RunsApi, BadRunRequestsSayWhichField) {
  auto c = server_->client();
  auto message = [&](const core::Json& body) {
    const core::Json e = expect_error(post_json(*c, "/v1/runs", body), 422, "invalid");
    return e.value("message", std::string());
  };
  EXPECT_NE(message({{"house", {{"seed", 1}}}}).find("demand"), std::string::npos);
  EXPECT_NE(message({{"demand", "  "}}).find("demand"), std::string::npos);
  EXPECT_NE(message({{"demand", "x"}, {"house", {{"seed", 1}, {"ref", "gen:2"}}}}).find("house"),
            std::string::npos);
  EXPECT_NE(message({{"demand", "x"}, {"house", {{"ref", "gen:abc"}}}}).find("gen:abc"),
            std::string::npos);
  EXPECT_NE(message({{"demand", "x"}, {"goals", {"Unicorn"}}}).find("Unicorn"), std::string::npos);
  EXPECT_NE(message({{"demand", "x"}, {"max_steps", 0}}).find("max_steps"), std::string::npos);
  EXPECT_NE(message({{"demand", "x"}, {"config", {{"memory", "long"}}}}).find("config.memory"),
            std::string::npos);
  EXPECT_NE(message({{"demand", "x"}, {"colour", "red"}}).find("colour"), std::string::npos);
  EXPECT_NE(message({{"demand", "x"},
                     {"start", {{"x", 0}, {"z", 0}, {"yaw_deg", 45}, {"horizon_deg", 0}}}})
                .find("yaw_deg"),
            std::string::npos);
  EXPECT_NE(message({{"demand", "x"},
                     {"start", {{"x", -50}, {"z", -50}, {"yaw_deg", 0}, {"horizon_deg", 0}}}})
                .find("start"),
            std::string::npos);
  EXPECT_NE(message({{"demand", "x"}, {"name", "../escape"}}).find("name"), std::string::npos);
  EXPECT_NE(message({{"demand", "x"},
                     {"config", {{"model_backend", {{"base_url", "http://elsewhere/v1"}}}}}})
                .find("base_url"),
            std::string::npos);
  EXPECT_EQ(test::body_json(c->Get("/v1/runs"))["runs"].size(), 0u);  // none was created
}

TEST_F(RunsApi, ClientsCannotNameFilesWithoutADataFolder) {
  auto c = server_->client();
  const core::Json e = expect_error(
      post_json(*c, "/v1/runs", {{"demand", "x"}, {"house", {{"ref", "/etc/passwd"}}}}), 422,
      "invalid");
  EXPECT_NE(e["message"].get<std::string>().find("--data"), std::string::npos);
  expect_error(post_json(*c, "/v1/runs",
                         {{"demand", "x"}, {"config", {{"train_instructions", "/etc/hosts"}}}}),
               422);
}

TEST_F(RunsApi, UnknownRunsAre404) {
  auto c = server_->client();
  const core::Json e = expect_error(c->Get("/v1/runs/nope"), 404, "not_found");
  EXPECT_EQ(e["message"], "no run \"nope\"");
  expect_error(post_json(*c, "/v1/runs/nope/step", {{"auto", true}}), 404);
  expect_error(c->Get("/v1/runs/nope/steps/0"), 404);
  expect_error(c->Get("/v1/runs/nope/steps/0/rgb.png"), 404);
  expect_error(c->Delete("/v1/runs/nope"), 404);
  expect_error(c->Post("/v1/runs/nope/reset"), 404);
}

TEST_F(RunsApi, AFinishedEpisodeAnswers409) {
  auto c = server_->client();
  const std::string id = create(*c, thirsty(2));
  ASSERT_EQ(post_json(*c, "/v1/runs/" + id + "/step", {{"action", "RotateLeft"}})->status, 200);
  ASSERT_EQ(post_json(*c, "/v1/runs/" + id + "/step", {{"action", "RotateLeft"}})->status, 200);
  const core::Json e =
      expect_error(post_json(*c, "/v1/runs/" + id + "/step", {{"auto", true}}), 409, "finished");
  EXPECT_EQ(e["status"]["state"], "finished");
  EXPECT_EQ(e["status"]["steps"], 2);
}

TEST_F(RunsApi, DoneEndsTheEpisodeAndScoresIt) {
  auto c = server_->client();
  const std::string id = create(*c, thirsty());
  auto r = post_json(*c, "/v1/runs/" + id + "/step", {{"action", "Done"}, {"box", {0, 0, 10, 10}}});
  ASSERT_EQ(r->status, 200) << r->body;
  const core::Json s = test::body_json(r)["status"];
  EXPECT_EQ(s["state"], "finished");
  EXPECT_EQ(s["called_done"], true);
  EXPECT_TRUE(s["metrics"]["nsr"].is_boolean());
  EXPECT_EQ(test::body_json(r)["records"][0]["selected_box"], core::Json::array({0, 0, 10, 10}));
}

TEST_F(RunsApi, RunReturnsAtOnceAndTheAgentGoesOnToTheEnd) {
  auto c = server_->client();
  const std::string id = create(*c, thirsty(12));
  auto r = c->Post(("/v1/runs/" + id + "/run").c_str());
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 202) << r->body;
  const core::Json s =
      wait_for(*c, id, [](const core::Json& j) { return j["state"] == "finished"; });
  EXPECT_GE(s["steps"].get<int>(), 1);
  EXPECT_LE(s["steps"].get<int>(), 12);
  EXPECT_EQ(test::body_json(c->Get(("/v1/runs/" + id + "/steps").c_str()))["total"],
            s["steps"].get<int>() + 1);
  expect_error(post_json(*c, "/v1/runs/" + id + "/run", {{"max_steps", -1}}), 422);
}

TEST_F(RunsApi, PauseStopsARunBeforeTheEnd) {
  auto c = server_->client();
  const std::string id = create(*c, thirsty(3000));
  ASSERT_EQ(c->Post(("/v1/runs/" + id + "/run").c_str())->status, 202);
  wait_for(*c, id, [](const core::Json& j) { return j["steps"].get<int>() >= 2; });
  auto p = c->Post(("/v1/runs/" + id + "/pause").c_str());
  ASSERT_TRUE(p);
  ASSERT_EQ(p->status, 200) << p->body;
  const core::Json s = test::body_json(p)["status"];
  EXPECT_EQ(s["state"], "paused");
  EXPECT_FALSE(s["busy"].get<bool>());
  EXPECT_LT(s["steps"].get<int>(), 3000);
  const int paused_at = s["steps"];
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_EQ(status(*c, id)["steps"], paused_at);
}

TEST_F(RunsApi, ResetGoesBackToStepZero) {
  auto c = server_->client();
  const std::string id = create(*c, thirsty());
  const core::Json start = status(*c, id)["pose"];
  for (int i = 0; i < 3; ++i)
    ASSERT_EQ(post_json(*c, "/v1/runs/" + id + "/step", {{"auto", true}})->status, 200);
  auto r = c->Post(("/v1/runs/" + id + "/reset").c_str());
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  EXPECT_EQ(test::body_json(r)["status"]["steps"], 0);
  EXPECT_EQ(test::body_json(r)["status"]["pose"], start);
  EXPECT_EQ(test::body_json(c->Get(("/v1/runs/" + id + "/steps").c_str()))["total"], 1);
  wait_for(*c, id, [](const core::Json& j) { return j["episode_index"] == 1; });
}

TEST_F(RunsApi, WaitFalseAnswers202AndTheStepStillHappens) {
  auto c = server_->client();
  const std::string id = create(*c, thirsty());
  auto r = post_json(*c, "/v1/runs/" + id + "/step?wait=false", {{"auto", true}});
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 202);
  EXPECT_EQ(test::body_json(r)["result"], "pending");
  wait_for(*c, id, [](const core::Json& j) { return j["steps"] == 1 && !j["busy"].get<bool>(); });
  expect_error(post_json(*c, "/v1/runs/" + id + "/step?wait=maybe", {{"auto", true}}), 422);
}

TEST_F(RunsApi, DeleteClosesTheRun) {
  auto c = server_->client();
  const std::string id = create(*c, thirsty());
  auto r = c->Delete(("/v1/runs/" + id).c_str());
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 204);
  expect_error(c->Get(("/v1/runs/" + id).c_str()), 404);
  expect_error(c->Delete(("/v1/runs/" + id).c_str()), 404);
}

TEST_F(RunsApi, AnInlineProcthorHouseRuns) {
  auto house = sim::load_house_ref("gen:3", sim::AssetResolver());
  ASSERT_TRUE(house.ok());
  auto c = server_->client();
  const std::string id = create(*c, {{"house", {{"procthor", sim::house_to_json(*house)}}},
                                     {"demand", "I want to watch the news"},
                                     {"max_steps", 10}});
  ASSERT_FALSE(id.empty());
  EXPECT_EQ(status(*c, id)["episode"]["house"], "inline");
  EXPECT_EQ(post_json(*c, "/v1/runs/" + id + "/step", {{"auto", true}})->status, 200);
  const core::Json e = expect_error(
      post_json(*c, "/v1/runs", {{"house", {{"procthor", {{"rooms", 3}}}}}, {"demand", "x"}}), 422);
  EXPECT_NE(e["message"].get<std::string>().find("house.procthor"), std::string::npos);
}

TEST_F(RunsApi, ADemandNothingSatisfiesIsRefusedUnlessGoalsAreGiven) {
  auto c = server_->client();
  const core::Json e =
      expect_error(post_json(*c, "/v1/runs",
                             {{"house", {{"ref", "gen:3"}}}, {"demand", "I want to ride a horse"}}),
                   422);
  EXPECT_NE(e["message"].get<std::string>().find("nothing in the category table"),
            std::string::npos)
      << e;
  EXPECT_FALSE(create(*c, {{"house", {{"ref", "gen:3"}}},
                           {"demand", "I want to ride a horse"},
                           {"goals", {"Television"}}})
                   .empty());
}

// As `curl -d @house.json` sends it: labelled as a form, larger than cpp-httplib's 8 KiB
// form limit.
TEST_F(RunsApi, AJsonBodyLabelledAsAFormIsReadAsJsonWhateverItsSize) {
  auto house = sim::load_house_ref("gen:3", sim::AssetResolver());
  ASSERT_TRUE(house.ok());
  const core::Json body = {{"house", {{"procthor", sim::house_to_json(*house)}}},
                           {"demand", "I want to watch the news"},
                           {"max_steps", 10}};
  ASSERT_GT(body.dump().size(), 16u * 1024);
  auto c = server_->client();
  auto r = c->Post("/v1/runs", body.dump(), "application/x-www-form-urlencoded");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 201) << r->body;
}

TEST_F(RunsApi, SeveralClientsStepDifferentRunsAtOnce) {
  constexpr int kRuns = 4, kSteps = 6;
  std::vector<std::string> ids;
  for (int i = 0; i < kRuns; ++i) ids.push_back(create(*server_->client(), thirsty(50, i + 1)));
  std::vector<std::thread> threads;
  std::atomic<int> ok{0};
  for (int i = 0; i < kRuns; ++i)
    threads.emplace_back([&, i] {
      auto c = server_->client();
      for (int k = 0; k < kSteps; ++k) {
        auto r = post_json(*c, "/v1/runs/" + ids[size_t(i)] + "/step", {{"auto", true}});
        if (r && r->status == 200 && test::body_json(r)["steps"] == core::Json::array({k})) ++ok;
        auto g = c->Get(
            ("/v1/runs/" + ids[size_t(i)] + "/steps/" + std::to_string(k) + "/rgb.png").c_str());
        if (!g || g->status != 200) --ok;
      }
    });
  for (auto& t : threads) t.join();
  EXPECT_EQ(ok, kRuns * kSteps);
  auto c = server_->client();
  for (const std::string& id : ids) EXPECT_EQ(status(*c, id)["steps"], kSteps);
}

TEST_F(RunsApi, ABusyRunDoesNotHoldUpAnother) {
  auto c = server_->client();
  const std::string slow = create(*c, thirsty(3000, 1)), quick = create(*c, thirsty(30, 2));
  ASSERT_EQ(c->Post(("/v1/runs/" + slow + "/run").c_str())->status, 202);
  wait_for(*c, slow, [](const core::Json& j) { return j["busy"].get<bool>(); });
  // While the first run's worker is deciding, the second run's steps complete.
  for (int i = 0; i < 3; ++i) {
    auto r = post_json(*c, "/v1/runs/" + quick + "/step", {{"auto", true}});
    ASSERT_EQ(r->status, 200);
  }
  const core::Json s = status(*c, slow);
  EXPECT_EQ(s["state"], "running");
  EXPECT_TRUE(s["busy"].get<bool>());
  EXPECT_EQ(c->Delete(("/v1/runs/" + slow).c_str())->status,
            204);  // closing a busy run answers at once
}

TEST(RunsApiLimits, AFullServerAnswers503UntilARunCloses) {
  TempDir dir;
  ServerSpec spec = test::test_spec(dir);
  spec.runs.max_runs = 2;
  TestServer s(spec);
  auto c = s.client();
  const std::string a = create(*c, thirsty()), b = create(*c, thirsty());
  ASSERT_FALSE(a.empty());
  ASSERT_FALSE(b.empty());
  const core::Json e = expect_error(post_json(*c, "/v1/runs", thirsty()), 503, "too_many_runs");
  EXPECT_NE(e["message"].get<std::string>().find("2"), std::string::npos);
  ASSERT_EQ(c->Delete(("/v1/runs/" + a).c_str())->status, 204);
  EXPECT_FALSE(create(*c, thirsty()).empty());
}

TEST(RunsApiLimits, IdleRunsExpire) {
  TempDir dir;
  ServerSpec spec = test::test_spec(dir);
  spec.runs.idle_timeout_s = 0.4;
  spec.runs.sweep_interval_s = 0.1;
  TestServer s(spec);
  auto c = s.client();
  const std::string id = create(*c, thirsty());
  ASSERT_EQ(c->Get(("/v1/runs/" + id).c_str())->status, 200);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  expect_error(c->Get(("/v1/runs/" + id).c_str()), 404);
  EXPECT_EQ(test::body_json(c->Get("/v1/health"))["runs"]["live"], 0);
}

TEST(RunsApiFiles, RunDirectoriesStayInsideTheRunsFolder) {
  TempDir dir;
  ServerSpec spec = test::test_spec(dir);
  spec.runs_dir = dir / "runs";
  TestServer s(spec);
  auto c = s.client();
  core::Json body = thirsty();
  body["name"] = "trial-1";
  const std::string id = create(*c, body);
  for (int i = 0; i < 3; ++i)
    ASSERT_EQ(post_json(*c, "/v1/runs/" + id + "/step", {{"auto", true}})->status, 200);
  const std::string run_dir = status(*c, id)["run_dir"];
  const std::string root = std::filesystem::weakly_canonical(dir / "runs").string();
  ASSERT_EQ(run_dir.rfind(root + "/", 0), 0u) << run_dir;
  EXPECT_NE(run_dir.find("trial-1"), std::string::npos);
  // Records 0..2 are complete (each has its action); the current observation is not yet.
  std::ifstream trace(run_dir + "/trace.jsonl");
  int lines = 0;
  for (std::string line; std::getline(trace, line);) ++lines;
  EXPECT_EQ(lines, 3);
  EXPECT_TRUE(std::filesystem::exists(run_dir + "/frames/0002.png"));
  auto header = core::read_json_file(run_dir + "/run.json");
  ASSERT_TRUE(header.ok());
  EXPECT_EQ((*header)["id"], id);
  // A reset starts a new directory for the new episode.
  ASSERT_EQ(c->Post(("/v1/runs/" + id + "/reset").c_str())->status, 200);
  ASSERT_EQ(post_json(*c, "/v1/runs/" + id + "/step", {{"action", "Done"}})->status, 200);
  const std::string second = status(*c, id)["run_dir"];
  EXPECT_NE(second, run_dir);
  auto finished = core::read_json_file(second + "/run.json");
  ASSERT_TRUE(finished.ok());
  EXPECT_TRUE((*finished).contains("outcome"));
}

TEST(RunsApiFiles, AFailedCreationLeavesNoFolderBehind) {
  TempDir dir;
  ServerSpec spec = test::test_spec(dir);
  spec.runs_dir = dir / "runs";
  TestServer s(spec);
  auto c = s.client();
  core::Json blocked = thirsty();
  blocked["start"] = {{"x", -50}, {"z", -50}, {"yaw_deg", 0}, {"horizon_deg", 0}};  // outside
  expect_error(post_json(*c, "/v1/runs", blocked), 422);
  core::Json unknown_goal = thirsty();
  unknown_goal["goals"] = {"Unicorn"};
  expect_error(post_json(*c, "/v1/runs", unknown_goal), 422);
  std::error_code ec;
  const bool empty =
      !std::filesystem::exists(dir / "runs", ec) || std::filesystem::is_empty(dir / "runs", ec);
  EXPECT_TRUE(empty) << "a folder was left under " << (dir / "runs");
}

TEST(RunsApiFiles, HouseFilesComeOnlyFromTheDataFolder) {
  TempDir dir;
  std::filesystem::create_directories(dir / "data");
  auto house = sim::load_house_ref("gen:4", sim::AssetResolver());
  ASSERT_TRUE(house.ok());
  ASSERT_TRUE(sim::save_house(*house, dir / "data/house.json").ok());
  ASSERT_TRUE(sim::save_house(*house, dir / "outside.json").ok());
  ServerSpec spec = test::test_spec(dir);
  spec.data_dir = dir / "data";
  TestServer s(spec);
  auto c = s.client();
  const std::string id =
      create(*c, {{"house", {{"ref", "house.json"}}}, {"demand", "I am thirsty"}});
  ASSERT_FALSE(id.empty());
  EXPECT_EQ(status(*c, id)["episode"]["house"], "house.json");
  for (const std::string& ref :
       {std::string("../outside.json"), dir / "outside.json", std::string("/etc/passwd")}) {
    const core::Json e = expect_error(
        post_json(*c, "/v1/runs", {{"house", {{"ref", ref}}}, {"demand", "x"}}), 422, "invalid");
    EXPECT_NE(e["message"].get<std::string>().find("outside"), std::string::npos) << ref;
  }
}

}  // namespace
}  // namespace cogddn::web
