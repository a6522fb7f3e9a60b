// The house as the GPU draws it: one vertex and index pool in the GL frame (Unity with z
// negated), with lighting baked into vertex colours, cut into chunks (an object, a wall
// face, a room's floor) that are culled as a whole. Built once per house on the CPU;
// nothing here touches GL.
#pragma once

#include <cstdint>
#include <vector>

#include "core/common/geometry.h"
#include "core/env/frame.h"
#include "sim/render/mesh.h"

namespace cogddn::sim {

// 28 bytes; the colour is the lit albedo (lights are static, so the shading is computed
// once here rather than per fragment, where llvmpipe spends its time).
struct SceneVertex {
  float position[3];
  uint8_t color[4];
  float uv[2];
  uint32_t id;
};

struct Aabb {
  float min[3] = {0, 0, 0}, max[3] = {0, 0, 0};
};

// Triangles that share a texture and a face-culling mode, drawn with one call per frame.
struct DrawBatch {
  int texture = -1;  // index into SceneGeometry::textures, -1 for plain colour
  // Walls are zero-thickness and come once per side, each facing its own room; culling
  // back faces shows each room its own side. Imported meshes have unreliable winding.
  bool cull_back_faces = false;
};

struct ChunkRange {
  uint32_t first_index = 0, index_count = 0;
  int batch = 0;
};

// How a chunk takes part in room culling.
enum class ChunkRooms {
  Listed,    // drawn when one of `rooms` is visible
  Anywhere,  // not inside any room; drawn whenever it is in the frustum
  Exterior,  // the outer face of the house; drawn only while the camera is outside
};

struct SceneChunk {
  Aabb bounds;  // GL frame
  ChunkRooms room_mode = ChunkRooms::Listed;
  std::vector<int> rooms;
  std::vector<ChunkRange> ranges;
  uint32_t triangles = 0;
  // A simplified version (about a quarter of the triangles, the same vertices) drawn when
  // the chunk is small on screen; empty when simplifying saved too little.
  std::vector<ChunkRange> lod_ranges;
  uint32_t lod_triangles = 0;
};

// An opening between two rooms (a door hole, an open wall), seen from above.
struct Portal {
  core::Vec2 a, b;
  int room0 = -1, room1 = -1;
};

struct RoomGraph {
  std::vector<std::vector<core::Vec2>> polygons;  // rooms' floor outlines, Unity x-z
  std::vector<Portal> portals;
};

struct SceneGeometry {
  std::vector<SceneVertex> vertices;
  std::vector<uint32_t> indices;
  std::vector<SceneChunk> chunks;
  std::vector<DrawBatch> batches;
  std::vector<Texture> textures;
  RoomGraph rooms;
  std::vector<core::InstanceLabel> labels;  // every instance id the scene can show, by id
  // Triangles of the full-detail chunks (what drawing everything costs).
  size_t triangle_count() const {
    size_t n = 0;
    for (const SceneChunk& c : chunks) n += c.triangles;
    return n;
  }
};

}  // namespace cogddn::sim
