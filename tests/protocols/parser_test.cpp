// Protocol validation: each class of error is reported with the line and column of what
// is wrong, all errors at once; and what a valid file means (defaults, block defaults and
// condition overrides merged as protocols/protocol_parser.h says).

#include "protocols/protocol_parser.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace balance::protocols {
namespace {
namespace BALANCE_UNITY_ID {

// A valid protocol; tests append to it or replace lines. Line numbers are 1-based.
const std::string kHead =
    "[study]\n"                                                                       // 1
    "name = \"t\"\n"                                                                  // 2
    "version = \"1\"\n"                                                               // 3
    "\n"                                                                              // 4
    "[defaults]\n"                                                                    // 5
    "plant = \"ball-beam\"\n"                                                         // 6
    "actuation = \"torque\"\n"                                                        // 7
    "duration = 5.0\n"                                                                // 8
    "model.gains = { Px = -9.999, Ppsi = 5.59147, Dx = -1.93263, Dpsi = 2.39331 }\n"  // 9
    "model.reaction_delay = 0.1\n"                                                    // 10
    "\n"                                                                              // 11
    "[[blocks]]\n"                                                                    // 12
    "name = \"main\"\n"                                                               // 13
    "[[blocks.conditions]]\n"                                                         // 14
    "name = \"a\"\n";  // 15, the next line is 16

std::vector<Diagnostic> diagnose(const std::string& text) {
  return parseProtocol(text, "p.toml").diagnostics;
}

std::string dump(const std::vector<Diagnostic>& ds) {
  std::string s;
  for (const auto& d : ds) s += formatDiagnostic("p.toml", d) + "\n";
  return s;
}

// Exactly one error, at line:column, containing `text`.
void expectOnly(const std::string& protocol, int line, int column, const std::string& text) {
  const auto ds = diagnose(protocol);
  ASSERT_EQ(ds.size(), 1u) << dump(ds);
  EXPECT_EQ(ds[0].pos.line, line) << dump(ds);
  EXPECT_EQ(ds[0].pos.column, column) << dump(ds);
  EXPECT_NE(ds[0].message.find(text), std::string::npos) << dump(ds);
}

TEST(ProtocolParser, TheBaseProtocolIsValid) {
  const auto r = parseProtocol(kHead, "p.toml");
  ASSERT_TRUE(r.protocol.has_value()) << dump(r.diagnostics);
  const Protocol& p = *r.protocol;
  EXPECT_EQ(p.study.name, "t");
  ASSERT_EQ(p.blocks.size(), 1u);
  ASSERT_EQ(p.blocks[0].conditions.size(), 1u);
  const TrialSpec& s = p.blocks[0].conditions[0].spec;
  EXPECT_EQ(s.config.plant, sim::PlantKind::BallBeam);
  EXPECT_EQ(s.config.actuation, sim::Actuation::Effort);
  EXPECT_DOUBLE_EQ(s.config.duration, 5.0);
  EXPECT_TRUE(s.model_declared);
  EXPECT_EQ(s.config.gains.size(), 4u);
}

TEST(ProtocolParser, SyntaxErrorWithPosition) {
  const auto ds = diagnose("[study]\nname = \n");
  ASSERT_EQ(ds.size(), 1u) << dump(ds);
  EXPECT_EQ(ds[0].pos.line, 2);
  EXPECT_EQ(ds[0].pos.column, 8);
  EXPECT_NE(ds[0].message.find("TOML syntax"), std::string::npos);
}

TEST(ProtocolParser, UnknownKeyAtTheKeyWithASuggestion) {
  expectOnly(kHead + "visual_dealy = 0.1\n", 16, 1, "unknown key 'visual_dealy'");
  expectOnly(kHead + "visual_dealy = 0.1\n", 16, 1, "did you mean 'visual_delay'?");
  // Inside a group, and at the top level of a block.
  expectOnly(kHead + "input = { gian = 2.0 }\n", 16, 11, "did you mean 'gain'?");
  expectOnly(kHead + "[blocks.staircas]\n", 16, 9, "unknown key 'staircas'");
}

TEST(ProtocolParser, WrongTypeAtTheValue) {
  expectOnly(kHead + "duration = \"5\"\n", 16, 12, "duration must be a number (s), not a string");
  expectOnly(kHead + "plant = 3\n", 16, 9, "plant must be a string");
  expectOnly(kHead + "params = 2.0\n", 16, 10, "params must be a table");
  expectOnly(kHead + "params = { l1 = \"long\" }\n", 16, 17, "params.l1 must be a number");
}

TEST(ProtocolParser, OutOfRangeAtTheValue) {
  expectOnly(kHead + "visual_delay = -0.1\n", 16, 16,
             "visual_delay = -0.1 is out of range: it must be in [0, 10] s");
  expectOnly(kHead + "input.dead_zone = 1.0\n", 16, 19, "must be in [0, 1)");
  expectOnly(kHead + "success = { mode = \"hold\", hold = 0, within = { x = 0.05 } }\n", 16, 35,
             "success.hold = 0 is out of range");
  // A plant parameter the plant itself refuses.
  expectOnly(kHead + "params = { m1 = -2.0 }\n", 16, 17, "m1");
}

// The model subject's coloured noise and output lag (sim/subject_model.h), in [defaults.model]
// and per condition; noise_period is not checked against dt when the noise is coloured.
TEST(ProtocolParser, ModelNoiseTauAndOutputLag) {
  const auto r = parseProtocol(kHead.substr(0, kHead.find("\n[[blocks]]")) +
                                   "model.noise = 0.02\nmodel.noise_tau = 0.1\n"
                                   "model.noise_period = 0.0123\nmodel.output_lag = 0.05\n"
                                   "\n[[blocks]]\nname = \"main\"\n"
                                   "[[blocks.conditions]]\nname = \"a\"\n"
                                   "[[blocks.conditions]]\nname = \"b\"\n"
                                   "model = { noise_tau = 0.3, output_lag = 0 }\n",
                               "p.toml");
  ASSERT_TRUE(r.protocol.has_value()) << dump(r.diagnostics);
  const auto& cs = r.protocol->blocks[0].conditions;
  ASSERT_EQ(cs.size(), 2u);
  EXPECT_DOUBLE_EQ(cs[0].spec.config.noise_tau, 0.1);
  EXPECT_DOUBLE_EQ(cs[0].spec.config.output_lag, 0.05);
  EXPECT_DOUBLE_EQ(cs[1].spec.config.noise_tau, 0.3);
  EXPECT_DOUBLE_EQ(cs[1].spec.config.output_lag, 0.0);
  EXPECT_DOUBLE_EQ(cs[1].spec.config.motor_noise, 0.02);
  // Out of range and wrong type, at the value.
  expectOnly(kHead + "model.noise_tau = -0.1\n", 16, 19,
             "model.noise_tau = -0.1 is out of range: it must be in [0, 100] s");
  expectOnly(kHead + "model = { output_lag = 20 }\n", 16, 24,
             "model.output_lag = 20 is out of range: it must be in [0, 10] s");
  expectOnly(kHead + "model.output_lag = \"fast\"\n", 16, 20,
             "model.output_lag must be a number (s)");
}

TEST(ProtocolParser, GainThePlantLacksUnderTheConditionsActuation) {
  // Under angle control the see-saw angle is driven: it has no gains (paper 000 eq. 23).
  expectOnly(kHead + "actuation = \"angle\"\nmodel.gains = { Px = 0.09, Dx = 0.16, Dpsi = 1.0 }\n",
             17, 39, "'Dpsi' is not a gain of ball-beam under angle control; accepted: Px, Dx");
  // The stick has no see-saw: Ppsi names nothing there.
  expectOnly(
      kHead +
          "plant = \"stick-cart\"\nactuation = \"force\"\nmodel.gains = { P = 1.2, Ppsi = 1.0 }\n",
      18, 26, "'Ppsi' is not a gain of stick-cart under force control");
}

TEST(ProtocolParser, AnErrorCausedByTheDefaultsNamesTheCondition) {
  // Torque gains from [defaults], angle control from the condition: reported at the gain in
  // [defaults] (line 9), once per gain, naming the condition it breaks.
  const auto ds = diagnose(kHead + "actuation = \"angle\"\n");
  ASSERT_EQ(ds.size(), 2u) << dump(ds);
  EXPECT_EQ(ds[0].pos.line, 9);
  EXPECT_EQ(ds[0].pos.column, 30);  // Ppsi
  EXPECT_EQ(ds[1].pos.column, 61);  // Dpsi
  EXPECT_NE(ds[0].message.find("in block 'main', condition 'a'"), std::string::npos) << dump(ds);
}

TEST(ProtocolParser, UnknownNamesOfTheModel) {
  expectOnly(kHead + "initial = { z = 0.1 }\n", 16, 13,
             "'z' is not a state variable of ball-beam; accepted: x, psi, x_dot, psi_dot");
  expectOnly(kHead + "params = { l3 = 1.0 }\n", 16, 12, "'l3' is not a parameter of ball-beam");
  expectOnly(kHead + "actuation = \"force\"\n", 16, 13,
             "actuation 'force' is not a scheme of ball-beam");
  expectOnly(kHead + "model.thresholds = { phi = 0.01 }\n", 16, 22,
             "'phi' is not a state variable");
}

TEST(ProtocolParser, StaircaseOnAParameterThatDoesNotExist) {
  const std::string stair =
      "[blocks.staircase]\n"        // 16
      "parameter = \"params.q\"\n"  // 17
      "start = 0.1\nsteps = [0.02]\nrule = \"1-up/1-down\"\nharder = \"increase\"\n"
      "min = 0.0\nmax = 0.4\nstop_reversals = 6\nestimate_last = 4\n";
  expectOnly(kHead + stair, 17, 13,
             "parameter 'params.q' does not exist: ball-beam has no parameter 'q'");
  std::string bad_key = stair;
  bad_key.replace(bad_key.find("params.q"), 8, "visual_dely");
  expectOnly(kHead + bad_key, 17, 13, "parameter 'visual_dely' does not exist");
  std::string text_key = stair;
  text_key.replace(text_key.find("params.q"), 8, "plant");
  expectOnly(kHead + text_key, 17, 13, "does not exist as a number");
  std::string gain = stair;
  gain.replace(gain.find("params.q"), 8, "model.gains.Pphi");
  expectOnly(kHead + gain, 17, 13, "'Pphi' is not a gain of ball-beam under torque control");
}

TEST(ProtocolParser, StaircaseBoundsAndRule) {
  const std::string head = kHead + "[blocks.staircase]\nparameter = \"visual_delay\"\n";  // 16, 17
  const std::string rest =
      "steps = [0.02]\nharder = \"increase\"\nstop_reversals = 6\nestimate_last = 4\n";
  // line 18 onwards
  expectOnly(head + "start = 0.1\nmin = 0.0\nmax = 0.4\nrule = \"1-up/1-dwn\"\n" + rest, 21, 8,
             "not of the form");
  expectOnly(head + "start = 0.5\nmin = 0.0\nmax = 0.4\nrule = \"1-up/1-down\"\n" + rest, 18, 9,
             "start must lie within [min, max]");
  expectOnly(head + "start = 0.1\nmin = 0.0\nmax = 20.0\nrule = \"1-up/1-down\"\n" + rest, 20, 7,
             "gives a trial that cannot run");
  expectOnly(head +
                 "start = 0.1\nmin = 0.0\nmax = 0.4\nrule = \"1-up/1-down\"\nsteps = [0.02, -1]\n"
                 "harder = \"increase\"\nstop_reversals = 6\nestimate_last = 4\n",
             22, 16, "a step size must be a number > 0");
  expectOnly(head +
                 "start = 0.1\nmin = 0.0\nmax = 0.4\nrule = \"1-up/1-down\"\nsteps = [0.02]\n"
                 "harder = \"increase\"\nestimate_last = 4\n",
             16, 1, "needs a stop rule");
}

TEST(ProtocolParser, MissingRequiredKeys) {
  expectOnly(
      "[study]\nname = \"t\"\n[defaults]\nplant = \"stick-cart\"\nactuation = "
      "\"force\"\n[[blocks]]\n",
      1, 1, "[study] needs version");
  expectOnly("[study]\nname = \"t\"\nversion = \"1\"\n", 1, 1, "missing [[blocks]]");
  expectOnly("[study]\nname = \"t\"\nversion = \"1\"\n[[blocks]]\nname = \"b\"\n", 4, 1,
             "no plant for condition 'b' of block 'b'");
  expectOnly(
      "[study]\nname = \"t\"\nversion = 1\n[defaults]\nplant = \"reaction-wheel\"\n[[blocks]]\n", 3,
      11, "version must be a string");
}

TEST(ProtocolParser, BlockKeys) {
  const std::string b = kHead.substr(0, kHead.find("[[blocks.conditions]]"));  // ends at line 13
  expectOnly(b + "order = \"random\"\n", 14, 9,
             "order = 'random' is not accepted; accepted: fixed, shuffled, latin_square");
  expectOnly(b + "repetitions = 0\n", 14, 15, "repetitions = 0 is out of range");
  expectOnly(b + "repetitions = 1.5\n", 14, 15, "repetitions must be an integer");
  expectOnly(b + "practice = \"yes\"\n", 14, 12, "practice must be true or false");
  expectOnly(b + "break = -1\n", 14, 9, "break = ");
  expectOnly(kHead + "[[blocks.conditions]]\nname = \"a\"\n", 16, 1,
             "condition name 'a' is used twice");
}

TEST(ProtocolParser, SuccessCriterionIsChecked) {
  expectOnly(kHead + "success.mode = \"hold\"\nsuccess.hold = 2.0\n", 16, 16,
             "needs success.within");
  expectOnly(kHead + "success = { mode = \"hold\", hold = 6.0, within = { x = 0.05 } }\n", 16, 35,
             "longer than the trial");
  expectOnly(kHead + "success = { within = { x = 0.05 } }\n", 16, 22,
             "only used with mode = 'hold'");
}

TEST(ProtocolParser, PeriodsMustBeWholePhysicsSteps) {
  expectOnly(kHead + "actuator.sampling_period = 0.0015\n", 16, 28,
             "not a multiple of dt = 0.001 s");
}

TEST(ProtocolParser, ReportsAllErrorsAtOnceInFileOrder) {
  const std::string text = kHead +
                           "visual_delay = -1\n"      // 16: out of range
                           "colour = \"red\"\n"       // 17: unknown key
                           "initial = { q = 1 }\n"    // 18: unknown state
                           "[[blocks]]\n"             // 19
                           "name = \"second\"\n"      // 20
                           "order = \"sideways\"\n";  // 21: bad order
  const auto ds = diagnose(text);
  ASSERT_EQ(ds.size(), 4u) << dump(ds);
  EXPECT_EQ(ds[0].pos.line, 16);
  EXPECT_EQ(ds[1].pos.line, 17);
  EXPECT_EQ(ds[2].pos.line, 18);
  EXPECT_EQ(ds[3].pos.line, 21);
  EXPECT_EQ(formatDiagnostic("p.toml", ds[1]).rfind("p.toml:17:1: unknown key 'colour'", 0), 0u)
      << dump(ds);
}

TEST(ProtocolParser, MergesDefaultsBlockDefaultsAndConditions) {
  const std::string text =
      "[study]\nname = \"m\"\nversion = \"2\"\n"
      "[defaults]\nplant = \"stick-cart\"\nactuation = \"force\"\n"
      "params = { l = 1.0, m = 0.2 }\n"
      "initial = { phi = 0.05 }\n"
      "success = { mode = \"hold\", hold = 2.0, within = { phi = 0.01 } }\n"
      "model = { gains = { P = 1.2, D = 0.2 }, reaction_delay = 0.08, noise = 0.01 }\n"
      "[[blocks]]\nname = \"b\"\n"
      "[blocks.defaults]\nvisual_delay = 0.05\nparams.l = 1.5\n"
      "[[blocks.conditions]]\nname = \"c1\"\n"
      "[[blocks.conditions]]\nname = \"c2\"\nparams = { m = 0.3 }\nmodel.gains = { P = 2.0 }\n"
      "success.mode = \"survive\"\nvisual_delay = 0.1\n";
  const auto r = parseProtocol(text, "m.toml");
  ASSERT_TRUE(r.protocol.has_value()) << dump(r.diagnostics);
  const auto& cs = r.protocol->blocks[0].conditions;
  ASSERT_EQ(cs.size(), 2u);
  const auto value = [](const sim::NamedValues& v, const std::string& n) {
    for (const auto& [k, x] : v) {
      if (k == n) return x;
    }
    return -999.0;
  };
  // c1: the block's defaults over the protocol's, entry by entry for params.
  const TrialSpec& a = cs[0].spec;
  EXPECT_DOUBLE_EQ(a.config.visual_delay, 0.05);
  EXPECT_DOUBLE_EQ(value(a.config.params, "l"), 1.5);
  EXPECT_DOUBLE_EQ(value(a.config.params, "m"), 0.2);
  EXPECT_EQ(a.success.mode, SuccessCriterion::Mode::Hold);
  EXPECT_EQ(a.config.gains.size(), 2u);
  EXPECT_DOUBLE_EQ(a.config.motor_noise, 0.01);
  // c2: params merged, gains replaced as a whole, success replaced (mode given).
  const TrialSpec& b = cs[1].spec;
  EXPECT_DOUBLE_EQ(value(b.config.params, "l"), 1.5);
  EXPECT_DOUBLE_EQ(value(b.config.params, "m"), 0.3);
  ASSERT_EQ(b.config.gains.size(), 1u);
  EXPECT_DOUBLE_EQ(value(b.config.gains, "P"), 2.0);
  EXPECT_DOUBLE_EQ(b.config.reaction_delay, 0.08);
  EXPECT_EQ(b.success.mode, SuccessCriterion::Mode::Survive);
  EXPECT_TRUE(b.success.within.empty());
  EXPECT_DOUBLE_EQ(b.config.visual_delay, 0.1);
  // The record of what the condition wrote includes its block's defaults.
  EXPECT_NE(cs[1].overrides_json.find("\"visual_delay\":0.1"), std::string::npos)
      << cs[1].overrides_json;
  EXPECT_NE(cs[0].overrides_json.find("\"visual_delay\":0.05"), std::string::npos)
      << cs[0].overrides_json;
}

TEST(ProtocolParser, ABlockWithoutConditionsRunsItsDefaults) {
  const auto r = parseProtocol(
      kHead.substr(0, kHead.find("[[blocks.conditions]]")) + "practice = true\n", "p.toml");
  ASSERT_TRUE(r.protocol.has_value()) << dump(r.diagnostics);
  ASSERT_EQ(r.protocol->blocks[0].conditions.size(), 1u);
  EXPECT_EQ(r.protocol->blocks[0].conditions[0].name, "main");
  EXPECT_TRUE(r.protocol->blocks[0].practice);
}

// Paper 000's model codes are accepted as a protocol key: "2.4.2" is the pendulum-cart on a
// see-saw under torque; a condition may switch the model by code.
TEST(ProtocolParser, ModelCodeSetsPlantAndActuation) {
  const std::string text =
      "[study]\nname = \"c\"\nversion = \"1\"\n"
      "[defaults]\nmodel_code = \"1.4.2\"\nduration = 2.0\n"
      "[[blocks]]\nname = \"b\"\n"
      "[[blocks.conditions]]\nname = \"ball\"\n"
      "[[blocks.conditions]]\nname = \"cart\"\nmodel_code = \"2.1.2\"\n";
  const auto r = parseProtocol(text, "c.toml");
  ASSERT_TRUE(r.protocol.has_value()) << dump(r.diagnostics);
  const auto& cs = r.protocol->blocks[0].conditions;
  ASSERT_EQ(cs.size(), 2u);
  EXPECT_EQ(cs[0].spec.config.plant, sim::PlantKind::BallBeam);
  EXPECT_EQ(cs[0].spec.config.actuation, sim::Actuation::Effort);
  EXPECT_EQ(cs[1].spec.config.plant, sim::PlantKind::PendulumCartBeam);
  EXPECT_EQ(cs[1].spec.config.actuation, sim::Actuation::Position);
}

TEST(ProtocolParser, ModelCodeErrors) {
  const std::string head = "[study]\nname = \"c\"\nversion = \"1\"\n[defaults]\n";  // 4 lines
  const std::string tail = "[[blocks]]\nname = \"b\"\n";
  expectOnly(head + "model_code = \"1.5.2\"\n" + tail, 5, 14, "1.5.2");
  // Both ways of naming the plant in one table: which one is meant?
  expectOnly(head + "model_code = \"1.4.2\"\nplant = \"stick-cart\"\n" + tail, 6, 9,
             "model_code already names the plant");
}

TEST(ProtocolParser, UnreadableFile) {
  const auto r = loadProtocolFile("/nonexistent/protocol.toml");
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].pos.line, 0);
  EXPECT_EQ(formatDiagnostic("/nonexistent/protocol.toml", r.diagnostics[0])
                .rfind("/nonexistent/protocol.toml: cannot read", 0),
            0u);
  EXPECT_THROW(loadProtocolOrThrow("/nonexistent/protocol.toml"), InputError);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::protocols
