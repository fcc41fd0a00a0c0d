#include "data/trial_reader.h"

#include <cmath>
#include <type_traits>

namespace balance::data {

namespace {

using S = SessionRecord;
// The sessions table as the reader selects it and sessions.json and the export name its
// fields (display_* and input_* flattened): one list, read from kSessionsFrom, which gives the
// study's and the subject's names under these names.
constexpr RowColumn<S> kSessionColumns[] = {
    {"session_id", &S::id},
    {"uuid", &S::uuid},
    {"study", &S::study},
    {"study_version", &S::study_version},
    {"subject", &S::subject},
    {"subject_fields_json", &S::subject_fields_json},
    {"session_number", &S::session_number},
    {"status", &S::status},
    {"status_reason", &S::status_reason},
    {"started_utc", &S::started_utc},
    {"ended_utc", &S::ended_utc},
    {"last_activity_utc", &S::last_activity_utc},
    {"app_version", &S::app_version},
    {"git_revision", &S::git_revision},
    {"seed", &S::seed},
    {"host", &S::host},
    {"mode", &S::mode},
    {"display_width", &S::display_width},
    {"display_height", &S::display_height},
    {"refresh_hz", &S::refresh_hz},
    {"input_source", &S::input_source},
    {"input_device_name", &S::input_device_name},
    {"input_device_id", &S::input_device_id},
    {"dropped_samples", &S::dropped_samples},
    {"dropped_frames", &S::dropped_frames},
    {"protocol_path", &S::protocol_path},
    {"protocol_sha256", &S::protocol_sha256},
    {"protocol_text", &S::protocol_text},
    {"schedule_json", &S::schedule_json},
};
constexpr const char* kSessionsFrom =
    "FROM (SELECT s.*, st.name AS study, st.version AS study_version, sj.code AS subject "
    "FROM sessions s JOIN studies st USING (study_id) JOIN subjects sj USING (subject_id)) s";

// The trials table around its six gain columns (Px .. Dphi, kGainColumns, read in between).
using T = TrialRecord;
constexpr RowColumn<T> kTrialHead[] = {
    {"trial_id", &T::id},
    {"session_id", &T::session_id},
    {"trial_index", &T::index},
    {"block", &T::block},
    {"repetition", &T::repetition},
    {"block_name", &T::block_name},
    {"practice", &T::practice},
    {"condition_name", &T::condition_name},
    {"condition_json", &T::condition_json},
    {"config_json", &T::config_json},
    {"plant", &T::plant},
    {"actuation", &T::actuation},
    {"mv_unit", &T::mv_unit},
    {"model_subject", &T::model_subject},
    {"dt", &T::dt},
    {"duration", &T::duration},
    {"visual_delay", &T::visual_delay},
    {"visual_interpolation", &T::visual_interpolation},
    {"reaction_delay", &T::reaction_delay},
    {"kernel", &T::kernel},
    {"input_gain", &T::input_gain},
    {"dead_zone", &T::dead_zone},
    {"sampling_period", &T::sampling_period},
    {"quantum", &T::quantum},
    {"saturation", &T::saturation},
    {"motor_delay", &T::motor_delay},
    {"motor_noise", &T::motor_noise},
    {"noise_period", &T::noise_period},
    {"seed", &T::seed},
};
constexpr RowColumn<T> kTrialTail[] = {
    {"status", &T::status},
    {"outcome", &T::outcome},
    {"survival_s", &T::survival_s},
    {"reason", &T::reason},
    {"end_t", &T::end_t},
    {"n_samples", &T::n_samples},
    {"dropped_samples", &T::dropped_samples},
    {"started_utc", &T::started_utc},
    {"ended_utc", &T::ended_utc},
};

constexpr RowColumn<EventRow> kEventColumns[] = {
    {"event_id", &EventRow::id, false}, {"session_id", &EventRow::session_id},
    {"trial_id", &EventRow::trial_id},  {"t", &EventRow::t},
    {"kind", &EventRow::kind},          {"payload_json", &EventRow::payload_json},
};

constexpr RowColumn<FrameRow> kFrameColumns[] = {
    {"frame_id", &FrameRow::id, false},    {"session_id", &FrameRow::session_id},
    {"trial_id", &FrameRow::trial_id},     {"frame_index", &FrameRow::index},
    {"present_s", &FrameRow::present_s},   {"sim_time_shown", &FrameRow::sim_time_shown},
    {"interval_s", &FrameRow::interval_s}, {"dropped", &FrameRow::dropped},
};

// Column i of the current result row into its field (NULL leaves an optional empty).
template <typename Row>
void readField(const Statement& q, int i, const RowColumn<Row>& c, Row& row) {
  visitField(row, c, [&](auto& v) {
    using F = std::remove_reference_t<decltype(v)>;
    if constexpr (std::is_same_v<F, std::optional<std::int64_t>>) {
      if (!q.isNull(i)) v = q.columnInt(i);
    } else if constexpr (std::is_same_v<F, std::int64_t>) {
      v = q.columnInt(i);
    } else if constexpr (std::is_same_v<F, int>) {
      v = static_cast<int>(q.columnInt(i));
    } else if constexpr (std::is_same_v<F, double>) {
      v = q.columnDouble(i);
    } else if constexpr (std::is_same_v<F, std::optional<double>>) {
      v = q.columnOptDouble(i);
    } else if constexpr (std::is_same_v<F, std::string>) {
      v = q.columnText(i);
    } else if constexpr (std::is_same_v<F, std::optional<std::string>>) {
      if (!q.isNull(i)) v = q.columnText(i);
    } else {
      static_assert(std::is_same_v<F, bool>);
      v = q.columnInt(i) != 0;
    }
  });
}

// Columns `first`, `first + 1`, ... into `row`; returns the index after the last.
template <typename Row>
int readFields(const Statement& q, int first, std::span<const RowColumn<Row>> columns, Row& row) {
  for (const auto& c : columns) readField(q, first++, c, row);
  return first;
}

// Every row of `columns` the query tail (FROM ... WHERE session_id = ?1 ...) selects.
template <typename Row>
std::vector<Row> readRows(Db& db, std::span<const RowColumn<Row>> columns, const char* tail,
                          std::int64_t session_id, std::string_view doing) {
  Statement q(db, "SELECT " + selectList(columns) + " " + tail);
  q.bind(1, session_id);
  std::vector<Row> out;
  while (q.step(doing)) {
    Row r;
    readFields(q, 0, columns, r);
    out.push_back(std::move(r));
  }
  return out;
}

SessionRecord readSession(const Statement& q) {
  SessionRecord s;
  readFields(q, 0, sessionColumns(), s);
  return s;
}

TrialRecord readTrial(const Statement& q) {
  TrialRecord t;
  int i = readFields(q, 0, std::span<const RowColumn<T>>(kTrialHead), t);
  for (auto& g : t.gains) g = q.columnOptDouble(i++);
  readFields(q, i, std::span<const RowColumn<T>>(kTrialTail), t);
  return t;
}

std::string sessionsSelect() {
  return "SELECT " + selectList(sessionColumns()) + " " + kSessionsFrom;
}

std::string trialsSelect() {
  std::string gains;
  for (const char* g : kGainColumns) gains += std::string(g) + ", ";
  return "SELECT " + selectList(std::span<const RowColumn<T>>(kTrialHead)) + ", " + gains +
         selectList(std::span<const RowColumn<T>>(kTrialTail)) + " FROM trials";
}

}  // namespace

std::span<const RowColumn<SessionRecord>> sessionColumns() {
  return kSessionColumns;
}

std::span<const RowColumn<EventRow>> eventColumns() {
  return kEventColumns;
}

std::span<const RowColumn<FrameRow>> frameColumns() {
  return kFrameColumns;
}

TrialReader::TrialReader(const std::string& path, OpenMode mode, const OpenOptions& options)
    : database_(openDatabase(path, mode, options)) {}

std::vector<SessionRecord> TrialReader::sessions() {
  Statement q(db(), sessionsSelect() + " ORDER BY s.session_id");
  std::vector<SessionRecord> out;
  while (q.step("reading sessions")) out.push_back(readSession(q));
  return out;
}

std::optional<SessionRecord> TrialReader::session(std::int64_t id) {
  Statement q(db(), sessionsSelect() + " WHERE s.session_id = ?1");
  q.bind(1, id);
  if (!q.step("reading a session")) return std::nullopt;
  return readSession(q);
}

std::vector<TrialRecord> TrialReader::queryTrials(const std::string& where) {
  std::vector<TrialRecord> out;
  {
    Statement q(db(), trialsSelect() + where + " ORDER BY session_id, trial_index, trial_id");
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
    // SQLite stores NaN as NULL, and reads NULL as 0.0: only a 0.0 needs the type asked
    // (a third of the reading time went to asking every value's type).
    const auto present = [&](int i, double v) { return v != 0.0 || !q.isNull(i); };
    const auto value = [&](int i) {
      const double v = q.columnDouble(i);
      return present(i, v) ? v : std::nan("");
    };
    s.t = value(1);
    s.input = value(2);
    s.mv_cmd = value(3);
    s.mv = value(4);
    for (int c = 0; c < 6; ++c) {
      s.state[c] = q.columnDouble(5 + c);
      s.has_state[c] = present(5 + c, s.state[c]);
      s.perceived[c] = q.columnDouble(11 + c);
      s.has_perceived[c] = present(11 + c, s.perceived[c]);
    }
    f(s);
  }
}

std::vector<EventRow> TrialReader::events(std::int64_t session_id) {
  return readRows(db(), eventColumns(), "FROM events WHERE session_id = ?1 ORDER BY event_id",
                  session_id, "reading events");
}

std::vector<IdentificationRow> TrialReader::identifications(
    const std::vector<std::int64_t>& trial_ids) {
  std::vector<IdentificationRow> out;
  if (!hasIdentifications(db())) return out;
  const auto columns = identificationColumns();
  for (const std::int64_t id : trial_ids) {
    for (auto& r : readRows(db(), columns,
                            "FROM identifications WHERE trial_id = ?1 ORDER BY identification_id",
                            id, "reading identifications")) {
      out.push_back(std::move(r));
    }
  }
  return out;
}

std::vector<ReactionTrialRow> TrialReader::reactionTrials(
    const std::vector<std::int64_t>& trial_ids) {
  std::vector<ReactionTrialRow> out;
  if (!hasReactionTrials(db())) return out;
  for (const std::int64_t id : trial_ids) {
    for (auto& r :
         readRows(db(), reactionTrialColumns(), "FROM reaction_trials WHERE trial_id = ?1", id,
                  "reading reaction trials")) {
      out.push_back(std::move(r));
    }
  }
  return out;
}

std::vector<FrameRow> TrialReader::frames(std::int64_t session_id) {
  return readRows(db(), frameColumns(), "FROM frames WHERE session_id = ?1 ORDER BY frame_id",
                  session_id, "reading frames");
}

void TrialReader::beginSnapshot() {
  db().exec("BEGIN", "starting a read");
}

void TrialReader::endSnapshot() {
  db().exec("COMMIT", "ending a read");
}

}  // namespace balance::data
