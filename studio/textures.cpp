#include "studio/textures.h"

namespace cogddn::studio {

TextureCache::~TextureCache() {
  for (auto& [key, slot] : slots_)
    if (slot.texture) gl_.DeleteTextures(1, &slot.texture);
}

ShownImage TextureCache::get(const std::string& key, uint64_t version,
                             const std::function<core::Image()>& make) {
  auto found = slots_.find(key);
  if (found != slots_.end() && found->second.version == version && found->second.texture)
    return {reinterpret_cast<ImTextureID>(intptr_t(found->second.texture)), found->second.width,
            found->second.height};
  core::Image image = make();
  if (image.empty() || (image.channels != 3 && image.channels != 4)) return {};
  Slot& slot = slots_[key];
  if (!slot.texture) gl_.GenTextures(1, &slot.texture);
  gl_.BindTexture(GL_TEXTURE_2D, slot.texture);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER,
                    GL_NEAREST);  // frame pixels stay crisp when enlarged
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  gl_.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  const GLenum format = image.channels == 4 ? GL_RGBA : GL_RGB;
  gl_.TexImage2D(GL_TEXTURE_2D, 0, GLint(format == GL_RGBA ? GL_RGBA8 : GL_RGB8), image.width,
                 image.height, 0, format, GL_UNSIGNED_BYTE, image.pixels.data());
  gl_.BindTexture(GL_TEXTURE_2D, 0);
  slot.version = version;
  slot.width = image.width;
  slot.height = image.height;
  return {reinterpret_cast<ImTextureID>(intptr_t(slot.texture)), slot.width, slot.height};
}

}  // namespace cogddn::studio
