// balancelab analyze identify, run as a user runs it on real databases made by `simulate --db`
// and `run`: a model trial identified, stored (schema version 2) and exported; a device trial
// whose scripted input is a known delayed PD law with coloured noise, identified as well as the
// model trial that made the script; a session's and a subject's trials as CSV; every bad input
// one line with exit code 2 (arguments) or 3 (database).
//
// The truth (tests/sim/analysis/identify_cases.h, stickCase): the stick l = 1 m under force,
// P = 1.5 N/rad, D = 0.22 N s/rad, tau_s = 60.7 ms + 20 ms visual delay, coloured motor noise
// 0.02 N with a 0.1 s time constant, 20 s trials (shorter than the 30 s and 60 s, to
// keep each case within seconds under the sanitizers). Tolerances: |tau_s error| <= 20 ms (the
// issue's goal at 30 s; at 30 s the unit tests measured p95 errors of 0.5 ms, so a 20 s trial
// meets it with a wide margin), every gain within 4 of its asymptotic standard errors (the
// likelihood's own precision for this trial's length: a consistent estimator misses that on
// fewer than 1 trial in 10^4); the plant's critical delay sqrt(l / 3g) (paper 001 eq. 5.1) to
// 1e-6 s.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "data/database.h"
#include "data/trial_reader.h"
#include "image/png_io.h"
#include "tests/app/run_command.h"
#include "tests/data/csv_reader.h"
#include "tests/temp_files.h"

namespace balance {
namespace {
namespace BALANCE_UNITY_ID {

using testing::expectOneErrorLine;
using testing::runBalancelab;

constexpr double kTau = 0.0607, kP = 1.5, kD = 0.22;

const testing::TempFiles temp{"balancelab_identify"};

const std::string kStick =
    "simulate --plant stick-cart --actuation force --param l=1 --gains P=1.5,D=0.22 "
    "--delay 0.0607 --visual-delay 0.02 --noise 0.02 --noise-tau 0.1";

void python(const std::string& code) {
  ASSERT_EQ(std::system((std::string(BALANCE_PYTHON3) + " -c \"" + code + "\"").c_str()), 0)
      << code;
}

const nlohmann::json* gain(const nlohmann::json& j, const std::string& name) {
  for (const auto& g : j["gains"]) {
    if (g["name"] == name) return &g;
  }
  return nullptr;
}

// The identification's goals on the stick's truth (see the top).
void expectTruth(const nlohmann::json& j) {
  ASSERT_EQ(j["quality"], "ok") << j.dump(2);
  EXPECT_NEAR(j["tau_s"].get<double>(), kTau, 0.020);
  for (const auto& [name, truth] : {std::pair{"P", kP}, std::pair{"D", kD}}) {
    const nlohmann::json* g = gain(j, name);
    ASSERT_NE(g, nullptr) << name;
    EXPECT_NEAR((*g)["value"].get<double>(), truth, 4 * (*g)["se"].get<double>()) << name;
  }
}

TEST(IdentifyCli, AModelTrialIsIdentifiedStoredDrawnAndExported) {
  const std::string db = temp("model.db"), png = temp("fit") + ".png", out = temp("export");
  ASSERT_EQ(runBalancelab(kStick + " --duration 20 --seed 3 --db " + db).exit_code, 0);
  const auto r = runBalancelab(
      "analyze identify " + db +
      " --trial 1 --gains P,D --bootstrap 4 --seed 2 --chart-points 9 --json --png " + png);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  expectTruth(j);
  EXPECT_EQ(j["method"], "identify/1");
  EXPECT_EQ(j["input_path"], "model");
  EXPECT_NEAR(j["tau_total"].get<double>(), j["tau_s"].get<double>() + 0.02, 1e-12);
  const auto& c = j["chart"];
  ASSERT_TRUE(c["placed"].get<bool>()) << c.dump();
  EXPECT_EQ(c["verdict"], "stable");
  EXPECT_LT(c["rightmost"]["re"].get<double>(), 0.0);
  EXPECT_NEAR(c["tau_crit"].get<double>(), std::sqrt(1.0 / (3 * 9.81)), 1e-6);
  ASSERT_EQ(c["margins"].size(), 2u);
  // The saddle-node boundary of P is m g = 0.981 N/rad (paper 001 eq. 3.2), whatever D is.
  EXPECT_NEAR(c["margins"][0]["boundary_down"].get<double>(), 0.1 * 9.81, 1e-5);
  EXPECT_EQ(j["bootstrap"]["replicates"].get<int>() + j["bootstrap"]["failed"].get<int>(), 4);
  EXPECT_GE(c["stable_fraction"].get<double>(), 0.0);
  EXPECT_LE(c["stable_fraction"].get<double>(), 1.0);
  EXPECT_EQ(j["stored_id"], 1);
  // The picture: two panels of 900 x 560.
  const image::Image img = image::readPng(png);
  EXPECT_EQ(img.width, 900);
  EXPECT_EQ(img.height, 1120);
  // Stored, and exported with the trials, bit for bit.
  std::filesystem::remove_all(out);
  ASSERT_EQ(runBalancelab("export " + db + " --out " + out).exit_code, 0);
  const testing::Csv csv = testing::parseCsv(testing::readFile(out + "/identifications.csv"));
  ASSERT_EQ(csv.rows.size(), 1u);
  EXPECT_EQ(csv.number(0, "tau_s"), j["tau_s"].get<double>());
  EXPECT_EQ(csv.at(0, "quality"), "ok");
  EXPECT_EQ(csv.at(0, "chart_verdict"), "stable");
  EXPECT_EQ(csv.at(0, "model"), "pd");
  EXPECT_EQ(nlohmann::json::parse(csv.at(0, "options_json"))["bootstrap"], 4);
  std::filesystem::remove_all(out);
  std::remove(png.c_str());
}

// The device-style trial: a protocol run by the model subject (coloured noise from
// model.noise_tau), its logged input written as a script, the same protocol run again with
// `--input script:`. With input.gain = 1 and no dead zone, the device's mv_cmd equals the
// script's u exactly, the plant starts at rest in both sessions and has no noise of its own,
// so the device trial is the model trial bit for bit (asserted below: the premise), and its
// identification, from gain * u, equals the model trial's from mv_cmd; both meet the truth.
TEST(IdentifyCli, ADeviceTrialDrivenByAScriptedDelayedPdLawIsIdentifiedAsTheModelTrial) {
  const std::string protocol = temp("device.toml"), script = temp("law.csv");
  const std::string model_db = temp("law_model.db"), device_db = temp("law_device.db");
  std::ofstream(protocol) << "[study]\nname = \"identify\"\nversion = \"1\"\n"
                             "[defaults]\nplant = \"stick-cart\"\nactuation = \"force\"\n"
                             "params = { l = 1.0 }\nduration = 20.0\nvisual_delay = 0.02\n"
                             "countdown = 0\nfeedback = 0\nrest = 0\n"
                             "input = { gain = 1.0, dead_zone = 0.0 }\n"
                             "[defaults.model]\ngains = { P = 1.5, D = 0.22 }\n"
                             "reaction_delay = 0.0607\nnoise = 0.02\nnoise_tau = 0.1\n"
                             "[[blocks]]\nname = \"b\"\n"
                             "[[blocks.conditions]]\nname = \"c\"\n";
  auto r = runBalancelab("run " + protocol + " --subject S01 --seed 5 --quiet --db " + model_db);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The protocol's coloured noise is in the trial's config: it replays bit for bit.
  EXPECT_EQ(runBalancelab("replay " + model_db + " --trial 1").exit_code, 0);
  std::vector<double> u, phi_model;
  {
    data::TrialReader reader(model_db);
    const auto trials = reader.trials();
    ASSERT_EQ(trials.size(), 1u);
    ASSERT_TRUE(trials[0].model_subject);
    reader.forEachSample(trials[0].id, [&](const data::StoredSample& s) {
      u.push_back(s.input);
      phi_model.push_back(s.perceived[2]);
    });
  }
  ASSERT_EQ(u.size(), 20000u);
  {
    std::ofstream f(script);
    f << "t,u\n";
    char line[96];
    for (std::size_t k = 0; k < u.size(); ++k) {
      ASSERT_LT(std::abs(u[k]), 1.0);  // within the device's range: no clipping
      std::snprintf(line, sizeof line, "%.6f,%.17g\n", 0.001 * static_cast<double>(k), u[k]);
      f << line;
    }
  }
  r = runBalancelab("run " + protocol + " --subject S02 --seed 5 --quiet --db " + device_db +
                    " --input script:" + script);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  {
    data::TrialReader reader(device_db);
    const auto trials = reader.trials();
    ASSERT_EQ(trials.size(), 1u);
    ASSERT_FALSE(trials[0].model_subject);
    std::size_t k = 0, same = 0;
    reader.forEachSample(trials[0].id, [&](const data::StoredSample& s) {
      same += k < phi_model.size() && s.perceived[2] == phi_model[k];
      ++k;
    });
    ASSERT_EQ(k, phi_model.size());
    ASSERT_EQ(same, k);  // the premise: the same closed loop, bit for bit
  }
  // The chart is the first test's; here the estimates (no critical-delay scan).
  const std::string options = " --trial 1 --gains P,D --bootstrap 0 --no-critical-delay --json";
  const auto m = runBalancelab("analyze identify " + model_db + options);
  const auto d = runBalancelab("analyze identify " + device_db + options);
  ASSERT_EQ(m.exit_code, 0) << m.err;
  ASSERT_EQ(d.exit_code, 0) << d.err;
  const auto jm = nlohmann::json::parse(m.out), jd = nlohmann::json::parse(d.out);
  expectTruth(jm);
  expectTruth(jd);
  EXPECT_EQ(jd["input_path"], "device");
  EXPECT_EQ(jd["device"]["saturated_fraction"], 0.0);
  // The same numbers in, the same estimates out (the estimator is deterministic).
  EXPECT_EQ(jd["tau_s"], jm["tau_s"]);
  EXPECT_EQ((*gain(jd, "P"))["value"], (*gain(jm, "P"))["value"]);
  EXPECT_EQ((*gain(jd, "D"))["value"], (*gain(jm, "D"))["value"]);
  for (const auto& f : {protocol, script, model_db, device_db}) std::remove(f.c_str());
}

TEST(IdentifyCli, ASessionAndASubjectGiveOneCsvRowPerTrial) {
  const std::string db = temp("many.db"), csv_path = temp("many.csv");
  ASSERT_EQ(runBalancelab(kStick + " --duration 8 --seed 3 --subject S07 --db " + db).exit_code, 0);
  ASSERT_EQ(runBalancelab(kStick + " --duration 3 --seed 4 --subject S07 --db " + db).exit_code, 0);
  // Session 1 (8 s): identified; its one row in --out.
  auto r = runBalancelab("analyze identify " + db +
                         " --session 1 --gains P,D --bootstrap 0 --out " + csv_path);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  testing::Csv csv = testing::parseCsv(testing::readFile(csv_path));
  ASSERT_EQ(csv.rows.size(), 1u);
  EXPECT_EQ(csv.at(0, "quality"), "ok");
  EXPECT_EQ(csv.at(0, "subject"), "S07");
  EXPECT_NEAR(csv.number(0, "P"), kP, 0.5);
  EXPECT_NE(csv.at(0, "P_margin_down"), "");
  EXPECT_NEAR(csv.number(0, "tau_crit"), std::sqrt(1.0 / (3 * 9.81)), 1e-6);
  // The subject: both sessions, to stdout; the 3 s trial is a row that says why.
  r = runBalancelab("analyze identify " + db +
                    " --subject S07 --gains P,D --bootstrap 0 --no-store --no-critical-delay");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  csv = testing::parseCsv(r.out);
  ASSERT_EQ(csv.rows.size(), 2u);
  EXPECT_EQ(csv.at(1, "quality"), "too_short");
  EXPECT_NE(csv.at(1, "reason").find("3.00 s of samples"), std::string::npos);
  EXPECT_EQ(csv.at(1, "tau_s"), "");
  EXPECT_EQ(csv.at(1, "P"), "");
  EXPECT_EQ(csv.at(0, "quality"), "ok");
  EXPECT_EQ(csv.at(0, "tau_crit"), "");  // --no-critical-delay
  EXPECT_EQ(csv.at(0, "chart_verdict"), "stable");
  std::remove(db.c_str());
  std::remove(csv_path.c_str());
}

TEST(IdentifyCli, BadInputIsOneLine) {
  const std::string db = temp("bad.db"), text = temp("text.db"), short_db = temp("short.db");
  ASSERT_EQ(runBalancelab(kStick + " --duration 6 --seed 3 --db " + db).exit_code, 0);
  ASSERT_EQ(runBalancelab(kStick + " --duration 3 --seed 3 --db " + short_db).exit_code, 0);
  expectOneErrorLine(runBalancelab("analyze identify " + db + " --trial 99"), 2, "no trial 99");
  expectOneErrorLine(runBalancelab("analyze identify " + short_db + " --trial 1"), 2,
                     "3.00 s of samples; identification needs at least 5 s");
  expectOneErrorLine(runBalancelab("analyze identify " + db + " --trial 1 --model pid"), 2,
                     "--model");
  expectOneErrorLine(runBalancelab("analyze identify " + db), 2, "exactly one of --trial");
  expectOneErrorLine(runBalancelab("analyze identify " + db + " --session 1 --png x.png"), 2,
                     "--png");
  expectOneErrorLine(runBalancelab("analyze identify " + db + " --session 9"), 2, "no session 9");
  expectOneErrorLine(runBalancelab("analyze identify " + db + " --trial 1 --png fit.jpg"), 2,
                     "does not end in .png");
  std::ofstream(text) << "hello\n";
  expectOneErrorLine(runBalancelab("analyze identify " + text + " --trial 1"), 3,
                     "not a balancelab database");
  expectOneErrorLine(runBalancelab("analyze identify " + temp("missing.db") + " --trial 1"), 3,
                     "no such database file");
  // A trial whose samples are gone.
  python("import sqlite3; c = sqlite3.connect('" + db +
         "'); c.execute('DELETE FROM samples'); c.commit()");
  expectOneErrorLine(runBalancelab("analyze identify " + db + " --trial 1"), 2, "has no samples");
  for (const auto& f : {db, text, short_db}) std::remove(f.c_str());
}

// Storing migrates a version-1 file (schemas 2 and 3 add their tables); --no-store leaves it
// as it was;
// each run stores its own row.
TEST(IdentifyCli, StoringMigratesAVersion1FileAndNoStoreLeavesIt) {
  const std::string db = temp("v1.db");
  ASSERT_EQ(runBalancelab(kStick + " --duration 6 --seed 3 --db " + db).exit_code, 0);
  python("import sqlite3; c = sqlite3.connect('" + db +
         "'); c.executescript('DROP INDEX identifications_by_trial; DROP TABLE identifications; "
         "DROP TABLE reaction_trials; PRAGMA user_version = 1')");
  const auto version = [&] {
    data::TrialReader reader(db, data::OpenMode::Inspect);
    return data::schemaVersion(reader.db());
  };
  ASSERT_EQ(version(), 1);
  ASSERT_EQ(runBalancelab("analyze identify " + db +
                          " --trial 1 --gains P,D --bootstrap 0 --no-critical-delay --no-store")
                .exit_code,
            0);
  EXPECT_EQ(version(), 1);
  const auto r = runBalancelab("analyze identify " + db +
                               " --trial 1 --gains P,D --bootstrap 0 --no-critical-delay");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("stored as identification 1"), std::string::npos) << r.out;
  EXPECT_EQ(version(), data::kSchemaVersion);  // every later version's tables added
  // Identified again, with other options: another row, beside the first.
  ASSERT_EQ(runBalancelab("analyze identify " + db +
                          " --trial 1 --gains P,D --bootstrap 0 --no-critical-delay --tau-max 0.3")
                .exit_code,
            0);
  data::TrialReader reader(db);
  const auto rows = reader.identifications({1});
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].model, "pd");
  EXPECT_EQ(rows[1].model, "pd");
  EXPECT_EQ(nlohmann::json::parse(rows[1].options_json)["tau_max"], 0.3);
  std::remove(db.c_str());
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance
