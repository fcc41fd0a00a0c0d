#pragma once
// Reading a balancelab database: sessions with their provenance, trials with their
// condition, and samples in step order. What export, replay and merge read through.
//
// Opening recovers a file left by a killed writer first, when it may (data/database.h,
// OpenMode::Read); a file being written by a live session is read as it is (its running
// trial is reported as running).

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "data/database.h"
#include "data/identifications.h"
#include "data/reaction_trials.h"
#include "data/row_columns.h"
#include "data/trial_row.h"

namespace balance::data {

struct SessionRecord {
  std::int64_t id = 0;
  std::string uuid;
  std::string study, study_version;
  std::string subject;
  std::string subject_fields_json;
  int session_number = 0;
  std::string protocol_path, protocol_text, protocol_sha256;
  std::string app_version, git_revision;
  std::string seed;  // decimal
  std::string schedule_json;
  std::string host;
  int display_width = 0, display_height = 0;
  double refresh_hz = 0;
  std::string input_source, input_device_name, input_device_id, mode;
  std::string started_utc;
  std::optional<std::string> ended_utc;
  std::string last_activity_utc;
  std::string status, status_reason;
  std::int64_t dropped_samples = 0, dropped_frames = 0;
};

struct TrialRecord {
  std::int64_t id = 0;
  std::int64_t session_id = 0;
  int index = 0, block = 0, repetition = 0;
  std::string block_name;
  bool practice = false;
  std::string condition_name, condition_json, config_json;
  std::string plant, actuation, mv_unit;
  bool model_subject = false;
  double dt = 0, duration = 0, visual_delay = 0;
  std::string visual_interpolation;
  double reaction_delay = 0;
  std::string kernel;
  double input_gain = 0, dead_zone = 0, sampling_period = 0, quantum = 0;
  std::optional<double> saturation;
  double motor_delay = 0, motor_noise = 0, noise_period = 0;
  std::string seed;
  std::array<std::optional<double>, 6> gains;  // kGainColumns order
  std::string status;
  std::optional<std::string> outcome;
  std::optional<double> survival_s;
  std::string reason;
  std::optional<double> end_t;
  std::optional<std::int64_t> n_samples;
  std::int64_t dropped_samples = 0;
  std::string started_utc;
  std::optional<std::string> ended_utc;
  std::vector<TrialParam> params;
};

// One stored sample; state columns in kStateColumns order, absent ones not `has` (a column
// the plant has but that is NULL held a NaN: SQLite stores NaN as NULL).
struct StoredSample {
  std::int64_t step = 0;
  double t = 0, input = 0, mv_cmd = 0, mv = 0;
  std::array<double, 6> state{};
  std::array<double, 6> perceived{};
  std::array<bool, 6> has_state{};
  std::array<bool, 6> has_perceived{};
};

struct EventRow {
  std::int64_t id = 0, session_id = 0;
  std::optional<std::int64_t> trial_id;
  double t = 0;
  std::string kind, payload_json;
};

struct FrameRow {
  std::int64_t id = 0, session_id = 0;
  std::optional<std::int64_t> trial_id;
  std::int64_t index = 0;
  double present_s = 0, sim_time_shown = 0, interval_s = 0;
  bool dropped = false;
};

// The sessions, events and frames tables' columns, in order (data/row_columns.h); the
// sessions' as the export names them (sessions.csv, its HDF5 and MAT tables).
std::span<const RowColumn<SessionRecord>> sessionColumns();
std::span<const RowColumn<EventRow>> eventColumns();
std::span<const RowColumn<FrameRow>> frameColumns();

// Which trials: by session and/or trial id ranges (inclusive); empty = all.
struct TrialSelection {
  std::optional<std::int64_t> session;
  std::vector<std::pair<std::int64_t, std::int64_t>> trial_ranges;
};

class TrialReader {
 public:
  // Throws DatabaseError.
  explicit TrialReader(const std::string& path, OpenMode mode = OpenMode::Read,
                       const OpenOptions& options = {});

  std::vector<SessionRecord> sessions();
  std::optional<SessionRecord> session(std::int64_t id);
  // Trials in (session, index) order.
  std::vector<TrialRecord> trials(const TrialSelection& selection = {});
  std::optional<TrialRecord> trial(std::int64_t id);
  // Samples of a trial in step order.
  void forEachSample(std::int64_t trial_id, const std::function<void(const StoredSample&)>& f);
  std::vector<EventRow> events(std::int64_t session_id);
  // The stored identifications of these trials (data/identifications.h), oldest first; none
  // in a version-1 file, which has no such table.
  std::vector<IdentificationRow> identifications(const std::vector<std::int64_t>& trial_ids);
  // The reaction-trial rows of these trials (data/reaction_trials.h), in the order given;
  // trials without one (balancing trials, a version-1 or -2 file) have none.
  std::vector<ReactionTrialRow> reactionTrials(const std::vector<std::int64_t>& trial_ids);
  std::vector<FrameRow> frames(std::int64_t session_id);

  // A consistent snapshot for a sequence of reads (a read transaction), while a live writer
  // goes on.
  void beginSnapshot();
  void endSnapshot();

  bool liveWriter() const { return database_.live_writer; }
  Db& db() { return *database_.db; }

 private:
  std::vector<TrialRecord> queryTrials(const std::string& where);
  Database database_;
};

}  // namespace balance::data
