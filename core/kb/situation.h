// The situation a knowledge-base entry was recorded in, and what retrieval compares.
// The decision loop fills a Situation from perception and depth; the knowledge base turns
// it into a fixed-length, normalised feature vector whose weighted Euclidean distance
// ranks past experiences. Only situations of the same process, perceived from the same
// input, are comparable.
//
// Features (index: value, normalisation):
//   0      target bearing, degrees / 30 (one rotation step = 1), clamped to +-180 deg
//   1      target distance, metres / 1, clamped to [0, 20] m
//   2..10  free floor ahead per bearing bin (left to right), metres / 5, clamped to [0, 5] m
//   11     obstacle flag, 0 or 1
//   12     camera horizon, degrees / 30 (one look step = 1)
// Weights on squared differences (see docs/knowledge_base.md):
//   exploit: bearing 1, distance 1, each free bin 0.05, obstacle 0.5, horizon 0.25
//            (bearing and distance dominate: 15 deg or 0.5 m apart is a distance of 0.5)
//   explore: bearing 0, distance 0, each free bin 0.5, obstacle 1, horizon 0.25
//            (no target: the free-space profile dominates)
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/json_view.h"
#include "core/common/result.h"

namespace cogddn::core {

inline constexpr int kFreeAheadBins = 9;  // across the 90 deg field of view
inline constexpr float kFreeAheadCapM = 5.0f;

// The two processes retrieval keeps apart; an index bucket per process.
enum class KbProcess { Explore, Exploit };
inline constexpr int kKbProcessCount = 2;

// "explore" / "exploit" -> KbProcess; nullopt for anything else.
std::optional<KbProcess> parse_kb_process(std::string_view name);
std::string_view kb_process_name(KbProcess process);

struct Situation {
  KbProcess process = KbProcess::Explore;
  std::vector<std::string> target_categories;  // O_m's categories (empty when exploring)
  double target_bearing_deg = 0;  // of the chosen target in the level camera frame, + to the right
  double target_distance_m = 0;
  std::array<float, kFreeAheadBins> free_ahead_m{};  // from depth, left to right, capped at 5 m
  bool obstacle_flag = false;                        // the last MoveAhead was blocked
  int horizon_deg = 0;
  // What the features were perceived from, as records name it (perception_input_name:
  // "RGB", "RGB-D", "RGB-D + exact ids"); "" = any (entries a person wrote). Retrieval
  // compares only situations of the same perception, or either "".
  std::string perception;

  bool operator==(const Situation&) const = default;
};

inline constexpr int kSituationFeatureDims = 13;
using SituationFeatures = std::array<float, kSituationFeatureDims>;

// The normalised features of a situation (layout above).
SituationFeatures situation_features(const Situation& s);
// The per-feature weights of a process.
const SituationFeatures& situation_weights(KbProcess process);
// Features pre-multiplied by sqrt(weight), so that the distance of two situations is the
// plain Euclidean distance of their weighted features (what the index stores).
SituationFeatures weighted_situation_features(const Situation& s, KbProcess process);
// Weighted Euclidean distance of two situations; +infinity when their processes differ.
double situation_distance(const Situation& a, const Situation& b);

// Checks the ranges a stored situation must respect; the error names the field.
Status validate_situation(const Situation& s);

Json situation_to_json(const Situation& s);
// Reads a situation; errors name the JSON path of the bad field. The process name is checked
// last, so a field of the wrong type or out of range is reported first.
Result<Situation> situation_from_json(const JsonView& j);

}  // namespace cogddn::core
