#include "core/eval/eval_episode.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>

#include "core/loop/step_record.h"

namespace cogddn::core {

int cell_position(const std::string& cell) {
  const auto& cells = all_cells();
  for (size_t i = 0; i < cells.size(); ++i)
    if (cells[i] == cell) return int(i);
  return -1;
}

std::string seed_to_hex(uint64_t seed) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(seed));
  return buf;
}

Result<uint64_t> seed_from_hex(const std::string& text) {
  if (text.empty() || text.size() > 16)
    return Error{"", "expected 1 to 16 hex digits, got \"" + text + "\""};
  uint64_t v = 0;
  for (char c : text) {
    int d;
    if (c >= '0' && c <= '9')
      d = c - '0';
    else if (c >= 'a' && c <= 'f')
      d = c - 'a' + 10;
    else if (c >= 'A' && c <= 'F')
      d = c - 'A' + 10;
    else
      return Error{"", "expected hex digits, got \"" + text + "\""};
    v = (v << 4) | uint64_t(d);
  }
  return v;
}

Json eval_episode_to_json(const EvalEpisode& e) {
  Json j = {{"index", e.index},
            {"id", e.spec.id},
            {"cell", e.cell},
            {"round", e.round},
            {"house", e.spec.house},
            {"demand", e.spec.demand},
            {"category", e.category},
            {"goal_categories", e.spec.goal_categories},
            {"start", pose_to_json(e.spec.start)},
            {"max_steps", e.spec.max_steps},
            {"seed", seed_to_hex(e.seed)},
            {"rejected_draws", e.rejected_draws},
            {"expert_actions", e.expert_actions}};
  // Only when false: files of solvable-only draws read as they did before the field existed.
  if (!e.solvable) j["solvable"] = false;
  return j;
}

Result<EvalEpisode> eval_episode_from_json(const JsonView& j) {
  try {
    EvalEpisode e;
    e.index = j["index"].integer();
    if (e.index < 0) j["index"].fail("must not be negative");
    e.spec.id = j["id"].str();
    e.cell = j["cell"].str();
    if (cell_position(e.cell) < 0)
      j["cell"].fail("unknown cell \"" + e.cell +
                     "\" (seen-seen, seen-unseen, unseen-seen, unseen-unseen)");
    if (auto v = j.get("round")) e.round = int(v->number_in(1, 1e6));
    e.spec.house = j["house"].str();
    e.spec.demand = j["demand"].str();
    if (e.spec.demand.empty()) j["demand"].fail("must not be empty");
    if (auto v = j.get("category")) e.category = v->str();
    JsonView goals = j["goal_categories"];
    for (size_t i = 0; i < goals.size(); ++i) e.spec.goal_categories.push_back(goals.at(i).str());
    if (e.spec.goal_categories.empty()) goals.fail("must name at least one category");
    auto start = pose_from_json(j["start"]);
    if (!start) return start.error();
    e.spec.start = *start;
    e.spec.max_steps = int(j["max_steps"].number_in(1, 10000));
    auto seed = seed_from_hex(j["seed"].str());
    if (!seed) j["seed"].fail(seed.error().what);
    e.seed = *seed;
    if (auto v = j.get("rejected_draws")) e.rejected_draws = int(v->number_in(0, 1e9));
    if (auto v = j.get("expert_actions")) e.expert_actions = int(v->number_in(0, 1e9));
    if (auto v = j.get("solvable")) e.solvable = v->boolean();
    return e;
  } catch (const JsonError& err) {
    return err.error();
  }
}

Json episode_result_to_json(const EpisodeResult& r) {
  const EvalEpisode& e = r.episode;
  Json nearest = std::isfinite(r.nearest_goal_m) ? Json(r.nearest_goal_m) : Json(nullptr);
  Json j = {{"index", e.index},
            {"id", e.spec.id},
            {"cell", e.cell},
            {"round", e.round},
            {"outcome", r.navigation_success ? "success" : "failure"},
            {"steps", r.steps},
            {"path_length_m", r.path_length_m},
            {"shortest_length_m", r.shortest_length_m},
            {"nearest_goal_m", nearest},
            {"called_done", r.called_done},
            {"nsr", r.navigation_success},
            {"ssr", r.selection_success},
            {"spl", r.spl},
            {"failure", r.failure},
            {"cause", r.cause},
            {"goal_seen_step", r.goal_seen_step},
            {"ever_matched", r.ever_matched},
            {"kb_written", r.kb_written},
            {"modality", r.modality},
            {"memory", r.memory_mode},
            {"episode", eval_episode_to_json(e)}};
  // Every line has the same keys: "done" is null when the episode did not end with Done.
  j["done"] = r.called_done ? Json{{"category", r.done_category},
                                   {"estimated_m", r.done_estimated_m},
                                   {"score", r.done_score}}
                            : Json(nullptr);
  if (!r.usage.empty()) j["usage"] = usage_to_json(r.usage);
  return j;
}

Result<EpisodeResult> episode_result_from_json(const JsonView& j) {
  try {
    EpisodeResult r;
    auto episode = eval_episode_from_json(j["episode"]);
    if (!episode) return episode.error();
    r.episode = std::move(episode).value();
    r.steps = int(j["steps"].number_in(0, 1e6));
    r.path_length_m = j["path_length_m"].number();
    r.shortest_length_m = j["shortest_length_m"].number();
    auto nearest = j.get("nearest_goal_m");
    r.nearest_goal_m = nearest ? nearest->number() : std::numeric_limits<double>::infinity();
    r.called_done = j["called_done"].boolean();
    r.navigation_success = j["nsr"].boolean();
    r.selection_success = j["ssr"].boolean();
    r.spl = j["spl"].number_in(0, 1);
    r.failure = j["failure"].str();
    // Files written before causes were recorded lack the next three.
    if (auto v = j.get("cause")) r.cause = v->str();
    if (auto v = j.get("goal_seen_step")) r.goal_seen_step = int(v->number_in(-1, 1e6));
    if (auto v = j.get("done"); v && !v->is_null()) {
      r.done_category = (*v)["category"].str();
      r.done_estimated_m = (*v)["estimated_m"].number();
      r.done_score = (*v)["score"].number_in(0, 1);
    }
    r.ever_matched = j["ever_matched"].boolean();
    r.kb_written = int(j["kb_written"].number_in(0, 1e9));
    r.modality = j["modality"].str();
    r.memory_mode = j["memory"].str();
    if (auto v = j.get("usage")) {
      auto usage = usage_from_json(*v);
      if (!usage) return usage.error();
      r.usage = std::move(usage).value();
    }
    if (r.selection_success && !r.navigation_success)
      j["ssr"].fail("selection success without navigation success");
    return r;
  } catch (const JsonError& err) {
    return err.error();
  }
}

Result<std::vector<EpisodeResult>> read_results_jsonl(const std::string& path) {
  std::ifstream in(path);
  if (!in) return Error{path, "cannot open the results file"};
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  // A run killed while writing leaves a last line without its newline, possibly cut short.
  in.close();
  std::vector<EpisodeResult> out;
  for (size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string where = path + ": line " + std::to_string(i + 1);
    auto json = parse_json_text(lines[i], where);
    if (!json) {
      if (i + 1 == lines.size()) break;
      return json.error();
    }
    auto r = episode_result_from_json(JsonView(*json, ""));
    if (!r) return r.error().within(where);
    out.push_back(std::move(r).value());
  }
  return out;
}

}  // namespace cogddn::core
