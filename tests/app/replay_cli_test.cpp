// balancelab replay, run as a user runs it: a simulated trial replays with difference exactly
// 0 (exit 0); a changed log is reported (exit 1).

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "tests/app/run_command.h"
#include "tests/temp_files.h"

namespace balance {
namespace {
namespace BALANCE_UNITY_ID {

using testing::runBalancelab;

const testing::TempFiles temp{"balancelab_replaycli"};

// The stick with a distributed delay, motor noise, quantization, saturation, sampling and a
// fractional visual delay: every stage a replay has to reproduce.
const std::string kStick =
    "simulate --plant stick-cart --actuation force --gains P=1.5,D=0.15,Px=0.02,Dx=0.05 "
    "--delay 0.03 --kernel gamma:3 --visual-delay 0.0125 --threshold phi=1e-4 --noise 0.02 "
    "--noise-period 0.005 --quantum 0.001 --saturation 3 --sampling 0.002 --motor-delay 0.004 "
    "--init phi=0.01 --duration 3 --seed 12345";

TEST(ReplayCli, ASimulatedTrialReplaysWithDifferenceZero) {
  const std::string db = temp("stick.db");
  const auto sim = runBalancelab(kStick + " --db " + db + " --json");
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  ASSERT_EQ(nlohmann::json::parse(sim.out)["outcome"], "survived");
  for (const char* drive : {"auto", "command"}) {
    const auto r =
        runBalancelab("replay " + db + " --trial 1 --json --drive " + std::string(drive));
    ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["steps_compared"], 3000);
    EXPECT_EQ(j["steps_logged"], 3000);
    EXPECT_EQ(j["bit_identical"], true);
    EXPECT_EQ(j["max_state_diff"].get<double>(), 0.0);
    EXPECT_EQ(j["max_perceived_diff"].get<double>(), 0.0);
    EXPECT_EQ(j["max_mv_diff"].get<double>(), 0.0);
  }
  const auto text = runBalancelab("replay " + db + " --trial 1");
  EXPECT_NE(text.out.find("largest state difference: 0\n"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("bit-identical to the log"), std::string::npos) << text.out;
}

TEST(ReplayCli, AChangedLogIsReportedWithExitCode1) {
  const std::string db = temp("changed.db");
  ASSERT_EQ(runBalancelab(kStick + " --db " + db).exit_code, 0);
  const std::string sql = "UPDATE samples SET x = x + 1e-6 WHERE step = 2000";
  ASSERT_EQ(
      std::system((std::string(BALANCE_PYTHON3) + " -c \"import sqlite3; c = sqlite3.connect('" +
                   db + "'); c.execute('" + sql + "'); c.commit()\"")
                      .c_str()),
      0);
  const auto r = runBalancelab("replay " + db + " --trial 1 --json");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["bit_identical"], false);
  EXPECT_EQ(j["worst_step"], 2000);
  EXPECT_EQ(j["worst_state"], "x");
  EXPECT_NEAR(j["max_state_diff"].get<double>(), 1e-6, 1e-12);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance
