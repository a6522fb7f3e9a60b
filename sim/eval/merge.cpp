#include "sim/eval/merge.h"

#include <filesystem>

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

}  // namespace

core::Result<MergeOutcome> merge_shards(const MergeSpec& spec) {
  if (spec.results_files.empty())
    return core::Error{"report merge", "name at least one results.jsonl"};
  if (spec.out_dir.empty()) return core::Error{"report merge", "needs an output folder (-o DIR)"};
  MergeOutcome out;
  std::vector<core::EpisodeResult> all;
  std::vector<EvalDir> dirs;
  core::Json shards = core::Json::array();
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
  auto merged = core::merge_results(std::move(all));
  if (!merged) return merged.error();

  const EvalDir& first = dirs.front();
  SummaryInputs& in = out.summary;
  in.config = first.config;
  in.config.shard_index = 0;
  in.config.shard_count = 1;
  in.config.out_dir = spec.out_dir;
  in.results = std::move(merged).value();
  in.total_episodes = long(first.episodes.size());
  out.complete = long(in.results.size()) >= in.total_episodes;
  in.state = out.complete ? EvalState::Finished : EvalState::Partial;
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
  out.shards = dirs.size();
  // A shard's own base holds only its writes: only the merged base (--kb) describes the whole run.
  in.kb.erase("entries_after");
  in.kb["file"] = spec.kb_out;

  std::error_code ec;
  fs::create_directories(spec.out_dir, ec);
  if (ec) return core::Error{spec.out_dir, "cannot create the output folder: " + ec.message()};
  if (!spec.kb_out.empty()) {
    if (const fs::path parent = fs::path(spec.kb_out).parent_path(); !parent.empty())
      fs::create_directories(parent, ec);
    WritesByEpisode writes;
    for (const EvalDir& d : dirs) {
      auto w = read_kb_writes(d.dir + "/kb_writes.jsonl");
      if (!w) return w.error();
      for (auto& [index, entries] : *w) writes[index] = std::move(entries);
    }
    auto store = open_eval_kb(first.config.kb_path, spec.kb_out);
    if (!store) return store.error();
    for (int round = 1; round <= eval_rounds(first.config); ++round) {
      std::vector<int64_t> indices;
      for (const core::EpisodeResult& r : in.results)
        if (r.episode.round == round) indices.push_back(r.episode.index);
      if (auto m = merge_logged_writes(**store, writes, indices); !m) return m.error();
    }
    if (auto count = (*store)->count()) in.kb["entries_after"] = *count;
  }
  if (auto s = write_results_jsonl(spec.out_dir + "/results.jsonl", in.results); !s)
    return s.error();
  if (auto s = write_summary_files(spec.out_dir, in); !s) return s.error();
  return out;
}

}  // namespace cogddn::sim
