// The seeded procedural house generator: room spec -> floor plan (rooms, walls, doors,
// windows) -> furniture by room-type rules -> small objects on receptacles -> small objects
// shut inside closed receptacles (ProcTHOR's share) -> a ProcTHOR house (schema 1.0.0). Same seed
// and version, same house bytes on every machine: it draws only from core::Rng's exact samplers and
// lays everything out in integer units (docs/generator.md).
#pragma once

#include <cstdint>
#include <string>

#include "core/catalog/category_table.h"
#include "core/common/result.h"
#include "sim/house/house.h"

namespace cogddn::sim {

struct GeneratorSpec {
  uint64_t seed = 0;
  // 0: drawn from a ProcTHOR-10K-like mix of room specs; 1..8: exactly that many rooms
  int rooms = 0;
  // Some small objects inside fridges and boxes, at ProcTHOR's share (hidden_objects.h).
  // Off ("gen:N:nohidden") gives version 1's houses byte for byte.
  bool hidden_objects = true;
};

// Bumped whenever a change alters the houses some seed produces. 2: hidden objects.
inline constexpr int kGeneratorVersion = 2;
// The version a spec's houses carry (1 without hidden objects: they are version 1's houses).
int generator_version(const GeneratorSpec& spec);
// "gen:17", "gen:17:4", "gen:17:nohidden", "gen:17:4:nohidden".
std::string generator_ref(const GeneratorSpec& spec);

// The house for a spec; errors for a room count outside 0..8 or a table lacking the
// categories doors and windows need. Its source reads generator_ref(spec).
core::Result<House> generate_house(
    const GeneratorSpec& spec, const core::CategoryTable& table = core::CategoryTable::builtin());

}  // namespace cogddn::sim
