// A model call that takes its time holds up only its own run: the decision waits on that
// run's Session worker, so other runs step and the server answers meanwhile.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "tests/web/web_test_support.h"

namespace cogddn::web {
namespace {

using test::post_json;
using test::TempDir;
using test::TestServer;

// A chat-completions endpoint that keeps every call waiting until release(), then answers
// with a reply no role can use (the reasoner falls back to the builtin one).
class HeldModel {
 public:
  HeldModel() {
    server_.Post("/v1/chat/completions", [this](const httplib::Request&, httplib::Response& res) {
      ++calls_;
      std::unique_lock<std::mutex> lock(mu_);
      cv_.wait(lock, [this] { return released_; });
      res.set_content(R"({"choices":[{"index":0,"message":{"role":"assistant","content":"{}"}}]})",
                      "application/json");
    });
    port_ = server_.bind_to_any_port("127.0.0.1");
    thread_ = std::thread([this] { server_.listen_after_bind(); });
    while (!server_.is_running()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ~HeldModel() {
    release();
    server_.stop();
    thread_.join();
  }
  void release() {
    {
      std::lock_guard<std::mutex> lock(mu_);
      released_ = true;
    }
    cv_.notify_all();
  }
  std::string base_url() const { return "http://127.0.0.1:" + std::to_string(port_) + "/v1"; }
  int calls() const { return calls_; }

 private:
  httplib::Server server_;
  int port_ = 0;
  std::thread thread_;
  std::mutex mu_;
  std::condition_variable cv_;
  bool released_ = false;
  std::atomic<int> calls_{0};
};

core::Json run_body(const core::Json& config) {
  return {
      {"house", {{"seed", 2}}}, {"demand", "I am thirsty"}, {"max_steps", 30}, {"config", config}};
}

std::string create(httplib::Client& c, const core::Json& body) {
  auto r = post_json(c, "/v1/runs", body);
  EXPECT_TRUE(r && r->status == 201) << (r ? r->body : "no answer");
  return r && r->status == 201 ? test::body_json(r)["id"].get<std::string>() : "";
}

TEST(SlowModel, AModelCallInOneRunHoldsUpNeitherAnotherRunNorTheServer) {
  HeldModel model;
  TempDir dir;
  ServerSpec spec = test::test_spec(dir);
  spec.agent.perception.mode = core::PerceptionSpec::Mode::Oracle;
  spec.agent.reasoner = "openai";
  spec.agent.model_backend.model.base_url = model.base_url();
  spec.agent.model_backend.model.model = "held-vlm";
  spec.agent.model_backend.connection.max_retries = 0;
  spec.agent.model_backend.connection.read_timeout_s = 120;
  spec.agent.model_backend.cache_dir = "";
  TestServer s(spec);
  auto c = s.client();
  const std::string slow = create(*c, run_body(core::Json::object()));
  const std::string quick = create(*c, run_body({{"reasoner", "builtin"}}));
  ASSERT_FALSE(slow.empty());
  ASSERT_FALSE(quick.empty());

  auto started = post_json(*c, "/v1/runs/" + slow + "/step?wait=false", {{"auto", true}});
  ASSERT_TRUE(started);
  ASSERT_EQ(started->status, 202) << started->body;
  for (int i = 0; i < 600 && model.calls() == 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  ASSERT_GE(model.calls(), 1) << "the slow run never called its model";

  // The slow run's decision is waiting on the model; everything else goes on.
  for (int k = 0; k < 3; ++k) {
    auto r = post_json(*c, "/v1/runs/" + quick + "/step", {{"auto", true}});
    ASSERT_TRUE(r);
    ASSERT_EQ(r->status, 200) << r->body;
    EXPECT_EQ(test::body_json(r)["steps"], core::Json::array({k}));
  }
  auto health = s.client()->Get("/v1/health");
  ASSERT_TRUE(health);
  EXPECT_EQ(health->status, 200);
  const core::Json held = test::body_json(c->Get(("/v1/runs/" + slow).c_str()));
  EXPECT_TRUE(held["busy"].get<bool>()) << held.dump();
  EXPECT_EQ(held["steps"], 0);

  model.release();
  core::Json after;
  for (int i = 0; i < 600; ++i) {
    after = test::body_json(c->Get(("/v1/runs/" + slow).c_str()));
    if (after["steps"] == 1 && !after["busy"].get<bool>()) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  EXPECT_EQ(after["steps"], 1) << after.dump();
}

}  // namespace
}  // namespace cogddn::web
