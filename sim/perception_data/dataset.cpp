#include "sim/perception_data/dataset.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/catalog/category_table.h"
#include "core/common/clock.h"
#include "core/common/file_write.h"
#include "core/common/image.h"
#include "core/common/rng.h"
#include "core/loop/step_record.h"
#include "core/reason/openai/request_hash.h"
#include "sim/env/run_factory.h"
#include "sim/house/house_ref.h"
#include "sim/nav/start_poses.h"
#include "sim/perception_data/detector_check.h"
#include "sim/perception_data/frame_labels.h"
#include "sim/render/frame_images.h"

namespace cogddn::sim {

namespace fs = std::filesystem;

namespace {

constexpr const char* kSplits[] = {"train", "val", "test"};

std::string house_of(const DatasetSpec& spec, uint64_t seed) {
  return with_hidden_objects("gen:" + std::to_string(seed), spec.hidden_objects);
}

core::Status validate(const DatasetSpec& spec) {
  if (spec.last_seed < spec.first_seed) return core::Error{"scenes", "the range runs backwards"};
  if (spec.first_seed <= spec.unseen_last && spec.unseen_first <= spec.last_seed)
    return core::Error{
        "scenes", "gen:" + std::to_string(spec.first_seed) + "-" + std::to_string(spec.last_seed) +
                      " overlaps the unseen scene split gen:" + std::to_string(spec.unseen_first) +
                      "-" + std::to_string(spec.unseen_last) + ": train only on seen houses"};
  if (spec.last_seed - spec.first_seed < 9)
    return core::Error{"scenes", "needs at least 10 houses for a 70/10/20 split by house"};
  if (spec.frames < 1) return core::Error{"frames", "must be at least 1"};
  if (spec.image_px < 32 || spec.image_px > 1024)
    return core::Error{"size", "frames are 32 to 1024 pixels square"};
  if (spec.frames_per_walk < 1) return core::Error{"frames_per_walk", "must be at least 1"};
  if (spec.out_dir.empty()) return core::Error{"out", "needs an output folder"};
  if (fs::exists(spec.out_dir + "/dataset.json"))
    return core::Error{spec.out_dir, "already holds a dataset; choose another folder"};
  return core::Ok{};
}

// MoveAhead most often, then turns, then looks: a walk's frames stay on the floor plan.
core::Action random_action(core::Rng& rng) {
  static const double weights[] = {5, 2, 2, 1, 1};
  static const core::Action actions[] = {core::Action::MoveAhead, core::Action::RotateLeft,
                                         core::Action::RotateRight, core::Action::LookUp,
                                         core::Action::LookDown};
  return actions[rng.weighted(weights)];
}

struct Walk {
  uint64_t house = 0;
  int index = 0;  // its draw order, which seeds it
  int frames = 0;
};

}  // namespace

std::map<uint64_t, std::string> split_houses(const DatasetSpec& spec) {
  std::vector<uint64_t> houses;
  for (uint64_t s = spec.first_seed; s <= spec.last_seed; ++s) houses.push_back(s);
  core::Rng rng(core::derive_seed(spec.seed, core::hash_string("dataset split")));
  rng.shuffle(std::span<uint64_t>(houses));
  const size_t n = houses.size(), train = n * 7 / 10, val = n / 10;
  std::map<uint64_t, std::string> out;
  for (size_t i = 0; i < n; ++i)
    out[houses[i]] = i < train ? "train" : i < train + val ? "val" : "test";
  return out;
}

core::Status walk_frames(const DatasetSpec& spec, const FrameVisitor& visit) {
  RunFactorySpec fspec;
  fspec.mesh_models = spec.mesh_models;
  fspec.camera.width = fspec.camera.height = spec.image_px;
  fspec.single_threaded_gl = true;
  fspec.asset_db = spec.asset_db;
  auto factory = RunFactory::create(fspec);
  if (!factory) return factory.error();

  // Walks drawn first, then run house by house: one renderer per house.
  core::Rng draw(core::derive_seed(spec.seed, core::hash_string("dataset walks")));
  std::vector<Walk> walks;
  for (int left = spec.frames, k = 0; left > 0; ++k) {
    const int n = std::min(left, spec.frames_per_walk);
    const uint64_t houses = spec.house_refs.empty() ? spec.last_seed - spec.first_seed + 1
                                                    : uint64_t(spec.house_refs.size());
    walks.push_back({(spec.house_refs.empty() ? spec.first_seed : 0) + draw.below(houses), k, n});
    left -= n;
  }
  std::stable_sort(walks.begin(), walks.end(),
                   [](const Walk& a, const Walk& b) { return a.house < b.house; });
  StartPoseSpec starts;
  starts.horizons_deg = {-30, 0, 30, 60};
  for (size_t w = 0; w < walks.size();) {
    const uint64_t house = walks[w].house;
    const std::string ref =
        spec.house_refs.empty() ? house_of(spec, house) : spec.house_refs[size_t(house)];
    auto world = (*factory)->world(ref);
    if (!world) return world.error();
    auto env = make_environment(*world, RenderSetup{(*factory)->meshes(), fspec.camera, {true}});
    if (!env) return env.error().within(ref);
    std::vector<std::string> present;
    for (const Object& o : world->house->objects)
      if (!o.enclosed) present.push_back(o.category);
    for (; w < walks.size() && walks[w].house == house; ++w) {
      core::Rng rng(core::derive_seed(spec.seed, uint64_t(walks[w].index)));
      auto start = sample_start_poses(*world->occupancy, rng.next_u64(), 1, starts);
      if (!start || start->empty()) return core::Error{ref, "no free floor to start a walk"};
      (*env)->reset(start->front());
      std::vector<core::Action> plan;
      if (rng.chance(0.5) && !present.empty())
        plan = world->oracle->expert_plan(start->front(), {present[rng.below(present.size())]});
      std::reverse(plan.begin(), plan.end());  // popped from the back
      for (int f = 0; f < walks[w].frames; ++f) {
        if (auto ok = visit((*env)->observe(), house, ref, walks[w].index); !ok) return ok;
        core::Action next = random_action(rng);
        if (!plan.empty()) {
          next = plan.back();
          plan.pop_back();
        }
        // A walk that runs into something turns away instead of standing still.
        if (!(*env)->act(next).success)
          (*env)->act(rng.chance(0.5) ? core::Action::RotateLeft : core::Action::RotateRight);
      }
    }
  }
  return core::Ok{};
}

core::Result<DatasetReport> write_perception_dataset(const DatasetSpec& spec,
                                                     const DatasetProgress& progress) {
  if (auto ok = validate(spec); !ok) return ok.error();
  const auto t0 = core::SteadyClock::now();
  std::error_code ec;
  for (const char* split : kSplits) fs::create_directories(spec.out_dir + "/images/" + split, ec);
  if (ec) return core::Error{spec.out_dir, "cannot create the image folders: " + ec.message()};
  const std::map<uint64_t, std::string> splits = split_houses(spec);
  const std::string labels_path = spec.out_dir + "/labels.jsonl";
  std::ofstream labels(labels_path, std::ios::binary | std::ios::trunc);
  if (!labels) return core::Error{labels_path, "cannot write"};
  DatasetReport report;
  auto walked = walk_frames(
      spec,
      [&](const core::Observation& obs, uint64_t house, const std::string& ref,
          int) -> core::Status {
        const std::string split = splits.at(house);
        char name[64];
        std::snprintf(name, sizeof name, "images/%s/%06d.png", split.c_str(), report.frames);
        if (auto ok = core::write_png(rgb_image(*obs.frame), spec.out_dir + "/" + name); !ok)
          return ok.error();
        const FrameLabels fl = label_frame(obs);
        core::Json line = frame_labels_to_json(fl);
        line["id"] = report.frames;
        line["image"] = name;
        line["split"] = split;
        line["house"] = ref;
        line["pose"] = core::pose_to_json(obs.pose);
        line["camera_height_m"] = obs.camera_height_m;
        labels << line.dump() << "\n";
        report.objects += long(fl.objects.size());
        ++report.frames_per_split[split];
        ++report.frames;
        if (progress) progress(report.frames);
        return core::Ok{};
      });
  if (!walked) return walked.error();
  labels.close();
  if (!labels) return core::Error{labels_path, "write failed"};

  core::Json split_json = core::Json::object();
  for (const auto& [seed, split] : splits) split_json[split].push_back(house_of(spec, seed));
  const core::Json manifest = {
      {"format", "cogddn-perception-dataset"},
      {"version", 1},
      {"scenes", "gen:" + std::to_string(spec.first_seed) + "-" + std::to_string(spec.last_seed)},
      {"hidden_objects", spec.hidden_objects},
      {"generator_version", spec.hidden_objects ? kGeneratorVersion : 1},
      {"seed", spec.seed},
      {"frames", report.frames},
      {"frames_per_walk", spec.frames_per_walk},
      {"objects", report.objects},
      {"frames_per_split", report.frames_per_split},
      {"image_px", spec.image_px},
      {"fov_deg", CameraSpec{}.fov_deg},
      {"meshes", spec.mesh_models},
      {"category_table_sha256", category_table_sha256()},
      {"free_floor_bins", kFreeFloorBins},
      {"free_floor_max_m", kFreeFloorMaxM},
      {"splits", split_json}};
  if (auto ok = core::write_file_atomic(spec.out_dir + "/dataset.json", manifest.dump(1) + "\n");
      !ok)
    return ok.error();
  report.wall_s = core::ms_since(t0) / 1000;
  return report;
}

core::Status export_coco(const std::string& dataset_dir, const std::string& split,
                         const std::string& out_path) {
  const std::string path = dataset_dir + "/labels.jsonl";
  std::ifstream in(path);
  if (!in) return core::Error{path, "cannot read (is this a dataset folder?)"};
  auto manifest = core::read_json_file(dataset_dir + "/dataset.json");
  if (!manifest) return manifest.error();
  const int px = manifest->value("image_px", 0);
  core::Json images = core::Json::array(), annotations = core::Json::array(),
             categories = core::Json::array();
  for (const core::Category& c : core::CategoryTable::builtin().all())
    categories.push_back({{"id", c.index + 1}, {"name", c.name}});
  long next_annotation = 1, line_no = 0;
  for (std::string text; std::getline(in, text);) {
    ++line_no;
    core::Json frame;
    try {
      frame = core::Json::parse(text);
    } catch (const core::Json::exception& e) {
      return core::Error{path + ":" + std::to_string(line_no), e.what()};
    }
    if (!split.empty() && frame.value("split", "") != split) continue;
    const long image_id = frame["id"].get<long>() + 1;
    images.push_back(
        {{"id", image_id}, {"file_name", frame["image"]}, {"width", px}, {"height", px}});
    for (const core::Json& o : frame["objects"]) {
      const int x0 = o["box"][0], y0 = o["box"][1], x1 = o["box"][2], y1 = o["box"][3];
      annotations.push_back({{"id", next_annotation++},
                             {"image_id", image_id},
                             {"category_id", o["category_index"].get<int>() + 1},
                             {"bbox", {x0, y0, x1 - x0, y1 - y0}},
                             {"area", o["pixels"]},
                             {"iscrowd", 0}});
    }
  }
  const core::Json coco = {{"info",
                            {{"description", "CogDDN Studio perception dataset " + dataset_dir},
                             {"split", split.empty() ? "all" : split}}},
                           {"images", images},
                           {"annotations", annotations},
                           {"categories", categories}};
  return core::write_file_atomic(out_path, coco.dump() + "\n");
}

}  // namespace cogddn::sim
