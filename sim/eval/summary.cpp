#include "sim/eval/summary.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>

#include "core/common/file_write.h"
#include "core/common/utf8.h"
#include "core/eval/protocol_stats.h"

namespace cogddn::sim {

namespace {

// The value most results agree on (ties: the first seen), or `fallback`.
std::string common_value(const std::vector<core::EpisodeResult>& results,
                         std::string core::EpisodeResult::*field, const std::string& fallback) {
  std::map<std::string, long> counts;
  std::string best;
  long best_n = 0;
  for (const core::EpisodeResult& r : results) {
    const long n = ++counts[r.*field];
    if (n > best_n && !(r.*field).empty()) best = r.*field, best_n = n;
  }
  return best_n ? best : fallback;
}

std::string default_modality(const core::AgentConfig& a) {
  if (a.agent == "random") return "detections at Done";
  if (a.agent == "oracle") return "privileged (house and object positions)";
  return a.reasoner == "builtin" ? "depth + detections" : "RGB-D + detections";
}

std::string default_memory(const core::AgentConfig& a) {
  if (a.agent == "random") return "none";
  if (a.agent == "oracle") return "oracle";
  return core::memory_mode_name(a.memory);
}

std::string percent(double share) {
  char text[16];
  std::snprintf(text, sizeof text, "%.1f", 100 * share);
  return text;
}

// What the episodes were: solvable and start-satisfied shares, geodesic distances, NSR by
// distance, and the draws sampling rejected.
std::string episodes_markdown(const SummaryInputs& in) {
  const core::Json protocol = core::protocol_summary(in.results);
  std::string out = "\n## Episodes\n\n";
  out += in.config.solvable_only
             ? "Sampled with `--solvable-only`: episodes the expert cannot solve were drawn "
               "again.\n\n"
             : "As in DDN, episodes the expert cannot solve (no pose that sees a goal within "
               "1.5 m is reachable from the start) are kept and count as failures.\n\n";
  out += "| Cell | Episodes | solvable % | start in view % | median geodesic m | 90th pct m |";
  for (size_t b = 0; b < core::kDistanceBinStarts.size(); ++b) {
    char bin[48];
    if (b + 1 < core::kDistanceBinStarts.size())
      std::snprintf(bin, sizeof bin, " NSR %g-%g m |", core::kDistanceBinStarts[b],
                    core::kDistanceBinStarts[b + 1]);
    else
      std::snprintf(bin, sizeof bin, " NSR %g+ m |", core::kDistanceBinStarts[b]);
    out += bin;
  }
  out += "\n|---|---:|---:|---:|---:|---:|";
  for (size_t b = 0; b < core::kDistanceBinStarts.size(); ++b) out += "---:|";
  out += "\n";
  for (const auto& [cell, c] : protocol["cells"].items()) {
    char geodesic[48];
    std::snprintf(geodesic, sizeof geodesic, "%.2f | %.2f", c["geodesic_m"]["median"].get<double>(),
                  c["geodesic_m"]["p90"].get<double>());
    out += "| " + cell + " | " + std::to_string(c["episodes"].get<long>()) + " | " +
           percent(c["solvable_share"]) + " | " + percent(c["start_satisfied_share"]) + " | " +
           geodesic + " |";
    for (const core::Json& bin : c["geodesic_m"]["histogram"])
      out += bin["episodes"].get<long>() == 0
                 ? std::string(" - |")
                 : " " + percent(bin["nsr"]) + " (" + std::to_string(bin["episodes"].get<long>()) +
                       ") |";
    out += "\n";
  }
  out +=
      "\nGeodesic: the start's shortest path to free floor within 1.5 m of a goal object (SPL's "
      "l). NSR by distance: per cent, with the episodes in the bin in brackets.\n";
  if (!in.rejected.empty()) {
    out +=
        "\nDraws sampling rejected:\n\n| Cell | unsolvable | no usable category |\n"
        "|---|---:|---:|\n";
    for (const auto& [cell, r] : in.rejected)
      out += "| " + cell + " | " + std::to_string(r.unsolvable) + " | " +
             std::to_string(r.no_category) + " |\n";
  }
  return out;
}

}  // namespace

core::TableRow summary_row(const SummaryInputs& in, const core::EvalMetrics& metrics) {
  core::TableRow row;
  row.method = eval_label(in.config);
  row.modality =
      common_value(in.results, &core::EpisodeResult::modality, default_modality(in.config.agent));
  row.memory =
      common_value(in.results, &core::EpisodeResult::memory_mode, default_memory(in.config.agent));
  row.cells = metrics.cells;
  return row;
}

core::Json make_summary(const SummaryInputs& in) {
  const core::EvalMetrics m = core::aggregate(in.results);
  const core::TableRow row = summary_row(in, m);
  const core::Json metrics = core::eval_metrics_to_json(m);
  core::Json provenance = in.provenance;
  provenance["config"] = eval_config_to_json(in.config);
  core::Json out = {
      {"format", "cogddn-eval-summary"},
      {"version", 1},
      {"label", row.method},
      {"modality", row.modality},
      {"memory", row.memory},
      {"state", eval_state_name(in.state)},
      {"complete", in.state == EvalState::Finished && long(in.results.size()) >= in.total_episodes},
      {"episodes", long(in.results.size())},
      {"total_episodes", in.total_episodes},
      {"shard",
       std::to_string(in.config.shard_index) + "/" + std::to_string(in.config.shard_count)},
      {"cells", metrics["cells"]},
      {"overall", metrics["overall"]},
      {"rounds", metrics["rounds"]},
      {"by_category", metrics["by_category"]},
      {"protocol", core::protocol_summary(in.results)},
      {"rejected_draws", core::rejected_draws_to_json(in.rejected)},
      {"kb", in.kb},
      {"timing", in.timing},
      {"provenance", provenance},
      {"warnings", in.warnings}};
  core::UsageTotals usage;
  for (const core::EpisodeResult& r : in.results) usage += r.usage;
  if (!usage.empty()) out["usage"] = core::usage_to_json(usage);
  if (!in.error.empty()) out["error"] = in.error;
  return out;
}

namespace {

// Failures by kind and cause, a row per cause, a column per cell.
std::string causes_markdown(const core::EvalMetrics& m) {
  std::set<std::string> causes;
  for (const auto& [cell, b] : m.cells)
    for (const auto& [cause, n] : b.causes) causes.insert(cause);
  if (causes.empty()) return "";
  std::string out =
      "\n### Causes\n\nWhat the evaluator saw of the goals along the way (their pixels in "
      "every frame; the agent never reads them) beside the agent's records: "
      "core/loop/failure_cause.h.\n\n| Failure: cause |";
  for (const auto& [cell, b] : m.cells) out += " " + cell + " |";
  out += "\n|---|";
  for (size_t i = 0; i < m.cells.size(); ++i) out += "---:|";
  out += "\n";
  for (const std::string& cause : causes) {
    out += "| " + cause + " |";
    for (const auto& [cell, b] : m.cells) {
      auto it = b.causes.find(cause);
      out += " " + std::to_string(it == b.causes.end() ? 0 : it->second) + " |";
    }
    out += "\n";
  }
  return out;
}

}  // namespace

std::string summary_markdown(const SummaryInputs& in, const core::EvalMetrics& m) {
  const core::TableRow row = summary_row(in, m);
  std::vector<std::string> cells;
  for (const auto& [cell, _] : m.cells) cells.push_back(cell);
  if (cells.empty()) cells = eval_cells(in.config);
  std::string out = "# Evaluation: " + row.method + "\n\n";
  out += "State: " + std::string(eval_state_name(in.state)) + ", " +
         std::to_string(in.results.size()) + " of " + std::to_string(in.total_episodes) +
         " episodes";
  if (in.config.shard_count > 1)
    out += " (shard " + std::to_string(in.config.shard_index) + "/" +
           std::to_string(in.config.shard_count) + ")";
  out += ". Source " + in.provenance.value("git_commit", std::string("unknown")) +
         (in.provenance.value("git_dirty", false) ? " (with uncommitted changes)" : "") + ".\n\n";
  if (!in.error.empty()) out += "**Error:** " + in.error + "\n\n";
  out += "## Results\n\n" + core::table_markdown({row}, cells) + "\n";
  out += "## With 95 % intervals\n\n" + core::intervals_markdown({row}, cells) + "\n";
  out +=
      "NSR and SSR: Wilson score intervals; SPL: the Wilson interval at the mean SPL (conservative "
      "for a "
      "[0, 1] variable).\n\n";
  if (m.rounds.size() > 1 || in.config.reflection_rounds > 0) {
    out += "## Reflection rounds\n\n" + core::rounds_markdown(m.rounds) + "\n";
    out += "![NSR, SPL and SSR per round](reflection.png)\n\n";
  }
  out +=
      "## Failures\n\n| Cell | Episodes | Succeeded | never matched | wrong Done | timed out | "
      "stuck | agent failed |\n"
      "|---|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& [cell, b] : m.cells) {
    auto count = [&failures = b.failures](const char* reason) {
      auto it = failures.find(reason);
      return std::to_string(it == failures.end() ? 0 : it->second);
    };
    out += "| " + cell + " | " + std::to_string(b.episodes) + " | " +
           std::to_string(long(b.nsr.value * double(b.episodes) + 0.5)) + " | " +
           count("never matched") + " | " + count("wrong Done") + " | " + count("timed out") +
           " | " + count("stuck") + " | " + count("agent failed") + " |\n";
  }
  out += causes_markdown(m);
  out += episodes_markdown(in);
  if (!in.warnings.empty()) {
    out += "\n## Warnings\n\n";
    for (const std::string& w : in.warnings) out += "- " + w + "\n";
  }
  core::Json provenance = in.provenance;
  provenance["config"] = eval_config_to_json(in.config);
  out += "\n## Provenance\n\n```json\n" +
         core::Json{{"provenance", provenance}, {"kb", in.kb}}.dump(2) + "\n```\n";
  return out;
}

core::Status write_summary_files(const std::string& dir, const SummaryInputs& in) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const core::EvalMetrics m = core::aggregate(in.results);
  if (auto s = core::write_file_atomic(dir + "/summary.json", make_summary(in).dump(2) + "\n"); !s)
    return s;
  if (auto s = core::write_file_atomic(dir + "/summary.md", summary_markdown(in, m)); !s) return s;
  std::vector<std::string> cells;
  for (const auto& [cell, _] : m.cells) cells.push_back(cell);
  if (cells.empty()) cells = eval_cells(in.config);
  return core::write_file_atomic(dir + "/summary.csv",
                                 core::table_csv({summary_row(in, m)}, cells));
}

core::Status write_results_jsonl(const std::string& path,
                                 const std::vector<core::EpisodeResult>& results) {
  std::vector<const core::EpisodeResult*> sorted;
  for (const core::EpisodeResult& r : results) sorted.push_back(&r);
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const core::EpisodeResult* a, const core::EpisodeResult* b) {
                     return a->episode.index < b->episode.index;
                   });
  std::string text;
  for (const core::EpisodeResult* r : sorted)
    text += core::json_text(core::episode_result_to_json(*r)) + "\n";
  return core::write_file_atomic(path, text);
}

}  // namespace cogddn::sim
