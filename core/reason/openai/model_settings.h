// How the model backend is configured: which reasoner answers each role (builtin or an
// OpenAI-compatible endpoint), the endpoint's URL, model and key variable, sampling, image
// size, timeouts, retries, the fallback and the response cache. One value, read from the
// command line, a --reasoner-config file or the HTTP API, and written into every result's
// provenance (never the key itself: only the name of the variable that holds it).
//
// JSON (every field optional; "roles" overrides the defaults for one role):
//   {"base_url": "http://127.0.0.1:8000/v1", "model": "Qwen/Qwen2-VL-7B-Instruct",
//    "api_key_env": "", "temperature": 0, "max_tokens": 768, "image_px": 0,
//    "prompt_style": "template", "connect_timeout_s": 10, "read_timeout_s": 180,
//    "write_timeout_s": 30, "max_retries": 4, "backoff_initial_ms": 1000,
//    "backoff_max_ms": 30000, "fallback": "builtin", "cache_dir": "model_cache",
//    "prompts_dir": "", "roles": {"exploit": {"reasoner": "openai", "model": "..."}}}
#pragma once

#include <array>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/json_view.h"
#include "core/common/result.h"

namespace cogddn::core {

// The four roles of the paper's reasoning, in the order traces list them.
inline constexpr std::array<std::string_view, 4> kReasonerRoles = {"match", "explore", "exploit",
                                                                   "reflect"};
bool is_reasoner_role(std::string_view role);

// What the agent does when a role's model fails after its retry budget.
enum class ModelFallback {
  Builtin,  // the builtin reasoner answers that step; the trace marks it (fallback, error)
  Fail,     // the step fails and the episode ends with an agent failure
};
std::string_view model_fallback_name(ModelFallback f);

// How a prompt is put to the model and its answer read.
enum class PromptStyle {
  Template,  // assets/prompts/<role>.txt, answer as JSON by schema (any instruction model)
  ShareGpt,  // the user turn of `cogddn kb export --format sharegpt`, answer in its
             // "Description: / Reasoning: / Decision:" lines (a model fine-tuned on the export)
};
std::string_view prompt_style_name(PromptStyle s);

// One model as a role uses it.
struct ModelSettings {
  std::string base_url = "http://127.0.0.1:8000/v1";  // up to and including /v1
  std::string model;                                  // the server's model name
  std::string api_key_env;  // the environment variable holding the key; "" = send none
  double temperature = 0.0;
  int max_tokens = 768;
  int image_px = 0;  // the longer side of the image sent, pixels; 0 = the frame as rendered
  PromptStyle prompt_style = PromptStyle::Template;
};

// The fields a role may set differently from the defaults.
struct RoleOverride {
  std::optional<std::string> reasoner;  // "builtin" or "openai"
  std::optional<std::string> base_url, model, api_key_env;
  std::optional<double> temperature;
  std::optional<int> max_tokens, image_px;
  std::optional<PromptStyle> prompt_style;
};

// Network behaviour shared by every role.
struct ConnectionSettings {
  // cpp-httplib's own read timeout is 5 s, far too short for a model: these are always set.
  double connect_timeout_s = 10;
  double read_timeout_s = 180;  // the longest silence while the server generates
  double write_timeout_s = 30;
  int max_retries = 4;  // further attempts after a 429, 500, 502, 503, 504 or a timeout
  double backoff_initial_ms = 1000;  // doubled per retry, unless the server sends Retry-After
  double backoff_max_ms = 30000;     // no single wait is longer, Retry-After included
  // After a refused connection the endpoint is not asked again for this long (the circuit
  // is open), then once; each further refusal doubles it, up to ten times as long.
  double circuit_open_s = 30;
};

struct ModelBackendSettings {
  ModelSettings model;                        // every role's model unless overridden
  std::map<std::string, RoleOverride> roles;  // keyed by role name
  ConnectionSettings connection;
  ModelFallback fallback = ModelFallback::Builtin;
  // The response cache: nullopt = the command's default (on for eval, off for run and
  // serve), "" = off, else the directory of cached replies.
  std::optional<std::string> cache_dir;
  std::string prompts_dir;  // "" = assets/prompts
};

// What one role resolves to.
struct RoleChoice {
  std::string reasoner;  // "builtin" or "openai"
  ModelSettings model;
};

// The reasoner and model of `role`: its override over the defaults; `default_reasoner` is
// the agent's --reasoner.
RoleChoice resolve_role(const ModelBackendSettings& s, std::string_view default_reasoner,
                        std::string_view role);
// True when some role resolves to an OpenAI-compatible model.
bool any_model_role(const ModelBackendSettings& s, std::string_view default_reasoner);

// Checks ranges and names; the error names the field ("roles.exploit.temperature").
Status validate(const ModelBackendSettings& s, std::string_view default_reasoner);

Json model_backend_to_json(const ModelBackendSettings& s);
// Reads the fields present over `base`; errors name the JSON path and list what is allowed.
Result<ModelBackendSettings> model_backend_from_json(const JsonView& j,
                                                     ModelBackendSettings base = {});
// A --reasoner-config file's content: the backend fields plus an optional "reasoner" (the
// default for every role), applied over the given values.
Status apply_reasoner_config(const JsonView& j, std::string& reasoner,
                             ModelBackendSettings& backend);

// The JSON names only the server's operator may set, never an HTTP client (the endpoint,
// its key variable, the folders a backend reads or writes): at the top level, in a role.
const std::vector<std::string>& operator_only_settings();
const std::vector<std::string>& operator_only_role_settings();

// `url` without its trailing slashes, as base_url is kept ("http://host/v1/" -> ".../v1").
std::string without_trailing_slashes(std::string url);

}  // namespace cogddn::core
