#include "sim/eval/scene_split.h"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <set>

#include "sim/house/house_ref.h"
#include "sim/house/procthor_io.h"

namespace cogddn::sim {

namespace {

constexpr uint64_t kMaxHouses = 10000000;

bool parse_u64(const std::string& text, uint64_t& out) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) return false;
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc() && end == text.data() + text.size();
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

core::Result<std::vector<std::string>> expand_generated(const std::string& spec) {
  const std::string form = "expected gen:A-B[:rooms] (seeds A to B inclusive) or gen:N[:rooms]";
  std::string body = spec.substr(4), rooms;
  if (const size_t colon = body.find(':'); colon != std::string::npos) {
    rooms = body.substr(colon);
    body = body.substr(0, colon);
  }
  const size_t dash = body.find('-');
  if (dash == std::string::npos) {
    auto ref = parse_generator_ref(spec);
    if (!ref) return ref.error();
    return std::vector<std::string>{spec};
  }
  uint64_t lo = 0, hi = 0;
  if (!parse_u64(body.substr(0, dash), lo) || !parse_u64(body.substr(dash + 1), hi))
    return core::Error{spec, "bad seed range; " + form};
  if (hi < lo)
    return core::Error{
        spec, "the range is empty (" + std::to_string(lo) + " > " + std::to_string(hi) + ")"};
  if (hi - lo >= kMaxHouses)
    return core::Error{spec, "more than " + std::to_string(kMaxHouses) + " houses"};
  std::vector<std::string> out;
  out.reserve(size_t(hi - lo + 1));
  for (uint64_t s = lo;; ++s) {
    out.push_back("gen:" + std::to_string(s) + rooms);
    if (s == hi) break;
  }
  if (auto check = parse_generator_ref(out.front()); !check) return check.error().within(spec);
  return out;
}

}  // namespace

core::Result<std::vector<std::string>> expand_scene_split(const std::string& spec) {
  if (spec.empty()) return core::Error{"scenes", "the split is empty"};
  if (spec.rfind("gen:", 0) == 0) return expand_generated(spec);
  std::error_code ec;
  if (std::filesystem::is_directory(spec, ec)) {
    std::vector<std::string> out;
    for (const auto& entry : std::filesystem::directory_iterator(spec, ec))
      if (entry.is_regular_file() && entry.path().extension() == ".json")
        out.push_back(entry.path().string());
    if (ec) return core::Error{spec, "cannot list the folder: " + ec.message()};
    if (out.empty()) return core::Error{spec, "the folder holds no .json house files"};
    std::sort(out.begin(), out.end());
    return out;
  }
  if (ends_with(spec, ".jsonl") || ends_with(spec, ".jsonl.gz")) {
    auto n = count_collection(spec);
    if (!n) return n.error();
    if (*n == 0) return core::Error{spec, "the collection holds no houses"};
    std::vector<std::string> out;
    out.reserve(*n);
    for (size_t i = 0; i < *n; ++i) out.push_back(spec + "#" + std::to_string(i));
    return out;
  }
  if (ends_with(spec, ".json")) {
    if (!std::filesystem::is_regular_file(spec, ec)) return core::Error{spec, "no such house file"};
    return std::vector<std::string>{spec};
  }
  return core::Error{
      spec,
      "not a scene split: expected gen:A-B, a folder of .json houses, a .jsonl[.gz] collection "
      "or a .json house"};
}

size_t shared_houses(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  const std::set<std::string> in_a(a.begin(), a.end());
  size_t n = 0;
  for (const std::string& ref : std::set<std::string>(b.begin(), b.end())) n += in_a.count(ref);
  return n;
}

}  // namespace cogddn::sim
