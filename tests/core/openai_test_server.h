// A chat-completions server inside the test process, on 127.0.0.1 and a free port: it
// records every request (body and headers) and answers from a script of replies, then from
// a responder function. A scripted reply can hang until the server is destroyed, to test
// read timeouts. The reply and error bodies come from openai_server_shapes.h.
#pragma once

#include <httplib.h>

#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "core/common/json_view.h"

namespace cogddn::test {

struct ScriptedReply {
  int status = 200;
  std::string body;
  std::vector<std::pair<std::string, std::string>> headers;
  bool hang = false;  // never answer (until the server shuts down)
};

struct RecordedRequest {
  std::string path;
  std::string body;
  core::Json json;  // null when the body was not JSON
  httplib::Headers headers;
};

class TestModelServer {
 public:
  using Responder = std::function<ScriptedReply(const core::Json& request)>;

  TestModelServer() {
    server_.Post("/v1/chat/completions",
                 [this](const httplib::Request& req, httplib::Response& res) { handle(req, res); });
    port_ = server_.bind_to_any_port("127.0.0.1");
    thread_ = std::thread([this] { server_.listen_after_bind(); });
    // Wait until the server accepts connections.
    for (int i = 0; i < 500 && !server_.is_running(); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }

  ~TestModelServer() {
    {
      std::lock_guard<std::mutex> lock(mu_);
      shutting_down_ = true;
    }
    released_.notify_all();
    server_.stop();
    thread_.join();
  }

  TestModelServer(const TestModelServer&) = delete;
  TestModelServer& operator=(const TestModelServer&) = delete;

  int port() const { return port_; }
  std::string base_url() const { return "http://127.0.0.1:" + std::to_string(port_) + "/v1"; }

  // Queues replies answered in order before the responder is used.
  void push(ScriptedReply reply) {
    std::lock_guard<std::mutex> lock(mu_);
    script_.push_back(std::move(reply));
  }
  void set_responder(Responder r) {
    std::lock_guard<std::mutex> lock(mu_);
    responder_ = std::move(r);
  }

  std::vector<RecordedRequest> requests() const {
    std::lock_guard<std::mutex> lock(mu_);
    return requests_;
  }
  size_t request_count() const {
    std::lock_guard<std::mutex> lock(mu_);
    return requests_.size();
  }
  // Arrival times of the requests (for measuring backoff waits).
  std::vector<std::chrono::steady_clock::time_point> arrivals() const {
    std::lock_guard<std::mutex> lock(mu_);
    return arrivals_;
  }

 private:
  void handle(const httplib::Request& req, httplib::Response& res) {
    ScriptedReply reply;
    {
      std::unique_lock<std::mutex> lock(mu_);
      RecordedRequest r{req.path, req.body, core::Json::parse(req.body, nullptr, false),
                        req.headers};
      if (r.json.is_discarded()) r.json = nullptr;
      requests_.push_back(r);
      arrivals_.push_back(std::chrono::steady_clock::now());
      if (!script_.empty()) {
        reply = std::move(script_.front());
        script_.pop_front();
      } else if (responder_) {
        Responder responder = responder_;
        const core::Json body = requests_.back().json;
        lock.unlock();
        reply = responder(body);
        lock.lock();
      } else {
        reply = {
            500,
            R"({"error":{"message":"the test server has no reply scripted","type":"server_error"}})",
            {},
            false};
      }
      if (reply.hang) {
        released_.wait_for(lock, std::chrono::seconds(30), [this] { return shutting_down_; });
        res.status = 503;
        return;
      }
    }
    res.status = reply.status;
    for (const auto& [k, v] : reply.headers) res.set_header(k, v);
    res.set_content(reply.body, "application/json");
  }

  httplib::Server server_;
  int port_ = -1;
  std::thread thread_;
  mutable std::mutex mu_;
  std::condition_variable released_;
  bool shutting_down_ = false;
  std::deque<ScriptedReply> script_;
  Responder responder_;
  std::vector<RecordedRequest> requests_;
  std::vector<std::chrono::steady_clock::time_point> arrivals_;
};

}  // namespace cogddn::test
