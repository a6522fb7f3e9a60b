#include "cli/agent_flags.h"

#include "cli/commands.h"
#include "core/perception/perception_rates.h"
#include "sim/perception_data/detector_check.h"

namespace cogddn::cli {

std::shared_ptr<AgentFlags> add_agent_flags(CLI::App& cmd) {
  auto f = std::make_shared<AgentFlags>();
  cmd.add_option("--agent", f->agent,
                 "cogddn, random (DDN's baseline) or oracle (shortest path, the ceiling)")
      ->check(CLI::IsMember({"cogddn", "random", "oracle"}));
  cmd.add_option(
         "--reasoner", f->reasoner,
         "builtin (default): a geometric reasoner with a learned demand matcher (not a neural "
         "VLM); "
         "openai: an OpenAI-compatible vision-language endpoint (vLLM, llama.cpp, Ollama, hosted)")
      ->check(CLI::IsMember({"builtin", "openai"}));
  cmd.add_option("--base-url", f->base_url,
                 "The endpoint up to /v1, e.g. http://127.0.0.1:8000/v1 (vLLM)");
  cmd.add_option("--model", f->model, "The model name the endpoint serves");
  cmd.add_option("--api-key-env", f->api_key_env,
                 "The environment variable holding the API key (never the key)");
  cmd.add_option(
      "--reasoner-config", f->reasoner_config,
      "JSON file: endpoint settings and a per-role map to mix models (docs/model_backends.md)");
  cmd.add_option(
      "--model-cache", f->model_cache,
      "Directory of cached model replies, or off (default: on for eval, off for run and serve)");
  cmd.add_option("--model-fallback", f->model_fallback,
                 "When a model fails after its retries: builtin answers that step, or fail ends "
                 "the episode")
      ->check(CLI::IsMember({"builtin", "fail"}));
  add_perception_flags(cmd, f->perception);
  cmd.add_option("--memory", f->memory,
                 "short: recent actions only (the paper); map: plus a map of explored space")
      ->check(CLI::IsMember({"short", "map"}));
  cmd.add_option("--kb-use", f->kb_use, "which processes retrieve experiences at decision time")
      ->check(CLI::IsMember({"exploit", "all", "none"}));
  cmd.add_flag("--no-reflection", f->no_reflection, "switch off the analytic process (System II)");
  cmd.add_flag("--exploit-sequences", f->exploit_sequences,
               "exploit emits action sequences (an ablation)");
  cmd.add_option("--stop-min-success", f->stop_min_success,
                 "calibrated stopping: no Done where past stops of the same category, distance "
                 "and score succeeded less often than this (0 = off; docs/knowledge_base.md)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd.add_option("--reach-quantile", f->reach_quantile,
                 "calibrated reach: step closer instead of a Done while the judged distance "
                 "times this quantile of true / judged over past stops is beyond reach and "
                 "the way is open (0 = off; docs/knowledge_base.md)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd.add_flag("--exploration-prior", f->exploration_prior,
               "head for landmarks the knowledge base says the wanted categories were found "
               "with (off by default: it cost SPL on the development split; "
               "docs/knowledge_base.md)");
  cmd.add_option("--holder-min-paid", f->holder_min_paid,
                 "holder lessons: exploring, look around before going closer to a receptacle "
                 "whose past approaches brought something that satisfies the demand into view "
                 "less often than this (0 = off; docs/knowledge_base.md)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd.add_flag("--copy-reflection-across-houses", f->copy_reflection_across_houses,
               "let reflection entries decide in houses other than the one that wrote them "
               "(off by default: such copies cost SPL; docs/knowledge_base.md)");
  cmd.add_option("--matcher", f->matcher, "learned, or oracle (the episode's true categories)")
      ->check(CLI::IsMember({"learned", "oracle"}));
  cmd.add_option(
      "--train-instructions", f->train_instructions,
      "what the matcher learns from (DDN format or demands.json:seen); default: eval's seen "
      "instructions, else assets/demands.json:seen");
  return f;
}

std::shared_ptr<const core::DetectorModel> load_detector_or_throw(const std::string& dir,
                                                                  bool hidden_objects) {
  auto checked = sim::load_checked_detector(dir, hidden_objects);
  if (!checked) throw CommandError{"--detector: " + checked.error().message()};
  for (const std::string& d : checked->differences)
    std::fprintf(stderr, "warning: the detector in %s was trained on other data: %s\n",
                 checked->model->dir.c_str(), d.c_str());
  return checked->model;
}

void add_perception_flags(CLI::App& cmd, PerceptionFlags& flags) {
  cmd.add_option("--perception", flags.perception,
                 "oracle boxes, noisy (DESIGN.md's error model over exact boxes), or learned (the "
                 "detector trained on this simulator's frames, docs/perception.md)")
      ->check(CLI::IsMember({"oracle", "noisy", "learned"}));
  cmd.add_option("--modality", flags.modality,
                 "learned perception reads rgb (the paper's: 3D and free space from the network) "
                 "or rgbd (the network's boxes, 3D and free space from depth); default rgb")
      ->check(CLI::IsMember({"rgb", "rgbd"}));
  cmd.add_option("--detector", flags.detector,
                 "learned perception's model folder (default: the one shipped in assets/)");
  cmd.add_option("--perception-config", flags.perception_config,
                 "JSON file of noisy perception's rates, e.g. {\"miss_persistence\": 0.5}; the "
                 "rest keep their defaults, fitted to the learned detector (docs/perception.md)");
}

core::PerceptionSpec perception_from_flags(const PerceptionFlags& f, bool hidden_objects) {
  core::PerceptionSpec p;
  auto mode = core::parse_perception_mode(f.perception);
  if (!mode) throw CommandError{"--perception: " + mode.error().what};
  p.mode = *mode;
  if (*mode != core::PerceptionSpec::Mode::Learned && (!f.modality.empty() || !f.detector.empty()))
    throw CommandError{"--modality and --detector apply to --perception learned only"};
  if (!f.modality.empty()) p.modality = *core::parse_modality(f.modality);
  p.detector_dir = f.detector;
  if (!f.perception_config.empty()) {
    if (*mode != core::PerceptionSpec::Mode::Noisy)
      throw CommandError{
          "--perception-config sets noisy perception's rates: use --perception noisy"};
    auto spec = core::read_perception_config(f.perception_config, p);
    if (!spec) throw CommandError{"--perception-config: " + spec.error().message()};
    p = std::move(spec).value();
  }
  if (*mode == core::PerceptionSpec::Mode::Learned)
    load_detector_or_throw(f.detector, hidden_objects);
  return p;
}

core::AgentConfig agent_config_from_flags(const AgentFlags& f, bool hidden_objects) {
  core::AgentConfig c;
  c.agent = f.agent;
  if (!f.reasoner_config.empty()) {
    auto j = core::read_json_file(f.reasoner_config);
    if (!j) throw CommandError{"--reasoner-config: " + j.error().message()};
    if (auto st = core::apply_reasoner_config(core::JsonView(*j, ""), c.reasoner, c.model_backend);
        !st)
      throw CommandError{"--reasoner-config: " + st.error().within(f.reasoner_config).message()};
  }
  if (!f.reasoner.empty()) c.reasoner = f.reasoner;
  core::ModelSettings& m = c.model_backend.model;
  if (!f.base_url.empty()) m.base_url = core::without_trailing_slashes(f.base_url);
  if (!f.model.empty()) m.model = f.model;
  if (!f.api_key_env.empty()) m.api_key_env = f.api_key_env;
  if (!f.model_cache.empty())
    c.model_backend.cache_dir = f.model_cache == "off" ? "" : f.model_cache;
  if (!f.model_fallback.empty())
    c.model_backend.fallback =
        f.model_fallback == "fail" ? core::ModelFallback::Fail : core::ModelFallback::Builtin;
  if (f.agent == "cogddn")
    if (auto ok = core::validate(c.model_backend, c.reasoner); !ok)
      throw CommandError{ok.error().message()};
  c.perception = perception_from_flags(f.perception, hidden_objects);
  c.memory = *core::parse_memory_mode(f.memory);
  c.kb_use = *core::parse_kb_use(f.kb_use);
  c.reflection = !f.no_reflection;
  c.exploit_single_action = !f.exploit_sequences;
  c.stop_min_success = f.stop_min_success;
  c.reach_quantile = f.reach_quantile;
  c.exploration_prior = f.exploration_prior;
  c.holder_min_paid = f.holder_min_paid;
  c.copy_reflection_across_houses = f.copy_reflection_across_houses;
  c.oracle_matcher = f.matcher == "oracle";
  c.train_instructions = f.train_instructions;
  return c;
}

}  // namespace cogddn::cli
