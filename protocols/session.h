#pragma once
// A session: one subject running a protocol, block by block, trial by trial, written to a
// TrialSink. The GUI and the headless runner drive this same object; it owns no clock and
// no input device.
//
// How to drive it (the caller owns time: `now` is session time in s, never decreasing):
//
//   Session s(protocol, info, sink, options);
//   s.begin(now);
//   while (!s.finished()) {
//     s.advance(now);                        // timed phases: countdown, feedback, rest, break
//     while (s.acceptsSteps() && <physics is behind now>) {
//       s.step(u);                           // device or script input u in [-1, 1]
//       // or s.stepModel();                 // the model subject plays
//     }
//     // console: s.acknowledge(now), s.requestPause(now), s.resume(now),
//     //          s.abortTrial(now), s.abortSession(now, why), s.note(now, text)
//   }
//
// Per trial the state machine of protocols/trial_machine.h runs: ready -> countdown ->
// running -> (fell | succeeded | timed_out | aborted) -> feedback -> rest -> done. While it is
// running the caller advances the physics one step (dt) at a time; after each step the
// session checks the trial's criteria (protocols/trial_criteria.h) and, once the trial is
// over, stops accepting steps; the next advance(now) moves it to feedback at `now`.
//
// What is recorded (sink calls): beginSession at begin(); beginTrial when a trial's countdown
// starts; sample() every step; events (countdown, start, fall/success/timeout, abort, note)
// during a trial with t = the trial's sim time; endTrial as soon as the outcome is known;
// session events between trials (block_start, instructions, feedback, rest, break, pause,
// resume, staircase, staircase_result, session_end, session_abort) with t = session time;
// endSession("completed" | "aborted").
//
// Pause: "do not start another trial until resume()". Requested during a trial it takes
// effect when that trial has finished its rest; between trials at once. Abort of a trial
// (countdown or running): logged, outcome aborted, and run again at the end of its block
// when the block says repeat_aborted (a staircase simply does not count it). Abort of the
// session: the open trial is ended as aborted, everything written so far is kept.

#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "protocols/protocol.h"
#include "protocols/reaction.h"
#include "protocols/schedule.h"
#include "protocols/staircase.h"
#include "protocols/trial_criteria.h"
#include "protocols/trial_machine.h"
#include "protocols/trial_sink.h"
#include "sim/simulation.h"
#include "sim/trial_runner.h"

namespace balance::protocols {

// A session that cannot start (the model subject asked for but not declared, subject fields
// missing, a latin square without a subject number). The message says how to fix it.
class SessionError : public std::invalid_argument {
 public:
  enum class Cause { Protocol, ModelSubject, SubjectFields, Counterbalance };
  SessionError(Cause cause, const std::string& what) : std::invalid_argument(what), cause_(cause) {}
  Cause cause() const { return cause_; }

 private:
  Cause cause_;
};

struct TrialSummary {
  int index = 0;  // 1-based in the session
  int block = 0;  // 1-based
  std::string block_name;
  std::string condition;
  bool practice = false;
  int repetition = 0;  // 1-based (staircase: the staircase trial number)
  int attempt = 0;     // 0 as scheduled, 1, 2, ... when repeated after an abort
  std::uint64_t seed = 0;
  std::string outcome;    // fell, succeeded, timed_out, aborted
  double survival_s = 0;  // sim time until the end of the trial (s)
  std::string reason;
  bool staircase = false;
  std::string parameter;  // staircase only: the parameter and its level in this trial
  double level = 0;
  bool reaction = false;     // a reaction trial: outcome is its ReactionOutcome's name
  double rt = std::nan("");  // s, reaction trials with a response after the onset
};

// A reaction trial in progress (protocols/reaction.h), for the caller that shows the
// stimulus and delivers the response. Trial times: s since the running phase began.
struct ReactionState {
  ReactionSpec spec;
  ReactionPlan plan;
  double running_start = std::nan("");  // session time the running phase began (NaN before)
  double onset = kNoTime;               // trial time of the stimulus frame's presentation
  std::int64_t onset_frame = -1;
  double response = kNoTime;  // trial time of the response
  int direction = 0;          // -1 left, +1 right, 0 button
  std::optional<ReactionOutcome> outcome;
  double decided_at = kNoTime;  // trial time at which the outcome was decided
  // Whether the stimulus is on screen: from its first frame until the outcome is known.
  bool stimulusShown() const { return !std::isnan(onset) && !outcome; }
  // Trial time where the response window ends (+inf while the onset is not known).
  double windowEnd() const { return reactionWindowEnd(spec, plan, onset); }
};

struct StaircaseSummary {
  int block = 0;
  std::string block_name;
  std::string parameter;
  std::string rule;
  int trials = 0;                 // trials counted (aborted ones are not)
  std::vector<double> reversals;  // levels, in order
  double final_step = 0;
  double estimate = 0;  // mean of the last estimate_last reversals; NaN if too few
  int estimate_last = 0;
};

struct SessionOptions {
  bool model_subject = false;  // the model subject plays every trial (protocol's model.*)
  // Start trials and pass instructions without acknowledge() (headless). The GUI sets it
  // false and calls acknowledge() when the subject has read the text / is ready.
  bool auto_start = true;
  std::optional<int> counterbalance;     // latin-square row index, instead of the subject number
  std::function<std::string()> utc_now;  // ISO 8601 wall-clock stamps (app/ui); empty -> ""
  std::function<void(const TrialSummary&)> on_trial_end;  // e.g. a progress line
};

enum class SessionPhase { NotStarted, Instructions, Trial, Break, Paused, Finished };
std::string sessionPhaseName(SessionPhase p);

// What the session waits for, for a caller that jumps time (headless) or shows a prompt.
// Response: a reaction trial's running phase, waiting for its stimulus frame (reactionFrame)
// and the response (respond) or the end of the response window (advance).
enum class SessionWait { Begin, Acknowledge, Steps, Deadline, Resume, Nothing, Response };

class Session {
 public:
  // `info` carries the provenance the caller knows (subject, session number, seed, protocol
  // path/text/sha256, app version, git revision, host, input source and device, mode,
  // display); the study, the schedule and the start time are filled in here. Throws
  // SessionError if the session cannot run (see above).
  Session(const Protocol& protocol, SessionInfo info, TrialSink& sink, SessionOptions options = {});
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  void begin(double now);
  void advance(double now);
  // Instructions read, or the subject is ready for the trial (when auto_start is off).
  bool acknowledge(double now);
  void requestPause(double now);
  bool resume(double now);
  bool abortTrial(double now, const std::string& reason = "aborted by the experimenter");
  void abortSession(double now, const std::string& reason = "aborted by the experimenter");
  void note(double now, const std::string& text);

  SessionPhase phase() const { return phase_; }
  SessionWait waitingFor() const;
  bool finished() const { return phase_ == SessionPhase::Finished; }
  bool pausePending() const { return pause_pending_; }
  const std::string& status() const { return status_; }  // "completed"/"aborted" when finished
  // Session time of the next timed change (+inf if the session waits for something else).
  double nextDeadline() const;

  // The physics of the running trial.
  bool acceptsSteps() const;
  const sim::StepRecord& step(double u);
  const sim::StepRecord& stepModel();
  const sim::Simulation* simulation() const;

  // The reaction trial in its running phase (null otherwise, and for balancing trials).
  const ReactionState* reaction() const;
  // Whether a frame presented at session time `t` must show the stimulus: a running reaction
  // trial, not a catch trial, t at or after the foreperiod's end, no outcome yet.
  bool stimulusDue(double t) const;
  // A frame was presented (flipped) at session time `flip` showing the stimulus or not; the
  // first one showing it is the onset (its time and index are logged).
  void reactionFrame(std::int64_t index, double flip, bool stimulus_drawn);
  // The subject responded at session time `t` (the input event's own time, which may be
  // earlier than the last advance): direction -1 left, +1 right, 0 a button. The first
  // response of a running reaction trial counts; others are ignored.
  void respond(double t, int direction);

  // The current trial (phase Trial, or Paused before a trial): its machine, record, spec.
  const TrialStateMachine* trial() const;
  const TrialInfo* trialInfo() const;
  const TrialSpec* trialSpec() const;
  const Block* currentBlock() const;
  const std::string& instructions() const;  // of the current block

  const Schedule& schedule() const { return schedule_; }
  const SessionInfo& info() const { return info_; }
  std::int64_t sessionId() const { return session_id_; }
  const std::vector<TrialSummary>& results() const { return results_; }
  const std::vector<StaircaseSummary>& staircases() const { return staircase_results_; }

 private:
  struct Pending {
    ScheduledTrial trial;
    int attempt = 0;
  };
  struct Active;

  std::string stamp() const;
  void event(double t, const std::string& kind, const std::string& payload = "{}");
  // The time an event at session time `now` carries: the trial's sim time while a trial is
  // recorded, else session time.
  double eventTime(double now) const;
  void enterBlock(std::size_t b, double now);
  void endBlock(double now);
  void nextTrial(double now);
  void startTrial(double now);
  void handleTransitions();
  void onRunning();
  void onOutcome(double now);
  void finishSession(double now, const std::string& status, const std::string& reason);
  void afterStep(const sim::StepRecord& rec);
  void decideReaction(double trial_now);
  ReactionRecord reactionRecord() const;

  Protocol protocol_;  // a copy: the session does not depend on the caller keeping it
  SessionInfo info_;
  TrialSink& sink_;
  SessionOptions options_;
  Schedule schedule_;
  std::int64_t session_id_ = 0;

  SessionPhase phase_ = SessionPhase::NotStarted;
  std::string status_;
  bool pause_pending_ = false;
  double break_end_ = 0.0;
  double last_now_ = 0.0;

  std::size_t block_ = 0;  // index into protocol_.blocks
  std::vector<Pending> queue_;
  std::size_t queue_pos_ = 0;
  std::unique_ptr<Staircase> staircase_;
  int staircase_slot_ = 0;
  int trial_counter_ = 0;
  std::unique_ptr<Active> active_;

  std::vector<TrialSummary> results_;
  std::vector<StaircaseSummary> staircase_results_;
};

}  // namespace balance::protocols
