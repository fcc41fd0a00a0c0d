// `balancelab` with no subcommand as a user meets it: without a display one line on stderr
// (the console needs a display; the headless subcommands exist) and exit 2, also when SDL
// cannot reach the display named; under a private Xvfb the set-up screen opens (closed by
// the hidden test option --launcher-max-frames). `--help` still prints the help. Driving the
// set-up screen into a session is tested in-process (launcher_test.cpp).

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "tests/app/run_command.h"
#include "tests/ui/xvfb_server.h"

namespace balance {
namespace {
namespace BALANCE_UNITY_ID {

using testing::runBalancelab;

// Sets (or, with nullptr, unsets) an environment variable for the scope.
class EnvVar {
 public:
  EnvVar(const char* name, const char* value) : name_(name) {
    const char* old = std::getenv(name);
    had_ = old != nullptr;
    if (had_) old_ = old;
    if (value != nullptr) {
      ::setenv(name, value, 1);
    } else {
      ::unsetenv(name);
    }
  }
  ~EnvVar() {
    if (had_) {
      ::setenv(name_, old_.c_str(), 1);
    } else {
      ::unsetenv(name_);
    }
  }
  EnvVar(const EnvVar&) = delete;
  EnvVar& operator=(const EnvVar&) = delete;

 private:
  const char* name_;
  bool had_ = false;
  std::string old_;
};

TEST(LauncherCli, WithoutADisplayOneLineAndExit2) {
  const EnvVar x("DISPLAY", nullptr), w("WAYLAND_DISPLAY", nullptr);
  const auto r = runBalancelab("");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("needs a display"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("balancelab --help"), std::string::npos) << r.err;
}

TEST(LauncherCli, ADisplaySdlCannotOpenIsTheSameOneLineAndExit2) {
  const EnvVar x("DISPLAY", ":59999"), w("WAYLAND_DISPLAY", nullptr);  // no such X server
  // SDL then also tries Wayland; libwayland prints its own line when XDG_RUNTIME_DIR is
  // unset (as here under ctest, never in a desktop session): give it one, so the line
  // counted is ours.
  const std::string runtime = ::testing::TempDir() + "launcher-xdg-" + std::to_string(::getpid());
  std::filesystem::create_directories(runtime);
  std::filesystem::permissions(runtime, std::filesystem::perms::owner_all);
  const EnvVar xdg("XDG_RUNTIME_DIR", runtime.c_str());
  const auto r = runBalancelab("");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("needs a display"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("cannot open a window"), std::string::npos) << r.err;  // SDL's reason
  std::filesystem::remove_all(runtime);
}

TEST(LauncherCli, HelpIsUnchangedAndHidesTheTestOption) {
  const auto r = runBalancelab("--help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("run"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("check"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("launcher-max-frames"), std::string::npos) << r.out;
}

TEST(LauncherCli, UnderXvfbTheSetUpScreenOpens) {
  const EnvVar keep("DISPLAY", std::getenv("DISPLAY"));  // restored after the server stops
  testing::XvfbServer xvfb;
  const EnvVar w("WAYLAND_DISPLAY", nullptr);
  const auto r = runBalancelab("--launcher-max-frames 10");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance
