// Everything the simulator knows about one house, built once and shared by the runs in it:
// the house, its occupancy and its oracle. Renderers (one per GL context) come on top.
#pragma once

#include <memory>
#include <string>

#include "core/common/result.h"
#include "sim/env/sim_environment.h"
#include "sim/house/asset_resolver.h"
#include "sim/house/house.h"
#include "sim/nav/house_oracle.h"
#include "sim/nav/occupancy.h"
#include "sim/render/mesh_library.h"
#include "sim/render/osmesa_context.h"

namespace cogddn::sim {

struct World {
  std::shared_ptr<const House> house;
  std::shared_ptr<const Occupancy> occupancy;
  std::shared_ptr<const HouseOracle> oracle;
};

// A world for a house reference ("gen:17", "a.json", "b.jsonl.gz#3"); errors name the house.
core::Result<World> load_world(const std::string& house_ref, const AssetResolver& assets,
                               const core::AgentSpec& agent = {});
World make_world(House house, const AssetResolver& assets, const core::AgentSpec& agent = {});

struct RenderSetup {
  std::shared_ptr<const MeshLibrary> meshes;
  CameraSpec camera;
  OsMesaSpec gl;
};

// An environment on its own headless GL context (one per session or evaluation worker).
core::Result<std::unique_ptr<SimEnvironment>> make_environment(const World& world,
                                                               const RenderSetup& setup,
                                                               const core::AgentSpec& agent = {});

// The start pose a run uses when none is given: the house's metadata.agent pose when it is
// free, else a sampled reachable pose (deterministic for the seed).
core::Result<core::Pose> default_start(const World& world, uint64_t seed);

}  // namespace cogddn::sim
