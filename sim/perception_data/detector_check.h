// Loading a learned detector for this build's houses: the model folder (the shipped one by
// default) and what differs between what it was trained on and what runs now (generator
// version, category table), for the caller to show.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/perception/learned_detector.h"

namespace cogddn::sim {

// SHA-256 of the category table this build reads (assets/categories.json).
std::string category_table_sha256();

struct CheckedDetector {
  std::shared_ptr<const core::DetectorModel> model;
  std::vector<std::string> differences;  // fingerprint_differences against this build
};

// `dir` "" = core::builtin_detector_dir(). `hidden_objects` false runs version 1's houses.
core::Result<CheckedDetector> load_checked_detector(const std::string& dir,
                                                    bool hidden_objects = true);

}  // namespace cogddn::sim
