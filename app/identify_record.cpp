#include "app/identify_record.h"

#include <cmath>
#include <optional>

namespace balance::app {

namespace {

using Json = nlohmann::ordered_json;

std::optional<double> opt(double v) {
  return std::isfinite(v) ? std::optional<double>(v) : std::nullopt;
}
Json num(double v) {
  return std::isfinite(v) ? Json(v) : Json();
}
Json interval(const sim::Interval& i) {
  return Json::array({num(i.lo), num(i.hi)});
}
bool ok(const IdentifiedTrial& t) {
  return t.result.quality == sim::IdentifyQuality::Ok;
}
std::string inputPath(const IdentifiedTrial& t) {
  return t.trial.samples.device_input ? "device" : "model";
}

Json gainsJson(const std::vector<sim::GainEstimate>& gains, bool alias) {
  Json a = Json::array();
  for (const auto& g : gains) {
    Json o;
    o["name"] = g.name;
    o["unit"] = g.unit;
    o["value"] = num(g.value);
    o["se"] = num(g.se);
    o["ci"] = interval(g.ci);
    if (alias) o["alias"] = true;
    a.push_back(o);
  }
  return a;
}

Json marginsJson(const std::vector<sim::GainMargin>& margins) {
  Json a = Json::array();
  for (const auto& m : margins) {
    a.push_back({{"gain", m.gain},
                 {"value", num(m.value)},
                 {"boundary_down", num(m.boundary_down)},
                 {"boundary_up", num(m.boundary_up)},
                 {"rel_down", num(m.rel_down)},
                 {"rel_up", num(m.rel_up)}});
  }
  return a;
}

const sim::GainMargin* marginOf(const IdentifiedTrial& t, const std::string& name) {
  for (const auto& m : t.chart.margins) {
    if (m.gain == name) return &m;
  }
  return nullptr;
}

// The fixed columns of the many-trial CSV, before the per-gain ones.
const char* const kFixed[] = {
    "trial_id",
    "session_id",
    "subject",
    "block",
    "trial_index",
    "condition",
    "practice",
    "input_path",
    "model",
    "quality",
    "reason",
    "tau_s",
    "tau_s_lo",
    "tau_s_hi",
    "tau_profile_lo",
    "tau_profile_hi",
    "tau_total",
    "lag",
    "lag_lo",
    "lag_hi",
    "noise_order",
    "noise_sd",
    "vaf",
    "vaf_one_step",
    "holdout_vaf",
    "holdout_vaf_one_step",
    "aic",
    "bic",
    "replicates",
    "replicates_failed",
    "chart_verdict",
    "rightmost_re",
    "rightmost_im",
    "stable_fraction",
    "tau_crit",
    "delay_ratio",
    "dead_zone_fraction",
    "saturated_fraction",
};

}  // namespace

Json optionsJson(const sim::IdentifyOptions& o) {
  Json j;
  j["model"] = sim::formatControllerModel(o.model);
  j["gains"] = o.gains;
  j["tau_min"] = o.tau_min;
  j["tau_max"] = o.tau_max;
  j["ar_max"] = o.ar_max;
  j["lag_max"] = o.lag_max;
  j["holdout"] = o.holdout;
  j["min_holdout_vaf"] = o.min_holdout_vaf;
  j["min_duration"] = o.min_duration;
  j["bootstrap"] = o.bootstrap;
  j["seed"] = std::to_string(o.seed);
  return j;
}

Json identifiedJson(const IdentifiedTrial& t) {
  const sim::IdentifyResult& r = t.result;
  const sim::TrialSamples& s = t.trial.samples;
  Json j;
  j["trial_id"] = t.trial.record.id;
  j["session_id"] = t.trial.record.session_id;
  j["subject"] = t.subject;
  j["condition"] = t.trial.record.condition_name;
  j["method"] = sim::kIdentifyMethod;
  j["model"] = sim::formatControllerModel(r.model);
  j["input_path"] = inputPath(t);
  j["quality"] = sim::qualityName(r.quality);
  j["reason"] = r.reason;
  j["seconds"] = static_cast<double>(s.steps()) * s.spec.dt;
  j["visual_delay"] = s.spec.visual_delay;
  j["motor_delay"] = s.spec.actuator.motor_delay;
  j["tau_s"] = num(r.tau_s);
  j["tau_s_ci"] = interval(r.tau_ci);
  j["tau_s_profile"] = interval(r.tau_profile);
  j["tau_total"] = num(t.chart.placed ? t.chart.tau_total : r.tau_total);
  Json gains = gainsJson(r.gains, false);
  for (const auto& a : gainsJson(r.aliases, true)) gains.push_back(a);
  j["gains"] = gains;
  if (r.model.form == sim::ControllerForm::PDLag) {
    j["lag"] = num(r.lag);
    j["lag_ci"] = interval(r.lag_ci);
  }
  Json noise;
  noise["order"] = r.noise.order();
  noise["a"] = Json::array();
  for (int i = 0; i < r.noise.order(); ++i) noise["a"].push_back(r.noise.a[i]);
  noise["sd"] = ok(t) ? num(r.noise_sd) : Json();
  j["noise"] = noise;
  j["fit"] = {{"vaf", num(r.vaf)},
              {"vaf_one_step", num(r.vaf_one_step)},
              {"holdout_vaf", num(r.holdout_vaf)},
              {"holdout_vaf_one_step", num(r.holdout_vaf_one_step)},
              {"log_likelihood", num(r.log_likelihood)},
              {"aic", num(r.aic)},
              {"bic", num(r.bic)},
              {"parameters", r.parameters},
              {"samples_fitted", r.samples_fitted}};
  j["bootstrap"] = {{"replicates", r.replicates},
                    {"failed", r.replicates_failed},
                    {"seed", std::to_string(t.options.seed)}};
  const sim::ChartPlacement& c = t.chart;
  Json chart;
  chart["placed"] = c.placed;
  chart["note"] = c.note;
  if (c.placed) {
    chart["control"] = c.digital ? "digital" : "analogue";
    chart["verdict"] = sim::loopVerdictName(c.point.verdict);
    // Digital control: the largest multiplier z of the sampled map (|z| < 1 stable).
    chart["rightmost"] = {{"re", num(c.point.rightmost.real())},
                          {"im", num(c.point.rightmost.imag())},
                          {"abs", num(std::abs(c.point.rightmost))}};
    chart["margins"] = marginsJson(c.margins);
    chart["stable_fraction"] = num(c.stable_fraction);
    chart["replicates"] = c.replicates;
    chart["tau_crit_verdict"] = c.tau_crit_verdict;
    chart["tau_crit"] = num(c.tau_crit);
    chart["delay_ratio"] = num(c.delay_ratio);
  }
  j["chart"] = chart;
  if (s.device_input) {
    j["device"] = {{"dead_zone", s.spec.mapping.dead_zone},
                   {"dead_zone_fraction", t.trial.dead_zone_fraction},
                   {"saturated_fraction", t.trial.saturated_fraction},
                   {"note", t.trial.note}};
  }
  j["stored_id"] = t.stored_id > 0 ? Json(t.stored_id) : Json();
  return j;
}

data::IdentificationRow identificationRow(const IdentifiedTrial& t) {
  const sim::IdentifyResult& r = t.result;
  data::IdentificationRow row;
  row.trial_id = t.trial.record.id;
  row.method = sim::kIdentifyMethod;
  row.model = sim::formatControllerModel(r.model);
  row.options_json = optionsJson(t.options).dump();
  row.input_path = inputPath(t);
  row.quality = std::string(sim::qualityName(r.quality));
  row.reason = r.reason;
  row.tau_s = opt(r.tau_s);
  row.tau_s_lo = opt(r.tau_ci.lo);
  row.tau_s_hi = opt(r.tau_ci.hi);
  row.tau_profile_lo = opt(r.tau_profile.lo);
  row.tau_profile_hi = opt(r.tau_profile.hi);
  row.tau_total = opt(t.chart.placed ? t.chart.tau_total : r.tau_total);
  if (r.model.form == sim::ControllerForm::PDLag && ok(t)) {
    row.lag = opt(r.lag);
    row.lag_lo = opt(r.lag_ci.lo);
    row.lag_hi = opt(r.lag_ci.hi);
  }
  Json gains = gainsJson(r.gains, false);
  for (const auto& a : gainsJson(r.aliases, true)) gains.push_back(a);
  row.gains_json = gains.dump();
  if (ok(t)) {
    row.noise_order = r.noise.order();
    row.noise_sd = opt(r.noise_sd);
  }
  row.vaf = opt(r.vaf);
  row.vaf_one_step = opt(r.vaf_one_step);
  row.holdout_vaf = opt(r.holdout_vaf);
  row.holdout_vaf_one_step = opt(r.holdout_vaf_one_step);
  if (r.samples_fitted > 0) {
    row.log_likelihood = opt(r.log_likelihood);
    row.aic = opt(r.aic);
    row.bic = opt(r.bic);
    row.samples_fitted = r.samples_fitted;
  }
  row.replicates = r.replicates;
  row.replicates_failed = r.replicates_failed;
  if (t.chart.placed) {
    row.chart_verdict = std::string(sim::loopVerdictName(t.chart.point.verdict));
    row.rightmost_re = opt(t.chart.point.rightmost.real());
    row.rightmost_im = opt(t.chart.point.rightmost.imag());
    row.stable_fraction = opt(t.chart.stable_fraction);
    row.tau_crit = opt(t.chart.tau_crit);
    row.delay_ratio = opt(t.chart.delay_ratio);
  }
  row.margins_json = marginsJson(t.chart.margins).dump();
  return row;
}

std::vector<std::string> identifiedTableColumns(const std::vector<std::string>& gain_names) {
  std::vector<std::string> c(std::begin(kFixed), std::end(kFixed));
  for (const std::string& g : gain_names) {
    for (const char* suffix : {"", "_lo", "_hi", "_margin_down", "_margin_up"})
      c.push_back(g + suffix);
  }
  return c;
}

void writeIdentifiedTable(data::TableWriter& w, const std::vector<IdentifiedTrial>& trials,
                          const std::vector<std::string>& gain_names) {
  for (const IdentifiedTrial& t : trials) {
    const data::IdentificationRow row = identificationRow(t);
    const data::TrialRecord& rec = t.trial.record;
    w.integer(rec.id);
    w.integer(rec.session_id);
    w.text(t.subject);
    w.integer(rec.block);
    w.integer(rec.index);
    w.text(rec.condition_name);
    w.integer(rec.practice ? 1 : 0);
    w.text(row.input_path);
    w.text(row.model);
    w.text(row.quality);
    w.text(row.reason);
    for (const auto& v : {row.tau_s, row.tau_s_lo, row.tau_s_hi, row.tau_profile_lo,
                          row.tau_profile_hi, row.tau_total, row.lag, row.lag_lo, row.lag_hi}) {
      w.number(v);
    }
    if (row.noise_order) {
      w.integer(*row.noise_order);
    } else {
      w.missing();
    }
    for (const auto& v : {row.noise_sd, row.vaf, row.vaf_one_step, row.holdout_vaf,
                          row.holdout_vaf_one_step, row.aic, row.bic}) {
      w.number(v);
    }
    w.integer(row.replicates);
    w.integer(row.replicates_failed);
    w.text(row.chart_verdict);
    for (const auto& v :
         {row.rightmost_re, row.rightmost_im, row.stable_fraction, row.tau_crit, row.delay_ratio}) {
      w.number(v);
    }
    if (t.trial.samples.device_input) {
      w.number(t.trial.dead_zone_fraction);
      w.number(t.trial.saturated_fraction);
    } else {
      w.missing();
      w.missing();
    }
    for (const std::string& name : gain_names) {
      const sim::GainEstimate* g = nullptr;
      for (const auto& e : t.result.gains) {
        if (e.name == name) g = &e;
      }
      const sim::GainMargin* m = marginOf(t, name);
      w.number(g ? opt(g->value) : std::nullopt);
      w.number(g ? opt(g->ci.lo) : std::nullopt);
      w.number(g ? opt(g->ci.hi) : std::nullopt);
      w.number(m ? opt(m->rel_down) : std::nullopt);
      w.number(m ? opt(m->rel_up) : std::nullopt);
    }
    w.endRow();
  }
}

}  // namespace balance::app
