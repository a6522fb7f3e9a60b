#include "sim/render/topdown.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <opencv2/imgproc.hpp>

namespace cogddn::sim {

using core::Vec2;

namespace {

const cv::Scalar kBackground(245, 245, 242);
const cv::Scalar kWall(45, 45, 50);
const cv::Scalar kWindow(120, 180, 235);
const cv::Scalar kDoor(205, 160, 110);
const cv::Scalar kObjectFill(150, 150, 150);
const cv::Scalar kSmallObjectFill(110, 110, 115);
const cv::Scalar kObjectEdge(80, 80, 80);
const cv::Scalar kGoalFill(235, 90, 50);
const cv::Scalar kGoalEdge(150, 30, 10);
const cv::Scalar kTrajectory(30, 90, 220);
const cv::Scalar kAgent(20, 160, 60);
const cv::Scalar kText(40, 40, 40);

cv::Scalar room_fill(const std::string& room_type) {
  static const std::map<std::string, cv::Scalar> fills = {
      {"Kitchen", cv::Scalar(250, 232, 180)},
      {"LivingRoom", cv::Scalar(200, 232, 195)},
      {"Bedroom", cv::Scalar(195, 215, 245)},
      {"Bathroom", cv::Scalar(225, 205, 240)},
  };
  auto it = fills.find(room_type);
  return it == fills.end() ? cv::Scalar(220, 220, 220) : it->second;
}

// "LivingRoom" -> "Living Room"
std::string spaced(const std::string& name) {
  std::string out;
  for (size_t i = 0; i < name.size(); ++i) {
    if (i > 0 && std::isupper(static_cast<unsigned char>(name[i])) &&
        std::islower(static_cast<unsigned char>(name[i - 1])))
      out += ' ';
    out += name[i];
  }
  return out;
}

// Fixed-point pixel coordinates (4 fractional bits) so that lines and fills stay sub-pixel.
constexpr int kShift = 4;
cv::Point fixed(Vec2 px) {
  return {int(std::lround(px.x * (1 << kShift))), int(std::lround(px.z * (1 << kShift)))};
}

std::vector<cv::Point> outline(const TopdownProjection& proj, const std::vector<Vec2>& world) {
  std::vector<cv::Point> out;
  for (Vec2 p : world) out.push_back(fixed(proj.to_pixel(p)));
  return out;
}

void line(cv::Mat& m, const TopdownProjection& proj, Vec2 a, Vec2 b, const cv::Scalar& c, int w) {
  cv::line(m, fixed(proj.to_pixel(a)), fixed(proj.to_pixel(b)), c, w, cv::LINE_AA, kShift);
}

bool wall_is_empty(const Wall& wall) {
  return wall.extra.is_object() && wall.extra.contains("empty") &&
         wall.extra["empty"].is_boolean() && wall.extra["empty"].get<bool>();
}

// Intervals [u0, u1] along `wall` covered by the holes in `holes` that pierce it.
std::vector<std::pair<double, double>> hole_spans(const House& house, const Wall& wall,
                                                  const std::vector<WallHole>& holes) {
  std::vector<std::pair<double, double>> spans;
  const Vec2 a = wall.start(), d = wall.end() - wall.start();
  const double len = d.norm();
  if (len < 1e-6) return spans;
  const Vec2 dir = d * (1.0 / len);
  for (const WallHole& h : holes) {
    if (h.wall0 != wall.id && h.wall1 != wall.id) continue;
    const Wall* w0 = house.find_wall(h.wall0);
    if (!w0) continue;
    const Vec2 d0 = w0->end() - w0->start();
    if (d0.norm() < 1e-6) continue;
    const Vec2 dir0 = d0 * (1.0 / d0.norm());
    const Vec2 p0 = w0->start() + dir0 * h.hole_min.x, p1 = w0->start() + dir0 * h.hole_max.x;
    double u0 = (p0 - a).dot(dir), u1 = (p1 - a).dot(dir);
    if (u0 > u1) std::swap(u0, u1);
    u0 = std::max(u0, 0.0), u1 = std::min(u1, len);
    if (u1 > u0) spans.push_back({u0, u1});
  }
  std::sort(spans.begin(), spans.end());
  return spans;
}

}  // namespace

TopdownProjection::TopdownProjection(const House& house, const TopdownSpec& spec) {
  auto [lo, hi] = house.bounds();
  lo_ = lo, hi_ = hi;
  const double w_m = std::max(hi.x - lo.x, 0.0), h_m = std::max(hi.z - lo.z, 0.0);
  margin_ = std::max(spec.margin_px, 0);
  scale_ = spec.pixels_per_m > 0 ? spec.pixels_per_m : 48;
  const double room = std::max(1.0, spec.max_side_px - 2 * margin_);
  if (std::max(w_m, h_m) * scale_ > room) scale_ = room / std::max(w_m, h_m);
  width_ = std::max(1, int(std::ceil(w_m * scale_ + 2 * margin_)));
  height_ = std::max(1, int(std::ceil(h_m * scale_ + 2 * margin_)));
}

core::Image render_topdown(const House& house, const TopdownOverlay& overlay,
                           const TopdownSpec& spec) {
  const TopdownProjection proj(house, spec);
  core::Image image(proj.width_px(), proj.height_px(), 3);
  // OpenCV does not care about channel order; colours here are written as RGB.
  cv::Mat m(image.height, image.width, CV_8UC3, image.pixels.data());
  m.setTo(kBackground);
  const double ppm = proj.pixels_per_m();
  const int wall_px = std::max(2, int(std::lround(0.08 * ppm)));

  for (const Room& room : house.rooms) {
    std::vector<Vec2> pts;
    for (const core::Vec3& p : room.floor_polygon) pts.push_back(p.xz());
    if (pts.size() < 3) continue;
    const std::vector<std::vector<cv::Point>> polys{outline(proj, pts)};
    cv::fillPoly(m, polys, room_fill(room.room_type), cv::LINE_AA, kShift);
  }

  // Floor-standing furniture first, then what stands on it, then the goals on top.
  std::vector<bool> goal(house.objects.size(), false);
  for (size_t g : overlay.goal_objects)
    if (g < goal.size()) goal[g] = true;
  for (int pass = 0; pass < 3; ++pass)
    for (size_t i = 0; i < house.objects.size(); ++i) {
      const Object& o = house.objects[i];
      const int want = goal[i] ? 2 : o.parent >= 0 ? 1 : 0;
      if (want != pass || o.enclosed) continue;
      const std::vector<std::vector<cv::Point>> polys{outline(proj, o.footprint())};
      cv::fillPoly(m, polys,
                   goal[i]     ? kGoalFill
                   : pass == 1 ? kSmallObjectFill
                               : kObjectFill,
                   cv::LINE_AA, kShift);
      cv::polylines(m, polys, true, goal[i] ? kGoalEdge : kObjectEdge, goal[i] ? 2 : 1, cv::LINE_AA,
                    kShift);
    }

  for (const Wall& wall : house.walls) {
    if (wall_is_empty(wall) || wall.polygon.size() < 2) continue;
    const Vec2 a = wall.start(), d = wall.end() - wall.start();
    const double len = d.norm();
    if (len < 1e-6) continue;
    const Vec2 dir = d * (1.0 / len);
    double u = 0;
    for (auto [u0, u1] : hole_spans(house, wall, house.doors)) {
      if (u0 > u) line(m, proj, a + dir * u, a + dir * u0, kWall, wall_px);
      line(m, proj, a + dir * u0, a + dir * u1, kDoor, std::max(1, wall_px / 2));
      u = std::max(u, u1);
    }
    if (u < len) line(m, proj, a + dir * u, a + dir * len, kWall, wall_px);
    for (auto [u0, u1] : hole_spans(house, wall, house.windows))
      line(m, proj, a + dir * u0, a + dir * u1, kWindow, std::max(1, wall_px - 1));
  }

  if (spec.room_names)
    for (const Room& room : house.rooms) {
      if (room.floor_polygon.size() < 3) continue;
      const std::string text = spaced(room.room_type.empty() ? room.id : room.room_type);
      const double font = std::clamp(ppm / 80.0, 0.35, 0.9);
      int baseline = 0;
      const cv::Size size = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, font, 1, &baseline);
      const Vec2 c = proj.to_pixel(room.centroid());
      cv::putText(m, text, cv::Point(int(c.x) - size.width / 2, int(c.z) + size.height / 2),
                  cv::FONT_HERSHEY_SIMPLEX, font, kText, 1, cv::LINE_AA);
    }

  if (overlay.trajectory.size() >= 2) {
    std::vector<cv::Point> path;
    for (Vec2 p : overlay.trajectory) path.push_back(fixed(proj.to_pixel(p)));
    cv::polylines(m, std::vector<std::vector<cv::Point>>{path}, false, kTrajectory,
                  std::max(2, int(ppm / 24)), cv::LINE_AA, kShift);
    cv::circle(m, path.front(), int(0.08 * ppm) << kShift, kTrajectory, cv::FILLED, cv::LINE_AA,
               kShift);
  }

  if (overlay.agent) {
    const core::Pose& pose = *overlay.agent;
    const double r = std::max(overlay.agent_radius_m, 0.05);
    const Vec2 c = pose.position, f = core::heading(pose.yaw_deg);
    const Vec2 side{f.z, -f.x};
    cv::circle(m, fixed(proj.to_pixel(c)), int(std::lround(r * ppm * (1 << kShift))), kAgent,
               cv::FILLED, cv::LINE_AA, kShift);
    // An arrow head from the body out along the yaw.
    const std::vector<Vec2> arrow = {c + f * (r * 2.2), c + side * (r * 0.8) + f * (r * 0.3),
                                     c - side * (r * 0.8) + f * (r * 0.3)};
    cv::fillPoly(m, std::vector<std::vector<cv::Point>>{outline(proj, arrow)}, kAgent, cv::LINE_AA,
                 kShift);
  }
  return image;
}

core::Image trajectory_topdown(const House& house, const std::vector<core::Pose>& trajectory,
                               const std::vector<std::string>& goal_categories) {
  TopdownOverlay overlay;
  for (const core::Pose& p : trajectory) overlay.trajectory.push_back(p.position);
  if (!trajectory.empty()) overlay.agent = trajectory.back();
  overlay.goal_objects = house.objects_of(goal_categories);
  return render_topdown(house, overlay);
}

}  // namespace cogddn::sim
