// Tessellation: the triangles cover exactly the shapes' areas (closed forms), in draw order.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "ui/tessellate.h"

namespace balance::ui {
namespace {

double area(const std::vector<Vertex>& v) {
  double a = 0;
  for (std::size_t i = 0; i + 2 < v.size(); i += 3) {
    a += 0.5 * std::abs((v[i + 1].x - v[i].x) * (v[i + 2].y - v[i].y) -
                        (v[i + 2].x - v[i].x) * (v[i + 1].y - v[i].y));
  }
  return a;
}

View unitView() {
  View v;
  v.width_px = 100;
  v.height_px = 100;
  v.px_per_m = 100;
  return v;
}

TEST(Tessellate, PolygonAreaIsExact) {
  DrawList d;
  d.add("p", Space::World, Polygon{{{0, 0}, {2, 0}, {2, 1}, {0, 1}}, {}});
  Mesh m;
  tessellate(d, unitView(), m);
  EXPECT_EQ(m.world.size(), 6u);
  EXPECT_NEAR(area(m.world), 2.0, 1e-6);
}

TEST(Tessellate, DiscAreaWithinTheChordError) {
  // An inscribed n-gon has area (n/2) r^2 sin(2 pi / n).
  DrawList d;
  const double r = 0.5;
  d.add("c", Space::World, Circle{{0, 0}, r, {}, 0});
  Mesh m;
  tessellate(d, unitView(), m);
  const int n = circleSegments(r * 100);
  EXPECT_EQ(n, static_cast<int>(std::ceil(2 * std::numbers::pi * 50 / kMaxChordPx)));
  EXPECT_NEAR(area(m.world), 0.5 * n * r * r * std::sin(2 * std::numbers::pi / n), 1e-5);
  EXPECT_NEAR(area(m.world), std::numbers::pi * r * r, 1e-3 * std::numbers::pi * r * r);
}

TEST(Tessellate, RingAndRoundSegment) {
  DrawList d;
  d.add("ring", Space::World, Circle{{0, 0}, 1.0, {}, 0.2});
  Mesh m;
  tessellate(d, unitView(), m);
  // Annulus 0.9..1.1: pi (1.1^2 - 0.9^2), within the polygonal error.
  EXPECT_NEAR(area(m.world), std::numbers::pi * (1.21 - 0.81), 2e-3);
  DrawList s;
  s.add("seg", Space::World, Segment{{0, 0}, {1, 0}, 0.2, {}, true});
  Mesh ms;
  tessellate(s, unitView(), ms);
  // Body 1 x 0.2 plus two half n-gons of radius 0.1 (n = circleSegments(10 px)), each
  // (n/2) (1/2) r^2 sin(2 pi / n)... written as the n/2 triangles of the caps' fans.
  const int half = circleSegments(10.0) / 2;
  const double caps = 2 * half * 0.5 * 0.01 * std::sin(std::numbers::pi / half);
  EXPECT_NEAR(area(ms.world), 0.2 + caps, 1e-6);
  EXPECT_NEAR(caps, std::numbers::pi * 0.01, 0.02 * std::numbers::pi * 0.01);
}

TEST(Tessellate, WorldFirstThenScreenInListOrderAndTextThroughTheLayout) {
  DrawList d;
  d.add("s1", Space::Screen, Polygon{{{0, 0}, {1, 0}, {1, 1}}, {1, 0, 0, 1}});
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
  ASSERT_EQ(m.world.size(), 3u);
  EXPECT_EQ(m.world[0].rgba, packColor({0, 1, 0, 1}));
  ASSERT_EQ(m.screen.size(), 4u);
  EXPECT_EQ(m.screen[0].rgba, packColor({1, 0, 0, 1}));
  EXPECT_EQ(m.screen[3].rgba, packColor({0, 0, 1, 1}));
}

TEST(Tessellate, PackColorIsRgbaLittleEndian) {
  EXPECT_EQ(packColor({1, 0, 0, 1}), 0xFF0000FFu);
  EXPECT_EQ(packColor({0, 0, 1, 0.5f}), 0x80FF0000u);
}

}  // namespace
}  // namespace balance::ui
