// A real server on a free loopback port and real HTTP clients for the API tests.
#pragma once

#include <gtest/gtest.h>
#include <httplib.h>
#include <stdlib.h>

#include <filesystem>
#include <memory>
#include <string>

#include "core/common/json_view.h"
#include "web/server.h"

namespace cogddn::web::test {

// A fresh folder under the system's temporary directory, removed with the object.
class TempDir {
 public:
  TempDir() {
    std::string templ =
        (std::filesystem::temp_directory_path() / "cogddn-web-test-XXXXXX").string();
    if (!mkdtemp(templ.data())) throw std::runtime_error("mkdtemp failed");
    path_ = templ;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::string& path() const { return path_; }
  std::string operator/(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

// Fast runs for tests: primitives instead of furniture meshes, oracle-free defaults.
inline ServerSpec test_spec(const TempDir& dir) {
  ServerSpec spec;
  spec.port = 0;
  spec.kb_path = dir / "kb.sqlite";
  spec.factory.mesh_models = false;
  spec.threads = 24;
  spec.runs.max_runs = 12;
  spec.max_eval_jobs = 2;
  return spec;
}

class TestServer {
 public:
  explicit TestServer(ServerSpec spec) {
    auto s = Server::create(std::move(spec));
    if (!s) throw std::runtime_error("server: " + s.error().message());
    server_ = std::move(s).value();
    server_->start();
  }
  ~TestServer() { server_->stop(); }

  int port() const { return server_->port(); }
  Server& server() { return *server_; }
  // A client with explicit timeouts (cpp-httplib's read timeout is 5 s by default).
  std::unique_ptr<httplib::Client> client(const std::string& token = "") const {
    auto c = std::make_unique<httplib::Client>("127.0.0.1", port());
    c->set_connection_timeout(5, 0);
    c->set_read_timeout(120, 0);
    c->set_write_timeout(30, 0);
    c->set_keep_alive(true);
    c->set_tcp_nodelay(true);  // else each POST's body waits ~40 ms for a delayed ACK
    if (!token.empty()) c->set_bearer_token_auth(token.c_str());
    return c;
  }

 private:
  std::unique_ptr<Server> server_;
};

inline core::Json body_json(const httplib::Result& r) {
  if (!r) return core::Json();
  return core::Json::parse(r->body, nullptr, false);
}

// Checks the API's error shape and returns the error object.
inline core::Json expect_error(const httplib::Result& r, int status, const std::string& type = "") {
  EXPECT_TRUE(r) << "no response";
  if (!r) return core::Json();
  EXPECT_EQ(r->status, status) << r->body;
  EXPECT_EQ(r->get_header_value("Content-Type"), "application/json") << r->body;
  const core::Json j = body_json(r);
  EXPECT_TRUE(j.is_object() && j.contains("error")) << r->body;
  if (!j.is_object() || !j.contains("error")) return core::Json();
  const core::Json& e = j["error"];
  EXPECT_EQ(e.value("code", 0), status);
  EXPECT_TRUE(e.contains("type") && e["type"].is_string());
  EXPECT_TRUE(e.contains("message") && e["message"].is_string() &&
              !e["message"].get<std::string>().empty());
  if (!type.empty()) {
    EXPECT_EQ(e.value("type", ""), type) << r->body;
  }
  return e;
}

inline httplib::Result post_json(httplib::Client& c, const std::string& path,
                                 const core::Json& body, const httplib::Headers& headers = {}) {
  return c.Post(path.c_str(), headers, body.dump(), "application/json");
}

}  // namespace cogddn::web::test
