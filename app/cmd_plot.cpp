// balancelab plot: a logged trial as an analyst looks at it first (the state, true and as
// displayed, the input and the mv against time with their units, the failure limits, the
// events), or a session's survival time by condition; PNG, SVG or PDF through figures/.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <memory>

#include "app/cli_util.h"
#include "app/commands.h"
#include "app/subcommand.h"
#include "data/atomic_file.h"
#include "data/sample_columns.h"
#include "data/table_writer.h"
#include "data/trial_reader.h"
#include "figures/time_series.h"

namespace balance::app {

namespace {

struct PlotArgs {
  std::string db;
  std::string trial;
  std::string session;
  std::string out;
  std::string size = "1000x260";
};

// Points per line on the page: a few per pixel column keep every peak (figures::decimate).
constexpr std::size_t kBuckets = 1500;

constexpr figures::Color kTrue = figures::Color::rgb8(0, 90, 181);
constexpr figures::Color kShown = figures::Color::rgb8(220, 120, 0);

std::string label(const std::string& name, const std::string& unit) {
  return unit.empty() ? name : name + " [" + unit + "]";
}

figures::Page trialPage(data::TrialReader& reader, const data::TrialRecord& t, int width,
                        int panel_height) {
  const std::vector<data::SampleColumn> columns = data::sampleColumnsOf(t);
  std::vector<std::vector<double>> values(columns.size());
  reader.forEachSample(t.id, [&](const data::StoredSample& s) {
    for (std::size_t c = 0; c < columns.size(); ++c) {
      values[c].push_back(data::sampleValue(s, columns[c]));
    }
  });
  const std::vector<double>& time = values[1];  // t
  const auto column = [&](const std::string& name) -> int {
    for (std::size_t c = 0; c < columns.size(); ++c) {
      if (columns[c].name == name) return static_cast<int>(c);
    }
    return -1;
  };
  const auto line = [&](int c, const std::string& legend, figures::Color color, bool dashed) {
    return figures::Series{legend, figures::decimate(time, values[c], kBuckets), color, dashed};
  };

  std::vector<figures::TimePanel> panels;
  for (const data::SampleColumn& c : columns) {
    // the coordinates (their rates would double the page for little at a first look)
    if (c.source != data::SampleColumn::Source::State || c.state >= 3) continue;
    figures::TimePanel p{label(c.name, c.unit), {}, {}};
    p.series.push_back(line(column(c.name), "true", kTrue, false));
    const int shown = column("perceived_" + c.name);
    if (shown >= 0) p.series.push_back(line(shown, "displayed", kShown, true));
    for (const data::TrialParam& q : t.params) {
      if (q.name == c.name + "_max" && std::isfinite(q.value)) p.limits = {-q.value, q.value};
    }
    panels.push_back(std::move(p));
  }
  figures::TimePanel input{"input u [1]", {line(column("input"), "input u", kTrue, false)}, {}};
  panels.push_back(std::move(input));
  figures::TimePanel mv{label("mv", t.mv_unit),
                        {line(column("mv_cmd"), "mv commanded", kShown, true),
                         line(column("mv"), "mv applied", kTrue, false)},
                        {}};
  if (t.saturation) mv.limits = {-*t.saturation, *t.saturation};
  panels.push_back(std::move(mv));

  std::vector<figures::TimeMark> marks;
  for (const data::EventRow& e : reader.events(t.session_id)) {
    if (e.trial_id == t.id) marks.push_back({e.t, e.kind});
  }
  if (t.end_t) marks.push_back({*t.end_t, "end (" + t.outcome.value_or(t.status) + ")"});

  const double t0 = time.empty() ? 0.0 : time.front();
  const double t1 = time.empty() ? t.duration : std::max(time.back(), t0 + t.dt);
  std::string title = "trial " + std::to_string(t.id) + " (" + t.plant + ", " +
                      (t.condition_name.empty() ? "no condition" : t.condition_name) + ")";
  if (t.outcome) title += ": " + *t.outcome;
  if (t.survival_s) title += " after " + data::formatNumber(*t.survival_s) + " s";
  return figures::timeSeriesPage(title, panels, marks, t0, t1, width, panel_height);
}

// Survival time of each trial of a session against its condition (conditions in order of
// first appearance; a short black line at each condition's mean).
figures::Page sessionPage(data::TrialReader& reader, std::int64_t session, int width, int height) {
  data::TrialSelection sel;
  sel.session = session;
  const std::vector<data::TrialRecord> trials = reader.trials(sel);
  std::vector<std::string> conditions;
  std::map<std::string, std::vector<double>> survival;
  double top = 1.0;
  for (const data::TrialRecord& t : trials) {
    const std::string c = t.condition_name.empty() ? "(none)" : t.condition_name;
    if (!survival.count(c)) conditions.push_back(c);
    const double s = t.survival_s.value_or(t.end_t.value_or(0.0));
    survival[c].push_back(s);
    top = std::max({top, s, t.duration});
  }
  figures::Figure f(width, height);
  f.setTitle("session " + std::to_string(session) + ": survival time by condition (" +
             std::to_string(trials.size()) + " trials)");
  f.setX({"condition (index, see legend)", -0.5, std::max(0.5, conditions.size() - 0.5)});
  f.setY({"survival time [s]", 0.0, 1.05 * top});
  static constexpr figures::Color kColors[] = {
      figures::Color::rgb8(0, 114, 178),  figures::Color::rgb8(213, 94, 0),
      figures::Color::rgb8(0, 158, 115),  figures::Color::rgb8(204, 121, 167),
      figures::Color::rgb8(230, 159, 0),  figures::Color::rgb8(86, 180, 233),
      figures::Color::rgb8(120, 120, 120)};
  for (std::size_t i = 0; i < conditions.size(); ++i) {
    const std::vector<double>& v = survival[conditions[i]];
    std::vector<figures::Point> pts;
    for (std::size_t k = 0; k < v.size(); ++k) {
      // spread repeated trials a little sideways so equal times stay visible
      const double dx = v.size() > 1 ? 0.3 * (static_cast<double>(k) / (v.size() - 1) - 0.5) : 0;
      pts.push_back({static_cast<double>(i) + dx, v[k]});
    }
    double mean = 0;
    for (double x : v) mean += x / static_cast<double>(v.size());
    const double x = static_cast<double>(i);
    f.add(figures::LineLayer{{{x - 0.3, mean}, {x + 0.3, mean}}, figures::kBlack, 2.0, false, ""});
    f.add(figures::ScatterLayer{pts, kColors[i % std::size(kColors)], 4.0,
                                std::to_string(i) + ": " + conditions[i]});
  }
  f.addLegend({figures::LegendEntry::Mark::Line, figures::kBlack, "mean", {}});
  figures::Page page(width);
  page.add(std::move(f));
  return page;
}

int runPlot(const PlotArgs& a) {
  if (a.trial.empty() == a.session.empty()) {
    throw UsageError("--trial",
                     "give --trial ID (a trial's figure) or --session ID (survival "
                     "by condition), one of them");
  }
  if (a.out.empty()) throw UsageError("--out", "give the figure file (.png, .svg or .pdf)");
  try {
    figures::formatOf(a.out);
  } catch (const std::invalid_argument& e) {
    throw UsageError("--out", e.what());
  }
  const std::size_t x = a.size.find('x');
  if (x == std::string::npos) throw UsageError("--size", "give WIDTHxPANEL_HEIGHT, e.g. 1000x260");
  const auto w = static_cast<int>(parseCount(a.size.substr(0, x), "--size"));
  const auto h = static_cast<int>(parseCount(a.size.substr(x + 1), "--size"));
  if (w < 300 || w > 8000 || h < 120 || h > 4000) {
    throw UsageError("--size", "'" + a.size + "': width 300-8000 px, panel height 120-4000 px");
  }
  data::TrialReader reader(a.db);
  figures::Page page(w);
  if (!a.trial.empty()) {
    const auto id = static_cast<std::int64_t>(parseCount(a.trial, "--trial"));
    const std::optional<data::TrialRecord> t = reader.trial(id);
    if (!t) throw UsageError("--trial", "no trial " + a.trial + " in " + a.db);
    page = trialPage(reader, *t, w, h);
  } else {
    const auto id = static_cast<std::int64_t>(parseCount(a.session, "--session"));
    if (!reader.session(id))
      throw UsageError("--session", "no session " + a.session + " in " + a.db);
    page = sessionPage(reader, id, w, std::max(h * 2, 400));
  }
  try {
    page.save(a.out);
  } catch (const std::runtime_error& e) {
    throw data::ExportError(e.what());  // a file that cannot be written: exit 3
  }
  std::cout << "plot: " << a.out << '\n';
  return 0;
}

}  // namespace

void addPlotCommand(CLI::App& root, int& exit_code) {
  auto [cmd, a] = addSubcommand(
      root, exit_code, runPlot, "plot",
      "Plot a logged trial (state true and displayed, input, mv against time; limits, events) "
      "or a session's survival time by condition, as PNG, SVG or PDF");
  addDatabaseArgument(*cmd, a->db);
  cmd->add_option("--trial", a->trial, "the trial id (trials.csv's trial_id)");
  cmd->add_option("--session", a->session, "a session id: survival time against condition");
  cmd->add_option("--out", a->out, "the figure: FILE.png, FILE.svg or FILE.pdf")->required();
  cmd->add_option("--size", a->size, "page width x height of each panel, px (pt in SVG/PDF)")
      ->capture_default_str();
}

}  // namespace balance::app
