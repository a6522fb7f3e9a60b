// The studio's files and the OpenAPI document, embedded into the binary at build time
// (web/embed_files.cmake) so `cogddn serve` works from any folder.
#pragma once

#include <span>
#include <string_view>

namespace cogddn::web {

struct StaticFile {
  std::string_view name;          // relative to web/: "static/index.html", "api/openapi.json"
  std::string_view content_type;  // from the extension
  std::string_view data;
};

std::span<const StaticFile> static_files();
// The embedded file with that name, or null.
const StaticFile* find_static_file(std::string_view name);

}  // namespace cogddn::web
