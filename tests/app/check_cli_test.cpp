// balancelab check, run as a user runs it: bundled protocols pass; every problem of every
// file is printed as file:line:column: message with exit code 2.

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/app/run_command.h"
#include "tests/protocols/bad_protocol.h"

namespace balance {
namespace {
namespace BALANCE_UNITY_ID {

using testing::runBalancelab;

const std::string kLibrary = std::string(BALANCE_SOURCE_DIR) + "/protocols/library/";

std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path =
      ::testing::TempDir() + "check_" + std::to_string(::getpid()) + "_" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(CheckCli, BundledProtocolsPass) {
  const auto r = runBalancelab("check " + kLibrary + "*.toml");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  int ok = 0;
  for (std::size_t p = r.out.find(": ok: "); p != std::string::npos;
       p = r.out.find(": ok: ", p + 1))
    ++ok;
  EXPECT_EQ(ok, 7) << r.out;  // issue 5's six and reaction-time.toml
}

TEST(CheckCli, ReportsEveryProblemWithItsPosition) {
  const std::string bad = writeTemp("bad.toml", testing::kBadProtocol);
  const std::string good = kLibrary + "quickstart.toml";
  const auto r = runBalancelab("check " + bad + " " + good);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(bad + ":7:16: visual_delay = -0.5 is out of range"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find(bad + ":8:24: 'Q' is not a gain of stick-cart under force control"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find(bad + ":10:1: unknown key 'ordr' in block 'block 1'; did you mean 'order'?"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find(bad + ": 3 problems"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find(good + ": ok"), std::string::npos)
      << r.out;  // the good one is still checked
  std::remove(bad.c_str());
}

TEST(CheckCli, JsonReport) {
  const std::string bad = writeTemp("syntax.toml", "[study]\nname = \"x\"\nversion = \n");
  const auto r = runBalancelab("check --json " + bad + " " + kLibrary + "stick-length.toml");
  EXPECT_EQ(r.exit_code, 2);
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["files"].size(), 2u);
  EXPECT_FALSE(j["files"][0]["ok"].get<bool>());
  ASSERT_EQ(j["files"][0]["errors"].size(), 1u);
  EXPECT_EQ(j["files"][0]["errors"][0]["line"], 3);
  EXPECT_EQ(j["files"][0]["errors"][0]["column"], 11);
  EXPECT_TRUE(j["files"][1]["ok"].get<bool>());
  EXPECT_EQ(j["files"][1]["study"], "stick-length");
  EXPECT_EQ(j["files"][1]["staircase_blocks"], 1);
  std::remove(bad.c_str());
}

TEST(CheckCli, MissingFileAndNoFile) {
  const auto r = runBalancelab("check /nonexistent/p.toml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/nonexistent/p.toml: cannot read the file"), std::string::npos) << r.err;
  EXPECT_EQ(runBalancelab("check").exit_code, 2);
  EXPECT_EQ(runBalancelab("check --help").exit_code, 0);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance
