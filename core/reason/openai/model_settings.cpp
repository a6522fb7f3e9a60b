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
  return without_trailing_slashes(std::move(url));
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

ModelFallback fallback_of(const JsonView& v) {
  const std::string f = v.str();
  if (f != "builtin" && f != "fail") v.fail("unknown fallback \"" + f + "\" (builtin or fail)");
  return f == "fail" ? ModelFallback::Fail : ModelFallback::Builtin;
}

std::string str_of(const JsonView& v) {
  return v.str();
}

// Readers of a number that must lie in [lo, hi]: as it is, or truncated to an int.
struct NumberIn {
  double lo, hi;
  double operator()(const JsonView& v) const { return v.number_in(lo, hi); }
};
struct IntIn {
  double lo, hi;
  int operator()(const JsonView& v) const { return int(v.number_in(lo, hi)); }
};

// The fields: each list below is the one place a setting is named; reading, writing, a
// role's merge, the unknown-name checks and the operator-only names all walk them. The order
// is the order of reading, so it decides which of several bad fields is reported.

// Who may choose a setting: anyone, or only the server's operator (never an HTTP client).
enum class SetBy { Anyone, Operator };

// visit(name, set_by, member of ModelSettings, member of RoleOverride, reader).
template <class Visit>
void for_each_model_field(Visit&& visit) {
  visit("base_url", SetBy::Operator, &ModelSettings::base_url, &RoleOverride::base_url,
        base_url_of);
  visit("model", SetBy::Anyone, &ModelSettings::model, &RoleOverride::model, str_of);
  visit("api_key_env", SetBy::Operator, &ModelSettings::api_key_env, &RoleOverride::api_key_env,
        str_of);
  visit("temperature", SetBy::Anyone, &ModelSettings::temperature, &RoleOverride::temperature,
        NumberIn{0, 2});
  visit("max_tokens", SetBy::Anyone, &ModelSettings::max_tokens, &RoleOverride::max_tokens,
        IntIn{16, 131072});
  visit("image_px", SetBy::Anyone, &ModelSettings::image_px, &RoleOverride::image_px, image_px_of);
  visit("prompt_style", SetBy::Anyone, &ModelSettings::prompt_style, &RoleOverride::prompt_style,
        prompt_style_of);
}

// visit(name, member of ConnectionSettings, reader).
template <class Visit>
void for_each_connection_field(Visit&& visit) {
  visit("connect_timeout_s", &ConnectionSettings::connect_timeout_s, NumberIn{0.001, 3600});
  visit("read_timeout_s", &ConnectionSettings::read_timeout_s, NumberIn{0.001, 3600});
  visit("write_timeout_s", &ConnectionSettings::write_timeout_s, NumberIn{0.001, 3600});
  visit("max_retries", &ConnectionSettings::max_retries, IntIn{0, 20});
  visit("backoff_initial_ms", &ConnectionSettings::backoff_initial_ms, NumberIn{0, 600000});
  visit("backoff_max_ms", &ConnectionSettings::backoff_max_ms, NumberIn{0, 3600000});
  visit("circuit_open_s", &ConnectionSettings::circuit_open_s, NumberIn{0, 3600});
}

// The backend's own fields besides "roles": visit(name, set_by, member, reader).
template <class Visit>
void for_each_backend_field(Visit&& visit) {
  visit("fallback", SetBy::Anyone, &ModelBackendSettings::fallback, fallback_of);
  visit("cache_dir", SetBy::Operator, &ModelBackendSettings::cache_dir, str_of);
  visit("prompts_dir", SetBy::Operator, &ModelBackendSettings::prompts_dir, str_of);
}

// A field's value as JSON: enums by name; an unset optional writes nothing.
template <class T>
void put(Json& j, const char* name, const T& v) {
  j[name] = v;
}
void put(Json& j, const char* name, PromptStyle s) {
  j[name] = std::string(prompt_style_name(s));
}
void put(Json& j, const char* name, ModelFallback f) {
  j[name] = std::string(model_fallback_name(f));
}
template <class T>
void put(Json& j, const char* name, const std::optional<T>& v) {
  if (v) put(j, name, *v);
}

std::vector<std::string> role_setting_names() {
  std::vector<std::string> names = {"reasoner"};
  for_each_model_field([&](const char* name, auto...) { names.push_back(name); });
  return names;
}

std::vector<std::string> backend_setting_names() {
  std::vector<std::string> names;
  for_each_model_field([&](const char* name, auto...) { names.push_back(name); });
  for_each_connection_field([&](const char* name, auto...) { names.push_back(name); });
  for_each_backend_field([&](const char* name, auto...) { names.push_back(name); });
  names.push_back("roles");
  return names;
}

bool is_one_of(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

void read_model_fields(const JsonView& j, ModelSettings& m) {
  for_each_model_field([&](const char* name, SetBy, auto member, auto, auto read) {
    if (auto v = j.get(name)) m.*member = read(*v);
  });
}

RoleOverride read_override(const JsonView& j) {
  if (!j.is_object()) j.fail("expected an object of role settings");
  static const std::vector<std::string> kKnown = role_setting_names();
  for (const auto& [key, _] : j.raw().items())
    if (!is_one_of(kKnown, key)) {
      std::string allowed;
      for (const std::string& name : kKnown) allowed += (allowed.empty() ? "" : ", ") + name;
      j.fail("unknown role setting \"" + key + "\" (" + allowed + ")");
    }
  RoleOverride o;
  if (auto v = j.get("reasoner")) o.reasoner = reasoner_of(*v);
  for_each_model_field([&](const char* name, SetBy, auto, auto member, auto read) {
    if (auto v = j.get(name)) o.*member = read(*v);
  });
  return o;
}

Json override_to_json(const RoleOverride& o) {
  Json j = Json::object();
  if (o.reasoner) j["reasoner"] = *o.reasoner;
  for_each_model_field(
      [&](const char* name, SetBy, auto, auto member, auto) { put(j, name, o.*member); });
  return j;
}

void read_backend_fields(const JsonView& j, ModelBackendSettings& s, bool allow_reasoner) {
  if (!j.is_object()) j.fail("expected an object");
  static const std::vector<std::string> kKnown = backend_setting_names();
  for (const auto& [key, _] : j.raw().items()) {
    if (allow_reasoner && key == "reasoner") continue;
    if (!is_one_of(kKnown, key))
      j.fail("unknown setting \"" + key + "\" (see docs/model_backends.md for the fields)");
  }
  read_model_fields(j, s.model);
  for_each_connection_field([&](const char* name, auto member, auto read) {
    if (auto v = j.get(name)) s.connection.*member = read(*v);
  });
  for_each_backend_field([&](const char* name, SetBy, auto member, auto read) {
    if (auto v = j.get(name)) s.*member = read(*v);
  });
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

std::string without_trailing_slashes(std::string url) {
  while (!url.empty() && url.back() == '/') url.pop_back();
  return url;
}

const std::vector<std::string>& operator_only_role_settings() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for_each_model_field([&](const char* name, SetBy by, auto...) {
      if (by == SetBy::Operator) n.push_back(name);
    });
    return n;
  }();
  return names;
}

const std::vector<std::string>& operator_only_settings() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n = operator_only_role_settings();
    for_each_backend_field([&](const char* name, SetBy by, auto...) {
      if (by == SetBy::Operator) n.push_back(name);
    });
    return n;
  }();
  return names;
}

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
  for_each_model_field([&](const char*, SetBy, auto member, auto override_member, auto) {
    if (o.*override_member) c.model.*member = *(o.*override_member);
  });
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
  Json j = Json::object();
  for_each_model_field(
      [&](const char* name, SetBy, auto member, auto, auto) { put(j, name, s.model.*member); });
  for_each_connection_field(
      [&](const char* name, auto member, auto) { put(j, name, s.connection.*member); });
  for_each_backend_field(
      [&](const char* name, SetBy, auto member, auto) { put(j, name, s.*member); });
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
