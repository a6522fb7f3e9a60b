#include "core/reason/openai/prompt_inputs.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/kb/entry.h"

namespace cogddn::core {

namespace {

std::string fmt(const char* format, double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::string side_of(double bearing_deg) {
  if (std::abs(bearing_deg) < 2.5) return "straight ahead";
  return bearing_deg < 0 ? "left" : "right";
}

std::string bearing_text(double bearing_deg) {
  return "bearing " + fmt("%+.0f", bearing_deg) + " deg (" + side_of(bearing_deg) + ")";
}

const char* action_meaning(Action a) {
  switch (a) {
    case Action::MoveAhead:
      return "move forward by 0.25 m";
    case Action::RotateLeft:
      return "turn 30 degrees to the left";
    case Action::RotateRight:
      return "turn 30 degrees to the right";
    case Action::LookUp:
      return "tilt the camera up by 30 degrees";
    case Action::LookDown:
      return "tilt the camera down by 30 degrees";
    case Action::Done:
      return "stop: the target is found, within 1.5 m and in view";
  }
  return "";
}

}  // namespace

std::string detection_text(const Detection& d) {
  const Box3& b = d.box3d;
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "%s: distance %.2f m, %s; centre x=%+.2f y=%+.2f z=%+.2f m; size %.2f x %.2f x "
                "%.2f m; box [%d, %d, %d, %d]",
                d.category.c_str(), d.distance_m, bearing_text(d.bearing_deg).c_str(), b.center.x,
                b.center.y, b.center.z, b.size.x, b.size.y, b.size.z, d.box.x0, d.box.y0, d.box.x1,
                d.box.y1);
  return buf;
}

std::string detections_text(const std::vector<Detection>& dets, int image_width, int image_height) {
  if (dets.empty()) return "none";
  std::string out = "(boxes are [left, top, right, bottom] pixels of the " +
                    std::to_string(image_width) + "x" + std::to_string(image_height) + " frame)";
  for (size_t i = 0; i < dets.size(); ++i)
    out += "\n" + std::to_string(i + 1) + ". " + detection_text(dets[i]);
  return out;
}

std::string free_space_text(const FreeSpaceProfile& fs) {
  if (fs.free_m.empty()) return "unknown (no depth)";
  std::string out;
  for (size_t i = 0; i < fs.free_m.size(); ++i) {
    const double bearing = i < fs.bearing_deg.size() ? fs.bearing_deg[i] : 0;
    out += (out.empty() ? "" : ", ") + fmt("%+.0f deg: ", bearing) + fmt("%.1f m", fs.free_m[i]);
  }
  out += "\nThe corridor straight ahead, as wide as the robot, is clear for " +
         fmt("%.2f m", fs.ahead_clear_m) + ".";
  return out;
}

std::string target_text(const TargetEstimate& t, const std::vector<Detection>& dets) {
  std::string out = t.category + ": distance " + fmt("%.2f m", t.distance_m) + ", " +
                    bearing_text(t.bearing_deg) + ", centre " + fmt("%.2f m", t.height_m) +
                    " above the floor";
  if (t.in_view && t.box) {
    for (size_t i = 0; i < dets.size(); ++i)
      if (dets[i].box == *t.box && dets[i].category == t.category) {
        out += ", in view as object " + std::to_string(i + 1);
        return out;
      }
    return out + ", in view";
  }
  return out + ", not in the current view (last seen " + std::to_string(t.steps_since_seen) +
         (t.steps_since_seen == 1 ? " step ago; position from odometry)"
                                  : " steps ago; position from odometry)");
}

std::string map_text(const ExplorationMap* map, const Pose& pose) {
  if (!map) return "";
  const auto frontiers = map->frontiers();
  std::string out = "Long-term map built from depth: " +
                    fmt("%.0f", double(map->free_cells()) * map->cell_m() * map->cell_m()) +
                    " square metres of floor seen.";
  if (frontiers.empty()) return out + " No unexplored frontier is left in it.\n";
  out += " Edges of explored space (frontiers), nearest first:";
  std::vector<std::pair<double, std::string>> items;
  for (const ExplorationMap::Frontier& f : frontiers) {
    const Vec2 d = f.center - pose.position;
    const double dist = std::hypot(d.x, d.z);
    // Bearing relative to the heading; yaw is clockwise from +z seen from above.
    double bearing = rad_to_deg(std::atan2(d.x, d.z)) - pose.yaw_deg;
    while (bearing > 180) bearing -= 360;
    while (bearing <= -180) bearing += 360;
    items.emplace_back(dist, fmt("%.1f m, ", dist) + bearing_text(bearing) + " (" +
                                 std::to_string(f.cells) + " cells)");
  }
  std::sort(items.begin(), items.end());
  for (size_t i = 0; i < items.size() && i < 5; ++i) out += "\n- " + items[i].second;
  return out + "\n";
}

std::string examples_text(const std::vector<KbMatch>& examples) {
  std::string out;
  int n = 0;
  for (const KbMatch& m : examples) {
    if (!m.entry) continue;
    const KbEntry& e = *m.entry;
    const Situation& s = e.situation;
    out += "\nExample " + std::to_string(++n) + " (" + std::string(kb_source_name(e.source)) +
           " experience, situation distance " + fmt("%.2f", m.distance) + "):\n";
    out += "Demand: " + e.demand + "\n";
    if (!s.target_categories.empty()) {
      std::string cats;
      for (const std::string& c : s.target_categories) cats += (cats.empty() ? "" : ", ") + c;
      out += "Target: " + cats + ", distance " + fmt("%.2f m", s.target_distance_m) + ", " +
             bearing_text(s.target_bearing_deg) + "\n";
    }
    out += std::string("Obstacle flag: ") + (s.obstacle_flag ? "yes" : "no") + "\n";
    out += "Description: " + e.description + "\nReasoning: " + e.reasoning +
           "\nDecision: " + decision_text(e.decision) + "\n";
  }
  if (out.empty()) return "";
  return "\nWorked examples from the robot's past experience in similar situations (follow them "
         "where they fit, but decide from what you see now):" +
         out;
}

std::string actions_text(const std::vector<Action>& allowed) {
  std::string out;
  for (Action a : allowed)
    out += (out.empty() ? "- " : "\n- ") + std::string(action_name(a)) + ": " + action_meaning(a);
  return out;
}

std::string action_names_text(const std::vector<Action>& allowed) {
  std::string out;
  for (Action a : allowed) out += (out.empty() ? "" : ", ") + std::string(action_name(a));
  return out;
}

std::string hindrance_text(const Hindrance& h) {
  const std::string kind = hindrance_name(h.kind);
  return h.detail.empty() ? kind : kind + ": " + h.detail;
}

std::string categories_text(const CategoryTable& table) {
  std::string out;
  for (const Category& c : table.all()) out += (out.empty() ? "" : ", ") + c.name;
  return out;
}

}  // namespace cogddn::core
