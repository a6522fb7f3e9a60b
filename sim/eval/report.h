// `cogddn report`: one Markdown page about an evaluation folder (or a table folder) with
// PNG images beside it: the results tables, the reflection curves, NSR per goal category,
// and for a few failed episodes a strip of their frames and their top-down trajectory
// (replayed with the evaluation's configuration, so they show what really happened).
#pragma once

#include <string>

#include "core/common/result.h"

namespace cogddn::sim {

struct ReportSpec {
  int failed_episodes = 3;   // how many failures to replay and draw
  int frames_per_strip = 8;  // frames shown per failure, evenly spaced over the episode
  int frame_px = 180;        // side of each frame in the strip
};

// Writes report_dir/report.md and its images; returns the page's path. `run_dir` is an
// `eval --out` folder, or a `--table` folder (the table, then the details of its CogDDN row).
core::Result<std::string> write_report(const std::string& run_dir, const std::string& report_dir,
                                       const ReportSpec& spec = {});

}  // namespace cogddn::sim
