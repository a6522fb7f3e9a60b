// 3D robot perception (the CogDDN loop's step 2): the detections O_a of one observation.
// Oracle mode boxes every visible object, door and window from the frame's depth and
// segmentation, exactly as the paper made its labels; noisy mode adds the seeded error model
// of noise_model.h; learned mode runs the trained detector on the RGB image (and, in the
// rgbd modality, places its boxes in 3D from the depth inside them). Walls, floors and
// ceilings are never detections.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/catalog/category_table.h"
#include "core/env/frame.h"
#include "core/perception/detection.h"
#include "core/perception/free_space.h"
#include "core/perception/learned_detector.h"
#include "core/perception/noise_model.h"
#include "core/perception/perception_spec.h"

namespace cogddn::core {

// Exact detections of the labelled Object/Door/Window instances in the frame, in ascending
// instance id order: tight 2D box, the minimal box of the point cloud (box_fit.h), the
// distance and bearing of its centre. Pixels whose id has no label are ignored, and so is an
// instance none of whose pixels has a finite depth.
std::vector<Detection> oracle_detections(const Observation& obs);

// What perception gives for one frame: the detections, and the free floor ahead when
// perception measured it itself (learned rgb: the network's free-space head). Without it the
// caller takes the free floor from depth (free_space.h).
struct Percept {
  std::vector<Detection> detections;
  std::optional<FreeSpaceProfile> free_space;
};

class Perception {
 public:
  // The spec must pass validate() and, for learned, its model must load
  // (std::invalid_argument otherwise); use create() for specs that come from users.
  Perception(PerceptionSpec spec, const CategoryTable& table = CategoryTable::builtin());
  static Result<Perception> create(PerceptionSpec spec,
                                   const CategoryTable& table = CategoryTable::builtin());

  // Detections of one observation; none when it has no frame. Deterministic for
  // (spec.seed, frame_key): pass something unique per frame, e.g. episode hash ^ step.
  // noisy's misses of an instance agree over consecutive steps (obs.step) of one
  // sequence_key (the episode); without one every frame is its own sequence.
  // Learned and invented detections have no instance id (0), and no agent may read noisy's
  // (they are the renderer's): a caller that needs tracks associates them
  // (track_association.h).
  std::vector<Detection> detect(const Observation& obs, uint64_t frame_key) const;
  Percept perceive(const Observation& obs, uint64_t frame_key) const;
  Percept perceive(const Observation& obs, uint64_t frame_key, uint64_t sequence_key) const;

  const PerceptionSpec& spec() const { return spec_; }

 private:
  PerceptionSpec spec_;
  NoiseModel noise_;
  // learned: the network (copies of this Perception share it; use them on one thread)
  std::shared_ptr<LearnedDetector> learned_;
};

// The model in `dir` ("" = the shipped one), read once per process and shared.
Result<std::shared_ptr<const DetectorModel>> shared_detector_model(const std::string& dir);

}  // namespace cogddn::core
