#include "core/reason/builtin/builtin_reasoner.h"

#include <algorithm>

#include "core/common/clock.h"
#include "core/reason/builtin/geometry_text.h"

namespace cogddn::core {

namespace {

std::string detections_text(const std::vector<Detection>& dets) {
  std::string out;
  for (const Detection& d : dets) {
    if (!out.empty()) out += "; ";
    out += d.category + " at " + describe_distance(d.distance_m) + ", " +
           describe_bearing(d.bearing_deg);
  }
  return out.empty() ? "none" : out;
}

std::string decision_text_of(const Thought& t) {
  std::string out;
  for (Action a : t.decision) out += (out.empty() ? "" : ", ") + std::string(action_name(a));
  return out;
}

}  // namespace

Exchange builtin_exchange(const char* role, const std::string& given, const Thought& out,
                          double latency_ms) {
  Exchange e;
  e.role = role;
  e.model = "builtin";
  e.prompt = given;
  e.reply = "Description: " + out.description + "\nReasoning: " + out.reasoning +
            "\nDecision: " + decision_text_of(out);
  e.latency_ms = latency_ms;
  return e;
}

BuiltinReasoner::BuiltinReasoner(std::shared_ptr<const DemandMatcher> matcher,
                                 BuiltinReasonerSpec spec, const CategoryTable& table)
    : matcher_(std::move(matcher)), spec_(std::move(spec)), table_(&table) {}

MatchOutput BuiltinReasoner::match(const MatchInput& in) {
  const auto t0 = SteadyClock::now();
  std::vector<std::string> visible;
  for (const Detection& d : in.view.detections) visible.push_back(d.category);
  const MatchResult r = matcher_->match(in.demand, visible);
  MatchOutput out;
  out.attributes = r.analysis.attributes;
  for (size_t i = 0; i < r.analysis.ranked.size() && int(i) < spec_.candidates_shown; ++i)
    out.candidates.push_back(r.analysis.ranked[i].category);
  for (const MatchedObject& m : r.matched)
    out.matched.push_back({m.detection_index, m.category, m.score});
  out.explanation = r.explanation;
  Exchange e;
  e.role = "match";
  e.model = "builtin";
  e.prompt = "Demand: " + in.demand + "\nIn view: " + detections_text(in.view.detections);
  e.reply = r.explanation;
  e.latency_ms = ms_since(t0);
  out.exchanges.push_back(std::move(e));
  return out;
}

const KbMatch* BuiltinReasoner::deciding_example(const std::vector<KbMatch>& examples) const {
  if (examples.empty() || !examples.front().entry || examples.front().entry->decision.empty())
    return nullptr;
  // Experiences from other houses transfer only where they agree: the nearest decides when
  // the close ones mostly take its first action (all of them, when fewer are close).
  int close = 0, agree = 0;
  for (const KbMatch& m : examples) {
    if (!m.entry || m.entry->decision.empty() || m.distance > spec_.kb_decide_distance) continue;
    ++close;
    agree += m.entry->decision.front() == examples.front().entry->decision.front();
  }
  if (close == 0) return nullptr;
  return agree >= std::min(close, spec_.kb_decide_votes) ? &examples.front() : nullptr;
}

Thought BuiltinReasoner::explore(const ExploreInput& in) {
  const auto t0 = SteadyClock::now();
  Thought t;
  if (const KbMatch* m = deciding_example(in.examples)) {
    t.description = "Nothing in view satisfies the demand. This situation is close (distance " +
                    fixed1(m->distance) + ") to a past experience #" +
                    std::to_string(m->entry->id) + ".";
    t.reasoning = "Past experience: " + m->entry->reasoning;
    t.decision = m->entry->decision;
    t.kb_entry = m->entry->id;
  } else {
    ExploreContext ctx{in.view.free_space, in.view.detections,
                       in.view.obs.pose,   in.memory,
                       in.obstacle_flag,   in.map,
                       in.candidates,      *table_,
                       in.landmark,        in.seldom_paid_holders};
    t = explore_plan(ctx, spec_.explore);
  }
  t.exchanges.push_back(builtin_exchange(
      "explore",
      "Demand: " + in.demand + "\nIn view: " + detections_text(in.view.detections) +
          "\nMemory: " + in.memory.to_text() + "\nObstacle: " + (in.obstacle_flag ? "yes" : "no"),
      t, ms_since(t0)));
  return t;
}

Thought BuiltinReasoner::exploit(const ExploitInput& in) {
  const auto t0 = SteadyClock::now();
  Thought t;
  const KbMatch* m = deciding_example(in.examples);
  // A past experience may steer, but only the present view can say "within reach".
  if (m && m->entry->decision.front() != Action::Done) {
    t.description =
        "I see the " + in.target.category + " " + describe_distance(in.target.distance_m) +
        " away, " + describe_bearing(in.target.bearing_deg) + ". This is close (distance " +
        fixed1(m->distance) + ") to past experience #" + std::to_string(m->entry->id) + ".";
    t.reasoning = "In that situation: " + m->entry->reasoning;
    t.decision =
        in.single_action ? std::vector<Action>{m->entry->decision.front()} : m->entry->decision;
    t.kb_entry = m->entry->id;
  } else {
    t = exploit_step(in.target, in.view.free_space, in.view.obs.pose, in.obstacle_flag, in.memory,
                     spec_.exploit);
    if (!in.single_action && !t.decision.empty() && t.decision.front() == Action::MoveAhead) {
      // The sequence ablation: commit to every step the free floor allows.
      const int extra = int((in.view.free_space.ahead_clear_m - 0.5) / spec_.exploit.move_step_m);
      const int wanted =
          int((in.target.distance_m - spec_.exploit.reach_m) / spec_.exploit.move_step_m);
      for (int i = 1; i < std::min(extra, wanted); ++i) t.decision.push_back(Action::MoveAhead);
    }
  }
  t.exchanges.push_back(builtin_exchange(
      "exploit",
      "Demand: " + in.demand + "\nTarget: " + in.target.category + " at " +
          describe_distance(in.target.distance_m) + ", " + describe_bearing(in.target.bearing_deg) +
          (in.target.in_view ? "" : " (remembered)") +
          "\nIn view: " + detections_text(in.view.detections),
      t, ms_since(t0)));
  return t;
}

Thought BuiltinReasoner::reflect(const ReflectInput& in) {
  const auto t0 = SteadyClock::now();
  Thought t = reflect_plan(in, spec_.reflect);
  t.exchanges.push_back(builtin_exchange(
      "reflect",
      "Demand: " + in.demand + "\nHindrance: " + hindrance_name(in.hindrance.kind) + ", " +
          in.hindrance.detail + "\nFailed decision: " + decision_text_of(in.failed_thought),
      t, ms_since(t0)));
  return t;
}

}  // namespace cogddn::core
