#include "app/subject_trials.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "app/cli_util.h"
#include "protocols/protocol_parser.h"
#include "protocols/staircase.h"
#include "protocols/trial_keys.h"

namespace balance::app {

namespace {

// A number at a dotted path of a JSON object ("mapping.gain"), if there is one.
std::optional<double> numberAt(const std::string& text, const std::string& path) {
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded()) return std::nullopt;
  const nlohmann::json* at = &j;
  std::size_t from = 0;
  while (from <= path.size()) {
    const std::size_t dot = std::min(path.find('.', from), path.size());
    const std::string key = path.substr(from, dot - from);
    if (!at->is_object() || !at->contains(key)) return std::nullopt;
    at = &(*at)[key];
    from = dot + 1;
  }
  if (!at->is_number()) return std::nullopt;
  return at->get<double>();
}

// Where the typed columns hold a trial key.
std::optional<double> typedColumn(const data::TrialRecord& t, const std::string& p) {
  if (p == "visual_delay") return t.visual_delay;
  if (p == "duration") return t.duration;
  if (p == "dt") return t.dt;
  if (p == "input.gain") return t.input_gain;
  if (p == "input.dead_zone") return t.dead_zone;
  if (p == "actuator.quantum") return t.quantum;
  if (p == "actuator.saturation") return t.saturation;
  if (p == "model.reaction_delay") return t.reaction_delay;
  if (p == "model.noise") return t.motor_noise;
  return std::nullopt;
}

std::string unitOf(const data::TrialRecord& t, const std::string& p) {
  const std::string bare = p.rfind("params.", 0) == 0 ? p.substr(7) : p;
  for (const auto& q : t.params) {
    if (q.name == bare) return q.unit;
  }
  if (const protocols::TrialKey* k = protocols::findTrialKey(p)) {
    return k->unit == "mv" ? t.mv_unit : std::string(k->unit);
  }
  return "";
}

std::vector<StaircaseEstimate> staircaseEstimates(data::TrialReader& reader,
                                                  const data::SessionRecord& session,
                                                  const std::string& parameter) {
  std::vector<StaircaseEstimate> out;
  const std::vector<data::EventRow> events = reader.events(session.id);
  for (const data::EventRow& e : events) {
    if (e.kind != "staircase_result") continue;
    const nlohmann::json j = nlohmann::json::parse(e.payload_json, nullptr, false);
    if (j.is_discarded() || j.value("parameter", "") != parameter) continue;
    StaircaseEstimate s;
    s.session = session.id;
    s.block = j.value("block", 0);
    s.rule = j.value("rule", "");
    s.trials = j.value("trials", 0);
    s.estimate_last = j.value("estimate_last", 0);
    if (j.contains("reversals") && j["reversals"].is_array()) {
      for (const auto& r : j["reversals"]) {
        if (r.is_number()) s.reversals.push_back(r.get<double>());
      }
    }
    if (j.contains("estimate") && j["estimate"].is_number())
      s.estimate = j["estimate"].get<double>();
    out.push_back(std::move(s));
  }
  // A staircase block the session did not finish (interrupted, crashed) has no
  // staircase_result: its estimate is computed from the trials' `staircase` events (level,
  // reversal) with the block's estimate_last from the stored protocol text.
  std::map<int, StaircaseEstimate> unfinished;
  std::map<int, int> block_of;  // trial index -> block
  data::TrialSelection sel;
  sel.session = session.id;
  for (const data::TrialRecord& t : reader.trials(sel)) block_of[t.index] = t.block;
  for (const data::EventRow& e : events) {
    if (e.kind != "staircase") continue;
    const nlohmann::json j = nlohmann::json::parse(e.payload_json, nullptr, false);
    if (j.is_discarded() || j.value("parameter", "") != parameter) continue;
    const auto b = block_of.find(j.value("trial", 0));
    if (b == block_of.end()) continue;
    const bool done = std::any_of(out.begin(), out.end(),
                                  [&](const StaircaseEstimate& r) { return r.block == b->second; });
    if (done) continue;
    StaircaseEstimate& s = unfinished[b->second];
    s.session = session.id;
    s.block = b->second;
    s.from_events = true;
    ++s.trials;
    if (j.value("reversal", false)) s.reversals.push_back(j.value("level", 0.0));
  }
  if (unfinished.empty()) return out;
  const protocols::ProtocolLoad load =
      protocols::parseProtocol(session.protocol_text, session.protocol_path);
  for (auto& [block, s] : unfinished) {
    const auto i = static_cast<std::size_t>(block - 1);
    if (load.protocol && i < load.protocol->blocks.size() && load.protocol->blocks[i].staircase) {
      const protocols::StaircaseSpec& spec = *load.protocol->blocks[i].staircase;
      s.rule = protocols::staircaseRuleName(spec);
      s.estimate_last = spec.estimate_last;
      const auto n = static_cast<std::size_t>(std::max(spec.estimate_last, 1));
      if (s.reversals.size() >= n) {
        double sum = 0.0;
        for (std::size_t k = s.reversals.size() - n; k < s.reversals.size(); ++k)
          sum += s.reversals[k];
        s.estimate = sum / static_cast<double>(n);
      }
    }
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace

std::optional<double> trialParameter(const data::TrialRecord& t, const std::string& parameter) {
  // A staircase trial's level is exact (the typed column is the same number).
  if (const auto level = numberAt(t.condition_json, "staircase.level")) {
    const nlohmann::json j = nlohmann::json::parse(t.condition_json, nullptr, false);
    if (!j.is_discarded() && j["staircase"].value("parameter", "") == parameter) return level;
  }
  if (const auto v = typedColumn(t, parameter)) return v;
  const std::string bare = parameter.rfind("params.", 0) == 0 ? parameter.substr(7) : parameter;
  for (const auto& q : t.params) {
    if (q.name == bare) return q.value;
  }
  return numberAt(t.config_json, parameter);
}

SubjectData loadSubjectData(data::TrialReader& reader, const std::string& db,
                            const std::string& subject, std::optional<std::int64_t> session,
                            const std::string& parameter) {
  SubjectData d;
  d.subject = subject;
  d.parameter = parameter;
  bool known = false;
  for (const data::SessionRecord& s : reader.sessions()) {
    if (s.subject != subject) continue;
    known = true;
    if (session && s.id != *session) continue;
    d.sessions.push_back(s.id);
  }
  if (!known) {
    throw UsageError("--subject", "no subject " + quoteCut(subject) + " in " + db +
                                      " (sessions.json of `balancelab export` lists them)");
  }
  if (session && d.sessions.empty()) {
    throw UsageError("--session", "subject " + quoteCut(subject) + " has no session " +
                                      std::to_string(*session) + " in " + db);
  }
  bool any_finished = false, any_counted = false, has_parameter = false;
  for (const std::int64_t sid : d.sessions) {
    data::TrialSelection sel;
    sel.session = sid;
    const std::vector<data::TrialRecord> trials = reader.trials(sel);
    // Reaction-time trials are no psychometric data (app/subject_rt.h summarizes them).
    std::set<std::int64_t> reaction;
    {
      std::vector<std::int64_t> ids;
      for (const data::TrialRecord& t : trials) ids.push_back(t.id);
      for (const auto& r : reader.reactionTrials(ids)) reaction.insert(r.trial_id);
    }
    for (const data::TrialRecord& t : trials) {
      d.all_trial_ids.push_back(t.id);
      if (reaction.count(t.id) != 0) continue;
      const std::string outcome = t.outcome.value_or("");
      const bool finished = outcome == "succeeded" || outcome == "fell" || outcome == "timed_out";
      if (!finished) {
        ++d.unfinished;
        continue;
      }
      any_finished = true;
      if (t.practice) {
        ++d.practice;
        continue;
      }
      any_counted = true;
      const std::optional<double> x = trialParameter(t, parameter);
      if (!x || !std::isfinite(*x)) continue;
      has_parameter = true;
      SubjectTrial st;
      st.id = t.id;
      st.session = t.session_id;
      st.block = t.block;
      st.block_name = t.block_name;
      st.staircase = numberAt(t.condition_json, "staircase.level").has_value();
      st.x = *x;
      st.success = outcome == "succeeded";
      st.outcome = outcome;
      (st.staircase ? d.staircase_trials : d.constant_trials) += 1;
      if (d.trials.empty()) {
        d.first = t;
        d.unit = unitOf(t, parameter);
      }
      d.trials.push_back(std::move(st));
    }
    for (StaircaseEstimate& s : staircaseEstimates(reader, *reader.session(sid), parameter)) {
      for (const SubjectTrial& t : d.trials) {
        if (t.session == sid && t.block == s.block) s.block_name = t.block_name;
      }
      d.staircases.push_back(std::move(s));
    }
  }
  const std::string whose =
      "subject " + quoteCut(subject) + (session ? " in session " + std::to_string(*session) : "");
  if (!any_finished) {
    throw UsageError("--subject", whose + " has no finished trials in " + db +
                                      " (every trial aborted, interrupted or still running)");
  }
  if (!any_counted) {
    throw UsageError("--subject", whose + " has only practice trials in " + db);
  }
  if (!has_parameter) {
    throw UsageError("--parameter", "the trials of " + whose + " have no number " +
                                        quoteCut(parameter) +
                                        " (a trial key such as visual_delay, params.l, "
                                        "input.gain: protocols/README.md)");
  }
  return d;
}

std::vector<sim::BinaryTrial> binaryTrials(const SubjectData& d) {
  std::vector<sim::BinaryTrial> out;
  out.reserve(d.trials.size());
  for (const SubjectTrial& t : d.trials) out.push_back({t.x, t.success});
  return out;
}

}  // namespace balance::app
