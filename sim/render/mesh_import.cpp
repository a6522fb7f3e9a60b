// Sections: [geometry] small vector helpers; [welding and simplification] parts, budgets,
// meshoptimizer; [finish] normals, unit box, Unity's frame; [import] OBJ + materials -> Mesh,
// and the same from a catalog archive.
#include "sim/render/mesh_import.h"

#include <meshoptimizer.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <optional>

#include "core/common/geometry.h"

namespace cogddn::sim {

namespace {

// ---- [geometry] ---------------------------------------------------------------------------------

using Vec3f = std::array<float, 3>;
using core::cross;
using core::dot;

Vec3f sub(const Vec3f& a, const Vec3f& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}

Vec3f rotate(const Matrix3& m, const Vec3f& p) {
  Vec3f out{};
  for (int r = 0; r < 3; ++r)
    out[r] = float(m[r * 3] * p[0] + m[r * 3 + 1] * p[1] + m[r * 3 + 2] * p[2]);
  return out;
}

double determinant(const Matrix3& m) {
  return m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) +
         m[2] * (m[3] * m[7] - m[4] * m[6]);
}

// ---- [welding and simplification] ---------------------------------------------------------------

// The vertex stream that is welded and simplified: position first (meshoptimizer reads
// positions through the stride), then the texture coordinate that makes seams.
struct WeldVertex {
  float x, y, z, u, v;
};

struct PartBuild {
  std::vector<WeldVertex> corners;  // three per triangle, unindexed
  std::vector<WeldVertex> vertices;
  std::vector<uint32_t> indices;
  std::array<float, 3> rgb{};
  int texture = -1;
};

// Welds identical corners into an indexed mesh.
void weld(PartBuild& part) {
  const size_t n = part.corners.size();
  std::vector<unsigned int> remap(n);
  const size_t unique = meshopt_generateVertexRemap(remap.data(), nullptr, n, part.corners.data(),
                                                    n, sizeof(WeldVertex));
  part.vertices.resize(unique);
  meshopt_remapVertexBuffer(part.vertices.data(), part.corners.data(), n, sizeof(WeldVertex),
                            remap.data());
  part.indices.assign(remap.begin(), remap.end());
  part.corners.clear();
  part.corners.shrink_to_fit();
}

// Collapses edges until `target` triangles, until topology stops it, or until the next
// collapse would move the surface by more than `max_error` (relative to the part's size).
std::vector<unsigned int> collapse(const PartBuild& part, size_t target, float max_error) {
  std::vector<unsigned int> out(part.indices.size());
  const size_t count =
      meshopt_simplify(out.data(), part.indices.data(), part.indices.size(), &part.vertices[0].x,
                       part.vertices.size(), sizeof(WeldVertex), target * 3, max_error, 0, nullptr);
  out.resize(count);
  return out;
}

// The least error bound that meets the target. An unbounded one is not used: meshoptimizer
// collapses many edges per pass and can then wipe out a thin open shell (a lampshade).
std::vector<unsigned int> collapse_to(const PartBuild& part, size_t target) {
  std::vector<unsigned int> out;
  for (float max_error : {0.01f, 0.03f, 0.1f, 0.3f}) {
    out = collapse(part, target, max_error);
    if (out.size() / 3 <= target) break;
  }
  return out;
}

// Re-welds a textured part by position alone; it keeps its colour (the texture's mean).
void drop_texture(PartBuild& part) {
  part.corners.clear();
  for (uint32_t i : part.indices) {
    WeldVertex v = part.vertices[i];
    v.u = v.v = 0;
    part.corners.push_back(v);
  }
  part.texture = -1;
  weld(part);
}

// Reduces the part to at most `target` triangles.
void simplify(PartBuild& part, size_t target) {
  if (part.indices.size() / 3 <= target) return;
  std::vector<unsigned int> out = collapse_to(part, target);
  if (out.size() / 3 > target && part.texture >= 0) {
    // texture seams (often one UV island per face) pinned the mesh; a plain-coloured part
    // that keeps its shape beats a textured one that clustering would crush
    drop_texture(part);
    out = collapse_to(part, target);
  }
  size_t count = out.size();
  if (count / 3 > target) {
    // topology (borders, seams, many loose pieces) stopped the collapses; clustering always
    // gets under the target, but its grid search can land far below it, so the request is
    // raised while the result stays within the budget
    std::vector<unsigned int> best, sloppy(out.size());
    size_t request = target;
    for (int attempt = 0; attempt < 6; ++attempt) {
      const size_t got = meshopt_simplifySloppy(sloppy.data(), out.data(), out.size(),
                                                &part.vertices[0].x, part.vertices.size(),
                                                sizeof(WeldVertex), request * 3, 1.0f, nullptr);
      if (got / 3 <= target && got > best.size()) best.assign(sloppy.begin(), sloppy.begin() + got);
      if (got / 3 > target || got / 3 >= target * 9 / 10) break;
      request = std::min(out.size() / 3, request + (target - got / 3) * 2 + 1);
    }
    if (!best.empty()) out = std::move(best);
  }
  if (out.size() / 3 > target) out.resize(target * 3);
  part.indices.assign(out.begin(), out.end());
}

double surface_area(const std::vector<WeldVertex>& corners) {
  double area = 0;
  for (size_t c = 0; c + 2 < corners.size(); c += 3) {
    const WeldVertex &a = corners[c], &b = corners[c + 1], &e = corners[c + 2];
    const Vec3f n =
        cross(Vec3f{b.x - a.x, b.y - a.y, b.z - a.z}, Vec3f{e.x - a.x, e.y - a.y, e.z - a.z});
    area += 0.5 * std::sqrt(double(dot(n, n)));
  }
  return area;
}

// All parts as one indexed mesh; part p owns vertices [first[p], first[p + 1]).
PartBuild join(const std::vector<PartBuild>& parts, std::vector<uint32_t>& first) {
  PartBuild all;
  first.clear();
  for (const PartBuild& p : parts) {
    const auto base = uint32_t(all.vertices.size());
    first.push_back(base);
    all.vertices.insert(all.vertices.end(), p.vertices.begin(), p.vertices.end());
    for (uint32_t i : p.indices) all.indices.push_back(base + i);
  }
  first.push_back(uint32_t(all.vertices.size()));
  return all;
}

// Simplifies the parts to `budget` triangles in all, returning each part's surviving
// triangles as corner lists. Preferably all parts at once, so that the error metric decides
// where triangles go (a dense but tiny detail gives way first); texture seams are given up
// if they pin the mesh; per-part budgets by area are the last resort.
std::vector<std::vector<WeldVertex>> simplify_parts(std::vector<PartBuild>& parts,
                                                    const std::vector<double>& areas,
                                                    size_t budget) {
  std::vector<std::vector<WeldVertex>> out(parts.size());
  size_t total = 0;
  for (const PartBuild& p : parts) total += p.indices.size() / 3;

  std::vector<uint32_t> first;
  for (int attempt = 0; attempt < 2 && total > 0; ++attempt) {
    const PartBuild all = join(parts, first);
    const std::vector<unsigned int> kept =
        total <= budget ? std::vector<unsigned int>(all.indices.begin(), all.indices.end())
                        : collapse_to(all, budget);
    if (kept.size() / 3 <= budget) {
      for (size_t t = 0; t + 2 < kept.size(); t += 3) {
        const size_t part =
            size_t(std::upper_bound(first.begin(), first.end(), kept[t]) - first.begin()) - 1;
        for (int k = 0; k < 3; ++k) out[part].push_back(all.vertices[kept[t + k]]);
      }
      return out;
    }
    bool textured = false;
    for (PartBuild& p : parts)
      if (p.texture >= 0) drop_texture(p), textured = true;
    if (!textured) break;
  }

  std::vector<size_t> triangles;
  for (const PartBuild& p : parts) triangles.push_back(p.indices.size() / 3);
  const std::vector<size_t> targets = allocate_triangles(triangles, areas, budget);
  for (size_t i = 0; i < parts.size(); ++i) {
    simplify(parts[i], targets[i]);
    for (uint32_t index : parts[i].indices) out[i].push_back(parts[i].vertices[index]);
  }
  return out;
}

std::array<float, 3> mean_colour(const Texture& t) {
  double sum[3] = {0, 0, 0};
  size_t n = 0;
  for (size_t i = 0; i + 3 < t.rgba.size(); i += 4) {
    if (t.rgba[i + 3] == 0) continue;
    for (int c = 0; c < 3; ++c) sum[c] += t.rgba[i + c];
    ++n;
  }
  if (n == 0) return {0.7f, 0.7f, 0.7f};
  return {float(sum[0] / n / 255), float(sum[1] / n / 255), float(sum[2] / n / 255)};
}

std::string format_matrix(const Matrix3& m) {
  std::string out;
  char buf[32];
  for (double v : m) {
    std::snprintf(buf, sizeof buf, "%s%.6g", out.empty() ? "" : " ", v);
    out += buf;
  }
  return out;
}

}  // namespace

Matrix3 multiply(const Matrix3& a, const Matrix3& b) {
  Matrix3 out{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) out[r * 3 + c] += a[r * 3 + k] * b[k * 3 + c];
  return out;
}

Matrix3 rotation_xyz_deg(double x_deg, double y_deg, double z_deg) {
  auto axis = [](int a, double deg) {
    // exact values at quarter turns keep cache keys and meshes free of rounding noise
    const long quarter = std::lround(deg / 90);
    double c = std::cos(deg * std::numbers::pi / 180), s = std::sin(deg * std::numbers::pi / 180);
    if (std::abs(deg - quarter * 90.0) < 1e-9) {
      const int q = int(((quarter % 4) + 4) % 4);
      c = q == 0 ? 1 : q == 2 ? -1 : 0;
      s = q == 1 ? 1 : q == 3 ? -1 : 0;
    }
    Matrix3 m = kIdentity3;
    const int i = (a + 1) % 3, j = (a + 2) % 3;
    m[i * 3 + i] = c;
    m[i * 3 + j] = -s;
    m[j * 3 + i] = s;
    m[j * 3 + j] = c;
    return m;
  };
  return multiply(axis(2, z_deg), multiply(axis(1, y_deg), axis(0, x_deg)));
}

Matrix3 rotation_y_deg(int degrees) {
  return rotation_xyz_deg(0, degrees, 0);
}

std::string ImportOptions::key_text() const {
  char buf[96];
  std::snprintf(buf, sizeof buf, "budget=%d texture_px=%d min_opacity=%.3f crease_deg=%.2f",
                triangle_budget, max_texture_px, double(min_opacity), double(crease_angle_deg));
  return std::string(buf) + " extra_rotation=" + format_matrix(extra_rotation);
}

std::vector<size_t> allocate_triangles(std::span<const size_t> part_triangles,
                                       std::span<const double> weights, size_t budget) {
  const size_t parts = part_triangles.size();
  size_t total = 0;
  for (size_t t : part_triangles) total += t;
  if (total <= budget) return {part_triangles.begin(), part_triangles.end()};

  size_t floor_each = 12;
  size_t floor_sum = 0;
  for (;;) {
    floor_sum = 0;
    for (size_t t : part_triangles) floor_sum += std::min(t, floor_each);
    if (floor_sum <= budget || floor_each == 0) break;
    floor_each = budget / std::max<size_t>(parts, 1);
  }
  std::vector<size_t> target(parts);
  for (size_t i = 0; i < parts; ++i) target[i] = std::min(part_triangles[i], floor_each);

  // share what is left by weight; a part that cannot use its share (it has fewer
  // triangles) hands the excess back for the next round
  size_t rest = budget - floor_sum;
  for (int round = 0; round < 8 && rest > 0; ++round) {
    double open_weight = 0;
    for (size_t i = 0; i < parts; ++i)
      if (target[i] < part_triangles[i])
        open_weight += i < weights.size() ? std::max(weights[i], 0.0) : 0;
    if (!(open_weight > 0)) break;
    size_t handed = 0;
    for (size_t i = 0; i < parts; ++i) {
      if (target[i] >= part_triangles[i]) continue;
      const double w = i < weights.size() ? std::max(weights[i], 0.0) : 0;
      const size_t share = size_t(double(rest) * w / open_weight);
      const size_t take = std::min(share, part_triangles[i] - target[i]);
      target[i] += take;
      handed += take;
    }
    if (handed == 0) break;
    rest -= handed;
  }
  // shares too small to round up to a triangle go one by one to the heaviest open parts
  std::vector<size_t> order(parts);
  for (size_t i = 0; i < parts; ++i) order[i] = i;
  auto weight = [&](size_t i) { return i < weights.size() ? weights[i] : 0.0; };
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return weight(a) > weight(b); });
  while (rest > 0) {
    size_t given = 0;
    for (size_t i : order)
      if (rest > 0 && target[i] < part_triangles[i]) ++target[i], --rest, ++given;
    if (given == 0) break;
  }
  return target;
}

// ---- [finish] -----------------------------------------------------------------------------------

namespace {

// An axis-aligned box, empty until a point is added.
struct Box3f {
  Vec3f lo{INFINITY, INFINITY, INFINITY}, hi{-INFINITY, -INFINITY, -INFINITY};

  void add(const Vec3f& p) {
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], p[a]), hi[a] = std::max(hi[a], p[a]);
  }
};

// Per part: one id per distinct position (so that smoothing crosses texture seams), face
// normals, and which triangles are not degenerate.
struct Faces {
  std::vector<unsigned int> pid;
  size_t unique_positions = 0;
  std::vector<Vec3f> face, unit_face;
  std::vector<bool> keep;
};

// The part's faces; `drawn` grows by the triangles kept.
Faces part_faces(const RawPart& part, float tiny, Box3f& drawn) {
  Faces f;
  const size_t corners = part.positions.size() / 3 * 3, triangles = corners / 3;
  if (corners == 0) return f;
  f.pid.resize(corners);
  f.unique_positions = meshopt_generateVertexRemap(f.pid.data(), nullptr, corners,
                                                   part.positions.data(), corners, sizeof(Vec3f));
  f.face.resize(triangles);
  f.unit_face.resize(triangles);
  f.keep.resize(triangles);
  for (size_t t = 0; t < triangles; ++t) {
    const Vec3f& a = part.positions[3 * t];
    f.face[t] = cross(sub(part.positions[3 * t + 1], a), sub(part.positions[3 * t + 2], a));
    const float len = std::sqrt(dot(f.face[t], f.face[t]));
    const auto& pid = f.pid;
    f.keep[t] = len > tiny && pid[3 * t] != pid[3 * t + 1] && pid[3 * t + 1] != pid[3 * t + 2] &&
                pid[3 * t] != pid[3 * t + 2];
    f.unit_face[t] = f.keep[t] ? Vec3f{f.face[t][0] / len, f.face[t][1] / len, f.face[t][2] / len}
                               : Vec3f{0, 0, 0};
    // the box is that of what is drawn: a dropped sliver must not leave a gap in it
    if (f.keep[t])
      for (int k = 0; k < 3; ++k) drawn.add(part.positions[3 * t + k]);
  }
  return f;
}

// The kept triangles around each distinct position, as compressed rows: position p's are
// around[start[p]] .. around[start[p + 1] - 1].
struct TrianglesAround {
  std::vector<uint32_t> start, around;
};

TrianglesAround triangles_around(const Faces& f, size_t corners) {
  TrianglesAround rows;
  std::vector<uint32_t>& start = rows.start;
  start.assign(f.unique_positions + 1, 0);
  for (size_t c = 0; c < corners; ++c)
    if (f.keep[c / 3]) ++start[f.pid[c] + 1];
  for (size_t i = 0; i < f.unique_positions; ++i) start[i + 1] += start[i];
  rows.around.resize(start.back());
  std::vector<uint32_t> fill(start.begin(), start.end() - 1);
  for (size_t c = 0; c < corners; ++c)
    if (f.keep[c / 3]) rows.around[fill[f.pid[c]]++] = uint32_t(c / 3);
  return rows;
}

// How the part's positions map into the unit box: p' = (p - centre) / extent.
struct UnitBox {
  Vec3f centre, extent;
};

// The corners of the part's kept triangles, unindexed, with crease-angle normals, in the
// unit box and Unity's frame.
std::vector<MeshVertex> crease_vertices(const RawPart& part, const Faces& f, const UnitBox& box,
                                        float cos_crease) {
  const size_t corners = part.positions.size() / 3 * 3, triangles = corners / 3;
  const bool has_uv = part.uvs.size() == part.positions.size();
  const TrianglesAround rows = triangles_around(f, corners);
  const Vec3f &centre = box.centre, &extent = box.extent;
  std::vector<MeshVertex> stream;
  stream.reserve(corners);
  for (size_t t = 0; t < triangles; ++t) {
    if (!f.keep[t]) continue;
    for (int k = 0; k < 3; ++k) {
      const size_t c = 3 * t + k;
      Vec3f n{0, 0, 0};
      for (uint32_t j = rows.start[f.pid[c]]; j < rows.start[f.pid[c] + 1]; ++j) {
        const uint32_t other = rows.around[j];
        if (dot(f.unit_face[other], f.unit_face[t]) >= cos_crease)
          for (int a = 0; a < 3; ++a) n[a] += f.face[other][a];
      }
      // into the unit-box frame: normals scale by the inverse of the position scale
      for (int a = 0; a < 3; ++a) n[a] *= extent[a];
      float len = std::sqrt(dot(n, n));
      if (!(len > 0)) {
        n = f.unit_face[t];
        for (int a = 0; a < 3; ++a) n[a] *= extent[a];
        len = std::sqrt(dot(n, n));
      }
      MeshVertex v{};
      for (int a = 0; a < 3; ++a) {
        v.position[a] = (part.positions[c][a] - centre[a]) / extent[a];
        v.normal[a] = n[a] / len;
      }
      // into Unity's left-handed asset frame: seen from the front, +x is on the viewer's
      // left there, so the mirror keeps left and right (and texture text) the right way round
      v.position[0] = -v.position[0];
      v.normal[0] = -v.normal[0];
      if (has_uv) v.uv[0] = part.uvs[c][0], v.uv[1] = part.uvs[c][1];
      stream.push_back(v);
    }
  }
  return stream;
}

// Welds the part's corners and appends them to the mesh as one MeshPart.
void append_part(Mesh& mesh, const RawPart& part, const std::vector<MeshVertex>& stream) {
  const bool has_uv = part.uvs.size() == part.positions.size();
  std::vector<unsigned int> remap(stream.size());
  const size_t unique = meshopt_generateVertexRemap(
      remap.data(), nullptr, stream.size(), stream.data(), stream.size(), sizeof(MeshVertex));
  const size_t base = mesh.vertices.size();
  mesh.vertices.resize(base + unique);
  meshopt_remapVertexBuffer(mesh.vertices.data() + base, stream.data(), stream.size(),
                            sizeof(MeshVertex), remap.data());
  MeshPart out;
  out.first_index = uint32_t(mesh.indices.size());
  out.index_count = uint32_t(stream.size());
  out.diffuse_rgb = part.diffuse_rgb;
  out.texture = has_uv ? part.texture : -1;
  for (unsigned int r : remap) mesh.indices.push_back(uint32_t(base + r));
  mesh.parts.push_back(out);
}

}  // namespace

Mesh finish_mesh(std::span<const RawPart> parts, std::vector<Texture> textures,
                 float crease_angle_deg) {
  Mesh mesh;
  mesh.textures = std::move(textures);

  float largest = 0;
  {
    Box3f all;
    for (const RawPart& part : parts)
      for (const Vec3f& p : part.positions) all.add(p);
    for (int a = 0; a < 3; ++a) largest = std::max(largest, all.hi[a] - all.lo[a]);
  }
  const float tiny = 1e-12f * largest * largest;

  std::vector<Faces> faces(parts.size());
  Box3f drawn;
  for (size_t i = 0; i < parts.size(); ++i) faces[i] = part_faces(parts[i], tiny, drawn);
  UnitBox box{};
  for (int a = 0; a < 3; ++a) {
    box.centre[a] = 0.5f * (drawn.lo[a] + drawn.hi[a]);
    box.extent[a] = drawn.hi[a] - drawn.lo[a];
    // a flat model stays flat rather than blowing float noise up to the unit box
    if (!(box.extent[a] > 1e-6f * largest)) box.extent[a] = 1;
  }
  const float cos_crease = std::cos(crease_angle_deg * float(std::numbers::pi) / 180);

  for (size_t i = 0; i < parts.size(); ++i) {
    const std::vector<MeshVertex> stream = crease_vertices(parts[i], faces[i], box, cos_crease);
    if (stream.empty()) continue;
    append_part(mesh, parts[i], stream);
  }
  return mesh;
}

// ---- [import] -----------------------------------------------------------------------------------

namespace {

// What faces before any usemtl, and usemtl names no MTL defines, look like.
const ObjMaterial& default_material() {
  static const ObjMaterial kDefault{"", {0.7f, 0.7f, 0.7f}, 1, ""};
  return kDefault;
}

// What each usemtl name looks like.
std::vector<const ObjMaterial*> materials_in_use(const ObjModel& model,
                                                 std::span<const ObjMaterial> materials) {
  std::map<std::string, const ObjMaterial*, std::less<>> by_name;
  for (const ObjMaterial& m : materials) by_name.emplace(m.name, &m);
  std::vector<const ObjMaterial*> used(model.materials.size(), &default_material());
  for (size_t i = 0; i < used.size(); ++i)
    if (auto it = by_name.find(model.materials[i]); it != by_name.end()) used[i] = it->second;
  return used;
}

// Loads each map_Kd texture once; a failure is noted and leaves its parts plain.
class TextureLoader {
 public:
  TextureLoader(const TextureSource& textures, std::vector<std::string>* notes)
      : textures_(textures), notes_(notes) {}

  // Index into loaded(), -1 for a material without a texture or one that failed to load.
  int index_of(const ObjMaterial& m) {
    if (m.diffuse_map.empty() || !textures_) return -1;
    auto it = index_.find(m.diffuse_map);
    if (it != index_.end()) return it->second;
    auto t = textures_(m.diffuse_map);
    int index = -1;
    if (t) {
      index = int(loaded_.size());
      loaded_.push_back(std::move(*t));
    } else if (notes_) {
      notes_->push_back(t.error().message() + " (drawn in its plain colour)");
    }
    index_.emplace(m.diffuse_map, index);
    return index;
  }
  std::vector<Texture>& loaded() { return loaded_; }

 private:
  const TextureSource& textures_;
  std::vector<std::string>* notes_;
  std::vector<Texture> loaded_;
  std::map<std::string, int> index_;  // map_Kd name -> loaded index, -1 failed
};

// The triangle's corners, turned; nullopt when it has no area. The winding follows the
// model's own normals where it has them, so that faces exported inside out still face
// outwards.
std::optional<std::array<WeldVertex, 3>> oriented_corners(const ObjModel& model,
                                                          const ObjTriangle& t,
                                                          const std::vector<Vec3f>& positions,
                                                          const Matrix3& turn, bool textured) {
  std::array<WeldVertex, 3> c{};
  for (int k = 0; k < 3; ++k) {
    const ObjCorner& corner = t.corners[k];
    const Vec3f& p = positions[size_t(corner.position)];
    c[k] = {p[0], p[1], p[2], 0, 0};
    if (textured && corner.uv >= 0) {
      const auto& uv = model.uvs[size_t(corner.uv)];
      c[k].u = uv[0];
      c[k].v = 1 - uv[1];
    }
  }
  const Vec3f a{c[0].x, c[0].y, c[0].z};
  const Vec3f fn =
      cross(sub(Vec3f{c[1].x, c[1].y, c[1].z}, a), sub(Vec3f{c[2].x, c[2].y, c[2].z}, a));
  if (fn[0] == 0 && fn[1] == 0 && fn[2] == 0) return std::nullopt;
  bool flip = determinant(turn) < 0;
  const auto& k0 = t.corners[0];
  const auto& k1 = t.corners[1];
  const auto& k2 = t.corners[2];
  if (k0.normal >= 0 && k1.normal >= 0 && k2.normal >= 0) {
    Vec3f n{};
    for (int a2 = 0; a2 < 3; ++a2)
      n[a2] = model.normals[size_t(k0.normal)][a2] + model.normals[size_t(k1.normal)][a2] +
              model.normals[size_t(k2.normal)][a2];
    const float d = dot(rotate(turn, n), fn);
    if (d != 0) flip = d < 0;
  }
  if (flip) std::swap(c[1], c[2]);
  return c;
}

// The model's triangles, turned, one part per distinct look: materials that only differ by
// name share a part. Parts more transparent than min_opacity are left out unless nothing
// else is opaque.
std::vector<PartBuild> build_parts(const ObjModel& model, std::span<const ObjMaterial> materials,
                                   const Matrix3& turn, float min_opacity,
                                   TextureLoader& textures) {
  std::vector<Vec3f> positions(model.positions.size());
  for (size_t i = 0; i < positions.size(); ++i) positions[i] = rotate(turn, model.positions[i]);
  const std::vector<const ObjMaterial*> used = materials_in_use(model, materials);
  auto material_of = [&](const ObjTriangle& t) {
    return t.material >= 0 ? used[size_t(t.material)] : &default_material();
  };
  bool any_opaque = false;
  for (const ObjTriangle& t : model.triangles)
    if (material_of(t)->opacity >= min_opacity) any_opaque = true;

  std::map<std::tuple<int, int, int, int>, size_t> part_of_look;
  std::vector<PartBuild> parts;
  for (const ObjTriangle& t : model.triangles) {
    const ObjMaterial* m = material_of(t);
    if (any_opaque && m->opacity < min_opacity) continue;
    const int texture = textures.index_of(*m);
    auto q = [](float c) { return int(std::lround(c * 255)); };
    const auto look = std::tuple{texture, texture >= 0 ? 0 : q(m->diffuse_rgb[0]),
                                 texture >= 0 ? 0 : q(m->diffuse_rgb[1]),
                                 texture >= 0 ? 0 : q(m->diffuse_rgb[2])};
    auto [it, inserted] = part_of_look.emplace(look, parts.size());
    if (inserted) {
      parts.push_back({});
      parts.back().texture = texture;
      parts.back().rgb =
          texture >= 0 ? mean_colour(textures.loaded()[size_t(texture)]) : m->diffuse_rgb;
    }
    const auto c = oriented_corners(model, t, positions, turn, texture >= 0);
    if (!c) continue;
    PartBuild& part = parts[it->second];
    part.corners.insert(part.corners.end(), c->begin(), c->end());
  }
  return parts;
}

// The surviving triangles of each part as finish_mesh takes them; empty parts are left out.
std::vector<RawPart> raw_parts(const std::vector<PartBuild>& parts,
                               const std::vector<std::vector<WeldVertex>>& survivors) {
  std::vector<RawPart> raw;
  for (size_t i = 0; i < parts.size(); ++i) {
    if (survivors[i].empty()) continue;
    RawPart r;
    r.diffuse_rgb = parts[i].rgb;
    r.texture = parts[i].texture;
    for (const WeldVertex& v : survivors[i]) {
      r.positions.push_back({v.x, v.y, v.z});
      if (r.texture >= 0) r.uvs.push_back({v.u, v.v});
    }
    raw.push_back(std::move(r));
  }
  return raw;
}

// Textures that only dropped parts used would be dead weight in the cache.
void drop_unused_textures(Mesh& mesh) {
  std::vector<int> new_index(mesh.textures.size(), -1);
  std::vector<Texture> kept;
  for (MeshPart& p : mesh.parts) {
    if (p.texture < 0) continue;
    int& slot = new_index[size_t(p.texture)];
    if (slot < 0) {
      slot = int(kept.size());
      kept.push_back(std::move(mesh.textures[size_t(p.texture)]));
    }
    p.texture = slot;
  }
  mesh.textures = std::move(kept);
}

}  // namespace

core::Result<Mesh> import_obj(const ObjModel& model, std::span<const ObjMaterial> materials,
                              const TextureSource& textures, const Matrix3& rotation,
                              const ImportOptions& options, std::vector<std::string>* notes) {
  const Matrix3 turn = multiply(options.extra_rotation, rotation);
  TextureLoader loader(textures, notes);
  std::vector<PartBuild> parts = build_parts(model, materials, turn, options.min_opacity, loader);

  std::vector<double> part_areas;
  for (PartBuild& part : parts) {
    part_areas.push_back(surface_area(part.corners));
    weld(part);
  }
  const size_t budget = size_t(std::max(options.triangle_budget, 1));
  std::vector<std::vector<WeldVertex>> survivors = simplify_parts(parts, part_areas, budget);

  const std::vector<RawPart> raw = raw_parts(parts, survivors);
  Mesh mesh = finish_mesh(raw, std::move(loader.loaded()), options.crease_angle_deg);
  if (mesh.indices.empty()) return core::Error{"", "the model has no drawable triangles"};
  drop_unused_textures(mesh);
  return mesh;
}

namespace {

// The materials of the archive's MTL members, map_Kd names resolved to archive members; an
// MTL that cannot be read or parsed is noted and skipped.
std::vector<ObjMaterial> read_materials(const Sh3fArchive& archive,
                                        const std::vector<std::string>& libraries,
                                        std::vector<std::string>& notes) {
  std::vector<ObjMaterial> materials;
  for (const std::string& member : libraries) {
    auto bytes = archive.read(member);
    if (!bytes) {
      notes.push_back(bytes.error().message());
      continue;
    }
    auto parsed =
        parse_mtl(std::string_view(reinterpret_cast<const char*>(bytes->data()), bytes->size()),
                  archive.file_name() + ":" + member);
    if (!parsed) {
      notes.push_back(parsed.error().message());
      continue;
    }
    // a texture name is relative to its own MTL file; authoring tools sometimes wrote
    // absolute paths of their own disks, whose file name may still sit beside the MTL
    for (auto& m : *parsed) {
      if (!m.diffuse_map.empty()) {
        std::string resolved = resolve_member(member_folder(member), m.diffuse_map);
        if (!archive.contains(resolved)) {
          std::string base = m.diffuse_map;
          std::replace(base.begin(), base.end(), '\\', '/');
          base = base.substr(base.find_last_of('/') + 1);
          const std::string beside = member_folder(member) + base;
          if (archive.contains(beside)) resolved = beside;
        }
        m.diffuse_map = resolved;
      }
      materials.push_back(std::move(m));
    }
  }
  return materials;
}

}  // namespace

core::Result<ImportedModel> import_catalog_model(const Sh3fArchive& archive,
                                                 const CatalogEntry& entry,
                                                 const ImportOptions& options) {
  const std::string where = archive.file_name() + ":" + entry.model_path;
  auto obj_bytes = archive.read(entry.model_path);
  if (!obj_bytes) return obj_bytes.error();
  auto model = parse_obj(
      std::string_view(reinterpret_cast<const char*>(obj_bytes->data()), obj_bytes->size()), where);
  if (!model) return model.error();
  obj_bytes->clear();
  obj_bytes->shrink_to_fit();

  ImportedModel out;
  const std::string folder = member_folder(entry.model_path);
  std::string stem = entry.model_path.substr(folder.size());
  stem = stem.substr(0, stem.find_last_of('.'));
  std::vector<std::string> libraries;
  for (const std::string& lib : model->material_libraries) {
    std::string member = resolve_member(folder, lib);
    if (!archive.contains(member)) {
      const std::string fallback = folder + stem + ".mtl";
      out.notes.push_back(where + ": material library \"" + lib + "\" missing" +
                          (archive.contains(fallback) ? ", used " + fallback : ""));
      if (!archive.contains(fallback)) continue;
      member = fallback;
    }
    if (std::find(libraries.begin(), libraries.end(), member) == libraries.end())
      libraries.push_back(member);
  }

  std::vector<ObjMaterial> materials = read_materials(archive, libraries, out.notes);
  const TextureSource textures = [&](const std::string& member) -> core::Result<Texture> {
    auto bytes = archive.read(member);
    if (!bytes) return bytes.error();
    return decode_texture(*bytes, options.max_texture_px, archive.file_name() + ":" + member);
  };
  std::vector<std::string> texture_notes;
  auto mesh =
      import_obj(*model, materials, textures, entry.model_rotation, options, &texture_notes);
  if (!mesh) return mesh.error().within(where);
  for (std::string& n : texture_notes) out.notes.push_back(std::move(n));

  out.mesh = std::move(*mesh);
  out.mesh.source = where;
  out.mesh.license = archive.catalog().license;
  out.name = entry.name;
  out.creator = entry.creator;
  out.source_triangles = model->triangles.size();
  return out;
}

}  // namespace cogddn::sim
