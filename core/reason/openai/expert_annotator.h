// The knowledge base's Description and Reasoning written by a vision-language model, as the
// paper built its base (Section 3.3): for a step of an A* expert trajectory on which the
// target is detected, the model sees the frame, the target and the expert's action and
// writes D and R (assets/prompts/annotate.txt). `cogddn kb build --annotator openai` uses it.
//
//   auto annotator = ExpertAnnotator::create(config.model_backend);  // once
//   auto a = annotate_expert_step(**annotator, frame, demand, detection_text(target), {action});
//   if (a) { entry.description = a->description; entry.reasoning = a->reasoning; }
//   else   { /* a.error().message(): e.g. the server is down after its retries */ }
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/agent/action.h"
#include "core/common/result.h"
#include "core/env/frame.h"
#include "core/reason/openai/endpoint.h"
#include "core/reason/openai/model_settings.h"
#include "core/reason/openai/prompts.h"
#include "core/reason/thought.h"

namespace cogddn::core {

struct ExpertAnnotation {
  std::string description;          // D
  std::string reasoning;            // R
  std::vector<Exchange> exchanges;  // what was asked and answered (repairs included)
};

class ExpertAnnotator {
 public:
  // Uses the backend's default model (--base-url, --model, --api-key-env), its connection
  // settings, its response cache when cache_dir is set, and its prompts directory.
  static Result<std::unique_ptr<ExpertAnnotator>> create(const ModelBackendSettings& settings);

  // D and R for one expert step: the frame the agent saw, the demand, the target as text
  // (detection_text() of its detection) and the expert's decision. An error when the model
  // gives no usable answer after its retries and one repair (the message says why).
  // Thread-safe (requests to one server are serialised).
  Result<ExpertAnnotation> annotate(const Frame& frame, const std::string& demand,
                                    const std::string& target_text,
                                    const std::vector<Action>& expert_decision);

  const ModelSettings& model() const { return model_; }

 private:
  ExpertAnnotator(ModelSettings model, std::shared_ptr<Endpoint> endpoint,
                  std::shared_ptr<const PromptSet> prompts)
      : model_(std::move(model)), endpoint_(std::move(endpoint)), prompts_(std::move(prompts)) {}

  ModelSettings model_;
  std::shared_ptr<Endpoint> endpoint_;
  std::shared_ptr<const PromptSet> prompts_;
};

// The same as annotator.annotate(...): the entry point `cogddn kb build --annotator openai`
// calls for each annotated step.
Result<ExpertAnnotation> annotate_expert_step(ExpertAnnotator& annotator, const Frame& frame,
                                              const std::string& demand,
                                              const std::string& target_text,
                                              const std::vector<Action>& expert_decision);

}  // namespace cogddn::core
