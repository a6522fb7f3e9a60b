#include "core/common/file_write.h"

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>

namespace cogddn::core {

Status write_file_atomic(const std::string& path, std::string_view text) {
  static std::atomic<unsigned> counter{0};
  const std::string tmp =
      path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
  std::error_code ec;
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(text.data(), std::streamsize(text.size()));
    out.close();
    if (!out) {
      std::filesystem::remove(tmp, ec);
      return Error{path, "cannot write " + tmp};
    }
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    const std::string why = ec.message();
    std::filesystem::remove(tmp, ec);
    return Error{path, "cannot replace the file: " + why};
  }
  return Ok{};
}

}  // namespace cogddn::core
