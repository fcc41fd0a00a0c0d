// balancelab report: one self-contained HTML file per session (--session) or per subject across
// their sessions (--subject) that a lab can read and archive: provenance, the trial table with
// outcomes, survival time against the condition parameter, the staircase tracks, the
// psychometric fit with its interval (app/subject_fit.h), the stored identifications and the
// reaction-time section. Images are embedded as base64 PNG (app/html_report.h); --figures DIR
// keeps them as separate PNG files too.

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "app/analyze_commands.h"
#include "app/cli_util.h"
#include "app/commands.h"
#include "app/html_report.h"
#include "app/subject_fit.h"
#include "app/subject_rt.h"
#include "data/table_writer.h"
#include "figures/rt_figure.h"
#include "figures/session_figures.h"

namespace balance::app {

namespace {

struct ReportArgs {
  std::string db, session, subject, out, figures;
  std::string parameter = "visual_delay";
  std::string bootstrap = "1000";
  std::string seed = "1";
};

std::string reportNum(double v, int digits = 4) {
  return std::isfinite(v) ? formatNumber(v, digits) : std::string("");
}

void reportProvenance(HtmlPage& page, const data::SessionRecord& s) {
  page.heading("Session " + std::to_string(s.id) + " (subject " + s.subject + ", session number " +
               std::to_string(s.session_number) + ")");
  page.facts(
      {{"study", s.study + " version " + s.study_version},
       {"subject", s.subject},
       {"subject fields", s.subject_fields_json},
       {"protocol", s.protocol_path},
       {"protocol SHA-256", s.protocol_sha256},
       {"balancelab", s.app_version + " (git " + s.git_revision + ")"},
       {"seed", s.seed},
       {"host", s.host},
       {"mode", s.mode},
       {"input", s.input_source + (s.input_device_name.empty() ? "" : ", " + s.input_device_name)},
       {"display", std::to_string(s.display_width) + " x " + std::to_string(s.display_height) +
                       ", " + reportNum(s.refresh_hz) + " Hz"},
       {"started (UTC)", s.started_utc},
       {"ended (UTC)", s.ended_utc.value_or("(not ended)")},
       {"status", s.status + (s.status_reason.empty() ? "" : ": " + s.status_reason)},
       {"dropped samples, frames",
        std::to_string(s.dropped_samples) + ", " + std::to_string(s.dropped_frames)}});
}

int runReport(const ReportArgs& a) {
  if (a.session.empty() == a.subject.empty())
    throw UsageError("--session", "give exactly one of --session ID and --subject CODE");
  if (a.out.size() < 6 || a.out.substr(a.out.size() - 5) != ".html")
    throw UsageError("--out", quoteCut(a.out) + " does not end in .html");
  sim::PsychometricBootstrapOptions b;
  b.replicates = static_cast<int>(parseCount(a.bootstrap, "--bootstrap"));
  if (b.replicates > 100000) throw UsageError("--bootstrap", "at most 100000 replicates");
  b.seed = parseCount(a.seed, "--seed");
  b.threads = threadCount(0);

  data::TrialReader reader(a.db);
  std::vector<data::SessionRecord> sessions;
  std::string subject = a.subject;
  std::optional<std::int64_t> only;
  if (!a.session.empty()) {
    only = static_cast<std::int64_t>(parseCount(a.session, "--session"));
    const auto s = reader.session(*only);
    if (!s) {
      throw UsageError("--session", "no session " + a.session + " in " + a.db +
                                        " (sessions.json of `balancelab export` lists them)");
    }
    sessions.push_back(*s);
    subject = s->subject;
  } else {
    for (const auto& s : reader.sessions()) {
      if (s.subject == subject) sessions.push_back(s);
    }
    if (sessions.empty())
      throw UsageError("--subject", "no subject " + quoteCut(subject) + " in " + a.db);
  }

  // Figures go to --figures DIR, or to a temporary folder removed at the end.
  const bool keep = !a.figures.empty();
  const std::filesystem::path dir = keep ? std::filesystem::path(a.figures)
                                         : std::filesystem::temp_directory_path() /
                                               ("balancelab_report_" + std::to_string(::getpid()));
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw UsageError("--figures", "cannot create " + dir.string() + ": " + ec.message());
  // The temporary folder goes whatever happens (an unwritable --out, a figure that fails).
  struct RemoveAfter {
    std::filesystem::path path;
    ~RemoveAfter() {
      std::error_code e;
      if (!path.empty()) std::filesystem::remove_all(path, e);
    }
  } remove_after{keep ? std::filesystem::path() : dir};
  std::vector<std::string> written;
  const auto save = [&](const figures::Figure& f, const std::string& name) {
    const std::string path = (dir / name).string();
    f.save(path);
    written.push_back(path);
    return path;
  };

  HtmlPage page(only ? "balancelab report: session " + a.session + " (subject " + subject + ")"
                     : "balancelab report: subject " + subject);
  page.paragraph("Database " + a.db +
                 ". Success is the outcome 'succeeded'; practice trials are "
                 "listed but not fitted. Generated by balancelab report.");
  for (const auto& s : sessions) reportProvenance(page, s);

  // The trial table and the survival picture, every session in turn.
  page.heading("Trials");
  std::vector<std::vector<std::string>> rows;
  std::vector<figures::TrialMark> survival;
  double duration = 0.0;
  for (const auto& s : sessions) {
    data::TrialSelection sel;
    sel.session = s.id;
    for (const data::TrialRecord& t : reader.trials(sel)) {
      const std::optional<double> x = trialParameter(t, a.parameter);
      rows.push_back({std::to_string(s.id), std::to_string(t.index), std::to_string(t.block),
                      t.block_name, t.practice ? "yes" : "", t.condition_name,
                      x ? reportNum(*x, 6) : "", t.outcome.value_or(t.status),
                      t.survival_s ? reportNum(*t.survival_s) : "", t.reason});
      const std::string o = t.outcome.value_or("");
      if (!t.practice && x && (o == "succeeded" || o == "fell" || o == "timed_out")) {
        survival.push_back({*x, t.survival_s.value_or(0.0), o == "succeeded", false});
        duration = std::max(duration, t.duration);
      }
    }
  }
  page.table({"session", "trial", "block", "block name", "practice", "condition", a.parameter,
              "outcome", "survival [s]", "reason"},
             rows);
  SubjectData d;
  bool have_data = false;
  try {
    d = loadSubjectData(reader, a.db, subject, only, a.parameter);
    have_data = true;
  } catch (const UsageError& e) {
    page.paragraph(std::string("No psychometric data: ") + e.what());
  }
  const std::string xlabel = a.parameter + (d.unit.empty() ? "" : " [" + d.unit + "]");
  if (!survival.empty()) {
    page.heading("Survival time against " + a.parameter);
    page.image(
        save(figures::survivalFigure("survival time of each trial", xlabel, survival, duration),
             "survival.png"),
        "Survival time of each non-practice trial against " + a.parameter +
            " (green: succeeded, red: failed)");
  }

  // The staircase tracks, from the sessions' `staircase` events (level, outcome, reversal).
  int track = 0;
  for (const auto& s : sessions) {
    std::map<std::string, std::vector<figures::TrialMark>> by_parameter;
    for (const data::EventRow& e : reader.events(s.id)) {
      if (e.kind != "staircase") continue;
      const nlohmann::json j = nlohmann::json::parse(e.payload_json, nullptr, false);
      if (j.is_discarded()) continue;
      auto& v = by_parameter[j.value("parameter", "")];
      v.push_back({static_cast<double>(v.size() + 1), j.value("level", 0.0),
                   j.value("success", false), j.value("reversal", false)});
    }
    for (const auto& [parameter, marks] : by_parameter) {
      double estimate = std::nan("");
      for (const auto& st : d.staircases) {
        if (st.session == s.id && st.estimate) estimate = *st.estimate;
      }
      page.heading("Staircase on " + parameter + " (session " + std::to_string(s.id) + ")");
      page.image(
          save(figures::staircaseTrackFigure("staircase track, session " + std::to_string(s.id),
                                             parameter, marks, estimate),
               "staircase_" + std::to_string(++track) + ".png"),
          "The staircase's level trial by trial (green: succeeded, red: failed, blue "
          "rings: reversals); the dashed line is its estimate " +
              reportNum(estimate));
    }
  }

  // The psychometric fit.
  page.heading("Psychometric fit");
  if (have_data) {
    try {
      sim::PsychometricOptions o;
      const SubjectFit f = fitSubject(d, o, "auto", b);
      const auto ci = [](const sim::PsychometricInterval& i) {
        return std::isfinite(i.lo) ? "[" + reportNum(i.lo) + ", " + reportNum(i.hi) + "]"
                                   : std::string("(none)");
      };
      const std::string u = d.unit.empty() ? "" : " " + d.unit;
      page.facts(
          {{"model", std::string(sim::psychometricModelName(f.options.model)) + ", " +
                         (f.options.decreasing ? "decreasing" : "increasing") +
                         " (the more likely direction), guess 0, lapse fitted in [0, 0.1]"},
           {"trials, levels", std::to_string(f.fit.trials) + ", " + std::to_string(f.fit.levels)},
           {"threshold 50 % (of F)", reportNum(f.fit.threshold50) + u + " " + ci(f.threshold50_ci)},
           {"threshold 75 % (of F)", reportNum(f.fit.threshold75) + u + " " + ci(f.threshold75_ci)},
           {"width (5-95 %)", reportNum(f.fit.width) + u + " " + ci(f.width_ci)},
           {"lapse", reportNum(f.fit.lapse, 3)},
           {"deviance",
            reportNum(f.fit.deviance) + ", bootstrap p = " + reportNum(f.boot.deviance_p, 3)},
           {"intervals", f.interval_note},
           {"note", f.fit.bound_note}});
      page.image(save(figures::psychometricFigure(subjectPicture(d, f)), "psychometric.png"),
                 "Proportion of successes at each level (95 % Wilson intervals), the fitted "
                 "function, the 50 % threshold and its 95 % interval");
    } catch (const UsageError& e) {
      page.paragraph(std::string("Not fitted: ") + e.what());
    }
    for (const auto& st : d.staircases) {
      page.paragraph("Staircase estimate (session " + std::to_string(st.session) + ", block '" +
                     st.block_name + "', " + st.rule +
                     "): " + (st.estimate ? reportNum(*st.estimate) : std::string("none")) +
                     ", the mean of the last " + std::to_string(st.estimate_last) + " of " +
                     std::to_string(st.reversals.size()) + " reversals.");
    }
  }

  // The stored identifications (analyze identify).
  page.heading("Identification");
  std::vector<std::int64_t> ids;
  for (const auto& s : sessions) {
    data::TrialSelection sel;
    sel.session = s.id;
    for (const auto& t : reader.trials(sel)) ids.push_back(t.id);
  }
  std::vector<std::vector<std::string>> id_rows;
  for (const auto& r : reader.identifications(ids)) {
    const auto o = [](const std::optional<double>& v) { return v ? reportNum(*v) : std::string(); };
    id_rows.push_back({std::to_string(r.trial_id), r.model, r.quality, o(r.tau_s),
                       r.tau_s_lo ? "[" + o(r.tau_s_lo) + ", " + o(r.tau_s_hi) + "]" : "",
                       o(r.tau_total), r.chart_verdict, o(r.tau_crit), r.created_utc});
  }
  if (id_rows.empty()) {
    page.paragraph("No identified trials (balancelab analyze identify stores them).");
  } else {
    page.table({"trial", "model", "quality", "tau_s [s]", "95 % interval", "tau_total [s]", "chart",
                "tau_crit [s]", "identified (UTC)"},
               id_rows);
    page.paragraph(
        "The stability chart with a trial's point and its 95 % region: balancelab "
        "analyze identify DB --trial ID --png FILE.");
  }
  page.heading("Reaction time");
  {
    std::vector<std::int64_t> sids;
    for (const auto& s : sessions) sids.push_back(s.id);
    bool any = false;
    for (const char* task : kRtTasks) {
      const SubjectRt rt = loadSubjectRt(reader, sids, task);
      if (rt.trials == 0) continue;
      any = true;
      page.heading(std::string(task) + " reaction time", 3);
      const sim::RtSummary& s = rt.summary;
      const auto num = [](bool ok, double v) { return ok ? reportNum(v) : std::string("-"); };
      page.facts({{"trials (not practice)", std::to_string(rt.trials)},
                  {"valid (correct)", std::to_string(rt.valid)},
                  {"anticipations / misses",
                   std::to_string(rt.anticipations) + " / " + std::to_string(rt.misses)},
                  {"wrong direction / false alarms",
                   std::to_string(rt.wrong) + " / " + std::to_string(rt.false_alarms)},
                  {"median [s]", num(s.n > 0, s.median)},
                  {"mean [s]", num(s.n > 0, s.mean)},
                  {"SD [s]", num(s.n > 1, s.sd)},
                  {"ex-Gaussian mu, sigma, tau [s] (ML)",
                   s.fit.ok ? reportNum(s.fit.mu) + ", " + reportNum(s.fit.sigma) + ", " +
                                  reportNum(s.fit.tau)
                            : std::string("not fitted (fewer than 3 valid RTs)")}});
      if (s.n > 0) {
        page.image(
            save(figures::rtHistogramFigure(
                     {std::string(task) + " reaction times, subject " + subject, rt.rts, s, 0.02}),
                 std::string("reaction_time_") + task + ".png"),
            "Histogram of the valid reaction times with the fitted ex-Gaussian density "
            "and the median");
      }
    }
    if (!any) page.paragraph("No reaction-time trials.");
  }

  {
    std::ofstream f(a.out);
    f << page.html();
    if (!f) throw UsageError("--out", "cannot write " + a.out);
  }
  std::cout << "report: " << a.out << '\n';
  if (keep) {
    for (const auto& w : written) std::cout << "figure: " << w << '\n';
  }
  return 0;
}

}  // namespace

void addReportCommand(CLI::App& root, int& exit_code) {
  auto args = std::make_shared<ReportArgs>();
  CLI::App* cmd = root.add_subcommand(
      "report",
      "One self-contained HTML report of a session or a subject: provenance, trials, survival, "
      "staircases, the psychometric fit, identifications");
  cmd->add_option("DB", args->db, "the database")->required();
  cmd->add_option("--session", args->session, "the session");
  cmd->add_option("--subject", args->subject, "the subject, across their sessions");
  cmd->add_option("--out", args->out, "the HTML file to write")->required();
  cmd->add_option("--figures", args->figures, "also keep the figures as PNG files in this folder");
  cmd->add_option("--parameter", args->parameter, "the condition parameter (a trial key)")
      ->capture_default_str();
  cmd->add_option("--bootstrap", args->bootstrap, "bootstrap replicates of the fit")
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "seeds the bootstrap")->capture_default_str();
  cmd->callback([args, &exit_code] { exit_code = runReport(*args); });
}

}  // namespace balance::app
