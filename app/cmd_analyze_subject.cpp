// balancelab analyze subject: a subject's probability of success against an imposed parameter
// (default the visual delay), fitted by maximum likelihood (sim/analysis/psychometric.h) from
// their constant-stimuli and staircase trials alike (app/subject_trials.h), with 95 % intervals
// of the 50 % and 75 % thresholds (--interval: the grid posterior's credible intervals or the
// parametric bootstrap's; auto picks the posterior for staircase data); beside it the staircases'
// own reversal estimates, the subject's identified own delay (`analyze identify`, stored in the
// identifications table), the plant's critical delay tau_crit, and the reaction-time summary
// (none yet: balancelab has no reaction-time task). --png draws the fit.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "app/analysis_options.h"
#include "app/analyze_commands.h"
#include "app/cli_util.h"
#include "app/subject_fit.h"
#include "app/subject_rt.h"
#include "app/subject_trials.h"
#include "data/trial_config_json.h"
#include "figures/psychometric_figure.h"
#include "sim/analysis/critical_delay.h"
#include "sim/analysis/psychometric_bootstrap.h"

namespace balance::app {

namespace {

struct SubjectArgs {
  std::string db, subject, session;
  std::string parameter = "visual_delay";
  std::string model = "logistic";
  std::string direction = "auto";
  std::string guess = "0";
  std::string lapse = "0:0.1";
  std::string bootstrap = "1000";
  std::string interval = "auto";
  std::string seed = "1";
  std::string threads = "0";
  std::string png;
  bool json = false;
  bool no_critical_delay = false;
};

// The identified own delay: the subject's stored identifications of quality ok.
struct SubjectOwnDelay {
  int trials = 0;
  double median = std::nan("");
  double lo = std::nan(""), hi = std::nan("");  // the one trial's 95 % interval (trials == 1)
  std::vector<double> values;
};

// The plant's critical delay for a delayed PD law on the subject's first fitted trial.
struct SubjectTheory {
  bool computed = false;
  std::string plant, verdict, gains, note;
  double tau_crit = std::nan("");
};

std::string subjectNum(double v, int digits = 4) {
  return std::isfinite(v) ? formatNumber(v, digits) : std::string("none");
}

// "0" (fixed) or "0:0.1" (fitted within bounds).
sim::RateBounds parseSubjectRate(const std::string& text, const char* option) {
  const std::size_t colon = text.find(':');
  sim::RateBounds b;
  if (colon == std::string::npos) {
    b.lo = b.hi = parseNumber(text, option);
  } else {
    b.lo = parseNumber(text.substr(0, colon), option);
    b.hi = parseNumber(text.substr(colon + 1), option);
  }
  if (!(b.lo >= 0.0 && b.hi <= 0.5 && b.lo <= b.hi)) {
    throw UsageError(option, quoteCut(text) +
                                 ": give a rate in [0, 0.5] (fixed) or LO:HI with "
                                 "0 <= LO <= HI <= 0.5 (fitted)");
  }
  return b;
}

SubjectOwnDelay subjectOwnDelay(data::TrialReader& reader, const SubjectData& d) {
  SubjectOwnDelay o;
  std::map<std::int64_t, data::IdentificationRow> latest;  // per trial, the newest
  for (const auto& row : reader.identifications(d.all_trial_ids)) {
    if (row.quality == "ok" && row.tau_s) latest[row.trial_id] = row;
  }
  for (const auto& [trial, row] : latest) o.values.push_back(*row.tau_s);
  o.trials = static_cast<int>(o.values.size());
  if (o.trials == 0) return o;
  std::vector<double> v = o.values;
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  o.median = v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
  if (o.trials == 1) {
    const auto& row = latest.begin()->second;
    o.lo = row.tau_s_lo.value_or(std::nan(""));
    o.hi = row.tau_s_hi.value_or(std::nan(""));
  }
  return o;
}

SubjectTheory subjectTheory(const data::TrialRecord& t, int threads) {
  SubjectTheory out;
  TrialOptions o;
  o.plant = t.plant;
  o.actuation = t.actuation;
  o.delay = "1";  // a placeholder: the scan sets tau
  for (const auto& p : t.params) o.params.push_back(p.name + "=" + formatNumber(p.value, 17));
  out.plant = t.plant + ", " + t.actuation;
  for (const auto& p : t.params) out.plant += ", " + p.name + " = " + formatNumber(p.value, 6);
  try {
    const AnalysisModel m = buildAnalysisModel(o);
    // The gains the trials' model subject used (their names), else every retarded gain.
    std::vector<std::string> names;
    try {
      for (const auto& [name, value] : data::trialConfigFromJson(t.config_json).gains)
        names.push_back(name);
    } catch (const data::ConfigJsonError&) {
    }
    const int n = m.characteristic.P0.degree();
    std::vector<std::string> usable;
    for (const auto& term : m.characteristic.terms) {
      const bool named =
          names.empty() || std::find(names.begin(), names.end(), term.gain) != names.end();
      if (named && term.B.degree() < n) usable.push_back(term.gain);
    }
    if (usable.empty()) {
      out.note = "no gain keeps this plant's loop retarded";
      return out;
    }
    for (const auto& g : usable) out.gains += (out.gains.empty() ? "" : ", ") + g;
    sim::CriticalDelaySpec s;
    s.search.threads = threads;
    const sim::CriticalDelay c = sim::criticalDelay(m.characteristic.reduced(usable), s);
    out.computed = true;
    out.verdict = sim::verdictName(c.verdict);
    if (c.verdict == sim::DelayVerdict::Critical) out.tau_crit = c.tau_crit;
  } catch (const std::exception& e) {
    out.note = std::string("not computed: ") + e.what();
  }
  return out;
}

nlohmann::ordered_json subjectIntervalJson(const sim::PsychometricInterval& i) {
  if (!std::isfinite(i.lo)) return nullptr;
  return nlohmann::ordered_json::array({i.lo, i.hi});
}

nlohmann::ordered_json subjectOrNull(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json();
}

int runSubject(const SubjectArgs& a) {
  sim::PsychometricOptions o;
  o.model = named("--model", [&] { return sim::parsePsychometricModel(a.model); });
  if (a.direction != "auto" && a.direction != "increasing" && a.direction != "decreasing") {
    throw UsageError("--direction",
                     quoteCut(a.direction) + ": give auto, increasing or decreasing");
  }
  o.guess = parseSubjectRate(a.guess, "--guess");
  o.lapse = parseSubjectRate(a.lapse, "--lapse");
  if (o.guess.hi + o.lapse.hi >= 1.0)
    throw UsageError("--lapse", "guess + lapse must stay below 1");
  sim::PsychometricBootstrapOptions b;
  b.replicates = static_cast<int>(parseCount(a.bootstrap, "--bootstrap"));
  if (b.replicates > 100000) throw UsageError("--bootstrap", "at most 100000 replicates");
  b.seed = parseCount(a.seed, "--seed");
  b.threads = threadCount(static_cast<int>(parseCount(a.threads, "--threads")));
  const SubjectInterval interval = parseSubjectInterval(a.interval);
  std::optional<std::int64_t> session;
  if (!a.session.empty()) session = static_cast<std::int64_t>(parseCount(a.session, "--session"));
  if (!a.png.empty()) {
    const bool png = [&] {
      try {
        return figures::formatOf(a.png) == figures::FigureFormat::Png;
      } catch (const std::invalid_argument&) {
        return false;
      }
    }();
    if (!png) throw UsageError("--png", quoteCut(a.png) + " does not end in .png");
  }

  SubjectData d;
  SubjectOwnDelay own;
  std::vector<std::pair<std::string, SubjectRt>> rts;  // the tasks with trials
  {
    data::TrialReader reader(a.db);
    d = loadSubjectData(reader, a.db, a.subject, session, a.parameter);
    own = subjectOwnDelay(reader, d);
    for (const char* task : kRtTasks) {
      SubjectRt rt = loadSubjectRt(reader, d.sessions, task);
      if (rt.trials + rt.practice > 0) rts.emplace_back(task, std::move(rt));
    }
  }
  const SubjectFit sf = fitSubject(d, o, a.direction, b, interval);
  o = sf.options;
  const std::vector<sim::StimulusLevel>& levels = sf.levels;
  const sim::PsychometricFit& fit = sf.fit;
  const sim::PsychometricBootstrap& boot = sf.boot;
  const std::string direction_note = sf.direction_chosen ? "the more likely of the two" : "given";
  const SubjectTheory th =
      a.no_critical_delay ? SubjectTheory{} : subjectTheory(d.first, b.threads);

  if (!a.png.empty()) {
    const figures::PsychometricPicture p = subjectPicture(d, sf);
    try {
      psychometricFigure(p).save(a.png);
    } catch (const std::exception& e) {
      throw UsageError("--png", e.what());
    }
  }

  nlohmann::ordered_json j;
  j["subject"] = a.subject;
  j["sessions"] = d.sessions;
  j["parameter"] = a.parameter;
  j["unit"] = d.unit;
  j["trials"] = {{"used", d.trials.size()},
                 {"staircase", d.staircase_trials},
                 {"constant_stimuli", d.constant_trials},
                 {"practice_left_out", d.practice},
                 {"unfinished_left_out", d.unfinished}};
  nlohmann::ordered_json lv = nlohmann::ordered_json::array();
  for (const auto& l : levels) lv.push_back({{"x", l.x}, {"n", l.n}, {"k", l.k}});
  j["levels"] = lv;
  nlohmann::ordered_json f;
  f["model"] = sim::psychometricModelName(o.model);
  f["direction"] = o.decreasing ? "decreasing" : "increasing";
  f["direction_chosen"] = a.direction == "auto" ? "by likelihood" : "given";
  f["alpha"] = fit.shape.alpha;
  f["beta"] = fit.shape.beta;
  f["guess"] = fit.guess;
  f["guess_bounds"] = {o.guess.lo, o.guess.hi};
  f["lapse"] = fit.lapse;
  f["lapse_bounds"] = {o.lapse.lo, o.lapse.hi};
  f["threshold_convention"] = "x where F = p (of F, not of P)";
  f["threshold50"] = fit.threshold50;
  f["threshold50_ci"] = subjectIntervalJson(sf.threshold50_ci);
  f["threshold75"] = fit.threshold75;
  f["threshold75_ci"] = subjectIntervalJson(sf.threshold75_ci);
  f["width"] = fit.width;
  f["width_ci"] = subjectIntervalJson(sf.width_ci);
  f["log_likelihood"] = fit.log_likelihood;
  f["deviance"] = fit.deviance;
  f["deviance_p"] = subjectOrNull(boot.deviance_p);
  f["at_bound"] = fit.bound_note;
  const bool bayes = sf.interval == SubjectInterval::Bayes;
  f["interval"] = {{"method", bayes ? "bayes" : "bootstrap"},
                   {"chosen", sf.interval_chosen ? "by the data (auto)" : "given"},
                   {"note", sf.interval_note}};
  f["bootstrap"] = {{"replicates", boot.replicates},
                    {"seed", std::to_string(b.seed)},
                    {"at_bound", boot.at_bound},
                    {"threshold50_sd", subjectOrNull(boot.threshold50_sd)},
                    {"threshold50_ci", subjectIntervalJson(boot.threshold50)},
                    {"threshold75_ci", subjectIntervalJson(boot.threshold75)}};
  if (bayes) {
    const sim::PsychometricPosterior& p = sf.posterior;
    f["posterior"] = {{"threshold50_median", p.threshold50},
                      {"threshold50_ci", subjectIntervalJson(p.threshold50_ci)},
                      {"threshold75_median", p.threshold75},
                      {"threshold75_ci", subjectIntervalJson(p.threshold75_ci)},
                      {"width_median", p.width},
                      {"width_ci", subjectIntervalJson(p.width_ci)},
                      {"lapse_median", p.lapse},
                      {"lapse_ci", subjectIntervalJson(p.lapse_ci)},
                      {"map_threshold50", p.map_threshold50},
                      {"map_threshold75", p.map_threshold75},
                      {"grid_cells", p.cells}};
  }
  j["fit"] = f;
  nlohmann::ordered_json st = nlohmann::ordered_json::array();
  for (const auto& s : d.staircases) {
    st.push_back({{"session", s.session},
                  {"block", s.block},
                  {"block_name", s.block_name},
                  {"rule", s.rule},
                  {"trials", s.trials},
                  {"reversals", s.reversals},
                  {"estimate_last", s.estimate_last},
                  {"from_events", s.from_events},
                  {"estimate",
                   s.estimate ? nlohmann::ordered_json(*s.estimate) : nlohmann::ordered_json()}});
  }
  j["staircases"] = st;
  j["own_delay"] = {{"identified_trials", own.trials},
                    {"tau_s_median", subjectOrNull(own.median)},
                    {"tau_s_ci", own.trials == 1 && std::isfinite(own.lo)
                                     ? nlohmann::ordered_json::array({own.lo, own.hi})
                                     : nlohmann::ordered_json()}};
  j["theory"] = {{"computed", th.computed},
                 {"plant", th.plant},
                 {"gains", th.gains},
                 {"verdict", th.verdict},
                 {"tau_crit", subjectOrNull(th.tau_crit)},
                 {"note", th.note}};
  int rt_trials = 0;
  for (const auto& [task, rt] : rts) rt_trials += rt.trials;
  if (rt_trials == 0) {
    j["reaction_time"] = {{"trials", 0}, {"note", "no reaction-time trials"}};
  } else {
    nlohmann::ordered_json rj{{"trials", rt_trials}};
    for (const auto& [task, rt] : rts) {
      const sim::RtSummary& s = rt.summary;
      const auto orNull = [](bool ok, double v) {
        return ok ? nlohmann::ordered_json(v) : nlohmann::ordered_json();
      };
      rj[task] = {{"trials", rt.trials},
                  {"valid", rt.valid},
                  {"wrong", rt.wrong},
                  {"anticipations", rt.anticipations},
                  {"misses", rt.misses},
                  {"false_alarms", rt.false_alarms},
                  {"correct_rejections", rt.correct_rejections},
                  {"median_s", orNull(s.n > 0, s.median)},
                  {"mean_s", orNull(s.n > 0, s.mean)},
                  {"sd_s", orNull(s.n > 1, s.sd)},
                  {"ex_gaussian",
                   s.fit.ok ? nlohmann::ordered_json{{"mu_s", s.fit.mu},
                                                     {"sigma_s", s.fit.sigma},
                                                     {"tau_s", s.fit.tau},
                                                     {"log_likelihood", s.fit.log_likelihood}}
                            : nlohmann::ordered_json()}};
    }
    j["reaction_time"] = rj;
  }
  if (!a.png.empty()) j["png"] = a.png;
  if (a.json) {
    std::cout << j.dump(2) << '\n';
    return 0;
  }

  std::ostream& out = std::cout;
  const std::string u = d.unit.empty() ? "" : " " + d.unit;
  out << "subject " << a.subject << ", " << (d.sessions.size() == 1 ? "session" : "sessions");
  for (std::size_t i = 0; i < d.sessions.size(); ++i) out << (i ? ", " : " ") << d.sessions[i];
  out << ": " << d.trials.size() << " trials (" << d.staircase_trials << " staircase, "
      << d.constant_trials << " constant stimuli); left out " << d.practice << " practice, "
      << d.unfinished << " unfinished\n";
  out << "success (outcome succeeded) against " << a.parameter << ":\n";
  for (const auto& l : levels) {
    out << "  " << formatNumber(l.x, 6) << u << "  " << l.k << " of " << l.n << '\n';
  }
  out << sim::psychometricModelName(o.model) << " fit, "
      << (o.decreasing ? "decreasing" : "increasing") << " (" << direction_note << "): alpha "
      << subjectNum(fit.shape.alpha) << ", beta " << subjectNum(fit.shape.beta) << ", guess "
      << subjectNum(fit.guess, 3) << (o.guess.fixed() ? " (fixed)" : " (fitted)") << ", lapse "
      << subjectNum(fit.lapse, 3)
      << (o.lapse.fixed() ? " (fixed)"
                          : " (fitted in [" + subjectNum(o.lapse.lo, 3) + ", " +
                                subjectNum(o.lapse.hi, 3) + "])")
      << '\n';
  const auto ci = [](const sim::PsychometricInterval& i) {
    return std::isfinite(i.lo) ? " [" + subjectNum(i.lo) + ", " + subjectNum(i.hi) + "]"
                               : std::string();
  };
  out << "  threshold 50 % (of F) " << subjectNum(fit.threshold50) << u << ci(sf.threshold50_ci)
      << '\n';
  out << "  threshold 75 % (of F) " << subjectNum(fit.threshold75) << u << ci(sf.threshold75_ci)
      << '\n';
  out << "  width (F from 5 to 95 %) " << subjectNum(fit.width) << u << ci(sf.width_ci) << '\n';
  out << "  deviance " << subjectNum(fit.deviance) << " on " << fit.levels << " levels";
  if (boot.replicates > 0) out << ", bootstrap p = " << subjectNum(boot.deviance_p, 3);
  out << '\n';
  out << "  intervals: " << sf.interval_note << '\n';
  if (bayes) {
    out << "  posterior medians: threshold 50 % " << subjectNum(sf.posterior.threshold50) << u
        << ", threshold 75 % " << subjectNum(sf.posterior.threshold75) << u << '\n';
  }
  if (boot.replicates > 0) {
    out << "  " << (bayes ? "deviance p: " : "") << "parametric bootstrap, " << boot.replicates
        << " replicates, seed " << b.seed;
    if (boot.at_bound > 0) out << " (" << boot.at_bound << " ended at a bound)";
    out << '\n';
  }
  if (fit.at_bound) out << "  note: " << fit.bound_note << '\n';
  if (d.staircases.empty()) out << "staircase: no staircase on " << a.parameter << '\n';
  for (const auto& s : d.staircases) {
    out << "staircase (session " << s.session << ", block " << s.block << " '" << s.block_name
        << "', " << s.rule << ", " << s.trials << " trials): ";
    if (s.estimate) {
      out << "estimate " << subjectNum(*s.estimate) << u << ", the mean of the last "
          << s.estimate_last << " of " << s.reversals.size() << " reversals"
          << (s.from_events ? " (the block unfinished: from its trials' staircase events)" : "")
          << '\n';
    } else {
      out << "no estimate (" << s.reversals.size() << " reversals, " << s.estimate_last
          << " needed)\n";
    }
  }
  if (own.trials == 0) {
    out << "own delay: no identified trial (balancelab analyze identify --subject " << a.subject
        << " stores them)\n";
  } else if (own.trials == 1) {
    out << "own delay (identified): tau_s " << subjectNum(own.median) << " s"
        << (std::isfinite(own.lo) ? " [" + subjectNum(own.lo) + ", " + subjectNum(own.hi) + "]"
                                  : "")
        << " from 1 trial\n";
  } else {
    out << "own delay (identified): tau_s median " << subjectNum(own.median) << " s over "
        << own.trials << " trials\n";
  }
  if (a.no_critical_delay) {
    out << "theory: not computed (--no-critical-delay)\n";
  } else if (!th.computed) {
    out << "theory: " << th.note << '\n';
  } else {
    out << "theory: " << th.plant << ", delayed PD on " << th.gains << ": ";
    if (std::isfinite(th.tau_crit)) {
      out << "tau_crit " << subjectNum(th.tau_crit) << " s of total delay";
      if (a.parameter == "visual_delay" && own.trials > 0) {
        out << "; own delay + 50 % threshold = " << subjectNum(own.median + fit.threshold50)
            << " s";
      }
      out << '\n';
    } else {
      out << th.verdict << '\n';
    }
  }
  if (rt_trials == 0) out << "reaction time: no reaction-time trials\n";
  for (const auto& [task, rt] : rts) {
    if (rt.trials == 0) continue;
    const sim::RtSummary& s = rt.summary;
    out << "reaction time (" << task << "): " << rt.valid << " valid of " << rt.trials
        << " trials (" << rt.anticipations << " anticipations, " << rt.misses << " misses, "
        << rt.wrong << " wrong, " << rt.false_alarms << " false alarms)";
    if (s.n > 0) {
      out << "; median " << subjectNum(s.median) << " s, mean " << subjectNum(s.mean) << " s, SD "
          << subjectNum(s.sd) << " s";
    }
    if (s.fit.ok) {
      out << "; ex-Gaussian mu " << subjectNum(s.fit.mu) << " s, sigma " << subjectNum(s.fit.sigma)
          << " s, tau " << subjectNum(s.fit.tau) << " s";
    }
    out << '\n';
  }
  if (!a.png.empty()) out << "picture: " << a.png << '\n';
  return 0;
}

}  // namespace

void addAnalyzeSubject(CLI::App& analyze, int& exit_code) {
  auto args = std::make_shared<SubjectArgs>();
  CLI::App* cmd = analyze.add_subcommand(
      "subject",
      "A subject's probability of success against a condition parameter: psychometric fit "
      "with 95 % intervals of the thresholds (posterior or bootstrap), the staircase estimates, "
      "the "
      "identified own delay and the plant's critical delay");
  cmd->add_option("DB", args->db, "the database")->required();
  cmd->add_option("--subject", args->subject, "the subject code")->required();
  cmd->add_option("--session", args->session, "only this session (default: all the subject's)");
  cmd->add_option("--parameter", args->parameter,
                  "the condition parameter, a trial key: visual_delay, params.l, input.gain, ...")
      ->capture_default_str();
  cmd->add_option("--model", args->model, "the function: logistic or weibull")
      ->capture_default_str();
  cmd->add_option("--direction", args->direction,
                  "how success changes as the parameter grows: auto, increasing, decreasing")
      ->capture_default_str();
  cmd->add_option("--guess", args->guess, "guess rate: fixed V or fitted LO:HI")
      ->capture_default_str();
  cmd->add_option("--lapse", args->lapse, "lapse rate: fixed V or fitted LO:HI")
      ->capture_default_str();
  cmd->add_option("--bootstrap", args->bootstrap, "parametric bootstrap replicates (0: none)")
      ->capture_default_str();
  cmd->add_option("--interval", args->interval,
                  "95 % intervals: bayes (grid posterior, psignifit 4's priors), bootstrap, or "
                  "auto (bayes for data with staircase trials, else bootstrap)")
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "seeds the bootstrap")->capture_default_str();
  cmd->add_option("--threads", args->threads, "threads (0 = both cores)")->capture_default_str();
  cmd->add_option("--png", args->png, "draw the data, the fit and the threshold interval");
  cmd->add_flag("--json", args->json, "print JSON");
  cmd->add_flag("--no-critical-delay", args->no_critical_delay,
                "skip the plant's critical delay (a scan of the delay)");
  cmd->callback([args, &exit_code] { exit_code = runSubject(*args); });
}

}  // namespace balance::app
