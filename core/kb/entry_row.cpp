// Entry <-> kb_entries row.
#include "core/kb/entry_row.h"

#include <bit>
#include <cstdint>

#include "core/common/json_view.h"

namespace cogddn::core {

namespace {

constexpr const char* kContentNames[kEntryContentColumnCount] = {"source",
                                                                 "demand",
                                                                 "categories",
                                                                 "process",
                                                                 "target_bearing_deg",
                                                                 "target_distance_m",
                                                                 "free_ahead_m",
                                                                 "obstacle_flag",
                                                                 "horizon_deg",
                                                                 "target_position_m",
                                                                 "frame_path",
                                                                 "description",
                                                                 "reasoning",
                                                                 "decision",
                                                                 "done_box",
                                                                 "tags",
                                                                 "episode_id",
                                                                 "episode_step",
                                                                 "perception"};

constexpr int kFreeAheadBlobBytes = kFreeAheadBins * 4;

std::string join_names() {
  std::string out;
  for (const char* name : kContentNames) {
    if (!out.empty()) out += ", ";
    out += name;
  }
  return out;
}

std::string encode_free_ahead(const std::array<float, kFreeAheadBins>& free) {
  std::string bytes(kFreeAheadBlobBytes, '\0');
  for (int i = 0; i < kFreeAheadBins; ++i) {
    const uint32_t bits = std::bit_cast<uint32_t>(free[i]);
    for (int b = 0; b < 4; ++b) bytes[size_t(i * 4 + b)] = char((bits >> (8 * b)) & 0xff);
  }
  return bytes;
}

Json string_list_json(const std::vector<std::string>& items) {
  return Json(items);
}

std::string decision_json(const std::vector<Action>& decision) {
  Json j = Json::array();
  for (Action a : decision) j.push_back(std::string(action_name(a)));
  return j.dump();
}

// Throws JsonError with the column name as path; caught in read_entry_row.
Json parse_column(const std::string& text, const char* column) {
  try {
    return Json::parse(text);
  } catch (const Json::exception&) {  // parse_error, or out_of_range for a number like 1E624
    throw JsonError(column, "stored value is not valid JSON");
  }
}

std::vector<std::string> parse_string_list(const std::string& text, const char* column) {
  const Json j = parse_column(text, column);
  JsonView view(j, column);
  std::vector<std::string> out;
  out.reserve(view.size());
  for (size_t i = 0; i < view.size(); ++i) out.push_back(view.at(i).str());
  return out;
}

}  // namespace

const std::string& entry_content_columns() {
  static const std::string columns = join_names();
  return columns;
}

const std::string& entry_select_columns() {
  static const std::string columns = "id, created_ms, updated_ms, revision, " + join_names();
  return columns;
}

std::string entry_content_assignments(int first_param) {
  std::string out;
  for (int i = 0; i < kEntryContentColumnCount; ++i) {
    if (i) out += ", ";
    out += std::string(kContentNames[i]) + " = ?" + std::to_string(first_param + i);
  }
  return out;
}

std::string entry_content_placeholders(int first_param) {
  std::string out;
  for (int i = 0; i < kEntryContentColumnCount; ++i) {
    if (i) out += ", ";
    out += "?" + std::to_string(first_param + i);
  }
  return out;
}

void bind_entry_content(SqliteStatement& stmt, const KbEntry& e, int p) {
  const Situation& s = e.situation;
  stmt.bind(p + 0, kb_source_name(e.source));
  stmt.bind(p + 1, std::string_view(e.demand));
  stmt.bind(p + 2, std::string_view(string_list_json(s.target_categories).dump()));
  stmt.bind(p + 3, kb_process_name(s.process));
  stmt.bind(p + 4, s.target_bearing_deg);
  stmt.bind(p + 5, s.target_distance_m);
  const std::string free = encode_free_ahead(s.free_ahead_m);
  stmt.bind_blob(p + 6, free.data(), int(free.size()));
  stmt.bind(p + 7, int64_t(s.obstacle_flag ? 1 : 0));
  stmt.bind(p + 8, int64_t(s.horizon_deg));
  if (e.target_position_m) {
    const Vec3& v = *e.target_position_m;
    stmt.bind(p + 9, std::string_view(Json{v.x, v.y, v.z}.dump()));
  } else {
    stmt.bind_null(p + 9);
  }
  stmt.bind(p + 10, std::string_view(e.frame_path));
  stmt.bind(p + 11, std::string_view(e.description));
  stmt.bind(p + 12, std::string_view(e.reasoning));
  stmt.bind(p + 13, std::string_view(decision_json(e.decision)));
  if (e.done_box) {
    const PixelBox& b = *e.done_box;
    stmt.bind(p + 14, std::string_view(Json{b.x0, b.y0, b.x1, b.y1}.dump()));
  } else {
    stmt.bind_null(p + 14);
  }
  stmt.bind(p + 15, std::string_view(string_list_json(e.tags).dump()));
  stmt.bind(p + 16, std::string_view(e.episode_id));
  stmt.bind(p + 17, int64_t(e.step));
  stmt.bind(p + 18, std::string_view(s.perception));
}

KbResult<KbEntry> read_entry_row(const SqliteStatement& stmt) {
  KbEntry e;
  e.id = stmt.column_int(0);
  try {
    e.created_ms = stmt.column_int(1);
    e.updated_ms = stmt.column_int(2);
    e.revision = stmt.column_int(3);
    const std::string source = stmt.column_text(4);
    auto parsed_source = parse_kb_source(source);
    if (!parsed_source) throw JsonError("source", "unknown source \"" + source + "\"");
    e.source = *parsed_source;
    e.demand = stmt.column_text(5);
    Situation& s = e.situation;
    s.target_categories = parse_string_list(stmt.column_text(6), "categories");
    const std::string process = stmt.column_text(7);
    auto parsed_process = parse_kb_process(process);
    if (!parsed_process) throw JsonError("process", "unknown process \"" + process + "\"");
    s.process = *parsed_process;
    s.target_bearing_deg = stmt.column_double(8);
    s.target_distance_m = stmt.column_double(9);
    const std::vector<uint8_t> free = stmt.column_blob(10);
    if (free.size() != size_t(kFreeAheadBlobBytes))
      throw JsonError("free_ahead_m", "expected " + std::to_string(kFreeAheadBlobBytes) +
                                          " bytes, found " + std::to_string(free.size()));
    for (int i = 0; i < kFreeAheadBins; ++i) {
      uint32_t bits = 0;
      for (int b = 0; b < 4; ++b) bits |= uint32_t(free[size_t(i * 4 + b)]) << (8 * b);
      s.free_ahead_m[i] = std::bit_cast<float>(bits);
    }
    s.obstacle_flag = stmt.column_int(11) != 0;
    s.horizon_deg = int(stmt.column_int(12));
    if (!stmt.column_is_null(13)) {
      const Json j = parse_column(stmt.column_text(13), "target_position_m");
      JsonView v(j, "target_position_m");
      if (v.size() != 3) v.fail("expected [x, y, z]");
      e.target_position_m = Vec3{v.at(0).number(), v.at(1).number(), v.at(2).number()};
    }
    e.frame_path = stmt.column_text(14);
    e.description = stmt.column_text(15);
    e.reasoning = stmt.column_text(16);
    for (const std::string& name : parse_string_list(stmt.column_text(17), "decision")) {
      auto action = parse_action(name);
      if (!action) throw JsonError("decision", "unknown action \"" + name + "\"");
      e.decision.push_back(*action);
    }
    if (!stmt.column_is_null(18)) {
      const Json j = parse_column(stmt.column_text(18), "done_box");
      JsonView v(j, "done_box");
      if (v.size() != 4) v.fail("expected [x0, y0, x1, y1]");
      e.done_box = PixelBox{int(v.at(0).integer()), int(v.at(1).integer()), int(v.at(2).integer()),
                            int(v.at(3).integer())};
    }
    e.tags = parse_string_list(stmt.column_text(19), "tags");
    e.episode_id = stmt.column_text(20);
    e.step = int(stmt.column_int(21));
    s.perception = stmt.column_text(22);
  } catch (const JsonError& err) {
    return KbError{KbErrorKind::Io, "entry " + std::to_string(e.id) + ": " + err.path, err.what(),
                   0};
  }
  return e;
}

}  // namespace cogddn::core
