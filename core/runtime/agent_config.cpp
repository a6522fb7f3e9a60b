#include "core/runtime/agent_config.h"

#include "core/perception/perception_rates.h"

namespace cogddn::core {

Json agent_config_to_json(const AgentConfig& c) {
  const PerceptionSpec& p = c.perception;
  Json j = {{"agent", c.agent},
            {"reasoner", c.reasoner},
            {"perception", std::string(perception_mode_name(p.mode))},
            {"perception_rates", perception_rates_to_json(p)},
            {"memory", memory_mode_name(c.memory)},
            {"kb_use", std::string(kb_use_name(c.kb_use))},
            {"reflection", c.reflection},
            {"exploit_single_action", c.exploit_single_action},
            {"stop_min_success", c.stop_min_success},
            {"reach_quantile", c.reach_quantile},
            {"exploration_prior", c.exploration_prior},
            {"holder_min_paid", c.holder_min_paid},
            {"copy_reflection_across_houses", c.copy_reflection_across_houses},
            {"matcher", c.oracle_matcher ? "oracle" : "learned"},
            {"train_instructions",
             c.train_instructions.empty() ? "assets/demands.json:seen" : c.train_instructions}};
  if (p.mode == PerceptionSpec::Mode::Learned) {
    j["modality"] = std::string(modality_name(p.modality));
    if (!p.detector_dir.empty()) j["detector"] = p.detector_dir;
  }
  if (any_model_role(c.model_backend, c.reasoner))
    j["model_backend"] = model_backend_to_json(c.model_backend);
  return j;
}

Result<AgentConfig> agent_config_from_json(const JsonView& j) {
  AgentConfig c;
  try {
    if (!j.is_object()) j.fail("expected an object");
    if (auto v = j.get("agent")) {
      c.agent = v->str();
      if (c.agent != "cogddn" && c.agent != "random" && c.agent != "oracle")
        v->fail("unknown agent \"" + c.agent + "\" (cogddn, random or oracle)");
    }
    if (auto v = j.get("reasoner")) {
      c.reasoner = v->str();
      if (c.reasoner != "builtin" && c.reasoner != "openai")
        v->fail("unknown reasoner \"" + c.reasoner + "\" (builtin or openai)");
    }
    if (auto v = j.get("model_backend")) {
      auto b = model_backend_from_json(*v);
      if (!b) return b.error();
      c.model_backend = std::move(b).value();
    }
    if (auto v = j.get("perception")) {
      auto mode = parse_perception_mode(v->str());
      if (!mode) v->fail(mode.error().what);
      c.perception.mode = *mode;
    }
    if (auto v = j.get("modality")) {
      auto m = parse_modality(v->str());
      if (!m) v->fail(m.error().what);
      c.perception.modality = *m;
    }
    if (auto v = j.get("detector")) c.perception.detector_dir = v->str();
    if (auto r = j.get("perception_rates")) {
      auto rates = perception_rates_from_json(*r, c.perception);
      if (!rates) return rates.error();
      c.perception = std::move(rates).value();
    }
    if (auto v = j.get("memory")) {
      auto m = parse_memory_mode(v->str());
      if (!m) v->fail("unknown memory \"" + v->str() + "\" (short or map)");
      c.memory = *m;
    }
    if (auto v = j.get("kb_use")) {
      auto u = parse_kb_use(v->str());
      if (!u) v->fail("unknown kb_use \"" + v->str() + "\" (exploit, all or none)");
      c.kb_use = *u;
    }
    if (auto v = j.get("reflection")) c.reflection = v->boolean();
    if (auto v = j.get("exploit_single_action")) c.exploit_single_action = v->boolean();
    if (auto v = j.get("stop_min_success")) c.stop_min_success = v->number_in(0, 1);
    if (auto v = j.get("reach_quantile")) c.reach_quantile = v->number_in(0, 1);
    if (auto v = j.get("exploration_prior")) c.exploration_prior = v->boolean();
    if (auto v = j.get("holder_min_paid")) c.holder_min_paid = v->number_in(0, 1);
    if (auto v = j.get("copy_reflection_across_houses"))
      c.copy_reflection_across_houses = v->boolean();
    if (auto v = j.get("matcher")) {
      const std::string m = v->str();
      if (m != "learned" && m != "oracle")
        v->fail("unknown matcher \"" + m + "\" (learned or oracle)");
      c.oracle_matcher = m == "oracle";
    }
    if (auto v = j.get("train_instructions")) {
      c.train_instructions = v->str();
      if (c.train_instructions == "assets/demands.json:seen") c.train_instructions.clear();
    }
  } catch (const JsonError& e) {
    return e.error();
  }
  return c;
}

}  // namespace cogddn::core
