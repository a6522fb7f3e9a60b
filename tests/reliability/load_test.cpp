// Load at a small size (bench/load_bench.cpp runs 50): runs stepping over HTTP against a
// model that stalls past the read timeout or answers garbage. The server answers every
// step and every health check, every failed model call is reported on its step record,
// and a second wave of the same load does not grow memory the way a leak would.
#include <gtest/gtest.h>

#include "core/runtime/agent_factory.h"
#include "tests/reliability/load_driver.h"

namespace cogddn::test {
namespace {

std::string problems_of(const LoadReport& r) {
  std::string out;
  for (const std::string& p : r.problems) out += p + "\n";
  return out;
}

TEST(Load, ServerKeepsAnsweringAndReportsEveryFailedModelCall) {
  // The matcher is trained (or read from its cache) once per process, which takes seconds:
  // done before the timed waves, which measure the server, not its start-up.
  ASSERT_TRUE(core::shared_matcher("").ok());
  LoadSpec spec;
  spec.runs = 6;
  spec.seconds = 8;
  spec.max_steps = 12;
  const LoadReport first = run_load(spec);
  EXPECT_GT(first.model_stalls, 0);
  EXPECT_GT(first.model_garbage, 0);
  EXPECT_GT(first.steps, 0);
  EXPECT_GT(first.failed_steps, 0) << "faults were injected but no step reported one";
  EXPECT_EQ(first.unreported_failures, 0) << problems_of(first);
  EXPECT_EQ(first.step_errors, 0) << problems_of(first);
  EXPECT_GT(first.health_checks, 10);
  EXPECT_EQ(first.health_failures, 0) << problems_of(first);

  // The same load again: what the first wave left behind (caches, pools, arenas) is
  // reused, so resident memory must not grow by anything like a second wave's worth.
  const LoadReport second = run_load(spec);
  EXPECT_EQ(second.unreported_failures, 0) << problems_of(second);
  EXPECT_EQ(second.step_errors + second.health_failures, 0) << problems_of(second);
  const long growth_kib = second.rss_after_kib - first.rss_after_kib;
#ifndef __SANITIZE_ADDRESS__
  EXPECT_LT(growth_kib, 96 * 1024) << "after wave 1: " << first.rss_after_kib
                                   << " KiB, after wave 2: " << second.rss_after_kib << " KiB";
#else
  // AddressSanitizer keeps up to 256 MB of freed memory in quarantine, so resident memory
  // says nothing about leaks here; LeakSanitizer checks them at exit instead.
  (void)growth_kib;
#endif
  std::printf(
      "load: %ld steps (%ld with failed model calls), %ld model calls (%ld stalled, %ld garbage), "
      "health p99 %.1f ms, RSS %ld -> %ld -> %ld KiB\n",
      first.steps + second.steps, first.failed_steps + second.failed_steps,
      first.model_calls + second.model_calls, first.model_stalls + second.model_stalls,
      first.model_garbage + second.model_garbage,
      std::max(first.health_p99_ms, second.health_p99_ms), first.rss_before_kib,
      first.rss_after_kib, second.rss_after_kib);
}

}  // namespace
}  // namespace cogddn::test
