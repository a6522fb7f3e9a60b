// Wavefront OBJ and MTL text as Sweet Home 3D's catalogs ship them, and texture decoding.
// The parsers (tinyobjloader, behind a pre-scan that checks each line) keep the raw model (its
// own units and axes); mesh_import turns it into a Mesh.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/result.h"
#include "sim/render/mesh.h"

namespace cogddn::sim {

// One corner of a face: indices into the ObjModel's arrays (from 0), -1 where absent.
struct ObjCorner {
  int position = -1, uv = -1, normal = -1;
};

struct ObjTriangle {
  std::array<ObjCorner, 3> corners;
  int material = -1;  // index into ObjModel::materials, -1 before any usemtl
  int group = 0;      // index into ObjModel::groups
};

struct ObjModel {
  std::vector<std::array<float, 3>> positions, normals;
  std::vector<std::array<float, 2>> uvs;  // OBJ convention: v = 0 at the image's bottom row
  // polygons fan-triangulated; negative (relative) indices already resolved
  std::vector<ObjTriangle> triangles;
  std::vector<std::string> materials;           // usemtl names in order of first use
  std::vector<std::string> groups{""};          // g / o names, 0 is the unnamed default
  std::vector<std::string> material_libraries;  // mtllib file names as written
  int skipped_faces = 0;                        // faces with fewer than 3 corners
};

// Parses v / vt / vn / f (any polygon, v, v/vt, v//vn, v/vt/vn, negative indices), usemtl,
// mtllib, g, o; other statements are ignored. Errors name `source` and the line.
core::Result<ObjModel> parse_obj(std::string_view text, const std::string& source);

struct ObjMaterial {
  std::string name;
  std::array<float, 3> diffuse_rgb{0.8f, 0.8f, 0.8f};  // Kd
  float opacity = 1;                                   // d, or 1 - Tr when only Tr is given
  std::string diffuse_map;  // map_Kd file name as written (options stripped), may be empty
};

// Parses newmtl / Kd / d / Tr / map_Kd; other statements are ignored.
core::Result<std::vector<ObjMaterial>> parse_mtl(std::string_view text, const std::string& source);

// Decodes a PNG/JPEG/BMP (OpenCV) into RGBA8, row 0 at the top, downscaled (area filter,
// aspect kept) so that neither side exceeds max_side_px.
core::Result<Texture> decode_texture(std::span<const uint8_t> bytes, int max_side_px,
                                     const std::string& source);

}  // namespace cogddn::sim
