#include "core/reason/openai/role_router.h"

#include <stdexcept>

namespace cogddn::core {

RoleRouter::RoleRouter(RoleRoutes routes) : routes_(std::move(routes)) {
  if (!routes_.match || !routes_.explore || !routes_.exploit || !routes_.reflect)
    throw std::invalid_argument("RoleRouter: every role needs a reasoner");
}

std::string RoleRouter::name() const {
  const std::string m = routes_.match->name(), e = routes_.explore->name();
  const std::string x = routes_.exploit->name(), r = routes_.reflect->name();
  if (m == e && e == x && x == r) return m;
  return "match=" + m + " explore=" + e + " exploit=" + x + " reflect=" + r;
}

}  // namespace cogddn::core
