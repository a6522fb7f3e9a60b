// Reply and error bodies in the shapes four servers document for POST /v1/chat/completions,
// written for these tests from their documentation:
//  - vLLM's OpenAI-compatible server: choices with "stop_reason", usage with
//    "prompt_tokens_details": null, "prompt_logprobs"; errors (older releases) flat:
//    {"object": "error", "message", "type": "BadRequestError", "param", "code": 400}.
//  - llama.cpp's llama-server: "system_fingerprint" with the build, "timings"; errors
//    {"error": {"code": 400, "message", "type": "invalid_request_error"}}, 503
//    {"error": {"code": 503, "message": "Loading model", "type": "unavailable_error"}}.
//  - Ollama's /v1 compatibility layer: "system_fingerprint": "fp_ollama", usage counts;
//    errors {"error": {"message", "type": "api_error", "param": null, "code": null}}.
//  - The hosted OpenAI API: "refusal": null, "annotations", detailed usage, "service_tier";
//    errors {"error": {"message", "type", "param", "code": "rate_limit_exceeded"}} with
//    Retry-After headers on 429.
#pragma once

#include <string>

#include "core/common/json_view.h"
#include "tests/core/openai_test_server.h"

namespace cogddn::test::shapes {

using core::Json;

inline ScriptedReply vllm_reply(const std::string& content, const std::string& finish = "stop",
                                int prompt_tokens = 812, int completion_tokens = 64) {
  Json j = {
      {"id", "chatcmpl-3f1c9e0a6b2d4e8f"},
      {"object", "chat.completion"},
      {"created", 1735000000},
      {"model", "Qwen/Qwen2-VL-7B-Instruct"},
      {"choices",
       {{{"index", 0},
         {"message", {{"role", "assistant"}, {"content", content}, {"tool_calls", Json::array()}}},
         {"logprobs", nullptr},
         {"finish_reason", finish},
         {"stop_reason", nullptr}}}},
      {"usage",
       {{"prompt_tokens", prompt_tokens},
        {"total_tokens", prompt_tokens + completion_tokens},
        {"completion_tokens", completion_tokens},
        {"prompt_tokens_details", nullptr}}},
      {"prompt_logprobs", nullptr}};
  return {200, j.dump(), {}, false};
}

inline ScriptedReply vllm_flat_error(int status, const std::string& message,
                                     const std::string& type = "BadRequestError") {
  Json j = {{"object", "error"},
            {"message", message},
            {"type", type},
            {"param", nullptr},
            {"code", status}};
  return {status, j.dump(), {}, false};
}

inline ScriptedReply llamacpp_reply(const std::string& content, const std::string& finish = "stop",
                                    int prompt_tokens = 655, int completion_tokens = 71) {
  Json j = {{"choices",
             {{{"finish_reason", finish},
               {"index", 0},
               {"message", {{"role", "assistant"}, {"content", content}}}}}},
            {"created", 1735000001},
            {"model", "qwen2-vl-7b-instruct-q4_k_m.gguf"},
            {"system_fingerprint", "b4739-63ac1285"},
            {"object", "chat.completion"},
            {"usage",
             {{"completion_tokens", completion_tokens},
              {"prompt_tokens", prompt_tokens},
              {"total_tokens", prompt_tokens + completion_tokens}}},
            {"id", "chatcmpl-Ab12Cd34Ef56Gh78"},
            {"timings",
             {{"prompt_n", prompt_tokens},
              {"prompt_ms", 1834.2},
              {"predicted_n", completion_tokens},
              {"predicted_ms", 2210.7}}}};
  return {200, j.dump(), {}, false};
}

inline ScriptedReply llamacpp_error(int status, const std::string& message,
                                    const std::string& type) {
  Json j = {{"error", {{"code", status}, {"message", message}, {"type", type}}}};
  return {status, j.dump(), {}, false};
}

// Older llama-server releases, asked for response_format json_schema.
inline ScriptedReply llamacpp_rejects_json_schema() {
  return llamacpp_error(400,
                        "response_format type must be one of \"text\" or \"json_object\", but got: "
                        "json_schema",
                        "invalid_request_error");
}

inline ScriptedReply ollama_reply(const std::string& content, const std::string& finish = "stop",
                                  int prompt_tokens = 702, int completion_tokens = 58) {
  Json j = {{"id", "chatcmpl-417"},
            {"object", "chat.completion"},
            {"created", 1735000002},
            {"model", "qwen2.5vl:7b"},
            {"system_fingerprint", "fp_ollama"},
            {"choices",
             {{{"index", 0},
               {"message", {{"role", "assistant"}, {"content", content}}},
               {"finish_reason", finish}}}},
            {"usage",
             {{"prompt_tokens", prompt_tokens},
              {"completion_tokens", completion_tokens},
              {"total_tokens", prompt_tokens + completion_tokens}}}};
  return {200, j.dump(), {}, false};
}

inline ScriptedReply ollama_error(int status, const std::string& message) {
  Json j = {{"error",
             {{"message", message}, {"type", "api_error"}, {"param", nullptr}, {"code", nullptr}}}};
  return {status, j.dump(), {}, false};
}

inline ScriptedReply openai_reply(const std::string& content, const std::string& finish = "stop",
                                  int prompt_tokens = 1093, int completion_tokens = 88) {
  Json j = {{"id", "chatcmpl-B9MBs8CjcvOU2jLn4n570S5qMJKcT"},
            {"object", "chat.completion"},
            {"created", 1735000003},
            {"model", "gpt-4o-2024-08-06"},
            {"choices",
             {{{"index", 0},
               {"message",
                {{"role", "assistant"},
                 {"content", content},
                 {"refusal", nullptr},
                 {"annotations", Json::array()}}},
               {"logprobs", nullptr},
               {"finish_reason", finish}}}},
            {"usage",
             {{"prompt_tokens", prompt_tokens},
              {"completion_tokens", completion_tokens},
              {"total_tokens", prompt_tokens + completion_tokens},
              {"prompt_tokens_details", {{"cached_tokens", 0}, {"audio_tokens", 0}}},
              {"completion_tokens_details",
               {{"reasoning_tokens", 0},
                {"audio_tokens", 0},
                {"accepted_prediction_tokens", 0},
                {"rejected_prediction_tokens", 0}}}}},
            {"service_tier", "default"},
            {"system_fingerprint", "fp_50cad350e4"}};
  return {200, j.dump(), {}, false};
}

inline ScriptedReply openai_error(int status, const std::string& message, const std::string& type,
                                  const std::string& code) {
  Json j = {{"error", {{"message", message}, {"type", type}, {"param", nullptr}, {"code", code}}}};
  return {status, j.dump(), {}, false};
}

// A 429 with the headers the hosted API sends: Retry-After in seconds (here fractional, to
// keep tests short) and the rate-limit counters.
inline ScriptedReply openai_rate_limited(const std::string& retry_after_s) {
  ScriptedReply r =
      openai_error(429,
                   "Rate limit reached for gpt-4o in organization org-test on requests "
                   "per min (RPM): Limit 3, Used 3, Requested 1. Please try again in 20s.",
                   "requests", "rate_limit_exceeded");
  r.headers = {{"Retry-After", retry_after_s},
               {"x-ratelimit-limit-requests", "3"},
               {"x-ratelimit-remaining-requests", "0"},
               {"x-ratelimit-reset-requests", "20s"}};
  return r;
}

}  // namespace cogddn::test::shapes
