// Shared pieces of the openai reasoner tests: reading the requests the test server
// recorded (role, text, image), a scripted "model" that plays each role sensibly in the
// FakeEnvironment (find the mug, turn and walk to it, stop), settings pointing at the test
// server with short timeouts, and a small Oracle for scoring episodes in that world.
#pragma once

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <optional>
#include <regex>
#include <string>
#include <vector>

#include "core/common/image.h"
#include "core/env/oracle.h"
#include "core/reason/openai/model_settings.h"
#include "tests/core/openai_server_shapes.h"
#include "tests/core/openai_test_server.h"

namespace cogddn::test {

using core::Json;

// The role a request is for: the schema's name ("cogddn_explore"), else the system text.
inline std::string request_role(const Json& req) {
  if (req.contains("response_format") &&
      req["response_format"].value("type", "") == "json_schema") {
    const std::string name = req["response_format"]["json_schema"].value("name", "");
    return name.rfind("cogddn_", 0) == 0 ? name.substr(7) : name;
  }
  const std::string all = req.dump();
  for (const char* role : {"demand-matching", "exploration module", "exploitation module",
                           "analytic module", "navigation experiences"}) {
    if (all.find(role) == std::string::npos) continue;
    const std::string r = role;
    if (r == "demand-matching") return "match";
    if (r == "exploration module") return "explore";
    if (r == "exploitation module") return "exploit";
    if (r == "analytic module") return "reflect";
    return "annotate";
  }
  return "";
}

// The text of the first user turn.
inline std::string user_text(const Json& req) {
  for (const Json& m : req["messages"]) {
    if (m.value("role", "") != "user") continue;
    if (m["content"].is_string()) return m["content"].get<std::string>();
    for (const Json& part : m["content"])
      if (part.value("type", "") == "text") return part.value("text", "");
  }
  return "";
}

inline std::string system_text(const Json& req) {
  for (const Json& m : req["messages"])
    if (m.value("role", "") == "system" && m["content"].is_string())
      return m["content"].get<std::string>();
  return "";
}

// The data URL of the first image part, "" when none.
inline std::string image_url(const Json& req) {
  for (const Json& m : req["messages"]) {
    if (!m["content"].is_array()) continue;
    for (const Json& part : m["content"])
      if (part.value("type", "") == "image_url") return part["image_url"].value("url", "");
  }
  return "";
}

inline std::vector<uint8_t> base64_decode(const std::string& s) {
  auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
  };
  std::vector<uint8_t> out;
  uint32_t buf = 0;
  int bits = 0;
  for (char c : s) {
    const int v = value(c);
    if (v < 0) continue;
    buf = buf << 6 | uint32_t(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(uint8_t(buf >> bits & 0xff));
    }
  }
  return out;
}

// Plays the four roles in the FakeEnvironment: matches "Mug" detections, explores by turning
// right, and approaches the target from the bearing and distance written in the prompt.
// `wrap` turns the JSON answer into the reply text (to add fences or prose).
inline std::string scripted_answer(const Json& req) {
  const std::string role = request_role(req);
  const std::string text = user_text(req);
  if (role == "match") {
    Json matched = Json::array();
    std::regex line(R"((\d+)\. Mug:)");
    for (std::sregex_iterator it(text.begin(), text.end(), line), end; it != end; ++it)
      matched.push_back(std::stoi((*it)[1]));
    return Json{{"attributes", {"holds a hot drink", "can be held in one hand"}},
                {"candidates", {"Mug", "Cup"}},
                {"matched", matched},
                {"explanation", matched.empty() ? "No mug in view." : "A mug holds coffee."}}
        .dump();
  }
  if (role == "explore")
    return Json{{"description", "A wall ahead, open floor to the right."},
                {"reasoning", "Turning right surveys the unseen side of the room."},
                {"decision", {"RotateRight", "RotateRight", "RotateRight"}}}
        .dump();
  if (role == "exploit") {
    std::smatch m;
    std::regex target(R"(Target: Mug: distance ([0-9.]+) m, bearing ([+-]?[0-9]+) deg)");
    std::regex object(R"(in view as object (\d+))");
    if (!std::regex_search(text, m, target))
      return R"({"description":"?","reasoning":"?","decision":["RotateLeft"],"selected_object":null})";
    const double distance = std::stod(m[1]);
    const double bearing = std::stod(m[2]);
    std::string action = "MoveAhead";
    Json selected = nullptr;
    if (bearing < -15)
      action = "RotateLeft";
    else if (bearing > 15)
      action = "RotateRight";
    else if (distance < 1.2) {
      action = "Done";
      std::smatch o;
      if (std::regex_search(text, o, object)) selected = std::stoi(o[1]);
    }
    return Json{{"description", "The mug is " + std::string(m[1]) + " m away."},
                {"reasoning", "Keep the mug centred and close in."},
                {"decision", {action}},
                {"selected_object", selected}}
        .dump();
  }
  if (role == "reflect")
    return Json{{"description", "Something blocks the way ahead."},
                {"reasoning", "The straight move was blocked; turn away from the obstacle first."},
                {"decision", {"RotateLeft", "MoveAhead"}}}
        .dump();
  if (role == "annotate")
    return Json{
        {"description",
         "A mug on the floor ahead, slightly to the right; the floor between is free."},
        {"reasoning", "The mug is nearly centred and far, so moving ahead closes the distance."}}
        .dump();
  return "{}";
}

// Settings that point every role at `server`, with waits short enough for tests.
inline core::ModelBackendSettings test_settings(const TestModelServer& server,
                                                const std::string& model = "test-vlm") {
  core::ModelBackendSettings s;
  s.model.base_url = server.base_url();
  s.model.model = model;
  s.model.temperature = 0.2;
  s.model.max_tokens = 300;
  s.connection.connect_timeout_s = 2;
  s.connection.read_timeout_s = 5;
  s.connection.write_timeout_s = 5;
  s.connection.max_retries = 2;
  s.connection.backoff_initial_ms = 5;
  s.connection.backoff_max_ms = 2000;
  s.cache_dir = "";
  return s;
}

// Scores FakeEnvironment episodes: the goal objects are given boxes of the scene.
class BoxOracle : public core::Oracle {
 public:
  explicit BoxOracle(std::vector<core::GoalObject> goals) : goals_(std::move(goals)) {}
  std::vector<core::GoalObject> objects_of(
      const std::vector<std::string>& categories) const override {
    std::vector<core::GoalObject> out;
    for (const core::GoalObject& g : goals_)
      for (const std::string& c : categories)
        if (g.category == c) out.push_back(g);
    return out;
  }
  std::optional<double> geodesic_to_goal(core::Vec2 from,
                                         const std::vector<std::string>& categories,
                                         double radius_m) const override {
    std::optional<double> best;
    for (const core::GoalObject& g : objects_of(categories)) {
      const double d = std::max(0.0, core::distance(from, g.center.xz()) - radius_m);
      if (!best || d < *best) best = d;
    }
    return best;
  }
  std::vector<core::Action> expert_plan(const core::Pose&,
                                        const std::vector<std::string>&) const override {
    return {};
  }

 private:
  std::vector<core::GoalObject> goals_;
};

// Sets an environment variable for the lifetime of the object.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    ::setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() { ::unsetenv(name_); }

 private:
  const char* name_;
};

}  // namespace cogddn::test
