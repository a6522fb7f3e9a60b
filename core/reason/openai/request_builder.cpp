#include "core/reason/openai/request_builder.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "core/reason/openai/role_contract.h"

namespace cogddn::core {

Image prompt_image(const Frame& frame, int image_px) {
  if (frame.width <= 0 || frame.height <= 0 || frame.rgb.size() != frame.pixel_count() * 3)
    throw std::invalid_argument("prompt_image: the frame has no RGB");
  Image full(frame.width, frame.height, 3);
  full.pixels = frame.rgb;
  const int longer = std::max(frame.width, frame.height);
  if (image_px <= 0 || image_px == longer) return full;
  const double scale = double(image_px) / longer;
  const int w = std::max(1, int(std::lround(frame.width * scale)));
  const int h = std::max(1, int(std::lround(frame.height * scale)));
  const cv::Mat src(frame.height, frame.width, CV_8UC3, full.pixels.data());
  Image out(w, h, 3);
  cv::Mat dst(h, w, CV_8UC3, out.pixels.data());
  cv::resize(src, dst, cv::Size(w, h), 0, 0, scale < 1 ? cv::INTER_AREA : cv::INTER_LINEAR);
  return out;
}

std::string base64_encode(const std::vector<uint8_t>& bytes) {
  static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const uint32_t v = uint32_t(bytes[i]) << 16 | uint32_t(bytes[i + 1]) << 8 | bytes[i + 2];
    out += kAlphabet[v >> 18 & 63], out += kAlphabet[v >> 12 & 63];
    out += kAlphabet[v >> 6 & 63], out += kAlphabet[v & 63];
  }
  if (i + 1 == bytes.size()) {
    const uint32_t v = uint32_t(bytes[i]) << 16;
    out += kAlphabet[v >> 18 & 63], out += kAlphabet[v >> 12 & 63], out += "==";
  } else if (i + 2 == bytes.size()) {
    const uint32_t v = uint32_t(bytes[i]) << 16 | uint32_t(bytes[i + 1]) << 8;
    out += kAlphabet[v >> 18 & 63], out += kAlphabet[v >> 12 & 63], out += kAlphabet[v >> 6 & 63];
    out += '=';
  }
  return out;
}

std::string png_data_url(const Image& image) {
  return "data:image/png;base64," + base64_encode(encode_png(image));
}

std::string schema_instruction(const Json& schema) {
  return "Your reply must be one JSON object that follows this JSON schema exactly:\n" +
         schema.dump();
}

Json build_chat_request(const std::vector<ChatTurn>& turns, const ChatRequestSpec& spec) {
  Json messages = Json::array();
  bool schema_written = spec.format != ReplyFormat::JsonObject;
  for (const ChatTurn& t : turns) {
    std::string text = t.text;
    if (t.role == "system" && !schema_written) {
      text += "\n\n" + schema_instruction(spec.schema);
      schema_written = true;
    }
    if (t.image) {
      Json content = Json::array();
      content.push_back({{"type", "image_url"}, {"image_url", {{"url", png_data_url(*t.image)}}}});
      content.push_back({{"type", "text"}, {"text", text}});
      messages.push_back({{"role", t.role}, {"content", std::move(content)}});
    } else {
      messages.push_back({{"role", t.role}, {"content", text}});
    }
  }
  if (!schema_written)
    messages.insert(messages.begin(),
                    Json{{"role", "system"}, {"content", schema_instruction(spec.schema)}});
  Json body = {{"model", spec.model},
               {"messages", std::move(messages)},
               {"temperature", spec.temperature},
               {"max_tokens", spec.max_tokens},
               {"stream", false}};
  if (spec.format == ReplyFormat::JsonSchema)
    body["response_format"] = json_schema_format(spec.role, spec.schema);
  else if (spec.format == ReplyFormat::JsonObject)
    body["response_format"] = {{"type", "json_object"}};
  return body;
}

std::string turns_text(const std::vector<ChatTurn>& turns) {
  std::string out;
  for (const ChatTurn& t : turns) {
    if (!out.empty()) out += "\n\n";
    out += "[" + t.role + "]\n";
    if (t.image)
      out += "<image: " + std::to_string(t.image->width) + "x" + std::to_string(t.image->height) +
             " PNG>\n";
    out += t.text;
  }
  return out;
}

}  // namespace cogddn::core
