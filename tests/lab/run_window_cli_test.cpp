// balancelab run PROTOCOL --window, run as a user runs it: bad window options are refused
// before anything is written; without a display a one-line error; under a private Xvfb a
// scripted session runs unattended in the window into the database, and --screenshot writes
// the window's last frame. (The window's session itself: session_loop_test.cpp.)

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "data/trial_reader.h"
#include "tests/app/run_command.h"
#include "tests/lab/loop_fixtures.h"
#include "tests/ui/fixtures.h"
#include "tests/ui/xvfb_server.h"
#include "ui/image.h"

namespace balance {
namespace {
namespace BALANCE_UNITY_ID {

using testing::runBalancelab;
namespace fs = std::filesystem;

const testing::TempFiles temp{"run_window"};

// Two 1 s trials with short phases (the ball on a see-saw, angle control).
std::string shortProtocol() {
  return testing::writeFile(temp("protocol.toml"), testing::seeSawProtocol({}));
}

struct BadInput {
  const char* args;
  const char* message;
};

class RunWindowBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(RunWindowBadInput, OneLineErrorNamingTheArgumentExit2NoDatabase) {
  const std::string db = temp("bad.db");
  const auto r =
      runBalancelab("run " + shortProtocol() + " --subject S01 --db " + db + " " + GetParam().args);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(GetParam().message), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(db));
}

INSTANTIATE_TEST_SUITE_P(
    Cases, RunWindowBadInput,
    ::testing::Values(BadInput{"--window --input pen", "--input"},
                      BadInput{"--input joystick", "--window"},
                      BadInput{"--window --size 5x5", "--size"},
                      BadInput{"--window --dead-zone 1", "--dead-zone"},
                      BadInput{"--window --pace 2000", "--pace"},
                      BadInput{"--window --frames out", "--frames"},
                      BadInput{"--frames out --frames-fps 0", "--frames-fps"},
                      BadInput{"--latency-check 0.5", "--latency-check"},
                      BadInput{"--window --input model --latency-check 0.5", "--latency-check"},
                      BadInput{"--window --input keyboard --latency-check 1.5", "--latency-check"},
                      BadInput{"--window --console-display 0 --no-console", "--console-display"},
                      BadInput{"--window --console-display 0 --console-size 9", "--console-size"}));

TEST(RunWindowCli, NoDisplayIsAClearOneLineError) {
  const char* saved = std::getenv("DISPLAY");
  const std::string keep = saved != nullptr ? saved : "";
  ::unsetenv("DISPLAY");
  ::unsetenv("WAYLAND_DISPLAY");
  const auto r = runBalancelab("run " + shortProtocol() + " --subject S01 --db " +
                               temp("nodisp.db") + " --window --input keyboard");
  EXPECT_EQ(r.exit_code, 2);  // as `window` and the set-up screen without a display
  EXPECT_NE(r.err.find("cannot open a window"), std::string::npos) << r.err;
  if (!keep.empty()) ::setenv("DISPLAY", keep.c_str(), 1);
}

TEST(RunWindowCli, ScriptedSessionRunsUnattendedInTheWindowUnderXvfb) {
  testing::XvfbServer xvfb;
  const std::string db = temp("ok.db"), shot = temp("shot.png");
  const std::string script = std::string(BALANCE_SOURCE_DIR) + "/data/scripts/sine-0.5hz.csv";
  const auto r = runBalancelab(
      "run " + shortProtocol() + " --subject S01 --seed 4 --quiet --json --db " + db +
      " --window --unattended --size 640x360 --input script:" + script + " --screenshot " + shot);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "completed");
  ASSERT_EQ(j["trials"].size(), 2u);
  for (const auto& t : j["trials"]) EXPECT_EQ(t["outcome"], "succeeded");
  const ui::Image img = ui::readPng(shot);
  EXPECT_EQ(img.width, 640);
  EXPECT_EQ(img.height, 360);
  // The database says where the session ran, and holds the window's frames.
  data::TrialReader reader(db);
  const auto sessions = reader.sessions();
  ASSERT_EQ(sessions.size(), 1u);
  EXPECT_EQ(sessions[0].mode, "window");
  EXPECT_EQ(sessions[0].display_width, 640);
  EXPECT_EQ(sessions[0].input_source, "script:" + script);
  EXPECT_GT(reader.frames(sessions[0].id).size(), 30u);  // two 1 s trials at 60 Hz: ~120
}

// Reaction trials in the window (lab/session_loop.h), played by the model subject: it responds
// its planned RT after the onset in the window as headless, so every trial's outcome and RT
// equal a headless session's of the same seed, though the onsets differ (the window's flips,
// headless a 60 Hz frame clock); each onset is its stimulus frame's presentation.
// Seed 1: a catch trial (correct_rejection) and a wrong direction among the correct ones.
TEST(RunWindowCli, ReactionTrialsInTheWindowEqualHeadlessOnes) {
  testing::XvfbServer xvfb;
  const std::string protocol = testing::writeFile(
      temp("reaction.toml"),
      std::string(R"([study]
name = "reaction-window"
version = "1"

[defaults]
countdown = 0.2
rest = 0.1
)") +
          testing::reactionBlock("simple", "simple", 3, "0.3", "0.5",
                                 "catch_fraction = 0.3\nmiss = 0.8\n") +
          testing::reactionBlock("choice", "choice", 3, "0.3", "0.5",
                                 "miss = 0.8\nmodel = { mu = 0.3, sigma = 0.03, tau = 0.05, "
                                 "errors = 0.3 }\n"));
  const std::string win_db = temp("reaction_window.db"), head_db = temp("reaction_headless.db");
  const std::string common = "run " + protocol + " --subject S01 --seed 1 --quiet --input model";
  const auto w =
      runBalancelab(common + " --db " + win_db + " --window --unattended --size 480x270 --json");
  ASSERT_EQ(w.exit_code, 0) << w.err;
  EXPECT_EQ(nlohmann::json::parse(w.out)["status"], "completed");
  const auto h = runBalancelab(common + " --db " + head_db + " --json");
  ASSERT_EQ(h.exit_code, 0) << h.err;

  data::TrialReader wr(win_db), hr(head_db);
  const auto wt = wr.trials(), ht = hr.trials();
  ASSERT_EQ(wt.size(), ht.size());
  ASSERT_GE(wt.size(), 6u);
  std::vector<std::int64_t> wid, hid;
  for (const auto& t : wt) wid.push_back(t.id);
  for (const auto& t : ht) hid.push_back(t.id);
  const auto wrows = wr.reactionTrials(wid), hrows = hr.reactionTrials(hid);
  ASSERT_EQ(wrows.size(), wt.size());
  ASSERT_EQ(hrows.size(), ht.size());
  const auto frames = wr.frames(wr.sessions().at(0).id);
  for (std::size_t i = 0; i < wrows.size(); ++i) {
    const auto& a = wrows[i];
    const auto& b = hrows[i];
    std::printf("trial %zu: %s, window rt %.6f s, headless rt %.6f s\n", i + 1, a.outcome.c_str(),
                a.rt.value_or(NAN), b.rt.value_or(NAN));
    EXPECT_EQ(a.outcome, b.outcome) << "trial " << i + 1;
    EXPECT_EQ(a.stimulus, b.stimulus) << "trial " << i + 1;
    EXPECT_EQ(a.foreperiod, b.foreperiod) << "trial " << i + 1;
    EXPECT_EQ(a.rt.has_value(), b.rt.has_value()) << "trial " << i + 1;
    if (a.rt && b.rt) {
      EXPECT_NEAR(*a.rt, *b.rt, 1e-9) << "trial " << i + 1;
    }
    EXPECT_EQ(a.onset_t.has_value(), !a.catch_trial) << "trial " << i + 1;
    if (!a.onset_t) continue;
    // The onset is the flip of the frame the row names, on the frames table's clock.
    ASSERT_TRUE(a.onset_frame);
    const auto f = std::find_if(frames.begin(), frames.end(), [&](const data::FrameRow& r) {
      return r.trial_id == wt[i].id && r.index == *a.onset_frame;
    });
    ASSERT_NE(f, frames.end()) << "trial " << i + 1;
    EXPECT_NEAR(f->present_s, *a.onset_t, 1e-9) << "trial " << i + 1;
  }
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance
