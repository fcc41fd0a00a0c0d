// Export: what a session logged comes back out of samples.csv / .jsonl bit for bit, with its
// trial's condition on every row; trials.csv's statistics equal an independent two-pass
// computation from the logged values.

#include "data/export.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <nlohmann/json.hpp>
#include <sstream>

#include "data/trial_store.h"
#include "tests/data/csv_reader.h"
#include "tests/data/store_fixtures.h"

namespace balance::data {
namespace {
namespace BALANCE_UNITY_ID {

struct Logged {
  std::string path;
  std::vector<std::vector<sim::StepRecord>> trials;  // by trial id - 1
};

sim::TrialConfig stickConfig() {
  sim::TrialConfig c;
  c.plant = sim::PlantKind::StickCart;
  c.actuation = sim::Actuation::Effort;
  c.params = {{"l", 0.5}};
  c.gains = {{"P", 3.0}, {"D", 0.3}};
  c.reaction_delay = 0.05;
  c.initial = {{"phi", 0.02}};
  c.actuator.saturation = 2.5;
  c.duration = 0.6;
  c.seed = 99;
  return c;
}

// One session: a ball-beam trial (with events and frames) and a stick trial.
Logged writeSession(const std::string& name) {
  Logged l;
  l.path = testing::tempDb(name);
  auto store = openTrialStore(l.path);
  auto info = testing::sessionInfo();
  info.subject = "S, \"quoted\"";  // a code that needs CSV quoting
  store->beginSession(info);
  store->event({0, "countdown", "{\"seconds\":3}"});
  store->beginTrial(testing::trialInfo(testing::ballTorqueConfig(0.8), 1));
  l.trials.push_back(testing::runModel(testing::ballTorqueConfig(0.8), *store, 800));
  store->frame({0, 0.0167, 0.0, 0.0167, false});
  store->event({0.8, "note", "{\"text\":\"line one\\nline two\"}"});
  store->endTrial({"timed_out", 0.8, "", "", std::nullopt});
  auto stick = testing::trialInfo(stickConfig(), 2);
  stick.block = 2;
  stick.condition_name = "long stick";
  store->beginTrial(stick);
  l.trials.push_back(testing::runModel(stickConfig(), *store, 600));
  store->endTrial({"fell", 0.6, "", "", std::nullopt});
  store->endSession("completed");
  return l;
}

bool sameBits(double a, double b) {
  return std::memcmp(&a, &b, sizeof(double)) == 0;
}

std::string exportTo(const Logged& l, const std::string& dir, TableFormat f,
                     TrialSelection sel = {}) {
  TrialReader reader(l.path);
  ExportOptions o;
  o.out_dir = ::testing::TempDir() + dir;
  o.format = f;
  o.selection = sel;
  exportDatabase(reader, l.path, o);
  return o.out_dir;
}

// Independent: mean first, then the squared deviations (two passes), n - 1 denominator.
double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}
double sd(const std::vector<double>& v) {
  const double m = mean(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}
double rms(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x * x;
  return std::sqrt(s / static_cast<double>(v.size()));
}

TEST(Export, SamplesCsvGivesBackEveryLoggedValueExactly) {
  const Logged l = writeSession("export_csv");
  const std::string dir = exportTo(l, "balancelab_export_csv", TableFormat::Csv);
  const testing::Csv csv = testing::parseCsv(testing::readFile(dir + "/samples.csv"));
  ASSERT_EQ(csv.rows.size(), l.trials[0].size() + l.trials[1].size());
  std::size_t row = 0;
  for (std::size_t trial = 0; trial < 2; ++trial) {
    const bool ball = trial == 0;
    const std::vector<std::string> names =
        ball ? std::vector<std::string>{"x", "psi", "x_dot", "psi_dot"}
             : std::vector<std::string>{"x", "phi", "x_dot", "phi_dot"};
    for (const sim::StepRecord& r : l.trials[trial]) {
      ASSERT_EQ(csv.at(row, "trial_id"), std::to_string(trial + 1));
      ASSERT_EQ(csv.at(row, "step"), std::to_string(r.step));
      ASSERT_TRUE(sameBits(csv.number(row, "t"), r.t));
      ASSERT_TRUE(sameBits(csv.number(row, "input"), r.input));
      ASSERT_TRUE(sameBits(csv.number(row, "mv_cmd"), r.mv_cmd));
      ASSERT_TRUE(sameBits(csv.number(row, "mv"), r.mv));
      for (std::size_t i = 0; i < names.size(); ++i) {
        ASSERT_TRUE(sameBits(csv.number(row, names[i]), r.state[static_cast<int>(i)]))
            << names[i] << " row " << row;
        ASSERT_TRUE(
            sameBits(csv.number(row, "perceived_" + names[i]), r.displayed[static_cast<int>(i)]));
      }
      // The coordinate this plant lacks is missing, not zero.
      ASSERT_EQ(csv.at(row, ball ? "phi" : "psi"), "");
      ++row;
    }
  }
  // The condition is repeated on every row, quoted where it must be.
  EXPECT_EQ(csv.at(0, "subject"), "S, \"quoted\"");
  EXPECT_EQ(csv.at(0, "plant"), "ball-beam");
  EXPECT_EQ(csv.at(0, "reaction_delay"), "8e-02");
  EXPECT_EQ(csv.at(0, "Ppsi"), "16.3059");
  EXPECT_EQ(csv.at(0, "saturation"), "");  // none
  EXPECT_EQ(csv.at(0, "param_l1"), "2");
  EXPECT_EQ(csv.at(0, "param_l"), "");  // a stick parameter
  const std::size_t last = csv.rows.size() - 1;
  EXPECT_EQ(csv.at(last, "plant"), "stick-cart");
  EXPECT_EQ(csv.at(last, "block"), "2");
  EXPECT_EQ(csv.at(last, "condition"), "long stick");
  EXPECT_EQ(csv.at(last, "param_l"), "5e-01");
  EXPECT_EQ(csv.at(last, "Pphi"), "3");  // paper 001's P is the phi gain
  EXPECT_EQ(csv.at(last, "saturation"), "2.5");
  EXPECT_EQ(csv.at(last, "seed"), "99");
  // The parameters' columns are the union over the exported trials, sorted.
  EXPECT_EQ(csv.header, sampleColumns({"g", "l", "l1", "m", "m1", "m2", "phi_max", "psi_max",
                                       "rolling", "x_max"}));
}

TEST(Export, TrialsCsvStatisticsEqualATwoPassComputation) {
  const Logged l = writeSession("export_trials");
  const std::string dir = exportTo(l, "balancelab_export_trials", TableFormat::Csv);
  const testing::Csv t = testing::parseCsv(testing::readFile(dir + "/trials.csv"));
  ASSERT_EQ(t.rows.size(), 2u);
  for (std::size_t trial = 0; trial < 2; ++trial) {
    const auto& fed = l.trials[trial];
    std::vector<double> input, mv;
    for (const auto& r : fed) {
      input.push_back(r.input);
      mv.push_back(r.mv);
    }
    const double tol = 1e-12;
    EXPECT_NEAR(t.number(trial, "input_mean"), mean(input), tol * (1 + std::abs(mean(input))));
    EXPECT_NEAR(t.number(trial, "input_sd"), sd(input), tol * sd(input));
    EXPECT_NEAR(t.number(trial, "mv_sd"), sd(mv), tol * sd(mv));
    const std::vector<std::string> names =
        trial == 0 ? std::vector<std::string>{"x", "psi", "x_dot", "psi_dot"}
                   : std::vector<std::string>{"x", "phi", "x_dot", "phi_dot"};
    for (std::size_t i = 0; i < names.size(); ++i) {
      std::vector<double> v;
      for (const auto& r : fed) v.push_back(r.state[static_cast<int>(i)]);
      EXPECT_NEAR(t.number(trial, "rms_" + names[i]), rms(v), tol * rms(v)) << names[i];
    }
    EXPECT_EQ(t.at(trial, "n_samples"), std::to_string(fed.size()));
  }
  EXPECT_EQ(t.at(0, "rms_phi"), "");
  EXPECT_EQ(t.at(0, "outcome"), "timed_out");
  EXPECT_EQ(t.at(1, "outcome"), "fell");
  EXPECT_EQ(t.at(0, "status"), "ended");
  EXPECT_EQ(t.at(0, "session_uuid").size(), 36u);
  // The full physics travels along, and reads back as the same config.
  EXPECT_EQ(nlohmann::json::parse(t.at(1, "config_json"))["params"][0][1], 0.5);
}

TEST(Export, JsonLinesCarryTheSameValues) {
  const Logged l = writeSession("export_jsonl");
  const std::string dir = exportTo(l, "balancelab_export_jsonl", TableFormat::Jsonl);
  std::istringstream in(testing::readFile(dir + "/samples.jsonl"));
  std::string line;
  std::size_t n = 0;
  while (std::getline(in, line)) {
    const auto j = nlohmann::json::parse(line);
    const auto& r = n < l.trials[0].size() ? l.trials[0][n] : l.trials[1][n - l.trials[0].size()];
    ASSERT_TRUE(sameBits(j["x"].get<double>(), r.state[0])) << n;
    ASSERT_TRUE(sameBits(j["mv"].get<double>(), r.mv)) << n;
    ASSERT_TRUE(j[n < l.trials[0].size() ? "phi" : "psi"].is_null());
    ++n;
  }
  EXPECT_EQ(n, l.trials[0].size() + l.trials[1].size());
  const auto events = testing::readFile(dir + "/events.jsonl");
  EXPECT_NE(events.find("\"kind\":\"countdown\""), std::string::npos);
}

TEST(Export, SelectsTrialsAndSessions) {
  const Logged l = writeSession("export_select");
  TrialSelection only2;
  only2.trial_ranges = {{2, 2}};
  const std::string dir = exportTo(l, "balancelab_export_select", TableFormat::Csv, only2);
  const testing::Csv s = testing::parseCsv(testing::readFile(dir + "/samples.csv"));
  EXPECT_EQ(s.rows.size(), l.trials[1].size());
  const testing::Csv ev = testing::parseCsv(testing::readFile(dir + "/events.csv"));
  EXPECT_EQ(ev.rows.size(), 0u);  // the countdown is a session event; trial 1 held the note
  const auto meta = nlohmann::json::parse(testing::readFile(dir + "/sessions.json"));
  ASSERT_EQ(meta["sessions"].size(), 1u);
  EXPECT_EQ(meta["sessions"][0]["seed"], "18446744073709551615");
  EXPECT_EQ(meta["sessions"][0]["protocol"]["text"], testing::sessionInfo().protocol_text);
  EXPECT_EQ(meta["sessions"][0]["subject_fields"]["handedness"], "right");
}

TEST(Export, EventsAndFramesKeepTheirText) {
  const Logged l = writeSession("export_events");
  const std::string dir = exportTo(l, "balancelab_export_events", TableFormat::Csv);
  const testing::Csv ev = testing::parseCsv(testing::readFile(dir + "/events.csv"));
  ASSERT_EQ(ev.rows.size(), 2u);
  EXPECT_EQ(ev.at(0, "kind"), "countdown");
  EXPECT_EQ(ev.at(0, "trial_id"), "");
  EXPECT_EQ(ev.at(1, "payload_json"), "{\"text\":\"line one\\nline two\"}");
  const testing::Csv fr = testing::parseCsv(testing::readFile(dir + "/frames.csv"));
  ASSERT_EQ(fr.rows.size(), 1u);
  EXPECT_EQ(fr.at(0, "present_s"), "1.67e-02");
}

TEST(Export, AnUnwritableDirectoryIsAnExportError) {
  const Logged l = writeSession("export_nodir");
  TrialReader reader(l.path);
  ExportOptions o;
  o.out_dir = l.path + "/inside-a-file";
  EXPECT_THROW(exportDatabase(reader, l.path, o), ExportError);
}

// number(v, digits) writes what printf's %.*g writes (simulate's time series, render's
// frames.csv keep their text), non-finite values included.
TEST(TableWriter, SignificantDigitsAreThoseOfPrintf) {
  const std::string path =
      ::testing::TempDir() + "balancelab_digits_" + std::to_string(::getpid()) + ".csv";
  const double values[] = {0.1,           1.0 / 3.0, 1e-300,    -2.5, 0.0,
                           123456789.125, INFINITY,  -INFINITY, NAN};
  std::string want = "v17,v9\n";
  {
    TableWriter w(path, TableFormat::Csv, {"v17", "v9"});
    for (const double v : values) {
      w.number(v, 17);
      w.number(v, 9);
      w.endRow();
      char a[40], b[40];
      std::snprintf(a, sizeof a, "%.17g", v);
      std::snprintf(b, sizeof b, "%.9g", v);
      want += std::string(a) + "," + b + "\n";
    }
    w.close();
  }
  EXPECT_EQ(testing::readFile(path), want);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::data
