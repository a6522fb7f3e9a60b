// `cogddn perception dataset`: labelled frames for training the learned detector, rendered
// from agent-like poses in houses of the seen scene split only. Walks start at free poses in
// a house; half follow the A* expert toward a random category present, half take random
// actions (moves most often, turns, looks up and down), so frames cover every horizon and,
// over many walks, every room. Houses are split 70/10/20 into train/val/test by house.
// Deterministic from the seed (one thread, one GL context).
//
// On disk (docs/perception.md): DIR/dataset.json (the manifest), DIR/labels.jsonl (one line
// per frame, frame_labels.h), DIR/images/<split>/<id>.png (RGB).
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "core/common/json_view.h"
#include "core/common/result.h"
#include "core/env/frame.h"

namespace cogddn::sim {

struct DatasetSpec {
  uint64_t first_seed = 0, last_seed = 199;  // houses gen:first..last (the seen split)
  // When set, walks draw from these house references (a folder of ProcTHOR houses, a
  // collection; perception eval only) instead of the generator range.
  std::vector<std::string> house_refs;
  std::string asset_db;  // ProcTHOR's asset-database.json, for ProcTHOR houses
  bool hidden_objects = true;
  // The unseen split the range must not touch (cogddn eval's default).
  uint64_t unseen_first = 100000, unseen_last = 100199;
  int frames = 1000;
  uint64_t seed = 0;
  int image_px = 192;  // square frames
  int frames_per_walk = 20;
  bool mesh_models = true;
  std::string out_dir;
};

struct DatasetReport {
  int frames = 0;
  long objects = 0;
  std::map<std::string, int> frames_per_split;
  double wall_s = 0;
};

// Called after each frame with the frames written so far.
using DatasetProgress = std::function<void(int written)>;

// Writes the dataset; errors name the field (a range that overlaps the unseen split, an
// empty range, an out_dir that already holds a dataset) or the house that failed to load.
core::Result<DatasetReport> write_perception_dataset(const DatasetSpec& spec,
                                                     const DatasetProgress& progress = {});

// Renders the frames of the spec's walks in order (spec.out_dir is not used) and hands each
// to `visit` with the house's seed (its index with house_refs) and reference and the walk's
// index (consecutive frames of one walk are consecutive steps); stops at the first error.
using FrameVisitor = std::function<core::Status(const core::Observation& obs, uint64_t house_seed,
                                                const std::string& house_ref, int walk)>;
core::Status walk_frames(const DatasetSpec& spec, const FrameVisitor& visit);

// The split a house of the range falls in: "train", "val" or "test" (70/10/20 by house, a
// permutation drawn from the seed).
std::map<uint64_t, std::string> split_houses(const DatasetSpec& spec);

// Writes COCO JSON (images, annotations with bbox [x, y, w, h] and area = visible pixels,
// categories = the category table, id = index + 1) for one split ("" = every frame).
core::Status export_coco(const std::string& dataset_dir, const std::string& split,
                         const std::string& out_path);

}  // namespace cogddn::sim
