// Small objects shut inside closed receptacles, as ProcTHOR's houses have them (fruit in a
// fridge, a cup in a box). DDN's agent cannot open anything, so these instances are never the
// object found; they make a category present that may not be visible. A separate pass with
// its own random stream, so that the rest of a house is the same with or without it.
// Internal to the generator (namespace gen).
#pragma once

#include "core/catalog/category_table.h"
#include "core/common/rng.h"
#include "sim/house/furnish.h"

namespace cogddn::sim::gen {

// The share of small objects inside closed receptacles in ProcTHOR's houses, measured on the
// six real houses in ../shared/data/procthor (houses_20 x4, klbr, house_100): 6 of 162
// pickupable objects, 5 in fridges and 1 in a box (docs/generator.md says how).
inline constexpr double kProcThorEnclosedShare = 6.0 / 162.0;

// Adds objects inside the house's fridges and boxes (the closed receptacles ProcTHOR fills)
// until they are about `share` of all small objects: the count is drawn with that
// expectation, and one that does not fit is drawn again (four times at most). Each goes into
// one of them drawn at random, its category as often as
// ProcTHOR's receptacle table has it there (eggs, lettuce, tomatoes... in a fridge; a ball, a
// cup or a pencil in a box), wholly inside the receptacle's box. Returns how many.
int enclose_small_objects(Furnishing& f, core::Rng& rng, const core::CategoryTable& table,
                          double share);

}  // namespace cogddn::sim::gen
