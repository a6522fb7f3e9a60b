// Images the panels show (frames, maps) as textures in the window's GL context, called
// through the GLFW context's own function table: the studio also links OSMesa, whose gl*
// symbols shadow libGL's (DESIGN.md, known pitfalls), so a direct glTexImage2D could reach
// the wrong library. Only the UI thread, with the window's context current, may use it.
#pragma once

#include <imgui.h>

#include <cstdint>
#include <functional>
#include <map>
#include <string>

#include "core/common/image.h"
#include "sim/render/gl_table.h"

namespace cogddn::studio {

struct ShownImage {
  ImTextureID texture = nullptr;  // nullptr when there is nothing to show
  int width = 0, height = 0;
};

class TextureCache {
 public:
  explicit TextureCache(const sim::GlTable& gl) : gl_(gl) {}
  // Deletes the textures; the window's context must still be current.
  ~TextureCache();
  TextureCache(const TextureCache&) = delete;
  TextureCache& operator=(const TextureCache&) = delete;

  // The texture kept under `key`, made again from make() only when `version` changed.
  ShownImage get(const std::string& key, uint64_t version,
                 const std::function<core::Image()>& make);

 private:
  struct Slot {
    GLuint texture = 0;
    uint64_t version = 0;
    int width = 0, height = 0;
  };
  const sim::GlTable& gl_;
  std::map<std::string, Slot> slots_;
};

}  // namespace cogddn::studio
