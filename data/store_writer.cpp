#include "data/store_writer.h"

#include <nlohmann/json.hpp>
#include <thread>

#include "data/reaction_trials.h"

namespace balance::data {

namespace {

constexpr const char* kInsertSample =
    "INSERT INTO samples (trial_id, step, t, input, mv_cmd, mv, x, psi, phi, x_dot, psi_dot, "
    "phi_dot, perceived_x, perceived_psi, perceived_phi, perceived_x_dot, perceived_psi_dot, "
    "perceived_phi_dot) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14, "
    "?15, ?16, ?17, ?18)";
constexpr int kFirstStateParam = 7;
constexpr int kFirstPerceivedParam = 13;

constexpr const char* kInsertSession =
    "INSERT INTO sessions (uuid, study_id, subject_id, session_number, subject_fields_json, "
    "protocol_path, protocol_text, protocol_sha256, app_version, git_revision, seed, "
    "schedule_json, host, display_width, display_height, refresh_hz, input_source, "
    "input_device_name, input_device_id, mode, started_utc, last_activity_utc) VALUES (?1, ?2, "
    "?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14, ?15, ?16, ?17, ?18, ?19, ?20, ?21, ?22)";

constexpr const char* kInsertTrial =
    "INSERT INTO trials (session_id, trial_index, block, block_name, practice, repetition, "
    "condition_name, condition_json, config_json, plant, actuation, mv_unit, model_subject, dt, "
    "duration, visual_delay, visual_interpolation, reaction_delay, kernel, input_gain, dead_zone, "
    "sampling_period, quantum, saturation, motor_delay, motor_noise, noise_period, seed, Px, Dx, "
    "Ppsi, Dpsi, Pphi, Dphi, started_utc) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, "
    "?12, ?13, ?14, ?15, ?16, ?17, ?18, ?19, ?20, ?21, ?22, ?23, ?24, ?25, ?26, ?27, ?28, ?29, "
    "?30, ?31, ?32, ?33, ?34, ?35)";

std::string orEmptyObject(const std::string& json) {
  return json.empty() ? "{}" : json;
}

// Parameters 1 and 2 of a frame or event row: its session, and its trial (NULL between
// trials: a session's own events and frames).
Statement& bindOwner(Statement& q, std::int64_t session_id, std::int64_t trial_id) {
  q.bind(1, session_id);
  return trial_id != 0 ? q.bind(2, trial_id) : q.bindNull(2);
}

}  // namespace

struct StoreWriter::Statements {
  explicit Statements(Db& db)
      : sample(db, kInsertSample),
        frame(db,
              "INSERT INTO frames (session_id, trial_id, frame_index, present_s, sim_time_shown, "
              "interval_s, dropped) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7)"),
        event(db,
              "INSERT INTO events (session_id, trial_id, t, kind, payload_json) VALUES (?1, ?2, "
              "?3, ?4, ?5)"),
        touch(db, "UPDATE sessions SET last_activity_utc = ?1 WHERE session_id = ?2") {}
  Statement sample;
  Statement frame;
  Statement event;
  Statement touch;
};

StoreWriter::StoreWriter(Database db, const StoreOptions& options)
    : database_(std::move(db)),
      db_(*database_.db),
      options_(options),
      st_(std::make_unique<Statements>(db_)) {}

StoreWriter::~StoreWriter() {
  // Statements must be finalized before the connection closes.
  st_.reset();
}

void StoreWriter::begin() {
  if (batch_open_) return;
  db_.exec("BEGIN IMMEDIATE", "starting a batch");
  batch_open_ = true;
  batch_start_ = std::chrono::steady_clock::now();
  batch_samples_ = 0;
}

void StoreWriter::commit() {
  if (!batch_open_) return;
  if (session_id_ != 0) {
    st_->touch.bind(1, utcNow()).bind(2, session_id_).run("recording the session's activity");
  }
  const auto t0 = std::chrono::steady_clock::now();
  db_.exec("COMMIT", "committing samples");
  const double commit_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  batch_open_ = false;
  stats_.samples_committed += batch_samples_;
  stats_.commits += 1;
  if (commit_s > stats_.max_commit_s) stats_.max_commit_s = commit_s;
  if (options_.extra_commit_delay.count() > 0)
    std::this_thread::sleep_for(options_.extra_commit_delay);
  if (options_.on_commit) {
    CommitInfo info;
    info.trial_id = trial_id_;
    info.last_step = trial_last_step_;
    info.samples = batch_samples_;
    info.samples_total = stats_.samples_committed;
    info.commit_s = commit_s;
    options_.on_commit(info);
  }
  batch_samples_ = 0;
}

std::optional<std::int64_t> StoreWriter::apply(Record& r) {
  begin();
  switch (r.kind) {
    case Record::Kind::Sample:
      writeSample(r.sample);
      return std::nullopt;
    case Record::Kind::Frame:
      writeFrame(r.frame);
      return std::nullopt;
    case Record::Kind::Event:
      writeEvent(r.control->event);
      return std::nullopt;
    case Record::Kind::Overflow:
      writeOverflow(r.control->overflow);
      return std::nullopt;
    case Record::Kind::EndTrial:
      endTrial(r.control->result);
      return std::nullopt;
    case Record::Kind::BeginSession:
      beginSession(*r.control);
      break;
    case Record::Kind::BeginTrial:
      beginTrial(*r.control);
      break;
    case Record::Kind::EndSession:
      endSession(r.control->status);
      break;
    case Record::Kind::Abandon:
      abandon(r.control->status);
      break;
    case Record::Kind::Flush:
      break;
  }
  // The rest are durable before their caller hears back.
  commit();
  return r.kind == Record::Kind::BeginSession ? session_id_
         : r.kind == Record::Kind::BeginTrial ? trial_id_
                                              : 0;
}

std::int64_t StoreWriter::studyId(const protocols::SessionInfo& s) {
  Statement ins(db_, "INSERT OR IGNORE INTO studies (name, version) VALUES (?1, ?2)");
  ins.bind(1, s.study).bind(2, s.study_version).run("recording the study");
  Statement q(db_, "SELECT study_id FROM studies WHERE name = ?1 AND version = ?2");
  q.bind(1, s.study).bind(2, s.study_version);
  q.step("reading the study");
  return q.columnInt(0);
}

std::int64_t StoreWriter::subjectId(std::int64_t study, const protocols::SessionInfo& s) {
  nlohmann::ordered_json fields = nlohmann::ordered_json::object();
  for (const auto& [k, v] : s.subject_fields) fields[k] = v;
  const std::string fields_json = fields.dump();
  Statement ins(db_, "INSERT OR IGNORE INTO subjects (study_id, code) VALUES (?1, ?2)");
  ins.bind(1, study).bind(2, s.subject).run("recording the subject");
  Statement upd(db_, "UPDATE subjects SET fields_json = ?1 WHERE study_id = ?2 AND code = ?3");
  upd.bind(1, fields_json).bind(2, study).bind(3, s.subject).run("recording the subject");
  Statement q(db_, "SELECT subject_id FROM subjects WHERE study_id = ?1 AND code = ?2");
  q.bind(1, study).bind(2, s.subject);
  q.step("reading the subject");
  return q.columnInt(0);
}

void StoreWriter::beginSession(Control& c) {
  const protocols::SessionInfo& s = c.session;
  const std::int64_t study = studyId(s);
  const std::int64_t subject = subjectId(study, s);
  nlohmann::ordered_json fields = nlohmann::ordered_json::object();
  for (const auto& [k, v] : s.subject_fields) fields[k] = v;
  Statement ins(db_, kInsertSession);
  ins.bind(1, c.session_uuid).bind(2, study).bind(3, subject).bind(4, s.session_number);
  ins.bind(5, fields.dump()).bind(6, s.protocol_path).bind(7, s.protocol_text);
  ins.bind(8, s.protocol_sha256).bind(9, s.app_version).bind(10, s.git_revision);
  ins.bind(11, std::to_string(s.seed)).bind(12, s.schedule_json.empty() ? "[]" : s.schedule_json);
  ins.bind(13, s.host).bind(14, s.display_width).bind(15, s.display_height);
  ins.bind(16, s.refresh_hz).bind(17, s.input_source).bind(18, s.input_device_name);
  ins.bind(19, s.input_device_id).bind(20, s.mode).bind(21, s.started_utc);
  ins.bind(22, s.started_utc).run("recording the session");
  session_id_ = db_.lastInsertId();
  last_session_id_ = session_id_;
}

void StoreWriter::beginTrial(Control& c) {
  const TrialRow& t = c.trial;
  const protocols::TrialInfo& i = t.info;
  const sim::TrialConfig& k = i.config;
  Statement ins(db_, kInsertTrial);
  ins.bind(1, session_id_).bind(2, i.index).bind(3, i.block).bind(4, i.block_name);
  ins.bind(5, i.practice ? 1 : 0).bind(6, i.repetition).bind(7, i.condition_name);
  ins.bind(8, orEmptyObject(i.condition_json)).bind(9, t.config_json).bind(10, t.plant);
  ins.bind(11, t.actuation).bind(12, t.mv_unit).bind(13, k.model_subject ? 1 : 0);
  ins.bind(14, k.dt).bind(15, k.duration).bind(16, k.visual_delay).bind(17, t.interpolation);
  ins.bind(18, k.reaction_delay).bind(19, t.kernel).bind(20, k.mapping.gain);
  ins.bind(21, k.mapping.dead_zone).bind(22, k.actuator.sampling_period);
  ins.bind(23, k.actuator.quantum).bind(24, t.saturation).bind(25, k.actuator.motor_delay);
  ins.bind(26, k.motor_noise).bind(27, k.noise_period).bind(28, t.seed);
  for (int g = 0; g < 6; ++g) ins.bind(29 + g, t.gains[g]);
  ins.bind(35, i.started_utc).run("recording the trial");
  trial_id_ = db_.lastInsertId();

  Statement param(db_,
                  "INSERT INTO trial_params (trial_id, name, value, unit) VALUES (?1, ?2, ?3, ?4)");
  for (const TrialParam& p : t.params) {
    param.bind(1, trial_id_).bind(2, p.name).bind(3, p.value).bind(4, p.unit);
    param.run("recording the trial's parameters");
  }
  trial_samples_ = 0;
  trial_last_step_ = -1;
  trial_last_t_.reset();
  column_of_state_ = t.column_of_state;
  // Bindings survive a reset: the state columns this plant lacks stay NULL for the trial.
  for (int p = kFirstStateParam; p < kFirstPerceivedParam + 6; ++p) st_->sample.bindNull(p);
  st_->sample.bind(1, trial_id_);
}

void StoreWriter::writeSample(const SampleRow& s) {
  Statement& q = st_->sample;
  q.bind(2, s.step).bind(3, s.t).bind(4, s.input).bind(5, s.mv_cmd).bind(6, s.mv);
  for (int i = 0; i < s.width; ++i) q.bind(kFirstStateParam + column_of_state_[i], s.state[i]);
  for (int i = 0; i < s.shown_width; ++i) {
    q.bind(kFirstPerceivedParam + column_of_state_[i], s.displayed[i]);
  }
  q.run("writing samples");
  ++batch_samples_;
  ++trial_samples_;
  trial_last_step_ = s.step;
  trial_last_t_ = s.t;
}

void StoreWriter::writeFrame(const protocols::FrameRecord& f) {
  Statement& q = bindOwner(st_->frame, session_id_, trial_id_);
  q.bind(3, f.index).bind(4, f.present_s).bind(5, f.sim_time_shown).bind(6, f.interval_s);
  q.bind(7, f.dropped ? 1 : 0).run("writing frames");
}

void StoreWriter::writeEvent(const protocols::EventRecord& e) {
  Statement& q = bindOwner(st_->event, session_id_, trial_id_);
  q.bind(3, e.t).bind(4, e.kind).bind(5, orEmptyObject(e.payload_json)).run("writing an event");
}

void StoreWriter::writeOverflow(const OverflowNotice& n) {
  nlohmann::ordered_json p;
  p["dropped_samples"] = n.samples;
  p["dropped_frames"] = n.frames;
  if (n.samples > 0) {
    p["first_step"] = n.first_step;
    p["last_step"] = n.last_step;
  }
  writeEvent({n.first_t, "queue_overflow", p.dump()});
  if (trial_id_ != 0) {
    Statement t(db_,
                "UPDATE trials SET dropped_samples = dropped_samples + ?1 WHERE trial_id = ?2");
    t.bind(1, n.samples).bind(2, trial_id_).run("counting dropped samples");
  }
  Statement s(db_,
              "UPDATE sessions SET dropped_samples = dropped_samples + ?1, dropped_frames = "
              "dropped_frames + ?2 WHERE session_id = ?3");
  s.bind(1, n.samples).bind(2, n.frames).bind(3, session_id_).run("counting dropped samples");
}

void StoreWriter::endTrial(const protocols::TrialResult& r) {
  Statement q(db_,
              "UPDATE trials SET status = 'ended', outcome = ?1, survival_s = ?2, reason = ?3, "
              "ended_utc = ?4, end_t = ?5, n_samples = ?6 WHERE trial_id = ?7");
  q.bind(1, r.outcome).bind(2, r.survival_s).bind(3, r.reason).bind(4, r.ended_utc);
  q.bind(5, trial_last_t_).bind(6, trial_samples_).bind(7, trial_id_).run("ending the trial");
  if (r.reaction) insertReactionTrial(db_, reactionTrialRow(trial_id_, *r.reaction));
  trial_id_ = 0;
}

void StoreWriter::endSession(const std::string& status) {
  Statement q(db_,
              "UPDATE sessions SET status = ?1, ended_utc = ?2, last_activity_utc = ?2 WHERE "
              "session_id = ?3");
  q.bind(1, status).bind(2, utcNow()).bind(3, session_id_).run("ending the session");
  session_id_ = 0;
}

void StoreWriter::abandon(const std::string& reason) {
  if (trial_id_ != 0) {
    Statement q(db_,
                "UPDATE trials SET status = 'interrupted', outcome = 'interrupted', reason = ?1, "
                "ended_utc = ?2, end_t = ?3, n_samples = ?4 WHERE trial_id = ?5");
    q.bind(1, reason).bind(2, utcNow()).bind(3, trial_last_t_).bind(4, trial_samples_);
    q.bind(5, trial_id_).run("closing the trial");
    trial_id_ = 0;
  }
  if (session_id_ != 0) {
    Statement q(db_,
                "UPDATE sessions SET status = 'interrupted', status_reason = ?1, ended_utc = ?2 "
                "WHERE session_id = ?3");
    q.bind(1, reason).bind(2, utcNow()).bind(3, session_id_).run("closing the session");
    session_id_ = 0;
  }
}

void StoreWriter::recordFailure(const std::string& message) noexcept {
  try {
    if (batch_open_) {
      batch_open_ = false;
      db_.exec("ROLLBACK", "rolling back the failed batch");
    }
  } catch (const DatabaseError&) {
    // SQLite may already have rolled back (a failed COMMIT on a full disk does).
  }
  // The session being written, even when the failed batch had already ended its trial or
  // itself (their ids are cleared before the batch commits).
  const std::int64_t session = session_id_ != 0 ? session_id_ : last_session_id_;
  try {
    Transaction tx(db_);
    if (session != 0) {
      Statement t(db_,
                  "UPDATE trials SET status = 'interrupted', outcome = 'interrupted', reason = ?1, "
                  "ended_utc = ?2, end_t = (SELECT max(s.t) FROM samples s WHERE s.trial_id = "
                  "trials.trial_id), n_samples = (SELECT count(*) FROM samples s WHERE "
                  "s.trial_id = trials.trial_id) WHERE session_id = ?3 AND status = 'running'");
      t.bind(1, message).bind(2, utcNow()).bind(3, session).run("recording the failure");
      Statement q(db_,
                  "UPDATE sessions SET status = 'failed', status_reason = ?1, ended_utc = ?2 "
                  "WHERE session_id = ?3 AND status = 'running'");
      q.bind(1, message).bind(2, utcNow()).bind(3, session).run("recording the failure");
    }
    tx.commit("recording the failure");
  } catch (const std::exception&) {
    // Nothing more can be written; recovery marks the rows when the file is next opened.
  }
  trial_id_ = 0;
  session_id_ = 0;
}

}  // namespace balance::data
