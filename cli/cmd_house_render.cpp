// cogddn house render: one camera view (RGB, depth, instance ids) or the top-down map of a
// house, or a contact sheet of views from reachable poses, as a PNG.
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "sim/house/house_ref.h"
#include "sim/nav/astar.h"
#include "sim/nav/occupancy.h"
#include "sim/render/contact_sheet.h"
#include "sim/render/frame_images.h"
#include "sim/render/mesh_library.h"
#include "sim/render/osmesa_context.h"
#include "sim/render/renderer.h"
#include "sim/render/topdown.h"
#include "sim/render/view_poses.h"

namespace cogddn::cli {

namespace {

struct RenderOptions {
  std::string ref;
  std::string pose;
  std::string kind = "rgb";
  std::string output;
  int size = 300;
  double fov_deg = 90;
  std::string asset_db;
  size_t contact_sheet = 0;
  bool no_models = false;
  std::vector<std::string> highlight;
  bool path_to_goal = false;
};

sim::AssetResolver resolver_for(const std::string& asset_db) {
  if (asset_db.empty()) return sim::AssetResolver();
  auto db = sim::AssetDatabase::load(asset_db);
  if (!db) throw CommandError{db.error().message()};
  return sim::AssetResolver(core::CategoryTable::builtin(),
                            std::make_shared<sim::AssetDatabase>(std::move(db).value()));
}

// "x,z,yaw,pitch" with yaw and pitch in whole degrees.
core::Pose parse_pose(const std::string& text) {
  const std::string form =
      "--pose: expected x,z,yaw,pitch (metres, whole degrees), e.g. 2.5,3,90,30; got \"" + text +
      "\"";
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, ',');) parts.push_back(part);
  if (parts.size() != 4) throw CommandError{form};
  double v[4];
  for (int i = 0; i < 4; ++i) {
    size_t used = 0;
    try {
      v[i] = std::stod(parts[size_t(i)], &used);
    } catch (const std::exception&) {
      throw CommandError{form};
    }
    if (used != parts[size_t(i)].size() || !std::isfinite(v[i])) throw CommandError{form};
  }
  if (v[2] != std::round(v[2]) || v[3] != std::round(v[3])) throw CommandError{form};
  if (std::abs(v[3]) >= 90)
    throw CommandError{"--pose: pitch must lie strictly between -90 and 90"};
  core::Pose pose;
  pose.position = {v[0], v[1]};
  pose.yaw_deg = core::wrap_yaw(int(v[2]));
  pose.horizon_deg = int(v[3]);
  return pose;
}

core::Pose default_pose(const sim::House& house) {
  if (auto start = house.agent_start()) return *start;
  auto poses = sim::reachable_view_poses(house, {1, 0, {0}, 30});
  if (poses.empty())
    throw CommandError{house.source +
                       ": no --pose given, no metadata.agent, and no free space to stand in"};
  return poses.front();
}

void write(const core::Image& image, const std::string& path) {
  if (auto st = core::write_png(image, path); !st) throw CommandError{st.error().message()};
  std::printf("wrote %s (%dx%d)\n", path.c_str(), image.width, image.height);
}

// The agent, the objects of the highlighted categories, and on request the shortest path
// from the agent to within 1.5 m of the nearest of them (the path SPL measures against).
sim::TopdownOverlay topdown_overlay(const sim::House& house, const core::Pose& pose,
                                    const RenderOptions& o) {
  sim::TopdownOverlay overlay;
  overlay.agent = pose;
  std::vector<core::Vec2> goals;
  for (const std::string& category : o.highlight) {
    if (!core::CategoryTable::builtin().find(category))
      throw CommandError{"--highlight: \"" + category + "\" is not one of the 109 categories"};
    for (size_t i = 0; i < house.objects.size(); ++i)
      if (house.objects[i].category == category) {
        overlay.goal_objects.push_back(i);
        goals.push_back(house.objects[i].position.xz());
      }
  }
  if (o.path_to_goal) {
    if (goals.empty())
      throw CommandError{"--path-to-goal: no object of the --highlight categories in the house"};
    const sim::Occupancy occ = sim::Occupancy::build(house);
    const sim::ShortestPath path = sim::shortest_path_to_any(occ, pose.position, goals, 1.5);
    if (!path.found())
      throw CommandError{"--path-to-goal: no path from " + core::to_string(pose) + " to a goal"};
    overlay.trajectory = path.points;
    std::printf("shortest path to a goal: %.2f m\n", path.length_m);
  }
  return overlay;
}

void run(const RenderOptions& o) {
  auto house = sim::load_house_ref(o.ref, resolver_for(o.asset_db));
  if (!house) throw CommandError{house.error().message()};
  const core::Pose pose = o.pose.empty() ? default_pose(*house) : parse_pose(o.pose);

  if (o.kind == "topdown") {
    if (o.contact_sheet > 0)
      throw CommandError{"--contact-sheet draws camera views; --kind topdown is one map"};
    write(sim::render_topdown(*house, topdown_overlay(*house, pose, o)), o.output);
    return;
  }
  if (!o.highlight.empty() || o.path_to_goal)
    throw CommandError{"--highlight and --path-to-goal belong to --kind topdown"};
  const sim::FrameKind kind = o.kind == "depth" ? sim::FrameKind::Depth
                              : o.kind == "ids" ? sim::FrameKind::Ids
                                                : sim::FrameKind::Rgb;
  const core::CategoryTable& table = core::CategoryTable::builtin();
  auto meshes =
      o.no_models ? sim::MeshLibrary::primitives_only(table) : sim::MeshLibrary::load({}, table);
  auto context = sim::OsMesaContext::create();
  if (!context) throw CommandError{context.error().message()};
  sim::CameraSpec camera;
  camera.width = camera.height = o.size;
  camera.fov_deg = o.fov_deg;
  auto renderer = sim::Renderer::create(*house, *meshes, *context, camera, table);
  if (!renderer) throw CommandError{renderer.error().message()};

  if (o.contact_sheet > 0) {
    auto sheet = sim::render_contact_sheet(**renderer, *house, o.contact_sheet, kind);
    if (!sheet) throw CommandError{sheet.error().message()};
    write(*sheet, o.output);
    return;
  }
  auto frame = (*renderer)->render(pose);
  if (!frame) throw CommandError{frame.error().message()};
  std::printf("%s: %s, %zu of %zu triangles drawn\n", house->source.c_str(),
              core::to_string(pose).c_str(), (*renderer)->last_stats().triangles,
              (*renderer)->scene_triangles());
  write(sim::frame_image(*frame, kind), o.output);
}

}  // namespace

void add_house_render_commands(CLI::App& house) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* cmd =
      house.add_subcommand("render", "Render a camera view, the top-down map, or a contact sheet");
  cmd->add_option("house", o->ref,
                  "House file (.json), collection.jsonl[.gz]#index, or gen:<seed>[:<rooms>]")
      ->required();
  cmd->add_option("--pose", o->pose,
                  "x,z,yaw,pitch (pitch > 0 looks down); default: the house's agent start, else a "
                  "reachable pose");
  cmd->add_option("--kind", o->kind, "What to draw")
      ->check(CLI::IsMember({"rgb", "depth", "ids", "topdown"}))
      ->capture_default_str();
  cmd->add_option("-o,--output", o->output, "PNG to write")->required();
  cmd->add_option("--size", o->size, "Image width and height in pixels")
      ->check(CLI::Range(16, 4096))
      ->capture_default_str();
  cmd->add_option("--fov", o->fov_deg, "Vertical field of view, degrees")
      ->check(CLI::Range(10.0, 170.0))
      ->capture_default_str();
  cmd->add_option("--asset-db", o->asset_db, "ProcTHOR asset-database.json for types and sizes");
  cmd->add_option("--contact-sheet", o->contact_sheet,
                  "Render a grid of N views from reachable poses instead")
      ->check(CLI::Range(1, 64));
  cmd->add_flag("--no-models", o->no_models, "Draw every object with its procedural primitive");
  cmd->add_option("--highlight", o->highlight,
                  "Topdown: highlight the objects of this category (repeatable)");
  cmd->add_flag(
      "--path-to-goal", o->path_to_goal,
      "Topdown: draw the shortest path from the pose to within 1.5 m of a highlighted object");
  cmd->callback([o] { run(*o); });
}

}  // namespace cogddn::cli
