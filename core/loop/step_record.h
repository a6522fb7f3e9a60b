// StepRecord: everything one step of a run produced, written once and never edited.
// Record n describes observation n (step 0 is the first observation after reset), the
// decision taken on it and the action that led to observation n + 1. Replay and scrubbing
// read records only; they never call a reasoner again.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/agent/action.h"
#include "core/agent/pose.h"
#include "core/common/json_view.h"
#include "core/env/frame.h"
#include "core/perception/detection.h"
#include "core/reason/reasoner.h"
#include "core/reason/thought.h"

namespace cogddn::core {

// Which part of the agent produced the step's action.
enum class StepProcess {
  Explore,        // System I explore: a new plan was made
  ExploreQueued,  // System I explore: the next action of the queued plan S_q
  Exploit,        // System I exploit: computed (or by the model)
  ExploitKb,      // System I exploit decided by a retrieved knowledge-base experience
  ExploitQueued,  // the rest of an exploit sequence (only in the sequence ablation)
  Reflect,        // System II: the analytic process after a hindrance
  ReflectQueued,  // the rest of a corrected sequence S_n
  Manual,         // a person chose the action
  Baseline,       // a baseline agent (random, oracle)
  None,           // no action (the episode had already ended)
};
const char* step_process_name(StepProcess p);
std::optional<StepProcess> parse_step_process(std::string_view name);

struct StepTimings {
  double observe_ms = 0;   // render
  double perceive_ms = 0;  // detections + free space
  double match_ms = 0;
  double decide_ms = 0;  // the reasoner (and the knowledge base)
  double act_ms = 0;     // the environment's step
};

struct StepRecord {
  int step = 0;
  Pose pose;  // at observation `step`
  bool last_action_success = true;
  std::shared_ptr<const Frame> frame;  // not serialised into the trace; frames go to PNGs
  std::vector<InstanceLabel> labels;   // the frame's ids (for overlays)

  std::vector<Detection> detections;    // O_a
  std::vector<std::string> attributes;  // P
  std::vector<std::string> candidates;  // T (top few)
  std::vector<Match> matched;           // O_m
  std::string match_explanation;

  StepProcess process = StepProcess::None;
  Thought thought;                       // D, R, S and the exchanges of the role that ran
  std::vector<Action> queue;             // S_q after this step (what remains of the plan)
  bool obstacle_flag = false;            // X as the step saw it
  std::optional<Hindrance> hindrance;    // set on Reflect steps
  std::optional<Action> action;          // executed; nullopt when the episode had ended
  std::optional<PixelBox> selected_box;  // with Done
  bool action_success = true;
  std::string action_message;

  std::vector<int64_t> kb_consulted;  // retrieved entries shown to / used by the reasoner
  std::vector<int64_t> kb_written;    // entries this step wrote (negative: pending merge)
  std::string memory_mode;            // "short" or "map"
  std::string modality;               // what the agent used: "RGB-D + detections"
  StepTimings timings;
};

// The record of observation `obs` before anything is decided on it.
StepRecord record_of(const Observation& obs);

Json step_record_to_json(const StepRecord& r);
// Reads a record back from a trace line (frame and labels are not in the trace).
Result<StepRecord> step_record_from_json(const JsonView& j);

Json detection_to_json(const Detection& d);
Json thought_to_json(const Thought& t);
Json pose_to_json(const Pose& p);
Result<Pose> pose_from_json(const JsonView& j);

}  // namespace cogddn::core
