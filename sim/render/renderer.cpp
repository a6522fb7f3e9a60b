// Sections: [shaders] loading and compiling, [upload] buffers, textures, framebuffer,
// [culling] rooms and frustum, [render] one frame, [queries] labels and culled geometry.
#include "sim/render/renderer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

#include "sim/render/room_visibility.h"

namespace cogddn::sim {

namespace {

// Releases the context when a renderer call ends (GlContext::release says why).
struct ReleaseOnExit {
  GlContext& context;
  ~ReleaseOnExit() { context.release(); }
};

// What the camera sees where there is nothing: the same pale sky as the window panes.
constexpr float kSky[4] = {0.70f, 0.83f, 0.95f, 1.0f};

// [shaders] ---------------------------------------------------------------------------

core::Result<std::string> read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return core::Error{path, "cannot read the shader"};
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

core::Result<GLuint> compile(const GlTable& gl, GLenum kind, const std::string& source,
                             const std::string& defines, const std::string& name) {
  // The #version line must stay first, so defines go right after it.
  const size_t eol = source.find('\n');
  if (source.rfind("#version", 0) != 0 || eol == std::string::npos)
    return core::Error{name, "a shader must start with its #version line"};
  const std::string head = source.substr(0, eol + 1), body = source.substr(eol + 1);
  const char* parts[3] = {head.c_str(), defines.c_str(), body.c_str()};
  GLuint shader = gl.CreateShader(kind);
  gl.ShaderSource(shader, 3, parts, nullptr);
  gl.CompileShader(shader);
  GLint ok = 0;
  gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {0};
    gl.GetShaderInfoLog(shader, sizeof log - 1, nullptr, log);
    gl.DeleteShader(shader);
    return core::Error{name, std::string("does not compile: ") + log};
  }
  return shader;
}

core::Result<GLuint> link(const GlTable& gl, const std::string& vert, const std::string& frag,
                          const std::string& defines) {
  auto vs = compile(gl, GL_VERTEX_SHADER, vert, defines, "scene.vert");
  if (!vs) return vs.error();
  auto fs = compile(gl, GL_FRAGMENT_SHADER, frag, defines, "scene.frag");
  if (!fs) {
    gl.DeleteShader(*vs);
    return fs.error();
  }
  GLuint program = gl.CreateProgram();
  gl.AttachShader(program, *vs);
  gl.AttachShader(program, *fs);
  gl.LinkProgram(program);
  gl.DeleteShader(*vs);
  gl.DeleteShader(*fs);
  GLint ok = 0;
  gl.GetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048] = {0};
    gl.GetProgramInfoLog(program, sizeof log - 1, nullptr, log);
    gl.DeleteProgram(program);
    return core::Error{"scene shaders", std::string("do not link: ") + log};
  }
  return program;
}

// [culling] ---------------------------------------------------------------------------

struct Plane {
  float a, b, c, d;
};

// The six clip planes of a view-projection matrix (Gribb and Hartmann), normals inwards.
std::array<Plane, 6> frustum_planes(const Mat4& m) {
  auto row = [&](int i) { return std::array<float, 4>{m[0 + i], m[4 + i], m[8 + i], m[12 + i]}; };
  const auto r0 = row(0), r1 = row(1), r2 = row(2), r3 = row(3);
  std::array<Plane, 6> p;
  for (int k = 0; k < 3; ++k) {
    const auto& r = k == 0 ? r0 : k == 1 ? r1 : r2;
    p[size_t(2 * k)] = {r3[0] + r[0], r3[1] + r[1], r3[2] + r[2], r3[3] + r[3]};
    p[size_t(2 * k + 1)] = {r3[0] - r[0], r3[1] - r[1], r3[2] - r[2], r3[3] - r[3]};
  }
  return p;
}

bool box_in_frustum(const Aabb& box, const std::array<Plane, 6>& planes) {
  for (const Plane& p : planes) {
    const float x = p.a > 0 ? box.max[0] : box.min[0];
    const float y = p.b > 0 ? box.max[1] : box.min[1];
    const float z = p.c > 0 ? box.max[2] : box.min[2];
    if (p.a * x + p.b * y + p.c * z + p.d < 0) return false;
  }
  return true;
}

// One texture of the scene, mipmapped and repeating; white when its pixels are missing.
GLuint upload_texture(const GlTable& gl, const Texture& t) {
  GLuint tex = 0;
  gl.GenTextures(1, &tex);
  gl.BindTexture(GL_TEXTURE_2D, tex);
  if (t.width > 0 && t.height > 0 && t.rgba.size() >= size_t(t.width) * size_t(t.height) * 4) {
    // Mesh uv counts rows from the top and so does GL's t from the first row uploaded.
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, t.width, t.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                  t.rgba.data());
  } else {
    const uint8_t white[4] = {255, 255, 255, 255};
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, white);
  }
  gl.GenerateMipmap(GL_TEXTURE_2D);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  return tex;
}

}  // namespace

// [upload] ------------------------------------------------------------------------------

core::Result<std::unique_ptr<Renderer>> Renderer::create(const House& house,
                                                         const MeshLookup& meshes,
                                                         std::shared_ptr<GlContext> context,
                                                         const CameraSpec& camera,
                                                         const core::CategoryTable& categories) {
  if (!context) return core::Error{"renderer", "no GL context"};
  if (camera.width < 1 || camera.height < 1 || camera.width > 8192 || camera.height > 8192)
    return core::Error{"renderer", "camera size " + std::to_string(camera.width) + "x" +
                                       std::to_string(camera.height) + " is outside 1..8192"};
  if (!(camera.fov_deg > 1 && camera.fov_deg < 179))
    return core::Error{"renderer", "field of view must be within (1, 179) degrees"};
  if (!(camera.near_m > 0 && camera.far_m > camera.near_m))
    return core::Error{"renderer", "needs 0 < near_m < far_m"};
  std::unique_ptr<Renderer> r(new Renderer());
  r->context_ = std::move(context);
  r->camera_ = camera;
  r->scene_ = build_scene(house, meshes, categories);
  std::lock_guard lock(gl_mutex());
  const ReleaseOnExit release{*r->context_};
  auto table = GlTable::load(*r->context_);
  if (!table) return table.error();
  r->gl_ = *table;
  if (auto up = r->upload(); !up) return up.error().within("renderer");
  return r;
}

core::Result<std::unique_ptr<Renderer>> Renderer::create(const House& house,
                                                         const MeshLibrary& meshes,
                                                         std::shared_ptr<GlContext> context,
                                                         const CameraSpec& camera,
                                                         const core::CategoryTable& categories) {
  const MeshLookup lookup = [&meshes](const std::string& category,
                                      const std::string& id) -> const Mesh& {
    return meshes.mesh_for(category, id);
  };
  return create(house, lookup, std::move(context), camera, categories);
}

core::Status Renderer::upload() {
  const GlTable& gl = gl_;
  if (auto programs = upload_programs(); !programs) return programs.error();
  upload_geometry();
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.PixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  gl.BindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
  for (const Texture& t : scene_.textures) objects_.textures.push_back(upload_texture(gl, t));
  if (auto framebuffer = upload_framebuffer(); !framebuffer) return framebuffer.error();
  counts_.resize(scene_.batches.size());
  offsets_.resize(scene_.batches.size());
  if (GLenum e = gl.GetError(); e != GL_NO_ERROR)
    return core::Error{"upload", "GL error " + std::to_string(e)};
  return core::Ok{};
}

core::Status Renderer::upload_programs() {
  const GlTable& gl = gl_;
  const std::string dir = core::assets_dir() + "/shaders/";
  auto vert = read_text(dir + "scene.vert");
  if (!vert) return vert.error();
  auto frag = read_text(dir + "scene.frag");
  if (!frag) return frag.error();
  auto plain = link(gl, *vert, *frag, "");
  if (!plain) return plain.error();
  objects_.plain_program = *plain;
  auto textured = link(gl, *vert, *frag, "#define TEXTURED 1\n");
  if (!textured) return textured.error();
  objects_.textured_program = *textured;
  objects_.plain_view_projection = gl.GetUniformLocation(*plain, "u_view_projection");
  objects_.textured_view_projection = gl.GetUniformLocation(*textured, "u_view_projection");
  gl.UseProgram(*textured);
  gl.Uniform1i(gl.GetUniformLocation(*textured, "u_texture"), 0);
  return core::Ok{};
}

void Renderer::upload_geometry() {
  const GlTable& gl = gl_;
  gl.GenVertexArrays(1, &objects_.vertex_array);
  gl.BindVertexArray(objects_.vertex_array);
  gl.GenBuffers(1, &objects_.vertex_buffer);
  gl.BindBuffer(GL_ARRAY_BUFFER, objects_.vertex_buffer);
  gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(scene_.vertices.size() * sizeof(SceneVertex)),
                scene_.vertices.data(), GL_STATIC_DRAW);
  gl.GenBuffers(1, &objects_.index_buffer);
  gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, objects_.index_buffer);
  gl.BufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(scene_.indices.size() * sizeof(uint32_t)),
                scene_.indices.data(), GL_STATIC_DRAW);
  constexpr GLsizei stride = sizeof(SceneVertex);
  gl.EnableVertexAttribArray(0);
  gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride,
                         reinterpret_cast<const void*>(offsetof(SceneVertex, position)));
  gl.EnableVertexAttribArray(1);
  gl.VertexAttribPointer(1, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride,
                         reinterpret_cast<const void*>(offsetof(SceneVertex, color)));
  gl.EnableVertexAttribArray(2);
  gl.VertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, stride,
                         reinterpret_cast<const void*>(offsetof(SceneVertex, uv)));
  gl.EnableVertexAttribArray(3);
  gl.VertexAttribIPointer(3, 1, GL_UNSIGNED_INT, stride,
                          reinterpret_cast<const void*>(offsetof(SceneVertex, id)));
  gl.BindVertexArray(0);
}

core::Status Renderer::upload_framebuffer() {
  const GlTable& gl = gl_;
  auto attachment = [&](GLuint& tex, GLint internal, GLenum format, GLenum type) {
    gl.GenTextures(1, &tex);
    gl.BindTexture(GL_TEXTURE_2D, tex);
    gl.TexImage2D(GL_TEXTURE_2D, 0, internal, camera_.width, camera_.height, 0, format, type,
                  nullptr);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  };
  attachment(objects_.color_texture, GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE);
  attachment(objects_.id_texture, GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT);
  attachment(objects_.depth_texture, GL_DEPTH_COMPONENT32F, GL_DEPTH_COMPONENT, GL_FLOAT);
  gl.BindTexture(GL_TEXTURE_2D, 0);
  gl.GenFramebuffers(1, &objects_.framebuffer);
  gl.BindFramebuffer(GL_FRAMEBUFFER, objects_.framebuffer);
  gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D,
                          objects_.color_texture, 0);
  gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, objects_.id_texture,
                          0);
  gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D,
                          objects_.depth_texture, 0);
  const GLenum buffers[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
  gl.DrawBuffers(2, buffers);
  const GLenum status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    return core::Error{"framebuffer", "incomplete (status 0x" + [&] {
                         std::ostringstream s;
                         s << std::hex << status;
                         return s.str();
                       }() + ")"};
  return core::Ok{};
}

Renderer::~Renderer() {
  std::lock_guard lock(gl_mutex());
  if (!context_ || !context_->make_current().ok()) return;
  const ReleaseOnExit release{*context_};
  if (!gl_.DeleteBuffers) return;
  const GlTable& gl = gl_;
  gl.DeleteFramebuffers(1, &objects_.framebuffer);
  const GLuint attachments[3] = {objects_.color_texture, objects_.id_texture,
                                 objects_.depth_texture};
  gl.DeleteTextures(3, attachments);
  if (!objects_.textures.empty())
    gl.DeleteTextures(GLsizei(objects_.textures.size()), objects_.textures.data());
  const GLuint buffers[2] = {objects_.vertex_buffer, objects_.index_buffer};
  gl.DeleteBuffers(2, buffers);
  gl.DeleteVertexArrays(1, &objects_.vertex_array);
  gl.DeleteProgram(objects_.plain_program);
  gl.DeleteProgram(objects_.textured_program);
}

// [culling] -----------------------------------------------------------------------------

std::vector<Renderer::DrawnChunk> Renderer::visible_chunks(const core::Pose& pose,
                                                           size_t* rooms_visible) const {
  const Mat4 view_projection =
      multiply(projection_matrix(camera_, true), view_matrix(pose, camera_.camera_height_m));
  const auto planes = frustum_planes(view_projection);
  const RoomVisibility rooms = visible_rooms(scene_.rooms, pose.position, pose.yaw_deg,
                                             horizontal_half_angle_rad(camera_, pose.horizon_deg));
  if (rooms_visible) *rooms_visible = size_t(std::count(rooms.rooms.begin(), rooms.rooms.end(), 1));
  const core::Vec3 eye = unity_to_gl({pose.position.x, camera_.camera_height_m, pose.position.z});
  const double focal_px = 0.5 * camera_.height / std::tan(core::deg_to_rad(camera_.fov_deg) * 0.5);
  // Small on screen: the box's diagonal over its distance, in pixels, under the threshold.
  auto small = [&](const SceneChunk& chunk) {
    if (chunk.lod_ranges.empty() || camera_.lod_below_px <= 0) return false;
    const Aabb& b = chunk.bounds;
    const core::Vec3 centre{0.5 * (b.min[0] + b.max[0]), 0.5 * (b.min[1] + b.max[1]),
                            0.5 * (b.min[2] + b.max[2])};
    const core::Vec3 extent{double(b.max[0] - b.min[0]), double(b.max[1] - b.min[1]),
                            double(b.max[2] - b.min[2])};
    const double distance = (centre - eye).norm();
    return distance > extent.norm() && focal_px * extent.norm() / distance < camera_.lod_below_px;
  };
  std::vector<DrawnChunk> out;
  for (uint32_t c = 0; c < scene_.chunks.size(); ++c) {
    const SceneChunk& chunk = scene_.chunks[c];
    bool room_ok = rooms.outside;
    if (chunk.room_mode == ChunkRooms::Anywhere) room_ok = true;
    if (chunk.room_mode == ChunkRooms::Listed && !room_ok)
      for (int r : chunk.rooms) room_ok = room_ok || rooms.rooms[size_t(r)];
    if (chunk.room_mode == ChunkRooms::Exterior) room_ok = rooms.outside;
    if (!culling_ || (room_ok && box_in_frustum(chunk.bounds, planes)))
      out.push_back({c, small(chunk)});
  }
  return out;
}

// [render] ------------------------------------------------------------------------------

core::Result<core::Frame> Renderer::render(const core::Pose& pose) {
  stats_ = {};
  const std::vector<DrawnChunk> chunks = visible_chunks(pose, &stats_.rooms_visible);
  for (auto& c : counts_) c.clear();
  for (auto& o : offsets_) o.clear();
  for (DrawnChunk d : chunks) {
    const SceneChunk& chunk = scene_.chunks[d.chunk];
    stats_.triangles += d.lod ? chunk.lod_triangles : chunk.triangles;
    for (const ChunkRange& range : ranges_of(d)) {
      counts_[size_t(range.batch)].push_back(GLsizei(range.index_count));
      offsets_[size_t(range.batch)].push_back(
          reinterpret_cast<const void*>(uintptr_t(range.first_index) * sizeof(uint32_t)));
    }
  }
  stats_.chunks = chunks.size();
  auto drawn = draw(pose);
  if (!drawn) return drawn.error();
  core::Frame frame = std::move(drawn).value();
  const size_t n = frame.pixel_count();
  frame.rgb.resize(n * 3);
  for (size_t i = 0; i < n; ++i) {
    frame.rgb[3 * i + 0] = rgba_[4 * i + 0];
    frame.rgb[3 * i + 1] = rgba_[4 * i + 1];
    frame.rgb[3 * i + 2] = rgba_[4 * i + 2];
  }
  // Window depth to distance along the optical axis (the projection's inverse).
  const float near_m = float(camera_.near_m), far_m = float(camera_.far_m);
  const float a = 2.0f * near_m * far_m, b = far_m + near_m, c = far_m - near_m;
  for (float& d : frame.depth_m)
    d = d >= 1.0f ? std::numeric_limits<float>::infinity() : a / (b - (2.0f * d - 1.0f) * c);
  return frame;
}

core::Result<core::Frame> Renderer::draw(const core::Pose& pose) {
  std::lock_guard lock(gl_mutex());
  if (auto current = context_->make_current(); !current) return current.error().within("render");
  const ReleaseOnExit release{*context_};
  const GlTable& gl = gl_;
  // The context may be shared (the studio's UI draws with it too): set every state used.
  gl.BindFramebuffer(GL_FRAMEBUFFER, objects_.framebuffer);
  gl.Viewport(0, 0, camera_.width, camera_.height);
  gl.Disable(GL_BLEND);
  gl.Disable(GL_SCISSOR_TEST);
  gl.Disable(GL_STENCIL_TEST);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_LESS);
  gl.DepthMask(GL_TRUE);
  // The projection flips y so that rows read back top first; that mirrors the winding.
  gl.FrontFace(GL_CW);
  gl.CullFace(GL_BACK);
  const GLuint no_id = 0;
  const float far_depth = 1.0f;
  gl.ClearBufferfv(GL_COLOR, 0, kSky);
  gl.ClearBufferuiv(GL_COLOR, 1, &no_id);
  gl.ClearBufferfv(GL_DEPTH, 0, &far_depth);

  const Mat4 view_projection =
      multiply(projection_matrix(camera_, true), view_matrix(pose, camera_.camera_height_m));
  gl.BindVertexArray(objects_.vertex_array);
  gl.ActiveTexture(GL_TEXTURE0);
  GLuint bound_program = 0;
  for (size_t b = 0; b < scene_.batches.size(); ++b) {
    if (counts_[b].empty()) continue;
    const DrawBatch& batch = scene_.batches[b];
    const bool textured = batch.texture >= 0;
    const GLuint program = textured ? objects_.textured_program : objects_.plain_program;
    if (program != bound_program) {
      gl.UseProgram(program);
      gl.UniformMatrix4fv(
          textured ? objects_.textured_view_projection : objects_.plain_view_projection, 1,
          GL_FALSE, view_projection.data());
      bound_program = program;
    }
    if (textured) gl.BindTexture(GL_TEXTURE_2D, objects_.textures[size_t(batch.texture)]);
    if (batch.cull_back_faces)
      gl.Enable(GL_CULL_FACE);
    else
      gl.Disable(GL_CULL_FACE);
    gl.MultiDrawElements(GL_TRIANGLES, counts_[b].data(), GL_UNSIGNED_INT, offsets_[b].data(),
                         GLsizei(counts_[b].size()));
    stats_.draw_calls++;
  }

  core::Frame frame;
  frame.width = camera_.width;
  frame.height = camera_.height;
  frame.fov_deg = camera_.fov_deg;
  const size_t n = frame.pixel_count();
  frame.depth_m.resize(n);
  frame.ids.resize(n);
  rgba_.resize(n * 4);
  gl.BindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl.PixelStorei(GL_PACK_ROW_LENGTH, 0);
  gl.PixelStorei(GL_PACK_SKIP_ROWS, 0);
  gl.PixelStorei(GL_PACK_SKIP_PIXELS, 0);
  gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
  gl.ReadPixels(0, 0, camera_.width, camera_.height, GL_RGBA, GL_UNSIGNED_BYTE, rgba_.data());
  gl.ReadBuffer(GL_COLOR_ATTACHMENT1);
  gl.ReadPixels(0, 0, camera_.width, camera_.height, GL_RED_INTEGER, GL_UNSIGNED_INT,
                frame.ids.data());
  gl.ReadPixels(0, 0, camera_.width, camera_.height, GL_DEPTH_COMPONENT, GL_FLOAT,
                frame.depth_m.data());
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  gl.BindVertexArray(0);
  if (GLenum e = gl.GetError(); e != GL_NO_ERROR)
    return core::Error{"render", "GL error " + std::to_string(e)};
  return frame;
}

// [queries] -----------------------------------------------------------------------------

std::vector<core::InstanceLabel> Renderer::labels(const core::Frame& frame) const {
  std::vector<uint32_t> ids = frame.ids;
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  std::vector<core::InstanceLabel> out;
  for (uint32_t id : ids)
    if (const core::InstanceLabel* l = label(id)) out.push_back(*l);
  return out;
}

const core::InstanceLabel* Renderer::label(uint32_t id) const {
  auto it = std::lower_bound(scene_.labels.begin(), scene_.labels.end(), id,
                             [](const core::InstanceLabel& l, uint32_t v) { return l.id < v; });
  return it != scene_.labels.end() && it->id == id ? &*it : nullptr;
}

CulledGeometry Renderer::culled_geometry(const core::Pose& pose) const {
  CulledGeometry out;
  std::vector<uint32_t> remap(scene_.vertices.size(), std::numeric_limits<uint32_t>::max());
  const std::vector<DrawnChunk> chunks = visible_chunks(pose, nullptr);
  for (bool one_sided : {true, false}) {
    for (DrawnChunk d : chunks)
      for (const ChunkRange& range : ranges_of(d)) {
        if (scene_.batches[size_t(range.batch)].cull_back_faces != one_sided) continue;
        for (uint32_t i = range.first_index; i < range.first_index + range.index_count; ++i) {
          const uint32_t v = scene_.indices[i];
          if (remap[v] == std::numeric_limits<uint32_t>::max()) {
            remap[v] = uint32_t(out.vertices.size());
            out.vertices.push_back(scene_.vertices[v]);
          }
          out.indices.push_back(remap[v]);
        }
      }
    if (one_sided) out.one_sided_indices = out.indices.size();
  }
  return out;
}

}  // namespace cogddn::sim
