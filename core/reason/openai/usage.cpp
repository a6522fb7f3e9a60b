#include "core/reason/openai/usage.h"

#include <cstdio>

namespace cogddn::core {

namespace {

Json role_usage_to_json(const RoleUsage& u) {
  return {{"calls", u.calls},
          {"cached_calls", u.cached_calls},
          {"failed_calls", u.failed_calls},
          {"fallbacks", u.fallbacks},
          {"prompt_tokens", u.prompt_tokens},
          {"completion_tokens", u.completion_tokens},
          {"latency_ms", u.latency_ms}};
}

RoleUsage role_usage_from_json(const JsonView& j) {
  RoleUsage u;
  u.calls = long(j["calls"].number_in(0, 1e15));
  u.cached_calls = long(j["cached_calls"].number_in(0, 1e15));
  u.failed_calls = long(j["failed_calls"].number_in(0, 1e15));
  u.fallbacks = long(j["fallbacks"].number_in(0, 1e15));
  u.prompt_tokens = long(j["prompt_tokens"].number_in(0, 1e15));
  u.completion_tokens = long(j["completion_tokens"].number_in(0, 1e15));
  u.latency_ms = j["latency_ms"].number_in(0, 1e15);
  return u;
}

void count(const Exchange& e, RoleUsage& u) {
  if (e.model == "builtin") {
    if (e.fallback) ++u.fallbacks;
    return;
  }
  if (e.cached) {
    ++u.cached_calls;
  } else {
    ++u.calls;
    u.prompt_tokens += e.prompt_tokens;
    u.completion_tokens += e.completion_tokens;
  }
  if (!e.error.empty()) ++u.failed_calls;
  u.latency_ms += e.latency_ms;
}

}  // namespace

RoleUsage& RoleUsage::operator+=(const RoleUsage& o) {
  calls += o.calls;
  cached_calls += o.cached_calls;
  failed_calls += o.failed_calls;
  fallbacks += o.fallbacks;
  prompt_tokens += o.prompt_tokens;
  completion_tokens += o.completion_tokens;
  latency_ms += o.latency_ms;
  return *this;
}

UsageTotals& UsageTotals::operator+=(const UsageTotals& o) {
  total += o.total;
  for (const auto& [role, u] : o.by_role) by_role[role] += u;
  return *this;
}

UsageTotals sum_usage(const std::vector<StepRecord>& records) {
  UsageTotals t;
  for (const StepRecord& r : records)
    for (const Exchange& e : r.thought.exchanges) {
      if (e.model == "builtin" && !e.fallback) continue;  // computed, not asked
      RoleUsage one;
      count(e, one);
      t.total += one;
      t.by_role[e.role] += one;
    }
  return t;
}

UsageTotals sum_usage(const EpisodeOutcome& outcome) {
  return sum_usage(outcome.records);
}

Json usage_to_json(const UsageTotals& u) {
  Json j = role_usage_to_json(u.total);
  Json roles = Json::object();
  for (const auto& [role, r] : u.by_role) roles[role] = role_usage_to_json(r);
  j["by_role"] = roles;
  return j;
}

Result<UsageTotals> usage_from_json(const JsonView& j) {
  try {
    UsageTotals u;
    u.total = role_usage_from_json(j);
    if (auto roles = j.get("by_role")) {
      if (!roles->is_object()) roles->fail("expected an object of roles");
      for (const auto& [role, value] : roles->raw().items())
        u.by_role[role] = role_usage_from_json(JsonView(value, roles->path() + "." + role));
    }
    return u;
  } catch (const JsonError& e) {
    return e.error();
  }
}

std::string usage_text(const UsageTotals& u) {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "model calls %ld (+%ld cached, %ld failed, %ld builtin fallbacks), tokens %ld in / "
                "%ld out, %.1f s",
                u.total.calls, u.total.cached_calls, u.total.failed_calls, u.total.fallbacks,
                u.total.prompt_tokens, u.total.completion_tokens, u.total.latency_ms / 1000.0);
  return buf;
}

}  // namespace cogddn::core
