// Where an evaluation stands (sim::Evaluation, or a merge of its shards) as enums; their
// names are what summaries, progress lines and the HTTP API show, so they never change.
#pragma once

namespace cogddn::sim {

// Partial only for a merge of shards that lacks some episodes' results.
enum class EvalState { Running, Finished, Cancelled, Failed, Partial };
// What a running evaluation is doing; None once it is over.
enum class EvalPhase { Preparing, Sampling, Running, Merging, None };

// "running", "finished", "cancelled", "failed" or "partial".
inline const char* eval_state_name(EvalState s) {
  switch (s) {
    case EvalState::Running:
      return "running";
    case EvalState::Finished:
      return "finished";
    case EvalState::Cancelled:
      return "cancelled";
    case EvalState::Failed:
      return "failed";
    case EvalState::Partial:
      return "partial";
  }
  return "?";
}

// "preparing", "sampling", "running", "merging", or "" for None.
inline const char* eval_phase_name(EvalPhase p) {
  switch (p) {
    case EvalPhase::Preparing:
      return "preparing";
    case EvalPhase::Sampling:
      return "sampling";
    case EvalPhase::Running:
      return "running";
    case EvalPhase::Merging:
      return "merging";
    case EvalPhase::None:
      return "";
  }
  return "?";
}

}  // namespace cogddn::sim
