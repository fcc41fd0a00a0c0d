#include "app/paper_claims.h"

#include <cmath>

namespace balance::app {

namespace {

constexpr std::string_view kNoClaim000 = "cannot be stabilized (sec. 3.2, 3.3)";
constexpr std::string_view kKalman = "fails Kalman's controllability test (sec. 4.3)";

// Paper 000 (section 5, Fig. 15) for its 16 model codes, paper 001 for the stick (eq. 5.1,
// 5.2), paper 003 for the reaction wheel (its experiment).
constexpr PaperClaim kClaims[] = {
    {"1.1.1", "none", "stabilizable", true},
    {"1.1.2", "discrete", "stabilizable for every delay (sec. 3.1)", true},
    {"1.2.1", "none", kNoClaim000, false},
    {"1.2.2", "discrete", kNoClaim000, false},
    {"1.3.1", "none", kNoClaim000, false},
    {"1.3.2", "discrete", kNoClaim000, false},
    {"1.4.1", "none", "stabilizable", true},
    {"1.4.2", "discrete", "stabilizable for tau < 0.32 s (sec. 3.4)", true, 0.32, 0.032},
    {"2.1.1", "none", "not stabilizable (Fig. 15)", false},
    {"2.1.2", "discrete", "advanced: always unstable, infinitely many unstable roots (sec. 4.1)",
     false},
    {"2.2.1", "none", "not stabilizable (Fig. 15)", false},
    {"2.2.2", "discrete", "neutral: unstable for any gains and delays (sec. 4.2)", false},
    {"2.3.1", "none", kKalman, false},
    {"2.3.2", "discrete", kKalman, false},
    {"2.4.1", "none", "stabilizable", true},
    {"2.4.2", "discrete", "stabilizable for tau < 0.05 s (sec. 4.4)", true, 0.05, 0.005},
    {"stick", "discrete", "tau_crit = sqrt(l/(3g)) = 0.101 s (eq. 5.1)", true, 0.1009637555, 1e-6},
    {"stick", "gamma:2", "tau_crit = sqrt(2l/(3g)) = 0.143 s (eq. 5.2)", true, 0.1428571, 1e-3},
    {"reaction-wheel", "discrete", "stable at tau = 0.04 s (experiment); no critical delay given",
     true},
    {"reaction-wheel", "digital (T = tau)",
     "stable at T = tau = 0.04 s (experiment); no critical delay given", true},
};

}  // namespace

std::optional<PaperClaim> paperClaim(std::string_view model, std::string_view delay) {
  for (const PaperClaim& c : kClaims) {
    if (c.model == model && c.delay == delay) return c;
  }
  return std::nullopt;
}

bool agreesWith(const sim::StabilizabilityRow& row, const PaperClaim& claim) {
  if (row.stabilizable != claim.stabilizable) return false;
  return claim.tau_crit <= 0.0 || std::abs(row.tau_crit - claim.tau_crit) < claim.tolerance;
}

}  // namespace balance::app
