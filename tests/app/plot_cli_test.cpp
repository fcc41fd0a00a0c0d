// balancelab plot: a trial's figure and a session's survival figure in each format, looked at
// through the project's PNG reader (size, ink, the colours of the lines that must be there),
// and bad input as one line with exit code 2 or 3.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "image/png_io.h"
#include "tests/app/run_command.h"
#include "tests/app/stored_trials.h"
#include "tests/temp_files.h"

namespace balance {
namespace {
namespace BALANCE_UNITY_ID {

using testing::expectOneErrorLine;
using testing::runBalancelab;

const testing::TempFiles temp{"balancelab_plot"};

// Pixels within `tol` of the colour (r, g, b).
int count(const image::Image& img, int r, int g, int b, int tol = 40) {
  int n = 0;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      const std::uint8_t* p = img.pixel(x, y);
      if (std::abs(p[0] - r) + std::abs(p[1] - g) + std::abs(p[2] - b) <= tol) ++n;
    }
  }
  return n;
}

class PlotCli : public testing::SuiteDatabase<PlotCli> {
 protected:
  static void SetUpTestSuite() {
    db_ = new std::string(temp("lab.db"));
    const auto r = runBalancelab(testing::kQuickstartRun + *db_);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    // trial 6: a ball-beam trial that falls (delay 0.3 s), so the limits are in scale
    const auto f = runBalancelab(
        "simulate --model 1.4.2 --delay 0.3 --gains Px=-12.1845,Dx=-3.86346,Ppsi=16.3059,"
        "Dpsi=4.41983 --init x=0.1 --noise 0.05 --duration 5 --session 2 --db " +
        *db_);
    ASSERT_EQ(f.exit_code, 0) << f.err;
  }

  // Runs `plot DB <what> --out <name>` (a PNG 1000 px wide) and reads the figure into *img.
  void plotPng(const std::string& what, const std::string& name, image::Image* img) const {
    const std::string out = temp(name);
    const auto r = runBalancelab("plot " + db() + " " + what + " --out " + out);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    *img = image::readPng(out);
    EXPECT_EQ(img->width, 1000);
  }
};

TEST_F(PlotCli, ATrialPngHasEveryPanelTheLinesAndTheLimits) {
  image::Image img;
  ASSERT_NO_FATAL_FAILURE(plotPng("--trial 6", "trial.png", &img));
  // ball-beam: x, psi, input, mv panels of 260 px, the title's and the legend's 30 px
  EXPECT_EQ(img.height, 4 * 260 + 60);
  const int total = img.width * img.height;
  const int white = count(img, 255, 255, 255, 3);
  EXPECT_GT(total - white, total / 50) << "almost blank";
  // the lines are ~940 px wide (anti-aliased: not every pixel has the exact colour); the blue
  // true state lies under its dashed displayed copy, so at least the input's and mv's lines;
  // the limits: two dashed 2 px lines in each of two panels
  EXPECT_GT(count(img, 0, 90, 181), 900) << "the true state / applied mv (blue)";
  EXPECT_GT(count(img, 220, 120, 0), 500) << "the displayed state / commanded mv (orange)";
  EXPECT_GT(count(img, 200, 30, 30), 2000) << "the failure limits (red, dashed)";
}

TEST_F(PlotCli, SvgAndPdfAreWrittenToo) {
  for (const char* ext : {"svg", "pdf"}) {
    const std::string out = temp(std::string("trial.") + ext);
    const auto r = runBalancelab("plot " + db() + " --trial 1 --out " + out);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string text = testing::readFile(out);
    EXPECT_GT(text.size(), 5000u) << ext;
    EXPECT_EQ(text.substr(0, 5), std::string(ext) == "svg" ? "<?xml" : "%PDF-") << ext;
  }
}

TEST_F(PlotCli, ASessionPageShowsEveryCondition) {
  image::Image img;
  ASSERT_NO_FATAL_FAILURE(plotPng("--session 1", "session.png", &img));
  // the five conditions' marker colours of the quickstart session
  for (const auto& c : std::vector<std::array<int, 3>>{
           {0, 114, 178}, {213, 94, 0}, {0, 158, 115}, {204, 121, 167}, {230, 159, 0}}) {
    EXPECT_GT(count(img, c[0], c[1], c[2], 30), 20) << c[0] << "," << c[1] << "," << c[2];
  }
}

TEST_F(PlotCli, BadInputIsOneLine) {
  expectOneErrorLine(runBalancelab("plot " + db() + " --trial 99 --out " + temp("x.png")), 2,
                     "--trial: no trial 99 in");
  expectOneErrorLine(runBalancelab("plot " + db() + " --session 7 --out " + temp("x.png")), 2,
                     "--session: no session 7 in");
  expectOneErrorLine(runBalancelab("plot " + db() + " --trial 1 --out " + temp("x.gif")), 2,
                     "a figure file ends in .png, .svg or .pdf");
  expectOneErrorLine(runBalancelab("plot " + db() + " --out " + temp("x.png")), 2,
                     "give --trial ID");
  expectOneErrorLine(runBalancelab("plot " + db() + " --trial 1 --out /nonexistent/dir/x.png"), 3,
                     "/nonexistent/dir/x.png");
  expectOneErrorLine(runBalancelab("plot " + temp("none.db") + " --trial 1 --out " + temp("x.png")),
                     3, "no such database file");
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance
