// balancelab render, run as a user runs it: frames on sim time, as the subject saw them.

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/app/run_command.h"
#include "tests/ui/fixtures.h"
#include "ui/image.h"

namespace balance {
namespace {
namespace BALANCE_UNITY_ID {

using testing::framePng;
using testing::runBalancelab;
namespace fs = std::filesystem;

const testing::TempFiles tempDir{"render"};

// The ball on the see-saw with no control at all (every gain 0): its motion does not depend
// on any delay, so a delayed rendering must be the undelayed one shifted in time.
const std::string kFreeBall =
    "render --model 1.4.1 --init x=0.1 --duration 0.5 --fps 50 --size 320x180";

TEST(RenderCli, WritesOneFramePerPeriodOfSimTimeWithAnIndex) {
  const std::string dir = tempDir("count");
  const auto r = runBalancelab(kFreeBall + " --visual-delay 0.1 --json --out " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["frames"], 26);  // t = 0, 0.02, ..., 0.5
  const ui::Image img = ui::readPng(framePng(dir, 25));
  EXPECT_EQ(img.width, 320);
  EXPECT_EQ(img.height, 180);
  EXPECT_FALSE(fs::exists(framePng(dir, 26)));
  std::istringstream csv(testing::readFile(dir + "/frames.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "frame,t_s,shown_state_t_s,file");
  int rows = 0;
  while (std::getline(csv, line)) {
    int i = 0;
    double t = 0, shown = 0;
    char file[64] = {};
    ASSERT_EQ(std::sscanf(line.c_str(), "%d,%lf,%lf,%63s", &i, &t, &shown, file), 4) << line;
    EXPECT_EQ(i, rows);
    EXPECT_NEAR(t, 0.02 * i, 1e-9);
    EXPECT_NEAR(shown, t - 0.1, 1e-9);  // the state shown is tau_v old
    ++rows;
  }
  EXPECT_EQ(rows, 26);
  fs::remove_all(dir);
}

TEST(RenderCli, DelayedFramesAreTheUndelayedOnesTauLater) {
  const std::string now = tempDir("now"), late = tempDir("late");
  ASSERT_EQ(runBalancelab(kFreeBall + " --out " + now).exit_code, 0);
  // 0.1 s = 5 frames at 50 fps.
  ASSERT_EQ(runBalancelab(kFreeBall + " --visual-delay 0.1 --out " + late).exit_code, 0);
  for (int i = 5; i <= 25; i += 5) {
    EXPECT_TRUE(ui::readPng(framePng(late, i)).rgba == ui::readPng(framePng(now, i - 5)).rgba)
        << "frame " << i;
  }
  // Before t = tau the history is the initial state: what frame 0 shows.
  EXPECT_TRUE(ui::readPng(framePng(late, 3)).rgba == ui::readPng(framePng(now, 0)).rgba);
  // And the ball does move in the meantime (the comparison is not vacuous).
  EXPECT_FALSE(ui::readPng(framePng(now, 20)).rgba == ui::readPng(framePng(now, 0)).rgba);
  fs::remove_all(now);
  fs::remove_all(late);
}

struct BadInput {
  const char* args;
  const char* message;
};

class RenderBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(RenderBadInput, OneLineErrorNamingTheArgumentExit2) {
  const auto r = runBalancelab(std::string(GetParam().args) + " --out " + tempDir("bad"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(GetParam().message), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

INSTANTIATE_TEST_SUITE_P(Cases, RenderBadInput,
                         ::testing::Values(BadInput{"render --model 1.4.1 --size 1280", "--size"},
                                           BadInput{"render --model 1.4.1 --size 10x10", "--size"},
                                           BadInput{"render --model 1.4.1 --fps 0", "--fps"},
                                           BadInput{"render --model 1.4.1 --from 2 --to 1", "--to"},
                                           BadInput{"render --model 1.4.1 --target 0.2",
                                                    "--target"},
                                           BadInput{"render --model 9.9.9", "--model"}));

TEST(RenderCli, OutIsRequired) {
  const auto r = runBalancelab("render --model 1.4.1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--out"), std::string::npos) << r.err;
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance
