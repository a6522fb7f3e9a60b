#include "core/loop/step_record.h"

#include <utility>

namespace cogddn::core {

namespace {

constexpr std::pair<StepProcess, const char*> kProcessNames[] = {
    {StepProcess::Explore, "explore"},
    {StepProcess::ExploreQueued, "explore-queued"},
    {StepProcess::Exploit, "exploit"},
    {StepProcess::ExploitKb, "exploit-kb"},
    {StepProcess::ExploitQueued, "exploit-queued"},
    {StepProcess::Reflect, "reflect"},
    {StepProcess::ReflectQueued, "reflect-queued"},
    {StepProcess::Manual, "manual"},
    {StepProcess::Baseline, "baseline"},
    {StepProcess::None, "none"},
};

Json box_to_json(const PixelBox& b) {
  return Json::array({b.x0, b.y0, b.x1, b.y1});
}

PixelBox box_from_json(const JsonView& j) {
  if (j.size() != 4) j.fail("expected [x0, y0, x1, y1]");
  return {int(j.at(0).integer()), int(j.at(1).integer()), int(j.at(2).integer()),
          int(j.at(3).integer())};
}

Json vec3_to_json(const Vec3& v) {
  return Json::array({v.x, v.y, v.z});
}

Vec3 vec3_from_json(const JsonView& j) {
  if (j.size() != 3) j.fail("expected [x, y, z]");
  return {j.at(0).number(), j.at(1).number(), j.at(2).number()};
}

Json actions_to_json(const std::vector<Action>& actions) {
  Json out = Json::array();
  for (Action a : actions) out.push_back(std::string(action_name(a)));
  return out;
}

Action action_from_json(const JsonView& j) {
  const std::string name = j.str();
  auto a = parse_action(name);
  if (!a) j.fail("unknown action \"" + name + "\" (one of " + action_list() + ")");
  return *a;
}

std::vector<Action> actions_from_json(const JsonView& j) {
  std::vector<Action> out;
  for (size_t i = 0; i < j.size(); ++i) out.push_back(action_from_json(j.at(i)));
  return out;
}

Json exchange_to_json(const Exchange& e) {
  Json j = {{"role", e.role},
            {"model", e.model},
            {"prompt", e.prompt},
            {"reply", e.reply},
            {"latency_ms", e.latency_ms},
            {"prompt_tokens", e.prompt_tokens},
            {"completion_tokens", e.completion_tokens},
            {"fallback", e.fallback}};
  if (!e.error.empty()) j["error"] = e.error;
  if (e.cached) j["cached"] = true;
  if (!e.attempts.empty()) {
    Json attempts = Json::array();
    for (const ModelAttempt& a : e.attempts) {
      Json one = {{"status", a.status}, {"latency_ms", a.latency_ms}};
      if (!a.error.empty()) one["error"] = a.error;
      attempts.push_back(std::move(one));
    }
    j["attempts"] = std::move(attempts);
  }
  return j;
}

Exchange exchange_from_json(const JsonView& j) {
  Exchange e;
  e.role = j["role"].str();
  e.model = j["model"].str();
  e.prompt = j["prompt"].str();
  e.reply = j["reply"].str();
  e.latency_ms = j["latency_ms"].number();
  e.prompt_tokens = int(j["prompt_tokens"].integer());
  e.completion_tokens = int(j["completion_tokens"].integer());
  e.fallback = j["fallback"].boolean();
  if (auto err = j.get("error")) e.error = err->str();
  if (auto c = j.get("cached")) e.cached = c->boolean();
  if (auto attempts = j.get("attempts"))
    for (size_t i = 0; i < attempts->size(); ++i) {
      const JsonView a = attempts->at(i);
      ModelAttempt one{int(a["status"].integer()), "", a["latency_ms"].number()};
      if (auto err = a.get("error")) one.error = err->str();
      e.attempts.push_back(std::move(one));
    }
  return e;
}

Thought thought_from_json(const JsonView& j) {
  Thought t;
  t.description = j["description"].str();
  t.reasoning = j["reasoning"].str();
  t.decision = actions_from_json(j["decision"]);
  if (auto b = j.get("selected_box")) t.selected_box = box_from_json(*b);
  if (auto ex = j.get("exchanges"))
    for (size_t i = 0; i < ex->size(); ++i) t.exchanges.push_back(exchange_from_json(ex->at(i)));
  if (auto kb = j.get("kb_entry")) t.kb_entry = kb->integer();
  if (auto f = j.get("failed")) t.failed = f->boolean();
  return t;
}

Detection detection_from_json(const JsonView& j) {
  Detection d;
  d.instance_id = uint32_t(j["instance_id"].integer());
  d.category = j["category"].str();
  d.box = box_from_json(j["box"]);
  d.pixels = j["pixels"].integer();
  d.box3d.center = vec3_from_json(j["center_m"]);
  d.box3d.size = vec3_from_json(j["size_m"]);
  d.box3d.yaw_deg = j["yaw_deg"].number();
  d.distance_m = j["distance_m"].number();
  d.bearing_deg = j["bearing_deg"].number();
  if (auto v = j.get("score")) d.score = v->number();
  return d;
}

std::vector<std::string> strings_from_json(const JsonView& j) {
  std::vector<std::string> out;
  for (size_t i = 0; i < j.size(); ++i) out.push_back(j.at(i).str());
  return out;
}

std::vector<int64_t> ids_from_json(const JsonView& j) {
  std::vector<int64_t> out;
  for (size_t i = 0; i < j.size(); ++i) out.push_back(j.at(i).integer());
  return out;
}

}  // namespace

const char* step_process_name(StepProcess p) {
  for (auto& [k, name] : kProcessNames)
    if (k == p) return name;
  return "none";
}

std::optional<StepProcess> parse_step_process(std::string_view name) {
  for (auto& [k, n] : kProcessNames)
    if (name == n) return k;
  return std::nullopt;
}

const char* hindrance_name(HindranceKind k) {
  switch (k) {
    case HindranceKind::BlockedMove:
      return "blocked-move";
    case HindranceKind::NoProgress:
      return "no-progress";
    case HindranceKind::Oscillation:
      return "oscillation";
  }
  return "?";
}

Json pose_to_json(const Pose& p) {
  return {{"x", p.position.x},
          {"z", p.position.z},
          {"yaw_deg", p.yaw_deg},
          {"horizon_deg", p.horizon_deg}};
}

Result<Pose> pose_from_json(const JsonView& j) {
  try {
    Pose p;
    p.position = {j["x"].number(), j["z"].number()};
    p.yaw_deg = wrap_yaw(int(j["yaw_deg"].integer()));
    p.horizon_deg = int(j["horizon_deg"].integer());
    return p;
  } catch (const JsonError& e) {
    return e.error();
  }
}

Json detection_to_json(const Detection& d) {
  Json j = {{"instance_id", d.instance_id},
            {"category", d.category},
            {"box", box_to_json(d.box)},
            {"pixels", d.pixels},
            {"center_m", vec3_to_json(d.box3d.center)},
            {"size_m", vec3_to_json(d.box3d.size)},
            {"yaw_deg", d.box3d.yaw_deg},
            {"distance_m", d.distance_m},
            {"bearing_deg", d.bearing_deg}};
  // Only the learned detector scores its detections; exact and noisy ones stay as they were.
  if (d.score != 1) j["score"] = d.score;
  return j;
}

Json thought_to_json(const Thought& t) {
  Json j = {{"description", t.description},
            {"reasoning", t.reasoning},
            {"decision", actions_to_json(t.decision)}};
  if (t.selected_box) j["selected_box"] = box_to_json(*t.selected_box);
  Json ex = Json::array();
  for (const Exchange& e : t.exchanges) ex.push_back(exchange_to_json(e));
  j["exchanges"] = ex;
  if (t.kb_entry) j["kb_entry"] = *t.kb_entry;
  if (t.failed) j["failed"] = true;
  return j;
}

StepRecord record_of(const Observation& obs) {
  StepRecord rec;
  rec.step = obs.step;
  rec.pose = obs.pose;
  rec.frame = obs.frame;
  rec.labels = obs.labels;
  rec.last_action_success = obs.last_action_success;
  return rec;
}

Json step_record_to_json(const StepRecord& r) {
  Json dets = Json::array();
  for (const Detection& d : r.detections) dets.push_back(detection_to_json(d));
  Json matched = Json::array();
  for (const Match& m : r.matched)
    matched.push_back({{"detection", m.detection}, {"category", m.category}, {"score", m.score}});
  Json j = {{"step", r.step},
            {"pose", pose_to_json(r.pose)},
            {"last_action_success", r.last_action_success},
            {"detections", dets},
            {"attributes", r.attributes},
            {"candidates", r.candidates},
            {"matched", matched},
            {"match_explanation", r.match_explanation},
            {"process", step_process_name(r.process)},
            {"thought", thought_to_json(r.thought)},
            {"queue", actions_to_json(r.queue)},
            {"obstacle_flag", r.obstacle_flag},
            {"action_success", r.action_success},
            {"action_message", r.action_message},
            {"kb_consulted", r.kb_consulted},
            {"kb_written", r.kb_written},
            {"memory_mode", r.memory_mode},
            {"modality", r.modality},
            {"timings_ms",
             {{"observe", r.timings.observe_ms},
              {"perceive", r.timings.perceive_ms},
              {"match", r.timings.match_ms},
              {"decide", r.timings.decide_ms},
              {"act", r.timings.act_ms}}}};
  j["action"] = r.action ? Json(std::string(action_name(*r.action))) : Json(nullptr);
  if (r.selected_box) j["selected_box"] = box_to_json(*r.selected_box);
  if (r.hindrance)
    j["hindrance"] = {{"kind", hindrance_name(r.hindrance->kind)}, {"detail", r.hindrance->detail}};
  return j;
}

Result<StepRecord> step_record_from_json(const JsonView& j) {
  StepRecord r;
  try {
    r.step = int(j["step"].integer());
    auto pose = pose_from_json(j["pose"]);
    if (!pose) return pose.error();
    r.pose = *pose;
    r.last_action_success = j["last_action_success"].boolean();
    JsonView dets = j["detections"];
    for (size_t i = 0; i < dets.size(); ++i)
      r.detections.push_back(detection_from_json(dets.at(i)));
    r.attributes = strings_from_json(j["attributes"]);
    r.candidates = strings_from_json(j["candidates"]);
    JsonView matched = j["matched"];
    for (size_t i = 0; i < matched.size(); ++i) {
      JsonView m = matched.at(i);
      r.matched.push_back(
          {size_t(m["detection"].integer()), m["category"].str(), m["score"].number()});
    }
    r.match_explanation = j["match_explanation"].str();
    const std::string process = j["process"].str();
    auto p = parse_step_process(process);
    if (!p) j["process"].fail("unknown process \"" + process + "\"");
    r.process = *p;
    r.thought = thought_from_json(j["thought"]);
    r.queue = actions_from_json(j["queue"]);
    r.obstacle_flag = j["obstacle_flag"].boolean();
    if (auto a = j.get("action")) r.action = action_from_json(*a);
    if (auto b = j.get("selected_box")) r.selected_box = box_from_json(*b);
    r.action_success = j["action_success"].boolean();
    r.action_message = j["action_message"].str();
    r.kb_consulted = ids_from_json(j["kb_consulted"]);
    r.kb_written = ids_from_json(j["kb_written"]);
    r.memory_mode = j["memory_mode"].str();
    r.modality = j["modality"].str();
    JsonView t = j["timings_ms"];
    r.timings = {t["observe"].number(), t["perceive"].number(), t["match"].number(),
                 t["decide"].number(), t["act"].number()};
    if (auto h = j.get("hindrance")) {
      const std::string kind = (*h)["kind"].str();
      Hindrance hd;
      bool known = false;
      for (HindranceKind k :
           {HindranceKind::BlockedMove, HindranceKind::NoProgress, HindranceKind::Oscillation})
        if (kind == hindrance_name(k)) hd.kind = k, known = true;
      if (!known) (*h)["kind"].fail("unknown hindrance \"" + kind + "\"");
      hd.detail = (*h)["detail"].str();
      r.hindrance = hd;
    }
  } catch (const JsonError& e) {
    return e.error();
  }
  return r;
}

}  // namespace cogddn::core
