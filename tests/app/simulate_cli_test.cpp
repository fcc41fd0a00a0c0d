// balancelab simulate, run as a user runs it.

#include <gtest/gtest.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "tests/app/run_command.h"

namespace balance {
namespace {
namespace BALANCE_UNITY_ID {

using testing::runBalancelab;

const std::string kBallTorqueNoDuration =
    "simulate --model 1.4.2 --delay 0.08 --gains Px=-12.1845,Dx=-3.86346,Ppsi=16.3059,Dpsi=4.41983 "
    "--init x=0.1";
const std::string kBallTorque = kBallTorqueNoDuration + " --duration 5";

TEST(SimulateCli, JsonHasTheDocumentedFields) {
  const auto r = runBalancelab(kBallTorque + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["outcome"], "survived");
  EXPECT_DOUBLE_EQ(j["survived_s"].get<double>(), 5.0);
  EXPECT_EQ(j["steps"], 5000);
  for (const char* k : {"x", "psi", "x_dot", "psi_dot"}) {
    EXPECT_TRUE(j["final_state"].contains(k)) << k;
    EXPECT_TRUE(j["max_abs"].contains(k)) << k;
  }
  EXPECT_DOUBLE_EQ(j["max_abs"]["x"].get<double>(), 0.1);
  EXPECT_EQ(j["state_hash"].get<std::string>().size(), 64u);
  EXPECT_EQ(j["gains"]["Ppsi"].get<double>(), 16.3059);
}

TEST(SimulateCli, SameSeedSameHash) {
  const std::string noisy = kBallTorque + " --noise 0.05 --json";
  const auto a = runBalancelab(noisy + " --seed 3");
  const auto b = runBalancelab(noisy + " --seed 3");
  const auto c = runBalancelab(noisy + " --seed 4");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const auto hash = [](const std::string& s) { return nlohmann::json::parse(s)["state_hash"]; };
  EXPECT_EQ(hash(a.out), hash(b.out));
  EXPECT_NE(hash(a.out), hash(c.out));
}

TEST(SimulateCli, ReportsAFall) {
  // The same gains at twice the delay are unstable (tests/sim/closed_loop_test.cpp).
  const auto r = runBalancelab(
      "simulate --model 1.4.2 --delay 0.16 --gains "
      "Px=-12.1845,Dx=-3.86346,Ppsi=16.3059,Dpsi=4.41983 "
      "--init x=0.1 --duration 60 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["outcome"], "fell");
  EXPECT_LT(j["survived_s"].get<double>(), 60.0);
  EXPECT_FALSE(j["reason"].get<std::string>().empty());
}

TEST(SimulateCli, WritesTheTimeSeries) {
  const std::string path =
      ::testing::TempDir() + "balancelab_series_" + std::to_string(::getpid()) + ".csv";
  const auto r = runBalancelab(kBallTorqueNoDuration + " --duration 0.01 --out " + path);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string csv = testing::readFile(path);
  std::remove(path.c_str());
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "t,input,mv_cmd,mv,x,psi,x_dot,psi_dot,perceived_x,perceived_psi,perceived_x_dot,"
            "perceived_psi_dot");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 11);  // header + 10 steps
}

struct BadInput {
  const char* args;
  const char* message;  // a fragment the one-line error must contain
};

class SimulateBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(SimulateBadInput, OneLineErrorNamingTheArgumentExit2) {
  const auto r = runBalancelab(GetParam().args);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(r.out.empty());
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(GetParam().message), std::string::npos) << r.err;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, SimulateBadInput,
    ::testing::Values(
        BadInput{"simulate --model 1.9.2 --delay 0.1", "--model: unknown model code '1.9.2'"},
        BadInput{"simulate --model 1.4.2 --delay 0.1 --gains Pphi=1",
                 "--gains: unknown gain 'Pphi' for this model; accepted: Px, Ppsi, Dx, Dpsi"},
        BadInput{"simulate --model 1.4.2 --delay -0.1 --gains Px=1", "--delay: must be >= 0 s"},
        BadInput{"simulate --model 1.4.2 --delay 0.1 --gains Px=nan",
                 "--gains: 'nan' is not a finite number"},
        BadInput{"simulate --model 1.4.2 --delay x --gains Px=1",
                 "--delay: 'x' is not a finite number"},
        BadInput{"simulate --model 1.4.2 --delay 0.1 --gains Px=1 --param m9=1",
                 "--param: unknown parameter 'm9' for plant ball-beam; accepted: m1, l1, m2"},
        BadInput{"simulate --plant bicycle",
                 "--plant: unknown plant 'bicycle'; accepted: ball-beam"},
        BadInput{"simulate --plant stick-cart --actuation torque --gains P=1",
                 "--actuation: unknown actuation 'torque' for this plant; accepted: position, "
                 "velocity, acceleration, force"},
        BadInput{"simulate --model 1.4.1 --delay 0.1", "model 1.4.1 has no feedback delay"},
        BadInput{"simulate --plant stick-cart --gains P=1",
                 "--actuation: required for stick-cart; accepted: position, velocity, "
                 "acceleration, force"},
        BadInput{"simulate --plant stick-cart --actuation force --delay 0.1 --kernel gamma:0 "
                 "--gains P=1",
                 "--kernel: unknown kernel 'gamma:0'"},
        BadInput{"simulate --plant stick-cart --actuation force --delay 0.1 --gains P=1 --sampling "
                 "0.0025",
                 "sampling period = 0.002500 s is not a whole number of physics steps"},
        BadInput{
            "simulate --plant stick-cart --actuation force --delay 0.1 --gains P=1 --init theta=1",
            "--init: unknown state variable 'theta' for plant stick-cart; accepted: x, phi, x_dot, "
            "phi_dot"},
        BadInput{"simulate --model 1.1.2 --delay 0.1 --gains Px=0.09 --servo fast",
                 "--servo: unknown servo 'fast'; accepted: hand"},
        BadInput{"simulate --model 1.1.2 --delay 0.1 --gains Px=0.09 --servo-wn 5000",
                 "--servo-wn: servo wn = 5000 rad/s is too fast for the physics step dt = 0.001 s"},
        BadInput{"simulate --model 1.1.2 --delay 0.1 --gains Px=0.09 --noise-interpolation cubic",
                 "--noise-interpolation: 'cubic' is not linear or hold"}));

TEST(SimulateCli, HelpListsEveryPlantActuationParameterAndGain) {
  const auto r = runBalancelab("simulate --help");
  ASSERT_EQ(r.exit_code, 0);
  for (const char* s : {"ball-beam", "pendulum-cart-beam", "stick-cart", "reaction-wheel", "angle",
                        "torque", "force", "position", "m1=2 [kg]", "J_A=0.033 [kg m^2]",
                        "Ppsi [N m/rad]", "pphi [1/s^2]", "not its mean"}) {
    EXPECT_NE(r.out.find(s), std::string::npos) << s;
  }
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance
