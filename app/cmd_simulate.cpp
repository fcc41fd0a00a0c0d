// balancelab simulate: one trial with the model subject, headless, as fast as possible.

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/catalog.h"
#include "app/cli_util.h"
#include "app/commands.h"
#include "app/session_provenance.h"
#include "app/stop_signals.h"
#include "app/subcommand.h"
#include "app/trial_options.h"
#include "data/digest.h"
#include "data/table_writer.h"
#include "data/trial_config_json.h"
#include "data/trial_store.h"
#include "sim/gains.h"
#include "sim/model_code.h"
#include "sim/simulation.h"
#include "sim/trial_runner.h"

namespace balance::app {

namespace {

struct SimulateArgs {
  TrialOptions trial;
  std::string out;
  bool json = false;
  std::string db;                 // record the run as a one-trial session
  std::string subject = "model";  // its subject code
  std::string session = "1";      // and session number
  std::string noise_tau = "0";    // s, coloured motor noise (sim/subject_model.h)
  std::string output_lag = "0";   // s, the model subject's output lag
};

int sessionNumber(const SimulateArgs& a) {
  const unsigned long long n = parseCount(a.session, "--session");
  if (n < 1 || n > 1000000) throw UsageError("--session", "must be from 1 to 1000000");
  return static_cast<int>(n);
}

// The --db options, checked before anything runs: the same subject-code rule as `run`.
void checkSessionOptions(const SimulateArgs& a) {
  if (a.db.empty()) return;
  if (const auto problem = subjectCodeProblem(a.subject)) throw UsageError("--subject", *problem);
  sessionNumber(a);
}

// --noise-tau and --output-lag on top of the shared trial options.
sim::TrialConfig simulateConfig(const SimulateArgs& a) {
  sim::TrialConfig c = buildTrialConfig(a.trial);
  c.noise_tau = parseNumber(a.noise_tau, "--noise-tau");
  if (!(c.noise_tau >= 0)) throw UsageError("--noise-tau", "must be >= 0 s");
  c.output_lag = parseNumber(a.output_lag, "--output-lag");
  if (!(c.output_lag >= 0)) throw UsageError("--output-lag", "must be >= 0 s");
  return c;
}

// The run as a one-trial session of study "simulate" (provenance: the command line).
std::unique_ptr<data::TrialStore> openSession(const SimulateArgs& a, const sim::TrialConfig& c,
                                              std::int64_t& session_id, std::int64_t& trial_id) {
  data::StoreOptions o;
  o.block_when_full = true;  // not real-time: as fast as the disk, nothing dropped
  auto store = data::openTrialStore(a.db, o);
  protocols::SessionInfo info = cliSessionInfo();
  info.study = "simulate";
  info.subject = a.subject;
  info.session_number = sessionNumber(a);
  info.protocol_text = commandLine();
  info.seed = c.seed;
  info.schedule_json = "[" + data::trialConfigToJson(c) + "]";
  info.input_source = "model";
  session_id = store->beginSession(info);
  protocols::TrialInfo t;
  t.index = 1;
  t.block = 1;
  t.block_name = "simulate";
  t.config = c;
  trial_id = store->beginTrial(t);
  return store;
}

// The time series: one row per physics step, full precision (%.17g round-trips).
std::vector<std::string> seriesColumns(const sim::Plant& p) {
  std::vector<std::string> columns = {"t", "input", "mv_cmd", "mv"};
  for (int i = 0; i < p.stateSize(); ++i) columns.push_back(p.stateName(i));
  for (int i = 0; i < p.stateSize(); ++i) columns.push_back("perceived_" + p.stateName(i));
  return columns;
}

void seriesRow(data::TableWriter& w, const sim::StepRecord& r) {
  constexpr int kDigits = 17;
  for (const double v : {r.t, r.input, r.mv_cmd, r.mv}) w.number(v, kDigits);
  for (int i = 0; i < r.state.size(); ++i) w.number(r.state[i], kDigits);
  for (int i = 0; i < r.displayed.size(); ++i) w.number(r.displayed[i], kDigits);
  w.endRow();
}

// Every step of the run: the state hash (every state, in order, as raw IEEE doubles), the
// largest |state|, and the time series and database when asked for.
struct RunSink : sim::StepSink {
  data::Sha256 hash;
  sim::State max_abs;
  data::TableWriter* csv = nullptr;
  data::TrialStore* store = nullptr;

  explicit RunSink(int width) : max_abs(sim::State::Zero(width)) {}
  void onStep(const sim::Simulation&, const sim::StepRecord& rec) override {
    add(rec.state);
    if (csv != nullptr) seriesRow(*csv, rec);
    if (store != nullptr) store->sample(rec);
  }
  void add(const sim::State& x) {
    hash.update(x.data(), sizeof(double) * static_cast<std::size_t>(x.size()));
    max_abs = max_abs.cwiseMax(x.cwiseAbs());
  }
};

int runSimulate(const SimulateArgs& a) {
  const sim::TrialConfig c = simulateConfig(a);
  checkSessionOptions(a);
  const StopSignals stop;  // SIGINT, SIGTERM, SIGHUP: the trial ends aborted (app/stop_signals.h)
  const sim::ResolvedTrial r = sim::resolve(c);
  sim::Simulation s(r.plant, r.spec);
  const sim::Plant& p = s.plant();
  std::unique_ptr<data::TableWriter> csv;
  if (!a.out.empty()) {
    try {
      csv = std::make_unique<data::TableWriter>(a.out, data::TableFormat::Csv, seriesColumns(p));
    } catch (const data::ExportError& e) {
      throw UsageError("--out", e.what());
    }
  }
  std::int64_t session_id = 0;
  std::int64_t trial_id = 0;
  std::unique_ptr<data::TrialStore> store;
  if (!a.db.empty()) store = openSession(a, c, session_id, trial_id);

  const int width = p.stateSize();
  RunSink sink(width);
  sink.csv = csv.get();
  sink.store = store.get();
  // Step by step rather than runToEnd: a stop signal ends the trial between two steps.
  sim::TrialRun run(s, sim::durationSteps(c.duration, c.dt));
  while (!run.finished() && !StopSignals::requested()) sink.onStep(s, run.stepOnce());
  const sim::State& fin = s.state();
  sink.add(fin);
  const sim::State& max_abs = sink.max_abs;
  if (csv) {
    try {
      csv->close();
    } catch (const data::ExportError& e) {
      throw UsageError("--out", e.what());
    }
  }

  const bool fell = s.failure() != nullptr;
  const double survived = fell ? s.failureTime() : s.time();
  const bool stopped = StopSignals::requested();
  if (store) {
    if (stopped) {
      store->endTrial({"aborted", survived, "stopped by a signal", "", std::nullopt});
      store->endSession("aborted");
    } else {
      store->endTrial(
          {fell ? "fell" : "timed_out", survived, fell ? s.failure() : "", "", std::nullopt});
      store->endSession("completed");
    }
  }
  nlohmann::ordered_json j;
  j["outcome"] = stopped ? "aborted" : fell ? "fell" : "survived";
  j["survived_s"] = survived;
  j["steps"] = s.stepIndex();
  j["reason"] = fell ? s.failure() : "";
  j["plant"] = std::string(sim::plantName(c.plant));
  j["actuation"] = std::string(sim::actuationName(c.plant, c.actuation));
  if (!a.trial.model.empty()) j["model"] = a.trial.model;
  j["delay_s"] = c.reaction_delay;
  j["visual_delay_s"] = c.visual_delay;
  j["kernel"] = sim::formatKernel(c.kernel);
  j["seed"] = c.seed;
  for (const auto& [name, value] : sim::listGains(p, c.actuation, r.spec.model->gains)) {
    j["gains"][name] = value;
  }
  for (int i = 0; i < width; ++i) {
    j["final_state"][p.stateName(i)] = fin[i];
    j["max_abs"][p.stateName(i)] = max_abs[i];
  }
  j["state_hash"] = sink.hash.hex();
  if (store) {
    j["db"] = a.db;
    j["session_id"] = session_id;
    j["trial_id"] = trial_id;
  }
  if (a.json) {
    std::cout << j.dump(2) << '\n';
  } else {
    std::cout << "simulated " << j["plant"].get<std::string>() << " under "
              << j["actuation"].get<std::string>() << " control, delay " << c.reaction_delay
              << " s (" << j["kernel"].get<std::string>() << "), seed " << c.seed << '\n';
    if (fell) {
      std::cout << "outcome: fell after " << survived << " s (" << s.failure() << ")\n";
    } else {
      std::cout << "outcome: survived " << survived << " s (" << s.stepIndex() << " steps)\n";
    }
    std::cout << "final state:";
    for (int i = 0; i < width; ++i) std::cout << ' ' << p.stateName(i) << '=' << fin[i];
    std::cout << "\nmax |state|:";
    for (int i = 0; i < width; ++i) std::cout << ' ' << p.stateName(i) << '=' << max_abs[i];
    std::cout << "\nstate hash: " << j["state_hash"].get<std::string>() << '\n';
    if (!a.out.empty()) std::cout << "time series: " << a.out << '\n';
    if (store) {
      std::cout << "database: " << a.db << " (session " << session_id << ", trial " << trial_id
                << ")\n";
    }
  }
  return StopSignals::exitCode();
}

}  // namespace

void addSimulateCommand(CLI::App& root, int& exit_code) {
  auto [cmd, args] = addSubcommand(
      root, exit_code, runSimulate, "simulate",
      "Run one trial with the model subject (delayed PD), headless, as fast as possible");
  addTrialOptions(*cmd, args->trial);
  cmd->add_option("--noise-tau", args->noise_tau,
                  "coloured motor noise: time constant (s) of a first-order low-pass "
                  "(Ornstein-Uhlenbeck) process of standard deviation --noise, stepped every "
                  "physics step (--noise-period is then not used); 0 = white, held noise")
      ->capture_default_str();
  cmd->add_option("--output-lag", args->output_lag,
                  "first-order lag (time constant, s) on the model subject's command, noise "
                  "included (a neuromuscular lag); 0 = none")
      ->capture_default_str();
  cmd->add_option("--out", args->out,
                  "write the time series CSV (t, input, mv_cmd, mv, state, perceived state)");
  cmd->add_flag("--json", args->json, "print one JSON object instead of the summary");
  cmd->add_option("--db", args->db,
                  "record the run in a balancelab database (created if missing) as a one-trial "
                  "session of study 'simulate'");
  cmd->add_option("--subject", args->subject, "subject code of that session")
      ->capture_default_str();
  cmd->add_option("--session", args->session, "session number of that session")
      ->capture_default_str();
  cmd->footer("\n" + modelCatalog());
}

}  // namespace balance::app
