// The HTTP side of the openai reasoner against a server in the test process: replies and
// errors in the shapes of vLLM, llama.cpp's server, Ollama and the hosted API; retries with
// backoff honouring Retry-After; timeouts; the key only in the Authorization header; the
// response cache.
#include "core/reason/openai/endpoint.h"

#include <gtest/gtest.h>

#include <thread>

#include <chrono>
#include <filesystem>

#include "core/reason/openai/request_hash.h"
#include "core/reason/openai/server_error.h"
#include "tests/core/openai_server_shapes.h"
#include "tests/core/openai_test_server.h"
#include "tests/core/openai_test_support.h"

namespace cogddn::core {
namespace {

using test::ScopedEnv;
using test::ScriptedReply;
using test::TestModelServer;
namespace shapes = test::shapes;
using Clock = std::chrono::steady_clock;

EndpointSpec spec_for(const TestModelServer& server, const std::string& key_env = "") {
  ConnectionSettings c;
  c.connect_timeout_s = 2;
  c.read_timeout_s = 5;
  c.write_timeout_s = 5;
  c.max_retries = 3;
  c.backoff_initial_ms = 5;
  c.backoff_max_ms = 3000;
  return {server.base_url(), key_env, c, nullptr};
}

const Json kRequest = {{"model", "m"}, {"messages", {{{"role", "user"}, {"content", "hi"}}}}};

std::shared_ptr<Endpoint> endpoint(EndpointSpec spec) {
  auto e = Endpoint::create(std::move(spec));
  EXPECT_TRUE(e.ok()) << (e.ok() ? "" : e.error().message());
  return e.ok() ? *e : nullptr;
}

TEST(Sha256, MatchesTheStandardTestVectors) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256_hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(ServerError, ReadsEveryServersErrorShapeIntoOneError) {
  const ServerError vllm =
      parse_error_body(400, shapes::vllm_flat_error(400, "max_tokens must be at least 1").body);
  EXPECT_EQ(vllm.message, "max_tokens must be at least 1");
  EXPECT_EQ(vllm.type, "BadRequestError");
  EXPECT_EQ(vllm.code, "400");
  const ServerError llama =
      parse_error_body(503, shapes::llamacpp_error(503, "Loading model", "unavailable_error").body);
  EXPECT_EQ(llama.message, "Loading model");
  EXPECT_EQ(llama.type, "unavailable_error");
  const ServerError ollama = parse_error_body(
      404,
      shapes::ollama_error(404, "model \"qwen2.5vl:7b\" not found, try pulling it first").body);
  EXPECT_EQ(ollama.message, "model \"qwen2.5vl:7b\" not found, try pulling it first");
  EXPECT_EQ(ollama.type, "api_error");
  EXPECT_EQ(ollama.code, "");
  const ServerError openai = parse_error_body(429, shapes::openai_rate_limited("1").body);
  EXPECT_EQ(openai.code, "rate_limit_exceeded");
  EXPECT_NE(openai.message.find("Rate limit reached"), std::string::npos);
  // Ollama's native API, FastAPI, a proxy's HTML and an empty body.
  EXPECT_EQ(parse_error_body(500, R"({"error":"llama runner process has terminated"})").message,
            "llama runner process has terminated");
  EXPECT_EQ(parse_error_body(422, R"({"detail":"Not authenticated"})").message,
            "Not authenticated");
  EXPECT_EQ(parse_error_body(502, "<html>Bad Gateway</html>\n").message,
            "<html>Bad Gateway</html>");
  EXPECT_EQ(parse_error_body(503, "").message, "service unavailable");
}

TEST(ServerError, RecognisesAServerWithoutJsonSchema) {
  EXPECT_TRUE(
      rejects_json_schema(parse_error_body(400, shapes::llamacpp_rejects_json_schema().body)));
  EXPECT_FALSE(rejects_json_schema(
      parse_error_body(400, shapes::vllm_flat_error(400, "bad temperature").body)));
  EXPECT_FALSE(
      rejects_json_schema(parse_error_body(500, shapes::llamacpp_rejects_json_schema().body)));
}

TEST(ServerError, RetryAfterTakesSecondsMillisecondsAndHttpDates) {
  EXPECT_DOUBLE_EQ(*retry_after_ms("2", "", 0), 2000);
  EXPECT_DOUBLE_EQ(*retry_after_ms("0.25", "", 0), 250);
  EXPECT_DOUBLE_EQ(*retry_after_ms("20", "120", 0), 120) << "retry-after-ms is more precise";
  // 784111777 is Sun, 06 Nov 1994 08:49:37 GMT: 7 s before the date.
  EXPECT_DOUBLE_EQ(*retry_after_ms("Sun, 06 Nov 1994 08:49:37 GMT", "", 784111770), 7000);
  EXPECT_DOUBLE_EQ(*retry_after_ms("Sun, 06 Nov 1994 08:49:37 GMT", "", 784111800), 0)
      << "a past date: now";
  EXPECT_FALSE(retry_after_ms("", "", 0));
  EXPECT_FALSE(retry_after_ms("soon", "", 0));
}

TEST(Endpoint, ReadsTheReplyOfEachServerShape) {
  for (const ScriptedReply& reply : {shapes::vllm_reply("{\"a\":1}", "stop", 812, 64),
                                     shapes::llamacpp_reply("{\"a\":1}", "stop", 812, 64),
                                     shapes::ollama_reply("{\"a\":1}", "stop", 812, 64),
                                     shapes::openai_reply("{\"a\":1}", "stop", 812, 64)}) {
    TestModelServer server;
    server.push(reply);
    auto e = endpoint(spec_for(server));
    const ChatResult r = e->complete(kRequest);
    ASSERT_TRUE(std::holds_alternative<ChatReply>(r)) << std::get<ChatFailure>(r).message;
    const ChatReply& c = std::get<ChatReply>(r);
    EXPECT_EQ(c.content, "{\"a\":1}");
    EXPECT_EQ(c.finish_reason, "stop");
    EXPECT_EQ(c.prompt_tokens, 812);
    EXPECT_EQ(c.completion_tokens, 64);
    EXPECT_EQ(c.attempts.size(), 1u);
    ASSERT_EQ(server.request_count(), 1u);
    EXPECT_EQ(server.requests()[0].path, "/v1/chat/completions");
    EXPECT_EQ(server.requests()[0].json, kRequest);
  }
}

TEST(Endpoint, RetriesARateLimitAfterTheServersRetryAfter) {
  TestModelServer server;
  server.push(shapes::openai_rate_limited("0.3"));
  server.push(shapes::openai_reply("{\"ok\":true}"));
  auto e = endpoint(spec_for(server));
  const ChatResult r = e->complete(kRequest);
  ASSERT_TRUE(std::holds_alternative<ChatReply>(r)) << std::get<ChatFailure>(r).message;
  EXPECT_EQ(std::get<ChatReply>(r).attempts.size(), 2u);
  const auto at = server.arrivals();
  ASSERT_EQ(at.size(), 2u);
  // The backoff alone would wait 5 ms; the server asked for 300 ms.
  const double waited_ms = std::chrono::duration<double, std::milli>(at[1] - at[0]).count();
  EXPECT_GE(waited_ms, 290);
}

TEST(Endpoint, RetriesOverloadAndLoadingErrorsWithGrowingBackoff) {
  TestModelServer server;
  server.push(shapes::llamacpp_error(503, "Loading model", "unavailable_error"));
  server.push(shapes::vllm_flat_error(500, "CUDA out of memory", "InternalServerError"));
  server.push(shapes::ollama_error(502, "bad gateway"));
  server.push(shapes::vllm_reply("{}"));
  EndpointSpec spec = spec_for(server);
  spec.connection.backoff_initial_ms = 40;
  auto e = endpoint(spec);
  const ChatResult r = e->complete(kRequest);
  ASSERT_TRUE(std::holds_alternative<ChatReply>(r)) << std::get<ChatFailure>(r).message;
  // Every request is on record: the three the server turned away and the one it answered.
  const std::vector<ModelAttempt>& attempts = std::get<ChatReply>(r).attempts;
  ASSERT_EQ(attempts.size(), 4u);
  const int statuses[] = {503, 500, 502, 200};
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(attempts[i].status, statuses[i]) << i;
    EXPECT_EQ(attempts[i].error.empty(), i == 3) << i << ": " << attempts[i].error;
    EXPECT_GE(attempts[i].latency_ms, 0) << i;
  }
  EXPECT_NE(attempts[0].error.find("Loading model"), std::string::npos) << attempts[0].error;
  EXPECT_NE(attempts[1].error.find("CUDA out of memory"), std::string::npos) << attempts[1].error;
  const auto at = server.arrivals();
  ASSERT_EQ(at.size(), 4u);
  auto gap = [&](int i) {
    return std::chrono::duration<double, std::milli>(at[i + 1] - at[i]).count();
  };
  EXPECT_GE(gap(0), 38);   // 40 ms
  EXPECT_GE(gap(1), 78);   // 80 ms
  EXPECT_GE(gap(2), 158);  // 160 ms
}

TEST(Endpoint, AnOverloadedServersRetryAfterIsHonouredButCapped) {
  TestModelServer server;
  // vLLM behind a proxy: 503 in vLLM's flat shape with Retry-After in seconds.
  ScriptedReply busy = shapes::vllm_flat_error(503, "Server overloaded", "ServiceUnavailableError");
  busy.headers = {{"Retry-After", "0.25"}};
  server.push(busy);
  // A server asking for an hour: the wait is cut to backoff_max_ms.
  ScriptedReply greedy = shapes::openai_error(500, "The server had an error", "server_error", "");
  greedy.headers = {{"Retry-After", "3600"}};
  server.push(greedy);
  server.push(shapes::vllm_reply("{}"));
  EndpointSpec spec = spec_for(server);
  spec.connection.backoff_max_ms = 150;
  auto e = endpoint(spec);
  const ChatResult r = e->complete(kRequest);
  ASSERT_TRUE(std::holds_alternative<ChatReply>(r)) << std::get<ChatFailure>(r).message;
  EXPECT_EQ(std::get<ChatReply>(r).attempts.size(), 3u);
  const auto at = server.arrivals();
  ASSERT_EQ(at.size(), 3u);
  const double first_ms = std::chrono::duration<double, std::milli>(at[1] - at[0]).count();
  const double second_ms = std::chrono::duration<double, std::milli>(at[2] - at[1]).count();
  EXPECT_GE(first_ms, 145) << "Retry-After 0.25 s, capped at 150 ms (the backoff alone: 5 ms)";
  EXPECT_GE(second_ms, 145);
  EXPECT_LT(second_ms, 2000) << "an hour's Retry-After must not be waited out";
}

TEST(Endpoint, AGarbageReplyIsABadReplyNamingWhatCameBack) {
  TestModelServer server;
  server.push({200, "<html><body>502 Bad Gateway</body></html>", {}, false});
  server.push({200, R"({"id":"x","object":"chat.completion","choices":[]})", {}, false});
  server.push({200,
               R"({"choices":[{"index":0,"message":{"role":"assistant","content":null,)"
               R"("refusal":"I can't help with that."},"finish_reason":"stop"}]})",
               {},
               false});
  auto e = endpoint(spec_for(server));
  const ChatResult html = e->complete(kRequest);
  ASSERT_TRUE(std::holds_alternative<ChatFailure>(html));
  EXPECT_EQ(std::get<ChatFailure>(html).kind, ChatFailure::Kind::BadReply);
  EXPECT_NE(std::get<ChatFailure>(html).message.find("not JSON"), std::string::npos)
      << std::get<ChatFailure>(html).message;
  EXPECT_NE(std::get<ChatFailure>(html).message.find("Bad Gateway"), std::string::npos);
  const ChatResult empty = e->complete(kRequest);
  ASSERT_TRUE(std::holds_alternative<ChatFailure>(empty));
  EXPECT_NE(std::get<ChatFailure>(empty).message.find("no choices"), std::string::npos);
  const ChatResult refused = e->complete(kRequest);
  ASSERT_TRUE(std::holds_alternative<ChatFailure>(refused));
  EXPECT_NE(std::get<ChatFailure>(refused).message.find("refused"), std::string::npos);
  EXPECT_EQ(server.request_count(), 3u);
}

TEST(Endpoint, GivesUpAfterTheRetryBudgetWithTheServersMessage) {
  TestModelServer server;
  for (int i = 0; i < 4; ++i)
    server.push(shapes::llamacpp_error(503, "Loading model", "unavailable_error"));
  server.push(shapes::vllm_reply("{}"));  // never reached
  auto e = endpoint(spec_for(server));    // max_retries 3: four attempts
  const ChatResult r = e->complete(kRequest);
  ASSERT_TRUE(std::holds_alternative<ChatFailure>(r));
  const ChatFailure& f = std::get<ChatFailure>(r);
  EXPECT_EQ(f.kind, ChatFailure::Kind::Http);
  EXPECT_EQ(f.server.status, 503);
  EXPECT_EQ(f.attempts.size(), 4u);
  EXPECT_NE(f.message.find("Loading model"), std::string::npos) << f.message;
  EXPECT_NE(f.message.find("after 4 attempts"), std::string::npos) << f.message;
  EXPECT_EQ(server.request_count(), 4u);
}

TEST(Endpoint, DoesNotRetryARequestTheServerRejects) {
  TestModelServer server;
  server.push(shapes::vllm_flat_error(400, "The model `qwen` does not exist.", "NotFoundError"));
  auto e = endpoint(spec_for(server));
  const ChatResult r = e->complete(kRequest);
  ASSERT_TRUE(std::holds_alternative<ChatFailure>(r));
  EXPECT_EQ(std::get<ChatFailure>(r).attempts.size(), 1u);
  EXPECT_NE(std::get<ChatFailure>(r).message.find("does not exist"), std::string::npos);
  EXPECT_EQ(server.request_count(), 1u);
}

TEST(Endpoint, AServerThatNeverAnswersTimesOutWithinTheConfiguredTime) {
  TestModelServer server;
  server.push({200, "", {}, /*hang=*/true});
  server.push({200, "", {}, /*hang=*/true});
  EndpointSpec spec = spec_for(server);
  spec.connection.read_timeout_s = 0.3;
  spec.connection.max_retries = 1;
  auto e = endpoint(spec);
  const auto t0 = Clock::now();
  const ChatResult r = e->complete(kRequest);
  const double took_s = std::chrono::duration<double>(Clock::now() - t0).count();
  ASSERT_TRUE(std::holds_alternative<ChatFailure>(r));
  const ChatFailure& f = std::get<ChatFailure>(r);
  EXPECT_EQ(f.kind, ChatFailure::Kind::Timeout) << f.message;
  ASSERT_EQ(f.attempts.size(), 2u);
  EXPECT_NE(f.message.find("read timeout"), std::string::npos) << f.message;
  for (const ModelAttempt& a : f.attempts) {  // a stall shows each attempt, not only the last
    EXPECT_EQ(a.status, 0);
    EXPECT_NE(a.error.find("read timeout"), std::string::npos) << a.error;
    EXPECT_GE(a.latency_ms, 250);
  }
  // Two attempts of 0.3 s and one short backoff; cpp-httplib's own default would be 5 s each.
  EXPECT_LT(took_s, 4.0);
  EXPECT_EQ(server.request_count(), 2u);
}

// An endpoint on a port nothing listens on any more (a server that was there and stopped).
EndpointSpec closed_port_spec() {
  int port;
  {
    TestModelServer gone;
    port = gone.port();
  }
  EndpointSpec spec;
  spec.base_url = "http://127.0.0.1:" + std::to_string(port) + "/v1";
  spec.connection.connect_timeout_s = 1;
  return spec;
}

TEST(Endpoint, AClosedPortIsAConnectionFailureNotAHang) {
  EndpointSpec spec = closed_port_spec();
  spec.connection.max_retries = 1;
  spec.connection.backoff_initial_ms = 5;
  auto e = endpoint(spec);
  const ChatResult r = e->complete(kRequest);
  ASSERT_TRUE(std::holds_alternative<ChatFailure>(r));
  EXPECT_EQ(std::get<ChatFailure>(r).kind, ChatFailure::Kind::Connection);
  EXPECT_EQ(std::get<ChatFailure>(r).attempts.size(), 1u);  // a refusal is not retried
}

// A dead server costs one attempt, not every role's retry budget at every step: the circuit
// opens, calls fail at once without a request, and after the pause one request probes it.
TEST(Endpoint, ARefusedConnectionOpensTheCircuitUntilItsPauseHasPassed) {
  EndpointSpec spec = closed_port_spec();
  spec.connection.max_retries = 3;
  spec.connection.circuit_open_s = 0.3;
  auto e = endpoint(spec);
  EXPECT_FALSE(e->circuit().open);
  const ChatResult first = e->complete(kRequest);
  ASSERT_TRUE(std::holds_alternative<ChatFailure>(first));
  EXPECT_EQ(std::get<ChatFailure>(first).attempts.size(), 1u);
  EXPECT_NE(std::get<ChatFailure>(first).message.find("not asking again"), std::string::npos)
      << std::get<ChatFailure>(first).message;
  ASSERT_TRUE(e->circuit().open);
  EXPECT_EQ(e->circuit().refusals, 1);
  for (int i = 0; i < 5; ++i) {
    const ChatResult skipped = e->complete(kRequest);
    ASSERT_TRUE(std::holds_alternative<ChatFailure>(skipped));
    EXPECT_EQ(std::get<ChatFailure>(skipped).attempts.size(), 0u);
    EXPECT_EQ(std::get<ChatFailure>(skipped).kind, ChatFailure::Kind::Connection);
    EXPECT_NE(std::get<ChatFailure>(skipped).message.find("not asked"), std::string::npos);
  }
  EXPECT_EQ(e->circuit().refusals, 1);
  std::this_thread::sleep_for(std::chrono::milliseconds(350));
  EXPECT_FALSE(e->circuit().open);
  const ChatResult probe = e->complete(kRequest);
  EXPECT_EQ(std::get<ChatFailure>(probe).attempts.size(), 1u);
  EXPECT_EQ(e->circuit().refusals, 2);  // open again, for twice as long
  EXPECT_GT(e->circuit().retry_in_s, 0.35);
}

TEST(Endpoint, SendsTheKeyOnlyAsABearerTokenAndRedactsItFromWhatComesBack) {
  const std::string key = "sk-cogddn-endpoint-Z9Y8X7W6V5";
  ScopedEnv env("COGDDN_ENDPOINT_TEST_KEY", key);
  TestModelServer server;
  // A careless server that echoes the key in an error and in a reply.
  server.push(shapes::openai_error(500, "upstream failed for Authorization: Bearer " + key,
                                   "server_error", ""));
  server.push(shapes::openai_reply("{\"note\":\"called with " + key + "\"}"));
  server.push(shapes::openai_error(401, "Incorrect API key provided: " + key + ".",
                                   "invalid_request_error", "invalid_api_key"));
  auto e = endpoint(spec_for(server, "COGDDN_ENDPOINT_TEST_KEY"));
  const ChatResult ok = e->complete(kRequest);
  ASSERT_TRUE(std::holds_alternative<ChatReply>(ok));
  EXPECT_EQ(std::get<ChatReply>(ok).content.find(key), std::string::npos);
  EXPECT_NE(std::get<ChatReply>(ok).content.find("[redacted]"), std::string::npos);
  const ChatResult bad = e->complete(kRequest);
  ASSERT_TRUE(std::holds_alternative<ChatFailure>(bad));
  EXPECT_EQ(std::get<ChatFailure>(bad).message.find(key), std::string::npos)
      << std::get<ChatFailure>(bad).message;
  EXPECT_EQ(std::get<ChatFailure>(bad).server.message.find(key), std::string::npos);
  for (const test::RecordedRequest& r : server.requests()) {
    EXPECT_EQ(r.headers.find("Authorization")->second, "Bearer " + key);
    EXPECT_EQ(r.body.find(key), std::string::npos) << "the key travels in the header only";
  }
}

TEST(Endpoint, AnUnsetKeyVariableIsAnErrorNamingTheVariable) {
  ::unsetenv("COGDDN_NO_SUCH_KEY");
  EndpointSpec spec;
  spec.base_url = "http://127.0.0.1:9/v1";
  spec.api_key_env = "COGDDN_NO_SUCH_KEY";
  auto e = Endpoint::create(spec);
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.error().message().find("COGDDN_NO_SUCH_KEY"), std::string::npos);
  spec.base_url = "ftp://example.org/v1";
  spec.api_key_env = "";
  EXPECT_FALSE(Endpoint::create(spec).ok());
}

TEST(Endpoint, TheCacheAnswersARepeatedRequestWithoutTheServer) {
  namespace fs = std::filesystem;
  const std::string dir =
      (fs::temp_directory_path() / ("cogddn_cache_" + std::to_string(::getpid()))).string();
  fs::remove_all(dir);
  auto cache = ResponseCache::open(dir);
  ASSERT_TRUE(cache.ok());
  TestModelServer server;
  server.push(shapes::vllm_reply("{\"n\":1}", "stop", 10, 5));
  server.push(shapes::vllm_reply("{\"n\":2}", "stop", 10, 5));
  EndpointSpec spec = spec_for(server);
  spec.cache = *cache;
  auto e = endpoint(spec);
  const ChatResult first = e->complete(kRequest);
  const ChatResult again = e->complete(kRequest);
  ASSERT_TRUE(std::holds_alternative<ChatReply>(first) && std::holds_alternative<ChatReply>(again));
  EXPECT_FALSE(std::get<ChatReply>(first).cached);
  EXPECT_TRUE(std::get<ChatReply>(again).cached);
  EXPECT_EQ(std::get<ChatReply>(again).content, "{\"n\":1}");
  EXPECT_EQ(std::get<ChatReply>(again).prompt_tokens, 10);
  EXPECT_EQ(server.request_count(), 1u);
  // Any change to the request is a different key.
  Json other = kRequest;
  other["temperature"] = 0.5;
  const ChatResult changed = e->complete(other);
  ASSERT_TRUE(std::holds_alternative<ChatReply>(changed));
  EXPECT_EQ(std::get<ChatReply>(changed).content, "{\"n\":2}");
  EXPECT_EQ(server.request_count(), 2u);
  EXPECT_EQ((*cache)->hits(), 1);
  fs::remove_all(dir);
}

TEST(Endpoint, ErrorsAreNotCached) {
  namespace fs = std::filesystem;
  const std::string dir =
      (fs::temp_directory_path() / ("cogddn_cache_err_" + std::to_string(::getpid()))).string();
  fs::remove_all(dir);
  auto cache = ResponseCache::open(dir);
  ASSERT_TRUE(cache.ok());
  TestModelServer server;
  server.push(shapes::vllm_flat_error(400, "bad request"));
  server.push(shapes::vllm_reply("{}"));
  EndpointSpec spec = spec_for(server);
  spec.cache = *cache;
  auto e = endpoint(spec);
  EXPECT_TRUE(std::holds_alternative<ChatFailure>(e->complete(kRequest)));
  EXPECT_TRUE(std::holds_alternative<ChatReply>(e->complete(kRequest)));
  EXPECT_EQ(server.request_count(), 2u);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace cogddn::core
