#include "core/session/run_writer.h"

#include <cctype>
#include <chrono>
#include <filesystem>
#include <fstream>

#include "core/common/clock.h"
#include "core/common/file_write.h"
#include "core/common/image.h"
#include "core/common/utf8.h"

namespace cogddn::core {

namespace fs = std::filesystem;

Result<std::unique_ptr<RunWriter>> RunWriter::create(const std::string& dir) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_empty(dir, ec))
    return Error{dir, "exists and is not empty; choose another --out"};
  fs::create_directories(fs::path(dir) / "frames", ec);
  if (ec) return Error{dir, "cannot create directory: " + ec.message()};
  std::unique_ptr<RunWriter> w(new RunWriter(dir));
  w->trace_ = std::fopen((fs::path(dir) / "trace.jsonl").c_str(), "w");
  if (!w->trace_) return Error{dir + "/trace.jsonl", "cannot create file"};
  return w;
}

RunWriter::~RunWriter() {
  if (trace_) std::fclose(trace_);
}

namespace {
Status write_json_file(const std::string& path, const Json& j) {
  return write_file_atomic(path, json_text(j, 2) + "\n");
}
}  // namespace

Status RunWriter::write_header(const Json& run) {
  header_ = run;
  return write_json_file(dir_ + "/run.json", header_);
}

Status RunWriter::write_step(const StepRecord& record) {
  const std::string line = json_text(step_record_to_json(record)) + "\n";
  if (std::fwrite(line.data(), 1, line.size(), trace_) != line.size() || std::fflush(trace_) != 0)
    return Error{dir_ + "/trace.jsonl", "write failed"};
  return Ok{};
}

Image frame_rgb(const Frame& frame) {
  Image img(frame.width, frame.height, 3);
  std::copy(frame.rgb.begin(), frame.rgb.end(), img.pixels.begin());
  return img;
}

Status RunWriter::write_frame(int step, const Frame& frame) {
  char name[32];
  std::snprintf(name, sizeof name, "%04d.png", step);
  return write_png(frame_rgb(frame), frame_prefix() + name);
}

Status RunWriter::finish(const Json& fields) {
  Json j = header_;
  j.update(fields);
  return write_json_file(dir_ + "/run.json", j);
}

Result<RunOnDisk> read_run(const std::string& dir) {
  RunOnDisk out;
  auto run = read_json_file(dir + "/run.json");
  if (!run) return run.error();
  out.run = std::move(run).value();
  std::ifstream in(dir + "/trace.jsonl");
  if (!in) return Error{dir + "/trace.jsonl", "cannot open file"};
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    const std::string where = dir + "/trace.jsonl: line " + std::to_string(n);
    auto j = parse_json_text(line, where);
    if (!j) return j.error();
    auto rec = step_record_from_json(JsonView(*j, ""));
    if (!rec) return rec.error().within(where);
    out.records.push_back(std::move(rec).value());
  }
  return out;
}

std::string new_run_dir(const std::string& root, const std::string& slug) {
  const std::string stamp = utc_text(unix_ms(), "%Y-%m-%dT%H-%M-%S");
  std::string clean;
  for (char c : slug)
    clean += std::isalnum(static_cast<unsigned char>(c)) ? char(std::tolower(c)) : '-';
  if (clean.size() > 32) clean.resize(32);
  std::string base = root + "/" + stamp + (clean.empty() ? "" : "_" + clean);
  std::string dir = base;
  for (int i = 2; fs::exists(dir); ++i) dir = base + "-" + std::to_string(i);
  return dir;
}

}  // namespace cogddn::core
