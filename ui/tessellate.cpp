#include "ui/tessellate.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace balance::ui {

namespace {

constexpr int kMinCircleSegments = 12;
constexpr int kMaxCircleSegments = 512;

void tri(std::vector<Vertex>& out, Vec2 a, Vec2 b, Vec2 c, std::uint32_t col) {
  out.push_back({static_cast<float>(a.x), static_cast<float>(a.y), -1, -1, col});
  out.push_back({static_cast<float>(b.x), static_cast<float>(b.y), -1, -1, col});
  out.push_back({static_cast<float>(c.x), static_cast<float>(c.y), -1, -1, col});
}

void polygon(const Polygon& p, std::vector<Vertex>& out) {
  const std::uint32_t col = packColor(p.fill);
  for (std::size_t i = 1; i + 1 < p.points.size(); ++i) {
    tri(out, p.points[0], p.points[i], p.points[i + 1], col);
  }
}

Vec2 onCircle(Vec2 c, double r, double a) { return {c.x + r * std::cos(a), c.y + r * std::sin(a)}; }

// A fan from `c` over angles [a0, a1].
void fan(Vec2 c, double r, double a0, double a1, int n, std::uint32_t col, std::vector<Vertex>& out) {
  for (int i = 0; i < n; ++i) {
    const double t0 = a0 + (a1 - a0) * i / n;
    const double t1 = a0 + (a1 - a0) * (i + 1) / n;
    tri(out, c, onCircle(c, r, t0), onCircle(c, r, t1), col);
  }
}

void circle(const Circle& c, double px_per_unit, std::vector<Vertex>& out) {
  const std::uint32_t col = packColor(c.fill);
  const double outer = c.outline > 0 ? c.radius + 0.5 * c.outline : c.radius;
  const int n = circleSegments(outer * px_per_unit);
  const double two_pi = 2.0 * std::numbers::pi;
  if (c.outline <= 0) {
    fan(c.centre, c.radius, 0, two_pi, n, col, out);
    return;
  }
  const double inner = std::max(0.0, c.radius - 0.5 * c.outline);
  for (int i = 0; i < n; ++i) {
    const double t0 = two_pi * i / n, t1 = two_pi * (i + 1) / n;
    const Vec2 a = onCircle(c.centre, inner, t0), b = onCircle(c.centre, outer, t0);
    const Vec2 d = onCircle(c.centre, inner, t1), e = onCircle(c.centre, outer, t1);
    tri(out, a, b, e, col);
    tri(out, a, e, d, col);
  }
}

void segment(const Segment& s, double px_per_unit, std::vector<Vertex>& out) {
  const std::uint32_t col = packColor(s.color);
  const double dx = s.b.x - s.a.x, dy = s.b.y - s.a.y;
  const double len = std::hypot(dx, dy);
  if (len <= 0) return;
  const double h = 0.5 * s.width;
  const Vec2 n{-dy / len * h, dx / len * h};
  const Vec2 p0{s.a.x + n.x, s.a.y + n.y}, p1{s.b.x + n.x, s.b.y + n.y};
  const Vec2 p2{s.b.x - n.x, s.b.y - n.y}, p3{s.a.x - n.x, s.a.y - n.y};
  tri(out, p0, p1, p2, col);
  tri(out, p0, p2, p3, col);
  if (s.round_caps) {
    const double a = std::atan2(dy, dx);
    const int half = std::max(kMinCircleSegments / 2, circleSegments(h * px_per_unit) / 2);
    const double pi = std::numbers::pi;
    fan(s.b, h, a - 0.5 * pi, a + 0.5 * pi, half, col, out);
    fan(s.a, h, a + 0.5 * pi, a + 1.5 * pi, half, col, out);
  }
}

void shape(const Shape& sh, double px_per_unit, std::vector<Vertex>& out, const TextLayout& layout) {
  if (const auto* p = std::get_if<Polygon>(&sh.geometry)) {
    polygon(*p, out);
  } else if (const auto* c = std::get_if<Circle>(&sh.geometry)) {
    circle(*c, px_per_unit, out);
  } else if (const auto* s = std::get_if<Segment>(&sh.geometry)) {
    segment(*s, px_per_unit, out);
  } else if (const auto* t = std::get_if<Text>(&sh.geometry)) {
    if (layout) layout(*t, out);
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
  for (const Shape& sh : list.shapes()) {
    if (sh.space == Space::World) shape(sh, view.px_per_m, out.world, layout);
  }
  for (const Shape& sh : list.shapes()) {
    if (sh.space == Space::Screen) shape(sh, 1.0, out.screen, layout);
  }
}

}  // namespace balance::ui
