// balancelab render --db DB --trial ID and balancelab run --frames DIR, run as a user runs
// them: the frames of a logged trial are the frames of the same trial rendered from its
// options (model subject), and the frames a headless session draws while it runs are the
// ones `render --db` draws afterwards from the database (scripted input, logged u).

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "tests/app/run_command.h"
#include "tests/ui/fixtures.h"
#include "ui/image.h"

namespace balance {
namespace {
namespace BALANCE_UNITY_ID {

using testing::framePng;
using testing::runBalancelab;
namespace fs = std::filesystem;

const testing::TempFiles temp{"render_db"};

// Same number of frames, every frame's pixels equal.
void expectSameFrames(const std::string& a, const std::string& b, int n) {
  for (int i = 0; i < n; ++i) {
    const ui::Image x = ui::readPng(framePng(a, i)), y = ui::readPng(framePng(b, i));
    ASSERT_EQ(x.width, y.width);
    ASSERT_EQ(x.height, y.height);
    ASSERT_TRUE(x.rgba == y.rgba) << "frame " << i << " differs";
  }
  EXPECT_FALSE(fs::exists(framePng(a, n)));
  EXPECT_FALSE(fs::exists(framePng(b, n)));
}

// The ball on the see-saw balanced by the model subject (paper 000 model 1.4.2, README
// gains at tau = 0.08 s), with a visual delay: frames depend on the delay and the control.
const std::string kTrial =
    "--model 1.4.2 --init x=0.1 --delay 0.08 --visual-delay 0.05 --duration 1 "
    "--gains Px=-12.1845,Dx=-3.86346,Ppsi=16.3059,Dpsi=4.41983";

TEST(RenderDb, ALoggedTrialRendersAsTheSameTrialFromItsOptions) {
  const std::string db = temp("model.db");
  const auto sim = runBalancelab("simulate " + kTrial + " --db " + db);
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  const std::string a = temp("from_db"), b = temp("from_options");
  const auto ra =
      runBalancelab("render --db " + db + " --trial 1 --fps 30 --size 320x180 --json --out " + a);
  ASSERT_EQ(ra.exit_code, 0) << ra.err;
  const auto rb = runBalancelab("render " + kTrial + " --fps 30 --size 320x180 --json --out " + b);
  ASSERT_EQ(rb.exit_code, 0) << rb.err;
  const auto ja = nlohmann::json::parse(ra.out), jb = nlohmann::json::parse(rb.out);
  EXPECT_EQ(ja["frames"], 31);  // t = 0, 1/30, ..., 1 s
  EXPECT_EQ(ja["frames"], jb["frames"]);
  EXPECT_EQ(ja["visual_delay_s"], 0.05);
  expectSameFrames(a, b, ja["frames"].get<int>());
  // And the frame index says which state each frame showed (tau_v old).
  EXPECT_EQ(testing::readFile(a + "/frames.csv"), testing::readFile(b + "/frames.csv"));
  // The ball moves: the first and the last frames differ.
  EXPECT_FALSE(ui::readPng(framePng(a, 0)).rgba == ui::readPng(framePng(a, 30)).rgba);
}

TEST(RenderDb, FramesDrawnDuringAHeadlessSessionEqualTheRenderOfItsDatabase) {
  const std::string db = temp("script.db");
  const std::string live = temp("live"), later = temp("later");
  const std::string protocol =
      std::string(BALANCE_SOURCE_DIR) + "/protocols/library/quickstart.toml";
  const std::string script = std::string(BALANCE_SOURCE_DIR) + "/data/scripts/sine-0.5hz.csv";
  const auto run = runBalancelab(
      "run " + protocol + " --subject S01 --seed 3 --quiet --json --db " + db +
      " --input script:" + script + " --frames " + live + " --frames-fps 10 --frames-size 320x180");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto j = nlohmann::json::parse(run.out);
  ASSERT_EQ(j["trials"].size(), 5u);
  // The second trial has an imposed delay (the first block is "no delay").
  const auto r = runBalancelab("render --db " + db +
                               " --trial 2 --fps 10 --size 320x180 --json --out " + later);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto jr = nlohmann::json::parse(r.out);
  EXPECT_GT(jr["visual_delay_s"].get<double>(), 0.0);
  const int n = jr["frames"].get<int>();
  EXPECT_EQ(
      n, static_cast<int>(std::floor(j["trials"][1]["survival_s"].get<double>() * 10 + 1e-9)) + 1);
  expectSameFrames(live + "/trial_0002", later, n);
}

// The quickstart protocol's success is "ball within 5 cm of centre for 3 s": the subject
// saw that zone, so the logged trial's frames draw it, found again in the session's stored
// protocol text (the trials table keeps the block and condition).
TEST(RenderDb, ALoggedTrialDrawsItsProtocolsTargetZone) {
  const std::string db = temp("zone.db");
  const std::string protocol =
      std::string(BALANCE_SOURCE_DIR) + "/protocols/library/quickstart.toml";
  const auto run =
      runBalancelab("run " + protocol + " --subject S02 --seed 5 --quiet --input model --db " + db);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string own = temp("own"), given = temp("given"), none = temp("none");
  const std::string common =
      "render --db " + db + " --trial 1 --fps 5 --size 320x180 --to 1 --json --out ";
  const auto r_own = runBalancelab(common + own);
  ASSERT_EQ(r_own.exit_code, 0) << r_own.err;
  EXPECT_EQ(r_own.err.find("target zone"), std::string::npos) << r_own.err;
  const auto j = nlohmann::json::parse(r_own.out);
  EXPECT_EQ(j["target"], nlohmann::json::array({-0.05, 0.05}));
  const auto r_given = runBalancelab(common + given + " --target=-0.05,0.05");
  ASSERT_EQ(r_given.exit_code, 0) << r_given.err;
  const auto r_none = runBalancelab(common + none + " --target none");
  ASSERT_EQ(r_none.exit_code, 0) << r_none.err;
  EXPECT_TRUE(nlohmann::json::parse(r_none.out)["target"].is_null());
  const int n = j["frames"].get<int>();
  ASSERT_EQ(n, 6);
  // The protocol's zone is the zone given by hand, pixel for pixel, and it is visible.
  expectSameFrames(own, given, n);
  for (int i = 0; i < n; ++i) {
    EXPECT_FALSE(ui::readPng(framePng(own, i)).rgba == ui::readPng(framePng(none, i)).rgba)
        << "frame " << i;
  }
  // A trial without a protocol (simulate) has no zone, and says nothing about it.
  const std::string sim_db = temp("zone_sim.db");
  ASSERT_EQ(runBalancelab("simulate " + kTrial + " --db " + sim_db).exit_code, 0);
  const auto r_sim =
      runBalancelab("render --db " + sim_db + " --trial 1 --fps 5 --size 320x180 --json --out " +
                    temp("sim_out"));
  ASSERT_EQ(r_sim.exit_code, 0) << r_sim.err;
  EXPECT_TRUE(nlohmann::json::parse(r_sim.out)["target"].is_null());
  EXPECT_EQ(r_sim.err.find("target zone"), std::string::npos) << r_sim.err;
}

TEST(RenderDb, BadArgumentsSayWhatToFix) {
  const std::string db = temp("bad.db");
  ASSERT_EQ(runBalancelab("simulate " + kTrial + " --db " + db).exit_code, 0);
  const auto no_trial = runBalancelab("render --db " + db + " --out " + temp("x"));
  EXPECT_EQ(no_trial.exit_code, 2);
  EXPECT_NE(no_trial.err.find("--trial"), std::string::npos) << no_trial.err;
  const auto missing = runBalancelab("render --db " + db + " --trial 9 --out " + temp("y"));
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("no trial 9"), std::string::npos) << missing.err;
  const auto zone =
      runBalancelab("render --db " + db + " --trial 1 --target 0.1 --out " + temp("w"));
  EXPECT_EQ(zone.exit_code, 2);
  EXPECT_NE(zone.err.find("LO,HI"), std::string::npos) << zone.err;
  const auto both =
      runBalancelab("render --db " + db + " --trial 1 --model 1.4.2 --out " + temp("z"));
  EXPECT_EQ(both.exit_code, 2);
  EXPECT_NE(both.err.find("from the database"), std::string::npos) << both.err;
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance
