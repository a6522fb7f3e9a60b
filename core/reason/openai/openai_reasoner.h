// The reasoner behind an OpenAI-compatible vision-language endpoint: each role renders its
// prompt template (demand, detections with 3D positions, free floor, memory, obstacle flag,
// retrieved experiences as worked examples), sends the egocentric frame with it, asks for
// the role's JSON schema and checks the answer (model_chat.h). When the model cannot give a
// usable answer after its retries, the configured fallback decides: the builtin reasoner
// answers that step (its exchanges marked fallback, with the error), or the step fails
// (Thought::failed / MatchOutput::failed) and the episode ends with an agent failure.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/catalog/category_table.h"
#include "core/reason/openai/endpoint.h"
#include "core/reason/openai/model_settings.h"
#include "core/reason/openai/prompts.h"
#include "core/reason/openai/request_builder.h"
#include "core/reason/openai/role_contract.h"
#include "core/reason/reasoner.h"

namespace cogddn::core {

class OpenAiReasoner : public Reasoner {
 public:
  // `builtin` answers when the model fails and `fallback` is Builtin; it may be null with
  // ModelFallback::Fail (std::invalid_argument otherwise: a wiring error).
  OpenAiReasoner(ModelSettings model, std::shared_ptr<Endpoint> endpoint,
                 std::shared_ptr<const PromptSet> prompts, ModelFallback fallback,
                 std::shared_ptr<Reasoner> builtin,
                 const CategoryTable& table = CategoryTable::builtin());

  // "openai:<model>"
  std::string name() const override { return "openai:" + model_.model; }
  MatchOutput match(const MatchInput& in) override;
  Thought explore(const ExploreInput& in) override;
  Thought exploit(const ExploitInput& in) override;
  Thought reflect(const ReflectInput& in) override;

  const ModelSettings& model() const { return model_; }

 private:
  // A thought role's common path: ask, then convert, fall back or fail.
  template <class Fallback>
  Thought think(const char* role, std::vector<ChatTurn> turns, const ThoughtContract& contract,
                const std::vector<Detection>& dets, const std::optional<PixelBox>& default_box,
                Fallback&& fallback);
  std::shared_ptr<const Image> image_of(const Observation& obs) const;

  ModelSettings model_;
  std::shared_ptr<Endpoint> endpoint_;
  std::shared_ptr<const PromptSet> prompts_;
  ModelFallback fallback_;
  std::shared_ptr<Reasoner> builtin_;
  const CategoryTable* table_;
  // P and T of the last answered demand: reused while nothing is in view (no call needed).
  std::string last_demand_;
  std::optional<MatchOutput> last_match_;
};

}  // namespace cogddn::core
