// The full-size load of docs/reliability.md: 50 runs stepping over HTTP for 60 s against a
// model server that stalls 10 % of its calls past the 1 s read timeout and answers 15 %
// with garbage. Counters: steps and failed steps per second, unreported failures (must be
// 0), step requests without an answer, health-check p99 and resident memory (MiB).
// Sizes: --benchmark_filter, or COGDDN_LOAD_RUNS / COGDDN_LOAD_SECONDS.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "tests/reliability/load_driver.h"

namespace {

int env_int(const char* name, int fallback) {
  const char* v = std::getenv(name);
  return v ? std::atoi(v) : fallback;
}

void BM_FlakyModelLoad(benchmark::State& state) {
  cogddn::test::LoadSpec spec;
  spec.runs = env_int("COGDDN_LOAD_RUNS", int(state.range(0)));
  spec.seconds = env_int("COGDDN_LOAD_SECONDS", 60);
  cogddn::test::LoadReport r;
  for (auto _ : state) r = cogddn::test::run_load(spec);
  state.counters["runs"] = spec.runs;
  state.counters["steps"] = double(r.steps);
  state.counters["steps_per_s"] = double(r.steps) / spec.seconds;
  state.counters["failed_steps"] = double(r.failed_steps);
  state.counters["unreported_failures"] = double(r.unreported_failures);
  state.counters["step_errors"] = double(r.step_errors);
  state.counters["health_checks"] = double(r.health_checks);
  state.counters["health_failures"] = double(r.health_failures);
  state.counters["health_p99_ms"] = r.health_p99_ms;
  state.counters["model_calls"] = double(r.model_calls);
  state.counters["model_stalls"] = double(r.model_stalls);
  state.counters["model_garbage"] = double(r.model_garbage);
  state.counters["rss_before_mib"] = double(r.rss_before_kib) / 1024;
  state.counters["rss_peak_mib"] = double(r.rss_peak_kib) / 1024;
  state.counters["rss_after_mib"] = double(r.rss_after_kib) / 1024;
  // What the step errors were (no answer, 5xx), so a nonzero count can be read.
  for (const std::string& p : r.problems) std::fprintf(stderr, "load_bench: %s\n", p.c_str());
  if (r.unreported_failures > 0 || r.health_failures > 0)
    state.SkipWithError("failures went unreported or health failed");
}
BENCHMARK(BM_FlakyModelLoad)->Arg(50)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
