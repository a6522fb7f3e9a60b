// Sections: [builder] solids in metres, y from the floor up, front +z;
// [furniture] [appliances] [kitchenware] [small objects] [bathroom] [building] shape recipes;
// [table] the name -> recipe table and make_primitive.
#include "sim/render/primitives.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <numbers>

#include "core/common/geometry.h"
#include "sim/render/mesh_import.h"

namespace cogddn::sim {

namespace {

using P = std::array<float, 3>;
using Rgb = std::array<float, 3>;
using core::cross;
using core::dot;

constexpr Rgb kWood{0.56f, 0.39f, 0.23f};
constexpr Rgb kDarkWood{0.33f, 0.22f, 0.13f};
constexpr Rgb kMetal{0.64f, 0.65f, 0.68f};
constexpr Rgb kDark{0.13f, 0.13f, 0.14f};
constexpr Rgb kScreen{0.03f, 0.04f, 0.06f};
constexpr Rgb kWhite{0.93f, 0.93f, 0.91f};
constexpr Rgb kPaper{0.96f, 0.95f, 0.9f};
constexpr Rgb kGlass{0.62f, 0.76f, 0.84f};
constexpr Rgb kLeaf{0.22f, 0.5f, 0.2f};
constexpr Rgb kTerracotta{0.72f, 0.4f, 0.26f};
constexpr Rgb kRubber{0.16f, 0.16f, 0.17f};
constexpr Rgb kBrown{0.45f, 0.3f, 0.17f};
constexpr Rgb kFlame{1.0f, 0.8f, 0.3f};

Rgb shade(const Rgb& c, float f) {
  return {std::clamp(c[0] * f, 0.f, 1.f), std::clamp(c[1] * f, 0.f, 1.f),
          std::clamp(c[2] * f, 0.f, 1.f)};
}

// ---- [builder] ------------------------------------------------------------------------------

enum class Axis { X = 0, Y = 1, Z = 2 };

P sub(const P& a, const P& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}

// Accumulates triangles by colour. Every solid is made of faces that are oriented outwards
// from a point inside them, so recipes never have to think about winding.
class Builder {
 public:
  // The object's extents: x in [-w/2, w/2], y in [0, h], z in [-d/2, d/2].
  Builder(float w, float h, float d) : w(w), h(h), d(d) {}
  const float w, h, d;

  void box(P lo, P hi, const Rgb& c) {
    for (int a = 0; a < 3; ++a)
      if (lo[a] > hi[a]) std::swap(lo[a], hi[a]);
    const P centre{(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2};
    auto corner = [&](int i) {
      return P{i & 1 ? hi[0] : lo[0], i & 2 ? hi[1] : lo[1], i & 4 ? hi[2] : lo[2]};
    };
    static constexpr int kFaces[6][4] = {{0, 2, 6, 4}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                         {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 5, 7, 6}};
    for (const auto& f : kFaces)
      quad(corner(f[0]), corner(f[1]), corner(f[2]), corner(f[3]), centre, c);
  }

  // A solid of revolution along `axis` from `base` for `length`, radius r0 at the base and
  // r1 at the far end (0 makes a cone).
  void cylinder(Axis axis, P base, float length, float r0, float r1, const Rgb& c,
                int segments = 16) {
    const int a = int(axis), u = (a + 1) % 3, v = (a + 2) % 3;
    P top = base;
    top[a] += length;
    P centre = base;
    centre[a] += length / 2;
    auto ring_point = [&](const P& origin, float r, int i) {
      const float t = 2 * std::numbers::pi_v<float> * float(i) / float(segments);
      P p = origin;
      p[u] += r * std::cos(t);
      p[v] += r * std::sin(t);
      return p;
    };
    for (int i = 0; i < segments; ++i) {
      const P b0 = ring_point(base, r0, i), b1 = ring_point(base, r0, i + 1);
      const P t0 = ring_point(top, r1, i), t1 = ring_point(top, r1, i + 1);
      // the inside reference for a side face sits on the axis at the face's height
      if (r0 > 0 || r1 > 0) quad(b0, b1, t1, t0, centre, c);
      if (r0 > 0) tri(base, b0, b1, centre, c);
      if (r1 > 0) tri(top, t0, t1, centre, c);
    }
  }

  void ellipsoid(P centre, P radii, const Rgb& c, int rings = 8, int segments = 14) {
    auto point = [&](int ring, int seg) {
      const float phi = std::numbers::pi_v<float> * float(ring) / float(rings);
      const float theta = 2 * std::numbers::pi_v<float> * float(seg) / float(segments);
      return P{centre[0] + radii[0] * std::sin(phi) * std::cos(theta),
               centre[1] + radii[1] * std::cos(phi),
               centre[2] + radii[2] * std::sin(phi) * std::sin(theta)};
    };
    for (int r = 0; r < rings; ++r)
      for (int s = 0; s < segments; ++s) {
        const P a = point(r, s), b = point(r, s + 1), e = point(r + 1, s + 1), f = point(r + 1, s);
        if (r > 0) tri(a, b, e, centre, c);
        if (r + 1 < rings) tri(a, e, f, centre, c);
      }
  }

  // Part of a torus around `axis` through `centre`: ring radius `major`, tube radius
  // `minor`, from angle a0 to a1 (radians, measured from the next axis after `axis`).
  void torus(Axis axis, P centre, float major, float minor, float a0, float a1, const Rgb& c,
             int segments = 12, int sides = 8) {
    const int a = int(axis), u = (a + 1) % 3, v = (a + 2) % 3;
    auto spine = [&](int i) {
      const float t = a0 + (a1 - a0) * float(i) / float(segments);
      P p = centre;
      p[u] += major * std::cos(t);
      p[v] += major * std::sin(t);
      return p;
    };
    auto surface = [&](int i, int j) {
      const float t = a0 + (a1 - a0) * float(i) / float(segments);
      const float s = 2 * std::numbers::pi_v<float> * float(j) / float(sides);
      P p = centre;
      const float r = major + minor * std::cos(s);
      p[u] += r * std::cos(t);
      p[v] += r * std::sin(t);
      p[a] += minor * std::sin(s);
      return p;
    };
    for (int i = 0; i < segments; ++i) {
      // the spine point halfway along the segment is inside every face of that segment
      const P inside = [&] {
        const P s0 = spine(i), s1 = spine(i + 1);
        return P{(s0[0] + s1[0]) / 2, (s0[1] + s1[1]) / 2, (s0[2] + s1[2]) / 2};
      }();
      for (int j = 0; j < sides; ++j)
        quad(surface(i, j), surface(i + 1, j), surface(i + 1, j + 1), surface(i, j + 1), inside, c);
    }
  }

  std::vector<RawPart> take_parts() { return std::move(parts_); }

 private:
  void tri(const P& a, const P& b, const P& c, const P& inside, const Rgb& colour) {
    const P n = cross(sub(b, a), sub(c, a));
    const P mid{(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3, (a[2] + b[2] + c[2]) / 3};
    RawPart& part = part_for(colour);
    if (dot(n, sub(mid, inside)) >= 0) {
      part.positions.insert(part.positions.end(), {a, b, c});
    } else {
      part.positions.insert(part.positions.end(), {a, c, b});
    }
  }
  void quad(const P& a, const P& b, const P& c, const P& e, const P& inside, const Rgb& colour) {
    tri(a, b, c, inside, colour);
    tri(a, c, e, inside, colour);
  }
  RawPart& part_for(const Rgb& colour) {
    for (RawPart& p : parts_)
      if (p.diffuse_rgb == colour) return p;
    parts_.push_back({});
    parts_.back().diffuse_rgb = colour;
    return parts_.back();
  }
  std::vector<RawPart> parts_;
};

using Recipe = std::function<void(Builder&, const Rgb&)>;

// Four legs of side `leg` under a rectangle w x d inset by `inset`, up to height `top`.
void four_legs(Builder& b, float w, float d, float leg, float inset, float top, const Rgb& c) {
  for (int sx : {-1, 1})
    for (int sz : {-1, 1}) {
      const float x = sx * (w / 2 - inset - leg / 2), z = sz * (d / 2 - inset - leg / 2);
      b.box({x - leg / 2, 0, z - leg / 2}, {x + leg / 2, top, z + leg / 2}, c);
    }
}

// ---- [furniture] ----------------------------------------------------------------------------

void table(Builder& b, const Rgb& c) {
  const float top = std::min(0.04f, b.h * 0.1f);
  const float leg = std::clamp(std::min(b.w, b.d) * 0.06f, 0.025f, 0.07f);
  b.box({-b.w / 2, b.h - top, -b.d / 2}, {b.w / 2, b.h, b.d / 2}, c);
  four_legs(b, b.w, b.d, leg, leg * 0.5f, b.h - top, shade(c, 0.8f));
}

void desk(Builder& b, const Rgb& c) {
  const float top = std::min(0.035f, b.h * 0.08f), panel = 0.025f;
  b.box({-b.w / 2, b.h - top, -b.d / 2}, {b.w / 2, b.h, b.d / 2}, c);
  b.box({-b.w / 2, 0, -b.d / 2}, {-b.w / 2 + panel, b.h - top, b.d / 2}, shade(c, 0.85f));
  // a drawer pedestal on the right and a modesty panel at the back
  const float ped = std::min(0.42f, b.w * 0.32f);
  b.box({b.w / 2 - ped, 0, -b.d / 2}, {b.w / 2, b.h - top, b.d / 2 - 0.01f}, shade(c, 0.85f));
  for (int i = 0; i < 3; ++i) {
    const float y0 = (b.h - top) * (0.05f + 0.32f * i), y1 = y0 + (b.h - top) * 0.27f;
    b.box({b.w / 2 - ped + 0.015f, y0, b.d / 2 - 0.012f}, {b.w / 2 - 0.015f, y1, b.d / 2},
          shade(c, 1.05f));
    b.box({b.w / 2 - ped / 2 - 0.04f, (y0 + y1) / 2 - 0.008f, b.d / 2},
          {b.w / 2 - ped / 2 + 0.04f, (y0 + y1) / 2 + 0.008f, b.d / 2 + 0.015f}, kMetal);
  }
  b.box({-b.w / 2 + panel, b.h * 0.35f, -b.d / 2 + 0.03f},
        {b.w / 2 - ped, b.h - top, -b.d / 2 + 0.045f}, shade(c, 0.85f));
}

void chair(Builder& b, const Rgb& c) {
  const float seat_y = std::min(0.47f, b.h * 0.52f), seat_t = 0.04f;
  const float leg = std::clamp(b.w * 0.07f, 0.025f, 0.045f);
  four_legs(b, b.w, b.d, leg, 0.01f, seat_y - seat_t, shade(c, 0.75f));
  b.box({-b.w / 2, seat_y - seat_t, -b.d / 2}, {b.w / 2, seat_y, b.d / 2}, c);
  // back posts continue the rear legs; the backrest panel sits between them, facing +z
  for (int sx : {-1, 1}) {
    const float x = sx * (b.w / 2 - 0.01f - leg / 2);
    b.box({x - leg / 2, seat_y, -b.d / 2 + 0.01f}, {x + leg / 2, b.h, -b.d / 2 + 0.01f + leg},
          shade(c, 0.75f));
  }
  b.box({-b.w / 2 + 0.02f, seat_y + (b.h - seat_y) * 0.35f, -b.d / 2 + 0.015f},
        {b.w / 2 - 0.02f, b.h - 0.01f, -b.d / 2 + 0.015f + 0.03f}, c);
}

void armchair(Builder& b, const Rgb& c, int seats) {
  const float feet = 0.06f, seat_y = std::min(0.45f, b.h * 0.5f);
  const float arm = std::min(0.16f, b.w * 0.14f), back = std::min(0.2f, b.d * 0.22f);
  four_legs(b, b.w, b.d, 0.05f, 0.04f, feet, kDarkWood);
  b.box({-b.w / 2, feet, -b.d / 2}, {b.w / 2, seat_y - 0.1f, b.d / 2}, shade(c, 0.85f));
  // seat cushions between the arms, in front of the back
  const float inner = b.w - 2 * arm;
  for (int i = 0; i < seats; ++i) {
    const float x0 = -inner / 2 + inner * float(i) / float(seats);
    b.box({x0 + 0.005f, seat_y - 0.1f, -b.d / 2 + back},
          {x0 + inner / seats - 0.005f, seat_y, b.d / 2}, c);
    b.box({x0 + 0.005f, seat_y, -b.d / 2 + back - 0.12f},
          {x0 + inner / seats - 0.005f, b.h - 0.06f, -b.d / 2 + back}, shade(c, 1.08f));
  }
  b.box({-b.w / 2, seat_y - 0.1f, -b.d / 2}, {b.w / 2, b.h, -b.d / 2 + back - 0.1f},
        shade(c, 0.9f));
  for (int sx : {-1, 1}) {
    const float x0 = sx < 0 ? -b.w / 2 : b.w / 2 - arm;
    b.box({x0, seat_y - 0.1f, -b.d / 2}, {x0 + arm, std::min(b.h, seat_y + 0.2f), b.d / 2},
          shade(c, 0.9f));
  }
}

void bed(Builder& b, const Rgb& c) {
  const float frame_top = b.h * 0.3f, mattress_top = std::min(b.h * 0.6f, frame_top + 0.25f);
  const float head = std::min(0.08f, b.d * 0.04f);
  b.box({-b.w / 2, 0.05f, -b.d / 2 + head}, {b.w / 2, frame_top, b.d / 2}, kWood);
  four_legs(b, b.w, b.d - head, 0.06f, 0, 0.05f, kDark);
  b.box({-b.w / 2, 0, -b.d / 2}, {b.w / 2, b.h, -b.d / 2 + head}, kDarkWood);
  b.box({-b.w / 2 + 0.02f, frame_top, -b.d / 2 + head},
        {b.w / 2 - 0.02f, mattress_top, b.d / 2 - 0.02f}, kWhite);
  // the blanket covers the foot two thirds and hangs a little over the sides
  b.box({-b.w / 2 + 0.005f, mattress_top - 0.12f, -b.d / 2 + head + (b.d - head) * 0.32f},
        {b.w / 2 - 0.005f, mattress_top + 0.03f, b.d / 2 - 0.005f}, c);
  const int pillows = b.w > 1.1f ? 2 : 1;
  const float pw = (b.w - 0.12f) / pillows;
  for (int i = 0; i < pillows; ++i) {
    const float cx = -b.w / 2 + 0.06f + pw * (i + 0.5f);
    b.ellipsoid({cx, mattress_top + 0.06f, -b.d / 2 + head + 0.25f}, {pw * 0.45f, 0.07f, 0.19f},
                kPaper);
  }
}

void dresser(Builder& b, const Rgb& c) {
  const float plinth = 0.06f;
  b.box({-b.w / 2 + 0.02f, 0, -b.d / 2}, {b.w / 2 - 0.02f, plinth, b.d / 2 - 0.03f}, kDark);
  b.box({-b.w / 2, plinth, -b.d / 2}, {b.w / 2, b.h, b.d / 2 - 0.015f}, c);
  const int rows = std::clamp(int(std::lround((b.h - plinth) / 0.22f)), 2, 6);
  const int cols = b.w > 1.0f ? 2 : 1;
  const float rh = (b.h - plinth - 0.04f) / rows, cw = (b.w - 0.04f) / cols;
  for (int r = 0; r < rows; ++r)
    for (int k = 0; k < cols; ++k) {
      const float x0 = -b.w / 2 + 0.02f + cw * k, y0 = plinth + 0.01f + rh * r;
      b.box({x0 + 0.008f, y0 + 0.008f, b.d / 2 - 0.015f},
            {x0 + cw - 0.008f, y0 + rh - 0.008f, b.d / 2}, shade(c, 1.1f));
      b.box({x0 + cw / 2 - 0.05f, y0 + rh / 2 - 0.01f, b.d / 2},
            {x0 + cw / 2 + 0.05f, y0 + rh / 2 + 0.01f, b.d / 2 + 0.02f}, kMetal);
    }
}

void nightstand(Builder& b, const Rgb& c) {
  const float legs = b.h * 0.12f;
  four_legs(b, b.w, b.d, 0.04f, 0.01f, legs, kDarkWood);
  b.box({-b.w / 2, legs, -b.d / 2}, {b.w / 2, b.h - 0.03f, b.d / 2 - 0.01f}, c);
  b.box({-b.w / 2 - 0.01f, b.h - 0.03f, -b.d / 2}, {b.w / 2 + 0.01f, b.h, b.d / 2 + 0.01f},
        shade(c, 0.9f));
  // an open shelf below one drawer
  b.box({-b.w / 2 + 0.03f, legs + 0.03f, b.d / 2 - 0.02f},
        {b.w / 2 - 0.03f, legs + (b.h - legs) * 0.5f, b.d / 2 - 0.005f}, kDark);
  const float y0 = legs + (b.h - legs) * 0.55f, y1 = b.h - 0.05f;
  b.box({-b.w / 2 + 0.02f, y0, b.d / 2 - 0.01f}, {b.w / 2 - 0.02f, y1, b.d / 2}, shade(c, 1.1f));
  b.box({-0.04f, (y0 + y1) / 2 - 0.01f, b.d / 2}, {0.04f, (y0 + y1) / 2 + 0.01f, b.d / 2 + 0.02f},
        kMetal);
}

void shelves(Builder& b, const Rgb& c) {
  const float side = 0.025f, back = 0.01f;
  b.box({-b.w / 2, 0, -b.d / 2}, {-b.w / 2 + side, b.h, b.d / 2}, c);
  b.box({b.w / 2 - side, 0, -b.d / 2}, {b.w / 2, b.h, b.d / 2}, c);
  b.box({-b.w / 2 + side, 0, -b.d / 2}, {b.w / 2 - side, b.h, -b.d / 2 + back}, shade(c, 0.8f));
  const int levels = std::clamp(int(std::lround(b.h / 0.36f)), 2, 7);
  static constexpr Rgb kSpines[] = {{0.6f, 0.15f, 0.12f},
                                    {0.15f, 0.3f, 0.55f},
                                    {0.85f, 0.75f, 0.4f},
                                    {0.2f, 0.45f, 0.25f},
                                    {0.9f, 0.9f, 0.85f}};
  for (int i = 0; i <= levels; ++i) {
    const float y = std::min(b.h - 0.02f, b.h * float(i) / float(levels));
    b.box({-b.w / 2 + side, y, -b.d / 2 + back}, {b.w / 2 - side, y + 0.02f, b.d / 2}, c);
    if (i == levels) break;
    // a row of books on every other shelf makes the unit read as shelving from afar
    if (i % 2 == 1) continue;
    const float shelf_h = b.h / float(levels) - 0.04f;
    float x = -b.w / 2 + side + 0.02f;
    for (int k = 0; x < b.w * 0.15f; ++k) {
      const float bw = 0.025f + 0.01f * float(k % 3);
      const float bh = shelf_h * (0.65f + 0.08f * float(k % 4));
      b.box({x, y + 0.02f, -b.d / 2 + back + 0.02f}, {x + bw, y + 0.02f + bh, b.d / 2 - 0.04f},
            kSpines[k % 5]);
      x += bw + 0.003f;
    }
  }
}

void tv_stand(Builder& b, const Rgb& c) {
  b.box({-b.w / 2, 0.05f, -b.d / 2}, {b.w / 2, b.h, b.d / 2}, c);
  four_legs(b, b.w, b.d, 0.04f, 0.03f, 0.05f, kDark);
  // an open middle shelf between two doors
  const float third = b.w / 3;
  b.box({-third / 2, 0.09f, b.d / 2 - 0.005f}, {third / 2, b.h - 0.05f, b.d / 2 + 0.001f}, kDark);
  for (int s : {-1, 1}) {
    const float x0 = s < 0 ? -b.w / 2 + 0.02f : third / 2 + 0.01f;
    b.box({x0, 0.08f, b.d / 2}, {x0 + third - 0.03f, b.h - 0.04f, b.d / 2 + 0.012f},
          shade(c, 1.1f));
    const float hx = s < 0 ? x0 + third - 0.07f : x0 + 0.04f;
    b.box({hx, b.h * 0.5f, b.d / 2 + 0.012f}, {hx + 0.015f, b.h * 0.5f + 0.1f, b.d / 2 + 0.03f},
          kMetal);
  }
}

void counter(Builder& b, const Rgb& c) {
  const float top = 0.04f, kick = 0.1f;
  b.box({-b.w / 2, b.h - top, -b.d / 2}, {b.w / 2, b.h, b.d / 2}, {0.82f, 0.8f, 0.76f});
  b.box({-b.w / 2 + 0.02f, 0, -b.d / 2}, {b.w / 2 - 0.02f, kick, b.d / 2 - 0.07f}, kDark);
  b.box({-b.w / 2 + 0.02f, kick, -b.d / 2}, {b.w / 2 - 0.02f, b.h - top, b.d / 2 - 0.03f}, c);
  // door fronts every ~60 cm, each with a handle near the top
  const int doors = std::max(1, int(std::lround(b.w / 0.6f)));
  const float dw = (b.w - 0.04f) / doors;
  for (int i = 0; i < doors; ++i) {
    const float x0 = -b.w / 2 + 0.02f + dw * i;
    b.box({x0 + 0.004f, kick + 0.01f, b.d / 2 - 0.03f},
          {x0 + dw - 0.004f, b.h - top - 0.01f, b.d / 2 - 0.01f}, shade(c, 1.08f));
    b.box({x0 + dw / 2 - 0.06f, b.h - top - 0.08f, b.d / 2 - 0.01f},
          {x0 + dw / 2 + 0.06f, b.h - top - 0.065f, b.d / 2 + 0.01f}, kMetal);
  }
}

void ottoman(Builder& b, const Rgb& c) {
  const float legs = std::min(0.08f, b.h * 0.18f);
  four_legs(b, b.w, b.d, 0.04f, 0.03f, legs, kDarkWood);
  b.box({-b.w / 2, legs, -b.d / 2}, {b.w / 2, b.h - 0.05f, b.d / 2}, c);
  b.box({-b.w / 2 + 0.01f, b.h - 0.05f, -b.d / 2 + 0.01f}, {b.w / 2 - 0.01f, b.h, b.d / 2 - 0.01f},
        shade(c, 1.1f));
}

void stool(Builder& b, const Rgb& c) {
  const float r = std::min(b.w, b.d) / 2;
  b.cylinder(Axis::Y, {0, b.h - 0.04f, 0}, 0.04f, r, r, c, 20);
  for (int i = 0; i < 4; ++i) {
    const float t = std::numbers::pi_v<float> * (0.25f + 0.5f * i);
    const float x = std::cos(t) * r * 0.75f, z = std::sin(t) * r * 0.75f;
    b.cylinder(Axis::Y, {x, 0, z}, b.h - 0.04f, 0.018f, 0.015f, kMetal, 8);
  }
  b.torus(Axis::Y, {0, b.h * 0.3f, 0}, r * 0.72f, 0.008f, 0, 2 * std::numbers::pi_v<float>, kMetal,
          16, 6);
}

void dog_bed(Builder& b, const Rgb& c) {
  b.box({-b.w / 2 + 0.03f, 0, -b.d / 2 + 0.03f}, {b.w / 2 - 0.03f, b.h * 0.35f, b.d / 2 - 0.03f},
        shade(c, 1.15f));
  const float r = b.h / 2;
  // a bolster on three sides, open at the front
  b.cylinder(Axis::X, {-b.w / 2, r, -b.d / 2 + r}, b.w, r, r, c);
  for (float x : {-b.w / 2 + r, b.w / 2 - r})
    b.cylinder(Axis::Z, {x, r, -b.d / 2 + r}, b.d - 2 * r, r, r, c);
}

void cart(Builder& b, const Rgb& c) {
  const float wheel = 0.04f, post = 0.025f;
  for (int sx : {-1, 1})
    for (int sz : {-1, 1}) {
      const float x = sx * (b.w / 2 - post), z = sz * (b.d / 2 - post);
      b.ellipsoid({x, wheel, z}, {wheel, wheel, wheel}, kRubber, 6, 10);
      b.box({x - post / 2, 2 * wheel, z - post / 2}, {x + post / 2, b.h, z + post / 2}, kMetal);
    }
  for (int i = 0; i < 3; ++i) {
    const float y = 2 * wheel + (b.h - 2 * wheel - 0.03f) * float(i) / 2;
    b.box({-b.w / 2, y, -b.d / 2}, {b.w / 2, y + 0.03f, b.d / 2}, c);
  }
}

// ---- [appliances] ---------------------------------------------------------------------------

void fridge(Builder& b, const Rgb& c) {
  b.box({-b.w / 2, 0, -b.d / 2}, {b.w / 2, b.h, b.d / 2 - 0.04f}, c);
  const float split = b.h * 0.68f;
  for (auto [y0, y1] : {std::pair{0.02f, split - 0.01f}, std::pair{split + 0.01f, b.h - 0.01f}}) {
    b.box({-b.w / 2 + 0.01f, y0, b.d / 2 - 0.04f}, {b.w / 2 - 0.01f, y1, b.d / 2}, shade(c, 1.04f));
    const float hx = b.w / 2 - 0.07f;
    const float hy0 = y0 < split ? y1 - 0.45f : y0 + 0.05f;
    b.box({hx, hy0, b.d / 2}, {hx + 0.025f, hy0 + 0.35f, b.d / 2 + 0.04f}, kMetal);
  }
}

void round_door_appliance(Builder& b, const Rgb& c) {
  b.box({-b.w / 2, 0, -b.d / 2}, {b.w / 2, b.h, b.d / 2}, c);
  b.box({-b.w / 2 + 0.02f, b.h - 0.14f, b.d / 2}, {b.w / 2 - 0.02f, b.h - 0.02f, b.d / 2 + 0.01f},
        shade(c, 0.85f));
  b.cylinder(Axis::Z, {b.w * 0.3f, b.h - 0.08f, b.d / 2}, 0.02f, 0.025f, 0.025f, kMetal, 12);
  const float r = std::min(b.w * 0.36f, (b.h - 0.2f) * 0.4f), cy = (b.h - 0.14f) * 0.48f;
  b.cylinder(Axis::Z, {0, cy, b.d / 2}, 0.03f, r, r, kMetal, 24);
  b.cylinder(Axis::Z, {0, cy, b.d / 2 + 0.03f}, 0.01f, r * 0.78f, r * 0.78f, kScreen, 24);
}

void microwave(Builder& b, const Rgb& c) {
  b.box({-b.w / 2, 0.01f, -b.d / 2}, {b.w / 2, b.h, b.d / 2}, c);
  four_legs(b, b.w, b.d, 0.03f, 0.03f, 0.01f, kRubber);
  const float split = b.w / 2 - b.w * 0.27f;
  b.box({-b.w / 2 + 0.03f, 0.05f, b.d / 2}, {split - 0.02f, b.h - 0.04f, b.d / 2 + 0.005f},
        kScreen);
  b.box({split + 0.02f, b.h * 0.35f, b.d / 2}, {b.w / 2 - 0.03f, b.h * 0.8f, b.d / 2 + 0.004f},
        kDark);
}

void toaster(Builder& b, const Rgb& c) {
  b.box({-b.w / 2, 0, -b.d / 2}, {b.w / 2, b.h - 0.005f, b.d / 2}, c);
  for (float x : {-b.w * 0.2f, b.w * 0.2f})
    b.box({x - 0.015f, b.h - 0.006f, -b.d / 2 + 0.04f}, {x + 0.015f, b.h, b.d / 2 - 0.04f}, kDark);
  b.box({-0.015f, b.h * 0.55f, b.d / 2}, {0.015f, b.h * 0.65f, b.d / 2 + 0.025f}, kDark);
}

void coffee_machine(Builder& b, const Rgb& c) {
  b.box({-b.w / 2, 0, -b.d / 2}, {b.w / 2, 0.04f, b.d / 2}, shade(c, 0.8f));
  b.box({-b.w / 2, 0.04f, -b.d / 2}, {b.w / 2, b.h * 0.85f, -b.d / 2 + b.d * 0.45f}, c);
  b.box({-b.w / 2, b.h * 0.85f, -b.d / 2}, {b.w / 2, b.h, b.d / 2}, c);
  b.cylinder(Axis::Y, {0, b.h * 0.72f, b.d * 0.15f}, b.h * 0.13f, 0.02f, 0.03f, kMetal, 10);
  const float r = std::min(b.w, b.d) * 0.22f;
  b.cylinder(Axis::Y, {0, 0.04f, b.d * 0.18f}, b.h * 0.4f, r, r * 0.85f, kGlass, 16);
  b.box({-0.05f, b.h * 0.9f, b.d / 2}, {0.05f, b.h * 0.96f, b.d / 2 + 0.005f}, kDark);
}

void television(Builder& b, const Rgb& c) {
  const float panel = std::min(0.06f, b.d * 0.3f), stand_h = b.h * 0.12f;
  b.box({-b.w * 0.22f, 0, -b.d / 2}, {b.w * 0.22f, 0.015f, b.d / 2}, c);
  b.box({-0.03f, 0.015f, -panel / 2}, {0.03f, stand_h + 0.02f, panel / 2}, c);
  b.box({-b.w / 2, stand_h, -panel / 2}, {b.w / 2, b.h, panel / 2}, c);
  b.box({-b.w / 2 + 0.015f, stand_h + 0.015f, panel / 2},
        {b.w / 2 - 0.015f, b.h - 0.015f, panel / 2 + 0.003f}, kScreen);
}

void monitor(Builder& b, const Rgb& c) {
  // a screen on a stand behind a keyboard: what ProcTHOR's desktop computer is
  const float panel = 0.03f, stand_h = b.h * 0.18f;
  const float zc = -b.d / 2 + 0.09f;
  b.box({-0.12f, 0, -b.d / 2}, {0.12f, 0.012f, -b.d / 2 + 0.16f}, c);
  b.box({-0.025f, 0.012f, zc - 0.015f}, {0.025f, stand_h + 0.05f, zc + 0.015f}, c);
  b.box({-b.w * 0.32f, stand_h, zc + 0.015f}, {b.w * 0.32f, b.h, zc + 0.015f + panel}, c);
  b.box({-b.w * 0.32f + 0.012f, stand_h + 0.012f, zc + 0.015f + panel},
        {b.w * 0.32f - 0.012f, b.h - 0.012f, zc + 0.018f + panel}, kScreen);
  b.box({-b.w * 0.25f, 0, b.d / 2 - 0.09f}, {b.w * 0.25f, 0.02f, b.d / 2 - 0.01f}, kDark);
  b.box({b.w * 0.32f, 0, b.d / 2 - 0.08f}, {b.w * 0.32f + 0.06f, 0.02f, b.d / 2 - 0.0f}, kDark);
}

void laptop(Builder& b, const Rgb& c) {
  const float base = std::min(0.02f, b.h * 0.1f), lid = 0.008f;
  b.box({-b.w / 2, 0, -b.d / 2 + lid}, {b.w / 2, base, b.d / 2}, c);
  b.box({-b.w / 2 + 0.02f, base, -b.d / 2 + lid + 0.02f},
        {b.w / 2 - 0.02f, base + 0.002f, b.d * 0.1f}, kDark);
  b.box({-b.w / 2, 0, -b.d / 2}, {b.w / 2, b.h, -b.d / 2 + lid}, c);
  b.box({-b.w / 2 + 0.012f, base + 0.012f, -b.d / 2 + lid},
        {b.w / 2 - 0.012f, b.h - 0.012f, -b.d / 2 + lid + 0.002f}, kScreen);
}

void desk_lamp(Builder& b, const Rgb& c) {
  const float r = std::min(b.w, b.d) * 0.4f;
  b.cylinder(Axis::Y, {0, 0, 0}, 0.02f, r, r, c, 16);
  b.cylinder(Axis::Y, {0, 0.02f, -b.d * 0.1f}, b.h * 0.6f, 0.008f, 0.008f, kMetal, 8);
  const float shade_r = std::min(b.w, b.d) / 2;
  b.cylinder(Axis::Y, {0, b.h * 0.6f, 0}, b.h * 0.4f, shade_r, shade_r * 0.45f, c, 16);
}

void floor_lamp(Builder& b, const Rgb& c) {
  const float r = std::min(b.w, b.d) * 0.3f;
  b.cylinder(Axis::Y, {0, 0, 0}, 0.03f, r, r, kDark, 16);
  b.cylinder(Axis::Y, {0, 0.03f, 0}, b.h * 0.78f, 0.012f, 0.012f, kMetal, 8);
  const float shade_r = std::min(b.w, b.d) / 2;
  b.cylinder(Axis::Y, {0, b.h * 0.75f, 0}, b.h * 0.25f, shade_r, shade_r * 0.7f, c, 20);
}

void vacuum(Builder& b, const Rgb& c) {
  b.box({-b.w / 2, 0, -b.d / 2 + b.d * 0.2f}, {b.w / 2, 0.07f, b.d / 2}, kDark);
  b.box({-b.w * 0.3f, 0.07f, -b.d / 2}, {b.w * 0.3f, b.h * 0.55f, b.d * 0.1f}, c);
  b.cylinder(Axis::Y, {0, b.h * 0.55f, -b.d * 0.2f}, b.h * 0.42f, 0.015f, 0.015f, kMetal, 8);
  b.box({-0.06f, b.h - 0.04f, -b.d * 0.2f - 0.02f}, {0.06f, b.h, -b.d * 0.2f + 0.02f}, kDark);
}

void safe(Builder& b, const Rgb& c) {
  b.box({-b.w / 2, 0, -b.d / 2}, {b.w / 2, b.h, b.d / 2 - 0.02f}, c);
  b.box({-b.w / 2 + 0.03f, 0.03f, b.d / 2 - 0.02f}, {b.w / 2 - 0.03f, b.h - 0.03f, b.d / 2},
        shade(c, 1.15f));
  b.cylinder(Axis::Z, {0, b.h * 0.55f, b.d / 2}, 0.02f, 0.04f, 0.04f, kMetal, 16);
  b.box({b.w * 0.25f, b.h * 0.4f, b.d / 2}, {b.w * 0.25f + 0.02f, b.h * 0.6f, b.d / 2 + 0.04f},
        kMetal);
}

// ---- [kitchenware] --------------------------------------------------------------------------

void cup(Builder& b, const Rgb& c) {
  const float r = std::min(b.w, b.d) / 2;
  b.cylinder(Axis::Y, {0, 0, 0}, b.h, r * 0.75f, r, c, 18);
  b.cylinder(Axis::Y, {0, b.h - 0.004f, 0}, 0.005f, r * 0.9f, r * 0.9f, shade(c, 0.55f), 18);
}

void mug(Builder& b, const Rgb& c) {
  // the body is a cylinder on the -x side; the handle fills the rest of the width at +x
  const float body_r = std::min(b.d / 2, b.w * 0.38f);
  const float cx = -b.w / 2 + body_r;
  b.cylinder(Axis::Y, {cx, 0, 0}, b.h, body_r, body_r, c, 20);
  b.cylinder(Axis::Y, {cx, b.h - 0.004f, 0}, 0.005f, body_r * 0.86f, body_r * 0.86f, shade(c, 0.5f),
             20);
  const float reach = b.w - 2 * body_r, tube = std::max(0.006f, reach * 0.22f);
  const float major = std::min(b.h * 0.32f, reach);
  b.torus(Axis::Z, {cx + body_r - tube, b.h * 0.5f, 0}, major, tube, -std::numbers::pi_v<float> / 2,
          std::numbers::pi_v<float> / 2, c, 10, 8);
}

void bowl(Builder& b, const Rgb& c) {
  const float r = std::min(b.w, b.d) / 2;
  b.cylinder(Axis::Y, {0, 0, 0}, b.h * 0.15f, r * 0.4f, r * 0.55f, c, 20);
  b.cylinder(Axis::Y, {0, b.h * 0.15f, 0}, b.h * 0.85f, r * 0.55f, r, c, 20);
  b.cylinder(Axis::Y, {0, b.h - 0.003f, 0}, 0.004f, r * 0.92f, r * 0.92f, shade(c, 0.75f), 20);
}

void plate(Builder& b, const Rgb& c) {
  const float r = std::min(b.w, b.d) / 2;
  b.cylinder(Axis::Y, {0, 0, 0}, b.h * 0.5f, r * 0.6f, r * 0.62f, c, 24);
  b.cylinder(Axis::Y, {0, b.h * 0.3f, 0}, b.h * 0.7f, r * 0.62f, r, shade(c, 0.95f), 24);
}

void pan(Builder& b, const Rgb& c) {
  // a round pan at -z, its handle reaching to +z
  const float r = std::min(b.w / 2, b.d * 0.33f), cz = -b.d / 2 + r;
  b.cylinder(Axis::Y, {0, 0, cz}, b.h * 0.8f, r * 0.85f, r, c, 24);
  b.cylinder(Axis::Y, {0, b.h * 0.8f - 0.004f, cz}, 0.005f, r * 0.9f, r * 0.9f, kMetal, 24);
  b.box({-0.013f, b.h * 0.5f, cz + r - 0.01f}, {0.013f, b.h * 0.75f, b.d / 2}, kDark);
}

void pot(Builder& b, const Rgb& c) {
  const float r = std::min(b.w, b.d) / 2 - 0.025f;
  b.cylinder(Axis::Y, {0, 0, 0}, b.h * 0.85f, r, r, c, 24);
  b.cylinder(Axis::Y, {0, b.h * 0.85f, 0}, b.h * 0.07f, r * 1.02f, r * 0.5f, shade(c, 1.1f), 24);
  b.cylinder(Axis::Y, {0, b.h * 0.92f, 0}, b.h * 0.08f, 0.015f, 0.02f, kDark, 10);
  for (int s : {-1, 1})
    b.box({s > 0 ? r : -r - 0.025f, b.h * 0.62f, -0.03f},
          {s > 0 ? r + 0.025f : -r, b.h * 0.72f, 0.03f}, kDark);
}

void kettle(Builder& b, const Rgb& c) {
  const float r = std::min(b.w, b.d) * 0.36f;
  b.cylinder(Axis::Y, {0, 0, 0}, b.h * 0.68f, r, r * 0.72f, c, 20);
  b.cylinder(Axis::Y, {0, b.h * 0.68f, 0}, b.h * 0.05f, r * 0.72f, r * 0.3f, c, 20);
  // the spout points forward, the handle arches over the lid
  b.cylinder(Axis::Z, {0, b.h * 0.45f, r * 0.8f}, b.d / 2 - r * 0.8f, 0.014f, 0.009f, c, 8);
  b.torus(Axis::Z, {0, b.h * 0.7f, 0}, r * 0.7f, 0.012f, 0, std::numbers::pi_v<float>, kDark, 10,
          6);
}

void bottle(Builder& b, const Rgb& c, const Rgb& cap) {
  const float r = std::min(b.w, b.d) / 2;
  b.cylinder(Axis::Y, {0, 0, 0}, b.h * 0.62f, r, r, c, 18);
  b.cylinder(Axis::Y, {0, b.h * 0.62f, 0}, b.h * 0.15f, r, r * 0.32f, c, 18);
  b.cylinder(Axis::Y, {0, b.h * 0.77f, 0}, b.h * 0.16f, r * 0.32f, r * 0.32f, c, 12);
  b.cylinder(Axis::Y, {0, b.h * 0.93f, 0}, b.h * 0.07f, r * 0.36f, r * 0.36f, cap, 12);
}

void shaker(Builder& b, const Rgb& c, const Rgb& top) {
  const float r = std::min(b.w, b.d) / 2;
  b.cylinder(Axis::Y, {0, 0, 0}, b.h * 0.7f, r * 0.85f, r, kGlass, 16);
  b.cylinder(Axis::Y, {0, b.h * 0.04f, 0}, b.h * 0.55f, r * 0.8f, r * 0.9f, c, 16);
  b.ellipsoid({0, b.h * 0.7f, 0}, {r, b.h * 0.3f, r}, top, 6, 14);
}

void knife(Builder& b, const Rgb& c) {
  const float handle = b.d * 0.4f;
  b.box({-b.w / 2, 0, -b.d / 2}, {b.w / 2, b.h * 0.75f, -b.d / 2 + handle}, c);
  b.box({-b.w * 0.2f, b.h * 0.05f, -b.d / 2 + handle}, {b.w * 0.2f, b.h, b.d / 2}, kMetal);
}

void fork(Builder& b, const Rgb& c) {
  b.box({-b.w * 0.15f, 0, -b.d / 2}, {b.w * 0.15f, b.h * 0.5f, b.d * 0.15f}, c);
  b.box({-b.w / 2, b.h * 0.3f, b.d * 0.15f}, {b.w / 2, b.h * 0.8f, b.d * 0.22f}, c);
  for (int i = 0; i < 4; ++i) {
    const float x = -b.w / 2 + b.w * (0.06f + 0.29f * i);
    b.box({x, b.h * 0.6f, b.d * 0.22f}, {x + b.w * 0.12f, b.h, b.d / 2}, c);
  }
}

void spoon(Builder& b, const Rgb& c) {
  b.box({-b.w * 0.15f, 0, -b.d / 2}, {b.w * 0.15f, b.h * 0.35f, b.d * 0.15f}, c);
  b.ellipsoid({0, b.h * 0.5f, b.d * 0.33f}, {b.w / 2, b.h * 0.5f, b.d * 0.17f}, c, 6, 12);
}

void spatula(Builder& b, const Rgb& c) {
  b.box({-b.w * 0.12f, b.h * 0.3f, -b.d / 2}, {b.w * 0.12f, b.h, b.d * 0.1f}, kDark);
  b.box({-b.w / 2, 0, b.d * 0.1f}, {b.w / 2, b.h * 0.3f, b.d / 2}, c);
}

void ladle(Builder& b, const Rgb& c) {
  const float r = std::min(b.w / 2, b.d * 0.2f);
  b.box({-0.008f, b.h * 0.75f, -b.d / 2}, {0.008f, b.h, b.d / 2 - 2 * r}, c);
  b.ellipsoid({0, b.h * 0.45f, b.d / 2 - r}, {r, b.h * 0.45f, r}, c, 6, 14);
}

// ---- [small objects] ------------------------------------------------------------------------

void book(Builder& b, const Rgb& c) {
  const float cover = std::min(0.003f, b.h * 0.15f);
  b.box({-b.w / 2, 0, -b.d / 2}, {b.w / 2, cover, b.d / 2}, c);
  b.box({-b.w / 2, b.h - cover, -b.d / 2}, {b.w / 2, b.h, b.d / 2}, c);
  b.box({-b.w / 2, 0, -b.d / 2}, {-b.w / 2 + cover, b.h, b.d / 2}, shade(c, 0.85f));
  b.box({-b.w / 2 + cover, cover, -b.d / 2 + 0.003f},
        {b.w / 2 - 0.003f, b.h - cover, b.d / 2 - 0.003f}, kPaper);
}

void slab(Builder& b, const Rgb& c) {
  b.box({-b.w / 2, 0, -b.d / 2}, {b.w / 2, b.h, b.d / 2}, c);
}

void phone(Builder& b, const Rgb& c) {
  slab(b, c);
  b.box({-b.w / 2 + 0.004f, b.h, -b.d / 2 + 0.012f},
        {b.w / 2 - 0.004f, b.h + 0.0005f, b.d / 2 - 0.012f}, kScreen);
}

void remote(Builder& b, const Rgb& c) {
  b.box({-b.w / 2, 0, -b.d / 2}, {b.w / 2, b.h * 0.8f, b.d / 2}, c);
  for (int r = 0; r < 5; ++r)
    for (int k = -1; k <= 1; ++k) {
      const float x = k * b.w * 0.28f, z = b.d * (0.35f - 0.12f * r);
      b.box({x - 0.006f, b.h * 0.8f, z - 0.005f}, {x + 0.006f, b.h, z + 0.005f},
            r == 0 && k == 0 ? Rgb{0.8f, 0.1f, 0.1f} : kWhite);
    }
}

void card(Builder& b, const Rgb& c) {
  slab(b, c);
  b.box({-b.w / 2, b.h, -b.d * 0.3f}, {b.w / 2, b.h + 0.0003f, -b.d * 0.1f}, kDark);
  b.box({-b.w * 0.35f, b.h, b.d * 0.05f}, {-b.w * 0.15f, b.h + 0.0003f, b.d * 0.3f},
        {0.85f, 0.72f, 0.3f});
}

void newspaper(Builder& b, const Rgb& c) {
  slab(b, c);
  for (int i = 0; i < 6; ++i) {
    const float z = -b.d / 2 + b.d * (0.1f + 0.14f * i);
    b.box({-b.w * 0.42f, b.h, z},
          {i == 0 ? b.w * 0.42f : b.w * 0.1f * (i % 3 + 1), b.h + 0.0005f,
           z + b.d * (i == 0 ? 0.1f : 0.05f)},
          kDark);
  }
}

void disc(Builder& b, const Rgb& c) {
  const float r = std::min(b.w, b.d) / 2;
  b.cylinder(Axis::Y, {0, 0, 0}, b.h, r, r, c, 28);
  b.cylinder(Axis::Y, {0, b.h, 0}, 0.0004f, r * 0.15f, r * 0.15f, kDark, 12);
}

void ball(Builder& b, const Rgb& c) {
  b.ellipsoid({0, b.h / 2, 0}, {b.w / 2, b.h / 2, b.d / 2}, c, 10, 16);
  b.torus(Axis::Y, {0, b.h / 2, 0}, b.w / 2, std::max(0.002f, b.w * 0.01f), 0,
          2 * std::numbers::pi_v<float>, kDark, 20, 4);
}

void fruit(Builder& b, const Rgb& c, const Rgb& stem) {
  b.ellipsoid({0, b.h * 0.46f, 0}, {b.w / 2, b.h * 0.46f, b.d / 2}, c, 9, 14);
  b.cylinder(Axis::Y, {0, b.h * 0.85f, 0}, b.h * 0.15f, 0.004f, 0.003f, stem, 6);
}

void ellipsoid(Builder& b, const Rgb& c) {
  b.ellipsoid({0, b.h / 2, 0}, {b.w / 2, b.h / 2, b.d / 2}, c);
}

void lettuce(Builder& b, const Rgb& c) {
  b.ellipsoid({0, b.h * 0.45f, 0}, {b.w * 0.42f, b.h * 0.45f, b.d * 0.42f}, c, 8, 12);
  for (int i = 0; i < 5; ++i) {
    const float t = 2 * std::numbers::pi_v<float> * float(i) / 5;
    b.ellipsoid({std::cos(t) * b.w * 0.22f, b.h * 0.5f, std::sin(t) * b.d * 0.22f},
                {b.w * 0.28f, b.h * 0.5f, b.d * 0.28f}, shade(c, 0.8f + 0.08f * float(i % 3)), 6,
                10);
  }
}

void bread(Builder& b, const Rgb& c) {
  // a loaf: a block with a rounded crust along its length
  const float r = std::min(b.w / 2, b.h / 2);
  b.box({-b.w / 2, 0, -b.d / 2}, {b.w / 2, b.h - r, b.d / 2}, c);
  b.cylinder(Axis::Z, {0, b.h - r, -b.d / 2}, b.d, r, r, shade(c, 0.85f), 16);
}

void pen(Builder& b, const Rgb& c) {
  const float r = std::min(b.w, b.h) / 2;
  b.cylinder(Axis::Z, {0, r, -b.d / 2}, b.d * 0.88f, r, r, c, 10);
  b.cylinder(Axis::Z, {0, r, -b.d / 2 + b.d * 0.88f}, b.d * 0.12f, r, 0.0005f, kPaper, 10);
}

void candle(Builder& b, const Rgb& c) {
  const float r = std::min(b.w, b.d) / 2;
  b.cylinder(Axis::Y, {0, 0, 0}, b.h * 0.82f, r, r, c, 16);
  b.cylinder(Axis::Y, {0, b.h * 0.82f, 0}, b.h * 0.05f, 0.0015f, 0.0015f, kDark, 6);
  b.ellipsoid({0, b.h * 0.93f, 0}, {r * 0.25f, b.h * 0.07f, r * 0.25f}, kFlame, 5, 8);
}

void dumbbell(Builder& b, const Rgb& c) {
  const float r = std::min(b.w, b.h) / 2, bar = r * 0.28f;
  b.cylinder(Axis::Z, {0, r, -b.d / 2}, b.d, bar, bar, kMetal, 10);
  for (float z0 : {-b.d / 2, b.d / 2 - b.d * 0.28f})
    b.cylinder(Axis::Z, {0, r, z0}, b.d * 0.28f, r, r, c, 14);
}

void bat(Builder& b, const Rgb& c) {
  const float r = std::min(b.w, b.d) / 2;
  b.cylinder(Axis::Y, {0, 0, 0}, b.h * 0.02f, r * 0.45f, r * 0.45f, c, 10);
  b.cylinder(Axis::Y, {0, b.h * 0.02f, 0}, b.h * 0.38f, r * 0.28f, r * 0.4f, kDark, 10);
  b.cylinder(Axis::Y, {0, b.h * 0.4f, 0}, b.h * 0.58f, r * 0.4f, r, c, 12);
  b.ellipsoid({0, b.h * 0.98f, 0}, {r, b.h * 0.02f, r}, c, 4, 12);
}

void racket(Builder& b, const Rgb& c) {
  // an oval frame at +z on a handle reaching to -z, lying flat
  const float head_d = b.d * 0.55f, r = std::min(b.w / 2, head_d / 2);
  const float cz = b.d / 2 - head_d / 2, y = b.h / 2;
  b.torus(Axis::Y, {0, y, cz}, r - b.h / 2, b.h / 2, 0, 2 * std::numbers::pi_v<float>, c, 24, 6);
  b.box({-r + b.h, y - 0.002f, cz - r + b.h}, {r - b.h, y + 0.002f, cz + r - b.h}, kWhite);
  b.box({-0.014f, 0, -b.d / 2}, {0.014f, b.h * 0.8f, cz - r + 0.01f}, kDark);
}

void teddy(Builder& b, const Rgb& c) {
  const float w = b.w, h = b.h, d = b.d;
  b.ellipsoid({0, h * 0.3f, 0}, {w * 0.3f, h * 0.28f, d * 0.32f}, c);
  b.ellipsoid({0, h * 0.72f, d * 0.05f}, {w * 0.22f, h * 0.2f, d * 0.26f}, c);
  b.ellipsoid({0, h * 0.68f, d * 0.3f}, {w * 0.09f, h * 0.07f, d * 0.12f}, shade(c, 1.3f), 5, 8);
  b.ellipsoid({0, h * 0.72f, d * 0.42f}, {w * 0.03f, h * 0.025f, d * 0.04f}, kDark, 4, 6);
  for (int s : {-1, 1}) {
    b.ellipsoid({s * w * 0.17f, h * 0.9f, 0}, {w * 0.08f, h * 0.08f, d * 0.08f}, c, 5, 8);
    b.ellipsoid({s * w * 0.36f, h * 0.38f, d * 0.1f}, {w * 0.12f, h * 0.16f, d * 0.13f}, c, 6, 8);
    b.ellipsoid({s * w * 0.2f, h * 0.1f, d * 0.3f}, {w * 0.12f, h * 0.1f, d * 0.2f}, c, 6, 8);
    b.ellipsoid({s * w * 0.09f, h * 0.8f, d * 0.27f}, {w * 0.02f, h * 0.02f, d * 0.02f}, kDark, 4,
                6);
  }
}

void statue(Builder& b, const Rgb& c) {
  b.box({-b.w / 2, 0, -b.d / 2}, {b.w / 2, b.h * 0.12f, b.d / 2}, kDark);
  const float r = std::min(b.w, b.d) * 0.3f;
  b.cylinder(Axis::Y, {0, b.h * 0.12f, 0}, b.h * 0.58f, r, r * 0.75f, c, 14);
  b.ellipsoid({0, b.h * 0.84f, 0}, {r * 0.8f, b.h * 0.16f, r * 0.8f}, c, 8, 12);
}

void clock(Builder& b, const Rgb& c) {
  const float r = std::min(b.w * 0.4f, b.h * 0.42f);
  b.cylinder(Axis::Z, {0, r + 0.01f, -b.d / 2}, b.d * 0.8f, r, r, c, 24);
  b.cylinder(Axis::Z, {0, r + 0.01f, -b.d / 2 + b.d * 0.8f}, b.d * 0.02f, r * 0.85f, r * 0.85f,
             kWhite, 24);
  b.box({-0.002f, r + 0.01f, b.d * 0.32f}, {0.002f, r * 1.7f, b.d * 0.34f}, kDark);
  b.box({0, r + 0.008f, b.d * 0.32f}, {r * 0.55f, r + 0.012f, b.d * 0.34f}, kDark);
  for (int s : {-1, 1}) {
    b.ellipsoid({s * r * 0.6f, b.h - r * 0.25f, -b.d * 0.1f}, {r * 0.3f, r * 0.25f, r * 0.3f},
                kMetal, 5, 10);
    b.box({s * r * 0.6f - 0.004f, 0, -0.004f}, {s * r * 0.6f + 0.004f, 0.012f, 0.004f}, kDark);
  }
}

void watch(Builder& b, const Rgb& c) {
  const float r = std::min(b.w * 0.3f, b.d / 2);
  b.cylinder(Axis::Y, {0, b.h * 0.6f, 0}, b.h * 0.4f, r, r, kMetal, 20);
  b.cylinder(Axis::Y, {0, b.h, 0}, 0.0005f, r * 0.85f, r * 0.85f, kWhite, 20);
  for (int s : {-1, 1})
    b.box({s > 0 ? r * 0.8f : -b.w / 2, 0, -r * 0.6f},
          {s > 0 ? b.w / 2 : -r * 0.8f, b.h * 0.7f, r * 0.6f}, c);
}

void keys(Builder& b, const Rgb& c) {
  const float ring = std::min(b.d, b.w) * 0.3f;
  b.torus(Axis::Y, {-b.w / 2 + ring + 0.003f, b.h / 2, 0}, ring, b.h / 2, 0,
          2 * std::numbers::pi_v<float>, kMetal, 16, 6);
  for (int k = 0; k < 2; ++k) {
    const float z = (k ? 0.2f : -0.2f) * b.d;
    b.box({-b.w / 2 + 2 * ring, 0, z - b.d * 0.12f}, {b.w / 2, b.h * 0.6f, z + b.d * 0.12f},
          k ? c : shade(c, 0.8f));
  }
}

void tissue_box(Builder& b, const Rgb& c) {
  b.box({-b.w / 2, 0, -b.d / 2}, {b.w / 2, b.h * 0.75f, b.d / 2}, c);
  b.ellipsoid({0, b.h * 0.75f, 0}, {b.w * 0.2f, b.h * 0.25f, b.d * 0.25f}, kPaper, 6, 10);
}

void roll(Builder& b, const Rgb& c) {
  const float r = std::min(b.w, b.d) / 2;
  b.cylinder(Axis::Y, {0, 0, 0}, b.h, r, r, c, 20);
  b.cylinder(Axis::Y, {0, b.h, 0}, 0.0008f, r * 0.35f, r * 0.35f, kBrown, 12);
}

void spray_bottle(Builder& b, const Rgb& c) {
  const float body_d = std::min(b.d * 0.6f, b.w * 2);
  b.box({-b.w / 2, 0, -b.d / 2}, {b.w / 2, b.h * 0.7f, -b.d / 2 + body_d}, c);
  b.cylinder(Axis::Y, {0, b.h * 0.7f, -b.d / 2 + body_d / 2}, b.h * 0.12f, b.w * 0.35f, b.w * 0.3f,
             kWhite, 10);
  b.box({-b.w * 0.4f, b.h * 0.82f, -b.d / 2}, {b.w * 0.4f, b.h, b.d / 2}, kWhite);
  b.box({-b.w * 0.2f, b.h * 0.62f, -b.d / 2 + body_d + 0.005f},
        {b.w * 0.2f, b.h * 0.82f, -b.d / 2 + body_d + 0.02f}, kWhite);
}

void soap_bottle(Builder& b, const Rgb& c) {
  b.box({-b.w / 2, 0, -b.d / 2}, {b.w / 2, b.h * 0.72f, b.d / 2}, c);
  b.cylinder(Axis::Y, {0, b.h * 0.72f, 0}, b.h * 0.2f, b.d * 0.22f, b.d * 0.15f, kWhite, 10);
  b.box({-0.006f, b.h * 0.9f, -0.006f}, {0.006f, b.h, b.d / 2}, kWhite);
}

void sponge(Builder& b, const Rgb& c) {
  b.box({-b.w / 2, 0, -b.d / 2}, {b.w / 2, b.h * 0.7f, b.d / 2}, c);
  b.box({-b.w / 2, b.h * 0.7f, -b.d / 2}, {b.w / 2, b.h, b.d / 2}, {0.25f, 0.55f, 0.3f});
}

void aluminum_foil(Builder& b, const Rgb& c) {
  b.box({-b.w / 2, 0, -b.d / 2}, {b.w / 2, b.h, b.d / 2}, c);
  b.box({-b.w / 2 - 0.001f, b.h * 0.2f, -b.d / 2 - 0.001f},
        {b.w / 2 + 0.001f, b.h * 0.4f, b.d / 2 + 0.001f}, kMetal);
}

void pillow(Builder& b, const Rgb& c) {
  b.box({-b.w * 0.42f, b.h * 0.2f, -b.d * 0.42f}, {b.w * 0.42f, b.h * 0.8f, b.d * 0.42f}, c);
  b.ellipsoid({0, b.h / 2, 0}, {b.w / 2, b.h / 2, b.d / 2}, c, 8, 14);
}

void boots(Builder& b, const Rgb& c) {
  const float bw = b.w * 0.42f;
  for (int s : {-1, 1}) {
    const float x0 = s < 0 ? -b.w / 2 : b.w / 2 - bw;
    b.box({x0, 0, -b.d / 2}, {x0 + bw, b.h, -b.d / 2 + b.d * 0.45f}, c);
    b.box({x0, 0, -b.d / 2 + b.d * 0.45f}, {x0 + bw, b.h * 0.22f, b.d / 2}, c);
    b.box({x0 - 0.002f, 0, -b.d / 2 - 0.002f}, {x0 + bw + 0.002f, 0.015f, b.d / 2 + 0.002f},
          kRubber);
  }
}

void plant(Builder& b, const Rgb& c) {
  const float r = std::min(b.w, b.d) * 0.3f;
  b.cylinder(Axis::Y, {0, 0, 0}, b.h * 0.3f, r * 0.75f, r, kTerracotta, 16);
  b.cylinder(Axis::Y, {0, b.h * 0.3f - 0.01f, 0}, 0.011f, r * 0.95f, r * 0.95f, kBrown, 16);
  b.cylinder(Axis::Y, {0, b.h * 0.3f, 0}, b.h * 0.3f, 0.01f, 0.008f, kBrown, 6);
  const float fw = b.w / 2, fd = b.d / 2, fy = b.h * 0.68f, fr = b.h * 0.32f;
  b.ellipsoid({0, fy, 0}, {fw * 0.7f, fr, fd * 0.7f}, c, 8, 12);
  for (int i = 0; i < 4; ++i) {
    const float t = std::numbers::pi_v<float> * (0.25f + 0.5f * i);
    b.ellipsoid({std::cos(t) * fw * 0.45f, fy - fr * 0.2f, std::sin(t) * fd * 0.45f},
                {fw * 0.55f, fr * 0.6f, fd * 0.55f}, shade(c, 0.85f + 0.1f * float(i % 2)), 6, 10);
  }
}

void vase(Builder& b, const Rgb& c) {
  const float r = std::min(b.w, b.d) / 2;
  b.cylinder(Axis::Y, {0, 0, 0}, b.h * 0.05f, r * 0.5f, r * 0.55f, c, 16);
  b.ellipsoid({0, b.h * 0.38f, 0}, {r, b.h * 0.35f, r}, c, 10, 16);
  b.cylinder(Axis::Y, {0, b.h * 0.65f, 0}, b.h * 0.3f, r * 0.38f, r * 0.5f, c, 16);
  b.cylinder(Axis::Y, {0, b.h * 0.95f, 0}, b.h * 0.05f, r * 0.6f, r * 0.62f, shade(c, 0.9f), 16);
}

void floor_decor(Builder& b, const Rgb& c) {
  // a tall floor vase holding a few dry branches
  const float r = std::min(b.w, b.d) / 2;
  b.cylinder(Axis::Y, {0, 0, 0}, b.h * 0.45f, r * 0.6f, r, c, 18);
  b.cylinder(Axis::Y, {0, b.h * 0.45f, 0}, b.h * 0.1f, r, r * 0.4f, c, 18);
  for (int i = 0; i < 5; ++i) {
    const float t = 2 * std::numbers::pi_v<float> * float(i) / 5;
    const float x = std::cos(t) * r * 0.25f, z = std::sin(t) * r * 0.25f;
    b.cylinder(Axis::Y, {x, b.h * 0.5f, z}, b.h * (0.42f + 0.02f * float(i % 3)), 0.006f, 0.003f,
               kBrown, 5);
    b.ellipsoid({x * 3, b.h * (0.85f + 0.03f * float(i % 3)), z * 3},
                {r * 0.3f, b.h * 0.06f, r * 0.3f}, kLeaf, 4, 6);
  }
}

void table_decor(Builder& b, const Rgb& c) {
  // a shallow bowl with three decorative balls
  const float r = std::min(b.w, b.d) / 2;
  b.cylinder(Axis::Y, {0, 0, 0}, b.h * 0.45f, r * 0.5f, r, c, 20);
  static constexpr Rgb kBalls[] = {{0.8f, 0.7f, 0.4f}, {0.55f, 0.2f, 0.2f}, {0.9f, 0.9f, 0.85f}};
  for (int i = 0; i < 3; ++i) {
    const float t = 2 * std::numbers::pi_v<float> * float(i) / 3;
    const float br = std::min(r * 0.38f, b.h * 0.3f);
    b.ellipsoid({std::cos(t) * r * 0.35f, b.h - br, std::sin(t) * r * 0.35f}, {br, br, br},
                kBalls[i], 6, 10);
  }
}

void watering_can(Builder& b, const Rgb& c) {
  const float r = std::min(b.w / 2, b.d * 0.3f), cz = -b.d / 2 + r;
  b.cylinder(Axis::Y, {0, 0, cz}, b.h * 0.65f, r, r * 0.9f, c, 18);
  b.cylinder(Axis::Z, {0, b.h * 0.3f, cz + r * 0.8f}, b.d - 2 * r * 0.9f, 0.012f, 0.01f, c, 8);
  b.cylinder(Axis::Z, {0, b.h * 0.3f, b.d / 2 - 0.035f}, 0.035f, 0.012f, 0.025f, c, 10);
  b.torus(Axis::X, {0, b.h * 0.65f, cz}, std::min(r * 0.8f, b.h * 0.33f), 0.01f, 0,
          std::numbers::pi_v<float>, shade(c, 0.8f), 10, 6);
}

void garbage_bag(Builder& b, const Rgb& c) {
  b.ellipsoid({0, b.h * 0.42f, 0}, {b.w / 2, b.h * 0.42f, b.d / 2}, c, 9, 14);
  b.cylinder(Axis::Y, {0, b.h * 0.8f, 0}, b.h * 0.08f, b.w * 0.12f, b.w * 0.06f, c, 8);
  b.ellipsoid({0, b.h * 0.93f, 0}, {b.w * 0.1f, b.h * 0.07f, b.d * 0.1f}, shade(c, 0.8f), 5, 8);
}

void garbage_can(Builder& b, const Rgb& c) {
  const float r = std::min(b.w, b.d) / 2;
  b.cylinder(Axis::Y, {0, 0, 0}, b.h * 0.92f, r * 0.85f, r * 0.97f, c, 20);
  b.cylinder(Axis::Y, {0, b.h * 0.92f, 0}, b.h * 0.08f, r, r, shade(c, 0.75f), 20);
}

void hamper(Builder& b, const Rgb& c) {
  b.box({-b.w / 2 + 0.02f, 0, -b.d / 2 + 0.02f}, {b.w / 2 - 0.02f, b.h * 0.92f, b.d / 2 - 0.02f},
        c);
  for (int i = 1; i < 6; ++i) {
    const float y = b.h * 0.92f * float(i) / 6;
    b.box({-b.w / 2 + 0.015f, y - 0.008f, -b.d / 2 + 0.015f},
          {b.w / 2 - 0.015f, y + 0.008f, b.d / 2 - 0.015f}, shade(c, 0.8f));
  }
  b.box({-b.w / 2, b.h * 0.92f, -b.d / 2}, {b.w / 2, b.h, b.d / 2}, shade(c, 0.9f));
}

void cardboard_box(Builder& b, const Rgb& c) {
  b.box({-b.w / 2, 0, -b.d / 2}, {b.w / 2, b.h, b.d / 2}, c);
  b.box({-0.03f, b.h, -b.d / 2 - 0.001f}, {0.03f, b.h + 0.001f, b.d / 2 + 0.001f},
        {0.8f, 0.72f, 0.55f});
  b.box({-0.03f, b.h * 0.85f, b.d / 2}, {0.03f, b.h, b.d / 2 + 0.001f}, {0.8f, 0.72f, 0.55f});
}

// ---- [bathroom] -----------------------------------------------------------------------------

void toilet(Builder& b, const Rgb& c) {
  // tank against the wall at -z, a bowl on a pedestal reaching forward, the seat on the bowl
  const float tank_d = std::min(0.2f, b.d * 0.25f), seat_y = std::min(0.42f, b.h * 0.45f);
  b.box({-b.w / 2, seat_y * 0.9f, -b.d / 2}, {b.w / 2, b.h - 0.02f, -b.d / 2 + tank_d}, c);
  b.box({-b.w / 2 - 0.005f, b.h - 0.02f, -b.d / 2 - 0.005f},
        {b.w / 2 + 0.005f, b.h, -b.d / 2 + tank_d + 0.005f}, shade(c, 0.95f));
  const float rz = (b.d - tank_d) / 2, rx = b.w * 0.48f;
  const float cz = -b.d / 2 + tank_d + rz * 0.95f;
  b.box({-b.w * 0.2f, 0, -b.d / 2 + tank_d * 0.4f}, {b.w * 0.2f, seat_y * 0.75f, cz + rz * 0.2f},
        c);
  b.ellipsoid({0, seat_y * 0.7f, cz}, {rx, seat_y * 0.3f, rz}, c, 8, 16);
  b.box({-b.w * 0.3f, seat_y * 0.7f, -b.d / 2 + tank_d}, {b.w * 0.3f, seat_y * 0.98f, cz},
        shade(c, 0.97f));
  b.torus(Axis::Y, {0, seat_y - 0.012f, cz}, rx * 0.72f, 0.018f, 0, 2 * std::numbers::pi_v<float>,
          kWhite, 20, 6);
}

void basin(Builder& b, const Rgb& c) {
  const float rim = std::min(0.05f, b.w * 0.08f);
  b.box({-b.w / 2, 0, -b.d / 2}, {b.w / 2, b.h, -b.d / 2 + rim * 2}, c);
  b.box({-b.w / 2, 0, b.d / 2 - rim}, {b.w / 2, b.h, b.d / 2}, c);
  for (int s : {-1, 1})
    b.box({s < 0 ? -b.w / 2 : b.w / 2 - rim, 0, -b.d / 2},
          {s < 0 ? -b.w / 2 + rim : b.w / 2, b.h, b.d / 2}, c);
  b.box({-b.w / 2 + rim, 0, -b.d / 2 + 2 * rim}, {b.w / 2 - rim, b.h * 0.15f, b.d / 2 - rim},
        shade(c, 0.8f));
  b.cylinder(Axis::Y, {0, b.h * 0.15f, 0}, 0.002f, 0.02f, 0.02f, kMetal, 10);
  // the tap on the back rim
  b.cylinder(Axis::Y, {0, b.h, -b.d / 2 + rim}, 0.12f, 0.015f, 0.012f, kMetal, 10);
  b.cylinder(Axis::Z, {0, b.h + 0.11f, -b.d / 2 + rim}, 0.1f, 0.01f, 0.01f, kMetal, 8);
}

void faucet(Builder& b, const Rgb& c) {
  const float r = std::min(b.w, b.d) * 0.12f;
  b.cylinder(Axis::Y, {0, 0, -b.d / 2 + r * 2}, 0.015f, r * 2, r * 2, c, 14);
  b.cylinder(Axis::Y, {0, 0.015f, -b.d / 2 + r * 2}, b.h * 0.75f, r, r * 0.9f, c, 12);
  b.cylinder(Axis::Z, {0, b.h * 0.72f, -b.d / 2 + r * 2}, b.d - r * 2, r * 0.7f, r * 0.6f, c, 10);
  b.box({-b.w / 2, b.h * 0.8f, -b.d / 2 + r}, {b.w / 2, b.h, -b.d / 2 + r * 3}, c);
}

void shower_head(Builder& b, const Rgb& c) {
  const float zb = -b.d / 2 + 0.02f;
  b.box({-b.w * 0.3f, b.h * 0.35f, -b.d / 2}, {b.w * 0.3f, b.h * 0.45f, -b.d / 2 + 0.04f}, c);
  b.cylinder(Axis::Y, {0, 0, zb}, b.h * 0.92f, 0.012f, 0.012f, c, 8);
  b.cylinder(Axis::Z, {0, b.h * 0.92f, zb}, b.d * 0.55f, 0.012f, 0.012f, c, 8);
  const float r = std::min(b.w / 2, b.d * 0.3f);
  b.cylinder(Axis::Y, {0, b.h - 0.05f, b.d / 2 - r}, 0.05f, r, r * 0.5f, c, 16);
}

void shower_curtain(Builder& b, const Rgb& c) {
  b.cylinder(Axis::X, {-b.w / 2, b.h - 0.015f, 0}, b.w, 0.012f, 0.012f, kMetal, 8);
  // a drawn-back curtain is a bunch of vertical folds
  const int folds = 5;
  const float r = std::min(b.w / (2 * folds) * 1.3f, b.d / 2);
  for (int i = 0; i < folds; ++i) {
    const float x = -b.w / 2 + r + (b.w - 2 * r) * float(i) / float(folds - 1);
    const float z = (i % 2 ? 0.3f : -0.3f) * (b.d / 2 - r);
    b.cylinder(Axis::Y, {x, 0.02f, z}, b.h - 0.06f, r * 1.1f, r * 0.8f,
               shade(c, 0.9f + 0.07f * float(i % 3)), 10);
  }
}

void towel(Builder& b, const Rgb& c) {
  b.box({-b.w / 2, 0, -b.d / 2}, {b.w / 2, b.h, b.d / 2}, c);
  for (float y : {b.h * 0.12f, b.h * 0.18f})
    b.box({-b.w / 2 - 0.001f, y, -b.d / 2 - 0.001f},
          {b.w / 2 + 0.001f, y + 0.015f, b.d / 2 + 0.001f}, kWhite);
}

void towel_holder(Builder& b, const Rgb& c) {
  const float r = std::min(b.h, b.d) * 0.2f;
  for (int s : {-1, 1}) {
    const float x = s * (b.w / 2 - 0.02f);
    b.box({x - 0.02f, b.h * 0.2f, -b.d / 2}, {x + 0.02f, b.h * 0.8f, -b.d / 2 + 0.01f}, c);
    b.cylinder(Axis::Z, {x, b.h / 2, -b.d / 2}, b.d - r, r * 0.8f, r * 0.8f, c, 8);
  }
  b.cylinder(Axis::X, {-b.w / 2, b.h / 2, b.d / 2 - r}, b.w, r, r, c, 10);
}

void ring_holder(Builder& b, const Rgb& c) {
  b.box({-b.w * 0.2f, b.h * 0.8f, -b.d / 2}, {b.w * 0.2f, b.h, -b.d / 2 + b.d * 0.25f}, c);
  b.box({-0.006f, b.h * 0.8f, -b.d / 2}, {0.006f, b.h, b.d * 0.1f}, c);
  const float tube = std::min(b.w, b.d) * 0.08f, major = b.w / 2 - tube;
  b.torus(Axis::Z, {0, b.h - tube - major, b.d * 0.1f}, major, tube, 0,
          2 * std::numbers::pi_v<float>, c, 20, 6);
}

void paper_hanger(Builder& b, const Rgb& c) {
  b.box({-b.w / 2, b.h * 0.5f, -b.d / 2}, {-b.w / 2 + 0.02f, b.h, -b.d / 2 + 0.04f}, c);
  b.box({-b.w / 2, b.h * 0.72f, -b.d / 2}, {b.w / 2, b.h * 0.78f, -b.d / 2 + 0.015f}, c);
  const float r = std::min(b.h / 2, b.d / 2);
  b.cylinder(Axis::X, {-b.w / 2 + 0.02f, b.h - r, b.d / 2 - r}, b.w - 0.03f, r, r, kPaper, 16);
}

void light_switch(Builder& b, const Rgb& c) {
  b.box({-b.w / 2, 0, -b.d / 2}, {b.w / 2, b.h, b.d * 0.1f}, c);
  b.box({-b.w * 0.15f, b.h * 0.35f, b.d * 0.1f}, {b.w * 0.15f, b.h * 0.65f, b.d / 2},
        shade(c, 0.9f));
}

// ---- [building] -----------------------------------------------------------------------------

void frame_around(Builder& b, float bar, float depth_lo, float depth_hi, const Rgb& c,
                  bool with_sill) {
  b.box({-b.w / 2, 0, depth_lo}, {-b.w / 2 + bar, b.h, depth_hi}, c);
  b.box({b.w / 2 - bar, 0, depth_lo}, {b.w / 2, b.h, depth_hi}, c);
  b.box({-b.w / 2, b.h - bar, depth_lo}, {b.w / 2, b.h, depth_hi}, c);
  if (with_sill) b.box({-b.w / 2, 0, depth_lo}, {b.w / 2, bar, depth_hi}, c);
}

void painting(Builder& b, const Rgb& c) {
  const float bar = std::min(0.04f, std::min(b.w, b.h) * 0.07f);
  frame_around(b, bar, -b.d / 2, b.d / 2, kDarkWood, true);
  // a simple landscape: sky over a field with a sun, so a canvas reads as a picture
  const float z0 = -b.d / 2 + 0.003f, z1 = b.d / 2 - 0.004f;
  const float horizon = b.h * 0.42f;
  b.box({-b.w / 2 + bar, bar, z0}, {b.w / 2 - bar, horizon, z1}, shade(c, 0.8f));
  b.box({-b.w / 2 + bar, horizon, z0}, {b.w / 2 - bar, b.h - bar, z1}, {0.55f, 0.7f, 0.85f});
  const float r = std::min(b.w, b.h) * 0.09f;
  b.cylinder(Axis::Z, {b.w * 0.22f, b.h * 0.72f, z1}, 0.0015f, r, r, {0.95f, 0.8f, 0.35f}, 16);
}

void window_frame(Builder& b, const Rgb& c) {
  const float bar = std::min(0.06f, std::min(b.w, b.h) * 0.06f);
  frame_around(b, bar, -b.d / 2, b.d / 2, c, true);
  b.box({-bar / 3, bar, -b.d / 4}, {bar / 3, b.h - bar, b.d / 4}, c);
  b.box({-b.w / 2 + bar, b.h * 0.5f - bar / 3, -b.d / 4},
        {b.w / 2 - bar, b.h * 0.5f + bar / 3, b.d / 4}, c);
  b.box({-b.w / 2 + bar, bar, -0.004f}, {b.w / 2 - bar, b.h - bar, 0.004f}, kGlass);
}

void doorframe(Builder& b, const Rgb& c) {
  const float bar = std::min(0.08f, b.w * 0.06f);
  frame_around(b, bar, -b.d / 2, b.d / 2, c, false);
}

void doorway(Builder& b, const Rgb& c) {
  const float bar = std::min(0.08f, b.w * 0.06f);
  frame_around(b, bar, -b.d / 2, b.d / 2, kWhite, false);
  const float t = std::min(0.04f, b.d * 0.4f);
  b.box({-b.w / 2 + bar, 0, -t / 2}, {b.w / 2 - bar, b.h - bar, t / 2}, c);
  for (float y : {b.h * 0.2f, b.h * 0.55f})
    b.box({-b.w / 2 + bar + 0.08f, y, t / 2},
          {b.w / 2 - bar - 0.08f, y + b.h * 0.3f, t / 2 + 0.004f}, shade(c, 0.9f));
  b.box({b.w / 2 - bar - 0.12f, b.h * 0.47f, t / 2}, {b.w / 2 - bar - 0.04f, b.h * 0.49f, b.d / 2},
        kMetal);
}

void blinds(Builder& b, const Rgb& c) {
  // a rolled-up blind: a head rail over the roll, a weighted bottom bar
  b.box({-b.w / 2, b.h * 0.75f, -b.d / 2}, {b.w / 2, b.h, b.d / 2}, shade(c, 0.85f));
  const float r = std::min(b.h * 0.3f, b.d / 2);
  b.cylinder(Axis::X, {-b.w / 2 + 0.01f, b.h * 0.75f - r, 0}, b.w - 0.02f, r, r, c, 14);
  b.box({-b.w / 2 + 0.02f, 0, -0.004f}, {b.w / 2 - 0.02f, b.h * 0.75f - r, 0.004f}, c);
  b.box({-b.w / 2 + 0.02f, 0, -0.008f}, {b.w / 2 - 0.02f, 0.012f, 0.008f}, kMetal);
}

void plunger(Builder& b, const Rgb& c) {
  const float r = std::min(b.w, b.d) / 2;
  b.cylinder(Axis::Y, {0, 0, 0}, b.h * 0.15f, r, r * 0.55f, c, 16);
  b.cylinder(Axis::Y, {0, b.h * 0.15f, 0}, b.h * 0.85f, 0.012f, 0.012f, kWood, 8);
}

void scrub_brush(Builder& b, const Rgb& c) {
  const float r = std::min(b.w, b.d) / 2;
  b.cylinder(Axis::Y, {0, 0, 0}, b.h * 0.42f, r * 0.9f, r, c, 16);
  b.cylinder(Axis::Y, {0, b.h * 0.42f, 0}, b.h * 0.58f, 0.01f, 0.01f, shade(c, 0.8f), 8);
  b.ellipsoid({0, b.h, 0}, {0.018f, 0.012f, 0.018f}, shade(c, 0.8f), 4, 8);
}

// ---- [table] --------------------------------------------------------------------------------

const std::map<std::string, Recipe, std::less<>>& recipes() {
  static const std::map<std::string, Recipe, std::less<>> kRecipes = {
      {"aluminum_foil", aluminum_foil},
      {"armchair", [](Builder& b, const Rgb& c) { armchair(b, c, 1); }},
      {"ball", ball},
      {"basin", basin},
      {"bat", bat},
      {"bed", bed},
      {"blinds", blinds},
      {"book", book},
      {"boots", boots},
      {"bottle", [](Builder& b, const Rgb& c) { bottle(b, c, kWhite); }},
      {"bowl", bowl},
      {"box", slab},
      {"bread", bread},
      {"candle", candle},
      {"card", card},
      {"cardboard_box", cardboard_box},
      {"cart", cart},
      {"chair", chair},
      {"clock", clock},
      {"coffee_machine", coffee_machine},
      {"counter", counter},
      {"cup", cup},
      {"desk", desk},
      {"desk_lamp", desk_lamp},
      {"disc", disc},
      {"dog_bed", dog_bed},
      {"doorframe", doorframe},
      {"doorway", doorway},
      {"dresser", dresser},
      {"dumbbell", dumbbell},
      {"ellipsoid", ellipsoid},
      {"faucet", faucet},
      {"floor_decor", floor_decor},
      {"floor_lamp", floor_lamp},
      {"fork", fork},
      {"fridge", fridge},
      {"fruit", [](Builder& b, const Rgb& c) { fruit(b, c, kBrown); }},
      {"garbage_bag", garbage_bag},
      {"garbage_can", garbage_can},
      {"hamper", hamper},
      {"keys", keys},
      {"kettle", kettle},
      {"knife", knife},
      {"ladle", ladle},
      {"laptop", laptop},
      {"lettuce", lettuce},
      {"light_switch", light_switch},
      {"microwave", microwave},
      {"monitor", monitor},
      {"mug", mug},
      {"newspaper", newspaper},
      {"nightstand", nightstand},
      {"ottoman", ottoman},
      {"painting", painting},
      {"pan", pan},
      {"paper_hanger", paper_hanger},
      {"pen", pen},
      {"phone", phone},
      {"pillow", pillow},
      {"plant", plant},
      {"plate", plate},
      {"plunger", plunger},
      {"pot", pot},
      {"racket", racket},
      {"remote", remote},
      {"ring_holder", ring_holder},
      {"roll", roll},
      {"round_door_appliance", round_door_appliance},
      {"safe", safe},
      {"scrub_brush", scrub_brush},
      {"shaker", [](Builder& b, const Rgb& c) { shaker(b, c, kMetal); }},
      {"shelves", shelves},
      {"shower_curtain", shower_curtain},
      {"shower_head", shower_head},
      {"slab", slab},
      {"soap_bottle", soap_bottle},
      {"sofa", [](Builder& b, const Rgb& c) { armchair(b, c, 3); }},
      {"spatula", spatula},
      {"sponge", sponge},
      {"spoon", spoon},
      {"spray_bottle", spray_bottle},
      {"statue", statue},
      {"stool", stool},
      {"table", table},
      {"table_decor", table_decor},
      {"teddy", teddy},
      {"television", television},
      {"tissue_box", tissue_box},
      {"toaster", toaster},
      {"toilet", toilet},
      {"tomato", [](Builder& b, const Rgb& c) { fruit(b, c, kLeaf); }},
      {"towel", towel},
      {"towel_holder", towel_holder},
      {"tv_stand", tv_stand},
      {"vacuum", vacuum},
      {"vase", vase},
      {"watch", watch},
      {"watering_can", watering_can},
      {"window", window_frame},
      {"wine_bottle",
       [](Builder& b, const Rgb& c) {
         bottle(b, c, {0.45f, 0.1f, 0.12f});
       }},
  };
  return kRecipes;
}

}  // namespace

const std::vector<std::string>& primitive_kinds() {
  static const std::vector<std::string> kinds = [] {
    std::vector<std::string> out;
    for (const auto& [name, recipe] : recipes()) out.push_back(name);
    return out;
  }();
  return kinds;
}

core::Result<Mesh> make_primitive(std::string_view kind, const core::Vec3& size_m,
                                  const std::array<float, 3>& rgb) {
  auto it = recipes().find(kind);
  if (it == recipes().end())
    return core::Error{"", "unknown primitive \"" + std::string(kind) + "\""};
  if (!(size_m.x > 0 && size_m.y > 0 && size_m.z > 0) || !std::isfinite(size_m.x) ||
      !std::isfinite(size_m.y) || !std::isfinite(size_m.z))
    return core::Error{"", "primitive \"" + std::string(kind) + "\" needs a positive size"};
  Builder builder(float(size_m.x), float(size_m.y), float(size_m.z));
  it->second(builder, rgb);
  const std::vector<RawPart> parts = builder.take_parts();
  // cylinders and spheres (22.5 degrees between facets or less) shade smooth, boxes flat
  Mesh mesh = finish_mesh(parts, {}, 40);
  mesh.source = "primitive:" + std::string(kind);
  return mesh;
}

}  // namespace cogddn::sim
