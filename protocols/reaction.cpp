#include "protocols/reaction.h"

#include <cmath>

#include "sim/enum_names.h"

namespace balance::protocols {

std::string reactionKindName(ReactionSpec::Kind k) {
  static constexpr std::string_view kNames[] = {"simple", "choice"};
  return std::string(sim::enumName(k, kNames));
}

std::string foreperiodName(ForeperiodSpec::Distribution d) {
  static constexpr std::string_view kNames[] = {"uniform", "exponential"};
  return std::string(sim::enumName(d, kNames));
}

std::string reactionOutcomeName(ReactionOutcome o) {
  static constexpr std::string_view kNames[] = {
      "correct", "wrong", "anticipation", "miss", "correct_rejection", "false_alarm"};
  return std::string(sim::enumName(o, kNames));
}

bool reactionInvalid(ReactionOutcome o) {
  return o == ReactionOutcome::Anticipation || o == ReactionOutcome::Miss;
}

double sampleForeperiod(const ForeperiodSpec& f, sim::Rng& rng) {
  const double u = rng.uniform();
  if (f.distribution == ForeperiodSpec::Distribution::Uniform) return f.min + u * (f.max - f.min);
  // Truncated exponential on [0, max - min]: F(x) = (1 - e^{-x/m}) / (1 - e^{-w/m}).
  const double w = f.max - f.min;
  const double tail = -std::expm1(-w / f.mean);  // 1 - e^{-w/m}
  return f.min - f.mean * std::log1p(-u * tail);
}

double sampleExGaussian(double mu, double sigma, double tau, sim::Rng& rng) {
  const double z = rng.normal();
  const double e = -std::log(rng.uniform());
  return mu + sigma * z + tau * e;
}

ReactionPlan planReaction(const ReactionSpec& spec, std::uint64_t seed) {
  // A stream of its own: the trial seed also seeds the balancing model's noise, and a
  // reaction trial must not draw the same numbers in another order.
  sim::Rng rng(seed ^ 0x5245414354494f4eULL);  // "REACTION"
  ReactionPlan p;
  p.foreperiod = sampleForeperiod(spec.foreperiod, rng);
  p.catch_trial = rng.uniform() < spec.catch_fraction;
  const bool right = rng.uniform() < 0.5;
  const bool error = rng.uniform() < spec.model.errors;
  p.model_rt = sampleExGaussian(spec.model.mu, spec.model.sigma, spec.model.tau, rng);
  if (spec.kind == ReactionSpec::Kind::Choice) {
    p.stimulus = p.catch_trial ? 0 : (right ? 1 : -1);
    const int side = right ? 1 : -1;
    p.model_direction = error ? -side : side;
  }
  return p;
}

double reactionWindowEnd(const ReactionSpec& spec, const ReactionPlan& plan, double onset) {
  if (plan.catch_trial) return plan.foreperiod + spec.miss;
  if (std::isnan(onset)) return std::numeric_limits<double>::infinity();
  return onset + spec.miss;
}

std::optional<ReactionOutcome> classifyReaction(const ReactionSpec& spec, const ReactionPlan& plan,
                                                double onset, double response, int direction,
                                                double now) {
  const double end = reactionWindowEnd(spec, plan, onset);
  // The window closes at `end` to 1 ns: session time minus the running phase's start does not
  // give back `end` exactly when a caller waits until start + end.
  now += 1e-9;
  const bool responded = !std::isnan(response) && response < end;
  if (plan.catch_trial) {
    if (responded) {
      return response < plan.foreperiod ? ReactionOutcome::Anticipation
                                        : ReactionOutcome::FalseAlarm;
    }
    if (now >= end) return ReactionOutcome::CorrectRejection;
    return std::nullopt;
  }
  if (responded) {
    if (std::isnan(onset) || response < onset + spec.anticipation)
      return ReactionOutcome::Anticipation;
    if (spec.kind == ReactionSpec::Kind::Choice && direction != plan.stimulus)
      return ReactionOutcome::Wrong;
    return ReactionOutcome::Correct;
  }
  if (now >= end) return ReactionOutcome::Miss;
  return std::nullopt;
}

}  // namespace balance::protocols
