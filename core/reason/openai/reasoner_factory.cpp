#include "core/reason/openai/reasoner_factory.h"

#include <cstdlib>
#include <map>

#include "core/reason/openai/endpoint.h"
#include "core/reason/openai/openai_reasoner.h"
#include "core/reason/openai/prompts.h"
#include "core/reason/openai/response_cache.h"
#include "core/reason/openai/role_router.h"

namespace cogddn::core {

Result<ModelBackendShared> open_model_backend(const ModelBackendSettings& s) {
  auto prompts = shared_prompt_set(s.prompts_dir);
  if (!prompts) return prompts.error();
  std::shared_ptr<ResponseCache> cache;
  if (s.cache_dir && !s.cache_dir->empty()) {
    auto c = shared_response_cache(*s.cache_dir);
    if (!c) return c.error();
    cache = *c;
  }
  return ModelBackendShared{*prompts, cache, s.connection};
}

Result<std::shared_ptr<Endpoint>> make_endpoint(const ModelSettings& model,
                                                const ModelBackendShared& shared) {
  return Endpoint::create({model.base_url, model.api_key_env, shared.connection, shared.cache});
}

Result<std::shared_ptr<Reasoner>> make_reasoner(const std::string& default_reasoner,
                                                const ModelBackendSettings& s,
                                                std::shared_ptr<Reasoner> builtin) {
  if (auto ok = validate(s, default_reasoner); !ok) return ok.error();
  if (!any_model_role(s, default_reasoner)) {
    if (!builtin) return Error{"reasoner", "no builtin reasoner to answer the builtin roles"};
    return builtin;
  }
  if (!builtin && s.fallback == ModelFallback::Builtin)
    return Error{"fallback", "the builtin fallback needs the builtin reasoner"};
  auto shared = open_model_backend(s);
  if (!shared) return shared.error();
  std::map<std::string, std::shared_ptr<Endpoint>> endpoints;  // by URL and key variable
  std::map<std::string, std::shared_ptr<Reasoner>> by_role;
  for (std::string_view role : kReasonerRoles) {
    const RoleChoice c = resolve_role(s, default_reasoner, role);
    if (c.reasoner != "openai") {
      if (!builtin) return Error{"roles." + std::string(role), "no builtin reasoner for this role"};
      by_role[std::string(role)] = builtin;
      continue;
    }
    const std::string key = c.model.base_url + "\n" + c.model.api_key_env;
    std::shared_ptr<Endpoint>& endpoint = endpoints[key];
    if (!endpoint) {
      auto e = make_endpoint(c.model, *shared);
      if (!e)
        return e.error().within(s.roles.count(std::string(role)) ? "roles." + std::string(role)
                                                                 : "");
      endpoint = *e;
    }
    by_role[std::string(role)] =
        std::make_shared<OpenAiReasoner>(c.model, endpoint, shared->prompts, s.fallback, builtin);
  }
  auto router = std::make_shared<RoleRouter>(
      RoleRoutes{by_role["match"], by_role["explore"], by_role["exploit"], by_role["reflect"]});
  return std::shared_ptr<Reasoner>(router);
}

std::string default_model_cache_dir() {
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg)
    return std::string(xdg) + "/cogddn/model_replies";
  if (const char* home = std::getenv("HOME"); home && *home)
    return std::string(home) + "/.cache/cogddn/model_replies";
  return "model_replies";
}

void use_default_cache(ModelBackendSettings& settings, const std::string& dir) {
  if (!settings.cache_dir) settings.cache_dir = dir;
}

}  // namespace cogddn::core
