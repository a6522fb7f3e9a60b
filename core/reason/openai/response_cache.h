// Replies already paid for: a directory of files, one per request, named by the SHA-256 of
// the endpoint URL and the full request body (model, messages with the image, sampling,
// response_format), so re-running an evaluation asks the server nothing it has answered
// before. Only successful (HTTP 200) bodies are kept; the API key is never part of the key
// or the content. Safe for several processes: each file appears whole (written aside, then
// renamed).
//   DIR/<first two hex digits>/<64 hex digits>.json   the server's response body
#pragma once

#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "core/common/result.h"

namespace cogddn::core {

class ResponseCache {
 public:
  // Opens the directory, creating it; an error when it cannot be created or written.
  static Result<std::shared_ptr<ResponseCache>> open(const std::string& dir);

  // The stored response body for this request to this endpoint, if any.
  std::optional<std::string> find(std::string_view endpoint_url, std::string_view request_body);
  // Keeps a response body; a failed write is reported and leaves no partial file.
  Status store(std::string_view endpoint_url, std::string_view request_body,
               std::string_view response_body);

  const std::string& dir() const { return dir_; }
  long hits() const { return hits_; }
  long misses() const { return misses_; }

 private:
  explicit ResponseCache(std::string dir) : dir_(std::move(dir)) {}
  std::string path_of(std::string_view endpoint_url, std::string_view request_body) const;

  std::string dir_;
  std::atomic<long> hits_{0}, misses_{0};
};

// Opens each directory once per process and shares it (so its counters are process-wide).
Result<std::shared_ptr<ResponseCache>> shared_response_cache(const std::string& dir);

}  // namespace cogddn::core
