#include "core/reason/openai/response_cache.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>

#include "core/common/file_write.h"
#include "core/reason/openai/request_hash.h"

namespace cogddn::core {

namespace fs = std::filesystem;

Result<std::shared_ptr<ResponseCache>> ResponseCache::open(const std::string& dir) {
  if (dir.empty()) return Error{"cache_dir", "empty directory name"};
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return Error{dir, "cannot create the response cache: " + ec.message()};
  if (!fs::is_directory(dir, ec)) return Error{dir, "the response cache is not a directory"};
  return std::shared_ptr<ResponseCache>(new ResponseCache(dir));
}

std::string ResponseCache::path_of(std::string_view endpoint_url,
                                   std::string_view request_body) const {
  std::string keyed;
  keyed.reserve(endpoint_url.size() + 1 + request_body.size());
  keyed.append(endpoint_url).append("\n").append(request_body);
  const std::string digest = sha256_hex(keyed);
  return dir_ + "/" + digest.substr(0, 2) + "/" + digest + ".json";
}

std::optional<std::string> ResponseCache::find(std::string_view endpoint_url,
                                               std::string_view request_body) {
  std::ifstream in(path_of(endpoint_url, request_body), std::ios::binary);
  if (!in) {
    ++misses_;
    return std::nullopt;
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) {
    ++misses_;
    return std::nullopt;
  }
  ++hits_;
  return ss.str();
}

Status ResponseCache::store(std::string_view endpoint_url, std::string_view request_body,
                            std::string_view response_body) {
  const std::string path = path_of(endpoint_url, request_body);
  std::error_code ec;
  fs::create_directories(fs::path(path).parent_path(), ec);
  if (ec) return Error{path, "cannot create the cache folder: " + ec.message()};
  return write_file_atomic(path, response_body);
}

Result<std::shared_ptr<ResponseCache>> shared_response_cache(const std::string& dir) {
  static std::mutex mu;
  static std::map<std::string, std::shared_ptr<ResponseCache>> open_caches;
  std::lock_guard<std::mutex> lock(mu);
  std::error_code ec;
  const std::string key = fs::weakly_canonical(fs::absolute(dir, ec), ec).string();
  if (auto it = open_caches.find(key); it != open_caches.end()) return it->second;
  auto cache = ResponseCache::open(dir);
  if (!cache) return cache.error();
  open_caches[key] = *cache;
  return *cache;
}

}  // namespace cogddn::core
