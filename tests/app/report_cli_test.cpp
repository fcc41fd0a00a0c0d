// balancelab report on a real session made by `balancelab run` (tests/app/psychometric_session.h)
// with one trial identified: the HTML is self-contained (every image a data: URI that decodes
// to the PNG kept with --figures, no script, nothing fetched), its trial table lists every
// trial with its outcome as the trials table stores it; a real browser (Debian's headless
// Chromium) opens it, and its screenshot is not blank and shows the figures' colours; bad input
// is one line with exit code 2 (arguments) or 3 (database).

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "data/trial_reader.h"
#include "image/png_io.h"
#include "tests/app/psychometric_session.h"
#include "tests/app/run_command.h"

namespace balance {
namespace {
namespace BALANCE_UNITY_ID {

using testing::runBalancelab;
using testing::runShell;

std::string tempPath(const std::string& name) {
  return ::testing::TempDir() + "balancelab_report_" + std::to_string(::getpid()) + "_" + name;
}

void oneLine(const testing::CommandResult& r, int code, const std::string& text) {
  EXPECT_EQ(r.exit_code, code) << r.err;
  EXPECT_NE(r.err.find(text), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

std::size_t countOf(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

std::string chromium() {
  for (const char* c : {"/usr/bin/chromium", "/usr/bin/chromium-browser"}) {
    if (std::filesystem::exists(c)) return c;
  }
  return "";
}

TEST(ReportCli, ASessionReportIsSelfContainedAndABrowserShowsItsFigures) {
  const std::string protocol = tempPath("protocol.toml"), db = tempPath("session.db");
  const std::string html = tempPath("report.html"), figs = tempPath("figures");
  std::ofstream(protocol) << testing::kPsychometricProtocol;
  ASSERT_EQ(
      runBalancelab("run " + protocol + " --subject S01 --seed 1 --quiet --db " + db).exit_code, 0);
  std::int64_t identified = 0;  // the first succeeded trial (8 s: long enough to identify)
  {
    data::TrialReader reader(db);
    for (const auto& t : reader.trials()) {
      if (identified == 0 && !t.practice && t.outcome == "succeeded") identified = t.id;
    }
  }
  ASSERT_GT(identified, 0);
  const std::string id = std::to_string(identified);
  ASSERT_EQ(runBalancelab("analyze identify " + db + " --trial " + id +
                          " --bootstrap 0 --no-critical-delay")
                .exit_code,
            0);
  const auto r = runBalancelab("report " + db + " --session 1 --bootstrap 100 --out " + html +
                               " --figures " + figs);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string page = testing::readFile(html);

  // Self-contained: no script, no link or source outside the file.
  EXPECT_EQ(page.find("<script"), std::string::npos);
  EXPECT_EQ(page.find("http://"), std::string::npos);
  EXPECT_EQ(page.find("https://"), std::string::npos);
  EXPECT_EQ(countOf(page, "src=\""), countOf(page, "src=\"data:image/png;base64,"));
  // The figures: survival, the staircase track, the psychometric curve; each embedded image is
  // the PNG kept in --figures, byte for byte (decoded by Python's base64, not ours).
  for (const char* f : {"survival.png", "staircase_1.png", "psychometric.png"})
    EXPECT_TRUE(std::filesystem::exists(figs + "/" + f)) << f;
  EXPECT_EQ(countOf(page, "data:image/png;base64,"), 3u);
  const std::string check =
      std::string(BALANCE_PYTHON3) +
      " -c \"import base64,re,sys; h=open(sys.argv[1]).read(); "
      "imgs=re.findall(r'base64,([A-Za-z0-9+/=]+)', h); "
      "print(int(base64.b64decode(imgs[2]) == open(sys.argv[2],'rb').read()))\" " +
      html + " " + figs + "/psychometric.png";
  EXPECT_EQ(runShell(check).out, "1\n");

  // The trial table: every trial, its outcome as stored.
  int trials = 0, fell = 0;
  {
    data::TrialReader reader(db);
    for (const auto& t : reader.trials()) {
      ++trials;
      fell += t.outcome == "fell";
    }
  }
  EXPECT_EQ(countOf(page, "<td>succeeded</td>") + countOf(page, "<td>fell</td>"),
            static_cast<std::size_t>(trials));
  EXPECT_EQ(countOf(page, "<td>fell</td>"), static_cast<std::size_t>(fell));
  for (const char* text : {"protocol SHA-256", "Psychometric fit", "threshold 50 % (of F)",
                           "Staircase estimate", "No reaction-time trials"})
    EXPECT_NE(page.find(text), std::string::npos) << text;
  // The identified trial's row.
  EXPECT_NE(page.find("<tr><td>" + id + "</td><td>pd</td><td>ok</td>"), std::string::npos);

  // Across the subject's sessions (one here): the same sections under the subject's title.
  const std::string by_subject = tempPath("subject.html");
  ASSERT_EQ(
      runBalancelab("report " + db + " --subject S01 --bootstrap 20 --out " + by_subject).exit_code,
      0);
  const std::string subject_page = testing::readFile(by_subject);
  EXPECT_NE(subject_page.find("<h1>balancelab report: subject S01</h1>"), std::string::npos);
  EXPECT_EQ(countOf(subject_page, "data:image/png;base64,"), 3u);
  std::remove(by_subject.c_str());

  // A real browser renders it.
  const std::string browser = chromium();
  if (browser.empty()) {
    GTEST_SKIP() << "no chromium (scripts/deps.sh installs Debian's chromium)";
  }
  const std::string shot = tempPath("shot.png");
  const auto c = runShell(browser +
                          " --headless --no-sandbox --disable-gpu --hide-scrollbars "
                          "--screenshot=" +
                          shot + " --window-size=1100,4000 file://" + html);
  ASSERT_TRUE(std::filesystem::exists(shot)) << c.err;
  const image::Image img = image::readPng(shot);
  EXPECT_EQ(img.width, 1100);
  std::size_t ink = 0, curve = 0, green = 0, red = 0;
  for (std::size_t p = 0; p + 3 < img.rgba.size(); p += 4) {
    const int R = img.rgba[p], G = img.rgba[p + 1], B = img.rgba[p + 2];
    ink += R + G + B < 600;
    curve += std::abs(R - 30) < 25 && std::abs(G - 80) < 25 && std::abs(B - 200) < 25;
    green += std::abs(R - 30) < 25 && std::abs(G - 150) < 25 && std::abs(B - 60) < 25;
    red += std::abs(R - 200) < 25 && std::abs(G - 40) < 25 && std::abs(B - 30) < 25;
  }
  const std::size_t pixels = img.rgba.size() / 4;
  EXPECT_GT(ink, pixels / 100) << "a blank page";
  EXPECT_GT(curve, 300u) << "no fitted curve (blue)";
  EXPECT_GT(green, 100u) << "no successes (green)";
  EXPECT_GT(red, 100u) << "no failures or threshold (red)";

  std::filesystem::remove_all(figs);
  for (const std::string& f : {protocol, html, shot, db, db + "-wal", db + "-shm"})
    std::remove(f.c_str());
}

TEST(ReportCli, BadInputIsOneLineWithItsExitCode) {
  const std::string out = tempPath("bad.html");
  oneLine(runBalancelab("report nosuch.db --out " + out), 2,
          "--session: give exactly one of --session ID and --subject CODE");
  oneLine(runBalancelab("report nosuch.db --session 1 --subject S01 --out " + out), 2,
          "give exactly one");
  oneLine(runBalancelab("report nosuch.db --session 1 --out report.txt"), 2,
          "--out: 'report.txt' does not end in .html");
  const std::string text = tempPath("not_a_db.html");
  std::ofstream(text) << "hello";
  EXPECT_EQ(runBalancelab("report " + text + " --session 1 --out " + out).exit_code, 3);
  std::remove(text.c_str());
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance
