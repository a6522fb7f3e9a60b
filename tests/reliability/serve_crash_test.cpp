// `cogddn serve` killed with SIGKILL while clients write to its knowledge base and a run is
// stepping: every entry the server acknowledged (201) is in the SQLite file afterwards, a
// run that had finished reads back complete from its run directory, and a new server on the
// same files answers for them.
#include <gtest/gtest.h>

#include <atomic>
#include <map>
#include <mutex>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "core/kb/store.h"
#include "core/session/run_writer.h"
#include "tests/child_process.h"
#include "tests/web/web_test_support.h"

namespace cogddn::test {
namespace {

using core::Json;
using web::test::body_json;
using web::test::post_json;
using web::test::TempDir;

Json kb_entry_body(const std::string& demand) {
  return {{"demand", demand},
          {"situation",
           {{"process", "exploit"},
            {"target_categories", {"Mug"}},
            {"target_bearing_deg", 10.0},
            {"target_distance_m", 2.0},
            {"free_ahead_m", {2, 2, 2, 2, 2, 2, 2, 2, 2}},
            {"obstacle_flag", false},
            {"horizon_deg", 0}}},
          {"description", "A mug ahead."},
          {"reasoning", "Walk to it."},
          {"decision", {"MoveAhead"}},
          {"tags", {"crash-test"}}};
}

// A `cogddn serve` child on a free port; the port is read from its start-up line.
struct ServeChild {
  ServeChild(const TempDir& dir, const std::string& log)
      : process({COGDDN_EXE, "serve", "--port", "0", "--kb", dir / "kb.sqlite", "--runs",
                 dir / "runs", "--primitives", "--perception", "oracle"},
                log) {
    const std::regex url(R"(at http://127\.0\.0\.1:(\d+)/)");
    std::smatch m;
    const bool up = process.wait_until(
        [&] {
          const std::string text = process.log();
          if (!std::regex_search(text, m, url)) return false;
          port = std::stoi(m[1]);
          return true;
        },
        std::chrono::seconds(120));
    if (!up) throw std::runtime_error("cogddn serve did not start: " + process.log());
  }
  std::unique_ptr<httplib::Client> client() const {
    auto c = std::make_unique<httplib::Client>("127.0.0.1", port);
    c->set_connection_timeout(2, 0);
    c->set_read_timeout(60, 0);
    c->set_write_timeout(10, 0);
    return c;
  }
  ChildProcess process;
  int port = 0;
};

// The run's status, or an empty object when the server did not answer (value() throws on
// the null Json a missing answer parses to).
Json run_status(httplib::Client& c, const std::string& id) {
  Json j = body_json(c.Get(("/v1/runs/" + id).c_str()));
  return j.is_object() ? j : Json::object();
}

TEST(ServeCrash, KillNineKeepsEveryAcknowledgedKbEntryAndEveryFinishedRun) {
  TempDir dir;
  std::map<int64_t, std::string> acknowledged;  // id -> demand
  std::string finished_dir;
  int finished_records = -1;
  {
    ServeChild serve(dir, dir / "serve1.log");
    auto c = serve.client();
    // One run to its end before the crash.
    auto created = post_json(*c, "/v1/runs",
                             {{"house", {{"seed", 1}}},
                              {"demand", "I am thirsty"},
                              {"max_steps", 12},
                              {"name", "done"}});
    ASSERT_TRUE(created && created->status == 201) << (created ? created->body : "no response");
    const std::string id = body_json(created)["id"];
    ASSERT_EQ(c->Post(("/v1/runs/" + id + "/run").c_str())->status, 202);
    Json s = Json::object();
    for (int i = 0; i < 600 && s.value("state", "") != "finished"; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      s = run_status(*c, id);
    }
    ASSERT_EQ(s.value("state", ""), "finished") << s.dump();
    finished_dir = s["run_dir"];
    // What the API serves for the finished run is what its directory must hold after the crash.
    finished_records = body_json(c->Get(("/v1/runs/" + id + "/steps").c_str())).value("total", -1);

    // A run stepping and two writers while the server is killed.
    auto busy = post_json(
        *c, "/v1/runs", {{"house", {{"seed", 2}}}, {"demand", "I am hungry"}, {"max_steps", 3000}});
    ASSERT_TRUE(busy && busy->status == 201);
    const std::string busy_id = body_json(busy)["id"];
    ASSERT_EQ(c->Post(("/v1/runs/" + busy_id + "/run").c_str())->status, 202);

    std::mutex mu;
    std::atomic<bool> stop{false};
    std::vector<std::thread> writers;
    for (int w = 0; w < 2; ++w)
      writers.emplace_back([&, w] {
        auto wc = serve.client();
        for (int i = 0; !stop; ++i) {
          const std::string demand = "writer " + std::to_string(w) + " entry " + std::to_string(i);
          auto r = post_json(*wc, "/v1/kb/entries", kb_entry_body(demand));
          if (!r) break;  // the server is gone
          if (r->status != 201) continue;
          std::lock_guard lock(mu);
          acknowledged[body_json(r)["id"].get<int64_t>()] = demand;
        }
      });
    const bool enough = serve.process.wait_until(
        [&] {
          std::lock_guard lock(mu);
          return acknowledged.size() >= 40 && run_status(*c, busy_id).value("steps", 0) >= 2;
        },
        std::chrono::seconds(120));
    EXPECT_TRUE(enough);
    EXPECT_TRUE(serve.process.kill9()) << serve.process.log();
    stop = true;
    for (auto& t : writers) t.join();
  }
  ASSERT_GE(acknowledged.size(), 40u);

  // The file as the crash left it, before any server opens it again.
  {
    auto kb = core::KbStore::open(dir / "kb.sqlite");
    ASSERT_TRUE(kb.ok()) << kb.error().message();
    EXPECT_TRUE((*kb)->integrity_check().ok());
    for (const auto& [id, demand] : acknowledged) {
      auto e = (*kb)->get(id);
      ASSERT_TRUE(e.ok()) << "acknowledged entry " << id << " is lost";
      EXPECT_EQ(e->demand, demand);
    }
  }
  auto run = core::read_run(finished_dir);
  ASSERT_TRUE(run.ok()) << run.error().message();
  EXPECT_GT(finished_records, 1);
  EXPECT_EQ(int(run->records.size()), finished_records) << finished_dir;
  EXPECT_TRUE(run->run.contains("outcome")) << finished_dir;

  // A new server on the same files serves what the killed one acknowledged.
  ServeChild again(dir, dir / "serve2.log");
  auto c = again.client();
  const auto& [some_id, some_demand] = *acknowledged.rbegin();
  auto r = c->Get(("/v1/kb/entries/" + std::to_string(some_id)).c_str());
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200) << r->body;
  EXPECT_EQ(body_json(r)["demand"], some_demand);
  EXPECT_TRUE(again.process.kill9());
}

}  // namespace
}  // namespace cogddn::test
