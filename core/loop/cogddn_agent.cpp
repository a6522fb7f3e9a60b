#include "core/loop/cogddn_agent.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/common/clock.h"
#include "core/common/rng.h"
#include "core/kb/transfer.h"
#include "core/loop/situation_builder.h"
#include "core/perception/camera_frame.h"
#include "core/reason/builtin/geometry_text.h"

namespace cogddn::core {

const char* memory_mode_name(MemoryMode m) {
  return m == MemoryMode::Map ? "map" : "short";
}

std::optional<MemoryMode> parse_memory_mode(std::string_view name) {
  if (name == "short") return MemoryMode::Short;
  if (name == "map") return MemoryMode::Map;
  return std::nullopt;
}

CogDdnAgent::CogDdnAgent(CogDdnSpec spec, std::shared_ptr<Reasoner> reasoner, KbReader kb,
                         const CategoryTable& table)
    : spec_(std::move(spec)),
      reasoner_(std::move(reasoner)),
      perception_(spec_.perception, table),
      perception_input_(perception_input_name(spec_.perception)),
      table_(&table),
      kb_reader_(std::move(kb)),
      hindrance_(spec_.hindrance) {}

std::string CogDdnAgent::modality() const {
  // Learned perception reads what its modality says; otherwise the builtin reasoner reads
  // depth and detections, and a model backend also gets the RGB frame.
  if (spec_.perception.mode == PerceptionSpec::Mode::Learned)
    return perception_input_name(spec_.perception) + " (learned detector)";
  return reasoner_->name() == "builtin" ? "depth + detections" : "RGB-D + detections";
}

void CogDdnAgent::reset(const std::string& demand, uint64_t episode_seed) {
  demand_ = demand;
  seed_ = episode_seed;
  kb_ = std::make_unique<EpisodeKb>(kb_reader_.now());
  memory_.clear();
  tracker_.reset();
  hindrance_.reset();
  map_.reset();
  plan_.clear();
  plan_is_exploit_ = false;
  correction_.clear();
  obstacle_flag_ = false;
  target_.reset();
  last_.reset();
  pending_hindrance_.reset();
  stop_.reset();
  detour_.reset();
  rejected_tracks_.clear();
}

std::optional<TargetEstimate> CogDdnAgent::track_target(const Observation& obs,
                                                        const std::vector<Detection>& dets,
                                                        const std::vector<Match>& matched) {
  if (!matched.empty()) {
    // Keep the object already being approached; otherwise the nearest of the best-scored.
    const Match* pick = nullptr;
    for (const Match& m : matched)
      if (target_ && dets[m.detection].instance_id == target_->instance_id) pick = &m;
    if (!pick) {
      const double top = matched.front().score;
      for (const Match& m : matched)
        if (m.score >= top - 0.15 &&
            (!pick || dets[m.detection].distance_m < dets[pick->detection].distance_m))
          pick = &m;
    }
    const Detection& d = dets[pick->detection];
    target_ = Remembered{d.instance_id,
                         pick->category,
                         level_to_world(d.box3d.center, obs.pose, spec_.camera_height_m),
                         d.box,
                         obs.step,
                         d.score};
    TargetEstimate t = target_from_detection(d, spec_.camera_height_m);
    t.category = pick->category;
    return t;
  }
  if (!target_ || obs.step - target_->last_seen_step > spec_.target_memory_steps) {
    target_.reset();
    return std::nullopt;
  }
  const Vec3 level = world_to_level(target_->world, obs.pose, spec_.camera_height_m);
  return TargetEstimate{target_->category,
                        bearing_deg_of(level),
                        horizontal_distance_m(level),
                        target_->world.y,
                        false,
                        std::nullopt,
                        obs.step - target_->last_seen_step,
                        target_->score};
}

StepRecord CogDdnAgent::decide(const Observation& obs) {
  StepRecord rec = record_of(obs);
  rec.memory_mode = memory_mode_name(spec_.memory);
  rec.modality = modality();
  rec.obstacle_flag = obstacle_flag_;
  // An interactive run reads the live store: what was edited since shows in this decision.
  if (kb_reader_.is_live() && spec_.kb_use != KbUse::None) kb_->set_snapshot(kb_reader_.now());

  // Perceive: O_a and the free floor, on every frame.
  auto t0 = SteadyClock::now();
  Percept percept = perception_.perceive(obs, derive_seed(seed_, uint64_t(obs.step)), seed_);
  std::vector<Detection> dets = std::move(percept.detections);
  // Only oracle perception may hand on the renderer's instance ids; the others' tracks are
  // the agent's own.
  if (spec_.perception.mode != PerceptionSpec::Mode::Oracle)
    tracker_.assign(dets, obs.pose, spec_.camera_height_m);
  FreeSpaceProfile fs;
  if (percept.free_space)
    fs = *percept.free_space;
  else if (obs.frame)
    fs = free_space_profile(*obs.frame, obs.pose.horizon_deg, spec_.camera_height_m);
  if (spec_.memory == MemoryMode::Map && obs.frame) {
    if (!map_) map_.emplace(obs.pose.position);
    if (percept.free_space)
      map_->integrate_profile(fs, obs.pose);
    else
      map_->integrate(*obs.frame, obs.pose, spec_.camera_height_m);
    map_->mark_visited(obs.pose.position);
  }
  rec.timings.perceive_ms = ms_since(t0);
  note_seen_here(obs, fs);
  rec.detections = dets;
  const View view{obs, dets, fs};

  // Match: O_m (or the true categories in the oracle-matcher ablation).
  t0 = SteadyClock::now();
  std::optional<MatchStep> m = match(view, rec);
  rec.timings.match_ms = ms_since(t0);
  if (!m) return rec;  // the matcher's model failed and no fallback is configured: no action
  if (!rejected_tracks_.empty()) {
    // Targets calibrated stopping refused stay refused for the episode.
    std::erase_if(m->matched, [&](const Match& x) {
      return rejected_tracks_.count(dets[x.detection].instance_id);
    });
    rec.matched = m->matched;
  }
  const std::optional<TargetEstimate> target = track_target(obs, dets, m->matched);
  if (detour_) {
    const auto found = target ? std::optional(target->category) : std::nullopt;
    if (const std::optional<bool> paid = judge_detour(*detour_, obs.step, found))
      close_detour(*paid, found.value_or(""), rec);
  }

  // Decide: System II after a hindrance, the rest of a correction, or System I.
  t0 = SteadyClock::now();
  std::vector<Exchange> match_exchanges = std::move(rec.thought.exchanges);
  Decision d;
  if (pending_hindrance_ && last_)
    d = reflect(view, target.has_value(), rec);
  else if (!correction_.empty() && !(target && last_ && last_->process == KbProcess::Explore))
    d = continue_correction(target.has_value(), rec);
  else if (target) {
    d = exploit(view, m->matched, *target, rec);
    if (!d.rejected_target.empty()) {
      const std::string why = std::move(d.rejected_target);
      d = explore(view, m->candidates, rec);
      d.thought.reasoning = why + " " + d.thought.reasoning;
    }
  } else
    d = explore(view, m->candidates, rec);
  rec.timings.decide_ms = ms_since(t0);

  if (d.thought.failed) d.action.reset();
  rec.action = d.action;
  if (d.action == Action::Done) {
    rec.selected_box = d.thought.selected_box;
    if (target)
      stop_ = StopMoment{make_situation(KbProcess::Exploit, fs, obs.pose, target, obstacle_flag_,
                                        perception_input_),
                         d.thought.selected_box, target->score, obs.step,
                         context_categories(dets, target->category)};
  }
  rec.queue.assign(correction_.empty() ? plan_.begin() : correction_.begin(),
                   correction_.empty() ? plan_.end() : correction_.end());
  match_exchanges.insert(match_exchanges.end(), d.thought.exchanges.begin(),
                         d.thought.exchanges.end());
  d.thought.exchanges = std::move(match_exchanges);
  rec.thought = d.thought;

  // Keep the state for reflection, unless this step is itself following a correction.
  if (rec.process != StepProcess::ReflectQueued && rec.process != StepProcess::Reflect) {
    Snapshot snap{
        obs,
        dets,
        fs,
        d.thought,
        d.process,
        m->matched,
        target,
        make_situation(d.process, fs, obs.pose, target, obstacle_flag_, perception_input_),
        obs.step};
    last_ = std::move(snap);
  }
  return rec;
}

std::optional<CogDdnAgent::MatchStep> CogDdnAgent::match(const View& view, StepRecord& rec) {
  MatchStep out;
  if (spec_.oracle_categories) {
    const auto& cats = *spec_.oracle_categories;
    for (size_t i = 0; i < view.detections.size(); ++i)
      if (std::find(cats.begin(), cats.end(), view.detections[i].category) != cats.end())
        out.matched.push_back({i, view.detections[i].category, 1.0});
    out.candidates = cats;
    rec.match_explanation = "oracle matcher: the episode's goal categories";
  } else {
    MatchOutput m = reasoner_->match({demand_, view});
    if (m.failed) {
      rec.match_explanation = m.explanation;
      rec.thought.failed = true;
      rec.thought.description = m.explanation;
      rec.thought.exchanges = std::move(m.exchanges);
      return std::nullopt;
    }
    out.matched = std::move(m.matched);
    out.candidates = std::move(m.candidates);
    rec.attributes = std::move(m.attributes);
    rec.match_explanation = std::move(m.explanation);
    rec.thought.exchanges = std::move(m.exchanges);
  }
  rec.matched = out.matched;
  rec.candidates = out.candidates;
  return out;
}

void CogDdnAgent::note_seen_here(const Observation& obs, const FreeSpaceProfile& fs) {
  if (obs.step == 0 || distance(obs.pose.position, seen_here_at_) > kSeenHereRadiusM) {
    seen_here_.clear();
    seen_here_at_ = obs.pose.position;
  }
  for (size_t i = 0; i < fs.free_m.size(); ++i)
    seen_here_.push_back({obs.pose.yaw_deg + fs.bearing_deg[i], fs.free_m[i]});
}

CogDdnAgent::Decision CogDdnAgent::reflect(const View& view, bool has_target, StepRecord& rec) {
  // System II: reflect on the snapshot before the hindrance.
  Decision d;
  d.process = has_target ? KbProcess::Exploit : KbProcess::Explore;
  const Hindrance h = *pending_hindrance_;
  pending_hindrance_.reset();
  const View before{last_->obs, last_->detections, last_->free_space};
  ReflectInput rin{demand_,       h,    before,  last_->thought, last_->process, last_->matched,
                   last_->target, view, memory_, map(),          &seen_here_};
  d.thought = reasoner_->reflect(rin);
  rec.hindrance = h;
  rec.process = StepProcess::Reflect;
  hindrance_.acknowledge();
  plan_.clear();
  correction_.assign(d.thought.decision.begin(), d.thought.decision.end());
  if (!d.thought.failed && !d.thought.decision.empty())
    if (auto id = kb_->add(reflection_entry(h, d.thought))) rec.kb_written.push_back(*id);
  if (!correction_.empty()) d.action = correction_.front(), correction_.pop_front();
  return d;
}

KbEntry CogDdnAgent::reflection_entry(const Hindrance& h, const Thought& corrected) const {
  KbEntry e;
  e.source = KbSource::Reflection;
  e.demand = demand_;
  e.situation = last_->situation;
  if (const auto& t = last_->target)
    e.target_position_m = Vec3{std::sin(deg_to_rad(t->bearing_deg)) * t->distance_m,
                               t->height_m - spec_.camera_height_m,
                               std::cos(deg_to_rad(t->bearing_deg)) * t->distance_m};
  if (!spec_.frame_path_prefix.empty()) {
    char name[32];
    std::snprintf(name, sizeof name, "%04d.png", last_->step);
    e.frame_path = spec_.frame_path_prefix + name;
  }
  e.description = corrected.description;
  e.reasoning = corrected.reasoning;
  e.decision = corrected.decision;
  e.tags = {"reflection", hindrance_name(h.kind), std::string(kb_process_name(last_->process))};
  if (!spec_.house.empty()) e.tags.push_back(house_tag(spec_.house));
  e.episode_id = spec_.episode_id;
  e.step = last_->step;
  return e;
}

CogDdnAgent::Decision CogDdnAgent::continue_correction(bool has_target, StepRecord& rec) {
  // Finish the corrected plan S_n (an explore correction yields to a fresh match).
  Decision d;
  d.action = correction_.front();
  correction_.pop_front();
  rec.process = StepProcess::ReflectQueued;
  d.thought.description = "Continuing the corrected plan.";
  d.thought.reasoning = last_ ? last_->thought.reasoning : "";
  d.thought.decision = {*d.action};
  d.process = last_ ? last_->process : (has_target ? KbProcess::Exploit : KbProcess::Explore);
  return d;
}

CogDdnAgent::Decision CogDdnAgent::exploit(const View& view, const std::vector<Match>& matched,
                                           const TargetEstimate& target, StepRecord& rec) {
  // System I, exploit: one action toward O_m.
  Decision d;
  d.process = KbProcess::Exploit;
  correction_.clear();
  if (!plan_is_exploit_) plan_.clear();
  if (!plan_.empty() && !obstacle_flag_ && target.in_view) {
    d.action = plan_.front();
    plan_.pop_front();
    rec.process = StepProcess::ExploitQueued;
    d.thought.description = "Continuing the approach sequence.";
    d.thought.decision = {*d.action};
    return d;
  }
  plan_.clear();
  const Situation s = make_situation(KbProcess::Exploit, view.free_space, view.obs.pose, target,
                                     obstacle_flag_, perception_input_);
  const std::vector<KbMatch> examples = consult_kb(KbProcess::Exploit, s, rec);
  ExploitInput in{demand_, view,     matched,
                  target,  memory_,  obstacle_flag_,
                  map(),   examples, spec_.exploit_single_action};
  d.thought = reasoner_->exploit(in);
  rec.process = d.thought.kb_entry ? StepProcess::ExploitKb : StepProcess::Exploit;
  if (!d.thought.decision.empty() && d.thought.decision.front() == Action::Done &&
      !reach_says_closer(in, d, rec) && spec_.stop_min_success > 0 &&
      kb_use_allows(spec_.kb_use, KbProcess::Exploit))
    check_stop(view, target, d, rec);
  if (!d.rejected_target.empty()) return d;
  if (!d.thought.decision.empty()) {
    d.action = d.thought.decision.front();
    plan_.assign(d.thought.decision.begin() + 1, d.thought.decision.end());
    plan_is_exploit_ = true;
  }
  return d;
}

CogDdnAgent::Decision CogDdnAgent::explore(const View& view,
                                           const std::vector<std::string>& candidates,
                                           StepRecord& rec) {
  // System I, explore: pop S_q, or plan anew when it is empty or X is set.
  Decision d;
  d.process = KbProcess::Explore;
  if (plan_is_exploit_) plan_.clear(), plan_is_exploit_ = false;
  if (!plan_.empty() && !obstacle_flag_) {
    d.action = plan_.front();
    plan_.pop_front();
    rec.process = StepProcess::ExploreQueued;
    d.thought.description =
        "Nothing in view satisfies the demand; continuing the exploration plan.";
    d.thought.reasoning = last_ ? last_->thought.reasoning : "";
    d.thought.decision = {*d.action};
    return d;
  }
  const Situation s = make_situation(KbProcess::Explore, view.free_space, view.obs.pose,
                                     std::nullopt, obstacle_flag_, perception_input_);
  const std::vector<KbMatch> examples = consult_kb(KbProcess::Explore, s, rec);
  std::vector<std::string> visible;
  for (const Detection& det : view.detections) visible.push_back(det.category);
  // The exploration prior: a landmark in view where what is wanted was found before.
  std::optional<LandmarkEvidence> landmark;
  if (spec_.kb_use != KbUse::None && spec_.exploration_prior) {
    const size_t shown = std::min<size_t>(candidates.size(), 4);
    landmark = kb_->context().best(perception_input_,
                                   {candidates.begin(), candidates.begin() + long(shown)}, visible);
    if (landmark)
      for (int64_t id : landmark->entries) rec.kb_consulted.push_back(id);
  }
  // Holder lessons: receptacles in view whose approaches seldom paid.
  std::vector<HolderVerdict> seldom_paid;
  if (spec_.kb_use != KbUse::None && spec_.holder_min_paid > 0 && !candidates.empty())
    seldom_paid = kb_->holders().seldom_paid(perception_input_, visible, candidates.front(),
                                             spec_.holder_min_tries, spec_.holder_min_paid);
  ExploreInput in{demand_,
                  view,
                  memory_,
                  obstacle_flag_,
                  map(),
                  examples,
                  candidates,
                  landmark ? &*landmark : nullptr,
                  seldom_paid.empty() ? nullptr : &seldom_paid};
  d.thought = reasoner_->explore(in);
  rec.process = StepProcess::Explore;
  for (int64_t id : d.thought.kb_drawn) rec.kb_consulted.push_back(id);
  if (!d.thought.approached.empty() && !d.thought.decision.empty() && !candidates.empty()) {
    // A new detour before the last was judged: nothing came of that one.
    if (detour_) close_detour(false, "", rec);
    detour_ = HolderDetour{d.thought.approached, candidates.front(), s, d.thought.decision,
                           view.obs.step};
  }
  plan_.assign(d.thought.decision.begin(), d.thought.decision.end());
  if (!plan_.empty()) d.action = plan_.front(), plan_.pop_front();
  return d;
}

namespace {

std::string score_text(double score) {
  char text[16];
  std::snprintf(text, sizeof text, "%.2f", score);
  return text;
}

// A MoveAhead fits: a 0.25 m step, the body's 0.2 m radius and a margin (exploit_policy.h).
constexpr double kStepClearanceM = 0.53;
constexpr double kMoveStepM = 0.25;
// Stops compared for the distance to stop at: this much nearer or farther, and as confident.
constexpr StopParams kStopDistanceWindow{0.15, 0.15};
// At most this many entries of a pooled comparison are listed in the record.
constexpr size_t kPooledShown = 4;
// How many more neighbours are fetched when other houses' reflection entries are left out.
constexpr int kTransferFetchFactor = 8;

// The agent faces the target and a MoveAhead fits in front of it.
bool step_fits(const View& view, const TargetEstimate& target) {
  return std::abs(target.bearing_deg) <= 15 && view.free_space.ahead_clear_m >= kStepClearanceM;
}

void note_consulted(const std::vector<int64_t>& ids, size_t at_most, StepRecord& rec) {
  for (size_t i = 0; i < std::min(ids.size(), at_most); ++i) rec.kb_consulted.push_back(ids[i]);
}

std::string stops_text(const StopEvidence& ev) {
  return std::to_string(ev.succeeded) + " of " + std::to_string(ev.count()) + " (" +
         entry_ids_text(ev.entries) + ")";
}

}  // namespace

bool CogDdnAgent::step_closer_pays(const TargetEstimate& target, Decision& d,
                                   StepRecord& rec) const {
  if (spec_.stop_closer_gain <= 0) return false;
  const StopCalibration& stops = kb_->stops();
  const StopEvidence here =
      stops.evidence({"", perception_input_, target.distance_m, target.score}, kStopDistanceWindow);
  if (here.failed < spec_.stop_closer_failures) return false;
  const StopEvidence nearer = stops.evidence(
      {"", perception_input_, target.distance_m - kMoveStepM, target.score}, kStopDistanceWindow);
  if (nearer.count() < spec_.stop_closer_failures ||
      nearer.success_rate() < here.success_rate() + spec_.stop_closer_gain)
    return false;
  note_consulted(here.entries, kPooledShown, rec);
  note_consulted(nearer.entries, kPooledShown, rec);
  rec.process = StepProcess::ExploitKb;
  d.thought.reasoning = "Past stops at anything seen like this (about " +
                        fixed1(target.distance_m) + " m, score " + score_text(target.score) +
                        ") succeeded in " + stops_text(here) + ", one step nearer (about " +
                        fixed1(target.distance_m - kMoveStepM) + " m) in " + stops_text(nearer) +
                        ", so I move closer first.";
  d.thought.decision = {Action::MoveAhead};
  d.thought.selected_box.reset();
  d.action = Action::MoveAhead;
  return true;
}

bool CogDdnAgent::reach_says_closer(const ExploitInput& in, Decision& d, StepRecord& rec) const {
  if (spec_.reach_quantile <= 0 || !kb_use_allows(spec_.kb_use, KbProcess::Exploit)) return false;
  const TargetEstimate& target = in.target;
  // Blocked, the Done stands: approaching around an obstacle a target already judged within
  // reach timed out more often than it paid in houses the detector never saw (development.json).
  if (obstacle_flag_ || !step_fits(in.view, target)) return false;
  const ReachEvidence ev = kb_->stops().reach(perception_input_, target.category,
                                              spec_.reach_quantile, spec_.reach_min_stops);
  if (ev.stops == 0) return false;
  const double calibrated_m = target.distance_m * ev.ratio;
  if (calibrated_m <= spec_.reach_m) return false;
  note_consulted(ev.entries, kPooledShown, rec);
  rec.process = StepProcess::ExploitKb;
  d.thought.reasoning = "Past stops with a known distance (" + std::to_string(ev.stops) + " at " +
                        (ev.per_category ? "a " + target.category : std::string("anything")) +
                        ": " + entry_ids_text(ev.entries) + ") put a target I judge at " +
                        fixed1(target.distance_m) + " m at up to " + fixed1(calibrated_m) +
                        " m, beyond my reach of " + fixed1(spec_.reach_m) +
                        " m, so I move closer first.";
  d.thought.decision = {Action::MoveAhead};
  d.thought.selected_box.reset();
  d.action = Action::MoveAhead;
  return true;
}

void CogDdnAgent::check_stop(const View& view, const TargetEstimate& target, Decision& d,
                             StepRecord& rec) {
  const bool can_step = target.distance_m > spec_.stop_closer_m && step_fits(view, target);
  if (can_step && step_closer_pays(target, d, rec)) return;
  const StopEvidence ev =
      kb_->stops().evidence({target.category, perception_input_, target.distance_m, target.score});
  if (ev.count() == 0) return;
  for (int64_t id : ev.entries) rec.kb_consulted.push_back(id);
  const std::string past = std::to_string(ev.succeeded) + " of " + std::to_string(ev.count()) +
                           " past stops at a " + target.category + " seen like this (about " +
                           fixed1(target.distance_m) + " m, score " + score_text(target.score) +
                           ": " + entry_ids_text(ev.entries) + ")";
  if (ev.success_rate() >= spec_.stop_min_success) {
    d.thought.reasoning += " Stopping succeeded in " + past + ".";
    return;
  }
  rec.process = StepProcess::ExploitKb;
  if (can_step) {
    d.thought.reasoning = "Stopping succeeded in only " + past + ", so I move closer first.";
    d.thought.decision = {Action::MoveAhead};
    d.thought.selected_box.reset();
    d.action = Action::MoveAhead;
    return;
  }
  // Looking on throws the target away: only for a detection that failed often enough.
  if (ev.failed < spec_.stop_reject_failures) {
    d.thought.reasoning += " Stopping succeeded in only " + past +
                           ", but I cannot get closer and it failed too rarely to give up on it.";
    return;
  }
  if (target_) rejected_tracks_.insert(target_->instance_id);
  target_.reset();
  d.rejected_target = "The " + target.category +
                      " here is not to be trusted: stopping succeeded in only " + past + ".";
}

std::vector<KbMatch> CogDdnAgent::consult_kb(KbProcess process, const Situation& s,
                                             StepRecord& rec) const {
  if (!kb_use_allows(spec_.kb_use, process)) return {};
  // The nearest that may decide here: more are fetched, as other houses' corrections drop out.
  const bool across = spec_.copy_reflection_across_houses;
  const int fetch = spec_.kb_neighbours * (across ? 1 : kTransferFetchFactor);
  std::vector<KbMatch> examples;
  for (KbMatch& m : kb_->nearest(s, fetch)) {
    if (int(examples.size()) == spec_.kb_neighbours) break;
    if (!transfers_to(*m.entry, spec_.house, across)) continue;
    rec.kb_consulted.push_back(m.entry->id);
    examples.push_back(std::move(m));
  }
  return examples;
}

void CogDdnAgent::remember_outcome(Action action, bool success, const Pose& pose_after) {
  obstacle_flag_ = action == Action::MoveAhead && !success;
  memory_.record(action, success);
  if (map_ && obstacle_flag_) map_->mark_blocked_ahead(pose_after, 0.35);
  if (obstacle_flag_ && plan_is_exploit_) plan_.clear();
  // A correction that ran into something is void: the next decision (or reflection) starts over.
  if (obstacle_flag_) correction_.clear();
}

void CogDdnAgent::observe_result(const StepRecord& record, const ActResult& result) {
  if (!record.action) return;
  remember_outcome(*record.action, result.success, result.pose);
  const bool exploiting = target_.has_value();
  double target_distance = 0;
  if (target_)
    target_distance =
        horizontal_distance_m(world_to_level(target_->world, result.pose, spec_.camera_height_m));
  auto h =
      hindrance_.observe(*record.action, result.success, result.pose, exploiting, target_distance);
  if (h && spec_.reflection && record.process != StepProcess::Reflect) pending_hindrance_ = h;
}

void CogDdnAgent::observe_manual(const Observation&, Action action, const ActResult& result) {
  remember_outcome(action, result.success, result.pose);
  plan_.clear();
  correction_.clear();
  pending_hindrance_.reset();
  hindrance_.acknowledge();
}

void CogDdnAgent::observe_outcome(const EpisodeFeedback& f) {
  if (!spec_.reflection || !f.called_done || !stop_ || !kb_) return;
  // System II after the episode: how the stop went is an experience of its own.
  const Situation& s = stop_->situation;
  const std::string& category = s.target_categories.front();
  KbEntry e;
  e.source = KbSource::Reflection;
  e.demand = demand_;
  e.situation = s;
  e.done_box = stop_->box;
  e.decision = {Action::Done};
  e.description = "I stopped at the " + category + " " + describe_distance(s.target_distance_m) +
                  " away, " + describe_bearing(s.target_bearing_deg) + " (detector score " +
                  score_text(stop_->score) + ").";
  e.reasoning = f.succeeded ? "Stopping there succeeded: a goal was within reach and in view."
                            : "Stopping there failed: nothing within reach and in view satisfied "
                              "the demand. Where a " +
                                  category + " looks like this I get closer or look on.";
  e.tags = {kStopTag, f.succeeded ? kStopSucceededTag : kStopFailedTag,
            stop_score_tag(stop_->score), "exploit"};
  if (f.goal_distance_m) e.tags.push_back(stop_goal_distance_tag(*f.goal_distance_m));
  for (const std::string& c : stop_->context) e.tags.push_back(context_tag(c));
  if (!spec_.house.empty()) e.tags.push_back(house_tag(spec_.house));
  e.episode_id = spec_.episode_id;
  e.step = stop_->step;
  kb_->add(std::move(e));
  stop_.reset();
}

void CogDdnAgent::close_detour(bool paid, const std::string& found, StepRecord& rec) {
  if (spec_.reflection) {
    KbEntry e = holder_entry(*detour_, paid, found, demand_);
    if (!spec_.house.empty()) e.tags.push_back(house_tag(spec_.house));
    e.episode_id = spec_.episode_id;
    if (auto id = kb_->add(std::move(e))) rec.kb_written.push_back(*id);
  }
  detour_.reset();
}

std::vector<KbEntry> CogDdnAgent::take_experiences() {
  if (!kb_) return {};
  std::vector<KbEntry> out = kb_->written();
  kb_ = std::make_unique<EpisodeKb>(kb_reader_.now());
  return out;
}

}  // namespace cogddn::core
