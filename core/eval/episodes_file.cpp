#include "core/eval/episodes_file.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>

#include "core/common/file_write.h"

namespace cogddn::core {

Json rejected_draws_to_json(const std::map<std::string, RejectedDraws>& rejected) {
  Json out = Json::object();
  for (const auto& [cell, r] : rejected)
    out[cell] = {
        {"unsolvable", r.unsolvable}, {"no_category", r.no_category}, {"total", r.total()}};
  return out;
}

Json episode_set_to_json(const EpisodeSet& set) {
  Json episodes = Json::array();
  for (const EvalEpisode& e : set.episodes) episodes.push_back(eval_episode_to_json(e));
  return {{"format", "cogddn-episodes"},
          {"version", 1},
          {"sampling", set.sampling},
          {"rejected_draws", rejected_draws_to_json(set.rejected)},
          {"episodes", episodes}};
}

Result<EpisodeSet> episode_set_from_json(const Json& j, const std::string& source) {
  try {
    JsonView root(j, "");
    if (!root.is_object()) root.fail("expected an episodes file object");
    if (auto f = root.get("format"); !f || f->str() != "cogddn-episodes")
      root.fail("not an episodes file (\"format\": \"cogddn-episodes\" is missing)");
    if (root["version"].integer() != 1)
      root["version"].fail("unsupported version (this program reads 1)");
    EpisodeSet set;
    if (auto s = root.get("sampling")) set.sampling = s->raw();
    if (auto r = root.get("rejected_draws"); r && r->is_object())
      for (const auto& [cell, v] : r->raw().items()) {
        JsonView cv(v, "rejected_draws." + cell);
        set.rejected[cell] = {cv["unsolvable"].integer(), cv["no_category"].integer()};
      }
    JsonView episodes = root["episodes"];
    std::set<int64_t> seen;
    for (size_t i = 0; i < episodes.size(); ++i) {
      auto e = eval_episode_from_json(episodes.at(i));
      if (!e) return e.error().within(source);
      if (!seen.insert(e->index).second)
        return Error{source + ": episodes[" + std::to_string(i) + "]",
                     "index " + std::to_string(e->index) + " twice"};
      set.episodes.push_back(std::move(e).value());
    }
    if (set.episodes.empty()) return Error{source, "the file holds no episodes"};
    std::sort(set.episodes.begin(), set.episodes.end(),
              [](const EvalEpisode& a, const EvalEpisode& b) { return a.index < b.index; });
    return set;
  } catch (const JsonError& e) {
    return e.error().within(source);
  }
}

Status write_episode_set(const EpisodeSet& set, const std::string& path) {
  std::error_code ec;
  const auto parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent, ec);
  return write_file_atomic(path, episode_set_to_json(set).dump(1) + "\n");
}

Result<EpisodeSet> read_episode_set(const std::string& path) {
  auto j = read_json_file(path);
  if (!j) return j.error();
  return episode_set_from_json(*j, path);
}

}  // namespace cogddn::core
