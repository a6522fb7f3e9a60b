// What the HTTP API costs: one step of a run in-process (core::Session) against the same step
// over loopback HTTP (keep-alive cpp-httplib client against the server in this process), at
// p50 and p99, the round trip of a request that does no work, and the throughput of 16 runs
// stepped by 16 clients at once. DESIGN.md's goal:
// a step over loopback adds under 2 ms at p99.
//
// Steps are manual RotateRight (render + act, no reasoner: the same work on both sides) or
// agent decisions (the builtin reasoner). Primitives instead of furniture meshes.
#include <benchmark/benchmark.h>
#include <httplib.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include "core/session/session.h"
#include "sim/env/run_factory.h"
#include "web/server.h"

namespace {

using namespace cogddn;
using Clock = std::chrono::steady_clock;

constexpr int kMaxSteps = 10000;

const char* kRunBody = R"({"house": {"seed": 1}, "demand": "I am thirsty", "max_steps": 10000})";

std::shared_ptr<sim::RunFactory> factory() {
  static std::shared_ptr<sim::RunFactory> f = [] {
    sim::RunFactorySpec spec;
    spec.mesh_models = false;
    return *sim::RunFactory::create(spec);
  }();
  return f;
}

// The server lives until main() ends it: left to static destruction it would still be
// closing runs (and their OSMesa contexts) while Mesa's own exit handlers tear Mesa down.
std::unique_ptr<web::Server>& server_slot() {
  static std::unique_ptr<web::Server> s;
  return s;
}

web::Server& server() {
  std::unique_ptr<web::Server>& s = server_slot();
  if (!s) {
    web::ServerSpec spec;
    spec.port = 0;
    spec.factory.mesh_models = false;
    spec.threads = 48;
    spec.runs.max_runs = 40;
    auto r = web::Server::create(spec);
    if (!r) throw std::runtime_error(r.error().message());
    s = std::move(r).value();
    s->start();
  }
  return *s;
}

std::unique_ptr<httplib::Client> client() {
  auto c = std::make_unique<httplib::Client>("127.0.0.1", server().port());
  c->set_keep_alive(true);
  // The client writes headers and body separately: with Nagle on, the body waits for the
  // server's delayed ACK (~40 ms) on every request.
  c->set_tcp_nodelay(true);
  c->set_connection_timeout(5, 0);
  c->set_read_timeout(60, 0);
  c->set_write_timeout(60, 0);
  return c;
}

std::string create_run(httplib::Client& c) {
  auto r = c.Post("/v1/runs", kRunBody, "application/json");
  if (!r || r->status != 201)
    throw std::runtime_error("cannot create a run: " + (r ? r->body : "no answer"));
  return core::Json::parse(r->body)["id"];
}

void report(benchmark::State& state, std::vector<double>& ms) {
  std::sort(ms.begin(), ms.end());
  if (ms.empty()) return;
  auto at = [&](double q) { return ms[std::min(ms.size() - 1, size_t(q * double(ms.size())))]; };
  state.counters["p50_ms"] = at(0.50);
  state.counters["p99_ms"] = at(0.99);
  state.counters["max_ms"] = ms.back();
}

std::unique_ptr<core::Session> in_process_session() {
  sim::RunRequest req;
  req.house = "gen:1";
  req.demand = "I am thirsty";
  req.max_steps = kMaxSteps;
  req.seed = 1;
  auto prepared = factory()->prepare(req, sim::KbBinding::none());
  if (!prepared) throw std::runtime_error(prepared.error().message());
  return std::make_unique<core::Session>(std::move(prepared->parts));
}

void BM_StepInProcess(benchmark::State& state, bool agent) {
  auto session = in_process_session();
  std::vector<double> ms;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    core::CommandResult r = session->execute(agent ? core::Command::agent_step()
                                                   : core::Command::act(core::Action::RotateRight));
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    if (!r.ok() || r.status.state == core::RunState::Finished) {
      state.PauseTiming();
      session->execute(core::Command::reset());
      state.ResumeTiming();
    }
  }
  report(state, ms);
}

void BM_StepOverHttp(benchmark::State& state, bool agent) {
  auto c = client();
  const std::string id = create_run(*c);
  const std::string path = "/v1/runs/" + id + "/step", reset = "/v1/runs/" + id + "/reset";
  const std::string body = agent ? R"({"auto": true})" : R"({"action": "RotateRight"})";
  std::vector<double> ms;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    auto r = c->Post(path.c_str(), body, "application/json");
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    if (!r) {
      state.SkipWithError("no answer");
      break;
    }
    if (r->status != 200 || r->body.find("\"state\":\"finished\"") != std::string::npos) {
      state.PauseTiming();
      c->Post(reset.c_str());
      state.ResumeTiming();
    }
  }
  c->Delete(("/v1/runs/" + id).c_str());
  report(state, ms);
}

// The HTTP cost alone: a request that does no work (a run's status) over keep-alive.
void BM_StatusRoundTrip(benchmark::State& state) {
  auto c = client();
  const std::string id = create_run(*c);
  const std::string path = "/v1/runs/" + id;
  std::vector<double> ms;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    auto r = c->Get(path.c_str());
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    if (!r || r->status != 200) {
      state.SkipWithError("no answer");
      break;
    }
  }
  c->Delete(path.c_str());
  report(state, ms);
}

// 16 runs, one client thread each, every thread stepping its run `steps_per_run` times.
void BM_Throughput16Runs(benchmark::State& state, bool agent) {
  constexpr int kRuns = 16;
  const int steps_per_run = int(state.range(0));
  std::vector<std::unique_ptr<httplib::Client>> clients;
  std::vector<std::string> ids;
  for (int i = 0; i < kRuns; ++i) {
    clients.push_back(client());
    ids.push_back(create_run(*clients.back()));
  }
  const std::string body = agent ? R"({"auto": true})" : R"({"action": "RotateRight"})";
  std::atomic<long> steps{0}, failures{0};
  std::vector<double> ms[kRuns];
  double seconds = 0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    std::vector<std::thread> threads;
    for (int i = 0; i < kRuns; ++i)
      threads.emplace_back([&, i] {
        httplib::Client& c = *clients[size_t(i)];
        const std::string path = "/v1/runs/" + ids[size_t(i)] + "/step";
        for (int k = 0; k < steps_per_run; ++k) {
          const auto s0 = Clock::now();
          auto r = c.Post(path.c_str(), body, "application/json");
          ms[i].push_back(std::chrono::duration<double, std::milli>(Clock::now() - s0).count());
          if (r && r->status == 200)
            ++steps;
          else if (r && r->status == 409)
            c.Post(("/v1/runs/" + ids[size_t(i)] + "/reset").c_str());
          else
            ++failures;
        }
      });
    for (auto& t : threads) t.join();
    seconds += std::chrono::duration<double>(Clock::now() - t0).count();
  }
  state.counters["steps_per_s"] = double(steps) / seconds;
  state.counters["failures"] = double(failures);
  std::vector<double> all;
  for (auto& v : ms) all.insert(all.end(), v.begin(), v.end());
  report(state, all);
  for (int i = 0; i < kRuns; ++i)
    clients[size_t(i)]->Delete(("/v1/runs/" + ids[size_t(i)]).c_str());
}

BENCHMARK_CAPTURE(BM_StepInProcess, manual, false)->Iterations(600)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_StepOverHttp, manual, false)->Iterations(600)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StatusRoundTrip)->Iterations(2000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_StepInProcess, agent, true)->Iterations(300)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_StepOverHttp, agent, true)->Iterations(300)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Throughput16Runs, manual, false)
    ->Arg(40)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_Throughput16Runs, agent, true)
    ->Arg(40)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  server_slot().reset();
  benchmark::Shutdown();
  return 0;
}
