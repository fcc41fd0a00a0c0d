// Tessellation: the triangles, weighted by their (linearly interpolated) alpha, cover
// exactly the shapes' areas (closed forms, up to the fringe's O(fringe^2) corner terms),
// and come out in draw order.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "ui/tessellate.h"

namespace balance::ui {
namespace {
namespace BALANCE_UNITY_ID {

// Integral of alpha over the triangles: alpha is linear over each, so its integral is the
// triangle's area times the mean of its vertices' alphas.
double coverage(const std::vector<Vertex>& v) {
  double a = 0;
  for (std::size_t i = 0; i + 2 < v.size(); i += 3) {
    const double area = 0.5 * std::abs((v[i + 1].x - v[i].x) * (v[i + 2].y - v[i].y) -
                                       (v[i + 2].x - v[i].x) * (v[i + 1].y - v[i].y));
    const double alpha =
        ((v[i].rgba >> 24) + (v[i + 1].rgba >> 24) + (v[i + 2].rgba >> 24)) / (3.0 * 255.0);
    a += area * alpha;
  }
  return a;
}

View unitView() {  // 100 px per metre: the fringe is 0.01 m wide
  View v;
  v.width_px = 100;
  v.height_px = 100;
  v.px_per_m = 100;
  return v;
}

TEST(Tessellate, PolygonCoverageIsItsArea) {
  for (bool clockwise : {false, true}) {
    DrawList d;
    Polygon p{{{0, 0}, {2, 0}, {2, 1}, {0, 1}}, {1, 1, 1, 1}};
    if (clockwise) std::reverse(p.points.begin(), p.points.end());
    d.add("p", Space::World, p);
    Mesh m;
    tessellate(d, unitView(), m);
    // n - 2 core triangles and 2 n fringe triangles.
    EXPECT_EQ(m.world.size(), 3u * (2 + 8));
    EXPECT_NEAR(coverage(m.world), 2.0, 1e-3);
  }
}

TEST(Tessellate, TheFringeStraddlesTheEdgeByHalfAPixel) {
  DrawList d;
  d.add("p", Space::World, Polygon{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {1, 1, 1, 1}});
  Mesh m;
  tessellate(d, unitView(), m);
  float lo = 1e9f, hi = -1e9f;
  for (const Vertex& v : m.world) {
    lo = std::min(lo, v.x);
    hi = std::max(hi, v.x);
  }
  EXPECT_NEAR(lo, -0.005, 1e-6);
  EXPECT_NEAR(hi, 1.005, 1e-6);
}

TEST(Tessellate, DiscCoverageWithinTheChordError) {
  DrawList d;
  const double r = 0.5;
  d.add("c", Space::World, Circle{{0, 0}, r, {1, 1, 1, 1}, 0});
  Mesh m;
  tessellate(d, unitView(), m);
  const int n = circleSegments(r * 100);
  EXPECT_EQ(n, static_cast<int>(std::ceil(2 * std::numbers::pi * 50 / kMaxChordPx)));
  // The inscribed n-gon has area (n/2) r^2 sin(2 pi / n).
  EXPECT_NEAR(coverage(m.world), 0.5 * n * r * r * std::sin(2 * std::numbers::pi / n), 1e-4);
  EXPECT_NEAR(coverage(m.world), std::numbers::pi * r * r, 1e-3 * std::numbers::pi * r * r);
}

TEST(Tessellate, RingAndRoundSegmentCoverage) {
  DrawList d;
  d.add("ring", Space::World, Circle{{0, 0}, 1.0, {1, 1, 1, 1}, 0.2});
  Mesh m;
  tessellate(d, unitView(), m);
  // Annulus 0.9..1.1: pi (1.1^2 - 0.9^2), within the polygonal error.
  EXPECT_NEAR(coverage(m.world), std::numbers::pi * (1.21 - 0.81), 2e-3);
  DrawList s;
  s.add("seg", Space::World, Segment{{0, 0}, {1, 0}, 0.2, {1, 1, 1, 1}, true});
  Mesh ms;
  tessellate(s, unitView(), ms);
  // Body 1 x 0.2 plus two half polygons of radius 0.1 with `half` chords each.
  const int half = circleSegments(10.0) / 2;
  const double caps = 2 * half * 0.5 * 0.01 * std::sin(std::numbers::pi / half);
  EXPECT_NEAR(coverage(ms.world), 0.2 + caps, 1e-4);
  EXPECT_NEAR(caps, std::numbers::pi * 0.01, 0.02 * std::numbers::pi * 0.01);
}

TEST(Tessellate, WorldFirstThenScreenInListOrderAndTextThroughTheLayout) {
  DrawList d;
  d.add("s1", Space::Screen, Polygon{{{0, 0}, {10, 0}, {10, 10}}, {1, 0, 0, 1}});
  d.add("w1", Space::World, Polygon{{{0, 0}, {1, 0}, {1, 1}}, {0, 1, 0, 1}});
  d.add("t", Text{"hi", {0, 0}, 10, {0, 0, 1, 1}, Align::Left});
  Mesh m;
  int texts = 0;
  tessellate(d, unitView(), m, [&](const Text& t, std::vector<Vertex>& out) {
    ++texts;
    EXPECT_EQ(t.text, "hi");
    out.push_back({0, 0, 0.5f, 0.5f, packColor(t.color)});
  });
  EXPECT_EQ(texts, 1);
  ASSERT_EQ(m.world.size(), 3u * 7);
  EXPECT_EQ(m.world[0].rgba, packColor({0, 1, 0, 1}));
  ASSERT_EQ(m.screen.size(), 3u * 7 + 1);
  EXPECT_EQ(m.screen[0].rgba, packColor({1, 0, 0, 1}));
  EXPECT_EQ(m.screen.back().rgba, packColor({0, 0, 1, 1}));
  // Screen shapes' fringe is one pixel wide in pixels.
  EXPECT_NEAR(coverage({m.screen.begin(), m.screen.end() - 1}), 50.0, 0.5);
}

TEST(Tessellate, PackColorIsRgbaLittleEndian) {
  EXPECT_EQ(packColor({1, 0, 0, 1}), 0xFF0000FFu);
  EXPECT_EQ(packColor({0, 0, 1, 0.5f}), 0x80FF0000u);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::ui
