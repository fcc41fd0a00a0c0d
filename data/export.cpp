#include "data/export.h"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <type_traits>

#include "data/trial_summary.h"

namespace balance::data {

namespace {

using Json = nlohmann::ordered_json;

// Columns that identify the sample's trial (repeated on every sample row).
const std::vector<std::string> kIdentity = {
    "study",    "subject", "session_id", "session_number", "block",    "block_name",
    "trial_id", "trial",   "practice",   "repetition",     "condition"};
// The trial's condition as typed columns (then Px..Dphi, then param_<name>).
const std::vector<std::string> kCondition = {
    "plant",       "actuation",      "mv_unit",         "model_subject", "dt",
    "duration",    "reaction_delay", "kernel",          "visual_delay",  "visual_interpolation",
    "input_gain",  "dead_zone",      "sampling_period", "quantum",       "saturation",
    "motor_delay", "motor_noise",    "noise_period",    "seed"};
const std::vector<std::string> kOutcome = {"status",          "outcome",     "survival_s",
                                           "reason",          "end_t",       "n_samples",
                                           "dropped_samples", "started_utc", "ended_utc"};

std::vector<std::string> conditionColumns(const std::vector<std::string>& params) {
  std::vector<std::string> c = kCondition;
  for (const char* g : kGainColumns) c.emplace_back(g);
  for (const std::string& p : params) c.push_back("param_" + p);
  return c;
}

void mkdirs(const std::string& dir) {
  std::string partial;
  std::size_t pos = 0;
  while (pos != std::string::npos) {
    pos = dir.find('/', pos + 1);
    partial = dir.substr(0, pos);
    if (partial.empty()) continue;
    if (::mkdir(partial.c_str(), 0755) != 0 && errno != EEXIST) {
      throw ExportError("cannot create directory '" + partial + "': " + std::strerror(errno));
    }
  }
  struct stat st {};
  if (::stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) {
    throw ExportError("'" + dir + "' is not a directory");
  }
}

// kIdentity's cells; the trials table has the session's uuid after its id.
void writeIdentity(TableWriter& w, const SessionRecord& s, const TrialRecord& t,
                   bool with_uuid = false) {
  w.text(s.study);
  w.text(s.subject);
  w.integer(s.id);
  if (with_uuid) w.text(s.uuid);
  w.integer(s.session_number);
  w.integer(t.block);
  w.text(t.block_name);
  w.integer(t.id);
  w.integer(t.index);
  w.integer(t.practice ? 1 : 0);
  w.integer(t.repetition);
  w.text(t.condition_name);
}

void writeCondition(TableWriter& w, const TrialRecord& t, const std::vector<std::string>& params) {
  w.text(t.plant);
  w.text(t.actuation);
  w.text(t.mv_unit);
  w.integer(t.model_subject ? 1 : 0);
  w.number(t.dt);
  w.number(t.duration);
  w.number(t.reaction_delay);
  w.text(t.kernel);
  w.number(t.visual_delay);
  w.text(t.visual_interpolation);
  w.number(t.input_gain);
  w.number(t.dead_zone);
  w.number(t.sampling_period);
  w.number(t.quantum);
  w.number(t.saturation);
  w.number(t.motor_delay);
  w.number(t.motor_noise);
  w.number(t.noise_period);
  w.text(t.seed);
  for (const auto& g : t.gains) w.number(g);
  for (const std::string& name : params) {
    const auto it = std::find_if(t.params.begin(), t.params.end(),
                                 [&](const TrialParam& p) { return p.name == name; });
    if (it != t.params.end()) {
      w.number(it->value);
    } else {
      w.missing();
    }
  }
}

// The exported columns' names (a table's own row id stays out).
template <typename Row>
std::vector<std::string> exportedNames(std::span<const RowColumn<Row>> columns) {
  std::vector<std::string> names;
  for (const auto& c : columns) {
    if (c.exported) names.emplace_back(c.name);
  }
  return names;
}

// One row's exported cells, in column order.
template <typename Row>
void writeRow(TableWriter& w, std::span<const RowColumn<Row>> columns, const Row& row) {
  for (const auto& c : columns) {
    if (!c.exported) continue;
    std::visit(
        [&](auto field) {
          const auto& v = row.*field;
          using T = std::remove_cvref_t<decltype(v)>;
          if constexpr (std::is_same_v<T, std::optional<std::int64_t>>) {
            if (v) {
              w.integer(*v);
            } else {
              w.missing();
            }
          } else if constexpr (std::is_same_v<T, std::int64_t> || std::is_same_v<T, int>) {
            w.integer(v);
          } else if constexpr (std::is_same_v<T, double> ||
                               std::is_same_v<T, std::optional<double>>) {
            w.number(v);
          } else if constexpr (std::is_same_v<T, std::string>) {
            w.text(v);
          } else if constexpr (std::is_same_v<T, std::optional<std::string>>) {
            w.textOrMissing(v);
          } else {
            static_assert(std::is_same_v<T, bool>);
            w.integer(v ? 1 : 0);
          }
        },
        c.field);
  }
  w.endRow();
}

std::string ext(TableFormat f) {
  return f == TableFormat::Csv ? ".csv" : ".jsonl";
}

Json parsedOr(const std::string& text, Json fallback) {
  try {
    return Json::parse(text);
  } catch (const Json::parse_error&) {
    return fallback;
  }
}

Json sessionJson(const SessionRecord& s, const std::vector<TrialRecord>& trials) {
  Json j;
  j["session_id"] = s.id;
  j["uuid"] = s.uuid;
  j["study"] = s.study;
  j["study_version"] = s.study_version;
  j["subject"] = s.subject;
  j["subject_fields"] = parsedOr(s.subject_fields_json, Json::object());
  j["session_number"] = s.session_number;
  j["status"] = s.status;
  j["status_reason"] = s.status_reason;
  j["started_utc"] = s.started_utc;
  j["ended_utc"] = s.ended_utc ? Json(*s.ended_utc) : Json(nullptr);
  j["last_activity_utc"] = s.last_activity_utc;
  j["app_version"] = s.app_version;
  j["git_revision"] = s.git_revision;
  j["seed"] = s.seed;
  j["host"] = s.host;
  j["mode"] = s.mode;
  j["display"] = {
      {"width_px", s.display_width}, {"height_px", s.display_height}, {"refresh_hz", s.refresh_hz}};
  j["input"] = {{"source", s.input_source},
                {"device_name", s.input_device_name},
                {"device_id", s.input_device_id}};
  j["dropped_samples"] = s.dropped_samples;
  j["dropped_frames"] = s.dropped_frames;
  j["protocol"] = {
      {"path", s.protocol_path}, {"sha256", s.protocol_sha256}, {"text", s.protocol_text}};
  j["schedule"] = parsedOr(s.schedule_json, Json(s.schedule_json));
  Json ids = Json::array();
  for (const TrialRecord& t : trials) {
    if (t.session_id == s.id) ids.push_back(t.id);
  }
  j["trial_ids"] = ids;
  return j;
}

}  // namespace

std::vector<std::string> sampleColumns(const std::vector<std::string>& params) {
  std::vector<std::string> c = kIdentity;
  for (const std::string& x : conditionColumns(params)) c.push_back(x);
  for (const char* x : {"step", "t", "input", "mv_cmd", "mv"}) c.emplace_back(x);
  for (const char* x : kStateColumns) c.emplace_back(x);
  for (const char* x : kStateColumns) c.push_back(std::string("perceived_") + x);
  return c;
}

std::vector<std::string> trialColumns(const std::vector<std::string>& params) {
  std::vector<std::string> c = kIdentity;
  c.insert(c.begin() + 3, "session_uuid");
  c.emplace_back("condition_json");
  for (const std::string& x : conditionColumns(params)) c.push_back(x);
  c.emplace_back("config_json");
  for (const std::string& x : kOutcome) c.push_back(x);
  for (const char* x : kStateColumns) c.push_back(std::string("rms_") + x);
  for (const char* x : {"input_mean", "input_sd", "mv_mean", "mv_sd"}) c.emplace_back(x);
  return c;
}

ExportReport exportDatabase(TrialReader& reader, const std::string& db_path,
                            const ExportOptions& o) {
  mkdirs(o.out_dir);
  ExportReport report;
  reader.beginSnapshot();
  const std::vector<TrialRecord> trials = reader.trials(o.selection);
  std::map<std::int64_t, SessionRecord> sessions;
  const bool everything = !o.selection.session && o.selection.trial_ranges.empty();
  const bool whole_session = o.selection.session && o.selection.trial_ranges.empty();
  for (const SessionRecord& s : reader.sessions()) {
    const bool has_trials = std::any_of(trials.begin(), trials.end(),
                                        [&](const TrialRecord& t) { return t.session_id == s.id; });
    if (everything || has_trials || (whole_session && *o.selection.session == s.id)) {
      sessions[s.id] = s;
    }
  }
  std::set<std::string> param_set;
  for (const TrialRecord& t : trials) {
    for (const TrialParam& p : t.params) param_set.insert(p.name);
  }
  const std::vector<std::string> params(param_set.begin(), param_set.end());
  const std::string dir = o.out_dir + "/";

  TableWriter samples(dir + "samples" + ext(o.format), o.format, sampleColumns(params));
  std::vector<TrialSummary> summaries;
  for (const TrialRecord& t : trials) {
    const SessionRecord& s = sessions.at(t.session_id);
    writeIdentity(samples, s, t);
    writeCondition(samples, t, params);
    const TableWriter::Fragment prefix = samples.takeFragment();
    TrialSummary sum;
    reader.forEachSample(t.id, [&](const StoredSample& x) {
      samples.append(prefix);
      samples.integer(x.step);
      samples.number(x.t);
      samples.number(x.input);
      samples.number(x.mv_cmd);
      samples.number(x.mv);
      for (int c = 0; c < 6; ++c) {
        if (x.has_state[c]) {
          samples.number(x.state[c]);
        } else {
          samples.missing();
        }
      }
      for (int c = 0; c < 6; ++c) {
        if (x.has_perceived[c]) {
          samples.number(x.perceived[c]);
        } else {
          samples.missing();
        }
      }
      samples.endRow();
      sum.add(x);
    });
    summaries.push_back(sum);
  }
  samples.close();
  report.samples = samples.rows();
  report.files.push_back(samples.path());

  TableWriter tw(dir + "trials" + ext(o.format), o.format, trialColumns(params));
  for (std::size_t i = 0; i < trials.size(); ++i) {
    const TrialRecord& t = trials[i];
    const SessionRecord& s = sessions.at(t.session_id);
    writeIdentity(tw, s, t, true);
    tw.text(t.condition_json);
    writeCondition(tw, t, params);
    tw.text(t.config_json);
    tw.text(t.status);
    tw.textOrMissing(t.outcome);
    tw.number(t.survival_s);
    tw.text(t.reason);
    tw.number(t.end_t);
    if (t.n_samples) {
      tw.integer(*t.n_samples);
    } else {
      tw.integer(summaries[i].samples);  // a running trial: what is logged so far
    }
    tw.integer(t.dropped_samples);
    tw.text(t.started_utc);
    tw.textOrMissing(t.ended_utc);
    for (int c = 0; c < 6; ++c) tw.number(summaries[i].rms(c));
    tw.number(summaries[i].input.mean());
    tw.number(summaries[i].input.sd());
    tw.number(summaries[i].mv.mean());
    tw.number(summaries[i].mv.sd());
    tw.endRow();
  }
  tw.close();
  report.files.push_back(tw.path());

  TableWriter ev(dir + "events" + ext(o.format), o.format, exportedNames(eventColumns()));
  TableWriter fr(dir + "frames" + ext(o.format), o.format, exportedNames(frameColumns()));
  std::set<std::int64_t> trial_ids;
  for (const TrialRecord& t : trials) trial_ids.insert(t.id);
  const bool whole_sessions = o.selection.trial_ranges.empty();
  const auto keep = [&](const std::optional<std::int64_t>& trial) {
    return trial ? trial_ids.count(*trial) > 0 : whole_sessions;
  };
  for (const auto& [id, s] : sessions) {
    for (const EventRow& e : reader.events(id)) {
      if (keep(e.trial_id)) writeRow(ev, eventColumns(), e);
    }
    for (const FrameRow& f : reader.frames(id)) {
      if (keep(f.trial_id)) writeRow(fr, frameColumns(), f);
    }
  }
  ev.close();
  fr.close();
  report.events = ev.rows();
  report.frames = fr.rows();
  report.files.push_back(ev.path());
  report.files.push_back(fr.path());

  // The trials' stored identifications (analyze identify; none in a version-1 file).
  TableWriter idw(dir + "identifications" + ext(o.format), o.format,
                  exportedNames(identificationColumns()));
  std::vector<std::int64_t> ids;
  for (const TrialRecord& t : trials) ids.push_back(t.id);
  for (const IdentificationRow& r : reader.identifications(ids))
    writeRow(idw, identificationColumns(), r);
  idw.close();
  report.identifications = idw.rows();
  report.files.push_back(idw.path());

  Json meta;
  meta["database"] = db_path;
  meta["schema_version"] = kSchemaVersion;
  meta["exported_utc"] = utcNow();
  meta["sessions"] = Json::array();
  for (const auto& [id, s] : sessions) meta["sessions"].push_back(sessionJson(s, trials));
  reader.endSnapshot();
  const std::string meta_path = dir + "sessions.json";
  AtomicFile mf(meta_path);
  const std::string text = meta.dump(2) + "\n";
  std::fwrite(text.data(), 1, text.size(), mf.file());
  mf.commit();
  report.files.push_back(meta_path);
  report.sessions = static_cast<int>(sessions.size());
  report.trials = static_cast<int>(trials.size());
  return report;
}

}  // namespace balance::data
