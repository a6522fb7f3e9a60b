// Fuzz target: a house file as a client or a dataset hands it over. The bytes go through
// the JSON reader, the ProcTHOR loader and, when the house is accepted, everything the
// server builds from an inline house (occupancy raster, oracle, default start pose).
// Findings are crashes, sanitizer reports, escaping exceptions, an error without a message,
// and a house that does not survive save-and-load unchanged.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "sim/env/world.h"
#include "sim/house/procthor_io.h"

namespace {

using cogddn::core::Json;

[[noreturn]] void finding(const std::string& what) {
  std::fprintf(stderr, "house_loader_fuzz: %s\n", what.c_str());
  std::abort();
}

// The server's request limit is 16 MiB; beyond 1 MiB the fuzzer learns nothing new.
constexpr size_t kMaxInputBytes = 1u << 20;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > kMaxInputBytes) return 0;
  const char* text = reinterpret_cast<const char*>(data);
  const Json json = Json::parse(text, text + size, nullptr, /*allow_exceptions=*/false);
  if (json.is_discarded()) return 0;
  static const cogddn::sim::AssetResolver assets;

  auto house = cogddn::sim::parse_house(json, "fuzz.json", assets);
  if (!house) {
    if (house.error().message().empty()) finding("a rejected house without an error message");
    return 0;
  }
  const std::string saved = cogddn::sim::house_to_text(*house);
  const Json reread = Json::parse(saved, nullptr, false);
  if (reread.is_discarded()) finding("house_to_text wrote text that is not JSON");
  auto again = cogddn::sim::parse_house(reread, "fuzz.json", assets);
  if (!again) finding("a saved house does not load again: " + again.error().message());
  if (cogddn::sim::house_to_text(*again) != saved) finding("save-load-save changed the house");

  const cogddn::sim::World world = cogddn::sim::make_world(std::move(house).value(), assets);
  if (!world.house || !world.occupancy || !world.oracle) finding("make_world left a part empty");
  (void)cogddn::sim::default_start(world, 0);
  return 0;
}
