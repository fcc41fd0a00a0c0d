// `analyze chart --shard K/N` and `analyze merge`: the merged parts are, bit for bit, the file
// one process writes (chart, delay volume, sweep and the batch identification); bad shards and bad
// sets of parts end with one line naming them and exit code 2. And `analyze chart --z delay:...`:
// the critical-delay map against the argument principle (sim/analysis/argument_count.h, independent
// of the spectral method) and against `analyze critical-delay`'s tau_crit of the stick, sqrt(l /
// 3g) (AnalyzeCli.CriticalDelayOfTheStickIsTheClosedForm checks the command gives it).

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/analysis/argument_count.h"
#include "sim/analysis/characteristic.h"
#include "sim/analysis/gain_axis.h"
#include "sim/plant_registry.h"
#include "tests/app/run_command.h"
#include "tests/data/csv_reader.h"

namespace balance {
namespace {
namespace BALANCE_UNITY_ID {

using testing::CommandResult;
using testing::readFile;
using testing::runBalancelab;

const std::string kStick = "--plant stick-cart --actuation force";

std::string tempPath(const std::string& name) {
  return ::testing::TempDir() + "balancelab_shard_" + std::to_string(::getpid()) + "_" + name;
}

void expectUsageError(const CommandResult& r, const std::string& names) {
  EXPECT_EQ(r.exit_code, 2) << r.out;
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  EXPECT_NE(r.err.find(names), std::string::npos) << r.err;
}

// Runs `job` whole and as `n` shards, merges the parts (given in reverse order), and returns
// the part paths; the merged file must equal the whole one byte for byte.
std::vector<std::string> expectMergeIsTheWhole(const std::string& job, int n,
                                               const std::string& name) {
  const std::string whole = tempPath(name + "_whole.csv");
  const auto w = runBalancelab(job + " --out " + whole);
  EXPECT_EQ(w.exit_code, 0) << w.err;
  std::vector<std::string> parts;
  std::string args;
  for (int k = n; k >= 1; --k) {
    parts.push_back(tempPath(name + "_part" + std::to_string(k) + ".csv"));
    const auto p = runBalancelab(job + " --shard " + std::to_string(k) + "/" + std::to_string(n) +
                                 " --threads 1 --out " + parts.back());
    EXPECT_EQ(p.exit_code, 0) << p.err;
    args += " " + parts.back();
  }
  const std::string merged = tempPath(name + "_merged.csv");
  const auto m = runBalancelab("analyze merge" + args + " --out " + merged);
  EXPECT_EQ(m.exit_code, 0) << m.err;
  const std::string a = readFile(whole), b = readFile(merged);
  EXPECT_GT(a.size(), 1000u);
  EXPECT_TRUE(a == b) << "merged " << merged << " differs from " << whole;
  return parts;
}

TEST(ShardCli, MergedChartPartsAreTheSingleProcessFileBitForBit) {
  const std::string job =
      "analyze chart " + kStick + " --delay 0.05 --x P:0.75:1.75:17 --y D:0:0.2:13";
  expectMergeIsTheWhole(job, 3, "chart");
  expectMergeIsTheWhole(job + " --method scratch", 1, "chart_scratch");  // N = 1: one part
}

// The digital chart (paper 003's wheel) shards the same way.
TEST(ShardCli, MergedDigitalChartPartsAreTheSingleProcessFileBitForBit) {
  expectMergeIsTheWhole(
      "analyze chart --plant reaction-wheel --sampling 0.04 "
      "--delay 0.04 --x pphi:40:120:8 --y dphi:6:20:6 --fixed dpsi=0.2",
      3, "digital");
}

// A sweep (paper 003 Fig. 8's quantized, saturated wheel, 20 s per point) shards the same way.
TEST(ShardCli, MergedSweepPartsAreTheSingleProcessFileBitForBit) {
  expectMergeIsTheWhole(
      "analyze sweep --plant reaction-wheel --sampling 0.04 --delay 0.04 --x pphi:40:140:6 "
      "--y dphi:4:24:5 --fixed dpsi=0.2 --quantum 0.000537 --saturation 0.0537 --duration 20",
      2, "sweep");
}

TEST(ShardCli, MergedVolumePartsAreTheSingleProcessFileBitForBit) {
  expectMergeIsTheWhole(
      "analyze chart " + kStick + " --x P:0.9:1.5:8 --y D:0.02:0.2:7 --z delay:0.03:0.09:3", 2,
      "volume");
}

TEST(ShardCli, BadShardsAreRefused) {
  const std::string job =
      "analyze chart " + kStick + " --delay 0.05 --x P:0.75:1.75:6 --y D:0:0.2:5";
  const std::string out = tempPath("bad.csv");
  for (const char* bad : {"0/3", "3/2", "1/0", "2", "a/b", "1/3x"}) {
    expectUsageError(runBalancelab(job + " --shard " + bad + " --out " + out), "--shard");
  }
  expectUsageError(runBalancelab(job + " --shard 1/2"), "--out");  // a shard needs its part file
  expectUsageError(runBalancelab(job + " --shard 1/2 --out " + out + " --png " + tempPath("x.png")),
                   "--shard");
}

TEST(ShardCli, BadSetsOfPartsAreRefused) {
  const std::string job =
      "analyze chart " + kStick + " --delay 0.05 --x P:0.75:1.75:6 --y D:0:0.2:5";
  // Parts of two jobs (another delay), a missing part, a part given twice, not a part file.
  std::vector<std::string> a;
  for (int k = 1; k <= 3; ++k) {
    a.push_back(tempPath("a" + std::to_string(k) + ".csv"));
    ASSERT_EQ(
        runBalancelab(job + " --shard " + std::to_string(k) + "/3 --out " + a.back()).exit_code, 0);
  }
  const std::vector<std::string> b{"", tempPath("b2.csv")};  // shard 2/3 of another job
  ASSERT_EQ(runBalancelab("analyze chart " + kStick +
                          " --delay 0.06 --x P:0.75:1.75:6 --y D:0:0.2:5 --shard 2/3 --out " + b[1])
                .exit_code,
            0);
  const std::string m = " --out " + tempPath("merged.csv");
  expectUsageError(runBalancelab("analyze merge " + a[0] + " " + b[1] + " " + a[2] + m),
                   b[1] + ": is a part of another job");
  expectUsageError(runBalancelab("analyze merge " + a[0] + " " + a[2] + m), "shard 2/3");
  expectUsageError(runBalancelab("analyze merge " + a[0] + " " + a[1] + " " + a[1] + m),
                   "given twice");
  const std::string whole = tempPath("whole.csv");
  ASSERT_EQ(runBalancelab(job + " --out " + whole).exit_code, 0);
  expectUsageError(runBalancelab("analyze merge " + whole + m), whole + ": not a part file");
  expectUsageError(runBalancelab("analyze merge " + tempPath("none.csv") + m), "none.csv");
  // A part cut short (a shard killed while writing).
  const std::string text = readFile(a[1]);
  const std::string cut = tempPath("cut.csv");
  {
    std::ofstream f(cut, std::ios::binary);
    f << text.substr(0, text.size() - 40);
  }
  expectUsageError(runBalancelab("analyze merge " + a[0] + " " + cut + " " + a[2] + m),
                   cut + ": line ");
}

// A database of one subject's short model trials for `analyze identify`'s batches: session 1
// a protocol's four trials (6 s at three visual delays, and a 3 s one that is too short to
// identify), session 2 a stick that falls (its row's reason holds a comma, which the part
// files quote). Written once for the identification tests below.
const std::string& identifyDatabase() {
  static const std::string* db = [] {
    auto* path = new std::string(tempPath("identify.db"));
    const std::string protocol = tempPath("identify.toml");
    std::ofstream(protocol)
        << "[study]\nname = \"shards\"\nversion = \"1\"\n"
           "[defaults]\nplant = \"stick-cart\"\nactuation = \"force\"\n"
           "params = { l = 1.0 }\nduration = 6.0\n"
           "countdown = 0\nfeedback = 0\nrest = 0\n"
           "[defaults.model]\ngains = { P = 1.5, D = 0.22 }\n"
           "reaction_delay = 0.06\nnoise = 0.02\nnoise_tau = 0.1\n"
           "[[blocks]]\nname = \"b\"\n"
           "[[blocks.conditions]]\nname = \"no delay\"\nvisual_delay = 0.0\n"
           "[[blocks.conditions]]\nname = \"short\"\nduration = 3.0\n"
           "[[blocks.conditions]]\nname = \"delay 0.02\"\nvisual_delay = 0.02\n"
           "[[blocks.conditions]]\nname = \"delay 0.04\"\nvisual_delay = 0.04\n";
    const auto r =
        runBalancelab("run " + protocol + " --subject S01 --seed 5 --quiet --db " + *path);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    const auto f = runBalancelab(
        "simulate --plant stick-cart --actuation force --param l=1 --gains P=0.5,D=0.1 "
        "--delay 0.06 --init phi=0.05 --duration 6 --subject S01 --session 2 --db " +
        *path);
    EXPECT_EQ(f.exit_code, 0) << f.err;
    std::remove(protocol.c_str());
    return path;
  }();
  return *db;
}

// The batch identification sharded: every trial's bootstrap is seeded by --seed and its
// replicate number alone (sim/analysis/identify_bootstrap.cpp), never by the shard or the
// thread count, and the columns are the job's (every listed trial's gains), so 1, 2 and 3
// merged parts are the single process's CSV byte for byte.
TEST(ShardCli, MergedIdentifyPartsAreTheSingleProcessFileBitForBit) {
  const std::string session = "analyze identify " + identifyDatabase() +
                              " --session 1 --gains P,D --bootstrap 4 --no-store";
  for (int n = 1; n <= 3; ++n) expectMergeIsTheWhole(session, n, "identify" + std::to_string(n));
  const std::string subject = "analyze identify " + identifyDatabase() +
                              " --subject S01 --bootstrap 3 --no-store --no-critical-delay";
  expectMergeIsTheWhole(subject, 2, "identify_subject");
  const auto csv = testing::parseCsv(readFile(tempPath("identify_subject_merged.csv")));
  ASSERT_EQ(csv.rows.size(), 5u);
  EXPECT_EQ(csv.at(0, "quality"), "ok");
  EXPECT_EQ(csv.at(1, "quality"), "too_short");
  EXPECT_EQ(csv.at(4, "quality"), "fell_early");
  EXPECT_NE(csv.at(4, "reason").find(", before"), std::string::npos) << csv.at(4, "reason");
}

TEST(ShardCli, BadIdentifyShardsAndPartsAreRefused) {
  const std::string job = "analyze identify " + identifyDatabase() +
                          " --session 1 --gains P,D --bootstrap 0 --no-critical-delay";
  const std::string out = tempPath("identify_bad.csv");
  for (const char* bad : {"0/3", "3/2", "1/0", "x"}) {
    expectUsageError(runBalancelab(job + " --no-store --shard " + bad + " --out " + out),
                     "--shard");
  }
  expectUsageError(runBalancelab(job + " --no-store --shard 1/2"), "--out");
  expectUsageError(runBalancelab(job + " --shard 1/2 --out " + out), "--no-store");
  expectUsageError(runBalancelab("analyze identify " + identifyDatabase() +
                                 " --trial 1 --no-store --shard 1/2 --out " + out),
                   "--session or --subject");
  // Parts of two jobs (another seed), and a missing part.
  std::vector<std::string> a;
  for (int k = 1; k <= 3; ++k) {
    a.push_back(tempPath("identify_a" + std::to_string(k) + ".csv"));
    ASSERT_EQ(
        runBalancelab(job + " --no-store --shard " + std::to_string(k) + "/3 --out " + a.back())
            .exit_code,
        0);
  }
  const std::string b = tempPath("identify_b2.csv");
  ASSERT_EQ(runBalancelab(job + " --seed 2 --no-store --shard 2/3 --out " + b).exit_code, 0);
  const std::string m = " --out " + tempPath("identify_merged.csv");
  expectUsageError(runBalancelab("analyze merge " + a[0] + " " + b + " " + a[2] + m),
                   b + ": is a part of another job");
  expectUsageError(runBalancelab("analyze merge " + a[0] + " " + a[2] + m), "shard 2/3");
  ASSERT_EQ(runBalancelab("analyze merge " + a[2] + " " + a[0] + " " + a[1] + m).exit_code, 0);
}

// The stick's fixed-gain critical delays: at each point with a finite critical delay, the
// argument principle finds no unstable root just below it (tol) and some just above (2 tol);
// the largest over a grid around paper 001's optimum (P = m g, D ~ 0.099 N s/rad) lies
// below analyze critical-delay's tau_crit = sqrt(l / 3g) and within 3 % of it.
TEST(VolumeCli, CriticalDelaysAgreeWithTheArgumentPrincipleAndTauCrit) {
  const double tol = 1e-5;
  const std::string csv = tempPath("volume.csv");
  const auto r = runBalancelab("analyze chart " + kStick +
                               " --x P:0.982:1.06:4 --y D:0.09:0.106:5 --z delay:0.02:0.1:5 "
                               "--delay-tol 1e-5 --json --out " +
                               csv);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const double tau_crit = std::sqrt(0.3 / (3 * 9.81));
  const double largest = j["largest_critical_delay"].get<double>();
  EXPECT_LE(largest, tau_crit * (1 + 1e-9));
  EXPECT_GE(largest, 0.97 * tau_crit);
  const auto t = testing::parseCsv(readFile(csv));
  const auto plant = sim::makePlant(sim::PlantKind::StickCart);
  const sim::Characteristic ch =
      sim::characteristic(*plant, sim::Actuation::Effort).reduced({"P", "D"});
  const sim::GainAxis P = sim::gainAxis(*plant, sim::Actuation::Effort, "P");
  const sim::GainAxis D = sim::gainAxis(*plant, sim::Actuation::Effort, "D");
  int checked = 0;
  for (const auto& row : t.rows) {
    if (row[t.column("critical_delay_s")].empty() || row[t.column("beyond")] == "1") continue;
    sim::Gains g;
    sim::gainRef(g, P) = P.scale * std::stod(row[t.column("P")]);
    sim::gainRef(g, D) = D.scale * std::stod(row[t.column("D")]);
    const double tc = std::stod(row[t.column("critical_delay_s")]);
    const auto right = [&](double tau) {
      return sim::countRootsRightOf(sim::closedLoop(ch, g, sim::LoopDelay{{}, tau, 0.0})).right;
    };
    EXPECT_EQ(right(tc - tol), 0) << row[0] << " " << row[1] << " tau_c " << tc;
    EXPECT_GT(right(tc + 2 * tol), 0) << row[0] << " " << row[1] << " tau_c " << tc;
    ++checked;
  }
  EXPECT_GE(checked, 10);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance
