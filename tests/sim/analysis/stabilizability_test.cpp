// sim/analysis/stabilizability: the verdict for each of paper 000's 16 models, the stick of
// paper 001 (discrete and gamma n = 2 delay) and the reaction wheel of paper 003 (analogue
// and digital), against what the mechanics give:
//   - without delay (x.y.1), Delta = P0 + c(gains) is a polynomial. Where the gains set every
//     coefficient below the leading one (1.1.1, 1.4.1, 2.4.1) any spectrum can be placed.
//     Ball under velocity/acceleration control (1.2.1: lambda^3 + g (Dx lambda + Px),
//     1.3.1: lambda^4 + ...): the gains reach only the two lowest coefficients, so the
//     coefficient of lambda^(n-1) stays 0, the roots' centroid stays on the axis
//     (Gauss-Lucas bound 0): never asymptotically stable. Pendulum-cart 2.1.1-2.3.1: the same
//     gain enters two coefficients with opposite signs (a2 = 0.36 Px, a0 = -5.29 Px):
//     Routh's necessary condition (all coefficients of one sign) fails.
//   - with delay: closed forms where they exist (paper 001 eq. 5.1; our derivation for n = 2;
//     1.4.2: (24 theta1 / (m2 g^2))^(1/4); wheel: sqrt(2)/alpha) and a search elsewhere.
// The paper's claims that differ (1.4.2: 0.32 s, 2.4.2: about 0.05 s, eq. 5.2, model 2.3
// "fails Kalman's test") are asserted as the mechanics give them; README "Stability analysis".

#include "sim/analysis/stabilizability.h"
#include "app/paper_claims.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "sim/plant_registry.h"
#include "sim/reaction_wheel_pendulum.h"

namespace balance::sim {
namespace {
namespace BALANCE_UNITY_ID {

constexpr double g = 9.81;

// The rows of the group under test. The whole table takes ~50 s to compute (critical-delay
// bisections, searches), ~10 min under the sanitizers: it is computed in two groups, one test
// case each (ctest runs them as two processes, in parallel), each group once. Those two cases
// are the slow suite (`ctest -L slow`, tests/sim/analysis/CMakeLists.txt); the default suite
// runs the last case, the rows that proofs and closed forms decide (about 15 s).
const std::vector<StabilizabilityRow>* g_rows = nullptr;

std::vector<StabilizabilityRow> computeRows(const std::vector<std::string>& only) {
  StabilizabilityOptions o;
  // A small search budget: the verdicts below come from proofs and closed forms, the
  // search only has to fail to find stable gains where none exist.
  o.search.random_starts = 2;
  o.search.evaluations = 150;
  o.search.threads = 2;
  o.only = only;
  return stabilizabilityTable(o);
}

const std::vector<StabilizabilityRow>& table() {
  return *g_rows;
}

const StabilizabilityRow& row(const std::string& model, const std::string& delay) {
  for (const auto& r : table()) {
    if (r.model == model && r.delay == delay) return r;
  }
  ADD_FAILURE() << "no row " << model << " " << delay;
  static const StabilizabilityRow none;
  return none;
}

void checkEveryModelIsListedOnce(std::size_t rows) {
  EXPECT_EQ(table().size(), rows);
  std::map<std::string, int> seen;
  for (const auto& r : table()) ++seen[r.model + " " + r.delay];
  for (const auto& [k, n] : seen) EXPECT_EQ(n, 1) << k;
}

// Stabilizable: ball with angle or torque control, pendulum-cart with torque control, the
// stick and the wheel. Not: ball with velocity/acceleration, pendulum-cart with
// angle/velocity/acceleration (delayed or not).
void checkVerdictsAreThoseOfTheMechanics() {
  const std::map<std::string, bool> want = {{"1.1", true},  {"1.2", false}, {"1.3", false},
                                            {"1.4", true},  {"2.1", false}, {"2.2", false},
                                            {"2.3", false}, {"2.4", true}};
  for (const auto& r : table()) {
    if (r.model.size() != 5 || r.model[1] != '.') continue;
    EXPECT_EQ(r.stabilizable, want.at(r.model.substr(0, 3))) << r.model << ": " << r.verdict;
  }
  for (const auto& r : table()) {
    if (r.model == "stick" || r.model == "reaction-wheel") {
      EXPECT_TRUE(r.stabilizable) << r.model << " " << r.delay;
    }
  }
}

// A "not stabilizable" row never carries a best value that is stable: the search and the
// proof must agree (this caught a search that profited from unrefined polynomial roots).
void checkNoStableValueBehindANegativeVerdict() {
  for (const auto& r : table()) {
    if (r.stabilizable || r.delay.rfind("digital", 0) == 0) continue;
    std::string gains;
    for (const auto& [name, value] : r.best_gains)
      gains += name + "=" + std::to_string(value) + " ";
    EXPECT_GE(r.best, -1e-6) << r.model << " " << r.delay << ": " << methodName(r.method) << " at "
                             << gains;
  }
  for (const auto& r : table()) {
    if (r.stabilizable && r.delay != "none" && r.delay.rfind("digital", 0) != 0) {
      EXPECT_LT(r.best, 0.0) << r.model << " " << r.delay;
    }
  }
}

void checkNoDelayProofsBall() {
  for (const char* m : {"1.1.1", "1.4.1"})
    EXPECT_EQ(row(m, "none").method, Method::AnySpectrum) << m;
  for (const char* m : {"1.2.1", "1.3.1"}) {
    EXPECT_EQ(row(m, "none").method, Method::GaussLucas) << m;
    EXPECT_NEAR(row(m, "none").best, 0.0, 1e-12) << m;  // the centroid of the roots stays at 0
  }
}

void checkNoDelayProofsPendulumCart() {
  EXPECT_EQ(row("2.4.1", "none").method, Method::AnySpectrum);
  for (const char* m : {"2.1.1", "2.2.1", "2.3.1"})
    EXPECT_EQ(row(m, "none").method, Method::HurwitzSign) << m;
}

// The paper's claim for the row (app/paper_claims.h, data beside the engine) agrees with it;
// a row no paper makes a claim about agrees.
bool agreesWithPaper(const StabilizabilityRow& r) {
  const auto claim = app::paperClaim(r.model, r.delay);
  return !claim || app::agreesWith(r, *claim);
}

void checkCriticalDelaysAreTheClosedForms() {
  const double l = 0.3;
  EXPECT_NEAR(row("stick", "discrete").tau_crit, std::sqrt(l / (3 * g)), 1e-6 * 0.1);  // eq. 5.1
  EXPECT_TRUE(agreesWithPaper(row("stick", "discrete")));
  // n = 2: sqrt(2 l / (9 g)) = 0.0824 s, not eq. 5.2's sqrt(2 l / (3 g)) = 0.143 s.
  EXPECT_NEAR(row("stick", "gamma:2").tau_crit, std::sqrt(2 * l / (9 * g)), 1e-6 * 0.08);
  EXPECT_FALSE(agreesWithPaper(row("stick", "gamma:2")));
  // 1.4.2: (24 theta1 / (m2 g^2))^(1/4) = 0.6386 s with theta1 = m1 l1^2 / 12 = 2/3 kg m^2;
  // the paper's 0.32 s is what l1 = 0.5 m would give.
  const double t142 = std::pow(24 * (2.0 / 3.0) / (1.0 * g * g), 0.25);
  EXPECT_NEAR(row("1.4.2", "discrete").tau_crit, t142, 1e-6 * t142);
  EXPECT_EQ(row("1.4.2", "discrete").method, Method::MaximalMultiplicity);
  EXPECT_FALSE(agreesWithPaper(row("1.4.2", "discrete")));
  // 1.1.2: stable for every delay (paper 000 sec. 3.1).
  EXPECT_TRUE(std::isinf(row("1.1.2", "discrete").tau_crit));
  // Reaction wheel, analogue: sqrt(2) / alpha.
  const auto wheel = makePlant(PlantKind::ReactionWheel);
  const double alpha = std::sqrt(static_cast<const ReactionWheelPendulum&>(*wheel).alpha2());
  EXPECT_NEAR(row("reaction-wheel", "discrete").tau_crit, std::sqrt(2.0) / alpha, 1e-6);
  // Digital (T = tau): a critical period exists, above the experiment's 0.04 s; at 0.04 s the
  // best spectral radius is below 1.
  const auto& digital = row("reaction-wheel", "digital (T = tau)");
  EXPECT_GT(digital.tau_crit, 0.04);
  EXPECT_LT(digital.tau_crit, row("reaction-wheel", "discrete").tau_crit);
  EXPECT_LT(digital.best, 1.0);
}

// 2.4.2: the 7-fold root reaches 0 near 0.34 s, far above the paper's "about 0.05 s".
void checkCriticalDelay242() {
  EXPECT_GT(row("2.4.2", "discrete").tau_crit, 0.3);
  EXPECT_LT(row("2.4.2", "discrete").tau_crit, 0.4);
  EXPECT_EQ(row("2.4.2", "discrete").method, Method::MaximalMultiplicity);
  EXPECT_FALSE(agreesWithPaper(row("2.4.2", "discrete")));
}

// Paper 000 sec. 4.3 says model 2.3 fails Kalman's test; (A, B) is controllable (rank 6).
void checkModel23IsControllable() {
  for (const char* d : {"none", "discrete"}) {
    const auto& r = row(d == std::string("none") ? "2.3.1" : "2.3.2", d);
    EXPECT_EQ(r.state_size, 6);
    EXPECT_EQ(r.controllability_rank, 6);
  }
}

// 2.1.2 (advanced) and 2.2.2 (neutral): recognised as such from the gains on the highest
// derivative, not analysed as retarded.
void checkNeutralAndAdvancedModelsAreRecognised() {
  EXPECT_NE(row("2.1.2", "discrete").type.find("advanced"), std::string::npos)
      << row("2.1.2", "discrete").type;
  EXPECT_NE(row("2.2.2", "discrete").type.find("neutral"), std::string::npos)
      << row("2.2.2", "discrete").type;
}

// The checks every set of rows passes (each model listed once, the verdicts those of the
// mechanics, no stable value behind a negative verdict), then `more`, each traced by its name.
struct NamedCheck {
  const char* name;
  void (*check)();
};
void checkRows(const std::vector<StabilizabilityRow>& rows, std::size_t n,
               std::initializer_list<NamedCheck> more) {
  g_rows = &rows;
  checkEveryModelIsListedOnce(n);
  const NamedCheck common[] = {
      {"VerdictsAreThoseOfTheMechanics", checkVerdictsAreThoseOfTheMechanics},
      {"NoStableValueBehindANegativeVerdict", checkNoStableValueBehindANegativeVerdict}};
  for (const NamedCheck& c : common) {
    SCOPED_TRACE(c.name);
    c.check();
  }
  for (const NamedCheck& c : more) {
    SCOPED_TRACE(c.name);
    c.check();
  }
}

// Ball on the see-saw (1.x.y), the stick and the reaction wheel: 8 + 2 + 2 rows.
TEST(Stabilizability, BallStickAndWheelAgreeWithTheMechanics) {
  const auto rows = computeRows({"1.1.1", "1.1.2", "1.2.1", "1.2.2", "1.3.1", "1.3.2", "1.4.1",
                                 "1.4.2", "stick", "reaction-wheel"});
  checkRows(rows, 12,
            {{"NoDelayProofsBall", checkNoDelayProofsBall},
             {"CriticalDelaysAreTheClosedForms", checkCriticalDelaysAreTheClosedForms}});
}

// Pendulum-cart on the see-saw (2.x.y): 8 rows.
TEST(Stabilizability, PendulumCartAgreesWithTheMechanics) {
  const auto rows =
      computeRows({"2.1.1", "2.1.2", "2.2.1", "2.2.2", "2.3.1", "2.3.2", "2.4.1", "2.4.2"});
  checkRows(
      rows, 8,
      {{"NoDelayProofsPendulumCart", checkNoDelayProofsPendulumCart},
       {"CriticalDelay242", checkCriticalDelay242},
       {"Model23IsControllable", checkModel23IsControllable},
       {"NeutralAndAdvancedModelsAreRecognised", checkNeutralAndAdvancedModelsAreRecognised}});
}

// The rows without a numerical search (proofs without delay, closed-form critical delays, the
// wheel's analogue and digital rows): the default suite's share of the two cases above, which
// assert these rows again beside the searched ones (1.2.2, 1.3.2, 2.x.2).
TEST(Stabilizability, ProofsAndClosedFormsAgreeWithTheMechanics) {
  const auto rows = computeRows({"1.1.1", "1.1.2", "1.2.1", "1.3.1", "1.4.1", "1.4.2", "2.1.1",
                                 "2.2.1", "2.3.1", "2.4.1", "stick", "reaction-wheel"});
  checkRows(rows, 14,
            {{"NoDelayProofsBall", checkNoDelayProofsBall},
             {"NoDelayProofsPendulumCart", checkNoDelayProofsPendulumCart},
             {"CriticalDelaysAreTheClosedForms", checkCriticalDelaysAreTheClosedForms}});
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::sim
