// Scripted input: the CSV format and its hold interpolation (protocols/script_input.h).

#include "protocols/script_input.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "protocols/diagnostics.h"

namespace balance::protocols {
namespace {
namespace BALANCE_UNITY_ID {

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

TEST(InputScript, AcceptsTheByteOrderMarkASpreadsheetWrites) {
  const auto s = InputScript::parse("\xEF\xBB\xBFt,u\n0,0.5\n", "excel.csv");
  EXPECT_EQ(s.size(), 1u);
  EXPECT_EQ(s.at(0.0), 0.5);
}

TEST(InputScript, ANulByteAfterANumberIsRefused) {
  const std::string text = std::string("t,u\n0,0.1") + '\0' + "\n";
  EXPECT_THROW(InputScript::parse(text, "nul.csv"), InputError);
  const std::string in_t = std::string("t,u\n0") + '\0' + "5,0.1\n";
  EXPECT_THROW(InputScript::parse(in_t, "nul.csv"), InputError);
}

std::string loadProblem(const std::string& path) {
  try {
    InputScript::load(path);
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostics().size(), 1u);
    return e.diagnostics().at(0).message;
  }
  return "<loaded>";
}

TEST(InputScript, RefusesWhatIsNotARegularFileOfAScriptsSize) {
  const std::string dir = ::testing::TempDir();
  EXPECT_NE(loadProblem(dir).find("is a folder, not a file: give the path of the input script"),
            std::string::npos)
      << loadProblem(dir);
  // /dev/zero never ends; a FIFO blocks until a writer comes: both refused at once.
  EXPECT_NE(loadProblem("/dev/zero").find("not a regular file"), std::string::npos);
  const std::string fifo = dir + "balancelab_script_fifo_" + std::to_string(::getpid());
  std::remove(fifo.c_str());
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NE(loadProblem(fifo).find("not a regular file"), std::string::npos);
  std::remove(fifo.c_str());
  // A file larger than any script (sparse: nothing is written to the disk).
  const std::string big = dir + "balancelab_script_big_" + std::to_string(::getpid()) + ".csv";
  std::ofstream(big) << "t,u\n";
  ASSERT_EQ(::truncate(big.c_str(), static_cast<off_t>(kMaxScriptBytes) + 1), 0);
  EXPECT_NE(loadProblem(big).find("(the limit for the input script is 64 MiB)"), std::string::npos)
      << loadProblem(big);
  std::remove(big.c_str());
  EXPECT_NE(loadProblem("/nonexistent/script.csv").find("no such file"), std::string::npos);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::protocols
