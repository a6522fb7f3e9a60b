// A reasoner that sends each role to its own reasoner, so roles can be mixed as in the
// paper (GPT-4 for explore and reflect, a fine-tuned Qwen2-VL for match and exploit) or
// left to the builtin reasoner.
#pragma once

#include <memory>
#include <string>

#include "core/reason/reasoner.h"

namespace cogddn::core {

struct RoleRoutes {
  std::shared_ptr<Reasoner> match, explore, exploit, reflect;
};

class RoleRouter : public Reasoner {
 public:
  // Every route must be set (std::invalid_argument otherwise: a wiring error).
  explicit RoleRouter(RoleRoutes routes);

  // One name when every role has the same reasoner, else
  // "match=builtin explore=openai:gpt-4o exploit=... reflect=...".
  std::string name() const override;
  MatchOutput match(const MatchInput& in) override { return routes_.match->match(in); }
  Thought explore(const ExploreInput& in) override { return routes_.explore->explore(in); }
  Thought exploit(const ExploitInput& in) override { return routes_.exploit->exploit(in); }
  Thought reflect(const ReflectInput& in) override { return routes_.reflect->reflect(in); }

  const RoleRoutes& routes() const { return routes_; }

 private:
  RoleRoutes routes_;
};

}  // namespace cogddn::core
