// Sections: [text] logical lines and tokens; [obj] the pre-scan and tinyobjloader's
// callbacks; [mtl] the pre-scan and tinyobjloader's LoadMtl; [textures] decoding.
//
// tinyobjloader reads the numbers, indices and names. It reports neither a bad number nor
// the line of a bad index, splits lines at a bare CR, and reads "-o 0 0" as three numbers,
// so a pre-scan checks every statement first (its errors name the line), joins continued
// lines and hands tinyobjloader a normalised text: one statement a line, tokens one space
// apart, face indices resolved to absolute ones, statements the model does not use left out.
#include "sim/render/obj_loader.h"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

namespace cogddn::sim {

namespace {

// ---- [text] -------------------------------------------------------------------------------------

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

// Splits off the next whitespace-separated token of `s`.
std::string_view next_token(std::string_view& s) {
  size_t i = 0;
  while (i < s.size() && is_space(s[i])) ++i;
  size_t j = i;
  while (j < s.size() && !is_space(s[j])) ++j;
  const std::string_view token = s.substr(i, j - i);
  s.remove_prefix(j);
  return token;
}

// `token` without a leading '+' (from_chars takes none) when it is a finite float, else empty.
std::string_view checked_number(std::string_view token) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  float out = 0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), out);
  const bool ok = ec == std::errc() && end == token.data() + token.size() && std::isfinite(out);
  return ok ? token : std::string_view();
}

bool parse_int(std::string_view token, long& out) {
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), out);
  return ec == std::errc() && end == token.data() + token.size();
}

// Yields the logical lines of an OBJ/MTL text (a trailing backslash joins the next line).
class LineReader {
 public:
  explicit LineReader(std::string_view text) : text_(text) {}

  bool next(std::string_view& line) {
    if (pos_ >= text_.size()) return false;
    joined_.clear();
    bool joining = false;
    while (pos_ < text_.size()) {
      size_t end = text_.find('\n', pos_);
      if (end == std::string_view::npos) end = text_.size();
      std::string_view piece = text_.substr(pos_, end - pos_);
      pos_ = end + 1;
      ++line_number_;
      if (!piece.empty() && piece.back() == '\r') piece.remove_suffix(1);
      if (!piece.empty() && piece.back() == '\\') {
        joined_.append(piece.substr(0, piece.size() - 1)).push_back(' ');
        joining = true;
        continue;
      }
      if (joining) {
        joined_.append(piece);
        line = joined_;
      } else {
        line = piece;
      }
      return true;
    }
    line = joined_;
    return true;
  }
  int line_number() const { return line_number_; }

 private:
  std::string_view text_;
  size_t pos_ = 0;
  int line_number_ = 0;
  std::string joined_;
};

// Appends " <number>" for each of the next `count` tokens of `rest`; false at one that is
// not a number.
bool append_numbers(std::string_view& rest, int count, std::string& out) {
  for (int i = 0; i < count; ++i) {
    const std::string_view number = checked_number(next_token(rest));
    if (number.empty()) return false;
    out.append(" ").append(number);
  }
  return true;
}

// ---- [obj] --------------------------------------------------------------------------------------

// What the pre-scan of an OBJ text hands on: tinyobjloader's input and what it does not read.
struct ObjScan {
  std::string statements;  // normalised v / vn / vt / f / usemtl / o lines
  std::vector<std::string> material_libraries;
  int skipped_faces = 0;
  size_t positions = 0, uvs = 0, normals = 0;  // counted so far, for relative indices
};

// Resolves a 1-based (or negative, relative) OBJ index against `count` elements.
bool resolve_index(long raw, size_t count, int& out) {
  long index = raw > 0 ? raw - 1 : long(count) + raw;
  if (raw == 0 || index < 0 || index >= long(count)) return false;
  out = int(index);
  return true;
}

// One corner "p", "p/t", "p//n" or "p/t/n" (fields past the third are ignored), checked and
// appended as absolute 1-based indices; returns what is wrong, empty when nothing is.
std::string append_corner(std::string_view token, ObjScan& scan, std::string& out) {
  std::array<std::string_view, 3> fields{};
  size_t field = 0, start = 0;
  for (size_t i = 0; i <= token.size() && field < 3; ++i) {
    if (i == token.size() || token[i] == '/') {
      fields[field++] = token.substr(start, i - start);
      start = i + 1;
    }
  }
  ObjCorner corner;
  long raw = 0;
  if (!parse_int(fields[0], raw) || !resolve_index(raw, scan.positions, corner.position))
    return "face vertex \"" + std::string(token) + "\" has no valid position index (" +
           std::to_string(scan.positions) + " so far)";
  if (!fields[1].empty() &&
      (!parse_int(fields[1], raw) || !resolve_index(raw, scan.uvs, corner.uv)))
    return "face vertex \"" + std::string(token) + "\" has a bad texture index";
  if (!fields[2].empty() &&
      (!parse_int(fields[2], raw) || !resolve_index(raw, scan.normals, corner.normal)))
    return "face vertex \"" + std::string(token) + "\" has a bad normal index";
  auto append_index = [&](int index) {
    char digits[16];
    out.append(digits, std::to_chars(digits, digits + sizeof digits, index + 1).ptr);
  };
  out.push_back(' ');
  append_index(corner.position);
  if (corner.uv >= 0 || corner.normal >= 0) out.push_back('/');
  if (corner.uv >= 0) append_index(corner.uv);
  if (corner.normal >= 0) out.push_back('/'), append_index(corner.normal);
  return {};
}

// Checks one statement and appends it to scan.statements; returns what is wrong, empty when
// nothing is.
std::string scan_obj_statement(std::string_view keyword, std::string_view rest, ObjScan& scan) {
  std::string& out = scan.statements;
  if (keyword == "v" || keyword == "vn") {
    out.append(keyword);
    if (!append_numbers(rest, 3, out)) return std::string(keyword) + " needs three numbers";
    ++(keyword == "v" ? scan.positions : scan.normals);
  } else if (keyword == "vt") {
    out.append("vt");
    if (!append_numbers(rest, 1, out)) return "vt needs a number";
    // a 1D texture coordinate is legal; v then defaults to 0
    std::string_view peek = rest;
    if (!next_token(peek).empty() && !append_numbers(rest, 1, out)) return "vt: bad number";
    ++scan.uvs;
  } else if (keyword == "f") {
    std::string face = "f";
    int corners = 0;
    for (std::string_view token = next_token(rest); !token.empty(); token = next_token(rest)) {
      if (std::string what = append_corner(token, scan, face); !what.empty()) return what;
      ++corners;
    }
    if (corners < 3) {
      ++scan.skipped_faces;
      return {};
    }
    out.append(face);
  } else if (keyword == "usemtl") {
    out.append("usemtl ").append(trim(rest));
  } else if (keyword == "g" || keyword == "o") {
    // both name the group here; tinyobjloader splits g names at spaces, keeps o names whole
    out.append("o ").append(trim(rest));
  } else {
    if (keyword == "mtllib")
      for (std::string_view t = next_token(rest); !t.empty(); t = next_token(rest))
        scan.material_libraries.emplace_back(t);
    // s, l, p, curves and anything else carry nothing a triangle mesh needs
    return {};
  }
  out.push_back('\n');
  return {};
}

core::Result<ObjScan> scan_obj(std::string_view text, const std::string& source) {
  ObjScan scan;
  scan.statements.reserve(text.size());
  LineReader reader(text);
  std::string_view line;
  while (reader.next(line)) {
    std::string_view rest = line;
    const std::string_view keyword = next_token(rest);
    if (keyword.empty() || keyword[0] == '#') continue;
    if (std::string what = scan_obj_statement(keyword, rest, scan); !what.empty())
      return core::Error{source + ": line " + std::to_string(reader.line_number()), what};
  }
  return scan;
}

// The model tinyobjloader's callbacks build, in the order of the statements.
struct ObjBuilder {
  ObjModel model;
  std::map<std::string, int, std::less<>> material_index;
  int material = -1, group = 0;

  static ObjBuilder& of(void* user) { return *static_cast<ObjBuilder*>(user); }

  static void on_position(void* user, float x, float y, float z, float /*w*/) {
    of(user).model.positions.push_back({x, y, z});
  }
  static void on_normal(void* user, float x, float y, float z) {
    of(user).model.normals.push_back({x, y, z});
  }
  static void on_uv(void* user, float u, float v, float /*w*/) {
    of(user).model.uvs.push_back({u, v});
  }
  // Fan-triangulates a polygon; indices are absolute and 1-based, 0 where absent.
  static void on_face(void* user, tinyobj::index_t* indices, int count) {
    ObjBuilder& b = of(user);
    auto corner = [&](int i) {
      return ObjCorner{indices[i].vertex_index - 1, indices[i].texcoord_index - 1,
                       indices[i].normal_index - 1};
    };
    for (int i = 1; i + 1 < count; ++i)
      b.model.triangles.push_back({{corner(0), corner(i), corner(i + 1)}, b.material, b.group});
  }
  static void on_material(void* user, const char* name, int /*material_id*/) {
    ObjBuilder& b = of(user);
    auto it = b.material_index.find(name);
    if (it == b.material_index.end()) {
      it = b.material_index.emplace(name, int(b.model.materials.size())).first;
      b.model.materials.emplace_back(name);
    }
    b.material = it->second;
  }
  static void on_group(void* user, const char* name) {
    ObjBuilder& b = of(user);
    auto it = std::find(b.model.groups.begin(), b.model.groups.end(), name);
    b.group = int(it - b.model.groups.begin());
    if (it == b.model.groups.end()) b.model.groups.emplace_back(name);
  }
};

// ---- [mtl] --------------------------------------------------------------------------------------

// Strips map_Kd's options from `rest`: -o/-s/-t take up to three numbers, -mm two, the
// others one; what remains is the file name.
std::string_view texture_name(std::string_view rest) {
  for (;;) {
    std::string_view probe = rest;
    const std::string_view option = next_token(probe);
    if (option.size() < 2 || option[0] != '-') break;
    rest = probe;
    const int max_args = (option == "-o" || option == "-s" || option == "-t") ? 3
                         : option == "-mm"                                    ? 2
                                                                              : 1;
    for (int k = 0; k < max_args; ++k) {
      std::string_view peek = rest;
      const std::string_view arg = next_token(peek);
      if (arg.empty() || (k > 0 && checked_number(arg).empty())) break;
      rest = peek;
    }
  }
  return trim(rest);
}

// Checks one MTL statement after the first newmtl and appends it to `out` when tinyobjloader
// needs it; returns what is wrong, empty when nothing is.
std::string scan_mtl_statement(std::string_view keyword, std::string_view rest, std::string& out) {
  if (keyword == "newmtl") {
    // Kd defaults to ObjMaterial's grey, not tinyobjloader's black
    out.append("newmtl ").append(trim(rest)).append("\nKd 0.8 0.8 0.8");
  } else if (keyword == "Kd") {
    std::string_view probe = rest;
    const std::string_view first = next_token(probe);
    if (first == "spectral" || first == "xyz") return {};  // unsupported colour forms
    out.append("Kd");
    if (!append_numbers(rest, 3, out)) return "Kd needs three numbers";
  } else if (keyword == "d" || keyword == "Tr") {
    std::string_view probe = rest;
    if (next_token(probe) == "-halo") rest = probe;
    out.append(keyword);
    if (!append_numbers(rest, 1, out)) return std::string(keyword) + " needs a number";
  } else if (keyword == "map_Kd") {
    out.append("map_Kd ").append(texture_name(rest));
  } else {
    return {};
  }
  out.push_back('\n');
  return {};
}

}  // namespace

core::Result<ObjModel> parse_obj(std::string_view text, const std::string& source) {
  auto scan = scan_obj(text, source);
  if (!scan) return scan.error();
  tinyobj::callback_t callbacks;
  callbacks.vertex_cb = &ObjBuilder::on_position;
  callbacks.normal_cb = &ObjBuilder::on_normal;
  callbacks.texcoord_cb = &ObjBuilder::on_uv;
  callbacks.index_cb = &ObjBuilder::on_face;
  callbacks.usemtl_cb = &ObjBuilder::on_material;
  callbacks.object_cb = &ObjBuilder::on_group;
  ObjBuilder builder;
  std::istringstream statements(std::move(scan->statements));
  std::string warnings, errors;
  if (!tinyobj::LoadObjWithCallback(statements, callbacks, &builder, nullptr, &warnings, &errors))
    return core::Error{source, "tinyobjloader: " + errors};
  builder.model.material_libraries = std::move(scan->material_libraries);
  builder.model.skipped_faces = scan->skipped_faces;
  return std::move(builder.model);
}

core::Result<std::vector<ObjMaterial>> parse_mtl(std::string_view text, const std::string& source) {
  std::string statements;
  LineReader reader(text);
  std::string_view line;
  bool any_material = false;
  while (reader.next(line)) {
    std::string_view rest = line;
    const std::string_view keyword = next_token(rest);
    if (keyword.empty() || keyword[0] == '#') continue;
    any_material |= keyword == "newmtl";
    if (!any_material) continue;  // statements before any newmtl describe nothing
    if (std::string what = scan_mtl_statement(keyword, rest, statements); !what.empty())
      return core::Error{source + ": line " + std::to_string(reader.line_number()), what};
  }
  if (!any_material) return std::vector<ObjMaterial>{};

  std::map<std::string, int> by_name;
  std::vector<tinyobj::material_t> loaded;
  std::istringstream in(std::move(statements));
  std::string warnings, errors;
  tinyobj::LoadMtl(&by_name, &loaded, &in, &warnings, &errors);
  std::vector<ObjMaterial> materials;
  for (const tinyobj::material_t& m : loaded) {
    ObjMaterial& out = materials.emplace_back();
    out.name = m.name;
    for (int c = 0; c < 3; ++c) out.diffuse_rgb[c] = std::clamp(m.diffuse[c], 0.f, 1.f);
    out.opacity = std::clamp(m.dissolve, 0.f, 1.f);
    out.diffuse_map = m.diffuse_texname;
  }
  return materials;
}

// ---- [textures] ---------------------------------------------------------------------------------

core::Result<Texture> decode_texture(std::span<const uint8_t> bytes, int max_side_px,
                                     const std::string& source) {
  if (bytes.empty()) return core::Error{source, "empty image file"};
  if (max_side_px < 1) return core::Error{source, "texture size limit must be positive"};
  cv::Mat image;
  try {
    const cv::Mat raw(1, int(bytes.size()), CV_8U, const_cast<uint8_t*>(bytes.data()));
    image = cv::imdecode(raw, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    return core::Error{source, std::string("cannot decode image: ") + e.what()};
  }
  if (image.empty()) return core::Error{source, "cannot decode image"};

  if (image.depth() != CV_8U) {
    double scale = 1;
    if (image.depth() == CV_16U) scale = 1.0 / 257;
    if (image.depth() == CV_32F || image.depth() == CV_64F) scale = 255;
    cv::Mat converted;
    image.convertTo(converted, CV_8U, scale);
    image = converted;
  }
  cv::Mat rgba;
  switch (image.channels()) {
    case 1:
      cv::cvtColor(image, rgba, cv::COLOR_GRAY2RGBA);
      break;
    case 3:
      cv::cvtColor(image, rgba, cv::COLOR_BGR2RGBA);
      break;
    case 4:
      cv::cvtColor(image, rgba, cv::COLOR_BGRA2RGBA);
      break;
    default:
      return core::Error{
          source, "unsupported image with " + std::to_string(image.channels()) + " channels"};
  }
  const int longest = std::max(rgba.cols, rgba.rows);
  if (longest > max_side_px) {
    const double scale = double(max_side_px) / longest;
    const int w = std::max(1, int(std::lround(rgba.cols * scale)));
    const int h = std::max(1, int(std::lround(rgba.rows * scale)));
    cv::Mat small;
    cv::resize(rgba, small, cv::Size(w, h), 0, 0, cv::INTER_AREA);
    rgba = small;
  }
  if (!rgba.isContinuous()) rgba = rgba.clone();

  Texture texture;
  texture.width = rgba.cols;
  texture.height = rgba.rows;
  texture.rgba.assign(rgba.data, rgba.data + size_t(rgba.cols) * rgba.rows * 4);
  return texture;
}

}  // namespace cogddn::sim
