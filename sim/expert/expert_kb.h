// The expert knowledge base (the paper's 72K-trajectory base, at the size you ask for): a
// random instruction and target in a house of the seen scenes, the A* expert's shortest
// executable plan, and at each step where perception detects the target, an entry
// (situation -> the expert's action, with Description and Reasoning).
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "core/kb/store.h"
#include "core/perception/perception_spec.h"
#include "core/reason/openai/expert_annotator.h"
#include "sim/env/run_factory.h"

namespace cogddn::sim {

struct ExpertKbSpec {
  int episodes = 100;
  uint64_t seed = 0;
  uint64_t first_scene_seed = 0;  // houses gen:first .. first + scene_count - 1
  uint64_t scene_count = 200;
  bool hidden_objects = true;  // false: the ":nohidden" houses
  std::string instructions;  // DDN-format file or demands.json:part; "" = assets/demands.json:seen
  std::string frames_dir;    // PNGs of the entries' frames; "" = none
  core::PerceptionSpec perception;  // the same perception the agent will have (noisy by default)
  int max_steps = core::kDefaultMaxSteps;
  // Writes each entry's Description and Reasoning from its frame (`kb build --annotator
  // openai`); null = the builtin annotator. A step the model cannot annotate after its
  // retries gets the builtin text when `annotation_fallback` is Builtin (counted in the
  // report), else the build stops with the model's error.
  std::shared_ptr<core::ExpertAnnotator> annotator;
  core::ModelFallback annotation_fallback = core::ModelFallback::Builtin;
};

struct ExpertKbReport {
  int episodes = 0;                   // expert trajectories executed
  int entries = 0;                    // written to the store
  int rejected_draws = 0;             // draws with no reachable, visible goal
  int model_annotations = 0;          // entries whose D and R the annotator model wrote
  int annotation_fallbacks = 0;       // entries that got the builtin text because the model failed
  std::string last_annotation_error;  // why the last fallback happened ("" without one)
  double wall_s = 0;
};

// Called after each trajectory with (done, total).
using ExpertProgress = std::function<void(int, int)>;

core::Result<ExpertKbReport> build_expert_kb(const ExpertKbSpec& spec, RunFactory& factory,
                                             core::KbStore& store,
                                             const ExpertProgress& progress = nullptr);

}  // namespace cogddn::sim
