// Builds the reasoner an agent configuration asks for: the builtin reasoner, one
// OpenAI-compatible endpoint for every role, or a RoleRouter mixing them per role. Endpoints
// with the same URL and key variable are shared; the prompt templates and the response
// cache are opened once per process.
#pragma once

#include <memory>
#include <string>

#include "core/common/result.h"
#include "core/reason/openai/endpoint.h"
#include "core/reason/openai/model_settings.h"
#include "core/reason/openai/prompts.h"
#include "core/reason/openai/response_cache.h"
#include "core/reason/reasoner.h"

namespace cogddn::core {

// What every model of one backend shares: the prompt templates, the response cache (null
// when off) and the connection settings. The reasoners and the expert annotator start here.
struct ModelBackendShared {
  std::shared_ptr<const PromptSet> prompts;
  std::shared_ptr<ResponseCache> cache;
  ConnectionSettings connection;
};

// Opens the backend's prompt templates, then its cache when cache_dir is set and not "" (both
// once per process). Errors: unreadable templates, a cache directory that cannot be created.
Result<ModelBackendShared> open_model_backend(const ModelBackendSettings& settings);
// An endpoint at `model`'s URL with its key variable, the shared connection and cache; the
// errors are Endpoint::create's.
Result<std::shared_ptr<Endpoint>> make_endpoint(const ModelSettings& model,
                                                const ModelBackendShared& shared);

// `default_reasoner` is --reasoner ("builtin" or "openai"); `builtin` answers the builtin
// roles and the fallback. Errors: a bad setting, an unset key variable (named, never its
// value), unreadable prompt templates, a cache directory that cannot be created.
Result<std::shared_ptr<Reasoner>> make_reasoner(const std::string& default_reasoner,
                                                const ModelBackendSettings& settings,
                                                std::shared_ptr<Reasoner> builtin);

// Where evaluations keep model replies unless told otherwise: $XDG_CACHE_HOME/cogddn/
// model_replies, else ~/.cache/cogddn/model_replies, else ./model_replies.
std::string default_model_cache_dir();
// Turns the response cache on at `dir` unless the settings already decide (cache_dir set,
// "" meaning off): what `eval` calls, so evaluations cache by default and runs do not.
void use_default_cache(ModelBackendSettings& settings,
                       const std::string& dir = default_model_cache_dir());

}  // namespace cogddn::core
