#include "sim/eval/provenance.h"

#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "core/catalog/category_table.h"
#include "core/common/clock.h"
#include "sim/house/generator.h"
#include "sim/render/osmesa_context.h"

namespace cogddn::sim {

namespace {

// Output of a shell command (stderr dropped), or nullopt when it fails.
std::optional<std::string> command_output(const std::string& command) {
  std::FILE* pipe = popen((command + " 2>/dev/null").c_str(), "r");
  if (!pipe) return std::nullopt;
  std::string out;
  std::array<char, 256> buf;
  while (std::fgets(buf.data(), int(buf.size()), pipe)) out += buf.data();
  if (pclose(pipe) != 0) return std::nullopt;
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

const SourceRevision& source_revision() {
  static const SourceRevision rev = [] {
    SourceRevision r;
    std::error_code ec;
    const auto root = std::filesystem::path(core::assets_dir()).parent_path();
    if (!std::filesystem::exists(root / ".git", ec)) return r;
    const std::string git = "git -C " + shell_quote(root.string());
    if (auto head = command_output(git + " rev-parse HEAD"); head && head->size() >= 7)
      r.commit = *head;
    if (auto status = command_output(git + " status --porcelain --untracked-files=no"))
      r.dirty = !status->empty();
    return r;
  }();
  return rev;
}

core::Json build_provenance() {
  const SourceRevision& rev = source_revision();
  char host[256] = {0};
  if (gethostname(host, sizeof host - 1) != 0) host[0] = 0;
  return {{"git_commit", rev.commit},
          {"git_dirty", rev.dirty},
          {"generator_version", kGeneratorVersion},
          {"llvmpipe_threads", OsMesaContext::llvmpipe_threads()},
          {"hardware_threads", std::thread::hardware_concurrency()},
          {"host", std::string(host)}};
}

std::string utc_now() {
  return core::utc_text(core::unix_ms(), "%Y-%m-%dT%H:%M:%SZ");
}

}  // namespace cogddn::sim
