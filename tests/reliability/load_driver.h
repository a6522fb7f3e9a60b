// Many runs stepping over HTTP at once against a model server that sometimes stalls past
// the read timeout and sometimes answers garbage. Shared by tests/reliability/load_test.cpp
// (a small size) and bench/load_bench.cpp (50 runs). The driver checks, for every step
// record it gets back, that a model call that failed says so (an error on its exchange),
// and it keeps asking /v1/health throughout to see that the server keeps answering.
#pragma once

#include <httplib.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "core/common/json_view.h"
#include "tests/core/openai_server_shapes.h"
#include "tests/core/openai_test_support.h"
#include "tests/web/web_test_support.h"

namespace cogddn::test {

// Resident memory of this process, KiB.
inline long resident_kib() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * (sysconf(_SC_PAGESIZE) / 1024);
}

// The garbage a flaky model answers with: text that is not an answer, an answer outside
// the action space, a body that is not JSON, one cut short.
inline const std::vector<std::string>& garbage_contents() {
  static const std::vector<std::string> g = {
      "Sure! I would go left, then maybe right.",
      R"({"description":"x","reasoning":"y","decision":["Fly"]})"};
  return g;
}

// A chat-completions server with its own big thread pool: `stall_percent` of the calls
// answer only after `stall_ms` (past the client's read timeout), `garbage_percent` answer
// garbage, the rest play the roles sensibly (scripted_answer).
class FlakyModel {
 public:
  FlakyModel(int stall_percent, int garbage_percent, int stall_ms)
      : stall_percent_(stall_percent), garbage_percent_(garbage_percent), stall_ms_(stall_ms) {
    server_.new_task_queue = [] { return new httplib::ThreadPool(128); };
    server_.Post("/v1/chat/completions",
                 [this](const httplib::Request& req, httplib::Response& res) { answer(req, res); });
    port_ = server_.bind_to_any_port("127.0.0.1");
    thread_ = std::thread([this] { server_.listen_after_bind(); });
    while (!server_.is_running()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ~FlakyModel() {
    {
      std::lock_guard lock(mu_);
      closing_ = true;
    }
    cv_.notify_all();
    server_.stop();
    thread_.join();
  }
  std::string base_url() const { return "http://127.0.0.1:" + std::to_string(port_) + "/v1"; }
  long calls() const { return calls_; }
  long stalls() const { return stalls_; }
  long garbage() const { return garbage_; }

 private:
  void answer(const httplib::Request& req, httplib::Response& res) {
    const long n = calls_++;
    const int draw = int((uint64_t(n) * 2654435761u) % 100);
    if (draw < stall_percent_) {
      ++stalls_;
      std::unique_lock lock(mu_);
      cv_.wait_for(lock, std::chrono::milliseconds(stall_ms_), [this] { return closing_; });
    } else if (draw < stall_percent_ + garbage_percent_) {
      ++garbage_;
      switch (n % 4) {
        case 0:
          res.set_content("<html><body>502 Bad Gateway</body></html>", "text/html");
          return;
        case 1:
          res.set_content(R"({"choices":[{"message":{"content":"{\"descr)", "application/json");
          return;
        default: {
          const auto& g = garbage_contents();
          res.set_content(shapes::vllm_reply(g[size_t(n) % g.size()]).body, "application/json");
          return;
        }
      }
    }
    const core::Json body = core::Json::parse(req.body, nullptr, false);
    res.set_content(shapes::vllm_reply(body.is_discarded() ? "{}" : scripted_answer(body)).body,
                    "application/json");
  }

  int stall_percent_, garbage_percent_, stall_ms_;
  httplib::Server server_;
  int port_ = 0;
  std::thread thread_;
  std::mutex mu_;
  std::condition_variable cv_;
  bool closing_ = false;
  std::atomic<long> calls_{0}, stalls_{0}, garbage_{0};
};

struct LoadSpec {
  int runs = 50;
  double seconds = 60;
  int max_steps = 30;  // per episode; a finished run is reset and goes on
  int stall_percent = 10, garbage_percent = 15;
  double read_timeout_s = 1;
};

struct LoadReport {
  long steps = 0;                           // step records checked
  long failed_steps = 0;                    // records whose model calls failed, reported as such
  long unreported_failures = 0;             // a failed model call without an error: must stay 0
  long step_requests = 0, step_errors = 0;  // POST step; errors = no answer or a 5xx
  long health_checks = 0, health_failures = 0;
  double health_p99_ms = 0;
  long model_calls = 0, model_stalls = 0, model_garbage = 0;
  long rss_before_kib = 0, rss_peak_kib = 0, rss_after_kib = 0;
  std::vector<std::string> problems;  // the first few failures, for messages
};

// A record's model calls: a failed one (no reply, or a garbage reply) must carry an error.
inline void check_record(const core::Json& record, LoadReport& report, std::mutex& mu) {
  bool failed = false, unreported = false;
  std::string what;
  const core::Json& thought = record.contains("thought") ? record["thought"] : core::Json::object();
  if (thought.value("failed", false)) failed = true;
  for (const core::Json& e : thought.value("exchanges", core::Json::array())) {
    if (e.value("model", "") == "builtin" && !e.value("fallback", false)) continue;
    const std::string reply = e.value("reply", "");
    const bool bad =
        reply.empty() || std::find(garbage_contents().begin(), garbage_contents().end(), reply) !=
                             garbage_contents().end();
    const bool has_error = !e.value("error", "").empty();
    if (has_error) failed = true;
    if (bad && !has_error) unreported = true, what = e.dump().substr(0, 400);
  }
  std::lock_guard lock(mu);
  report.steps++;
  report.failed_steps += failed;
  if (unreported) {
    report.unreported_failures++;
    if (report.problems.size() < 5) report.problems.push_back("unreported: " + what);
  }
}

inline LoadReport run_load(const LoadSpec& spec) {
  using Clock = std::chrono::steady_clock;
  LoadReport report;
  std::mutex mu;
  FlakyModel model(spec.stall_percent, spec.garbage_percent, int(spec.read_timeout_s * 1000) + 500);
  web::test::TempDir dir;
  web::ServerSpec server_spec = web::test::test_spec(dir);
  server_spec.threads = spec.runs + 16;
  server_spec.runs.max_runs = size_t(spec.runs) + 4;
  server_spec.step_wait_ms = 60000;
  server_spec.agent.reasoner = "openai";
  core::ModelBackendSettings& backend = server_spec.agent.model_backend;
  backend.model.base_url = model.base_url();
  backend.model.model = "flaky-vlm";
  backend.model.max_tokens = 300;
  backend.connection.connect_timeout_s = 2;
  backend.connection.read_timeout_s = spec.read_timeout_s;
  backend.connection.write_timeout_s = 5;
  backend.connection.max_retries = 0;
  backend.cache_dir = "";
  report.rss_before_kib = resident_kib();
  std::atomic<long> peak{report.rss_before_kib};
  {
    web::test::TestServer server(server_spec);
    const auto deadline = Clock::now() + std::chrono::milliseconds(long(spec.seconds * 1000));
    std::atomic<bool> over{false};

    std::vector<double> health_ms;
    std::thread health([&] {
      auto c = server.client();
      c->set_read_timeout(5, 0);
      while (!over) {
        const auto t0 = Clock::now();
        auto r = c->Get("/v1/health");
        const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
        peak = std::max(peak.load(), resident_kib());
        std::lock_guard lock(mu);
        report.health_checks++;
        health_ms.push_back(ms);
        if (!r || r->status != 200) {
          report.health_failures++;
          if (report.problems.size() < 5) report.problems.push_back("health check failed");
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
      }
    });

    std::vector<std::thread> clients;
    for (int i = 0; i < spec.runs; ++i)
      clients.emplace_back([&, i] {
        auto c = server.client();
        const char* demands[] = {"I am thirsty", "I want a hot drink", "I need to read",
                                 "I am hungry"};
        auto created = web::test::post_json(*c, "/v1/runs",
                                            {{"house", {{"seed", 1 + i % 5}}},
                                             {"demand", demands[i % 4]},
                                             {"max_steps", spec.max_steps},
                                             {"config", {{"perception", "oracle"}}}});
        if (!created || created->status != 201) {
          std::lock_guard lock(mu);
          report.step_errors++;
          if (report.problems.size() < 5)
            report.problems.push_back(
                "create: " + (created ? created->body
                                      : "no answer (" + httplib::to_string(created.error()) + ")"));
          return;
        }
        const std::string id = web::test::body_json(created)["id"];
        auto collect = [&] {
          auto steps = c->Get(("/v1/runs/" + id + "/steps?from=0&to=100000").c_str());
          if (!steps || steps->status != 200) return;
          for (const core::Json& r :
               web::test::body_json(steps).value("steps", core::Json::array()))
            check_record(r, report, mu);
        };
        while (Clock::now() < deadline) {
          auto r = web::test::post_json(*c, "/v1/runs/" + id + "/step", {{"auto", true}});
          bool finished = false;
          {
            std::lock_guard lock(mu);
            report.step_requests++;
            if (!r || r->status >= 500) {
              report.step_errors++;
              if (report.problems.size() < 5)
                report.problems.push_back(
                    "step: " + (r ? std::to_string(r->status) + " " + r->body.substr(0, 300)
                                  : "no answer (" + httplib::to_string(r.error()) + ")"));
            }
          }
          if (r && r->status == 409) finished = true;
          if (r && r->status == 200)
            finished = web::test::body_json(r)["status"].value("state", "") == "finished";
          if (finished) {
            collect();
            c->Post(("/v1/runs/" + id + "/reset").c_str());
          }
        }
        collect();
        c->Delete(("/v1/runs/" + id).c_str());
      });
    for (auto& t : clients) t.join();
    over = true;
    health.join();
    std::sort(health_ms.begin(), health_ms.end());
    if (!health_ms.empty())
      report.health_p99_ms = health_ms[std::min(health_ms.size() - 1, health_ms.size() * 99 / 100)];
  }
  report.rss_peak_kib = peak;
  report.rss_after_kib = resident_kib();
  report.model_calls = model.calls();
  report.model_stalls = model.stalls();
  report.model_garbage = model.garbage();
  return report;
}

}  // namespace cogddn::test
