#include "data/trial_reader.h"

#include <cmath>

namespace balance::data {

namespace {

constexpr const char* kSessionColumns =
    "s.session_id, s.uuid, st.name, st.version, sj.code, s.subject_fields_json, "
    "s.session_number, s.protocol_path, s.protocol_text, s.protocol_sha256, s.app_version, "
    "s.git_revision, s.seed, s.schedule_json, s.host, s.display_width, s.display_height, "
    "s.refresh_hz, s.input_source, s.input_device_name, s.input_device_id, s.mode, "
    "s.started_utc, s.ended_utc, s.last_activity_utc, s.status, s.status_reason, "
    "s.dropped_samples, s.dropped_frames FROM sessions s JOIN studies st USING (study_id) "
    "JOIN subjects sj USING (subject_id)";

constexpr const char* kTrialColumns =
    "trial_id, session_id, trial_index, block, repetition, block_name, practice, "
    "condition_name, condition_json, config_json, plant, actuation, mv_unit, model_subject, dt, "
    "duration, visual_delay, visual_interpolation, reaction_delay, kernel, input_gain, "
    "dead_zone, sampling_period, quantum, saturation, motor_delay, motor_noise, noise_period, "
    "seed, Px, Dx, Ppsi, Dpsi, Pphi, Dphi, status, outcome, survival_s, reason, end_t, "
    "n_samples, dropped_samples, started_utc, ended_utc FROM trials";

std::optional<std::string> optText(const Statement& q, int i) {
  if (q.isNull(i)) return std::nullopt;
  return q.columnText(i);
}

SessionRecord readSession(const Statement& q) {
  SessionRecord s;
  int i = 0;
  s.id = q.columnInt(i++);
  s.uuid = q.columnText(i++);
  s.study = q.columnText(i++);
  s.study_version = q.columnText(i++);
  s.subject = q.columnText(i++);
  s.subject_fields_json = q.columnText(i++);
  s.session_number = static_cast<int>(q.columnInt(i++));
  s.protocol_path = q.columnText(i++);
  s.protocol_text = q.columnText(i++);
  s.protocol_sha256 = q.columnText(i++);
  s.app_version = q.columnText(i++);
  s.git_revision = q.columnText(i++);
  s.seed = q.columnText(i++);
  s.schedule_json = q.columnText(i++);
  s.host = q.columnText(i++);
  s.display_width = static_cast<int>(q.columnInt(i++));
  s.display_height = static_cast<int>(q.columnInt(i++));
  s.refresh_hz = q.columnDouble(i++);
  s.input_source = q.columnText(i++);
  s.input_device_name = q.columnText(i++);
  s.input_device_id = q.columnText(i++);
  s.mode = q.columnText(i++);
  s.started_utc = q.columnText(i++);
  s.ended_utc = optText(q, i++);
  s.last_activity_utc = q.columnText(i++);
  s.status = q.columnText(i++);
  s.status_reason = q.columnText(i++);
  s.dropped_samples = q.columnInt(i++);
  s.dropped_frames = q.columnInt(i++);
  return s;
}

TrialRecord readTrial(const Statement& q) {
  TrialRecord t;
  int i = 0;
  t.id = q.columnInt(i++);
  t.session_id = q.columnInt(i++);
  t.index = static_cast<int>(q.columnInt(i++));
  t.block = static_cast<int>(q.columnInt(i++));
  t.repetition = static_cast<int>(q.columnInt(i++));
  t.block_name = q.columnText(i++);
  t.practice = q.columnInt(i++) != 0;
  t.condition_name = q.columnText(i++);
  t.condition_json = q.columnText(i++);
  t.config_json = q.columnText(i++);
  t.plant = q.columnText(i++);
  t.actuation = q.columnText(i++);
  t.mv_unit = q.columnText(i++);
  t.model_subject = q.columnInt(i++) != 0;
  t.dt = q.columnDouble(i++);
  t.duration = q.columnDouble(i++);
  t.visual_delay = q.columnDouble(i++);
  t.visual_interpolation = q.columnText(i++);
  t.reaction_delay = q.columnDouble(i++);
  t.kernel = q.columnText(i++);
  t.input_gain = q.columnDouble(i++);
  t.dead_zone = q.columnDouble(i++);
  t.sampling_period = q.columnDouble(i++);
  t.quantum = q.columnDouble(i++);
  t.saturation = q.columnOptDouble(i++);
  t.motor_delay = q.columnDouble(i++);
  t.motor_noise = q.columnDouble(i++);
  t.noise_period = q.columnDouble(i++);
  t.seed = q.columnText(i++);
  for (auto& g : t.gains) g = q.columnOptDouble(i++);
  t.status = q.columnText(i++);
  t.outcome = optText(q, i++);
  t.survival_s = q.columnOptDouble(i++);
  t.reason = q.columnText(i++);
  t.end_t = q.columnOptDouble(i++);
  if (!q.isNull(i)) t.n_samples = q.columnInt(i);
  ++i;
  t.dropped_samples = q.columnInt(i++);
  t.started_utc = q.columnText(i++);
  t.ended_utc = optText(q, i++);
  return t;
}

}  // namespace

TrialReader::TrialReader(const std::string& path, OpenMode mode, const OpenOptions& options)
    : database_(openDatabase(path, mode, options)) {}

std::vector<SessionRecord> TrialReader::sessions() {
  Statement q(db(), std::string("SELECT ") + kSessionColumns + " ORDER BY s.session_id");
  std::vector<SessionRecord> out;
  while (q.step("reading sessions")) out.push_back(readSession(q));
  return out;
}

std::optional<SessionRecord> TrialReader::session(std::int64_t id) {
  Statement q(db(), std::string("SELECT ") + kSessionColumns + " WHERE s.session_id = ?1");
  q.bind(1, id);
  if (!q.step("reading a session")) return std::nullopt;
  return readSession(q);
}

std::vector<TrialRecord> TrialReader::queryTrials(const std::string& where) {
  std::vector<TrialRecord> out;
  {
    Statement q(db(), std::string("SELECT ") + kTrialColumns + where +
                          " ORDER BY session_id, trial_index, trial_id");
    while (q.step("reading trials")) out.push_back(readTrial(q));
  }
  Statement p(db(), "SELECT name, value, unit FROM trial_params WHERE trial_id = ?1 ORDER BY name");
  for (TrialRecord& t : out) {
    p.bind(1, t.id);
    while (p.step("reading trial parameters")) {
      t.params.push_back({p.columnText(0), p.columnDouble(1), p.columnText(2)});
    }
    p.reset();
  }
  return out;
}

std::vector<TrialRecord> TrialReader::trials(const TrialSelection& sel) {
  std::string where;
  if (sel.session) where += " WHERE session_id = " + std::to_string(*sel.session);
  if (!sel.trial_ranges.empty()) {
    where += where.empty() ? " WHERE (" : " AND (";
    for (std::size_t i = 0; i < sel.trial_ranges.size(); ++i) {
      where += (i ? " OR " : "") + std::string("trial_id BETWEEN ") +
               std::to_string(sel.trial_ranges[i].first) + " AND " +
               std::to_string(sel.trial_ranges[i].second);
    }
    where += ")";
  }
  return queryTrials(where);
}

std::optional<TrialRecord> TrialReader::trial(std::int64_t id) {
  auto v = queryTrials(" WHERE trial_id = " + std::to_string(id));
  if (v.empty()) return std::nullopt;
  return v.front();
}

void TrialReader::forEachSample(std::int64_t trial_id,
                                const std::function<void(const StoredSample&)>& f) {
  Statement q(db(),
              "SELECT step, t, input, mv_cmd, mv, x, psi, phi, x_dot, psi_dot, phi_dot, "
              "perceived_x, perceived_psi, perceived_phi, perceived_x_dot, perceived_psi_dot, "
              "perceived_phi_dot FROM samples WHERE trial_id = ?1 ORDER BY step");
  q.bind(1, trial_id);
  StoredSample s;
  while (q.step("reading samples")) {
    s.step = q.columnInt(0);
    // SQLite stores NaN as NULL.
    const auto value = [&](int i) { return q.isNull(i) ? std::nan("") : q.columnDouble(i); };
    s.t = value(1);
    s.input = value(2);
    s.mv_cmd = value(3);
    s.mv = value(4);
    for (int c = 0; c < 6; ++c) {
      s.has_state[c] = !q.isNull(5 + c);
      s.state[c] = s.has_state[c] ? q.columnDouble(5 + c) : 0.0;
      s.has_perceived[c] = !q.isNull(11 + c);
      s.perceived[c] = s.has_perceived[c] ? q.columnDouble(11 + c) : 0.0;
    }
    f(s);
  }
}

std::vector<EventRow> TrialReader::events(std::int64_t session_id) {
  Statement q(db(),
              "SELECT event_id, session_id, trial_id, t, kind, payload_json FROM events WHERE "
              "session_id = ?1 ORDER BY event_id");
  q.bind(1, session_id);
  std::vector<EventRow> out;
  while (q.step("reading events")) {
    EventRow e;
    e.id = q.columnInt(0);
    e.session_id = q.columnInt(1);
    if (!q.isNull(2)) e.trial_id = q.columnInt(2);
    e.t = q.columnDouble(3);
    e.kind = q.columnText(4);
    e.payload_json = q.columnText(5);
    out.push_back(e);
  }
  return out;
}

std::vector<FrameRow> TrialReader::frames(std::int64_t session_id) {
  Statement q(db(),
              "SELECT frame_id, session_id, trial_id, frame_index, present_s, sim_time_shown, "
              "interval_s, dropped FROM frames WHERE session_id = ?1 ORDER BY frame_id");
  q.bind(1, session_id);
  std::vector<FrameRow> out;
  while (q.step("reading frames")) {
    FrameRow f;
    f.id = q.columnInt(0);
    f.session_id = q.columnInt(1);
    if (!q.isNull(2)) f.trial_id = q.columnInt(2);
    f.index = q.columnInt(3);
    f.present_s = q.columnDouble(4);
    f.sim_time_shown = q.columnDouble(5);
    f.interval_s = q.columnDouble(6);
    f.dropped = q.columnInt(7) != 0;
    out.push_back(f);
  }
  return out;
}

void TrialReader::beginSnapshot() { db().exec("BEGIN", "starting a read"); }

void TrialReader::endSnapshot() { db().exec("COMMIT", "ending a read"); }

}  // namespace balance::data
