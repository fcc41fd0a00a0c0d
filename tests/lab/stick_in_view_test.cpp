// Issue 19: the stick never leaves the subject's screen. A headless session of each bundled
// stick protocol, played by the model subject (whose base drifts ~0.3 m/s: 8 m out by the
// end of a 30 s trial), is rendered trial by trial with `balancelab render --db`, i.e. as
// the subject saw it; in every frame of every trial the stick is there whole: pixels of the
// stick's colour exist, their bounding box touches no edge of the frame, and it is at least
// as tall as most of the stick leaning at the failure angle.
//
// Cheap enough for the sanitizer suite: small frames at 0.5 frames per second of sim time
// and one seed per protocol (StickInView/Protocols); three more seeds per protocol in
// StickInView/MoreSeeds, the slow suite (`ctest -L slow` runs it, `ctest -LE slow` does not).

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <tuple>
#include <vector>

#include "tests/app/run_command.h"
#include "ui/color.h"
#include "ui/image.h"

namespace balance {
namespace {
namespace BALANCE_UNITY_ID {

using testing::runBalancelab;
namespace fs = std::filesystem;

constexpr int kW = 320, kH = 180;
constexpr double kFps = 0.5;
// A pixel "is the stick" within this many levels of its colour per channel: the stick is
// 1.7 px wide here (0.035 l at 0.9 kW / 6 l px per metre), so its core pixels are covered
// at least 85% (217 levels from the background, 33 off); nothing else in the scene is
// within 60 levels of that near-white (the walls, the lightest other body, are 90 off).
constexpr int kTol = 40;
// The stick spans 0.9 kW / 6 = 48 px at any length (the view is 6 l wide). Leaning at the
// failure angle (30 deg) it is 41.6 px tall; its ends are anti-aliased, so most of that.
constexpr double kStickPx = 0.9 * kW / 6.0;
constexpr double kMinHeightPx = 0.8 * kStickPx * 0.866;

struct Box {
  int count = 0;
  int x0 = kW, y0 = kH, x1 = -1, y1 = -1;
};

Box stickPixels(const ui::Image& img) {
  const ui::Color c = ui::palette::kRod;
  const int r = static_cast<int>(c.r * 255 + 0.5), g = static_cast<int>(c.g * 255 + 0.5),
            b = static_cast<int>(c.b * 255 + 0.5);
  Box box;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      const auto* p = img.pixel(x, y);
      if (std::abs(p[0] - r) > kTol || std::abs(p[1] - g) > kTol || std::abs(p[2] - b) > kTol) {
        continue;
      }
      ++box.count;
      box.x0 = std::min(box.x0, x);
      box.y0 = std::min(box.y0, y);
      box.x1 = std::max(box.x1, x);
      box.y1 = std::max(box.y1, y);
    }
  }
  return box;
}

std::string tempPath(const std::string& name) {
  const std::string d =
      ::testing::TempDir() + "stick_in_view_" + name + "_" + std::to_string(::getpid());
  fs::remove_all(d);
  for (const char* s : {"", "-wal", "-shm", ".lock"}) fs::remove(d + ".db" + s);
  return d;
}

struct Session {
  const char* protocol;  // in protocols/library/
  int seed;
};

std::string caseName(const char* protocol, int seed) {
  std::string n = protocol;
  for (char& ch : n) {
    if (ch == '-') ch = '_';
  }
  return n + "_seed" + std::to_string(seed);
}

void expectEveryFrameShowsTheStick(const Session& c) {
  const std::string base = tempPath(std::string(c.protocol) + std::to_string(c.seed));
  const std::string db = base + ".db";
  const std::string protocol =
      std::string(BALANCE_SOURCE_DIR) + "/protocols/library/" + c.protocol + ".toml";
  const auto run =
      runBalancelab("run " + protocol + " --subject S01 --seed " + std::to_string(c.seed) +
                    " --input model --quiet --json --db " + db);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto session = nlohmann::json::parse(run.out);
  const auto& trials = session["trials"];
  ASSERT_GE(trials.size(), 5u);
  int long_trials = 0;
  for (std::size_t i = 0; i < trials.size(); ++i) {
    // stick-critical-delay.toml starts with reaction-time trials, which show no stick.
    const std::string outcome = trials[i]["outcome"].get<std::string>();
    if (outcome != "succeeded" && outcome != "fell" && outcome != "timed_out") continue;
    const std::string id = std::to_string(i + 1);
    const std::string out = base + "_trial" + id;
    const auto r =
        runBalancelab("render --db " + db + " --trial " + id + " --fps 0.5 --size " +
                      std::to_string(kW) + "x" + std::to_string(kH) + " --json --out " + out);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    const int frames = j["frames"].get<int>();
    // Every frame of the trial: one per 2 s of sim time up to its end (a fall, or 30 s).
    const double survived = trials[i]["survival_s"].get<double>();
    EXPECT_EQ(frames, static_cast<int>(std::floor(survived * kFps + 1e-9)) + 1) << "trial " << id;
    long_trials += survived > 20.0;
    for (int f = 0; f < frames; ++f) {
      char name[32];
      std::snprintf(name, sizeof name, "/frame_%06d.png", f);
      const ui::Image img = ui::readPng(out + name);
      ASSERT_EQ(img.width, kW);
      ASSERT_EQ(img.height, kH);
      const Box b = stickPixels(img);
      const std::string where = std::string(c.protocol) + " seed " + std::to_string(c.seed) +
                                ", trial " + id + ", frame " + std::to_string(f) +
                                " (t = " + std::to_string(f / kFps) + " s)";
      ASSERT_GT(b.count, 20) << where << ": no stick on screen";
      EXPECT_GE(b.x0, 1) << where;
      EXPECT_GE(b.y0, 1) << where;
      EXPECT_LE(b.x1, kW - 2) << where;
      EXPECT_LE(b.y1, kH - 2) << where;
      EXPECT_GE(b.y1 - b.y0 + 1, kMinHeightPx) << where;
    }
    fs::remove_all(out);
  }
  // The check means something: trials long enough for the base to drift out of the old
  // fixed +-3 l view (issue 19: 2.95 m out at 10 s).
  EXPECT_GE(long_trials, 1);
  fs::remove(db);
}

constexpr const char* kStickProtocols[] = {"stick-critical-delay", "stick-length"};
// One seed per protocol in the default suite (a session and a render of each of its trials
// take 40-60 s under the sanitizers); more in the slow suite (tests/lab/CMakeLists.txt).
constexpr int kSeeds[] = {1};
constexpr int kMoreSeeds[] = {2, 3, 4};

class StickInView : public ::testing::TestWithParam<std::tuple<const char*, int>> {};
TEST_P(StickInView, EveryFrameOfEveryTrialShowsTheWholeStick) {
  expectEveryFrameShowsTheStick({std::get<0>(GetParam()), std::get<1>(GetParam())});
}
const auto kName = [](const auto& info) {
  return caseName(std::get<0>(info.param), std::get<1>(info.param));
};
INSTANTIATE_TEST_SUITE_P(Protocols, StickInView,
                         ::testing::Combine(::testing::ValuesIn(kStickProtocols),
                                            ::testing::ValuesIn(kSeeds)),
                         kName);
INSTANTIATE_TEST_SUITE_P(MoreSeeds, StickInView,
                         ::testing::Combine(::testing::ValuesIn(kStickProtocols),
                                            ::testing::ValuesIn(kMoreSeeds)),
                         kName);

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance
