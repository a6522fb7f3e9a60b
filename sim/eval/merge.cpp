#include "sim/eval/merge.h"

#include <filesystem>
#include <optional>

#include "core/eval/episodes_file.h"
#include "sim/eval/eval_kb.h"
#include "sim/eval/provenance.h"
#include "sim/eval/replay.h"

namespace cogddn::sim {

namespace fs = std::filesystem;

namespace {

// The configuration with everything that legitimately differs between shards blanked.
core::Json comparable(const EvalConfig& c) {
  core::Json j = eval_config_to_json(c);
  for (const char* key : {"shard_index", "jobs", "out_dir", "resume", "episodes_out"}) j.erase(key);
  return j;
}

// Every shard's results, folder and entry in the merged timing, in the order they were named.
struct ShardInputs {
  std::vector<core::EpisodeResult> results;
  std::vector<EvalDir> dirs;
  core::Json shards = core::Json::array();
};

// Reads each results file and its folder; errors when a shard ran with other settings.
core::Result<ShardInputs> read_shards(const MergeSpec& spec) {
  ShardInputs read;
  std::vector<core::EpisodeResult>& all = read.results;
  std::vector<EvalDir>& dirs = read.dirs;
  core::Json& shards = read.shards;
  for (const std::string& file : spec.results_files) {
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) return core::Error{file, "no such results file"};
    const std::string dir =
        fs::path(file).parent_path().empty() ? "." : fs::path(file).parent_path().string();
    auto eval = read_eval_dir(dir);
    if (!eval) return eval.error().within(file);
    auto results = core::read_results_jsonl(file);
    if (!results) return results.error();
    if (!dirs.empty() && comparable(eval->config) != comparable(dirs.front().config))
      return core::Error{file, "was run with other settings than " + spec.results_files.front() +
                                   " (only the shard index may differ)"};
    shards.push_back(
        {{"results", file},
         {"shard", std::to_string(eval->config.shard_index) + "/" +
                       std::to_string(eval->config.shard_count)},
         {"episodes", results->size()},
         {"timing", eval->summary.is_object() ? eval->summary.value("timing", core::Json::object())
                                              : core::Json::object()}});
    for (core::EpisodeResult& r : *results) all.push_back(std::move(r));
    dirs.push_back(std::move(eval).value());
  }
  return read;
}

// The summary one run over every episode would have written: the first shard's settings
// and metadata with the merged results.
core::Result<SummaryInputs> merged_summary(const MergeSpec& spec, const EvalDir& first,
                                           std::vector<core::EpisodeResult> results,
                                           const core::Json& shards) {
  SummaryInputs in;
  in.config = first.config;
  in.config.shard_index = 0;
  in.config.shard_count = 1;
  in.config.out_dir = spec.out_dir;
  in.results = std::move(results);
  in.total_episodes = long(first.episodes.size());
  const bool complete = long(in.results.size()) >= in.total_episodes;
  in.state = complete ? EvalState::Finished : EvalState::Partial;
  if (fs::exists(first.dir + "/episodes.json")) {
    auto set = core::read_episode_set(first.dir + "/episodes.json");
    if (!set) return set.error();
    in.rejected = set->rejected;
  }
  if (first.summary.is_object()) {
    in.kb = first.summary.value("kb", core::Json::object());
    in.provenance = first.summary.value("provenance", core::Json::object());
    in.provenance.erase("config");
    for (const core::Json& w : first.summary.value("warnings", core::Json::array()))
      in.warnings.push_back(w.get<std::string>());
  }
  in.provenance["merged_by"] = build_provenance();
  in.timing = {{"merged_at", utc_now()}, {"shards", shards}};
  // A shard's own base holds only its writes: only the merged base (--kb) describes the whole run.
  in.kb.erase("entries_after");
  in.kb["file"] = spec.kb_out;
  return in;
}

// Builds `kb_out` from the configuration's source base and every shard's logged writes,
// round by round in episode order; the merged base's entry count when it can be read.
core::Result<std::optional<int64_t>> merge_kb_writes(
    const std::string& kb_out, const std::vector<EvalDir>& dirs,
    const std::vector<core::EpisodeResult>& results) {
  const EvalDir& first = dirs.front();
  std::error_code ec;
  if (const fs::path parent = fs::path(kb_out).parent_path(); !parent.empty())
    fs::create_directories(parent, ec);
  WritesByEpisode writes;
  for (const EvalDir& d : dirs) {
    auto w = read_kb_writes(d.dir + "/kb_writes.jsonl");
    if (!w) return w.error();
    for (auto& [index, entries] : *w) writes[index] = std::move(entries);
  }
  auto store = open_eval_kb(first.config.kb_path, kb_out);
  if (!store) return store.error();
  for (int round = 1; round <= eval_rounds(first.config); ++round) {
    std::vector<int64_t> indices;
    for (const core::EpisodeResult& r : results)
      if (r.episode.round == round) indices.push_back(r.episode.index);
    if (auto m = merge_logged_writes(**store, writes, indices); !m) return m.error();
  }
  if (auto count = (*store)->count()) return std::optional<int64_t>(*count);
  return std::optional<int64_t>();
}

}  // namespace

core::Result<MergeOutcome> merge_shards(const MergeSpec& spec) {
  if (spec.results_files.empty())
    return core::Error{"report merge", "name at least one results.jsonl"};
  if (spec.out_dir.empty()) return core::Error{"report merge", "needs an output folder (-o DIR)"};
  auto read = read_shards(spec);
  if (!read) return read.error();
  const std::vector<EvalDir>& dirs = read->dirs;
  auto merged = core::merge_results(std::move(read->results));
  if (!merged) return merged.error();
  auto summary = merged_summary(spec, dirs.front(), std::move(merged).value(), read->shards);
  if (!summary) return summary.error();

  MergeOutcome out;
  out.summary = std::move(summary).value();
  SummaryInputs& in = out.summary;
  out.complete = in.state == EvalState::Finished;
  out.shards = dirs.size();

  std::error_code ec;
  fs::create_directories(spec.out_dir, ec);
  if (ec) return core::Error{spec.out_dir, "cannot create the output folder: " + ec.message()};
  if (!spec.kb_out.empty()) {
    auto entries = merge_kb_writes(spec.kb_out, dirs, in.results);
    if (!entries) return entries.error();
    if (*entries) in.kb["entries_after"] = **entries;
  }
  if (auto s = write_results_jsonl(spec.out_dir + "/results.jsonl", in.results); !s)
    return s.error();
  if (auto s = write_summary_files(spec.out_dir, in); !s) return s.error();
  return out;
}

}  // namespace cogddn::sim
