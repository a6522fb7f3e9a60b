#include "sim/expert/expert_kb.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <set>

#include "core/common/clock.h"
#include "core/common/rng.h"
#include "core/kb/context_prior.h"
#include "core/kb/stop_calibration.h"
#include "core/loop/situation_builder.h"
#include "core/match/instruction_set.h"
#include "core/perception/perception.h"
#include "core/reason/builtin/expert_annotator.h"
#include "core/reason/openai/prompt_inputs.h"
#include "core/session/run_writer.h"
#include "sim/eval/generator_check.h"
#include "sim/house/house_ref.h"
#include "sim/nav/start_poses.h"

namespace cogddn::sim {

namespace {

// The instructions whose categories occur in the house, for the draw.
std::vector<const core::Instruction*> instructions_present(const core::InstructionSet& set,
                                                           const std::set<std::string>& present) {
  std::vector<const core::Instruction*> out;
  for (const core::Instruction& i : set.items())
    for (const std::string& c : i.categories)
      if (present.count(c)) {
        out.push_back(&i);
        break;
      }
  return out;
}

}  // namespace

core::Result<ExpertKbReport> build_expert_kb(const ExpertKbSpec& spec, RunFactory& factory,
                                             core::KbStore& store, const ExpertProgress& progress) {
  const auto t0 = core::SteadyClock::now();
  const core::CategoryTable& table = core::CategoryTable::builtin();
  auto set = spec.instructions.empty() ? core::InstructionSet::builtin_seen(table)
                                       : core::InstructionSet::load(spec.instructions, table);
  if (!set) return set.error();
  if (spec.episodes < 0) return core::Error{"episodes", "must not be negative"};
  if (spec.scene_count == 0) return core::Error{"scenes", "need at least one house"};
  if (auto ok = core::validate(spec.perception); !ok) return ok.error();
  if (!spec.frames_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(spec.frames_dir, ec);
    if (ec) return core::Error{spec.frames_dir, "cannot create directory: " + ec.message()};
  }
  // One base, one generator version: entries from other houses would not mean the same.
  const int version = spec.hidden_objects ? kGeneratorVersion : 1;
  if (auto ok = check_kb_houses(store, version); !ok) return ok.error();
  if (auto ok = record_kb_scenes(store, version, spec.first_scene_seed,
                                 spec.first_scene_seed + spec.scene_count - 1);
      !ok)
    return ok.error();
  std::vector<std::string> all_categories;
  for (const core::Category& c : table.all()) all_categories.push_back(c.name);
  const core::Perception perception(spec.perception, table);

  ExpertKbReport report;
  core::Rng rng(core::derive_seed(spec.seed, core::hash_string("expert-kb")));
  int draws = 0;
  while (report.episodes < spec.episodes) {
    if (++draws > spec.episodes * 20 + 100)
      return core::Error{"kb build",
                         "too many unsolvable draws; check the scenes and instructions"};
    const std::string house_ref = with_hidden_objects(
        "gen:" + std::to_string(spec.first_scene_seed + rng.below(spec.scene_count)),
        spec.hidden_objects);
    auto world = factory.world(house_ref);
    if (!world) return world.error();
    std::set<std::string> present;
    for (const core::GoalObject& g : world->oracle->objects_of(all_categories))
      present.insert(g.category);
    const auto candidates = instructions_present(*set, present);
    if (candidates.empty()) {
      ++report.rejected_draws;
      continue;
    }
    const core::Instruction& instruction = *candidates[rng.below(candidates.size())];
    auto starts = sample_start_poses(*world->occupancy, rng.next_u64(), 1);
    if (!starts || starts->empty()) {
      ++report.rejected_draws;
      continue;
    }
    const core::Pose start = starts->front();
    const LatticePlan plan = world->oracle->expert_lattice_plan(start, instruction.categories);
    if (!plan.reached || int(plan.actions.size()) + 1 > spec.max_steps) {
      ++report.rejected_draws;
      continue;
    }

    RenderSetup setup{factory.meshes(), factory.spec().camera,
                      OsMesaSpec{factory.spec().single_threaded_gl}};
    auto env = make_environment(*world, setup);
    if (!env) return env.error();
    (*env)->reset(start);
    const std::string episode_id = "expert/" + std::to_string(report.episodes);
    std::vector<core::KbEntry> entries;
    std::vector<core::Action> actions = plan.actions;
    actions.push_back(core::Action::Done);
    bool obstacle = false;
    for (size_t step = 0; step < actions.size(); ++step) {
      const core::Observation obs = (*env)->observe();
      const core::Action a = actions[step];
      const core::Percept percept =
          perception.perceive(obs, core::derive_seed(spec.seed ^ uint64_t(report.episodes), step),
                              spec.seed ^ uint64_t(report.episodes));
      const std::vector<core::Detection>& dets = percept.detections;
      // the nearest detection of a goal category is the target the expert heads for
      const core::Detection* target = nullptr;
      for (const core::Detection& d : dets)
        if (std::find(instruction.categories.begin(), instruction.categories.end(), d.category) !=
                instruction.categories.end() &&
            (!target || d.distance_m < target->distance_m))
          target = &d;
      if (target && obs.frame) {
        // What the agent will compare against: the network's free floor for learned rgb.
        const core::FreeSpaceProfile fs =
            percept.free_space
                ? *percept.free_space
                : core::free_space_profile(*obs.frame, obs.pose.horizon_deg, obs.camera_height_m);
        const core::TargetEstimate t = core::target_from_detection(*target, obs.camera_height_m);
        const core::Annotation note = core::annotate_expert_step(t, fs, a);
        core::KbEntry e;
        e.source = core::KbSource::Expert;
        e.demand = instruction.text;
        e.situation = core::make_situation(core::KbProcess::Exploit, fs, obs.pose, t, obstacle,
                                           core::perception_input_name(spec.perception));
        e.target_position_m = target->box3d.center;
        e.description = note.description;
        e.reasoning = note.reasoning;
        if (spec.annotator) {
          auto written = core::annotate_expert_step(*spec.annotator, *obs.frame, instruction.text,
                                                    core::detection_text(*target), {a});
          if (written) {
            e.description = written->description;
            e.reasoning = written->reasoning;
            ++report.model_annotations;
          } else if (spec.annotation_fallback == core::ModelFallback::Builtin) {
            ++report.annotation_fallbacks;
            report.last_annotation_error = written.error().message();
          } else {
            return written.error().within(episode_id + " step " + std::to_string(step));
          }
        }
        e.decision = {a};
        if (a == core::Action::Done) e.done_box = target->box;
        e.tags = {"expert", target->category};
        if (a == core::Action::Done) {
          // The expert's stop succeeds by construction: evidence for calibrated stopping and,
          // with what else was in view, for the exploration prior.
          for (const std::string& tag :
               {std::string(core::kStopTag), std::string(core::kStopSucceededTag),
                core::stop_score_tag(target->score)})
            e.tags.push_back(tag);
          for (const std::string& c : core::context_categories(dets, target->category))
            e.tags.push_back(core::context_tag(c));
        }
        e.episode_id = episode_id;
        e.step = int(step);
        if (!spec.frames_dir.empty()) {
          char name[64];
          std::snprintf(name, sizeof name, "expert_%06d_%03zu.png", report.episodes, step);
          const std::string path = spec.frames_dir + "/" + name;
          if (auto st = core::write_png(core::frame_rgb(*obs.frame), path); !st) return st.error();
          e.frame_path = std::filesystem::absolute(path).string();
        }
        entries.push_back(std::move(e));
      }
      if (a == core::Action::Done) break;
      const core::ActResult r = (*env)->act(a);
      obstacle = a == core::Action::MoveAhead && !r.success;
    }
    if (!entries.empty()) {
      auto ids = store.insert_batch(entries);
      if (!ids) return core::Error{store.path(), ids.error().message()};
      report.entries += int(entries.size());
    }
    ++report.episodes;
    if (progress) progress(report.episodes, spec.episodes);
  }
  report.wall_s = core::ms_since(t0) / 1000;
  return report;
}

}  // namespace cogddn::sim
