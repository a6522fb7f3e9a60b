// The egocentric renderer: one OpenGL 3.3 core renderer for every context (OSMesa, GLFW).
// Built once per house, it uploads the whole static scene and then renders a Frame (RGB,
// metric depth, instance ids, in one pass) for any pose, drawing only the chunks in the
// view frustum and in rooms the camera can see through openings.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "core/catalog/category_table.h"
#include "core/env/frame.h"
#include "sim/house/house.h"
#include "sim/render/camera.h"
#include "sim/render/gl_context.h"
#include "sim/render/gl_table.h"
#include "sim/render/mesh_library.h"
#include "sim/render/scene_builder.h"

namespace cogddn::sim {

// What the last render drew, after culling.
struct RenderStats {
  size_t triangles = 0;
  size_t chunks = 0;
  size_t draw_calls = 0;
  size_t rooms_visible = 0;
};

// The vertices and triangles a render would draw (bench floor, tests): only the vertices
// the indices use are kept, and the indices point into `vertices`. The first
// `one_sided_indices` are drawn with back faces culled (walls, floors, frames), the rest
// from both sides (meshes).
struct CulledGeometry {
  std::vector<SceneVertex> vertices;
  std::vector<uint32_t> indices;
  size_t one_sided_indices = 0;
};

class Renderer {
 public:
  // Uploads the house to `context`. Errors: shaders missing from assets/shaders, a context
  // without GL 3.3, an incomplete framebuffer, a camera size outside 1..8192.
  static core::Result<std::unique_ptr<Renderer>> create(
      const House& house, const MeshLookup& meshes, std::shared_ptr<GlContext> context,
      const CameraSpec& camera = {},
      const core::CategoryTable& categories = core::CategoryTable::builtin());
  // The same, drawing each object with meshes.mesh_for(category, object id).
  static core::Result<std::unique_ptr<Renderer>> create(
      const House& house, const MeshLibrary& meshes, std::shared_ptr<GlContext> context,
      const CameraSpec& camera = {},
      const core::CategoryTable& categories = core::CategoryTable::builtin());
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Renders the view from `pose`; errors only when the context fails (made current
  // elsewhere and lost, a GL error).
  core::Result<core::Frame> render(const core::Pose& pose);
  // Labels of the ids present in `frame`, sorted by id.
  std::vector<core::InstanceLabel> labels(const core::Frame& frame) const;
  // The label of one id; nullptr when the scene has no such instance.
  const core::InstanceLabel* label(uint32_t id) const;
  // Every instance the scene holds, sorted by id.
  const std::vector<core::InstanceLabel>& all_labels() const { return scene_.labels; }

  // Room and frustum culling, on by default; off draws every chunk (tests that culling
  // never changes a picture, and the bench's uncut triangle count).
  void set_culling(bool enabled) { culling_ = enabled; }

  const RenderStats& last_stats() const { return stats_; }
  const CameraSpec& camera() const { return camera_; }
  GlContext& context() const { return *context_; }
  // Triangles in the whole scene, before culling.
  size_t scene_triangles() const { return scene_.triangle_count(); }
  // What render(pose) would draw, for drawing the same triangles elsewhere.
  CulledGeometry culled_geometry(const core::Pose& pose) const;

 private:
  Renderer() = default;
  // Uploads the scene once, after the GL table is loaded: programs, geometry, textures and
  // the offscreen framebuffer. Errors: shaders missing or not compiling, an incomplete
  // framebuffer, a GL error.
  core::Status upload();
  // Both scene programs (plain and textured) and their uniform locations.
  core::Status upload_programs();
  // The vertex array with its vertex and index buffers and attribute layout.
  void upload_geometry();
  // The color, id and depth attachments at the camera's size, in one framebuffer.
  core::Status upload_framebuffer();
  // The GL half of render(), under gl_mutex(): draws the batches counts_ and offsets_ hold
  // and reads back ids, window depth and rgba_. The rest of render() runs unlocked.
  core::Result<core::Frame> draw(const core::Pose& pose);
  // A chunk that passes room and frustum culling, and whether its simplified version will do.
  struct DrawnChunk {
    uint32_t chunk;
    bool lod;
  };
  // In scene order.
  std::vector<DrawnChunk> visible_chunks(const core::Pose& pose, size_t* rooms_visible) const;
  const std::vector<ChunkRange>& ranges_of(DrawnChunk d) const {
    return d.lod ? scene_.chunks[d.chunk].lod_ranges : scene_.chunks[d.chunk].ranges;
  }

  struct GlObjects {
    GLuint framebuffer = 0, color_texture = 0, id_texture = 0, depth_texture = 0;
    GLuint vertex_array = 0, vertex_buffer = 0, index_buffer = 0;
    GLuint plain_program = 0, textured_program = 0;
    GLint plain_view_projection = -1, textured_view_projection = -1;
    std::vector<GLuint> textures;
  };

  std::shared_ptr<GlContext> context_;
  GlTable gl_;
  GlObjects objects_;
  CameraSpec camera_;
  SceneGeometry scene_;
  RenderStats stats_;
  bool culling_ = true;
  // per-frame draw lists, kept to avoid reallocating every frame
  std::vector<std::vector<GLsizei>> counts_;
  std::vector<std::vector<const void*>> offsets_;
  std::vector<uint8_t> rgba_;
};

}  // namespace cogddn::sim
