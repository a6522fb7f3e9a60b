// What an evaluation refuses because its houses changed under it: an episodes file sampled
// from houses of another generator version (its "gen:N" references now name different
// houses), and a knowledge base whose expert or reflection entries came from such houses.
// Version 2 added objects shut inside receptacles (sim/house/hidden_objects.h); ":nohidden"
// references are version 1's houses.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/eval/episodes_file.h"
#include "core/kb/store.h"

namespace cogddn::sim {

// The version a set's sampling recorded ("generator_version"; files from before versions were
// recorded hold version 1 houses).
int recorded_generator_version(const core::EpisodeSet& set);

// Errors, naming `source`, the first generated house whose version differs from the recorded one.
core::Status check_episode_houses(const core::EpisodeSet& set, const std::string& source);

// The generator version a knowledge base's entries came from: its "generator_version" meta,
// else 1 when it holds expert or reflection entries (built before versions were recorded),
// else nullopt (empty, or only entries a person wrote).
core::Result<std::optional<int>> kb_generator_version(const core::KbStore& kb);

// Errors when the base came from houses of another version than `version` (the houses the
// evaluation runs in), naming both and what to do.
core::Status check_kb_houses(const core::KbStore& kb, int version);

// Records in the base the generator version and the seed range of the houses its entries
// come from (kept as the union of every build's range).
core::Status record_kb_scenes(core::KbStore& kb, int version, uint64_t first_seed,
                              uint64_t last_seed);

// A warning for the summary when the base's recorded houses overlap the unseen scene split
// (given as its house references): the unseen cells would then not be unseen. "" otherwise.
std::string kb_unseen_overlap_warning(const core::KbStore& kb,
                                      const std::vector<std::string>& unseen_houses);

}  // namespace cogddn::sim
