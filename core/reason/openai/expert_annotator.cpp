#include "core/reason/openai/expert_annotator.h"

#include "core/kb/entry.h"
#include "core/reason/openai/model_chat.h"
#include "core/reason/openai/reasoner_factory.h"
#include "core/reason/openai/reply_parser.h"
#include "core/reason/openai/request_builder.h"
#include "core/reason/openai/response_cache.h"
#include "core/reason/openai/role_contract.h"

namespace cogddn::core {

Result<std::unique_ptr<ExpertAnnotator>> ExpertAnnotator::create(const ModelBackendSettings& s) {
  if (s.model.model.empty())
    return Error{"model",
                 "the annotator needs a model (--model NAME or \"model\" in --reasoner-config)"};
  auto shared = open_model_backend(s);
  if (!shared) return shared.error();
  auto endpoint = make_endpoint(s.model, *shared);
  if (!endpoint) return endpoint.error();
  return std::unique_ptr<ExpertAnnotator>(new ExpertAnnotator(s.model, *endpoint, shared->prompts));
}

Result<ExpertAnnotation> ExpertAnnotator::annotate(const Frame& frame, const std::string& demand,
                                                   const std::string& target_text,
                                                   const std::vector<Action>& expert_decision) {
  if (frame.rgb.size() != frame.pixel_count() * 3 || frame.pixel_count() == 0)
    return Error{"frame", "has no RGB image to show the model"};
  if (expert_decision.empty()) return Error{"expert_decision", "is empty"};
  const PromptTemplate& t = prompts_->get("annotate");
  const PromptValues values = {{"demand", demand},
                               {"target", target_text},
                               {"expert_decision", decision_text(expert_decision)}};
  std::optional<ParsedAnnotation> parsed;
  ModelQuestion q;
  q.role = "annotate";
  q.turns = {{"system", render_prompt(t.system, values), nullptr},
             {"user", render_prompt(t.user, values),
              std::make_shared<const Image>(prompt_image(frame, model_.image_px))}};
  q.schema = annotation_schema();
  q.check = [&](const std::string& reply) -> Status {
    auto p = parse_annotation_reply(reply);
    if (!p) return p.error();
    parsed = std::move(p).value();
    return Ok{};
  };
  ModelAnswer a = ask_model(*endpoint_, model_, *prompts_, q);
  if (!a.ok || !parsed) return Error{"annotator " + model_.model, a.error};
  return ExpertAnnotation{parsed->description, parsed->reasoning, std::move(a.exchanges)};
}

Result<ExpertAnnotation> annotate_expert_step(ExpertAnnotator& annotator, const Frame& frame,
                                              const std::string& demand,
                                              const std::string& target_text,
                                              const std::vector<Action>& expert_decision) {
  return annotator.annotate(frame, demand, target_text, expert_decision);
}

}  // namespace cogddn::core
