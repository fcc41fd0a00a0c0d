// The reaction-time task from the command line: `check` and `run` refuse an invalid reaction
// block with its file:line:col (exit 2); the bundled stick-critical-delay.toml's simple-RT
// block, run by the model subject, is summarized by `analyze subject` as the stored
// reaction_trials rows give it (median and counts computed here from the rows), and `report`
// shows the section with its histogram.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "data/trial_reader.h"
#include "image/png_io.h"
#include "sim/analysis/ex_gaussian.h"
#include "tests/app/run_command.h"

namespace balance {
namespace {
namespace BALANCE_UNITY_ID {

using testing::runBalancelab;

const std::string kLibrary = std::string(BALANCE_SOURCE_DIR) + "/protocols/library/";

std::string temp(const std::string& name) {
  return ::testing::TempDir() + "balancelab_reaction_" + std::to_string(::getpid()) + "_" + name;
}

void removeDb(const std::string& p) {
  for (const char* s : {"", "-wal", "-shm", ".lock"}) std::remove((p + s).c_str());
}

TEST(ReactionCli, AnInvalidReactionBlockIsOneLineWithItsPlaceAndExit2) {
  const std::string p = temp("bad.toml");
  std::ofstream(p) << "[study]\nname = \"x\"\nversion = \"1\"\n[[blocks]]\ntask = \"reaction\"\n"
                      "[blocks.reaction]\nforeperiod = { distribution = \"uniform\", min = 2.0, "
                      "max = 1.0 }\n";
  for (const std::string& cmd :
       {"check " + p, "run " + p + " --subject S01 --db " + temp("x.db")}) {
    const auto r = runBalancelab(cmd);
    EXPECT_EQ(r.exit_code, 2) << cmd;
    EXPECT_NE(r.err.find(p + ":7:"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("foreperiod max must be greater than min"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

TEST(ReactionCli, AnalyzeSubjectAndTheReportSummarizeTheStoredReactionTimes) {
  const std::string db = temp("stick.db");
  removeDb(db);
  const auto run = runBalancelab(
      "run " + kLibrary + "stick-critical-delay.toml --subject S03 --seed 9 --quiet --db " + db);
  ASSERT_EQ(run.exit_code, 0) << run.err;

  // The rows, summarized here.
  std::vector<double> rts;
  int trials = 0;
  {
    data::TrialReader reader(db);
    std::vector<std::int64_t> ids;
    for (const auto& t : reader.trials()) ids.push_back(t.id);
    for (const auto& r : reader.reactionTrials(ids)) {
      ++trials;
      EXPECT_EQ(r.task, "simple");
      if (r.outcome == "correct") rts.push_back(r.rt.value());
    }
  }
  ASSERT_GE(trials, 10);  // the block's 10, more if an invalid one was repeated
  std::sort(rts.begin(), rts.end());
  const std::size_t h = rts.size() / 2;
  const double median = rts.size() % 2 ? rts[h] : 0.5 * (rts[h - 1] + rts[h]);

  const auto r = runBalancelab("analyze subject " + db +
                               " --subject S03 --bootstrap 0 --no-critical-delay --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out)["reaction_time"];
  EXPECT_EQ(j["trials"], trials);
  EXPECT_EQ(j["simple"]["valid"], static_cast<int>(rts.size()));
  EXPECT_DOUBLE_EQ(j["simple"]["median_s"].get<double>(), median);
  const sim::ExGaussianFit fit = sim::fitExGaussian(rts);
  ASSERT_TRUE(fit.ok);
  EXPECT_DOUBLE_EQ(j["simple"]["ex_gaussian"]["tau_s"].get<double>(), fit.tau);
  EXPECT_FALSE(j.contains("choice"));
  // The staircase's psychometric data leave the reaction trials out: the fit still runs.
  EXPECT_EQ(nlohmann::json::parse(r.out)["trials"]["unfinished_left_out"], 0);

  const std::string dir = temp("figs");
  std::filesystem::remove_all(dir);
  const auto rep = runBalancelab("report " + db + " --subject S03 --bootstrap 0 --out " +
                                 temp("r.html") + " --figures " + dir);
  ASSERT_EQ(rep.exit_code, 0) << rep.err;
  std::ifstream f(temp("r.html"));
  const std::string html((std::istreambuf_iterator<char>(f)), {});
  EXPECT_NE(html.find("simple reaction time</h3>"), std::string::npos);
  EXPECT_EQ(html.find("No reaction-time trials."), std::string::npos);
  const image::Image png = image::readPng(dir + "/reaction_time_simple.png");
  EXPECT_EQ(png.width, 900);
  removeDb(db);
  std::filesystem::remove_all(dir);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance
