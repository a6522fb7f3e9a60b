// The CogDDN agent: the paper's Algorithm 1, one step per observation.
//   perceive (O_a) -> match the demand (O_m) -> System I: explore (a plan S_q, replanned
//   when it runs out or the obstacle flag X is set) or exploit (one action toward O_m,
//   consulting the knowledge base) -> act -> on a hindrance, System II reflects, writes the
//   corrected experience to the knowledge base and executes the corrected plan S_n.
// Perception and matching run on every new frame (the paper's Figure 2). Deviations from
// the paper, all switchable: retrieval at decision time (--kb-use), a long-term map
// (--memory map), and a target remembered for a few steps after it leaves the view.
#pragma once

#include <deque>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/catalog/category_table.h"
#include "core/kb/kb_reader.h"
#include "core/kb/kb_use.h"
#include "core/loop/agent.h"
#include "core/loop/exploration_map.h"
#include "core/loop/hindrance.h"
#include "core/loop/holder_detour.h"
#include "core/loop/short_term_memory.h"
#include "core/perception/perception.h"
#include "core/perception/track_association.h"
#include "core/reason/builtin/exploit_policy.h"
#include "core/reason/reasoner.h"

namespace cogddn::core {

enum class MemoryMode { Short, Map };
const char* memory_mode_name(MemoryMode m);
std::optional<MemoryMode> parse_memory_mode(std::string_view name);

struct CogDdnSpec {
  MemoryMode memory = MemoryMode::Short;
  KbUse kb_use = KbUse::Exploit;
  bool reflection = true;
  bool exploit_single_action = true;  // false: exploit emits sequences (the paper's ablation)
  int kb_neighbours = 4;
  int target_memory_steps = 6;  // how long a target that left the view is still approached
  // Calibrated stopping (with --kb-use exploit or all): no Done where past stops of the same
  // category, perception, distance and score succeeded less often than this (chosen on the
  // development split, docs/knowledge_base.md) ...
  double stop_min_success = 0.3;
  // ... but a step closer first when the target is farther than this and the way is clear.
  double stop_closer_m = 0.7;
  // ... and the target given up (looking on) only after this many failed stops like it.
  int stop_reject_failures = 3;
  // A step closer also where past stops one step nearer (any category, same perception)
  // succeeded this much more often, once stops like this one failed stop_closer_failures
  // times: the distance to stop at, learned from outcomes (chosen on training rounds).
  double stop_closer_gain = 0.1;
  int stop_closer_failures = 3;
  // Calibrated reach (with --kb-use exploit or all): a Done becomes a step closer, when the
  // agent can take one, while the target's judged distance times this quantile of true /
  // judged over past stops (the analytic process writes the true distance after each
  // episode) is beyond reach_m (the builtin reasoner's reach); 0: off. The category's own
  // stops once it has reach_min_stops of them, else the perception's (chosen on the
  // development splits, docs/knowledge_base.md).
  double reach_quantile = 0.5;
  int reach_min_stops = 10;
  double reach_m = ExploitParams{}.reach_m;
  // Reflection entries from other houses decide on the fast path too (kb/transfer.h).
  bool copy_reflection_across_houses = false;
  // The exploration prior (with --kb-use exploit or all): head for a landmark in view where
  // the categories looked for were found before. Off by default: on the development split
  // it cost SPL (docs/knowledge_base.md).
  bool exploration_prior = false;
  // Holder lessons (with --kb-use exploit or all): exploring, look around (when due to) before
  // going closer to a receptacle once holder_min_tries past approaches to it (for the wanted
  // category, else for anything) brought something that satisfies the demand into view at a
  // rate below holder_min_paid; 0: off (chosen on the development splits,
  // docs/knowledge_base.md).
  double holder_min_paid = 0.5;
  int holder_min_tries = 5;
  PerceptionSpec perception;
  HindranceSpec hindrance;
  // The true goal categories (--matcher oracle): separates matching from navigation errors.
  std::optional<std::vector<std::string>> oracle_categories;
  // Where a run writes frame n as PNG ("<prefix>%04d.png"); reflection entries point there.
  std::string frame_path_prefix;
  std::string episode_id;
  std::string house;  // the house reference; reflection entries are tagged with it
  double camera_height_m = 1.576;
};

class CogDdnAgent : public Agent {
 public:
  // `kb`: a frozen snapshot (evaluations) or the live store (interactive runs).
  CogDdnAgent(CogDdnSpec spec, std::shared_ptr<Reasoner> reasoner, KbReader kb,
              const CategoryTable& table = CategoryTable::builtin());

  std::string name() const override { return "cogddn"; }
  void reset(const std::string& demand, uint64_t episode_seed) override;
  StepRecord decide(const Observation& obs) override;
  void observe_result(const StepRecord& record, const ActResult& result) override;
  void observe_manual(const Observation& obs, Action action, const ActResult& result) override;
  std::vector<KbEntry> take_experiences() override;
  // A Done's outcome becomes a stop entry (with reflection on).
  void observe_outcome(const EpisodeFeedback& feedback) override;
  ObservationAccess access() const override { return access_for(spec_.perception); }

  const CogDdnSpec& spec() const { return spec_; }
  const ExplorationMap* map() const { return map_ ? &*map_ : nullptr; }
  // The modality the agent uses, as results tables state it.
  std::string modality() const;

 private:
  struct Remembered {
    uint32_t instance_id = 0;
    std::string category;
    Vec3 world;  // centre, world frame (odometry)
    std::optional<PixelBox> box;
    int last_seen_step = 0;
    double score = 1;
  };
  // The Done of this episode, kept until its outcome is known.
  struct StopMoment {
    Situation situation;
    std::optional<PixelBox> box;
    double score = 1;
    int step = 0;
    std::vector<std::string> context;  // the other categories in view
  };
  // The state a decision was made in, kept for reflection.
  struct Snapshot {
    Observation obs;
    std::vector<Detection> detections;
    FreeSpaceProfile free_space;
    Thought thought;
    KbProcess process = KbProcess::Explore;
    std::vector<Match> matched;
    std::optional<TargetEstimate> target;
    Situation situation;
    int step = 0;
  };

  // What matching produced: O_m and the candidate categories T.
  struct MatchStep {
    std::vector<Match> matched;
    std::vector<std::string> candidates;
  };
  // What one of the decision paths chose.
  struct Decision {
    Thought thought;
    std::optional<Action> action;
    KbProcess process = KbProcess::Explore;  // the kind reflection later reasons about
    // Calibrated stopping refused the Done and the target: explore instead, saying why.
    std::string rejected_target;
  };

  // nullopt when the matcher's model failed (the record says why).
  std::optional<MatchStep> match(const View& view, StepRecord& rec);
  // Keeps the directions seen from here for reflection (a move of more than 0.3 m forgets).
  void note_seen_here(const Observation& obs, const FreeSpaceProfile& fs);
  Decision reflect(const View& view, bool has_target, StepRecord& rec);
  Decision continue_correction(bool has_target, StepRecord& rec);
  Decision exploit(const View& view, const std::vector<Match>& matched,
                   const TargetEstimate& target, StepRecord& rec);
  Decision explore(const View& view, const std::vector<std::string>& candidates, StepRecord& rec);
  // Calibrated stopping: `d` (a Done on `target`) kept, turned into a step closer, or the
  // target rejected, as past stops like it went.
  void check_stop(const View& view, const TargetEstimate& target, Decision& d, StepRecord& rec);
  // The learned stopping distance: true (and `d` a step closer) where past stops one step
  // nearer succeeded clearly more often than those like this one.
  bool step_closer_pays(const TargetEstimate& target, Decision& d, StepRecord& rec) const;
  // Calibrated reach: true (and `d`, a Done, a step closer) where past stops with a known true
  // distance put a target judged so far beyond reach_m and the agent can step toward it.
  bool reach_says_closer(const ExploitInput& in, Decision& d, StepRecord& rec) const;
  // The nearest experiences for `process` when --kb-use allows it, noted in the record.
  std::vector<KbMatch> consult_kb(KbProcess process, const Situation& s, StepRecord& rec) const;
  // The corrected experience reflection stores for the snapshot before hindrance `h`.
  KbEntry reflection_entry(const Hindrance& h, const Thought& corrected) const;
  std::optional<TargetEstimate> track_target(const Observation& obs,
                                             const std::vector<Detection>& dets,
                                             const std::vector<Match>& matched);
  void remember_outcome(Action action, bool success, const Pose& pose_after);
  // Ends the open detour to a receptacle, `paid` or not (`found`: what came into view), and
  // with reflection on writes its holder entry.
  void close_detour(bool paid, const std::string& found, StepRecord& rec);

  CogDdnSpec spec_;
  std::shared_ptr<Reasoner> reasoner_;
  Perception perception_;
  std::string perception_input_;  // what situations are perceived from (perception_input_name)
  DetectionTracker tracker_;      // track ids for learned detections (they carry none)
  const CategoryTable* table_;
  KbReader kb_reader_;

  // per episode
  std::string demand_;
  uint64_t seed_ = 0;
  std::unique_ptr<EpisodeKb> kb_;
  ShortTermMemory memory_;
  HindranceDetector hindrance_;
  std::optional<ExplorationMap> map_;
  std::deque<Action> plan_;  // S_q (explore) or the rest of an exploit sequence
  bool plan_is_exploit_ = false;
  std::deque<Action> correction_;  // S_n being executed
  bool obstacle_flag_ = false;     // X
  std::optional<Remembered> target_;
  std::optional<Snapshot> last_;
  std::optional<Hindrance> pending_hindrance_;
  std::optional<StopMoment> stop_;
  std::optional<HolderDetour> detour_;  // the detour to a receptacle not yet judged
  std::set<uint32_t> rejected_tracks_;  // targets calibrated stopping refused
  static constexpr double kSeenHereRadiusM = 0.3;
  std::vector<SeenOpening> seen_here_;  // (note_seen_here)
  Vec2 seen_here_at_;
};

}  // namespace cogddn::core
