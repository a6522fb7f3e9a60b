#include "sim/eval/plots.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

namespace cogddn::sim {

namespace {

const cv::Scalar kInk(40, 40, 40), kGrid(225, 225, 225), kWhite(255, 255, 255);
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

void text(cv::Mat& img, const std::string& s, cv::Point at, double scale, cv::Scalar colour = kInk,
          int thickness = 1) {
  cv::putText(img, s, at, kFont, scale, colour, thickness, cv::LINE_AA);
}

int text_width(const std::string& s, double scale, int thickness = 1) {
  int baseline = 0;
  return cv::getTextSize(s, kFont, scale, thickness, &baseline).width;
}

core::Image to_image(const cv::Mat& bgr) {
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  core::Image out(rgb.cols, rgb.rows, 3);
  for (int y = 0; y < rgb.rows; ++y)
    std::copy_n(rgb.ptr<uint8_t>(y), size_t(rgb.cols) * 3, out.at(0, y));
  return out;
}

std::string percent_label(double v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%.0f%%", v);
  return buf;
}

}  // namespace

core::Image plot_reflection_rounds(const std::vector<core::RoundMetrics>& rounds,
                                   const std::string& title) {
  const int width = 760, height = 480, left = 70, right = 150, top = 50, bottom = 60;
  cv::Mat img(height, width, CV_8UC3, kWhite);
  const int plot_w = width - left - right, plot_h = height - top - bottom;
  text(img, title.empty() ? "Reflection rounds" : title, {left, 30}, 0.6, kInk, 1);

  // The y range: 0 up to the largest upper bound, rounded up to 10 %.
  double y_max = 10;
  for (const core::RoundMetrics& r : rounds)
    for (const core::Rate* rate : {&r.overall.nsr, &r.overall.spl, &r.overall.ssr})
      y_max = std::max(y_max, 100.0 * rate->ci.hi);
  y_max = std::min(100.0, std::ceil(y_max / 10.0) * 10.0);
  auto y_of = [&](double percent) {
    return top + int(std::lround(plot_h * (1.0 - percent / y_max)));
  };
  const size_t n = std::max<size_t>(rounds.size(), 1);
  auto x_of = [&](size_t i) {
    return n == 1 ? left + plot_w / 2
                  : left + int(std::lround(double(plot_w) * double(i) / double(n - 1)));
  };

  for (double v = 0; v <= y_max + 1e-9; v += 10) {
    cv::line(img, {left, y_of(v)}, {left + plot_w, y_of(v)}, kGrid, 1);
    const std::string l = percent_label(v);
    text(img, l, {left - 10 - text_width(l, 0.45), y_of(v) + 5}, 0.45);
  }
  cv::line(img, {left, top}, {left, top + plot_h}, kInk, 1);
  cv::line(img, {left, top + plot_h}, {left + plot_w, top + plot_h}, kInk, 1);
  for (size_t i = 0; i < rounds.size(); ++i) {
    const std::string l = std::to_string(rounds[i].round);
    text(img, l, {x_of(i) - text_width(l, 0.5) / 2, top + plot_h + 22}, 0.5);
  }
  text(img, "round", {left + plot_w / 2 - 20, height - 15}, 0.5);

  struct Series {
    const char* name;
    const core::Rate core::MetricBlock::*rate;
    cv::Scalar colour;  // BGR
    int offset_px;      // keeps the interval bars of the three curves apart
  };
  const Series series[] = {{"NSR", &core::MetricBlock::nsr, cv::Scalar(180, 110, 30), -6},
                           {"SPL", &core::MetricBlock::spl, cv::Scalar(40, 140, 230), 0},
                           {"SSR", &core::MetricBlock::ssr, cv::Scalar(60, 160, 60), 6}};
  for (size_t k = 0; k < 3; ++k) {
    const Series& s = series[k];
    std::vector<cv::Point> points;
    for (size_t i = 0; i < rounds.size(); ++i) {
      const core::Rate& r = rounds[i].overall.*s.rate;
      const int x = x_of(i) + s.offset_px;
      cv::line(img, {x, y_of(100 * r.ci.lo)}, {x, y_of(100 * r.ci.hi)}, s.colour, 1, cv::LINE_AA);
      cv::line(img, {x - 4, y_of(100 * r.ci.lo)}, {x + 4, y_of(100 * r.ci.lo)}, s.colour, 1);
      cv::line(img, {x - 4, y_of(100 * r.ci.hi)}, {x + 4, y_of(100 * r.ci.hi)}, s.colour, 1);
      points.push_back({x, y_of(100 * r.value)});
    }
    if (points.size() > 1) cv::polylines(img, points, false, s.colour, 2, cv::LINE_AA);
    for (const cv::Point& p : points) cv::circle(img, p, 4, s.colour, cv::FILLED, cv::LINE_AA);
    const int ly = top + 20 + int(k) * 26;
    cv::line(img, {left + plot_w + 20, ly - 5}, {left + plot_w + 50, ly - 5}, s.colour, 2,
             cv::LINE_AA);
    std::string label = s.name;
    if (!rounds.empty()) {
      char buf[32];
      std::snprintf(buf, sizeof buf, " %.1f", 100.0 * (rounds.back().overall.*s.rate).value);
      label += buf;
    }
    text(img, label, {left + plot_w + 58, ly}, 0.5);
  }
  text(img, "bars: 95% interval", {left + plot_w + 20, top + 20 + 3 * 26 + 10}, 0.4);
  return to_image(img);
}

core::Image plot_category_success(const std::map<std::string, core::MetricBlock>& by_category,
                                  const std::string& title, size_t max_categories) {
  std::vector<std::pair<std::string, const core::MetricBlock*>> items;
  for (const auto& [cat, b] : by_category) items.push_back({cat, &b});
  std::stable_sort(items.begin(), items.end(), [](const auto& a, const auto& b) {
    if (a.second->episodes != b.second->episodes) return a.second->episodes > b.second->episodes;
    return a.first < b.first;
  });
  if (items.size() > max_categories) items.resize(max_categories);
  const int row_h = 22, left = 190, right = 90, top = 50, bottom = 40, width = 760;
  const int height = top + bottom + row_h * int(std::max<size_t>(items.size(), 1));
  const int plot_w = width - left - right;
  cv::Mat img(height, width, CV_8UC3, kWhite);
  text(img, title.empty() ? "NSR per goal category" : title, {10, 28}, 0.6);
  auto x_of = [&](double fraction) {
    return left + int(std::lround(plot_w * std::clamp(fraction, 0.0, 1.0)));
  };
  for (int v = 0; v <= 100; v += 20) {
    cv::line(img, {x_of(v / 100.0), top - 4}, {x_of(v / 100.0), height - bottom}, kGrid, 1);
    const std::string l = percent_label(v);
    text(img, l, {x_of(v / 100.0) - text_width(l, 0.4) / 2, height - bottom + 18}, 0.4);
  }
  for (size_t i = 0; i < items.size(); ++i) {
    const core::MetricBlock& b = *items[i].second;
    const int y = top + int(i) * row_h;
    text(img, items[i].first, {left - 10 - text_width(items[i].first, 0.45), y + 15}, 0.45);
    cv::rectangle(img, {left, y + 3}, {x_of(b.nsr.value), y + row_h - 3}, cv::Scalar(180, 110, 30),
                  cv::FILLED);
    cv::line(img, {x_of(b.nsr.ci.lo), y + row_h / 2}, {x_of(b.nsr.ci.hi), y + row_h / 2}, kInk, 1,
             cv::LINE_AA);
    char buf[48];
    std::snprintf(buf, sizeof buf, "%.0f%% of %ld", 100.0 * b.nsr.value, b.episodes);
    text(img, buf, {left + plot_w + 8, y + 15}, 0.4);
  }
  return to_image(img);
}

}  // namespace cogddn::sim
