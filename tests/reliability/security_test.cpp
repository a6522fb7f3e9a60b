// What a client on the network can and cannot make the server do: the CLI listens on
// loopback unless told otherwise and then needs a token; a host name is not loopback just
// because it starts with "127."; house, instruction, scene and run names cannot reach
// outside their folders (also through symbolic links); declared sizes are bounded before
// anything is read; the model key goes to the model endpoint and nowhere else, even when
// the endpoint's error message quotes it.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <stdlib.h>
#include <sys/socket.h>
#include <unistd.h>

#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include "sim/house/house_ref.h"
#include "sim/house/procthor_io.h"
#include "tests/child_process.h"
#include "tests/core/openai_server_shapes.h"
#include "tests/core/openai_test_support.h"
#include "tests/web/web_test_support.h"

namespace cogddn::test {
namespace {

using core::Json;
using web::test::body_json;
using web::test::expect_error;
using web::test::post_json;
using web::test::TempDir;
using web::test::TestServer;

TEST(Security, TheServeCommandListensOnLoopbackByDefault) {
  TempDir dir;
  ChildProcess serve({COGDDN_EXE, "serve", "--port", "0", "--primitives", "--matcher", "oracle"},
                     dir / "serve.log");
  const bool up = serve.wait_until([&] { return serve.log().find("API at") != std::string::npos; },
                                   std::chrono::seconds(120));
  ASSERT_TRUE(up) << serve.log();
  EXPECT_NE(serve.log().find("API at http://127.0.0.1:"), std::string::npos) << serve.log();
  EXPECT_TRUE(serve.kill9());
}

TEST(Security, TheServeCommandRefusesAnOpenHostWithoutAToken) {
  TempDir dir;
  ChildProcess serve({COGDDN_EXE, "serve", "--host", "0.0.0.0", "--port", "0", "--primitives",
                      "--matcher", "oracle"},
                     dir / "serve.log");
  EXPECT_NE(serve.wait(), 0);
  EXPECT_NE(serve.log().find("token"), std::string::npos) << serve.log();
  EXPECT_EQ(serve.log().find("API at"), std::string::npos) << serve.log();
}

// "127.example.org" is a DNS name that can point anywhere; only addresses in 127/8, ::1
// and "localhost" are this machine.
TEST(Security, NamesThatOnlyLookLikeLoopbackAreNotLoopback) {
  EXPECT_TRUE(web::is_loopback_host("127.0.0.1"));
  EXPECT_TRUE(web::is_loopback_host("127.3.2.1"));
  EXPECT_TRUE(web::is_loopback_host("::1"));
  EXPECT_TRUE(web::is_loopback_host("localhost"));
  EXPECT_FALSE(web::is_loopback_host("0.0.0.0"));
  EXPECT_FALSE(web::is_loopback_host("192.168.1.20"));
  EXPECT_FALSE(web::is_loopback_host("127.example.org"));
  EXPECT_FALSE(web::is_loopback_host("127.0.0.1.example.org"));
}

class ClientFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    namespace fs = std::filesystem;
    fs::create_directories(dir_ / "data/sub");
    fs::create_directories(dir_ / "outside");
    auto house = sim::load_house_ref("gen:4", sim::AssetResolver());
    ASSERT_TRUE(house.ok());
    ASSERT_TRUE(sim::save_house(*house, dir_ / "data/house.json").ok());
    ASSERT_TRUE(sim::save_house(*house, dir_ / "outside/house.json").ok());
    fs::create_symlink(dir_ / "outside/house.json", dir_ / "data/link.json");
    fs::create_directory_symlink(dir_ / "outside", dir_ / "data/sub/out");
    web::ServerSpec spec = web::test::test_spec(dir_);
    spec.data_dir = dir_ / "data";
    spec.runs_dir = dir_ / "runs";
    server_ = std::make_unique<TestServer>(spec);
    c_ = server_->client();
  }
  httplib::Result run_with(const Json& house) {
    return post_json(*c_, "/v1/runs",
                     {{"house", house}, {"demand", "I am thirsty"}, {"max_steps", 2}});
  }
  TempDir dir_;
  std::unique_ptr<TestServer> server_;
  std::unique_ptr<httplib::Client> c_;
};

TEST_F(ClientFiles, HouseReferencesCannotLeaveTheDataFolder) {
  auto inside = run_with({{"ref", "house.json"}});
  ASSERT_TRUE(inside);
  EXPECT_EQ(inside->status, 201) << inside->body;
  for (const std::string& ref :
       {std::string("../outside/house.json"), std::string("sub/../../outside/house.json"),
        dir_ / "outside/house.json", std::string("link.json"), std::string("sub/out/house.json"),
        std::string("./../outside/house.json"), std::string("../outside/house.json#0"),
        std::string("/etc/passwd")}) {
    const Json e = expect_error(run_with({{"ref", ref}}), 422, "invalid");
    EXPECT_NE(e.value("message", "").find("house.ref"), std::string::npos)
        << ref << ": " << e.dump();
  }
}

TEST_F(ClientFiles, InstructionAndSceneFilesCannotLeaveTheDataFolder) {
  const Json e1 =
      expect_error(post_json(*c_, "/v1/runs",
                             {{"house", {{"seed", 1}}},
                              {"demand", "I am thirsty"},
                              {"config", {{"train_instructions", "../outside/house.json:seen"}}}}),
                   422, "invalid");
  EXPECT_NE(e1.value("message", "").find("train_instructions"), std::string::npos) << e1.dump();
  for (const char* field :
       {"seen_scenes", "unseen_scenes", "seen_instructions", "unseen_instructions"}) {
    const Json e = expect_error(post_json(*c_, "/v1/evals", {{field, "sub/out"}}), 422, "invalid");
    EXPECT_NE(e.value("message", "").find(field), std::string::npos) << field << ": " << e.dump();
  }
  for (const char* server_only : {"out_dir", "kb_path", "episodes_out"})
    expect_error(post_json(*c_, "/v1/evals", {{server_only, "/tmp/x"}}), 422, "invalid");
}

TEST_F(ClientFiles, RunNamesCannotNameAnotherFolder) {
  for (const std::string& name : std::vector<std::string>{"../escape", "a/b", ".hidden", "..",
                                                          std::string(65, 'a'), "x\\y", "a\nb"}) {
    expect_error(post_json(*c_, "/v1/runs",
                           {{"house", {{"seed", 1}}}, {"demand", "I am thirsty"}, {"name", name}}),
                 422, "invalid");
  }
  namespace fs = std::filesystem;
  EXPECT_FALSE(fs::exists(dir_ / "escape"));
  EXPECT_FALSE(fs::exists(dir_ / "runs/../escape"));
}

// Sends `request` on a new connection kept open and returns the status line and headers
// the server answers within `limit_s` seconds ("" when it does not answer in time).
std::string answer_head(int port, const std::string& request, int limit_s) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return "";
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(uint16_t(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  timeval limit{limit_s, 0};
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &limit, sizeof limit);
  std::string answer;
  if (::connect(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) == 0 &&
      ::send(fd, request.data(), request.size(), MSG_NOSIGNAL) == ssize_t(request.size())) {
    char buf[4096];
    for (ssize_t n;
         answer.find("\r\n\r\n") == std::string::npos && (n = ::recv(fd, buf, sizeof buf, 0)) > 0;)
      answer.append(buf, size_t(n));
  }
  ::close(fd);
  return answer;
}

// A client may declare any size; the server must refuse before it reads (or allocates) it.
TEST(Security, DeclaredSizesAreRefusedBeforeTheBodyIsRead) {
  TempDir dir;
  web::ServerSpec spec = web::test::test_spec(dir);
  spec.payload_limit_bytes = 1u << 20;
  TestServer s(spec);
  auto c = s.client();
  // Headers declaring 10 GB and two bytes of body, the connection kept open: the server
  // must answer 413 from the headers alone. One that discards the declared body first (as
  // cpp-httplib does on its own) holds a handler thread for its 30 s read timeout per such
  // request, so a few clients can stall every handler.
  const std::string head =
      answer_head(s.port(),
                  "POST /v1/runs HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n"
                  "Content-Length: 10000000000\r\n\r\n{}",
                  5);
  EXPECT_EQ(head.rfind("HTTP/1.1 413", 0), 0u)
      << "no 413 within 5 s of the headers: " << head.substr(0, 400);
  const std::string long_path = "/v1/runs/" + std::string(20000, 'a');
  auto u = c->Get(long_path.c_str());
  if (u) {
    EXPECT_GE(u->status, 400);
  }
  auto health = s.client()->Get("/v1/health");
  ASSERT_TRUE(health) << "the server stopped answering";
  EXPECT_EQ(health->status, 200);
  // The model image size a client may ask for is bounded.
  expect_error(post_json(*c, "/v1/runs",
                         {{"house", {{"seed", 1}}},
                          {"demand", "I am thirsty"},
                          {"config", {{"model_backend", {{"image_px", 100000}}}}}}),
               422, "invalid");
}

// Everything stderr receives while the object lives, for checking what a server logs.
class StderrCapture {
 public:
  explicit StderrCapture(const std::string& path) : path_(path) {
    std::fflush(stderr);
    saved_ = dup(STDERR_FILENO);
    FILE* f = std::fopen(path.c_str(), "w");
    dup2(fileno(f), STDERR_FILENO);
    std::fclose(f);
  }
  ~StderrCapture() { restore(); }
  std::string restore() {
    if (saved_ >= 0) {
      std::fflush(stderr);
      dup2(saved_, STDERR_FILENO);
      close(saved_);
      saved_ = -1;
    }
    return read_file_text(path_);
  }

 private:
  std::string path_;
  int saved_ = -1;
};

// The model key reaches the model server in the Authorization header and appears in no
// response, no run file and no log line, also when the model server's error quotes it.
TEST(Security, TheModelKeyGoesOnlyToTheModelEndpoint) {
  const std::string key = "sk-cogddn-reliability-" + std::to_string(::getpid()) + "-9f3a2c";
  ::setenv("COGDDN_RELIABILITY_MODEL_KEY", key.c_str(), 1);
  TestModelServer model;
  int calls = 0;
  model.set_responder([&](const Json& req) {
    // Every third call is refused the way the hosted API refuses a key: quoting it.
    if (++calls % 3 == 0)
      return ScriptedReply{401,
                           Json{{"error",
                                 {{"message", "Incorrect API key provided: " + key +
                                                  ". You can find your API key at ..."},
                                  {"type", "invalid_request_error"},
                                  {"code", "invalid_api_key"}}}}
                               .dump(),
                           {},
                           false};
    return shapes::vllm_reply(scripted_answer(req));
  });

  TempDir dir;
  web::ServerSpec spec = web::test::test_spec(dir);
  spec.runs_dir = dir / "runs";
  spec.agent.reasoner = "openai";
  spec.agent.model_backend = test_settings(model);
  spec.agent.model_backend.model.api_key_env = "COGDDN_RELIABILITY_MODEL_KEY";
  spec.agent.model_backend.connection.max_retries = 0;
  StderrCapture log(dir / "stderr.txt");
  std::vector<std::string> seen;  // every response body
  {
    TestServer s(spec);
    auto c = s.client();
    auto created =
        post_json(*c, "/v1/runs",
                  {{"house", {{"seed", 2}}}, {"demand", "I want a hot drink"}, {"max_steps", 6}});
    ASSERT_TRUE(created);
    ASSERT_EQ(created->status, 201) << created->body;
    seen.push_back(created->body);
    const std::string id = body_json(created)["id"];
    for (int i = 0; i < 6; ++i) {
      auto r = post_json(*c, "/v1/runs/" + id + "/step", {{"auto", true}});
      ASSERT_TRUE(r);
      seen.push_back(r->body);
      if (body_json(r)["status"].value("state", "") == "finished") break;
    }
    for (const std::string& path :
         {"/v1/runs/" + id, "/v1/runs/" + id + "/steps?from=0&to=100", std::string("/v1/runs"),
          std::string("/v1/health"), std::string("/v1/openapi.json")}) {
      auto r = c->Get(path.c_str());
      ASSERT_TRUE(r) << path;
      seen.push_back(r->body);
    }
  }
  const std::string logged = log.restore();

  // The endpoint got the key, and the refusals happened (so a leak had its chance).
  ASSERT_GE(model.request_count(), 3u);
  for (const RecordedRequest& r : model.requests()) {
    auto auth = r.headers.find("Authorization");
    ASSERT_NE(auth, r.headers.end());
    EXPECT_EQ(auth->second, "Bearer " + key);
    EXPECT_EQ(r.body.find(key), std::string::npos) << "the key is in a request body";
  }
  bool some_error_reported = false;
  for (const std::string& body : seen) {
    EXPECT_EQ(body.find(key), std::string::npos)
        << "an HTTP response holds the key: " << body.substr(0, 2000);
    some_error_reported |= body.find("Incorrect API key") != std::string::npos;
  }
  EXPECT_TRUE(some_error_reported) << "the refused calls were not reported in the step records";
  EXPECT_EQ(logged.find(key), std::string::npos) << "the log holds the key";
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir.path())) {
    if (!e.is_regular_file() || e.path().extension() == ".png" || e.path().extension() == ".sqlite")
      continue;
    EXPECT_EQ(read_file_text(e.path().string()).find(key), std::string::npos)
        << e.path() << " holds the key";
  }
  ::unsetenv("COGDDN_RELIABILITY_MODEL_KEY");
}

}  // namespace
}  // namespace cogddn::test
