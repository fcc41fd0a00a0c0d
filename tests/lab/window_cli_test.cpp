// balancelab window's command line: bad input is refused before any window opens, and a
// machine without a display gets a one-line explanation and exit code 2 (as the set-up
// screen and `run --window`). The window itself is tested in window_test.cpp (under Xvfb).

#include <gtest/gtest.h>

#include <cstdlib>

#include "tests/app/run_command.h"

namespace balance {
namespace {
namespace BALANCE_UNITY_ID {

using testing::runBalancelab;

struct BadInput {
  const char* args;
  const char* message;
};

class WindowBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(WindowBadInput, OneLineErrorNamingTheArgumentExit2) {
  const auto r = runBalancelab(GetParam().args);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(GetParam().message), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, WindowBadInput,
    ::testing::Values(BadInput{"window --model 1.1.1 --input pen", "--input"},
                      BadInput{"window --model 1.1.1 --size 5x5", "--size"},
                      BadInput{"window --model 1.1.1 --dead-zone 1", "--dead-zone"},
                      BadInput{"window --model 1.1.1 --mouse-span 0", "--mouse-span"},
                      BadInput{"window --model 1.1.1 --pace -1", "--pace"},
                      BadInput{"window --model 1.1.1 --target 1", "--target"},
                      BadInput{"window --model 7.1.1", "--model"}));

TEST(WindowCli, NoDisplayIsAClearOneLineError) {
  ::unsetenv("DISPLAY");
  ::unsetenv("WAYLAND_DISPLAY");
  const auto r = runBalancelab("window --model 1.1.1 --frames 1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("cannot open a window"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance
