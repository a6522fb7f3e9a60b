// House references as episodes and the CLI name them: "gen:17" or "gen:17:4" (generator
// seed, optional room count; a trailing ":nohidden" leaves out the objects shut inside
// receptacles, giving generator version 1's house) for a generated house, "a.json" for a file,
// "b.jsonl.gz#12" for one house of a collection.
#pragma once

#include <optional>
#include <string>

#include "core/common/result.h"
#include "sim/house/asset_resolver.h"
#include "sim/house/generator.h"
#include "sim/house/house.h"

namespace cogddn::sim {

// The generator spec a "gen:" reference names; nullopt when ref does not start with "gen:",
// an error naming the reference when it does but is malformed ("gen:abc").
core::Result<std::optional<GeneratorSpec>> parse_generator_ref(const std::string& ref);

// `ref` with hidden objects left out (":nohidden" appended) when `hidden` is false and it is
// a generated house; other references, and `hidden` true, leave it as it is.
std::string with_hidden_objects(const std::string& ref, bool hidden);

// Generates (with the resolver's category table) or loads the house.
core::Result<House> load_house_ref(const std::string& ref, const AssetResolver& assets);

}  // namespace cogddn::sim
