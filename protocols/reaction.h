#pragma once
// The reaction-time task: what a block with task = "reaction" runs instead of a balancing
// trial (keys in protocols/README.md, "Reaction-time blocks"; docs/protocols.md).
//
// A reaction trial runs through the same trial state machine as a balancing trial
// (protocols/trial_machine.h): ready -> countdown (the fixation point) -> running -> feedback
// -> rest -> done. Its running phase is the foreperiod (fixation, a seeded random length),
// then the stimulus (simple: a disc; choice: a disc left or right) and the response window.
// All times of a reaction trial are trial times: seconds since the running phase began.
//
// Outcomes (classifyReaction):
//   anticipation       a response before onset + anticipation (before the onset too);
//   correct / wrong    a response in [onset + anticipation, onset + miss); wrong: choice
//                      task, the other direction;
//   miss               no response before onset + miss;
//   catch trials (no stimulus): false_alarm for a response in [foreperiod, foreperiod +
//   miss), anticipation before the foreperiod's end, correct_rejection for none.
// With repeat_invalid, an anticipation or a miss is run again at the end of its block (with a
// new seed, like an aborted trial).

#include <cstdint>
#include <limits>
#include <optional>
#include <string>

#include "sim/rng.h"

namespace balance::protocols {

struct ForeperiodSpec {
  enum class Distribution { Uniform, Exponential };
  Distribution distribution = Distribution::Uniform;
  double min = 1.0;   // s
  double max = 3.0;   // s (uniform: the upper end; exponential: where it is truncated)
  double mean = 1.0;  // s, exponential only: mean of the part after min (before truncation)
};

// The model subject's responses: RT = Normal(mu, sigma) + Exponential(tau) (ex-Gaussian),
// the wrong direction with probability `errors` (choice task).
struct ReactionModel {
  double mu = 0.25;     // s
  double sigma = 0.03;  // s
  double tau = 0.08;    // s
  double errors = 0.03;
};

struct ReactionSpec {
  enum class Kind { Simple, Choice };
  Kind kind = Kind::Simple;
  ForeperiodSpec foreperiod;
  double catch_fraction = 0.0;  // probability that a trial has no stimulus
  double anticipation = 0.1;    // s after onset: an earlier response is an anticipation
  double miss = 1.5;            // s after onset: no response by then is a miss
  bool repeat_invalid = true;   // run anticipations and misses again at the end of the block
  bool feedback = true;         // false: the trial's feedback phase lasts 0 s
  ReactionModel model;
};

std::string reactionKindName(ReactionSpec::Kind k);          // simple, choice
std::string foreperiodName(ForeperiodSpec::Distribution d);  // uniform, exponential

enum class ReactionOutcome { Correct, Wrong, Anticipation, Miss, CorrectRejection, FalseAlarm };
std::string reactionOutcomeName(ReactionOutcome o);
// Anticipations and misses: the trials repeat_invalid runs again.
bool reactionInvalid(ReactionOutcome o);

// What a trial's seed fixes before it runs: the foreperiod, whether it is a catch trial, the
// stimulus, and what the model subject would do.
struct ReactionPlan {
  double foreperiod = 0.0;  // s
  bool catch_trial = false;
  int stimulus = 0;         // 0 simple (disc), -1 left, +1 right; 0 for a catch trial
  double model_rt = 0.0;    // s after onset
  int model_direction = 0;  // -1, +1 (choice), 0 simple
};
ReactionPlan planReaction(const ReactionSpec& spec, std::uint64_t seed);

// Foreperiod: uniform in [min, max]; exponential: min + an exponential of mean `mean`
// truncated at max (inverse CDF of the truncated law, one uniform deviate), whose hazard is
// constant: the subject cannot tell from the time waited how soon the stimulus comes.
double sampleForeperiod(const ForeperiodSpec& f, sim::Rng& rng);
// An ex-Gaussian deviate (mu + sigma z + tau e, z standard normal, e standard exponential).
double sampleExGaussian(double mu, double sigma, double tau, sim::Rng& rng);

inline constexpr double kNoTime = std::numeric_limits<double>::quiet_NaN();

// The outcome of a trial from its plan, its onset (trial time; ignored for a catch trial)
// and its response (trial time and direction -1/+1, 0 for a button; NaN: none yet), judged at
// trial time `now` (to 1 ns). nullopt: not decided yet (no response, the window still open).
std::optional<ReactionOutcome> classifyReaction(const ReactionSpec& spec, const ReactionPlan& plan,
                                                double onset, double response, int direction,
                                                double now);

// Where the response window ends (trial time): onset + miss, or foreperiod + miss for a catch
// trial; +inf while the onset is not known.
double reactionWindowEnd(const ReactionSpec& spec, const ReactionPlan& plan, double onset);

}  // namespace balance::protocols
