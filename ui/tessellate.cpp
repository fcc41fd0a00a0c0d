#include "ui/tessellate.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace balance::ui {

namespace {

constexpr int kMinCircleSegments = 12;
constexpr int kMaxCircleSegments = 512;

struct Emitter {
  std::vector<Vertex>& out;
  double fringe;  // width of the anti-aliasing ramp, in the batch's units (1 px)

  void vertex(Vec2 p, std::uint32_t col) {
    out.push_back({static_cast<float>(p.x), static_cast<float>(p.y), -1, -1, col});
  }
  void tri(Vec2 a, std::uint32_t ca, Vec2 b, std::uint32_t cb, Vec2 c, std::uint32_t cc) {
    vertex(a, ca);
    vertex(b, cb);
    vertex(c, cc);
  }

  // A convex polygon with an anti-aliasing fringe: the core is inset by half the fringe
  // (full colour), the rim outset by half the fringe (transparent), so coverage ramps
  // linearly across one pixel centred on the true edge (as ImGui's anti-aliased fill).
  void convex(std::vector<Vec2> pts, const Color& c) {
    const std::size_t n = pts.size();
    if (n < 3) return;
    double area2 = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 a = pts[i], b = pts[(i + 1) % n];
      area2 += a.x * b.y - b.x * a.y;
    }
    if (area2 == 0) return;
    if (area2 < 0) std::reverse(pts.begin(), pts.end());  // counterclockwise from here on
    const std::uint32_t solid = packColor(c);
    const std::uint32_t clear = packColor({c.r, c.g, c.b, 0});
    // Outward normal at each vertex: the mean of its two edges' normals, scaled so the
    // offset edges stay parallel to the originals (miter), limited at sharp corners.
    std::vector<Vec2> inner(n), outer(n);
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 p = pts[i], prev = pts[(i + n - 1) % n], next = pts[(i + 1) % n];
      const auto edgeNormal = [](Vec2 a, Vec2 b) {
        const double dx = b.x - a.x, dy = b.y - a.y, l = std::hypot(dx, dy);
        return l > 0 ? Vec2{dy / l, -dx / l} : Vec2{0, 0};
      };
      const Vec2 n0 = edgeNormal(prev, p), n1 = edgeNormal(p, next);
      Vec2 m{n0.x + n1.x, n0.y + n1.y};
      const double d2 = m.x * m.x + m.y * m.y;
      // |m|^2 = 2 + 2 cos(angle between the normals); miter length 2 / |m|^2, capped at 4.
      const double k = d2 > 0.5 ? 2.0 / d2 : 4.0;
      m = {m.x * k * 0.5 * fringe, m.y * k * 0.5 * fringe};
      inner[i] = {p.x - m.x, p.y - m.y};
      outer[i] = {p.x + m.x, p.y + m.y};
    }
    for (std::size_t i = 1; i + 1 < n; ++i)
      tri(inner[0], solid, inner[i], solid, inner[i + 1], solid);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t j = (i + 1) % n;
      tri(inner[i], solid, outer[i], clear, outer[j], clear);
      tri(inner[i], solid, outer[j], clear, inner[j], solid);
    }
  }

  // A ring between radii r0 < r1, anti-aliased on both boundaries.
  void ring(Vec2 centre, double r0, double r1, int n, const Color& c) {
    const std::uint32_t solid = packColor(c);
    const std::uint32_t clear = packColor({c.r, c.g, c.b, 0});
    const double h = 0.5 * fringe;
    const double radii[4] = {std::max(0.0, r0 - h), r0 + h, std::max(r0 + h, r1 - h), r1 + h};
    const std::uint32_t cols[4] = {clear, solid, solid, clear};
    const double two_pi = 2.0 * std::numbers::pi;
    for (int i = 0; i < n; ++i) {
      const double t0 = two_pi * i / n, t1 = two_pi * (i + 1) / n;
      for (int band = 0; band < 3; ++band) {
        const auto at = [&](double r, double t) {
          return Vec2{centre.x + r * std::cos(t), centre.y + r * std::sin(t)};
        };
        const Vec2 a = at(radii[band], t0), b = at(radii[band + 1], t0);
        const Vec2 d = at(radii[band], t1), e = at(radii[band + 1], t1);
        tri(a, cols[band], b, cols[band + 1], e, cols[band + 1]);
        tri(a, cols[band], e, cols[band + 1], d, cols[band]);
      }
    }
  }
};

std::vector<Vec2> arc(Vec2 c, double r, double a0, double a1, int n) {
  std::vector<Vec2> pts;
  for (int i = 0; i <= n; ++i) {
    const double t = a0 + (a1 - a0) * i / n;
    pts.push_back({c.x + r * std::cos(t), c.y + r * std::sin(t)});
  }
  return pts;
}

void circle(const Circle& c, double px_per_unit, Emitter& e) {
  const double outer = c.outline > 0 ? c.radius + 0.5 * c.outline : c.radius;
  const int n = circleSegments(outer * px_per_unit);
  if (c.outline <= 0) {
    std::vector<Vec2> pts = arc(c.centre, c.radius, 0, 2.0 * std::numbers::pi, n);
    pts.pop_back();  // the last point repeats the first
    e.convex(std::move(pts), c.fill);
    return;
  }
  e.ring(c.centre, std::max(0.0, c.radius - 0.5 * c.outline), outer, n, c.fill);
}

void segment(const Segment& s, double px_per_unit, Emitter& e) {
  const double dx = s.b.x - s.a.x, dy = s.b.y - s.a.y;
  const double len = std::hypot(dx, dy);
  if (len <= 0) return;
  const double h = 0.5 * s.width;
  if (!s.round_caps) {
    const Vec2 n{-dy / len * h, dx / len * h};
    e.convex({{s.a.x + n.x, s.a.y + n.y},
              {s.b.x + n.x, s.b.y + n.y},
              {s.b.x - n.x, s.b.y - n.y},
              {s.a.x - n.x, s.a.y - n.y}},
             s.color);
    return;
  }
  // A stadium (convex): a half circle around each end.
  const double a = std::atan2(dy, dx);
  const int half = std::max(kMinCircleSegments / 2, circleSegments(h * px_per_unit) / 2);
  const double pi = std::numbers::pi;
  std::vector<Vec2> pts = arc(s.b, h, a - 0.5 * pi, a + 0.5 * pi, half);
  const std::vector<Vec2> back = arc(s.a, h, a + 0.5 * pi, a + 1.5 * pi, half);
  pts.insert(pts.end(), back.begin(), back.end());
  e.convex(std::move(pts), s.color);
}

void shape(const Shape& sh, double px_per_unit, Emitter& e, const TextLayout& layout) {
  if (const auto* p = std::get_if<Polygon>(&sh.geometry)) {
    e.convex(p->points, p->fill);
  } else if (const auto* c = std::get_if<Circle>(&sh.geometry)) {
    circle(*c, px_per_unit, e);
  } else if (const auto* s = std::get_if<Segment>(&sh.geometry)) {
    segment(*s, px_per_unit, e);
  } else if (const auto* t = std::get_if<Text>(&sh.geometry)) {
    if (layout) layout(*t, e.out);
  }
}

}  // namespace

std::uint32_t packColor(const Color& c) {
  const auto q = [](float v) {
    return static_cast<std::uint32_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
  };
  return q(c.r) | (q(c.g) << 8) | (q(c.b) << 16) | (q(c.a) << 24);
}

int circleSegments(double r_px) {
  const double n = std::ceil(2.0 * std::numbers::pi * std::max(r_px, 0.0) / kMaxChordPx);
  return static_cast<int>(std::clamp(n, double(kMinCircleSegments), double(kMaxCircleSegments)));
}

void tessellate(const DrawList& list, const View& view, Mesh& out, const TextLayout& layout) {
  Emitter world{out.world, kFringePx / view.px_per_m};
  for (const Shape& sh : list.shapes()) {
    if (sh.space == Space::World) shape(sh, view.px_per_m, world, layout);
  }
  Emitter screen{out.screen, kFringePx};
  for (const Shape& sh : list.shapes()) {
    if (sh.space == Space::Screen) shape(sh, 1.0, screen, layout);
  }
}

}  // namespace balance::ui
