// render --video: the frames as an H.264 MP4, decoded back with ffprobe/ffmpeg (Debian's
// ffmpeg, which scripts/deps.sh installs: the test skips with that message without it): as
// many frames as were rendered, a duration of frames / fps (sim time = video time), the
// frame size, and a decoded frame that looks like the PNG frame of the same time.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "image/png_io.h"
#include "tests/app/run_command.h"
#include "tests/temp_files.h"

namespace balance {
namespace {
namespace BALANCE_UNITY_ID {

using testing::runBalancelab;

const testing::TempFiles temp{"balancelab_video"};

// A shell command's output (stdout, then stderr) and exit code (tests/app/run_command.h).
testing::CommandResult shell(const std::string& cmd) {
  testing::CommandResult r = testing::runShell(cmd);
  r.out += r.err;
  return r;
}

bool haveFfmpeg() {
  return shell("ffprobe -version").exit_code == 0 && shell("ffmpeg -version").exit_code == 0;
}

const std::string kBall =
    "--model 1.4.2 --delay 0.08 --gains Px=-12.1845,Dx=-3.86346,Ppsi=16.3059,Dpsi=4.41983 "
    "--init x=0.1 --noise 0.05 --visual-delay 0.04 --duration 3";

TEST(RenderVideo, DecodesToTheRenderedFramesAtTheTrialsSpeed) {
  if (!haveFfmpeg()) GTEST_SKIP() << "ffmpeg/ffprobe not installed (Debian: ffmpeg)";
  const std::string db = temp("lab.db");
  ASSERT_EQ(runBalancelab("simulate " + kBall + " --db " + db).exit_code, 0);
  const std::string video = temp("trial.mp4"), frames = temp("frames");
  const auto r = runBalancelab("render --db " + db + " --trial 1 --fps 25 --size 320x180 --video " +
                               video + " --out " + frames + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const int n = j["frames"];
  EXPECT_EQ(n, 76);  // t = 0, 0.04, ..., 3.0 s

  const auto probe = shell(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=codec_name,width,height,nb_read_frames,duration -of json " +
      video);
  ASSERT_EQ(probe.exit_code, 0) << probe.out;
  const auto s = nlohmann::json::parse(probe.out)["streams"][0];
  EXPECT_EQ(s["codec_name"], "h264");
  EXPECT_EQ(s["width"], 320);
  EXPECT_EQ(s["height"], 180);
  EXPECT_EQ(std::stoi(s["nb_read_frames"].get<std::string>()), n);
  EXPECT_NEAR(std::stod(s["duration"].get<std::string>()), n / 25.0, 1e-6);

  // Frame 50 decoded equals the PNG of frame 50 up to the encoder's loss (CRF 18).
  const std::string decoded = temp("frame50.png");
  ASSERT_EQ(
      shell("ffmpeg -v error -y -i " + video + " -vf 'select=eq(n\\,50)' -vframes 1 " + decoded)
          .exit_code,
      0);
  const image::Image a = image::readPng(decoded);
  const image::Image b = image::readPng(frames + "/frame_000050.png");
  ASSERT_EQ(a.width, b.width);
  ASSERT_EQ(a.height, b.height);
  double diff = 0;
  for (std::size_t i = 0; i < a.rgba.size(); i += 4) {
    for (int c = 0; c < 3; ++c) diff += std::abs(int(a.rgba[i + c]) - int(b.rgba[i + c]));
  }
  diff /= 3.0 * a.width * a.height;
  EXPECT_LT(diff, 3.0) << "mean absolute difference per channel (of 255)";
  std::filesystem::remove_all(frames);
  std::filesystem::remove(video);
  std::filesystem::remove(db);
}

TEST(RenderVideo, WithoutOutTheFramesFolderIsRemovedAndBadInputIsOneLine) {
  if (!haveFfmpeg()) GTEST_SKIP() << "ffmpeg/ffprobe not installed (Debian: ffmpeg)";
  const std::string dir = temp("alone");
  std::filesystem::create_directories(dir);
  const auto r =
      runBalancelab("render " + kBall + " --fps 10 --size 160x90 --video " + dir + "/t.mp4");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::vector<std::string> left;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    left.push_back(e.path().filename());
  }
  EXPECT_EQ(left, std::vector<std::string>{"t.mp4"});

  const auto avi = runBalancelab("render " + kBall + " --video " + dir + "/t.avi");
  EXPECT_EQ(avi.exit_code, 2);
  EXPECT_NE(avi.err.find("--video: '" + dir + "/t.avi' does not end in .mp4"), std::string::npos)
      << avi.err;
  const auto none = runBalancelab("render " + kBall);
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.err.find("--out: give the folder for the frames"), std::string::npos) << none.err;
  const auto unwritable =
      runBalancelab("render " + kBall + " --fps 10 --size 160x90 --video /nonexistent/t.mp4");
  EXPECT_EQ(unwritable.exit_code, 3) << unwritable.err;
  EXPECT_EQ(std::count(unwritable.err.begin(), unwritable.err.end(), '\n'), 1) << unwritable.err;
  std::filesystem::remove_all(dir);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance
