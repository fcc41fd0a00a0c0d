#pragma once
// Where a session's record goes. protocols/ drives sessions and writes through this
// interface; data/ implements it on SQLite (data/sqlite_sink.h), protocols/memory_sink.h in
// memory for tests. The GUI's frame log goes through it too, so ui/ never sees the database.
//
// Order of calls: beginSession, then per trial beginTrial, sample/frame/event..., endTrial,
// and finally endSession. Events may also come between trials (session-level: trial_id 0).
// Implementations must not block the caller on disk: the real-time loop calls sample()
// every physics step.

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sim/simulation.h"
#include "sim/trial_config.h"

namespace balance::protocols {

// Provenance of a session, written when it starts.
struct SessionInfo {
  std::string study;          // protocol [study] name
  std::string study_version;  // protocol [study] version
  std::string subject;        // pseudonymous subject code (no names anywhere)
  std::vector<std::pair<std::string, std::string>> subject_fields;  // declared by the protocol
  int session_number = 1;       // the subject's session number in this study
  std::string protocol_path;    // as given on the command line
  std::string protocol_text;    // the whole file
  std::string protocol_sha256;  // of protocol_text
  std::string app_version;
  std::string git_revision;
  std::uint64_t seed = 0;     // the session seed (schedule, randomisation, model noise)
  std::string schedule_json;  // the trial list as scheduled (order, conditions)
  std::string host;
  int display_width = 0;  // px, 0 when headless
  int display_height = 0;
  double refresh_hz = 0.0;   // 0 when headless
  std::string input_source;  // "model", "script:<file>", "joystick", "mouse", "keyboard"
  std::string input_device_name;
  std::string input_device_id;
  std::string mode;         // "headless" or "window"
  std::string started_utc;  // ISO 8601, e.g. 2026-12-13T20:29:46Z
};

// A trial, written when it starts (before its first sample).
struct TrialInfo {
  int index = 0;  // 1-based position in the session
  int block = 0;  // 1-based block index
  std::string block_name;
  bool practice = false;
  int repetition = 0;
  std::string condition_name;  // the protocol's label for the condition, may be empty
  std::string condition_json;  // the condition as the protocol wrote it (overrides of defaults)
  sim::TrialConfig config;     // the full physics of the trial (plant, delays, gains, seed...)
  std::string started_utc;
};

// A reaction trial's record (protocols/reaction.h), part of its TrialResult. Times are trial
// times: s since the trial's running phase began (the foreperiod's start); NaN when absent.
struct ReactionRecord {
  std::string task;      // simple, choice
  std::string stimulus;  // disc, left, right; none for a catch trial
  bool catch_trial = false;
  double foreperiod = 0.0;           // s, from the running phase's start to the due onset
  double onset_t = std::nan("");     // s, presentation (flip) of the first stimulus frame
  std::int64_t onset_frame = -1;     // that frame's index (the frames table's frame_index)
  double response_t = std::nan("");  // s, the input event's time
  std::string response;              // left, right, button; "" for none
  double rt = std::nan("");          // s, response_t - onset_t
  bool correct = false;              // correct (the right direction) or a correct rejection
  bool anticipation = false;
  bool miss = false;
  std::string outcome;  // correct, wrong, anticipation, miss, correct_rejection, false_alarm
};

// How a trial ended.
struct TrialResult {
  std::string outcome;      // "fell", "succeeded", "timed_out", "aborted"; a reaction trial's
                            // ReactionRecord::outcome (or aborted)
  double survival_s = 0.0;  // sim time until the fall, or the trial's length
  std::string reason;       // e.g. "ball left the beam", "aborted by experimenter"
  std::string ended_utc;
  std::optional<ReactionRecord> reaction;  // reaction trials only (aborted ones too)
};

// One displayed frame (GUI and off-screen rendering).
struct FrameRecord {
  std::int64_t index = 0;
  double present_s = 0.0;       // wall time of presentation since the trial's start (s)
  double sim_time_shown = 0.0;  // sim time whose (delayed) state the frame showed (s)
  double interval_s = 0.0;      // since the previous frame
  bool dropped = false;         // interval > 1.5 frame periods
};

// Something that happened: countdown, start, fall, success, abort, pause, resume,
// device_lost, device_back, note, queue_overflow...
struct EventRecord {
  double t = 0.0;  // sim time of the current trial (s), or session time between trials
  std::string kind;
  std::string payload_json;  // "{}" when there is nothing to add
};

class TrialSink {
 public:
  virtual ~TrialSink() = default;

  // Returns the session's id in the store.
  virtual std::int64_t beginSession(const SessionInfo& s) = 0;
  // Returns the trial's id in the store. The trial row exists (status "running") from here on.
  virtual std::int64_t beginTrial(const TrialInfo& t) = 0;
  // One physics step of the current trial. Must not block.
  virtual void sample(const sim::StepRecord& r) = 0;
  virtual void frame(const FrameRecord& f) = 0;
  // An event of the current trial, or of the session when no trial is running.
  virtual void event(const EventRecord& e) = 0;
  virtual void endTrial(const TrialResult& r) = 0;
  // status: "completed" or "aborted". Everything written so far is kept either way.
  virtual void endSession(const std::string& status) = 0;
};

}  // namespace balance::protocols
