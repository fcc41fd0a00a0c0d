// balancelab analyze identify: a stored trial's subject identified (sim/analysis/identify.h):
// delay, gains with 95 % intervals, fit quality, and the fitted point's place on the stability
// chart (identify_chart.h); stored in the database's identifications table (schema version
// 2), and drawn with --png. --session / --subject identify every trial of theirs, one CSV row
// per trial.

#include <unistd.h>
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>

#include "app/analyze_commands.h"
#include "app/cli_util.h"
#include "app/figure_options.h"
#include "app/identify_record.h"
#include "app/shard_parts.h"
#include "app/subcommand.h"
#include "data/database.h"
#include "data/database_error.h"
#include "data/digest.h"
#include "figures/identify_figure.h"
#include "sim/spec_error.h"

namespace balance::app {

namespace {

struct IdentifyArgs {
  std::string db;
  std::string trial, session, subject;
  std::string model = "pd";
  std::vector<std::string> gains;
  std::string bootstrap = "200";
  std::string seed = "1";
  std::string tau_max = "0.5";
  std::string threads = "0";
  std::string chart_points = "41";
  std::string out, png;
  std::string shard;  // K/N (app/shard_parts.h)
  bool json = false;
  bool no_store = false;
  bool no_critical_delay = false;
};

std::string fmt(double v, int digits = 4) {
  return formatNumber(v, digits);
}

std::string range(const sim::Interval& i, int digits = 4) {
  if (!std::isfinite(i.lo)) return "(none)";
  return "[" + fmt(i.lo, digits) + ", " + fmt(i.hi, digits) + "]";
}

IdentifiedTrial identifyOne(data::TrialReader& reader, const IdentifyArgs& a,
                            const sim::IdentifyOptions& o, std::int64_t id, bool single,
                            const std::string& subject,
                            std::map<std::string, sim::CriticalDelay>& critical) {
  IdentifiedTrial t;
  t.trial = loadTrialSamples(reader, a.db, id, single);
  t.subject = subject;
  t.options = o;
  try {
    if (!o.gains.empty()) {
      // A gain the trial's plant lacks is the argument's fault, not the samples'.
      named("--gains", [&] {
        sim::IdentifyOptions probe = o;
        probe.min_duration = std::numeric_limits<double>::infinity();  // checks, no fit
        return sim::identify(t.trial.samples, probe);
      });
    }
    t.result = sim::identify(t.trial.samples, o);
  } catch (const sim::SpecError& e) {
    // The options are checked before: what is left is the stored samples' (a NaN state).
    throw data::DatabaseError(a.db + ": trial " + std::to_string(id) +
                              " cannot be identified from its samples (" + e.what() + ")");
  }
  sim::PlacementOptions po;
  po.threads = o.threads;
  po.critical_delay = !a.no_critical_delay;
  po.critical_cache = &critical;  // one scan per plant and delay kernel
  t.chart = sim::placeOnChart(t.trial.samples, t.result, po);
  return t;
}

void printOne(const IdentifiedTrial& t, std::ostream& out) {
  const sim::IdentifyResult& r = t.result;
  const data::TrialRecord& rec = t.trial.record;
  out << "trial " << rec.id << " (" << rec.plant << ", " << rec.actuation
      << (t.trial.samples.device_input ? ", device input" : ", model subject") << "; model "
      << sim::formatControllerModel(r.model) << "): " << sim::qualityName(r.quality) << '\n';
  if (r.quality != sim::IdentifyQuality::Ok) {
    out << "  " << r.reason << '\n';
    return;
  }
  out << "  tau_s     " << fmt(r.tau_s) << " s  " << range(r.tau_ci) << " bootstrap 95 %, "
      << range(r.tau_profile) << " profile likelihood\n";
  out << "  tau_total " << fmt(t.chart.placed ? t.chart.tau_total : r.tau_total)
      << " s (+ visual delay " << fmt(t.trial.samples.spec.visual_delay) << " s, motor delay "
      << fmt(t.trial.samples.spec.actuator.motor_delay) << " s)\n";
  for (const auto& g : r.gains) {
    out << "  " << g.name << std::string(g.name.size() < 9 ? 10 - g.name.size() : 1, ' ')
        << fmt(g.value) << " " << g.unit << "  " << range(g.ci) << '\n';
  }
  if (r.model.form == sim::ControllerForm::PDLag)
    out << "  lag       " << fmt(r.lag) << " s  " << range(r.lag_ci) << '\n';
  out << "  noise AR(" << r.noise.order() << "), sd " << fmt(r.noise_sd, 3) << " " << rec.mv_unit
      << "; VAF " << fmt(r.vaf, 3) << " (one-step " << fmt(r.vaf_one_step, 3) << "), held-out VAF "
      << fmt(r.holdout_vaf, 3) << " (" << fmt(r.holdout_vaf_one_step, 3) << "); AIC "
      << fmt(r.aic, 7) << ", BIC " << fmt(r.bic, 7) << '\n';
  const sim::ChartPlacement& c = t.chart;
  if (!c.placed) {
    out << "  chart: not placed: " << c.note << '\n';
  } else {
    out << "  chart: " << sim::loopVerdictName(c.point.verdict)
        << (c.digital ? ", largest multiplier " : ", rightmost root ")
        << fmt(c.point.rightmost.real()) << " " << (c.point.rightmost.imag() < 0 ? "-" : "+") << " "
        << fmt(std::abs(c.point.rightmost.imag()))
        << (c.digital ? "i (spectral radius " + fmt(std::abs(c.point.rightmost)) + ")" : "i 1/s");
    if (c.replicates > 0)
      out << "; " << fmt(100 * c.stable_fraction, 3) << " % of " << c.replicates
          << " bootstrap replicates stable";
    out << '\n';
    for (const auto& m : c.margins) {
      // Searched within 100 % of the fitted value either way: beyond it, "none within".
      const auto pct = [](double v, const char* beyond) {
        return std::isfinite(v) ? (v > 0 ? "+" : "") + fmt(100 * v, 3) + " %" : std::string(beyond);
      };
      const auto at = [](double v) { return std::isfinite(v) ? fmt(v) : std::string("none"); };
      out << "  margin " << m.gain << ": stable from " << pct(m.rel_down, "beyond -100 %") << " to "
          << pct(m.rel_up, "beyond +100 %") << " (boundaries " << at(m.boundary_down) << ", "
          << at(m.boundary_up) << ")\n";
    }
    if (std::isfinite(c.tau_crit)) {
      out << "  critical delay tau_crit " << fmt(c.tau_crit) << " s: the subject's delay is "
          << fmt(c.delay_ratio, 3) << " of it\n";
    } else if (!c.tau_crit_verdict.empty()) {
      out << "  critical delay: " << c.tau_crit_verdict << '\n';
    }
    if (!c.note.empty()) out << "  note: " << c.note << '\n';
  }
  if (!t.trial.note.empty()) out << "  warning: " << t.trial.note << '\n';
}

void writePicture(const std::string& path, const IdentifiedTrial& t, int points, int threads) {
  const sim::IdentifyResult& r = t.result;
  const sim::TrialSamples& s = t.trial.samples;
  figures::IdentifyPicture p;
  p.title = "trial " + std::to_string(t.trial.record.id) + ": " + t.trial.record.plant +
            ", model " + sim::formatControllerModel(r.model) + ", tau_s = " + fmt(r.tau_s, 3) +
            " s";
  for (long k = 0; k < s.steps(); ++k) {
    p.t.push_back(static_cast<double>(k) * s.spec.dt);
    p.logged.push_back(s.mv_cmd[k]);
    p.predicted.push_back(k < r.prediction.size() ? r.prediction[k] : std::nan(""));
  }
  p.mv_label = (s.device_input ? "gain x input [" : "mv_cmd [") + t.trial.record.mv_unit + "]";
  if (r.gains.size() < 2) throw UsageError("--png", "the chart needs two estimated gains");
  const sim::IdentifiedLoop loop = sim::IdentifiedLoop::of(s, r);
  // The chart spans the point +-100 % of each gain, widened to hold every replicate.
  const auto span = [&](int i) {
    const double v = r.gains[static_cast<std::size_t>(i)].value;
    double lo = v - std::max(std::abs(v), 1e-9), hi = v + std::max(std::abs(v), 1e-9);
    for (const auto& d : r.draws) {
      lo = std::min(lo, d.gains[static_cast<std::size_t>(i)]);
      hi = std::max(hi, d.gains[static_cast<std::size_t>(i)]);
    }
    return std::pair{lo, hi};
  };
  const auto [xl, xh] = span(0);
  const auto [yl, yh] = span(1);
  p.chart = sim::identifiedChart(loop, r, 0, 1, xl, xh, yl, yh, points, threads);
  p.chart_labels.title = "stability chart at the fitted delay " +
                         fmt(t.chart.placed ? t.chart.tau_total : r.tau_total, 3) + " s";
  p.chart_labels.x = r.gains[0].name + " [" + r.gains[0].unit + "]";
  p.chart_labels.y = r.gains[1].name + " [" + r.gains[1].unit + "]";
  p.fit = {r.gains[0].value, r.gains[1].value};
  for (const auto& d : r.draws) p.replicates.push_back({d.gains[0], d.gains[1]});
  if (r.gains.size() > 2) p.note = "the other gains held at their fitted values";
  try {
    figures::writeIdentifyPng(path, p);
  } catch (const std::exception& e) {
    throw UsageError("--png", e.what());
  }
}

// Stores every result in one transaction (the file migrated to schema version 2 first if it
// is older: data/database.h).
void store(const std::string& db, std::vector<IdentifiedTrial>& trials) {
  data::Database d;
  try {
    d = data::openDatabase(db, data::OpenMode::Write);
  } catch (const data::DatabaseError& e) {
    throw data::DatabaseError(std::string(e.what()) +
                              " (--no-store identifies without storing the results)");
  }
  data::Transaction tx(*d.db);
  for (IdentifiedTrial& t : trials) {
    data::IdentificationRow row = identificationRow(t);
    t.stored_id = data::insertIdentification(*d.db, row);
  }
  tx.commit("storing the identifications");
}

// The trials a command names, in the order its table lists them: one for --trial, else every
// trial of the session or of the subject's sessions.
struct Listed {
  std::int64_t id = 0;
  std::string subject;  // the session's subject code
};

std::vector<Listed> listTrials(data::TrialReader& reader, const IdentifyArgs& a) {
  std::vector<Listed> ids;
  const std::vector<data::SessionRecord> sessions = reader.sessions();
  if (!a.trial.empty()) {
    const auto id = static_cast<std::int64_t>(parseCount(a.trial, "--trial"));
    std::string subject;
    if (const auto t = reader.trial(id)) {
      for (const auto& s : sessions) {
        if (s.id == t->session_id) subject = s.subject;
      }
    }
    ids.push_back({id, subject});
  } else if (!a.session.empty()) {
    const auto sid = static_cast<std::int64_t>(parseCount(a.session, "--session"));
    const auto session = reader.session(sid);
    if (!session) {
      throw UsageError("--session", "no session " + a.session + " in " + a.db +
                                        " (sessions.json of `balancelab export` lists them)");
    }
    data::TrialSelection sel;
    sel.session = sid;
    for (const auto& t : reader.trials(sel)) ids.push_back({t.id, session->subject});
  } else {
    bool found = false;
    for (const auto& s : sessions) {
      if (s.subject != a.subject) continue;
      found = true;
      data::TrialSelection sel;
      sel.session = s.id;
      for (const auto& t : reader.trials(sel)) ids.push_back({t.id, s.subject});
    }
    if (!found) throw UsageError("--subject", "no subject " + quoteCut(a.subject) + " in " + a.db);
  }
  return ids;
}

// What the listed trials make of the table before any is identified: its gain columns (the
// union of every trial's gains, in first-seen order) and, for a shard's part, the job's
// identity: the command's result-changing options and a digest of the trials (ids and
// stored configs), so that parts of another database or selection do not merge.
struct Job {
  std::vector<std::string> gain_names;
  std::string identity;
};

Job describeJob(data::TrialReader& reader, const IdentifyArgs& a, const sim::IdentifyOptions& o,
                const std::vector<Listed>& ids) {
  Job job;
  std::string trials;
  for (const Listed& l : ids) {
    const StoredTrialConfig c = loadTrialConfig(reader, a.db, l.id);
    const std::vector<std::string> names = named("--gains", [&] {
      return sim::identifiedGainNames(*c.resolved.plant, c.resolved.spec.actuation, o);
    });
    for (const std::string& n : names) {
      if (std::find(job.gain_names.begin(), job.gain_names.end(), n) == job.gain_names.end())
        job.gain_names.push_back(n);
    }
    trials += std::to_string(l.id) + '\n' + c.record.config_json + '\n';
  }
  job.identity = "analyze identify " +
                 (a.session.empty() ? "--subject=" + a.subject : "--session=" + a.session) +
                 " --model=" + sim::formatControllerModel(o.model) + " --gains=";
  for (std::size_t i = 0; i < o.gains.size(); ++i) job.identity += (i ? "," : "") + o.gains[i];
  job.identity += " --bootstrap=" + std::to_string(o.bootstrap) +
                  " --seed=" + std::to_string(o.seed) + " --tau-max=" + fmt(o.tau_max, 17) +
                  (a.no_critical_delay ? " --no-critical-delay" : "") +
                  " trials=" + std::to_string(ids.size()) + " sha256=" + data::sha256Hex(trials);
  return job;
}

// Copies the file at `path` to `to`.
void copyInto(std::FILE* to, const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  char buf[8192];
  std::size_t n = 0;
  while (f != nullptr && (n = std::fread(buf, 1, sizeof buf, f)) > 0) std::fwrite(buf, 1, n, to);
  if (f != nullptr) std::fclose(f);
}

// The table (one row per trial) to `path`, or to stdout when `path` is empty; with `part`, a
// shard's part file: its header (app/shard_parts.h), then the table.
void writeTable(const std::string& path, const std::vector<IdentifiedTrial>& done, const Job& job,
                const Shard& shard, long long units) {
  const bool direct = !path.empty() && !shard.given;
  const std::string table =
      direct ? path : "/tmp/balancelab_identify_" + std::to_string(::getpid()) + ".csv";
  try {
    data::TableWriter w(table, data::TableFormat::Csv, identifiedTableColumns(job.gain_names));
    writeIdentifiedTable(w, done, job.gain_names);
    w.close();
  } catch (const std::exception& e) {
    throw UsageError("--out", e.what());
  }
  if (direct) return;
  if (path.empty()) {
    std::fflush(stdout);
    copyInto(stdout, table);  // through a temporary file of the one CSV writer
  } else {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (f == nullptr) {
      std::remove(table.c_str());
      throw UsageError("--out", "cannot write '" + path + "'");
    }
    writePartHeader(f, {job.identity, units, 1}, shard);
    copyInto(f, table);
    const bool ok = std::fflush(f) == 0 && std::ferror(f) == 0;
    std::fclose(f);
    if (!ok) {
      std::remove(table.c_str());
      throw UsageError("--out", "writing '" + path + "' failed");
    }
  }
  std::remove(table.c_str());
}

int runIdentify(const IdentifyArgs& a) {
  const int given = !a.trial.empty() + !a.session.empty() + !a.subject.empty();
  if (given != 1) throw UsageError("--trial", "give exactly one of --trial, --session, --subject");
  sim::IdentifyOptions o;
  o.model = named("--model", [&] { return sim::parseControllerModel(a.model); });
  for (const std::string& item : a.gains) {
    for (std::string& name : splitAtCommas(item)) {
      if (!name.empty()) o.gains.push_back(std::move(name));
    }
  }
  o.bootstrap = static_cast<int>(parseCount(a.bootstrap, "--bootstrap"));
  if (o.bootstrap > 100000) throw UsageError("--bootstrap", "at most 100000 replicates");
  o.seed = parseCount(a.seed, "--seed");
  o.tau_max = parseNumber(a.tau_max, "--tau-max");
  if (!(o.tau_max > 0.0 && o.tau_max <= 2.0)) throw UsageError("--tau-max", "must be in (0, 2] s");
  o.threads = threadCount(static_cast<int>(parseCount(a.threads, "--threads")));
  const auto points = static_cast<int>(parseCount(a.chart_points, "--chart-points"));
  if (points < 2 || points > 400) throw UsageError("--chart-points", "must be in 2..400");
  const bool single = !a.trial.empty();
  if (!single && !a.png.empty())
    throw UsageError("--png", "draws one trial: give --trial, not --session or --subject");
  if (!a.png.empty()) checkPngFile(a.png, "--png");
  Shard shard;
  if (!a.shard.empty()) {
    shard = parseShard(a.shard);
    if (single) throw UsageError("--shard", "shards a batch: give --session or --subject");
    if (a.out.empty()) throw UsageError("--shard", "a shard writes a part file: give --out");
    if (!a.no_store) {
      // One writer per database file (data/writer_lock.h): N shards cannot all store.
      throw UsageError("--shard",
                       "a shard cannot store its results in the database (one writer per "
                       "file): add --no-store; the merged CSV holds every trial's results");
    }
  }

  std::vector<IdentifiedTrial> done;
  std::vector<Listed> ids;
  Job job;
  {
    data::TrialReader reader(a.db);
    ids = listTrials(reader, a);
    if (!single) job = describeJob(reader, a, o, ids);
    std::map<std::string, sim::CriticalDelay> critical;
    for (std::size_t u = 0; u < ids.size(); ++u) {
      if (!shard.has(static_cast<long long>(u))) continue;
      IdentifiedTrial t = identifyOne(reader, a, o, ids[u].id, single, ids[u].subject, critical);
      done.push_back(std::move(t));
    }
    if (single) job = describeJob(reader, a, o, ids);  // after the trial's own checks
  }
  if (single) {
    const sim::IdentifyResult& r = done[0].result;
    if (r.quality == sim::IdentifyQuality::TooShort || r.quality == sim::IdentifyQuality::FellEarly)
      throw UsageError("--trial", "trial " + a.trial + " cannot be identified: " + r.reason);
  }
  if (!a.no_store) store(a.db, done);
  if (!a.png.empty()) {
    if (done[0].result.quality != sim::IdentifyQuality::Ok) {
      throw UsageError("--png", "trial " + a.trial + " was not identified (" +
                                    std::string(sim::qualityName(done[0].result.quality)) +
                                    "): nothing to draw");
    }
    writePicture(a.png, done[0], points, o.threads);
  }
  if (!a.out.empty() || !single) {
    if (a.out.empty() && a.json) {
      nlohmann::ordered_json arr = nlohmann::ordered_json::array();
      for (const auto& t : done) arr.push_back(identifiedJson(t));
      std::cout << arr.dump(2) << '\n';
      return 0;
    }
    std::cout.flush();
    writeTable(a.out, done, job, shard, static_cast<long long>(ids.size()));
    if (a.out.empty()) return 0;
    if (shard.given) {
      std::cout << "identified " << done.size() << " of " << ids.size() << " trials of " << a.db
                << " (shard " << shard.k << "/" << shard.n << "): " << a.out << '\n';
      return 0;
    }
    if (!single) {
      std::cout << "identified " << done.size() << " trials of " << a.db << ": " << a.out << '\n';
      return 0;
    }
  }
  if (a.json) {
    nlohmann::ordered_json j = identifiedJson(done[0]);
    if (!a.png.empty()) j["png"] = a.png;
    std::cout << j.dump(2) << '\n';
  } else {
    printOne(done[0], std::cout);
    if (done[0].stored_id > 0)
      std::cout << "stored as identification " << done[0].stored_id << " in " << a.db << '\n';
    if (!a.png.empty()) std::cout << "picture: " << a.png << '\n';
  }
  return 0;
}

}  // namespace

void addAnalyzeIdentify(CLI::App& analyze, int& exit_code) {
  auto [cmd, args] = addSubcommand(
      analyze, exit_code, runIdentify, "identify",
      "Identify a stored trial's subject: own delay and gains with 95 % intervals, fit quality, "
      "and the point's place on the stability chart; stored in the database");
  addDatabaseArgument(*cmd, args->db);
  cmd->add_option("--trial", args->trial, "one trial id (trials.csv: trial_id)");
  cmd->add_option("--session", args->session, "every trial of a session (CSV, one row each)");
  cmd->add_option("--subject", args->subject, "every trial of a subject code (CSV)");
  cmd->add_option("--model", args->model, "the controller: pd, pda, pd-lag, gamma:N")
      ->capture_default_str();
  cmd->add_option("--gains", args->gains,
                  "the gains to fit, by the papers' names, e.g. P,D (default: every gain of the "
                  "plant and scheme)");
  cmd->add_option("--bootstrap", args->bootstrap, "parametric bootstrap replicates (0: none)")
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "seeds the bootstrap")->capture_default_str();
  cmd->add_option("--tau-max", args->tau_max, "longest own delay searched (s)")
      ->capture_default_str();
  cmd->add_option("--threads", args->threads, "threads (0 = both cores)")->capture_default_str();
  cmd->add_option("--out", args->out, "write the CSV (one row per trial) to this file");
  cmd->add_option("--png", args->png, "draw the input, the prediction and the chart (one trial)");
  cmd->add_option("--chart-points", args->chart_points, "--png: grid points per chart axis")
      ->capture_default_str();
  cmd->add_option("--shard", args->shard,
                  "K/N: identify shard K of N of a --session/--subject batch (the listed trials "
                  "u, from 0, with u mod N = K-1) into a part file for `analyze merge` (needs "
                  "--out and --no-store)");
  cmd->add_flag("--json", args->json, "print JSON (an array for --session/--subject)");
  cmd->add_flag("--no-store", args->no_store, "do not store the results in the database");
  cmd->add_flag("--no-critical-delay", args->no_critical_delay,
                "skip the plant's critical delay (a gamma kernel's scan takes seconds)");
}

}  // namespace balance::app
