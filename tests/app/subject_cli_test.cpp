// balancelab analyze subject, run as a user runs it on a real database made by `balancelab
// run` headless with the model subject: a stick protocol with a practice trial, a
// constant-stimuli block (visual delay 0.01-0.06 s, 4 repetitions) and a 1-up/1-down
// staircase on the visual delay; the model subject's motor noise (0.15 N) makes its outcomes
// near its limit random. Checked against independent computations: the levels' counts from
// the trials table read directly, the fit against sim/analysis/psychometric.h on those counts
// and against a likelihood that falls in every direction around it, the staircase estimate
// against the one `run` printed, tau_crit against paper 001 eq. 5.1 (sqrt(l / 3g) to 1e-6 s),
// the identified own delay against the identifications table; the picture is read back; bad
// input is one line with exit code 2 (arguments) or 3 (database).

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "app/subject_trials.h"
#include "data/database.h"
#include "data/trial_reader.h"
#include "image/png_io.h"
#include "sim/analysis/psychometric.h"
#include "tests/app/psychometric_session.h"
#include "tests/app/run_command.h"

namespace balance {
namespace {
namespace BALANCE_UNITY_ID {

using testing::runBalancelab;

std::string temp(const std::string& name) {
  return ::testing::TempDir() + "balancelab_subject_" + std::to_string(::getpid()) + "_" + name;
}

void removeDb(const std::string& p) {
  for (const char* s : {"", "-wal", "-shm", ".lock"}) std::remove((p + s).c_str());
}

void expectOneLine(const testing::CommandResult& r, int code, const std::string& text) {
  EXPECT_EQ(r.exit_code, code) << r.err;
  EXPECT_NE(r.err.find(text), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

// One session of S01 (seed 1), made once for the suite.
class SubjectCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    protocol_ = new std::string(temp("protocol.toml"));
    db_ = new std::string(temp("session.db"));
    removeDb(*db_);
    std::ofstream(*protocol_) << testing::kPsychometricProtocol;
    run_ = new testing::CommandResult(
        runBalancelab("run " + *protocol_ + " --subject S01 --seed 1 --db " + *db_));
  }
  static void TearDownTestSuite() {
    removeDb(*db_);
    std::remove(protocol_->c_str());
    delete protocol_;
    delete db_;
    delete run_;
  }
  static std::string* protocol_;
  static std::string* db_;
  static testing::CommandResult* run_;
};
std::string* SubjectCli::protocol_ = nullptr;
std::string* SubjectCli::db_ = nullptr;
testing::CommandResult* SubjectCli::run_ = nullptr;

TEST_F(SubjectCli, FitsTheTrialsAsTheTrialsTableCountsThem) {
  ASSERT_EQ(run_->exit_code, 0) << run_->err;
  const auto r =
      runBalancelab("analyze subject " + *db_ + " --subject S01 --bootstrap 200 --seed 3 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);

  // The counts, read from the trials table directly: non-practice finished trials by visual
  // delay (the protocol's levels are multiples of 0.01 s: rounded to 1 us they are exact).
  std::map<long, std::pair<int, int>> counts;  // us -> (n, k)
  int practice = 0, staircase = 0, constant = 0;
  {
    data::TrialReader reader(*db_);
    for (const data::TrialRecord& t : reader.trials()) {
      ASSERT_TRUE(t.outcome == "succeeded" || t.outcome == "fell") << *t.outcome;
      if (t.practice) {
        ++practice;
        continue;
      }
      (t.block_name == "staircase" ? staircase : constant) += 1;
      auto& c = counts[std::lround(t.visual_delay * 1e6)];
      ++c.first;
      c.second += *t.outcome == "succeeded";
    }
  }
  EXPECT_EQ(practice, 1);
  EXPECT_EQ(constant, 16);
  EXPECT_EQ(j["trials"]["practice_left_out"], 1);
  EXPECT_EQ(j["trials"]["constant_stimuli"], constant);
  EXPECT_EQ(j["trials"]["staircase"], staircase);
  ASSERT_EQ(j["levels"].size(), counts.size()) << j["levels"].dump();
  std::vector<sim::StimulusLevel> levels;
  std::size_t i = 0;
  for (const auto& [us, nk] : counts) {
    const auto& l = j["levels"][i++];
    EXPECT_NEAR(l["x"].get<double>(), us * 1e-6, 1e-12);
    EXPECT_EQ(l["n"], nk.first);
    EXPECT_EQ(l["k"], nk.second);
    levels.push_back({l["x"].get<double>(), nk.first, nk.second});
  }

  // Success falls with the delay: the decreasing direction is the more likely one, and the fit
  // is the library's on these counts (lapse fitted in [0, 0.1], guess 0).
  const auto& f = j["fit"];
  EXPECT_EQ(f["model"], "logistic");
  EXPECT_EQ(f["direction"], "decreasing");
  sim::PsychometricOptions o;
  o.decreasing = true;
  const sim::PsychometricFit lib = sim::fitPsychometric(levels, o);
  EXPECT_DOUBLE_EQ(f["threshold50"].get<double>(), lib.threshold50);
  EXPECT_DOUBLE_EQ(f["log_likelihood"].get<double>(), lib.log_likelihood);
  // A maximum: the likelihood falls when alpha or beta moves by 1 % of beta either way.
  sim::PsychometricShape s;
  s.decreasing = true;
  s.alpha = f["alpha"].get<double>();
  s.beta = f["beta"].get<double>();
  const double guess = f["guess"].get<double>(), lapse = f["lapse"].get<double>();
  const double ll = sim::logLikelihood(levels, s, guess, lapse);
  EXPECT_NEAR(ll, f["log_likelihood"].get<double>(), 1e-9);
  for (double da : {-0.01, 0.01}) {
    sim::PsychometricShape t = s;
    t.alpha += da * s.beta;
    EXPECT_LE(sim::logLikelihood(levels, t, guess, lapse), ll + 1e-9);
    t = s;
    t.beta *= 1 + da;
    if (!f["at_bound"].get<std::string>().empty()) continue;  // beta may sit at its bound
    EXPECT_LE(sim::logLikelihood(levels, t, guess, lapse), ll + 1e-9);
  }
  // The logistic's 50 % point is alpha; the thresholds lie in their intervals and among the
  // delays tried; the 75 % point is on the easy side.
  EXPECT_DOUBLE_EQ(f["threshold50"].get<double>(), s.alpha);
  EXPECT_LE(f["threshold50_ci"][0].get<double>(), f["threshold50"].get<double>());
  EXPECT_GE(f["threshold50_ci"][1].get<double>(), f["threshold50"].get<double>());
  EXPECT_LT(f["threshold75"].get<double>(), f["threshold50"].get<double>());
  EXPECT_GT(f["threshold50"].get<double>(), levels.front().x);
  EXPECT_LT(f["threshold50"].get<double>(), levels.back().x);
  EXPECT_EQ(f["bootstrap"]["replicates"], 200);
  EXPECT_EQ(f["bootstrap"]["seed"], "3");
  EXPECT_EQ(f["threshold_convention"], "x where F = p (of F, not of P)");

  // The staircase's estimate: the one `run` printed at the end of the block.
  ASSERT_EQ(j["staircases"].size(), 1u);
  const auto& st = j["staircases"][0];
  EXPECT_EQ(st["block_name"], "staircase");
  ASSERT_TRUE(st["estimate"].is_number());
  char printed[64];
  std::snprintf(printed, sizeof printed, "threshold %.4f", st["estimate"].get<double>());
  EXPECT_NE(run_->out.find(printed), std::string::npos) << printed << "\n" << run_->out;
  double mean = 0;
  const auto& rev = st["reversals"];
  for (std::size_t k = rev.size() - 4; k < rev.size(); ++k) mean += rev[k].get<double>() / 4;
  EXPECT_NEAR(st["estimate"].get<double>(), mean, 1e-12);

  // Without the session's staircase_result (a session killed inside the block), the same
  // estimate from the trials' staircase events and the stored protocol's estimate_last.
  {
    const std::string copy = temp("no_result.db");
    for (const char* x : {"", "-wal"}) {
      if (std::filesystem::exists(*db_ + x)) std::filesystem::copy_file(*db_ + x, copy + x);
    }
    {
      data::Database d = data::openDatabase(copy, data::OpenMode::Write);
      d.db->exec("DELETE FROM events WHERE kind = 'staircase_result'", "deleting the result");
    }
    const auto c = runBalancelab("analyze subject " + copy +
                                 " --subject S01 --bootstrap 0 --no-critical-delay --json");
    ASSERT_EQ(c.exit_code, 0) << c.err;
    const auto cs = nlohmann::json::parse(c.out)["staircases"];
    ASSERT_EQ(cs.size(), 1u);
    EXPECT_TRUE(cs[0]["from_events"].get<bool>());
    EXPECT_EQ(cs[0]["rule"], st["rule"]);
    EXPECT_EQ(cs[0]["reversals"], st["reversals"]);
    EXPECT_NEAR(cs[0]["estimate"].get<double>(), st["estimate"].get<double>(), 1e-12);
    removeDb(copy);
  }

  // The theory: paper 001 eq. 5.1 for the 1 m stick, a delayed PD law.
  EXPECT_NEAR(j["theory"]["tau_crit"].get<double>(), std::sqrt(1.0 / (3 * 9.81)), 1e-6);
  EXPECT_EQ(j["own_delay"]["identified_trials"], 0);
  EXPECT_EQ(j["reaction_time"]["note"], "no reaction-time trials");

  // The same seed, the same intervals.
  const auto again =
      runBalancelab("analyze subject " + *db_ + " --subject S01 --bootstrap 200 --seed 3 --json");
  EXPECT_EQ(nlohmann::json::parse(again.out)["fit"], f);
}

TEST_F(SubjectCli, TheTextTheSessionOptionTheIdentifiedDelayAndThePicture) {
  ASSERT_EQ(run_->exit_code, 0) << run_->err;
  // One succeeded 8 s trial identified (quick: no bootstrap, no critical delay).
  std::int64_t trial = 0;
  {
    data::TrialReader reader(*db_);
    for (const auto& t : reader.trials()) {
      if (!t.practice && t.outcome == "succeeded" && trial == 0) trial = t.id;
    }
  }
  ASSERT_GT(trial, 0);
  const auto id = runBalancelab("analyze identify " + *db_ + " --trial " + std::to_string(trial) +
                                " --bootstrap 0 --no-critical-delay --json");
  ASSERT_EQ(id.exit_code, 0) << id.err;
  const nlohmann::json ij = nlohmann::json::parse(id.out);
  const std::string png = temp("fit.png");
  std::remove(png.c_str());
  const auto r = runBalancelab("analyze subject " + *db_ +
                               " --subject S01 --session 1 --bootstrap 100 --no-critical-delay "
                               "--model weibull --png " +
                               png);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* text :
       {"weibull fit, decreasing", "threshold 50 % (of F)", "threshold 75 % (of F)",
        "parametric bootstrap, 100 replicates, seed 1", "staircase (session 1",
        "theory: not computed (--no-critical-delay)", "reaction time: no reaction-time trials"}) {
    EXPECT_NE(r.out.find(text), std::string::npos) << text << "\n" << r.out;
  }
  if (ij["quality"] == "ok") {
    char own[96];
    std::snprintf(own, sizeof own, "own delay (identified): tau_s %.4g s",
                  ij["tau_s"].get<double>());
    EXPECT_NE(r.out.find(own), std::string::npos) << own << "\n" << r.out;
  } else {
    EXPECT_NE(r.out.find("own delay: no identified trial"), std::string::npos) << r.out;
  }
  // The picture: its size, and not blank (the curve's blue and the threshold's red are there).
  const image::Image img = image::readPng(png);
  EXPECT_EQ(img.width, 900);
  EXPECT_EQ(img.height, 640);
  int blue = 0, red = 0;
  for (std::size_t p = 0; p + 3 < img.rgba.size(); p += 4) {
    const int R = img.rgba[p], G = img.rgba[p + 1], B = img.rgba[p + 2];
    blue += B > 150 && R < 80 && G < 120;
    red += R > 150 && G < 80 && B < 80;
  }
  EXPECT_GT(blue, 200);
  EXPECT_GT(red, 100);
  std::remove(png.c_str());
}

TEST_F(SubjectCli, BadInputIsOneLineWithItsExitCode) {
  ASSERT_EQ(run_->exit_code, 0) << run_->err;
  const std::string a = "analyze subject " + *db_;
  expectOneLine(runBalancelab(a + " --subject S99"), 2, "--subject: no subject 'S99'");
  expectOneLine(runBalancelab(a + " --subject S01 --session 7"), 2,
                "--session: subject 'S01' has no session 7");
  // The trials counted are the finished non-practice ones (app/subject_trials.h), read from
  // the file: how many the staircase ran depends on the model subject's physics.
  long counted = 0;
  for (const auto& t : data::TrialReader(*db_).trials()) {
    const std::string o = t.outcome.value_or("");
    counted += !t.practice && (o == "succeeded" || o == "fell" || o == "timed_out");
  }
  ASSERT_GT(counted, 10);
  expectOneLine(runBalancelab(a + " --subject S01 --parameter duration --no-critical-delay"), 2,
                "--parameter: duration never varied in the " + std::to_string(counted) + " trials");
  expectOneLine(runBalancelab(a + " --subject S01 --parameter nosuch"), 2,
                "have no number 'nosuch'");
  expectOneLine(runBalancelab(a + " --subject S01 --model probit"), 2,
                "--model: unknown psychometric model 'probit'");
  expectOneLine(runBalancelab(a + " --subject S01 --lapse 0.7"), 2, "--lapse: '0.7'");
  expectOneLine(runBalancelab(a + " --subject S01 --direction up"), 2, "--direction: 'up'");
  expectOneLine(runBalancelab(a + " --subject S01 --png fit.svg"), 2, "--png: 'fit.svg'");
  expectOneLine(runBalancelab("analyze subject " + *protocol_ + " --subject S01"), 3, "");

  // A subject with no finished trials: a copy of the file with every trial marked aborted.
  const std::string db = temp("aborted.db");
  removeDb(db);
  for (const char* s : {"", "-wal"}) {
    if (std::filesystem::exists(*db_ + s)) std::filesystem::copy_file(*db_ + s, db + s);
  }
  {
    data::Database d = data::openDatabase(db, data::OpenMode::Write);
    d.db->exec("UPDATE trials SET outcome = 'aborted'", "marking the trials aborted");
  }
  expectOneLine(runBalancelab("analyze subject " + db + " --subject S01"), 2,
                "--subject: subject 'S01' has no finished trials");
  removeDb(db);
}

TEST(SubjectTrials, AParameterIsReadFromTheStaircaseTheColumnsTheParamsOrTheConfig) {
  data::TrialRecord t;
  t.visual_delay = 0.05;
  t.input_gain = 2.0;
  t.params = {{"l", 0.7, "m"}};
  t.condition_json = R"({"staircase": {"parameter": "params.l", "level": 0.7000000001}})";
  t.config_json = R"({"mapping": {"gain": 2, "dead_zone": 0.02}, "noise_tau": 0.1})";
  EXPECT_EQ(app::trialParameter(t, "visual_delay"), 0.05);
  EXPECT_EQ(app::trialParameter(t, "params.l"), 0.7000000001);  // the staircase's level
  EXPECT_EQ(app::trialParameter(t, "l"), 0.7);
  EXPECT_EQ(app::trialParameter(t, "input.gain"), 2.0);
  EXPECT_EQ(app::trialParameter(t, "mapping.dead_zone"), 0.02);
  EXPECT_EQ(app::trialParameter(t, "noise_tau"), 0.1);
  EXPECT_FALSE(app::trialParameter(t, "params.m").has_value());
  EXPECT_FALSE(app::trialParameter(t, "mapping").has_value());
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance
