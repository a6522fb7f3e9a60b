#include "sim/house/house_ref.h"

#include <charconv>

#include "sim/house/procthor_io.h"

namespace cogddn::sim {

namespace {

constexpr const char* kForm =
    "expected gen:<seed>[:<rooms>][:nohidden], a decimal seed and 1 to 8 rooms";
constexpr const char* kNoHidden = ":nohidden";

// A whole decimal number, no sign or spaces.
template <class T>
std::optional<T> parse_decimal(const std::string& text) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
    return std::nullopt;
  T value{};
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

}  // namespace

core::Result<std::optional<GeneratorSpec>> parse_generator_ref(const std::string& ref) {
  if (ref.rfind("gen:", 0) != 0) return std::optional<GeneratorSpec>{};
  std::string body = ref.substr(4);
  GeneratorSpec spec;
  const size_t n = std::char_traits<char>::length(kNoHidden);
  if (body.size() > n && body.compare(body.size() - n, n, kNoHidden) == 0) {
    spec.hidden_objects = false;
    body.resize(body.size() - n);
  }
  const size_t colon = body.find(':');
  const auto seed = parse_decimal<uint64_t>(body.substr(0, colon));
  if (!seed) return core::Error{ref, std::string("bad seed; ") + kForm};
  spec.seed = *seed;
  if (colon != std::string::npos) {
    const auto rooms = parse_decimal<int>(body.substr(colon + 1));
    if (!rooms || *rooms < 1 || *rooms > 8)
      return core::Error{ref, std::string("bad room count; ") + kForm};
    spec.rooms = *rooms;
  }
  return std::optional<GeneratorSpec>{spec};
}

std::string with_hidden_objects(const std::string& ref, bool hidden) {
  if (hidden || ref.rfind("gen:", 0) != 0) return ref;
  const size_t n = std::char_traits<char>::length(kNoHidden);
  if (ref.size() > n && ref.compare(ref.size() - n, n, kNoHidden) == 0) return ref;
  return ref + kNoHidden;
}

core::Result<House> load_house_ref(const std::string& ref, const AssetResolver& assets) {
  auto gen = parse_generator_ref(ref);
  if (!gen) return gen.error();
  if (*gen) return generate_house(**gen, assets.table());
  return load_house(ref, assets);
}

}  // namespace cogddn::sim
