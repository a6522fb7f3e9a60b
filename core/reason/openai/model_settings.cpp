#include "core/reason/openai/model_settings.h"

#include <algorithm>

namespace cogddn::core {

namespace {

bool known_reasoner(std::string_view r) {
  return r == "builtin" || r == "openai";
}

std::optional<PromptStyle> parse_prompt_style(std::string_view s) {
  if (s == "template") return PromptStyle::Template;
  if (s == "sharegpt") return PromptStyle::ShareGpt;
  return std::nullopt;
}

std::string reasoner_of(const JsonView& v) {
  const std::string r = v.str();
  if (!known_reasoner(r)) v.fail("unknown reasoner \"" + r + "\" (builtin or openai)");
  return r;
}

std::string base_url_of(const JsonView& v) {
  std::string url = v.str();
  if (url.rfind("http://", 0) != 0 && url.rfind("https://", 0) != 0)
    v.fail("expected a URL starting with http:// or https://, got \"" + url + "\"");
  while (!url.empty() && url.back() == '/') url.pop_back();
  return url;
}

PromptStyle prompt_style_of(const JsonView& v) {
  auto s = parse_prompt_style(v.str());
  if (!s) v.fail("unknown prompt_style \"" + v.str() + "\" (template or sharegpt)");
  return *s;
}

int image_px_of(const JsonView& v) {
  const int px = int(v.integer());
  if (px != 0 && (px < 28 || px > 4096)) v.fail("expected 0 (as rendered) or 28..4096 pixels");
  return px;
}

void read_model_fields(const JsonView& j, ModelSettings& m) {
  if (auto v = j.get("base_url")) m.base_url = base_url_of(*v);
  if (auto v = j.get("model")) m.model = v->str();
  if (auto v = j.get("api_key_env")) m.api_key_env = v->str();
  if (auto v = j.get("temperature")) m.temperature = v->number_in(0, 2);
  if (auto v = j.get("max_tokens")) m.max_tokens = int(v->number_in(16, 131072));
  if (auto v = j.get("image_px")) m.image_px = image_px_of(*v);
  if (auto v = j.get("prompt_style")) m.prompt_style = prompt_style_of(*v);
}

RoleOverride read_override(const JsonView& j) {
  if (!j.is_object()) j.fail("expected an object of role settings");
  static const char* kKnown[] = {"reasoner",    "base_url",   "model",    "api_key_env",
                                 "temperature", "max_tokens", "image_px", "prompt_style"};
  for (const auto& [key, _] : j.raw().items())
    if (std::find_if(std::begin(kKnown), std::end(kKnown),
                     [&name = key](const char* k) { return name == k; }) == std::end(kKnown))
      j.fail("unknown role setting \"" + key +
             "\" (reasoner, base_url, model, api_key_env, temperature, max_tokens, image_px, "
             "prompt_style)");
  RoleOverride o;
  if (auto v = j.get("reasoner")) o.reasoner = reasoner_of(*v);
  if (auto v = j.get("base_url")) o.base_url = base_url_of(*v);
  if (auto v = j.get("model")) o.model = v->str();
  if (auto v = j.get("api_key_env")) o.api_key_env = v->str();
  if (auto v = j.get("temperature")) o.temperature = v->number_in(0, 2);
  if (auto v = j.get("max_tokens")) o.max_tokens = int(v->number_in(16, 131072));
  if (auto v = j.get("image_px")) o.image_px = image_px_of(*v);
  if (auto v = j.get("prompt_style")) o.prompt_style = prompt_style_of(*v);
  return o;
}

Json override_to_json(const RoleOverride& o) {
  Json j = Json::object();
  if (o.reasoner) j["reasoner"] = *o.reasoner;
  if (o.base_url) j["base_url"] = *o.base_url;
  if (o.model) j["model"] = *o.model;
  if (o.api_key_env) j["api_key_env"] = *o.api_key_env;
  if (o.temperature) j["temperature"] = *o.temperature;
  if (o.max_tokens) j["max_tokens"] = *o.max_tokens;
  if (o.image_px) j["image_px"] = *o.image_px;
  if (o.prompt_style) j["prompt_style"] = std::string(prompt_style_name(*o.prompt_style));
  return j;
}

void read_backend_fields(const JsonView& j, ModelBackendSettings& s, bool allow_reasoner) {
  if (!j.is_object()) j.fail("expected an object");
  static const char* kKnown[] = {
      "base_url",       "model",           "api_key_env",  "temperature",
      "max_tokens",     "image_px",        "prompt_style", "connect_timeout_s",
      "read_timeout_s", "write_timeout_s", "max_retries",  "backoff_initial_ms",
      "backoff_max_ms", "fallback",        "cache_dir",    "prompts_dir",
      "roles"};
  for (const auto& [key, _] : j.raw().items()) {
    if (allow_reasoner && key == "reasoner") continue;
    if (std::find_if(std::begin(kKnown), std::end(kKnown),
                     [&name = key](const char* k) { return name == k; }) == std::end(kKnown))
      j.fail("unknown setting \"" + key + "\" (see docs/model_backends.md for the fields)");
  }
  read_model_fields(j, s.model);
  ConnectionSettings& c = s.connection;
  if (auto v = j.get("connect_timeout_s")) c.connect_timeout_s = v->number_in(0.001, 3600);
  if (auto v = j.get("read_timeout_s")) c.read_timeout_s = v->number_in(0.001, 3600);
  if (auto v = j.get("write_timeout_s")) c.write_timeout_s = v->number_in(0.001, 3600);
  if (auto v = j.get("max_retries")) c.max_retries = int(v->number_in(0, 20));
  if (auto v = j.get("backoff_initial_ms")) c.backoff_initial_ms = v->number_in(0, 600000);
  if (auto v = j.get("backoff_max_ms")) c.backoff_max_ms = v->number_in(0, 3600000);
  if (auto v = j.get("fallback")) {
    const std::string f = v->str();
    if (f != "builtin" && f != "fail") v->fail("unknown fallback \"" + f + "\" (builtin or fail)");
    s.fallback = f == "fail" ? ModelFallback::Fail : ModelFallback::Builtin;
  }
  if (auto v = j.get("cache_dir")) s.cache_dir = v->str();
  if (auto v = j.get("prompts_dir")) s.prompts_dir = v->str();
  if (auto roles = j.get("roles")) {
    if (!roles->is_object()) roles->fail("expected an object keyed by role");
    for (const auto& [role, _] : roles->raw().items()) {
      if (!is_reasoner_role(role))
        roles->fail("unknown role \"" + role + "\" (match, explore, exploit or reflect)");
      s.roles[role] = read_override((*roles)[role.c_str()]);
    }
  }
}

}  // namespace

bool is_reasoner_role(std::string_view role) {
  return std::find(kReasonerRoles.begin(), kReasonerRoles.end(), role) != kReasonerRoles.end();
}

std::string_view model_fallback_name(ModelFallback f) {
  return f == ModelFallback::Fail ? "fail" : "builtin";
}

std::string_view prompt_style_name(PromptStyle s) {
  return s == PromptStyle::ShareGpt ? "sharegpt" : "template";
}

RoleChoice resolve_role(const ModelBackendSettings& s, std::string_view default_reasoner,
                        std::string_view role) {
  RoleChoice c{std::string(default_reasoner), s.model};
  auto it = s.roles.find(std::string(role));
  if (it == s.roles.end()) return c;
  const RoleOverride& o = it->second;
  if (o.reasoner) c.reasoner = *o.reasoner;
  if (o.base_url) c.model.base_url = *o.base_url;
  if (o.model) c.model.model = *o.model;
  if (o.api_key_env) c.model.api_key_env = *o.api_key_env;
  if (o.temperature) c.model.temperature = *o.temperature;
  if (o.max_tokens) c.model.max_tokens = *o.max_tokens;
  if (o.image_px) c.model.image_px = *o.image_px;
  if (o.prompt_style) c.model.prompt_style = *o.prompt_style;
  return c;
}

bool any_model_role(const ModelBackendSettings& s, std::string_view default_reasoner) {
  for (std::string_view role : kReasonerRoles)
    if (resolve_role(s, default_reasoner, role).reasoner == "openai") return true;
  return false;
}

Status validate(const ModelBackendSettings& s, std::string_view default_reasoner) {
  if (!known_reasoner(default_reasoner))
    return Error{"reasoner",
                 "unknown reasoner \"" + std::string(default_reasoner) + "\" (builtin or openai)"};
  for (std::string_view role : kReasonerRoles) {
    const RoleChoice c = resolve_role(s, default_reasoner, role);
    if (c.reasoner != "openai") continue;
    const bool overridden = s.roles.count(std::string(role)) > 0;
    const std::string where = overridden ? "roles." + std::string(role) : "model";
    if (c.model.model.empty())
      return Error{where, "the " + std::string(role) +
                              " role uses an OpenAI-compatible endpoint but names no model "
                              "(--model NAME or \"model\" in --reasoner-config)"};
    if (c.model.prompt_style == PromptStyle::ShareGpt && role != "exploit" && role != "explore")
      return Error{where,
                   "prompt_style sharegpt is for the explore and exploit roles, whose "
                   "experiences the knowledge-base export holds"};
  }
  const ConnectionSettings& c = s.connection;
  if (c.backoff_max_ms < c.backoff_initial_ms)
    return Error{"backoff_max_ms", "must not be smaller than backoff_initial_ms"};
  return Ok{};
}

Json model_backend_to_json(const ModelBackendSettings& s) {
  const ModelSettings& m = s.model;
  const ConnectionSettings& c = s.connection;
  Json j = {{"base_url", m.base_url},
            {"model", m.model},
            {"api_key_env", m.api_key_env},
            {"temperature", m.temperature},
            {"max_tokens", m.max_tokens},
            {"image_px", m.image_px},
            {"prompt_style", std::string(prompt_style_name(m.prompt_style))},
            {"connect_timeout_s", c.connect_timeout_s},
            {"read_timeout_s", c.read_timeout_s},
            {"write_timeout_s", c.write_timeout_s},
            {"max_retries", c.max_retries},
            {"backoff_initial_ms", c.backoff_initial_ms},
            {"backoff_max_ms", c.backoff_max_ms},
            {"fallback", std::string(model_fallback_name(s.fallback))},
            {"prompts_dir", s.prompts_dir}};
  if (s.cache_dir) j["cache_dir"] = *s.cache_dir;
  Json roles = Json::object();
  for (const auto& [role, o] : s.roles) roles[role] = override_to_json(o);
  j["roles"] = roles;
  return j;
}

Result<ModelBackendSettings> model_backend_from_json(const JsonView& j, ModelBackendSettings base) {
  try {
    read_backend_fields(j, base, false);
  } catch (const JsonError& e) {
    return e.error();
  }
  return base;
}

Status apply_reasoner_config(const JsonView& j, std::string& reasoner,
                             ModelBackendSettings& backend) {
  try {
    if (!j.is_object()) j.fail("expected an object");
    std::string r = reasoner;
    if (auto v = j.get("reasoner")) r = reasoner_of(*v);
    ModelBackendSettings b = backend;
    read_backend_fields(j, b, true);
    reasoner = r;
    backend = std::move(b);
  } catch (const JsonError& e) {
    return e.error();
  }
  return Ok{};
}

}  // namespace cogddn::core
