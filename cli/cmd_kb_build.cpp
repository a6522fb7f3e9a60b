// cogddn kb build: the expert knowledge base from A* trajectories.
#include <unistd.h>

#include <cstdio>
#include <filesystem>

#include "cli/agent_flags.h"
#include "cli/commands.h"
#include "core/common/clock.h"
#include "core/reason/openai/reasoner_factory.h"
#include "sim/expert/expert_kb.h"

namespace cogddn::cli {

namespace {

struct BuildOptions {
  std::string kb = "kb.sqlite";
  int episodes = 100;
  uint64_t seed = 0;
  std::string scenes = "0-199";
  bool hidden_objects = true;
  std::string instructions;
  std::string frames;
  PerceptionFlags perception;  // the expert perceives as the agent will
  bool no_frames = false;
  bool primitives = false;
  std::string annotator = "builtin";
  std::string base_url, model, api_key_env, reasoner_config, model_cache,
      model_fallback;  // "" = not given
};

// The annotator model's settings: --reasoner-config's, then the flags over them; its cache is
// on by default (a build is a batch job, like an evaluation).
std::shared_ptr<core::ExpertAnnotator> make_annotator(const BuildOptions& o,
                                                      core::ModelFallback& fallback) {
  core::ModelBackendSettings s;
  std::string reasoner = "openai";
  if (!o.reasoner_config.empty()) {
    auto j = core::read_json_file(o.reasoner_config);
    if (!j) throw CommandError{"--reasoner-config: " + j.error().message()};
    if (auto st = core::apply_reasoner_config(core::JsonView(*j, ""), reasoner, s); !st)
      throw CommandError{"--reasoner-config: " + st.error().within(o.reasoner_config).message()};
  }
  if (!o.base_url.empty()) s.model.base_url = o.base_url;
  s.model.base_url = core::without_trailing_slashes(s.model.base_url);
  if (!o.model.empty()) s.model.model = o.model;
  if (!o.api_key_env.empty()) s.model.api_key_env = o.api_key_env;
  if (!o.model_cache.empty()) s.cache_dir = o.model_cache == "off" ? "" : o.model_cache;
  if (!o.model_fallback.empty())
    s.fallback =
        o.model_fallback == "fail" ? core::ModelFallback::Fail : core::ModelFallback::Builtin;
  core::use_default_cache(s);
  if (auto ok = core::validate(s, "openai"); !ok) throw CommandError{ok.error().message()};
  auto annotator = core::ExpertAnnotator::create(s);
  if (!annotator) throw CommandError{"--annotator openai: " + annotator.error().message()};
  fallback = s.fallback;
  return std::shared_ptr<core::ExpertAnnotator>(std::move(annotator).value());
}

void build(const BuildOptions& o) {
  const auto started = core::SteadyClock::now();
  sim::ExpertKbSpec spec;
  spec.episodes = o.episodes;
  spec.seed = o.seed;
  const auto [a, b] = parse_seed_range(o.scenes, "--scenes");
  spec.first_scene_seed = a;
  spec.scene_count = b - a + 1;
  spec.hidden_objects = o.hidden_objects;
  spec.instructions = o.instructions;
  spec.perception = perception_from_flags(o.perception, o.hidden_objects);
  if (!o.no_frames) {
    const std::filesystem::path kb(o.kb);
    spec.frames_dir = o.frames.empty()
                          ? (kb.parent_path() / (kb.stem().string() + "_frames")).string()
                          : o.frames;
  }
  if (o.annotator == "openai") spec.annotator = make_annotator(o, spec.annotation_fallback);
  auto store = core::KbStore::open(o.kb);
  if (!store) throw CommandError{store.error().message()};
  sim::RunFactorySpec fspec;
  fspec.mesh_models = !o.primitives;
  auto factory = sim::RunFactory::create(fspec);
  if (!factory) throw CommandError{factory.error().message()};
  const bool tty = isatty(fileno(stderr));
  auto progress = [&](int done, int total) {
    if (tty)
      std::fprintf(stderr, "\r  expert trajectories %d/%d", done, total);
    else if (done % 25 == 0 || done == total)
      std::fprintf(stderr, "  expert trajectories %d/%d\n", done, total);
  };
  auto report = sim::build_expert_kb(spec, **factory, **store, progress);
  if (tty) std::fprintf(stderr, "\n");
  if (!report) throw CommandError{report.error().message()};
  // The whole command's time beside the trajectories' (the store and the renderer factory
  // are opened first).
  std::printf(
      "%d expert trajectories, %d entries written to %s (%d draws rejected as unsolvable), %.1f "
      "s (%.1f s of it the trajectories)%s%s\n",
      report->episodes, report->entries, o.kb.c_str(), report->rejected_draws,
      core::ms_since(started) / 1000, report->wall_s, spec.frames_dir.empty() ? "" : "; frames in ",
      spec.frames_dir.c_str());
  if (spec.annotator)
    std::printf(
        "annotator %s: %d entries written by the model, %d by the builtin annotator after a model "
        "failure%s%s\n",
        spec.annotator->model().model.c_str(), report->model_annotations,
        report->annotation_fallbacks, report->last_annotation_error.empty() ? "" : "; last error: ",
        report->last_annotation_error.c_str());
}

}  // namespace

void add_kb_build_command(CLI::App& kb) {
  auto o = std::make_shared<BuildOptions>();
  CLI::App* b = kb.add_subcommand("build", "Build the expert knowledge base from A* trajectories");
  b->add_option("--kb", o->kb, "Knowledge base file (created when missing; entries are added)");
  b->add_option("--episodes", o->episodes, "Expert trajectories to run")
      ->check(CLI::Range(0, 10000000));
  b->add_option("--seed", o->seed, "Seed of the draws (instructions, houses, start poses)");
  b->add_option("--scenes", o->scenes,
                "Generator seeds of the (seen) houses, FIRST-LAST or gen:FIRST-LAST");
  add_hidden_objects_option(b, o->hidden_objects);
  b->add_option("--instructions", o->instructions,
                "Instructions to draw from (default assets/demands.json:seen)");
  b->add_option("--frames", o->frames,
                "Folder for the entries' frames (default <kb>_frames next to the KB)");
  b->add_flag("--no-frames", o->no_frames,
              "Store no frames (the ShareGPT export is then text-only)");
  add_perception_flags(*b, o->perception);
  b->add_flag("--primitives", o->primitives,
              "Draw objects as primitives (skip the furniture meshes)");
  b->add_option(
       "--annotator", o->annotator,
       "Who writes each entry's Description and Reasoning: builtin (from geometry) or openai (a "
       "vision-language model shown the frame, the target and the expert's action)")
      ->check(CLI::IsMember({"builtin", "openai"}));
  b->add_option("--base-url", o->base_url,
                "The annotator's endpoint up to /v1 (with --annotator openai)");
  b->add_option("--model", o->model, "The annotator's model name");
  b->add_option("--api-key-env", o->api_key_env,
                "The environment variable holding the API key (never the key)");
  b->add_option("--reasoner-config", o->reasoner_config,
                "JSON file of model settings (docs/model_backends.md)");
  b->add_option("--model-cache", o->model_cache,
                "Directory of cached model replies, or off (default: on)");
  b->add_option("--model-fallback", o->model_fallback,
                "When the model fails after its retries: builtin writes that entry's text, or fail "
                "stops the build")
      ->check(CLI::IsMember({"builtin", "fail"}));
  b->callback([o] { build(*o); });
}

}  // namespace cogddn::cli
