// Ticks and their labels (figures/ticks.h): a label printed from a tick reads back as the
// tick's value (issue 20: a figure that shows a wrong number is worse than none).

#include "figures/ticks.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace balance::figures {
namespace {
namespace BALANCE_UNITY_ID {

TEST(Ticks, NiceStepIsOneTwoTwoAndAHalfOrFiveTimesAPowerOfTen) {
  EXPECT_DOUBLE_EQ(niceStep(150.0, 6), 25.0);  // raw 25
  EXPECT_DOUBLE_EQ(niceStep(25.0, 5), 5.0);
  EXPECT_DOUBLE_EQ(niceStep(15.0, 6), 2.5);
  EXPECT_DOUBLE_EQ(niceStep(1.0, 6), 0.2);  // raw 0.1667
  EXPECT_DOUBLE_EQ(niceStep(0.2, 6), 0.05);
  EXPECT_DOUBLE_EQ(niceStep(30.0, 6), 5.0);
  EXPECT_DOUBLE_EQ(niceStep(9.0, 1), 10.0);
  EXPECT_THROW(niceStep(0.0, 6), std::invalid_argument);
  EXPECT_THROW(niceStep(1.0, 0), std::invalid_argument);
}

TEST(Ticks, DigitsAreThoseTheStepNeeds) {
  EXPECT_EQ(stepDigits(25.0), 0);
  EXPECT_EQ(stepDigits(2.5), 1);
  EXPECT_EQ(stepDigits(0.5), 1);
  EXPECT_EQ(stepDigits(0.25), 2);
  EXPECT_EQ(stepDigits(0.05), 2);
  EXPECT_EQ(stepDigits(0.2), 1);
}

// Over many ranges, every label parses back to its tick's value exactly (to rounding), and
// ticks are the step's multiples inside the range.
TEST(Ticks, EveryLabelReadsBackAsItsValue) {
  const double ranges[][2] = {{0, 150},     {0, 25},  {0, 15},           {-30, 0},     {-10, 0},
                              {0.75, 1.75}, {0, 0.2}, {-0.377, 150.377}, {1e-4, 9e-4}, {-2.5, 2.5},
                              {79.3, 150},  {0, 1},   {-1, 1e-12}};
  for (const auto& r : ranges) {
    for (int target : {2, 4, 6, 8}) {
      const auto ticks = niceTicks(r[0], r[1], target);
      ASSERT_FALSE(ticks.empty()) << r[0] << ".." << r[1];
      const double step = niceStep(r[1] - r[0], target);
      for (const auto& t : ticks) {
        EXPECT_GE(t.value, r[0] - 1e-9 * step);
        EXPECT_LE(t.value, r[1] + 1e-9 * step);
        // The label is the value itself, not a rounding of it.
        EXPECT_NEAR(std::stod(t.label), t.value, 1e-9 * step) << t.label << " for " << t.value;
        if (std::stod(t.label) == 0.0) {
          EXPECT_NE(t.label[0], '-') << "negative zero";
        }
      }
    }
  }
}

TEST(Ticks, AQuarterStepPrintsItsFraction) {
  const auto t = niceTicks(0.0, 15.0, 6);
  ASSERT_EQ(t.size(), 7u);
  EXPECT_EQ(t[1].label, "2.5");
  EXPECT_EQ(t[3].label, "7.5");
  EXPECT_EQ(t[6].label, "15.0");
}

TEST(Ticks, ZeroPrintsWithoutASign) {
  EXPECT_EQ(tickLabel(-1e-17, 0), "0");
  EXPECT_EQ(tickLabel(-1e-17, 2), "0.00");
  const auto t = niceTicks(-30.0, 0.0, 6);
  EXPECT_EQ(t.back().label, "0");
  EXPECT_EQ(t.front().label, "-30");
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::figures
