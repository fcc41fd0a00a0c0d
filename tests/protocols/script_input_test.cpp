// Scripted input: the CSV format and its hold interpolation (protocols/script_input.h).

#include "protocols/script_input.h"

#include <gtest/gtest.h>

#include "protocols/diagnostics.h"

namespace balance::protocols {
namespace {

TEST(InputScript, HoldsTheLatestSampleNotLaterThanTheStep) {
  const auto s = InputScript::parse("# a comment\n\nt,u\n0.1,0.5\n0.25,-1\n1.0,0.125\n", "s.csv");
  EXPECT_EQ(s.size(), 3u);
  EXPECT_EQ(s.at(0.0), 0.0);  // before the first sample
  EXPECT_EQ(s.at(0.099), 0.0);
  EXPECT_EQ(s.at(100 * 0.001), 0.5);  // step 100 of 1 ms: 0.1 within rounding counts
  EXPECT_EQ(s.at(0.2), 0.5);
  EXPECT_EQ(s.at(0.25), -1.0);
  EXPECT_EQ(s.at(0.999), -1.0);
  EXPECT_EQ(s.at(1.0), 0.125);
  EXPECT_EQ(s.at(50.0), 0.125);  // held after the last sample
  EXPECT_DOUBLE_EQ(s.lastTime(), 1.0);
}

TEST(InputScript, ReportsEveryBadLine) {
  try {
    InputScript::parse("t,u\n0,0\n0,0.5\nx,1\n1,2\n2\n3,0.5,1\n", "bad.csv");
    FAIL() << "no error";
  } catch (const InputError& e) {
    const auto& d = e.diagnostics();
    ASSERT_EQ(d.size(), 5u) << e.what();
    EXPECT_EQ(d[0].pos.line, 3);  // t not increasing
    EXPECT_EQ(d[1].pos.line, 4);  // t not a number
    EXPECT_EQ(d[2].pos.line, 5);  // u out of [-1, 1]
    EXPECT_EQ(d[2].pos.column, 3);
    EXPECT_EQ(d[3].pos.line, 6);  // one value
    EXPECT_EQ(d[4].pos.line, 7);  // three values
    EXPECT_NE(std::string(e.what()).find("bad.csv:5:3: u = '2' is not a number in [-1, 1]"),
              std::string::npos)
        << e.what();
  }
}

TEST(InputScript, NeedsTheHeaderAndSamples) {
  EXPECT_THROW(InputScript::parse("time,u\n0,0\n", "h.csv"), InputError);
  EXPECT_THROW(InputScript::parse("t,u\n", "e.csv"), InputError);
  EXPECT_THROW(InputScript::parse("", "e.csv"), InputError);
  EXPECT_THROW(InputScript::load("/nonexistent/script.csv"), InputError);
}

}  // namespace
}  // namespace balance::protocols
