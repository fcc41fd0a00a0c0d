#include "data/export.h"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>

#include "data/export_tables.h"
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

std::string ext(TableFormat f) {
  return f == TableFormat::Csv ? ".csv" : ".jsonl";
}

// One file per table in `dir`: <name>.csv or <name>.jsonl.
class TableFiles : public TableDestination {
 public:
  TableFiles(std::string dir, TableFormat format) : dir_(std::move(dir)), format_(format) {}
  TableSink& open(const std::string& name, std::vector<std::string> columns) override {
    open_[name] =
        std::make_unique<TableWriter>(dir_ + name + ext(format_), format_, std::move(columns));
    return *open_[name];
  }
  void close(const std::string& name) override {
    std::unique_ptr<TableWriter> w = std::move(open_.at(name));
    open_.erase(name);
    w->close();
    files_.push_back(w->path());
  }
  const std::vector<std::string>& files() const { return files_; }

 private:
  std::string dir_;
  TableFormat format_;
  std::map<std::string, std::unique_ptr<TableWriter>> open_;
  std::vector<std::string> files_;
};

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

std::vector<std::string> sampleColumns(const std::vector<std::string>& params,
                                       SampleLayout layout) {
  std::vector<std::string> c;
  if (layout == SampleLayout::Wide) {
    c = kIdentity;
    for (const std::string& x : conditionColumns(params)) c.push_back(x);
  } else {
    c.emplace_back("trial_id");
  }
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
  const ExportPlan plan = planExport(reader, o.selection);
  const std::string dir = o.out_dir + "/";

  TableWriter samples(dir + "samples" + ext(o.format), o.format,
                      sampleColumns(plan.params, o.layout));
  std::vector<TrialSummary> summaries;
  std::int64_t done = 0;
  for (const TrialRecord& t : plan.trials) {
    if (o.layout == SampleLayout::Wide) {
      writeIdentity(samples, plan.sessions.at(t.session_id), t);
      writeCondition(samples, t, plan.params);
    } else {
      samples.integer(t.id);
    }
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
      if (o.progress && ++done % kProgressEvery == 0) o.progress(done, plan.planned_samples);
    });
    summaries.push_back(sum);
  }
  samples.close();
  report.samples = samples.rows();
  report.files.push_back(samples.path());

  TableFiles tables(dir, o.format);
  const TablesWritten n = writeTables(reader, plan, summaries, tables, false);
  report.events = n.events;
  report.frames = n.frames;
  report.identifications = n.identifications;
  report.reaction_trials = n.reaction_trials;
  for (const std::string& f : tables.files()) report.files.push_back(f);

  Json meta;
  meta["database"] = db_path;
  meta["schema_version"] = kSchemaVersion;
  meta["exported_utc"] = utcNow();
  meta["sessions"] = Json::array();
  for (const auto& [id, s] : plan.sessions) meta["sessions"].push_back(sessionJson(s, plan.trials));
  reader.endSnapshot();
  const std::string meta_path = dir + "sessions.json";
  AtomicFile mf(meta_path);
  const std::string text = meta.dump(2) + "\n";
  std::fwrite(text.data(), 1, text.size(), mf.file());
  mf.commit();
  report.files.push_back(meta_path);
  report.sessions = static_cast<int>(plan.sessions.size());
  report.trials = static_cast<int>(plan.trials.size());
  if (o.progress) o.progress(done, plan.planned_samples);
  return report;
}

}  // namespace balance::data
