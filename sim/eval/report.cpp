#include "sim/eval/report.h"

#include <algorithm>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <set>

#include "core/common/file_write.h"
#include "core/eval/aggregate.h"
#include "core/eval/table_format.h"
#include "sim/eval/plots.h"
#include "sim/eval/replay.h"
#include "sim/eval/summary.h"
#include "sim/render/contact_sheet.h"

namespace cogddn::sim {

namespace fs = std::filesystem;

namespace {

core::Image resized(const core::Image& img, int side) {
  cv::Mat src(img.height, img.width, CV_8UC3, const_cast<uint8_t*>(img.pixels.data()));
  core::Image out(side, side, 3);
  cv::Mat dst(side, side, CV_8UC3, out.pixels.data());
  cv::resize(src, dst, dst.size(), 0, 0, cv::INTER_AREA);
  return out;
}

std::string slug(const std::string& id) {
  std::string s = id;
  for (char& c : s)
    if (c == '/') c = '_';
  return s;
}

// Failures to show: one of each reason first, then more in episode order.
std::vector<const core::EpisodeResult*> pick_failures(
    const std::vector<core::EpisodeResult>& results, int count) {
  std::vector<const core::EpisodeResult*> out;
  std::set<std::string> reasons;
  for (const core::EpisodeResult& r : results)
    if (!r.navigation_success && int(out.size()) < count && reasons.insert(r.failure).second)
      out.push_back(&r);
  for (const core::EpisodeResult& r : results)
    if (!r.navigation_success && int(out.size()) < count &&
        std::find(out.begin(), out.end(), &r) == out.end())
      out.push_back(&r);
  std::sort(out.begin(), out.end(), [](const core::EpisodeResult* a, const core::EpisodeResult* b) {
    return a->episode.index < b->episode.index;
  });
  return out;
}

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

core::Result<std::string> failure_section(const EvalDir& eval, const core::EpisodeResult& r,
                                          const std::string& report_dir, const ReportSpec& spec) {
  const std::string rel = "episodes/" + slug(r.episode.spec.id);
  const std::string dir = report_dir + "/" + rel;
  std::error_code ec;
  fs::remove_all(dir, ec);
  auto replay = replay_episode(eval, r.episode.spec.id, dir);
  if (!replay) return replay.error();
  const auto& records = replay->records;
  std::vector<core::Image> tiles;
  std::vector<std::string> captions;
  const int n = int(records.size());
  const int shown = std::min(spec.frames_per_strip, std::max(n, 1));
  for (int k = 0; k < shown && n > 0; ++k) {
    const int i = shown == 1 ? 0 : int(std::lround(double(k) * double(n - 1) / double(shown - 1)));
    char name[32];
    std::snprintf(name, sizeof name, "/frames/%04d.png", records[size_t(i)].step);
    auto frame = core::read_png(dir + name);
    if (!frame) continue;
    tiles.push_back(resized(*frame, spec.frame_px));
    const auto& rec = records[size_t(i)];
    captions.push_back("step " + std::to_string(rec.step) + ": " +
                       (rec.action ? std::string(core::action_name(*rec.action)) : "-"));
  }
  if (!tiles.empty())
    if (auto s =
            core::write_png(tile_images(tiles, int(tiles.size()), captions), dir + "/strip.png");
        !s)
      return s.error();
  char line[256];
  std::snprintf(line, sizeof line,
                "%d steps, path %.2f m, shortest %.2f m, nearest goal at the end %.2f m",
                replay->result.steps, replay->result.path_length_m,
                replay->result.shortest_length_m, replay->result.nearest_goal_m);
  std::string md = "### " + r.episode.spec.id + ": " + r.failure + "\n\n";
  md += "House `" + r.episode.spec.house + "`, demand \"" + r.episode.spec.demand + "\", goals " +
        join(r.episode.spec.goal_categories) + ". " + line + ".";
  if (!replay->matches_recorded) md += " **The replay differs from the evaluation's result.**";
  md += " Run directory: `" + rel + "` (open it in the studio).\n\n";
  md += "![frames](" + rel + "/strip.png)\n\n![trajectory](" + rel + "/topdown.png)\n\n";
  return md;
}

}  // namespace

core::Result<std::string> write_report(const std::string& run_dir, const std::string& report_dir,
                                       const ReportSpec& spec) {
  std::error_code ec;
  if (!fs::is_directory(run_dir, ec)) return core::Error{run_dir, "no such folder"};
  fs::create_directories(report_dir, ec);
  if (ec) return core::Error{report_dir, "cannot create: " + ec.message()};
  std::string md;
  std::string detail_dir = run_dir;
  if (fs::exists(run_dir + "/table.json")) {
    auto table = core::read_json_file(run_dir + "/table.json");
    if (!table) return table.error();
    auto text = core::read_text_file(run_dir + "/table.md");
    if (!text) return text.error();
    md += *text + "\n";
    std::string chosen;
    for (const core::Json& row : (*table)["rows"])
      if (row.value("applicable", false) && (chosen.empty() || row.value("key", "") == "cogddn"))
        chosen = row.value("dir", "");
    if (chosen.empty()) return core::Error{run_dir, "the table has no row that ran"};
    detail_dir =
        fs::exists(chosen) ? chosen : run_dir + "/rows/" + fs::path(chosen).filename().string();
  }
  auto eval = read_eval_dir(detail_dir);
  if (!eval) return eval.error();
  if (eval->results.empty())
    return core::Error{detail_dir + "/results.jsonl", "no results to report"};
  const core::EvalMetrics m = core::aggregate(eval->results);
  SummaryInputs in;
  in.config = eval->config;
  in.results = eval->results;
  const core::TableRow row = summary_row(in, m);
  std::vector<std::string> cells;
  for (const auto& [cell, _] : m.cells) cells.push_back(cell);

  md += "# " + row.method + "\n\n";
  if (eval->summary.is_object()) {
    const core::Json& p = eval->summary.value("provenance", core::Json::object());
    md += "Evaluation folder `" + detail_dir + "`: " + std::to_string(eval->results.size()) +
          " episodes, state " + eval->summary.value("state", std::string("unknown")) + ", source " +
          p.value("git_commit", std::string("unknown")) + ", renderer " +
          p.value("gl_renderer", std::string("unknown")) + ".\n\n";
  }
  md += "## Results\n\n" + core::table_markdown({row}, cells) + "\n" +
        core::intervals_markdown({row}, cells) + "\n";
  if (m.rounds.size() > 1 || eval->config.reflection_rounds > 0) {
    if (auto s = core::write_png(plot_reflection_rounds(m.rounds, row.method),
                                 report_dir + "/reflection.png");
        !s)
      return s.error();
    md += "## Reflection rounds\n\n" + core::rounds_markdown(m.rounds) +
          "\n![reflection](reflection.png)\n\n";
  }
  if (auto s = core::write_png(
          plot_category_success(m.by_category, "NSR per goal category: " + row.method),
          report_dir + "/categories.png");
      !s)
    return s.error();
  md +=
      "## Success per goal category\n\nThe category each episode drew (present in its house); bars "
      "are NSR, lines "
      "its 95 % interval.\n\n![categories](categories.png)\n\n";

  const auto failures = pick_failures(eval->results, spec.failed_episodes);
  if (!failures.empty()) {
    md +=
        "## Failed episodes\n\nReplayed with the evaluation's configuration and knowledge-base "
        "snapshot.\n\n";
    for (const core::EpisodeResult* r : failures) {
      auto section = failure_section(*eval, *r, report_dir, spec);
      if (!section) return section.error().within(r->episode.spec.id);
      md += *section;
    }
  }
  const std::string page = report_dir + "/report.md";
  if (auto s = core::write_file_atomic(page, md); !s) return s.error();
  return page;
}

}  // namespace cogddn::sim
