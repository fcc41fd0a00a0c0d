// The latency-check patch with a scripted input timeline (no window).

#include <gtest/gtest.h>

#include "ui/color.h"
#include "ui/latency_check.h"
#include "ui/tessellate.h"

namespace balance::ui {
namespace {
namespace BALANCE_UNITY_ID {

constexpr std::int64_t kMs = 1'000'000;

Color patchColour(const LatencyCheck& c) {
  View v;
  v.width_px = 640;
  v.height_px = 360;
  DrawList d;
  c.draw(v, d);
  const Shape* s = d.find("latency_patch");
  EXPECT_NE(s, nullptr);
  EXPECT_EQ(s->space, Space::Screen);
  const auto& p = std::get<Polygon>(s->geometry);
  // Bottom-left corner, max(40 px, height / 8) square.
  EXPECT_DOUBLE_EQ(p.points[0].x, 0.0);
  EXPECT_DOUBLE_EQ(p.points[2].y, 360.0);
  EXPECT_DOUBLE_EQ(p.points[1].x, 45.0);
  return p.fill;
}

TEST(LatencyCheck, PatchFollowsTheUndelayedInputAndTimesEachCrossing) {
  LatencyCheck c(0.5);
  InputTimeline tl;
  c.update(tl);
  EXPECT_EQ(packColor(patchColour(c)), packColor(palette::kFlashOff));
  tl.push(10 * kMs, 0.4);  // below: nothing
  c.update(tl);
  c.presented(12 * kMs);
  EXPECT_FALSE(c.on());
  EXPECT_TRUE(c.latenciesMs().empty());
  tl.push(20 * kMs, 0.6);  // crosses up at 20 ms
  tl.push(21 * kMs, 0.9);
  c.update(tl);
  EXPECT_TRUE(c.on());
  EXPECT_EQ(packColor(patchColour(c)), packColor(palette::kFlashOn));
  c.presented(27 * kMs);
  c.presented(44 * kMs);  // later frames add nothing
  ASSERT_EQ(c.latenciesMs().size(), 1u);
  EXPECT_FLOAT_EQ(c.latenciesMs()[0], 7.0f);
  // Down and up again within one frame: no net change, nothing to time.
  tl.push(50 * kMs, 0.1);
  tl.push(52 * kMs, 0.8);
  c.update(tl);
  c.presented(60 * kMs);
  EXPECT_TRUE(c.on());
  EXPECT_EQ(c.latenciesMs().size(), 1u);
  // Down: timed from the event that crossed.
  tl.push(70 * kMs, 0.2);
  c.update(tl);
  c.presented(79 * kMs);
  ASSERT_EQ(c.latenciesMs().size(), 2u);
  EXPECT_FLOAT_EQ(c.latenciesMs()[1], 9.0f);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::ui
