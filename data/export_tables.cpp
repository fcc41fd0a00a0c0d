#include "data/export_tables.h"
#include "data/identifications.h"
#include "data/reaction_trials.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <type_traits>

#include "data/export.h"

namespace balance::data {

namespace {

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
void writeRow(TableSink& w, std::span<const RowColumn<Row>> columns, const Row& row) {
  for (const auto& c : columns) {
    if (!c.exported) continue;
    visitField(row, c, [&](const auto& v) {
      using T = std::remove_cvref_t<decltype(v)>;
      if constexpr (std::is_same_v<T, std::optional<std::int64_t>>) {
        w.integer(v);
      } else if constexpr (std::is_same_v<T, std::int64_t> || std::is_same_v<T, int>) {
        w.integer(static_cast<std::int64_t>(v));
      } else if constexpr (std::is_same_v<T, double> || std::is_same_v<T, std::optional<double>>) {
        w.number(v);
      } else if constexpr (std::is_same_v<T, std::string>) {
        w.text(v);
      } else if constexpr (std::is_same_v<T, std::optional<std::string>>) {
        w.textOrMissing(v);
      } else {
        static_assert(std::is_same_v<T, bool>);
        w.integer(std::int64_t{v ? 1 : 0});
      }
    });
  }
  w.endRow();
}

// Opens the table `name` with its columns' header, writes every row `fill` hands to the
// `write(row)` it is given, and closes it; returns how many rows were written.
template <typename Row, typename Fill>
std::int64_t writeTable(TableDestination& dest, const char* name,
                        std::span<const RowColumn<Row>> columns, const Fill& fill) {
  TableSink& sink = dest.open(name, exportedNames(columns));
  std::int64_t n = 0;
  fill([&](const Row& row) {
    writeRow(sink, columns, row);
    ++n;
  });
  dest.close(name);
  return n;
}

}  // namespace

void writeTrialsTable(const ExportPlan& plan, const std::vector<TrialSummary>& summaries,
                      TableDestination& dest) {
  TableSink& tw = dest.open("trials", trialColumns(plan.params));
  for (std::size_t i = 0; i < plan.trials.size(); ++i) {
    const TrialRecord& t = plan.trials[i];
    const SessionRecord& s = plan.sessions.at(t.session_id);
    writeIdentity(tw, s, t, true);
    tw.text(t.condition_json);
    writeCondition(tw, t, plan.params);
    tw.text(t.config_json);
    tw.text(t.status);
    tw.textOrMissing(t.outcome);
    tw.number(t.survival_s);
    tw.text(t.reason);
    tw.number(t.end_t);
    tw.integer(t.n_samples ? *t.n_samples : summaries[i].samples);  // running: logged so far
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
  dest.close("trials");
}

ExportPlan planExport(TrialReader& reader, const TrialSelection& sel) {
  ExportPlan plan;
  plan.trials = reader.trials(sel);
  const bool everything = !sel.session && sel.trial_ranges.empty();
  const bool whole_session = sel.session && sel.trial_ranges.empty();
  plan.whole_sessions = sel.trial_ranges.empty();
  for (const SessionRecord& s : reader.sessions()) {
    const bool has_trials = std::any_of(plan.trials.begin(), plan.trials.end(),
                                        [&](const TrialRecord& t) { return t.session_id == s.id; });
    if (everything || has_trials || (whole_session && *sel.session == s.id)) {
      plan.sessions[s.id] = s;
    }
  }
  std::set<std::string> names;
  for (const TrialRecord& t : plan.trials) {
    for (const TrialParam& p : t.params) names.insert(p.name);
    if (t.n_samples) {
      plan.planned_samples += *t.n_samples;
    } else if (t.end_t && t.dt > 0) {
      plan.planned_samples += static_cast<std::int64_t>(std::llround(*t.end_t / t.dt)) + 1;
    }
  }
  plan.params.assign(names.begin(), names.end());
  return plan;
}

void writeIdentity(TableSink& w, const SessionRecord& s, const TrialRecord& t, bool with_uuid) {
  w.text(s.study);
  w.text(s.subject);
  w.integer(s.id);
  if (with_uuid) w.text(s.uuid);
  w.integer(std::int64_t{s.session_number});
  w.integer(std::int64_t{t.block});
  w.text(t.block_name);
  w.integer(t.id);
  w.integer(std::int64_t{t.index});
  w.integer(std::int64_t{t.practice ? 1 : 0});
  w.integer(std::int64_t{t.repetition});
  w.text(t.condition_name);
}

void writeCondition(TableSink& w, const TrialRecord& t, const std::vector<std::string>& params) {
  w.text(t.plant);
  w.text(t.actuation);
  w.text(t.mv_unit);
  w.integer(std::int64_t{t.model_subject ? 1 : 0});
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

std::vector<std::string> sessionTableColumns() {
  return exportedNames(sessionColumns());
}

TablesWritten writeTables(TrialReader& reader, const ExportPlan& plan,
                          const std::vector<TrialSummary>& summaries, TableDestination& dest,
                          bool sessions_table) {
  writeTrialsTable(plan, summaries, dest);

  std::set<std::int64_t> trial_ids;
  for (const TrialRecord& t : plan.trials) trial_ids.insert(t.id);
  const auto keep = [&](const std::optional<std::int64_t>& trial) {
    return trial ? trial_ids.count(*trial) > 0 : plan.whole_sessions;
  };
  const std::vector<std::int64_t> ids(trial_ids.begin(), trial_ids.end());
  TablesWritten n;
  n.events = writeTable(dest, "events", eventColumns(), [&](const auto& write) {
    for (const auto& [id, s] : plan.sessions) {
      for (const EventRow& e : reader.events(id)) {
        if (keep(e.trial_id)) write(e);
      }
    }
  });
  n.frames = writeTable(dest, "frames", frameColumns(), [&](const auto& write) {
    for (const auto& [id, s] : plan.sessions) {
      for (const FrameRow& f : reader.frames(id)) {
        if (keep(f.trial_id)) write(f);
      }
    }
  });
  // The trials' stored identifications (analyze identify; none in a version-1 file).
  n.identifications =
      writeTable(dest, "identifications", identificationColumns(), [&](const auto& write) {
        for (const IdentificationRow& r : reader.identifications(ids)) write(r);
      });
  // The reaction-time trials' own columns (protocols/reaction.h; none before version 3).
  n.reaction_trials =
      writeTable(dest, "reaction_trials", reactionTrialColumns(), [&](const auto& write) {
        for (const ReactionTrialRow& r : reader.reactionTrials(ids)) write(r);
      });
  if (sessions_table) {
    writeTable(dest, "sessions", sessionColumns(), [&](const auto& write) {
      for (const auto& [id, s] : plan.sessions) write(s);
    });
  }
  return n;
}

}  // namespace balance::data
