// balancelab analyze, run as a user runs it (the real binary, tests/app/run_command.h).
// Each test checks the output against something derived independently of the command that
// printed it: a closed form, a second subcommand, or the simulator.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "tests/app/run_command.h"
#include "tests/data/csv_reader.h"

namespace balance {
namespace {
namespace BALANCE_UNITY_ID {

using testing::CommandResult;
using testing::runBalancelab;

constexpr double kG = 9.81;      // m/s^2, the plants' default
constexpr double kStickL = 0.3;  // m, paper 001's stick
constexpr double kStickM = 0.1;  // kg

const std::string kStick = "--plant stick-cart --actuation force";

std::string tempPath(const std::string& name) {
  return ::testing::TempDir() + "balancelab_analyze_" + std::to_string(::getpid()) + "_" + name;
}

// The CSV files as the tests' own RFC 4180 reader gives them (not the writer's code).
testing::Csv readCsv(const std::string& path) {
  return testing::parseCsv(testing::readFile(path));
}

// Bad input: exit code 2 and exactly one line on stderr naming the option.
void expectUsageError(const CommandResult& r, const std::string& option) {
  EXPECT_EQ(r.exit_code, 2) << r.out;
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  EXPECT_NE(r.err.find(option), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

// The gains `design` computes from the maximal-multiplicity root (sim/analysis/multiple_root.h)
// are checked by `roots`, which finds the spectrum by Chebyshev collocation and counts the
// unstable roots by the argument principle: two independent methods.
TEST(AnalyzeCli, DesignedGainsGiveTheirMultipleRootAsRightmostRoot) {
  const auto d = runBalancelab("analyze design --model 1.4.2 --delay 0.08 --json");
  ASSERT_EQ(d.exit_code, 0) << d.err;
  const auto dj = nlohmann::json::parse(d.out);
  EXPECT_EQ(dj["multiplicity"], 5);  // 4 gains: multiplicity 4 + 1
  const double s = dj["root"].get<double>();
  std::string gains;
  for (const auto& [k, v] : dj["gains"].items()) {
    char b[64];
    std::snprintf(b, sizeof b, "%s=%.17g", k.c_str(), v.get<double>());
    gains += (gains.empty() ? "" : ",") + std::string(b);
  }
  const auto r =
      runBalancelab("analyze roots --model 1.4.2 --delay 0.08 --count 8 --json --gains " + gains);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["type"], "retarded");
  EXPECT_TRUE(j["stable"].get<bool>());
  EXPECT_EQ(j["unstable"], 0);
  EXPECT_EQ(j["unstable_argument_principle"], 0);
  // A 5-fold root is split by rounding by about |s| eps^(1/5) ~ 3e-3 |s|: 1e-2 relative.
  EXPECT_NEAR(j["abscissa"].get<double>(), s, 1e-2 * std::abs(s));
  ASSERT_GE(j["roots"].size(), 5u);
  for (const auto& root : j["roots"])
    EXPECT_LT(root["residual"].get<double>(), 1e-8) << root.dump();
}

// On the stick's D-curve (paper 001, P and D) the tip of the first branch (largest P within
// the window P < 1.75 N/rad, 0 < D < 0.2 N s/rad) bounds the stable region, so there the
// rightmost root is i omega itself: real part zero to 1e-9, imaginary part omega.
TEST(AnalyzeCli, RightmostRootOnTheDCurveIsOnTheImaginaryAxis) {
  const std::string path = tempPath("dcurves.csv");
  const auto d =
      runBalancelab("analyze dcurves " + kStick + " --delay 0.05 --x P --y D --out " + path);
  ASSERT_EQ(d.exit_code, 0) << d.err;
  const testing::Csv c = readCsv(path);
  std::remove(path.c_str());
  ASSERT_EQ(c.header,
            (std::vector<std::string>{"branch", "zero_frequency", "omega_rad_s", "P", "D"}));
  std::size_t tip = 0;
  double tip_p = -1e300;
  for (std::size_t i = 0; i < c.rows.size(); ++i) {
    if (c.rows[i][1] == "1") {
      // omega = 0: Delta(0) = 0 is P = m g (paper 001 eq. 3.5 at lambda = 0).
      EXPECT_NEAR(c.number(i, "P"), kStickM * kG, 1e-12);
      continue;
    }
    const double p = c.number(i, "P"), dd = c.number(i, "D");
    if (dd > 0.0 && dd < 0.2 && p < 1.75 && p > tip_p) {  // within the chart of paper 001 Fig. 3
      tip_p = p;
      tip = i;
    }
  }
  ASSERT_GT(tip_p, kStickM * kG);
  const double omega = c.number(tip, "omega_rad_s");
  const auto r =
      runBalancelab("analyze roots " + kStick + " --delay 0.05 --json --gains P=" + c.rows[tip][3] +
                    ",D=" + c.rows[tip][4]);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const auto& first = j["roots"][0];
  EXPECT_NEAR(first["re"].get<double>(), 0.0, 1e-9);
  EXPECT_NEAR(std::abs(first["im"].get<double>()), omega, 1e-6 * omega);
}

// The chart's CSV against the omega = 0 line: no gain set with P < m g is stable (Delta(0) < 0
// with Delta(+inf) > 0 gives a real root > 0), the count there is odd; the stable points in
// the CSV are those the JSON summary counts; the picture is a small PNG.
TEST(AnalyzeCli, ChartCsvJsonAndPictureAgree) {
  const std::string csv = tempPath("chart.csv"), png = tempPath("chart.png");
  const auto r = runBalancelab("analyze chart " + kStick +
                               " --delay 0.05 --x P:0.75:1.75:21 --y D:0:0.2:11 --out " + csv +
                               " --png " + png + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["points"], 231);
  const testing::Csv c = readCsv(csv);
  ASSERT_EQ(c.rows.size(), 231u);
  int stable = 0;
  for (std::size_t i = 0; i < c.rows.size(); ++i) {
    const double p = c.number(i, "P");
    const int unstable = static_cast<int>(c.number(i, "unstable"));
    const bool is_stable = c.rows[i][c.column("stable")] == "1";
    stable += is_stable;
    EXPECT_EQ(is_stable, unstable == 0 && c.number(i, "abscissa") < 0.0) << "row " << i;
    if (p < kStickM * kG) {
      EXPECT_EQ(unstable % 2, 1) << "P = " << p;
    }
  }
  EXPECT_GT(stable, 0);
  EXPECT_EQ(j["stable_points"], stable);
  const std::string bytes = testing::readFile(png);
  ASSERT_GT(bytes.size(), 8u);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
  EXPECT_LT(bytes.size(), 200'000u);
  std::remove(csv.c_str());
  std::remove(png.c_str());
}

// The figure options: --png, --svg and --pdf each write their format (any together), and
// the JSON names the files.
TEST(AnalyzeCli, ChartAndSweepPicturesInEachFormat) {
  const std::string png = tempPath("c.png"), svg = tempPath("c.svg"), pdf = tempPath("c.pdf");
  const auto r = runBalancelab("analyze chart " + kStick +
                               " --delay 0.05 --x P:0.75:1.75:11 --y D:0:0.2:6 --png " + png +
                               " --svg " + svg + " --pdf " + pdf + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["png"], png);
  EXPECT_EQ(j["svg"], svg);
  EXPECT_EQ(j["pdf"], pdf);
  EXPECT_EQ(testing::readFile(png).substr(1, 3), "PNG");
  EXPECT_NE(testing::readFile(svg).find("<svg"), std::string::npos);
  EXPECT_EQ(testing::readFile(pdf).substr(0, 5), "%PDF-");
  const std::string sweep_pdf = tempPath("s.pdf");
  const auto s = runBalancelab(
      "analyze sweep --plant reaction-wheel --sampling 0.04 --delay 0.04 --x pphi:79.3:150:3 --y "
      "dphi:0:12.96:3 --fixed dpsi=0.2 --duration 2 --pdf " +
      sweep_pdf);
  ASSERT_EQ(s.exit_code, 0) << s.err;
  EXPECT_NE(s.out.find("picture: " + sweep_pdf), std::string::npos) << s.out;
  EXPECT_EQ(testing::readFile(sweep_pdf).substr(0, 5), "%PDF-");
  for (const auto& f : {png, svg, pdf, sweep_pdf}) std::remove(f.c_str());
}

// A file whose extension is not its option's format fails at once, naming the option.
TEST(AnalyzeCli, APictureWithTheWrongExtensionIsRefused) {
  const std::string wrong = tempPath("c.png");
  expectUsageError(runBalancelab("analyze chart " + kStick +
                                 " --delay 0.05 --x P:0.75:1.75:5 --y D:0:0.2:5 --svg " + wrong),
                   "--svg");
  expectUsageError(runBalancelab("analyze chart " + kStick +
                                 " --delay 0.05 --x P:0.75:1.75:5 --y D:0:0.2:5 --png c.jpg"),
                   "--png");
  expectUsageError(
      runBalancelab("analyze sweep --plant reaction-wheel --sampling 0.04 --delay 0.04 --x "
                    "pphi:79.3:150:3 --y dphi:0:12.96:3 --fixed dpsi=0.2 --pdf s.svg"),
      "--pdf");
  EXPECT_FALSE(std::ifstream(wrong).good());
  expectUsageError(runBalancelab("analyze chart " + kStick +
                                 " --delay 0.05 --x P:0.75:1.75:5 --y D:0:0.2:5 --png "
                                 "/nonexistent-dir/c.png"),
                   "--png");
}

// Paper 001 eq. 5.1: tau_crit = sqrt(l / (3 g)) for the discrete delay; with the gamma kernel
// n = 2 our derivation from eq. 3.4 gives sqrt(2 l / (9 g)) (tests/sim/analysis/
// critical_delay_test.cpp derives it; the paper's eq. 5.2 says sqrt(2 l / (3 g))).
TEST(AnalyzeCli, CriticalDelayOfTheStickIsTheClosedForm) {
  for (const auto& [option, l, expected] :
       {std::tuple{std::string(""), kStickL, std::sqrt(kStickL / (3 * kG))},
        std::tuple{std::string(" --param l=0.5"), 0.5, std::sqrt(0.5 / (3 * kG))},
        std::tuple{std::string(" --kernel gamma:2"), kStickL, std::sqrt(2 * kStickL / (9 * kG))}}) {
    const auto r = runBalancelab("analyze critical-delay " + kStick + option + " --json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["verdict"], "critical delay") << option;
    EXPECT_NEAR(j["tau_crit"].get<double>(), expected, 1e-6 * expected) << option << " l = " << l;
    EXPECT_EQ(j["below"]["unstable_argument_principle"], 0) << option;
  }
}

// Paper 003 sec. 3: the experimental point (tau = T = 0.04 s, pphi = 79.3, dphi = 12.96,
// dpsi = 0.2) is stable under digital control (the map itself is tested against eq. 18 in
// tests/sim/analysis/sampled_map_test.cpp).
TEST(AnalyzeCli, ExperimentalPointOfPaper003IsStable) {
  const auto r = runBalancelab(
      "analyze roots --plant reaction-wheel --sampling 0.04 --delay 0.04 --gains "
      "pphi=79.3,dphi=12.96,dpsi=0.2 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const double radius = j["spectral_radius"].get<double>();
  ::testing::Test::RecordProperty("spectral_radius", std::to_string(radius));
  EXPECT_TRUE(j["stable"].get<bool>());
  EXPECT_EQ(j["multipliers_outside_unit_circle"], 0);
  EXPECT_LT(radius, 1.0);
  EXPECT_DOUBLE_EQ(
      std::hypot(j["multipliers"][0]["re"].get<double>(), j["multipliers"][0]["im"].get<double>()),
      radius);
}

// The sweep at the experimental point (with the quantization and saturation of paper 003
// sec. 4) survives, and its linear spectral radius equals the one `roots` prints.
TEST(AnalyzeCli, SweepClassifiesEveryPoint) {
  const std::string csv = tempPath("sweep.csv");
  const auto r = runBalancelab(
      "analyze sweep --plant reaction-wheel --sampling 0.04 --delay 0.04 --x pphi:79.3:150:3 --y "
      "dphi:0:12.96:3 "
      "--fixed dpsi=0.2 --quantum 0.000537 --saturation 0.0537 --duration 20 --out " +
      csv + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["points"], 9);
  EXPECT_EQ(j["rest"].get<int>() + j["bounded"].get<int>() + j["transient"].get<int>() +
                j["falls"].get<int>(),
            9);
  const testing::Csv c = readCsv(csv);
  std::remove(csv.c_str());
  ASSERT_EQ(c.rows.size(), 9u);
  for (const auto& row : c.rows) {
    const std::string& k = row[c.column("class")];
    EXPECT_TRUE(k == "rest" || k == "bounded" || k == "transient" || k == "falls") << k;
  }
  // pphi = 79.3 with dphi = 12.96 is the last row of the first column.
  std::size_t at = c.rows.size();
  for (std::size_t i = 0; i < c.rows.size(); ++i) {
    if (c.number(i, "pphi") == 79.3 && c.number(i, "dphi") == 12.96) at = i;
  }
  ASSERT_LT(at, c.rows.size());
  const std::string k = c.rows[at][c.column("class")];
  EXPECT_TRUE(k == "rest" || k == "bounded") << k;
  const auto roots = runBalancelab(
      "analyze roots --plant reaction-wheel --sampling 0.04 --delay 0.04 --gains "
      "pphi=79.3,dphi=12.96,dpsi=0.2 --json");
  ASSERT_EQ(roots.exit_code, 0) << roots.err;
  EXPECT_NEAR(c.number(at, "linear_radius"),
              nlohmann::json::parse(roots.out)["spectral_radius"].get<double>(), 1e-12);
}

// `simulate` integrates the nonlinear plant (RK4, 1 kHz) at an amplitude where sin phi = phi to
// 1e-12; after the faster modes have died out, phi grows or decays at the rate of the rightmost
// (real, simple) root. The simulator holds the input constant over each 1 ms step, which
// delays it by dt/2 on average: the rate is that of the root at tau + dt/2 (checked to 1e-3;
// at tau itself it differs by about 1 %, well outside the tolerance).
TEST(AnalyzeCli, SimulatedTrajectoryFollowsTheRightmostRoot) {
  constexpr double kTau = 0.05, kDt = 0.001;
  for (const char* gains : {"P=0.9,D=0.1", "P=1.02,D=0.1"}) {
    const std::string series = tempPath("series.csv");
    const auto s =
        runBalancelab("simulate " + kStick + " --delay 0.05 --gains " + std::string(gains) +
                      " --init phi=1e-6 --duration 5 --out " + series);
    ASSERT_EQ(s.exit_code, 0) << s.err;
    const testing::Csv c = readCsv(series);
    std::remove(series.c_str());
    ASSERT_GE(c.rows.size(), 4901u);
    const std::size_t i1 = 2000, i2 = 4900;  // t = 2 s and 4.9 s
    const double rate = std::log(std::abs(c.number(i2, "phi") / c.number(i1, "phi"))) /
                        (c.number(i2, "t") - c.number(i1, "t"));
    const auto rightmost = [&](double tau) {
      char d[32];
      std::snprintf(d, sizeof d, "%.17g", tau);
      const auto r =
          runBalancelab("analyze roots " + kStick + " --delay " + d + " --json --gains " + gains);
      EXPECT_EQ(r.exit_code, 0) << r.err;
      const auto j = nlohmann::json::parse(r.out);
      EXPECT_EQ(j["roots"][0]["im"].get<double>(), 0.0);
      return j["roots"][0]["re"].get<double>();
    };
    const double expected = rightmost(kTau + kDt / 2);
    EXPECT_NEAR(rate, expected, 1e-3 * std::abs(expected)) << gains;
    EXPECT_GT(std::abs(rate - rightmost(kTau)), 3e-3 * std::abs(expected)) << gains;
  }
}

// The table as a user gets it, for a few rows (the whole table takes about 10 minutes under
// the sanitizers; tests/sim/analysis/stabilizability_test.cpp asserts every row in detail):
// the documented fields, the closed-form critical delays (paper 001 eq. 5.1; n = 2 derived;
// 1.4.2), the verdicts of the mechanics.
TEST(AnalyzeCli, StabilizabilityTable) {
  const auto r = runBalancelab(
      "analyze stabilizability --quick --only 1.1.1,1.1.2,1.2.1,1.4.2,2.3.1,stick --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.size(), 7u);
  int stabilizable = 0;
  for (const auto& row : j) {
    for (const char* k :
         {"model", "delay", "gains", "type", "stabilizable", "verdict", "method", "detail",
          "controllability_rank", "state_size", "paper", "agrees_with_paper"}) {
      EXPECT_TRUE(row.contains(k)) << k << " in " << row.dump();
    }
    stabilizable += row["stabilizable"].get<bool>();
    const std::string model = row["model"];
    const std::string delay = row["delay"];
    if (model == "stick" && delay == "discrete") {
      EXPECT_NEAR(row["tau_crit"].get<double>(), std::sqrt(kStickL / (3 * kG)), 1e-7);
    }
    if (model == "stick" && delay == "gamma:2") {
      EXPECT_NEAR(row["tau_crit"].get<double>(), std::sqrt(2 * kStickL / (9 * kG)), 1e-7);
    }
    if (model == "1.4.2") {
      EXPECT_NEAR(row["tau_crit"].get<double>(), std::pow(24 * (2.0 / 3.0) / (kG * kG), 0.25),
                  1e-6);
    }
    if (model == "1.1.2") {
      EXPECT_EQ(row["tau_crit"], "inf");
    }
    // The papers' claims (app/paper_claims.cpp) beside each row: ours differ from paper 000's
    // 0.32 s for 1.4.2 and from paper 001's eq. 5.2 for the gamma kernel, as derived in
    // tests/sim/analysis/critical_delay_test.cpp; the other rows agree.
    EXPECT_FALSE(row["paper"].get<std::string>().empty()) << model << " " << delay;
    const bool differs = model == "1.4.2" || (model == "stick" && delay == "gamma:2");
    EXPECT_EQ(row["agrees_with_paper"].get<bool>(), !differs) << model << " " << delay;
  }
  // 1.1.1, 1.1.2, 1.4.2 and the two sticks; not 1.2.1 (Gauss-Lucas), 2.3.1 (Routh).
  EXPECT_EQ(stabilizable, 5);
  expectUsageError(runBalancelab("analyze stabilizability --only 3.1.1"), "--only");
}

TEST(AnalyzeCli, RejectsAGainTheModelLacks) {
  expectUsageError(runBalancelab("analyze roots --model 1.4.2 --delay 0.08 --gains Pphi=1"),
                   "--gains");
  expectUsageError(
      runBalancelab("analyze chart " + kStick + " --delay 0.05 --x Q:1:2:10 --y D:0:0.2:10"),
      "--x");
}

TEST(AnalyzeCli, RejectsAnEmptyRange) {
  expectUsageError(
      runBalancelab("analyze chart " + kStick + " --delay 0.05 --x P:1:1:10 --y D:0:0.2:10"),
      "--x");
  expectUsageError(
      runBalancelab("analyze chart " + kStick + " --delay 0.05 --x P:1:2:10 --y D:0.2:0:10"),
      "--y");
  expectUsageError(
      runBalancelab("analyze chart " + kStick + " --delay 0.05 --x P:1:2:0 --y D:0:0.2:10"), "--x");
}

TEST(AnalyzeCli, RejectsAGridTooLarge) {
  expectUsageError(
      runBalancelab("analyze chart " + kStick + " --delay 0.05 --x P:1:2:3000 --y D:0:0.2:3000"),
      "grid too large");
  expectUsageError(
      runBalancelab(
          "analyze sweep --plant reaction-wheel --sampling 0.04 --delay 0.04 --x pphi:0:150:3000 "
          "--y dphi:0:25:3000 --fixed dpsi=0.2"),
      "grid too large");
}

// Models 2.1.2 and 2.2.2 of paper 000 (the ideal schemes, --servo ideal): the delay reaches
// the highest derivative. Advanced, or
// neutral with the chain of roots at Re >= 0: no finite set of rightmost roots exists, and
// asking for them is an error that says why.
TEST(AnalyzeCli, RejectsRootsOfNeutralAndAdvancedLoops) {
  const auto neutral = runBalancelab(
      "analyze roots --model 2.2.2 --servo ideal --delay 0.1 --gains Px=1,Dx=1,Pphi=1,Dphi=1");
  expectUsageError(neutral, "neutral");
  EXPECT_NE(neutral.err.find("Dphi"), std::string::npos) << neutral.err;
  expectUsageError(
      runBalancelab("analyze roots --model 2.1.2 --servo ideal --delay 0.1 --gains Pphi=1,Dphi=1"),
      "advanced");
  // A smaller Dphi moves the chain left of the axis (|r_n / q_n| < 1): strongly stable
  // neutral, analysed, with the chain's asymptote in the output.
  const auto strongly = runBalancelab(
      "analyze roots --model 2.2.2 --servo ideal --delay 0.1 --gains Px=1,Dx=1,Pphi=1,Dphi=0.3 "
      "--json");
  ASSERT_EQ(strongly.exit_code, 0) << strongly.err;
  const auto sj = nlohmann::json::parse(strongly.out);
  EXPECT_EQ(sj["type"], "neutral");
  EXPECT_LT(sj["essential_spectrum_re"].get<double>(), 0.0);
  // Without the gain on the highest derivative the same model is retarded and analysed.
  const auto retarded = runBalancelab(
      "analyze roots --model 2.2.2 --servo ideal --delay 0.1 --gains Px=1,Dx=1,Pphi=1 --json");
  ASSERT_EQ(retarded.exit_code, 0) << retarded.err;
  EXPECT_EQ(nlohmann::json::parse(retarded.out)["type"], "retarded");
}

// By default the analysis includes the hand servo of simulate (sim/servo.h) and says so: the
// servo's states make every kinematic loop retarded (2.1.2 with the gains that make the ideal
// loop advanced), and the ball's roots under angle control are those of the characteristic
// function with the servo.
TEST(AnalyzeCli, KinematicAnalysisIncludesTheServoAndSaysSo) {
  const auto cart =
      runBalancelab("analyze roots --model 2.1.2 --delay 0.1 --gains Pphi=1,Dphi=1 --json");
  ASSERT_EQ(cart.exit_code, 0) << cart.err;
  const auto cj = nlohmann::json::parse(cart.out);
  EXPECT_EQ(cj["servo"], "hand");
  EXPECT_EQ(cj["type"], "retarded");
  const auto text =
      runBalancelab("analyze roots --model 1.1.2 --delay 0.1 --gains Px=0.09,Dx=0.16");
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("actuator: the hand servo, wn = 100 rad/s"), std::string::npos)
      << text.out;
  const auto ideal = runBalancelab(
      "analyze roots --model 1.1.2 --servo ideal --delay 0.1 --gains Px=0.09,Dx=0.16 --json");
  ASSERT_EQ(ideal.exit_code, 0) << ideal.err;
  EXPECT_EQ(nlohmann::json::parse(ideal.out)["servo"], "ideal");
  // Torque control has no servo: no key.
  const auto torque = runBalancelab(
      "analyze roots --model 1.4.2 --delay 0.08 --gains Px=-12.1845,Dx=-3.86346,Ppsi=16.3059,"
      "Dpsi=4.41983 --json");
  ASSERT_EQ(torque.exit_code, 0) << torque.err;
  EXPECT_FALSE(nlohmann::json::parse(torque.out).contains("servo"));
  expectUsageError(
      runBalancelab("analyze roots --model 1.1.2 --servo fast --delay 0.1 --gains Px=1"),
      "--servo");
}

TEST(AnalyzeCli, EverySubcommandHasHelp) {
  for (const char* sub :
       {"roots", "chart", "dcurves", "critical-delay", "stabilizability", "sweep", "design"}) {
    const auto r = runBalancelab(std::string("analyze ") + sub + " --help");
    EXPECT_EQ(r.exit_code, 0) << sub;
    EXPECT_NE(r.out.find("--json"), std::string::npos) << sub;
  }
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance
