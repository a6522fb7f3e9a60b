// The server as a whole through a real HTTP client: health, the OpenAPI document, the
// studio's files, the error shape for every failure cpp-httplib or a route produces, the
// token, the payload limit, and requests that must never take the server down.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <set>

#include "tests/web/web_test_support.h"

namespace cogddn::web {
namespace {

using test::expect_error;
using test::TempDir;
using test::TestServer;

// Sends raw bytes on a fresh connection and returns what comes back: one whole response
// (its headers and Content-Length bytes of body), or whatever arrived before the server
// closed or 10 s passed. With `half_close` the client shuts its sending side first, which
// cpp-httplib 0.11 takes for a client gone away: it then writes nothing at all.
std::string raw_exchange(int port, const std::string& bytes, bool half_close = false) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(uint16_t(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    close(fd);
    return "";
  }
  timeval tv{10, 0};
  setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  size_t sent = 0;
  while (sent < bytes.size()) {
    const ssize_t n = send(fd, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) break;
    sent += size_t(n);
  }
  if (half_close) shutdown(fd, SHUT_WR);
  std::string out;
  char buf[4096];
  ssize_t n;
  while ((n = recv(fd, buf, sizeof buf, 0)) > 0) {
    out.append(buf, size_t(n));
    const size_t head_end = out.find("\r\n\r\n");
    if (head_end == std::string::npos) continue;
    const size_t cl = out.find("Content-Length: ");
    const size_t body_size = cl < head_end ? std::stoul(out.substr(cl + 16)) : 0;
    if (out.size() >= head_end + 4 + body_size) break;
  }
  close(fd);
  return out;
}

TEST(Server, HealthSaysOkWithItsLimits) {
  TempDir dir;
  TestServer s(test::test_spec(dir));
  auto c = s.client();
  auto r = c->Get("/v1/health");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  const core::Json j = test::body_json(r);
  EXPECT_EQ(j["status"], "ok");
  EXPECT_EQ(j["runs"]["live"], 0);
  EXPECT_EQ(j["runs"]["max"], 12);
  EXPECT_EQ(j["kb"]["entries"], 0);
  EXPECT_EQ(j["auth"], false);
  EXPECT_EQ(j["defaults"]["agent"], "cogddn");
}

TEST(Server, TheOpenApiDocumentDescribesEveryRouteAndNoOther) {
  TempDir dir;
  TestServer s(test::test_spec(dir));
  auto c = s.client();
  auto r = c->Get("/v1/openapi.json");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200);
  const core::Json doc = test::body_json(r);
  ASSERT_TRUE(doc.is_object());
  EXPECT_EQ(doc["openapi"].get<std::string>().substr(0, 2), "3.");
  std::set<std::pair<std::string, std::string>> routes, documented;
  for (const RouteInfo& route : s.server().routes()) {
    if (route.pattern.rfind("/v1/", 0) != 0) continue;
    std::string m = route.method;
    for (char& ch : m) ch = char(std::tolower(static_cast<unsigned char>(ch)));
    routes.emplace(route.pattern, m);
  }
  for (auto p = doc["paths"].begin(); p != doc["paths"].end(); ++p)
    for (auto m = p.value().begin(); m != p.value().end(); ++m)
      if (m.key() != "parameters") {
        documented.emplace(p.key(), m.key());
        EXPECT_TRUE(m.value().contains("responses")) << p.key() << " " << m.key();
      }
  EXPECT_EQ(routes, documented);
  EXPECT_GE(routes.size(), 30u);
  // Every schema reference resolves.
  std::function<void(const core::Json&)> check_refs = [&](const core::Json& j) {
    if (j.is_object()) {
      if (auto it = j.find("$ref"); it != j.end()) {
        const std::string ref = *it;
        ASSERT_EQ(ref.rfind("#/components/schemas/", 0), 0u) << ref;
        EXPECT_TRUE(doc["components"]["schemas"].contains(ref.substr(21))) << ref;
      }
      for (const auto& v : j) check_refs(v);
    } else if (j.is_array()) {
      for (const auto& v : j) check_refs(v);
    }
  };
  check_refs(doc);
}

TEST(Server, ServesTheEmbeddedStudio) {
  TempDir dir;
  TestServer s(test::test_spec(dir));
  auto c = s.client();
  auto page = c->Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_EQ(page->get_header_value("Content-Type"), "text/html; charset=utf-8");
  EXPECT_NE(page->body.find("CogDDN Studio"), std::string::npos);
  EXPECT_NE(page->body.find("/app.js"), std::string::npos);
  auto js = c->Get("/app.js");
  ASSERT_TRUE(js);
  EXPECT_EQ(js->status, 200);
  EXPECT_EQ(js->get_header_value("Content-Type"), "text/javascript; charset=utf-8");
  EXPECT_NE(js->body.find("/v1/runs"), std::string::npos);
  auto css = c->Get("/style.css");
  ASSERT_TRUE(css);
  EXPECT_EQ(css->status, 200);
  expect_error(c->Get("/missing.js"), 404, "not_found");
}

TEST(Server, UnknownRoutesAndMethodsAnswerInTheErrorShape) {
  TempDir dir;
  TestServer s(test::test_spec(dir));
  auto c = s.client();
  const core::Json e = expect_error(c->Get("/v1/nothing/here"), 404, "not_found");
  EXPECT_NE(e["message"].get<std::string>().find("/v1/nothing/here"), std::string::npos);
  auto r = c->Delete("/v1/health");
  const core::Json m = expect_error(r, 405, "method_not_allowed");
  EXPECT_EQ(r->get_header_value("Allow"), "GET");
  expect_error(c->Put("/v1/runs", "{}", "application/json"), 405, "method_not_allowed");
}

// fuzz/corpus/http_handlers/crash_invalid_utf8_path: the error message echoes the path, and a byte
// that is not UTF-8 made the JSON writer throw.
TEST(Server, APathThatIsNotUtf8StillGetsAJsonError) {
  TempDir dir;
  TestServer s(test::test_spec(dir));
  auto c = s.client();
  const core::Json e = expect_error(c->Get("/v1/%8Eruns"), 404, "not_found");
  EXPECT_NE(e["message"].get<std::string>().find("/v1/\xEF\xBF\xBDruns"), std::string::npos);
  expect_error(c->Delete("/v1/runs/%FF"), 404, "not_found");
}

TEST(Server, AHostBeyondLoopbackNeedsAToken) {
  TempDir dir;
  ServerSpec spec = test::test_spec(dir);
  spec.host = "0.0.0.0";
  auto s = Server::create(spec);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message().find("token"), std::string::npos);
}

TEST(Server, WithATokenEveryApiRequestMustCarryIt) {
  TempDir dir;
  ServerSpec spec = test::test_spec(dir);
  spec.token = "s3cret-token";
  TestServer s(spec);
  auto anonymous = s.client();
  auto r = anonymous->Get("/v1/health");
  expect_error(r, 401, "unauthorized");
  EXPECT_EQ(r->get_header_value("WWW-Authenticate"), "Bearer");
  expect_error(anonymous->Get("/v1/runs"), 401, "unauthorized");
  expect_error(anonymous->Get("/v1/kb/entries"), 401, "unauthorized");
  expect_error(test::post_json(*anonymous, "/v1/runs", {{"demand", "I am thirsty"}}), 401,
               "unauthorized");
  expect_error(s.client("s3cret-tokeX")->Get("/v1/health"), 401, "unauthorized");
  expect_error(s.client("s3cret")->Get("/v1/health"), 401, "unauthorized");
  auto ok = s.client("s3cret-token")->Get("/v1/health");
  ASSERT_TRUE(ok);
  EXPECT_EQ(ok->status, 200);
  EXPECT_EQ(test::body_json(ok)["auth"], true);
  // The studio's files hold no data: the page loads and then asks for the token. (Asked on
  // the same keep-alive connection as the refused POST above: its body must have been read,
  // not left to be parsed as the next request.)
  auto page = anonymous->Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
}

TEST(Server, BodiesOverThePayloadLimitAre413) {
  TempDir dir;
  ServerSpec spec = test::test_spec(dir);
  spec.payload_limit_bytes = 2048;
  TestServer s(spec);
  auto c = s.client();
  const std::string big = core::Json{{"demand", std::string(8000, 'x')}}.dump();
  const core::Json e =
      expect_error(c->Post("/v1/runs", big, "application/json"), 413, "payload_too_large");
  EXPECT_NE(e["message"].get<std::string>().find("2048"), std::string::npos);
  auto health = s.client()->Get("/v1/health");
  ASSERT_TRUE(health);
  EXPECT_EQ(health->status, 200);
}

TEST(Server, MalformedRequestsNeverTakeTheServerDown) {
  TempDir dir;
  TestServer s(test::test_spec(dir));
  // Not HTTP at all: cpp-httplib's own 400, rewritten into the JSON shape.
  const std::string garbage = raw_exchange(s.port(), "THIS IS NOT HTTP\r\n\r\n");
  EXPECT_NE(garbage.find(" 400 "), std::string::npos) << garbage;
  EXPECT_NE(garbage.find("\"type\":\"bad_request\""), std::string::npos) << garbage;
  const std::string bad_version = raw_exchange(s.port(), "GET /v1/health HTTP/7.0\r\n\r\n");
  EXPECT_NE(bad_version.find(" 400 "), std::string::npos) << bad_version;
  EXPECT_NE(bad_version.find("application/json"), std::string::npos) << bad_version;
  // A body that stops halfway, and a connection that closes mid-headers.
  raw_exchange(
      s.port(),
      "POST /v1/runs HTTP/1.1\r\nHost: x\r\nContent-Length: 500\r\n\r\n{\"demand\":", true);
  raw_exchange(s.port(), "GET /v1/hea", true);
  // Binary junk where JSON belongs.
  auto c = s.client();
  const core::Json e = expect_error(
      c->Post("/v1/runs", std::string("\x01\x02\xff{", 4), "application/json"), 400, "bad_request");
  EXPECT_NE(e["message"].get<std::string>().find("byte"), std::string::npos);
  expect_error(c->Patch("/v1/kb/entries/1", "{oops", "application/json"), 404, "not_found");
  for (int i = 0; i < 3; ++i) {
    auto health = s.client()->Get("/v1/health");
    ASSERT_TRUE(health) << "the server stopped answering";
    EXPECT_EQ(health->status, 200);
  }
}

TEST(Server, APostWithoutContentLengthHasAnEmptyBody) {
  TempDir dir;
  TestServer s(test::test_spec(dir));
  // As `curl -X POST` sends it: no Content-Length, no Transfer-Encoding, the connection kept
  // open. The route must see an empty body at once (raw_exchange gives up after 10 s; the
  // server's read timeout is 30 s).
  const std::string nearest =
      raw_exchange(s.port(), "POST /v1/kb/nearest HTTP/1.1\r\nHost: x\r\n\r\n");
  EXPECT_NE(nearest.find(" 400 "), std::string::npos) << nearest;
  EXPECT_NE(nearest.find("got an empty body"), std::string::npos) << nearest;
  const std::string reset =
      raw_exchange(s.port(), "POST /v1/runs/r0/reset HTTP/1.1\r\nHost: x\r\n\r\n");
  EXPECT_NE(reset.find(" 404 "), std::string::npos) << reset;
  EXPECT_NE(reset.find("no run \\\"r0\\\""), std::string::npos) << reset;
}

TEST(Server, JsonSyntaxErrorsSayWhere) {
  TempDir dir;
  TestServer s(test::test_spec(dir));
  auto c = s.client();
  const core::Json e =
      expect_error(c->Post("/v1/runs", "{\"demand\": \"thirsty\",, }", "application/json"), 400);
  const std::string message = e["message"];
  EXPECT_NE(message.find("body"), std::string::npos) << message;
  EXPECT_NE(message.find("byte 22"), std::string::npos) << message;
  expect_error(c->Post("/v1/runs", "[1, 2]", "application/json"), 400, "bad_request");
  expect_error(c->Post("/v1/runs", "", "application/json"), 400, "bad_request");
}

}  // namespace
}  // namespace cogddn::web
