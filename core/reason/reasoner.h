// The one interface behind the four roles of CogDDN (the paper's "VLMs"): match, explore,
// exploit and reflect. The builtin reasoner computes its answers geometrically; the openai
// reasoner asks a model; a RoleRouter mixes them per role. Reasoners see the frame, the
// perception output and the agent's own memory, never the Oracle.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/env/frame.h"
#include "core/kb/context_prior.h"
#include "core/kb/entry.h"
#include "core/kb/holder_lessons.h"
#include "core/kb/retrieval.h"
#include "core/loop/short_term_memory.h"
#include "core/perception/detection.h"
#include "core/perception/free_space.h"
#include "core/reason/thought.h"

namespace cogddn::core {

class ExplorationMap;

// What the camera and perception give at one step.
struct View {
  const Observation& obs;
  const std::vector<Detection>& detections;
  const FreeSpaceProfile& free_space;
};

// A detection that satisfies the demand.
struct Match {
  size_t detection = 0;  // index into View::detections
  std::string category;
  double score = 0;
};

// Where the agent believes its target is, relative to itself (level camera frame). From
// this frame's detection, or remembered for a few steps after it left the view.
struct TargetEstimate {
  std::string category;
  double bearing_deg = 0;       // + to the right
  double distance_m = 0;        // horizontal, camera to the object's centre
  double height_m = 0;          // the centre's height above the floor
  bool in_view = false;         // detected in the current frame
  std::optional<PixelBox> box;  // its 2D box when in view
  int steps_since_seen = 0;
  double score = 1;  // the detector's confidence in it (1 for exact detections)
};

struct MatchInput {
  const std::string& demand;
  const View& view;
};

struct MatchOutput {
  std::vector<std::string> attributes;  // P: what the demand asks of an object
  std::vector<std::string> candidates;  // T: the categories that would satisfy it, best first
  std::vector<Match> matched;           // O_m: best first; empty when nothing in view fits
  std::string explanation;
  std::vector<Exchange> exchanges;
  bool failed = false;
};

struct ExploreInput {
  const std::string& demand;
  const View& view;
  const ShortTermMemory& memory;         // S'
  bool obstacle_flag = false;            // X: the last MoveAhead was blocked
  const ExplorationMap* map = nullptr;   // only with --memory map
  const std::vector<KbMatch>& examples;  // retrieved experiences (--kb-use all), nearest first
  const std::vector<std::string>& candidates;  // T: what to look for
  // The exploration prior's suggestion: a landmark in view where T was found before.
  const LandmarkEvidence* landmark = nullptr;
  // Receptacles in view whose past approaches seldom paid (holder lessons): look around first.
  const std::vector<HolderVerdict>* seldom_paid_holders = nullptr;
};

struct ExploitInput {
  const std::string& demand;
  const View& view;
  const std::vector<Match>& matched;  // O_m, best first (may be empty: a remembered target)
  const TargetEstimate& target;       // the one to approach
  const ShortTermMemory& memory;
  bool obstacle_flag = false;
  const ExplorationMap* map = nullptr;
  const std::vector<KbMatch>& examples;  // retrieved experiences, nearest first
  bool single_action = true;             // false: the ablation that emits a whole sequence
};

// Why the analytic process was called.
enum class HindranceKind { BlockedMove, NoProgress, Oscillation };
const char* hindrance_name(HindranceKind k);

struct Hindrance {
  HindranceKind kind = HindranceKind::BlockedMove;
  std::string detail;  // "MoveAhead blocked 2 times in the last 3 steps"
};

// A direction the agent looked in from where it stands: world yaw (deg, as Pose's) and the
// free floor seen that way (m).
struct SeenOpening {
  double yaw_deg = 0;
  double free_m = 0;
};

// The state before the hindrance, as the paper's reflection takes it: image, target, D, R, S.
struct ReflectInput {
  const std::string& demand;
  const Hindrance& hindrance;
  const View& before;  // the snapshot the failing decision was made on
  const Thought& failed_thought;
  KbProcess failed_process;
  const std::vector<Match>& matched_before;
  const std::optional<TargetEstimate>& target_before;
  const View& now;  // what the agent sees after the failure
  const ShortTermMemory& memory;
  const ExplorationMap* map = nullptr;
  // Every direction seen since the agent came within 0.3 m of here (a look around's views).
  const std::vector<SeenOpening>* seen_here = nullptr;
};

class Reasoner {
 public:
  virtual ~Reasoner() = default;
  // A short label for traces and result tables ("builtin", "openai:qwen2-vl-7b").
  virtual std::string name() const = 0;
  virtual MatchOutput match(const MatchInput& in) = 0;
  // Returns a sequence of actions (S) toward unexplored space.
  virtual Thought explore(const ExploreInput& in) = 0;
  // Returns a single action toward matched[0]; Done with its box when within reach.
  virtual Thought exploit(const ExploitInput& in) = 0;
  // Diagnoses the hindrance and returns a corrected decision (D_n, R_n, S_n).
  virtual Thought reflect(const ReflectInput& in) = 0;
};

}  // namespace cogddn::core
