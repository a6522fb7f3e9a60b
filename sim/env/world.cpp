#include "sim/env/world.h"

#include "sim/house/house_ref.h"
#include "sim/nav/start_poses.h"

namespace cogddn::sim {

World make_world(House house, const AssetResolver& assets, const core::AgentSpec& agent) {
  World w;
  auto shared = std::make_shared<const House>(std::move(house));
  OccupancySpec occ_spec;
  occ_spec.agent_radius_m = agent.body_radius_m;
  auto occ = std::make_shared<const Occupancy>(Occupancy::build(*shared, occ_spec));
  w.oracle = std::make_shared<const HouseOracle>(*shared, *occ, agent, assets);
  w.house = std::move(shared);
  w.occupancy = std::move(occ);
  return w;
}

core::Result<World> load_world(const std::string& house_ref, const AssetResolver& assets,
                               const core::AgentSpec& agent) {
  auto house = load_house_ref(house_ref, assets);
  if (!house) return house.error();
  return make_world(std::move(house).value(), assets, agent);
}

core::Result<std::unique_ptr<SimEnvironment>> make_environment(const World& world,
                                                               const RenderSetup& setup,
                                                               const core::AgentSpec& agent) {
  auto context = OsMesaContext::create(setup.gl);
  if (!context) return context.error();
  auto meshes = setup.meshes;
  MeshLookup lookup = [meshes](const std::string& category, const std::string& id) -> const Mesh& {
    return meshes->mesh_for(category, id);
  };
  auto renderer = Renderer::create(*world.house, lookup, *context, setup.camera);
  if (!renderer) return renderer.error().within(world.house->source);
  return std::make_unique<SimEnvironment>(world.house, world.occupancy, std::move(renderer).value(),
                                          agent);
}

core::Result<core::Pose> default_start(const World& world, uint64_t seed) {
  if (auto start = world.house->agent_start(); start && world.occupancy->is_free(start->position)) {
    core::Pose p = *start;
    p.yaw_deg = core::wrap_yaw(int(std::lround(p.yaw_deg / 30.0)) * 30);
    p.horizon_deg = std::clamp(int(std::lround(p.horizon_deg / 30.0)) * 30, -30, 60);
    return p;
  }
  auto poses = sample_start_poses(*world.occupancy, seed, 1);
  if (!poses) return poses.error().within(world.house->source);
  if (poses->empty()) return core::Error{world.house->source, "no free floor to start on"};
  return poses->front();
}

}  // namespace cogddn::sim
