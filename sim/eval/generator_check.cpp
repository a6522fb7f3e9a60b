#include "sim/eval/generator_check.h"

#include <algorithm>

#include "sim/house/house_ref.h"

namespace cogddn::sim {

int recorded_generator_version(const core::EpisodeSet& set) {
  if (set.sampling.is_object() && set.sampling.contains("generator_version") &&
      set.sampling["generator_version"].is_number_integer())
    return set.sampling["generator_version"].get<int>();
  return 1;
}

core::Status check_episode_houses(const core::EpisodeSet& set, const std::string& source) {
  const int recorded = recorded_generator_version(set);
  for (const core::EvalEpisode& e : set.episodes) {
    auto spec = parse_generator_ref(e.spec.house);
    if (!spec || !*spec) continue;  // a file house (or a bad reference, reported when loaded)
    const int now = generator_version(**spec);
    if (now == recorded) continue;
    return core::Error{
        source, "sampled from generator version " + std::to_string(recorded) + " houses, but \"" +
                    e.spec.house + "\" (" + e.spec.id + ") now names a version " +
                    std::to_string(now) +
                    " house (version 2 shuts some small objects inside fridges and boxes); "
                    "draw the episodes again" +
                    (recorded == 1 ? ", or write the references as gen:N:nohidden" : "")};
  }
  return core::Ok{};
}

core::Result<std::optional<int>> kb_generator_version(const core::KbStore& kb) {
  auto recorded = kb.meta("generator_version");
  if (!recorded) return recorded.error().as_error();
  if (*recorded) return std::optional<int>{int(**recorded)};
  auto from_houses = kb.count_from_houses();
  if (!from_houses) return from_houses.error().as_error();
  if (*from_houses > 0) return std::optional<int>{1};
  return std::optional<int>{};
}

core::Status check_kb_houses(const core::KbStore& kb, int version) {
  auto made = kb_generator_version(kb);
  if (!made) return made.error();
  if (!*made || **made == version) return core::Ok{};
  return core::Error{kb.path(),
                     "its expert and reflection entries come from generator version " +
                         std::to_string(**made) + " houses, but this evaluation runs in version " +
                         std::to_string(version) +
                         " houses (version 2 shuts some small objects inside fridges and boxes); "
                         "build the base again with `cogddn kb build`" +
                         (**made == 1 ? ", or evaluate with --hidden-objects none" : "")};
}

core::Status record_kb_scenes(core::KbStore& kb, int version, uint64_t first_seed,
                              uint64_t last_seed) {
  auto first = kb.meta("scenes_first"), last = kb.meta("scenes_last");
  if (!first) return first.error().as_error();
  if (!last) return last.error().as_error();
  if (*first) first_seed = std::min(first_seed, uint64_t(**first));
  if (*last) last_seed = std::max(last_seed, uint64_t(**last));
  for (const auto& [key, value] : {std::pair<const char*, int64_t>{"generator_version", version},
                                   {"scenes_first", int64_t(first_seed)},
                                   {"scenes_last", int64_t(last_seed)}})
    if (auto ok = kb.set_meta(key, value); !ok) return ok.error().as_error();
  return core::Ok{};
}

std::string kb_unseen_overlap_warning(const core::KbStore& kb,
                                      const std::vector<std::string>& unseen_houses) {
  auto first = kb.meta("scenes_first"), last = kb.meta("scenes_last");
  if (!first || !last || !*first || !*last) return "";
  long overlap = 0;
  for (const std::string& ref : unseen_houses) {
    auto spec = parse_generator_ref(ref);
    if (spec && *spec && int64_t((*spec)->seed) >= **first && int64_t((*spec)->seed) <= **last)
      ++overlap;
  }
  if (overlap == 0) return "";
  return "the knowledge base was built from houses gen:" + std::to_string(**first) + "-" +
         std::to_string(**last) + ", which include " + std::to_string(overlap) +
         " houses of the unseen scene split: its unseen cells are not unseen";
}

}  // namespace cogddn::sim
