#include "core/reason/openai/openai_reasoner.h"

#include <cmath>
#include <stdexcept>

#include "core/kb/entry.h"
#include "core/kb/sharegpt_export.h"
#include "core/reason/openai/model_chat.h"
#include "core/reason/openai/prompt_inputs.h"
#include "core/reason/openai/reply_parser.h"
#include "core/reason/openai/role_contract.h"

namespace cogddn::core {

namespace {

std::string yes_no(bool b) {
  return b ? "yes" : "no";
}

std::string list_or(const std::vector<std::string>& items, const char* empty) {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : ", ") + s;
  return out.empty() ? empty : out;
}

// The knowledge-base export's user turn for the present situation, so a model fine-tuned on
// `kb export --format sharegpt` is asked exactly as it was trained.
std::string sharegpt_question(const std::string& demand, KbProcess process,
                              const TargetEstimate* target, bool obstacle_flag,
                              double camera_height_m) {
  KbEntry e;
  e.demand = demand;
  e.situation.process = process;
  e.situation.obstacle_flag = obstacle_flag;
  if (target) {
    e.situation.target_categories = {target->category};
    e.situation.target_bearing_deg = target->bearing_deg;
    e.situation.target_distance_m = target->distance_m;
    const double b = deg_to_rad(target->bearing_deg);
    e.target_position_m = Vec3{std::sin(b) * target->distance_m, target->height_m - camera_height_m,
                               std::cos(b) * target->distance_m};
  }
  return sharegpt_user_text(e, /*with_image=*/false);
}

void mark_fallback(std::vector<Exchange>& exchanges, const std::string& error) {
  for (Exchange& e : exchanges) {
    e.fallback = true;
    e.error = "the model gave no usable answer, the builtin reasoner answered: " + error;
  }
}

}  // namespace

OpenAiReasoner::OpenAiReasoner(ModelSettings model, std::shared_ptr<Endpoint> endpoint,
                               std::shared_ptr<const PromptSet> prompts, ModelFallback fallback,
                               std::shared_ptr<Reasoner> builtin, const CategoryTable& table)
    : model_(std::move(model)),
      endpoint_(std::move(endpoint)),
      prompts_(std::move(prompts)),
      fallback_(fallback),
      builtin_(std::move(builtin)),
      table_(&table) {
  if (!endpoint_ || !prompts_)
    throw std::invalid_argument("OpenAiReasoner: no endpoint or prompts");
  if (fallback_ == ModelFallback::Builtin && !builtin_)
    throw std::invalid_argument("OpenAiReasoner: the builtin fallback needs a builtin reasoner");
}

std::shared_ptr<const Image> OpenAiReasoner::image_of(const Observation& obs) const {
  if (!obs.frame || obs.frame->rgb.empty()) return nullptr;
  return std::make_shared<const Image>(prompt_image(*obs.frame, model_.image_px));
}

MatchOutput OpenAiReasoner::match(const MatchInput& in) {
  const std::vector<Detection>& dets = in.view.detections;
  if (dets.empty() && last_match_ && last_demand_ == in.demand) {
    // Nothing to match; the demand's P and T do not change with an empty view.
    MatchOutput out;
    out.attributes = last_match_->attributes;
    out.candidates = last_match_->candidates;
    out.explanation =
        "Nothing is detected in view, so nothing can match; the attributes and "
        "candidates are those inferred for this demand before.";
    return out;
  }
  const PromptTemplate& t = prompts_->get("match");
  const int w = in.view.obs.frame ? in.view.obs.frame->width : 0;
  const int h = in.view.obs.frame ? in.view.obs.frame->height : 0;
  const PromptValues values = {{"demand", in.demand},
                               {"categories", categories_text(*table_)},
                               {"detections", detections_text(dets, w, h)}};
  std::optional<ParsedMatch> parsed;
  ModelQuestion q;
  q.role = "match";
  q.turns = {{"system", render_prompt(t.system, values), nullptr},
             {"user", render_prompt(t.user, values), image_of(in.view.obs)}};
  q.schema = match_schema(*table_);
  q.check = [&](const std::string& reply) -> Status {
    auto p = parse_match_reply(reply, dets.size(), *table_);
    if (!p) return p.error();
    parsed = std::move(p).value();
    return Ok{};
  };
  ModelAnswer a = ask_model(*endpoint_, model_, *prompts_, q);
  if (a.ok && parsed) {
    MatchOutput out;
    out.attributes = parsed->attributes;
    out.candidates = parsed->candidates;
    // The model's order is its ranking: only its first choice scores near the top.
    for (size_t rank = 0; rank < parsed->matched.size(); ++rank) {
      const size_t i = parsed->matched[rank];
      out.matched.push_back({i, dets[i].category, 1.0 / double(rank + 1)});
    }
    out.explanation = parsed->explanation;
    out.exchanges = std::move(a.exchanges);
    last_demand_ = in.demand;
    last_match_ = MatchOutput{out.attributes, out.candidates, {}, out.explanation, {}, false};
    return out;
  }
  if (fallback_ == ModelFallback::Builtin) {
    MatchOutput b = builtin_->match(in);
    mark_fallback(b.exchanges, a.error);
    a.exchanges.insert(a.exchanges.end(), b.exchanges.begin(), b.exchanges.end());
    b.exchanges = std::move(a.exchanges);
    return b;
  }
  MatchOutput failed;
  failed.failed = true;
  failed.explanation = "The match model gave no usable answer: " + a.error;
  failed.exchanges = std::move(a.exchanges);
  return failed;
}

template <class Fallback>
Thought OpenAiReasoner::think(const char* role, std::vector<ChatTurn> turns,
                              const ThoughtContract& contract, const std::vector<Detection>& dets,
                              const std::optional<PixelBox>& default_box, Fallback&& fallback) {
  const bool sharegpt = model_.prompt_style == PromptStyle::ShareGpt;
  std::optional<ParsedThought> parsed;
  ModelQuestion q;
  q.role = role;
  q.turns = std::move(turns);
  if (!sharegpt) q.schema = thought_schema(contract);
  q.check = [&](const std::string& reply) -> Status {
    auto p =
        sharegpt ? parse_sharegpt_thought(reply, contract) : parse_thought_reply(reply, contract);
    if (!p) return p.error();
    parsed = std::move(p).value();
    return Ok{};
  };
  ModelAnswer a = ask_model(*endpoint_, model_, *prompts_, q);
  if (a.ok && parsed) {
    Thought t;
    t.description = parsed->description;
    t.reasoning = parsed->reasoning;
    t.decision = parsed->decision;
    if (t.decision.back() == Action::Done) {
      if (parsed->box)
        t.selected_box = parsed->box;
      else if (parsed->selected_object)
        t.selected_box = dets[size_t(*parsed->selected_object)].box;
      else
        t.selected_box = default_box;
    }
    t.exchanges = std::move(a.exchanges);
    return t;
  }
  if (fallback_ == ModelFallback::Builtin) {
    Thought b = fallback();
    mark_fallback(b.exchanges, a.error);
    a.exchanges.insert(a.exchanges.end(), b.exchanges.begin(), b.exchanges.end());
    b.exchanges = std::move(a.exchanges);
    return b;
  }
  Thought failed;
  failed.failed = true;
  failed.description = std::string("The ") + role + " model gave no usable answer: " + a.error;
  failed.exchanges = std::move(a.exchanges);
  return failed;
}

Thought OpenAiReasoner::explore(const ExploreInput& in) {
  const ThoughtContract contract = explore_contract(int(in.view.detections.size()));
  std::vector<ChatTurn> turns;
  if (model_.prompt_style == PromptStyle::ShareGpt) {
    turns.push_back({"user",
                     sharegpt_question(in.demand, KbProcess::Explore, nullptr, in.obstacle_flag,
                                       in.view.obs.camera_height_m),
                     image_of(in.view.obs)});
  } else {
    const PromptTemplate& t = prompts_->get("explore");
    const Frame* f = in.view.obs.frame.get();
    const PromptValues values = {
        {"demand", in.demand},
        {"candidates", list_or(in.candidates, "unknown")},
        {"detections", detections_text(in.view.detections, f ? f->width : 0, f ? f->height : 0)},
        {"free_space", free_space_text(in.view.free_space)},
        {"map", map_text(in.map, in.view.obs.pose)},
        {"memory", in.memory.to_text()},
        {"obstacle", yes_no(in.obstacle_flag)},
        {"examples", examples_text(in.examples)},
        {"actions", actions_text(contract.allowed)}};
    turns.push_back({"system", render_prompt(t.system, values), nullptr});
    turns.push_back({"user", render_prompt(t.user, values), image_of(in.view.obs)});
  }
  return think("explore", std::move(turns), contract, in.view.detections, std::nullopt,
               [&] { return builtin_->explore(in); });
}

Thought OpenAiReasoner::exploit(const ExploitInput& in) {
  const ThoughtContract contract =
      exploit_contract(int(in.view.detections.size()), in.single_action);
  std::vector<ChatTurn> turns;
  if (model_.prompt_style == PromptStyle::ShareGpt) {
    turns.push_back({"user",
                     sharegpt_question(in.demand, KbProcess::Exploit, &in.target, in.obstacle_flag,
                                       in.view.obs.camera_height_m),
                     image_of(in.view.obs)});
  } else {
    const PromptTemplate& t = prompts_->get("exploit");
    const Frame* f = in.view.obs.frame.get();
    const PromptValues values = {
        {"demand", in.demand},
        {"target", target_text(in.target, in.view.detections)},
        {"detections", detections_text(in.view.detections, f ? f->width : 0, f ? f->height : 0)},
        {"free_space", free_space_text(in.view.free_space)},
        {"memory", in.memory.to_text()},
        {"obstacle", yes_no(in.obstacle_flag)},
        {"examples", examples_text(in.examples)},
        {"actions", actions_text(contract.allowed)},
        {"decision_rule",
         in.single_action
             ? "Decide exactly one action: the robot acts, looks again and asks you again."
             : "Decide a short sequence of actions that the robot executes before asking again; "
               "end it with Done only if the target will then be within 1.5 m and in view."},
        {"decision_count", in.single_action ? "exactly one action, for example [\"RotateLeft\"]"
                                            : "one to eight actions, executed in order"}};
    turns.push_back({"system", render_prompt(t.system, values), nullptr});
    turns.push_back({"user", render_prompt(t.user, values), image_of(in.view.obs)});
  }
  const std::optional<PixelBox> target_box = in.target.in_view ? in.target.box : std::nullopt;
  return think("exploit", std::move(turns), contract, in.view.detections, target_box,
               [&] { return builtin_->exploit(in); });
}

Thought OpenAiReasoner::reflect(const ReflectInput& in) {
  const ThoughtContract contract = reflect_contract(int(in.before.detections.size()));
  const PromptTemplate& t = prompts_->get("reflect");
  const Frame* before = in.before.obs.frame.get();
  const Frame* now = in.now.obs.frame.get();
  const PromptValues values = {
      {"demand", in.demand},
      {"hindrance", hindrance_text(in.hindrance)},
      {"failed_process", std::string(kb_process_name(in.failed_process))},
      {"failed_description",
       in.failed_thought.description.empty() ? "none" : in.failed_thought.description},
      {"failed_reasoning",
       in.failed_thought.reasoning.empty() ? "none" : in.failed_thought.reasoning},
      {"failed_decision",
       in.failed_thought.decision.empty() ? "none" : decision_text(in.failed_thought.decision)},
      {"target_before", in.target_before ? target_text(*in.target_before, in.before.detections)
                                         : "none (the robot was exploring)"},
      {"detections_before", detections_text(in.before.detections, before ? before->width : 0,
                                            before ? before->height : 0)},
      {"free_space_before", free_space_text(in.before.free_space)},
      {"detections_now",
       detections_text(in.now.detections, now ? now->width : 0, now ? now->height : 0)},
      {"free_space_now", free_space_text(in.now.free_space)},
      {"memory", in.memory.to_text()},
      {"actions", actions_text(contract.allowed)}};
  // The paper's reflection looks at the snapshot before the hindrance: that frame is sent.
  std::vector<ChatTurn> turns = {{"system", render_prompt(t.system, values), nullptr},
                                 {"user", render_prompt(t.user, values), image_of(in.before.obs)}};
  return think("reflect", std::move(turns), contract, in.before.detections, std::nullopt,
               [&] { return builtin_->reflect(in); });
}

}  // namespace cogddn::core
