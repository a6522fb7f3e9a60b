#include "web/overlays.h"

#include <algorithm>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "sim/render/frame_images.h"
#include "sim/render/topdown.h"

namespace cogddn::web {

namespace {

// Colours in RGB order: the Mat below holds the project's RGB pixels.
const cv::Scalar kPlain(90, 200, 255);
const cv::Scalar kMatched(255, 176, 0);
const cv::Scalar kSelected(40, 220, 90);
const cv::Scalar kInk(15, 15, 20);
const cv::Scalar kTruePositive(60, 210, 90);
const cv::Scalar kFalsePositive(235, 60, 60);
const cv::Scalar kMiss(255, 150, 30);

void draw_label(cv::Mat& m, const std::string& text, cv::Point corner, const cv::Scalar& colour) {
  const int font = cv::FONT_HERSHEY_SIMPLEX;
  const double size = 0.42;
  int baseline = 0;
  const cv::Size t = cv::getTextSize(text, font, size, 1, &baseline);
  int x = std::clamp(corner.x, 0, std::max(0, m.cols - t.width - 4));
  int y = corner.y - t.height - 5 < 0 ? corner.y + t.height + 6 : corner.y;
  cv::rectangle(m, {x, y - t.height - 5}, {x + t.width + 4, y + 1}, colour, cv::FILLED);
  cv::putText(m, text, {x + 2, y - 3}, font, size, kInk, 1, cv::LINE_AA);
}

cv::Mat scaled_rgb(const core::Frame& frame, int scale) {
  const core::Image rgb = sim::rgb_image(frame);
  if (rgb.empty()) return {};
  cv::Mat src(rgb.height, rgb.width, CV_8UC3, const_cast<uint8_t*>(rgb.pixels.data()));
  cv::Mat m;
  cv::resize(src, m, {rgb.width * scale, rgb.height * scale}, 0, 0, cv::INTER_LINEAR);
  return m;
}

core::Image image_of(const cv::Mat& m) {
  core::Image out(m.cols, m.rows, 3);
  for (int y = 0; y < m.rows; ++y) std::copy_n(m.ptr<uint8_t>(y), size_t(m.cols) * 3, out.at(0, y));
  return out;
}

}  // namespace

core::Image detections_overlay(const core::Frame& frame, const core::StepRecord& record,
                               int scale) {
  scale = std::max(1, scale);
  cv::Mat m = scaled_rgb(frame, scale);
  if (m.empty()) return {};

  std::vector<bool> matched(record.detections.size(), false);
  for (const core::Match& x : record.matched)
    if (x.detection < matched.size()) matched[x.detection] = true;
  // Plain boxes first so matched ones are drawn on top.
  for (int pass = 0; pass < 2; ++pass)
    for (size_t i = 0; i < record.detections.size(); ++i) {
      if (matched[i] != (pass == 1)) continue;
      const core::Detection& d = record.detections[i];
      const cv::Point a(d.box.x0 * scale, d.box.y0 * scale),
          b(d.box.x1 * scale - 1, d.box.y1 * scale - 1);
      const cv::Scalar& colour = matched[i] ? kMatched : kPlain;
      cv::rectangle(m, a, b, colour, matched[i] ? 3 : 1, cv::LINE_AA);
      char text[96];
      std::snprintf(text, sizeof text, "%s %.1fm", d.category.c_str(), d.distance_m);
      draw_label(m, text, a, colour);
    }
  if (record.selected_box) {
    const core::PixelBox& s = *record.selected_box;
    cv::rectangle(m, {s.x0 * scale, s.y0 * scale}, {s.x1 * scale - 1, s.y1 * scale - 1}, kSelected,
                  2, cv::LINE_AA);
    draw_label(m, "Done", {s.x0 * scale, s.y1 * scale + 16}, kSelected);
  }

  return image_of(m);
}

core::Image truth_overlay(const core::Frame& frame, const std::vector<core::TruthItem>& items,
                          int scale) {
  scale = std::max(1, scale);
  cv::Mat m = scaled_rgb(frame, scale);
  if (m.empty()) return {};
  for (const core::TruthItem& t : items) {
    using Kind = core::TruthItem::Kind;
    const cv::Scalar& colour = t.kind == Kind::TruePositive    ? kTruePositive
                               : t.kind == Kind::FalsePositive ? kFalsePositive
                                                               : kMiss;
    const cv::Point a(t.box.x0 * scale, t.box.y0 * scale),
        b(t.box.x1 * scale - 1, t.box.y1 * scale - 1);
    cv::rectangle(m, a, b, colour, t.kind == Kind::Miss ? 1 : 2, cv::LINE_AA);
    draw_label(m, core::truth_label(t), a, colour);
  }
  return image_of(m);
}

}  // namespace cogddn::web
