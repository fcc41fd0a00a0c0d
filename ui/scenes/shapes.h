#pragma once
// Small geometric helpers shared by the plant scenes.

#include <cmath>

#include "ui/draw_list.h"

namespace balance::ui::shapes {

inline Vec2 add(Vec2 a, Vec2 b) {
  return {a.x + b.x, a.y + b.y};
}
inline Vec2 scale(Vec2 a, double s) {
  return {a.x * s, a.y * s};
}
// Unit vector at angle a from the +x axis (counterclockwise).
inline Vec2 dir(double a) {
  return {std::cos(a), std::sin(a)};
}
// Unit vector at angle a from the +y axis, counterclockwise (a tilted "up").
inline Vec2 up(double a) {
  return {-std::sin(a), std::cos(a)};
}

// The rectangle spanned from `origin` by u in [u0, u1] along `eu` and v in [v0, v1] along `ev`.
inline Polygon rect(Vec2 origin, Vec2 eu, Vec2 ev, double u0, double u1, double v0, double v1,
                    Color c) {
  const auto p = [&](double u, double v) { return add(origin, add(scale(eu, u), scale(ev, v))); };
  return Polygon{{p(u0, v0), p(u1, v0), p(u1, v1), p(u0, v1)}, c};
}

}  // namespace balance::ui::shapes
