#include "protocols/trial_spec.h"

#include "sim/rng.h"

namespace balance::protocols {

namespace {

// The initial-state jitter has its own stream, so adding jitter does not change the model
// subject's noise sequence (which sim/ seeds with the trial seed itself).
constexpr std::uint64_t kJitterStream = 0x6a09e667f3bcc909ULL;

}  // namespace

sim::TrialConfig trialConfigFor(const TrialSpec& spec, std::uint64_t seed, bool model_subject) {
  sim::TrialConfig c = spec.config;
  c.seed = seed;
  c.model_subject = model_subject;
  if (!spec.initial_jitter.empty()) {
    sim::Rng rng(seed ^ kJitterStream);
    for (const auto& [name, w] : spec.initial_jitter) {
      const double offset = w * (2.0 * rng.uniform() - 1.0);
      bool found = false;
      for (auto& [n, v] : c.initial) {
        if (n == name) {
          v += offset;
          found = true;
        }
      }
      if (!found) c.initial.emplace_back(name, offset);
    }
  }
  return c;
}

std::string successModeName(SuccessCriterion::Mode m) {
  return m == SuccessCriterion::Mode::Survive ? "survive" : "hold";
}

}  // namespace balance::protocols
