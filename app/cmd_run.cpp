// balancelab run PROTOCOL --subject S01 --db out.db: one session of a protocol, headless,
// played by the model subject or a script, written to the trial database. The same session
// logic (protocols/session.h) drives the GUI.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>
#include <thread>

#include "app/cli_util.h"
#include "app/commands.h"
#include "app/run_session.h"
#include "app/session_provenance.h"
#include "app/stop_signals.h"
#include "data/database.h"
#include "data/digest.h"
#include "data/trial_store.h"
#include "protocols/headless_runner.h"
#include "protocols/memory_sink.h"
#include "protocols/protocol_parser.h"
#include "protocols/script_input.h"
#include "protocols/session.h"

namespace balance::app {

namespace {

class SteadyClock final : public protocols::RunClock {
 public:
  double now() override {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
  }
  void sleepUntil(double t) override {
    const auto target = std::chrono::steady_clock::time_point(
        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
            std::chrono::duration<double>(t)));
    std::this_thread::sleep_until(target);
  }
};

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

void progressLine(const protocols::TrialSummary& s) {
  std::string line = "trial " + std::to_string(s.index) + "  block " + std::to_string(s.block) +
                     " '" + s.block_name + "'  " + (s.practice ? "practice " : "") + "condition '" +
                     s.condition + "'";
  if (s.staircase) line += "  " + s.parameter + " = " + fixed(s.level, 4);
  if (s.attempt > 0) line += "  (repeat " + std::to_string(s.attempt) + ")";
  line += "  " + s.outcome + "  " + fixed(s.survival_s, 3) + " s";
  std::cerr << line << '\n';
}

// What the command line amounts to, checked before the database is touched.
struct PreparedRun {
  protocols::ProtocolLoad load;
  std::unique_ptr<protocols::InputScript> script;
  bool model = false;
  bool windowed = false;
  std::uint64_t seed = 0;
  protocols::SessionInfo info;
  protocols::SessionOptions options;
};

PreparedRun prepareRun(const RunArgs& a) {
  PreparedRun p;
  // Everything the command line says is checked before the database is touched.
  if (a.protocol.empty()) throw UsageError("PROTOCOL", "give the protocol file");
  if (const auto problem = subjectCodeProblem(a.subject)) throw UsageError("--subject", *problem);
  if (a.db.empty()) throw UsageError("--db", "give the database file to write (e.g. --db lab.db)");
  p.load = protocols::loadProtocolFile(a.protocol);
  const protocols::ProtocolLoad& load = p.load;
  if (!load.protocol) {
    // One problem (a missing file, a syntax error) is the one line; more are listed first.
    if (load.diagnostics.size() == 1) {
      throw UsageError(protocols::formatDiagnostic(a.protocol, load.diagnostics.front()));
    }
    for (const auto& d : load.diagnostics)
      std::cerr << protocols::formatDiagnostic(a.protocol, d) << '\n';
    throw UsageError(a.protocol,
                     std::to_string(load.diagnostics.size()) +
                         " problem(s) in the protocol (listed above); `balancelab check` "
                         "validates it");
  }
  const protocols::Protocol& protocol = *load.protocol;

  std::unique_ptr<protocols::InputScript>& script = p.script;
  bool& model = p.model;
  bool& windowed = p.windowed;
  bool device = false;
  if (const WindowedRun* ui = windowedRun()) {
    windowed = a.window.window;
    ui->check(a.window, a.input);
    device = windowed && a.input != "model" && a.input.rfind("script:", 0) != 0;
  }
  if (device) {
    // A device plays (the window's input); checked by WindowedRun::check.
  } else if (a.input == "model") {
    model = true;
  } else if (a.input.rfind("script:", 0) == 0) {
    try {
      script =
          std::make_unique<protocols::InputScript>(protocols::InputScript::load(a.input.substr(7)));
    } catch (const protocols::InputError& e) {
      if (e.diagnostics().size() == 1) {
        throw UsageError("--input", protocols::formatDiagnostic(e.file(), e.diagnostics()[0]));
      }
      std::cerr << e.what() << '\n';
      throw UsageError("--input",
                       "the input script has problems (listed above); format in README.md");
    }
  } else {
    throw UsageError("--input", quoteCut(a.input) +
                                    " is not accepted; accepted: model, script:FILE "
                                    "(devices need the windowed session, --window)");
  }

  std::uint64_t& seed = p.seed;
  if (a.seed.empty()) {
    std::random_device rd;
    seed = (static_cast<std::uint64_t>(rd()) << 32) ^ rd();
  } else {
    seed = parseCount(a.seed, "--seed");
  }

  protocols::SessionInfo& info = p.info;
  info = cliSessionInfo();
  info.subject = a.subject;
  info.session_number = static_cast<int>(parseCount(a.session_number, "--session-number"));
  if (info.session_number < 1) throw UsageError("--session-number", "must be >= 1");
  for (const auto& f : a.fields) {
    const auto eq = f.find('=');
    if (eq == std::string::npos || eq == 0)
      throw UsageError("--field", quoteCut(f) + " is not name=value");
    const std::string name = f.substr(0, eq);
    for (const auto& [known, value] : info.subject_fields) {
      if (known == name) {
        throw UsageError("--field", quoteCut(name) + " is given twice (" + quoteCut(value) +
                                        " and " + quoteCut(f.substr(eq + 1)) +
                                        "): give each field once");
      }
    }
    info.subject_fields.emplace_back(name, f.substr(eq + 1));
  }
  info.protocol_path = a.protocol;
  info.protocol_text = load.text;
  info.protocol_sha256 = data::sha256Hex(load.text);
  info.seed = seed;
  info.input_source = model ? "model" : a.input;
  info.input_device_name = model    ? "model subject (delayed PD, protocol's model.*)"
                           : device ? a.input  // the window fills in the device's own name
                                    : "script";
  info.input_device_id = model || device ? "" : a.input.substr(7);
  info.mode = windowed ? "window" : "headless";
  info.started_utc = data::utcNow();

  protocols::SessionOptions& options = p.options;
  options.model_subject = model;
  options.auto_start = true;
  options.utc_now = [] { return data::utcNow(); };
  if (!a.counterbalance.empty()) {
    options.counterbalance = static_cast<int>(parseCount(a.counterbalance, "--counterbalance"));
  }
  if (!a.quiet) options.on_trial_end = progressLine;

  // The session checks what depends on the protocol (model gains, subject fields, a Latin
  // square's subject number) before the database is opened.
  // (Constructing a session writes nothing: its sink is first used by begin().)
  {
    protocols::MemorySink unused;
    try {
      protocols::Session check(protocol, info, unused, options);
    } catch (const protocols::SessionError& e) {
      using Cause = protocols::SessionError::Cause;
      const char* arg = e.cause() == Cause::ModelSubject     ? "--input model"
                        : e.cause() == Cause::SubjectFields  ? "--field"
                        : e.cause() == Cause::Counterbalance ? "--subject"
                                                             : "PROTOCOL";
      throw UsageError(arg, e.what());
    }
  }
  return p;
}

}  // namespace

void checkRun(const RunArgs& a) {
  (void)prepareRun(a);
}

int runSession(const RunArgs& a, RunOutcome* outcome) {
  const StopSignals stop;  // SIGINT, SIGTERM, SIGHUP end the session cleanly (polled)
  PreparedRun p = prepareRun(a);
  const protocols::Protocol& protocol = *p.load.protocol;
  const std::unique_ptr<protocols::InputScript>& script = p.script;
  const bool windowed = p.windowed;
  const std::uint64_t seed = p.seed;
  const protocols::SessionInfo& info = p.info;
  const protocols::SessionOptions& options = p.options;
  // As fast as possible the session outruns any disk: the store then waits for room in its
  // queue instead of dropping samples. In real time it never waits (and counts any drop).
  data::StoreOptions store_options;
  store_options.block_when_full = !a.realtime && !windowed;
  const std::unique_ptr<data::TrialStore> store = data::openTrialStore(a.db, store_options);
  const WindowedRun* ui = windowedRun();
  std::unique_ptr<protocols::Session> headless;
  std::unique_ptr<OpenWindow> win;
  if (windowed) {
    try {
      win = ui->open({protocol, info, *store, options, script.get(), a.input}, a.window);
    } catch (const protocols::SessionError& e) {
      throw UsageError("PROTOCOL", e.what());
    } catch (const std::runtime_error& e) {
      // No display (or no GL 3.3): one line and exit 2, as the set-up screen and `window`.
      std::cerr << "balancelab run: " << e.what() << '\n';
      return kExitUsage;
    }
  }
  protocols::TrialSink* sink = store.get();
  const std::unique_ptr<protocols::TrialSink> frame_sink =
      ui != nullptr ? ui->frameSink(a.window, *store, [&headless] { return headless.get(); })
                    : nullptr;
  if (frame_sink) sink = frame_sink.get();
  if (!windowed) headless = std::make_unique<protocols::Session>(protocol, info, *sink, options);
  const protocols::Session* session = windowed ? &win->session() : headless.get();
  if (!a.quiet) {
    std::cerr << "balancelab run: " << protocol.study.name << " v" << protocol.study.version
              << ", subject " << a.subject << ", seed " << seed << ", input " << info.input_source
              << ", "
              << (windowed     ? "in the window"
                  : a.realtime ? "real time"
                               : "as fast as possible")
              << " -> " << a.db << '\n';
  }

  if (windowed) {
    win->run([] { return StopSignals::requested(); });
  } else {
    SteadyClock clock;
    protocols::HeadlessOptions ho;
    ho.script = script.get();
    ho.clock = a.realtime ? &clock : nullptr;
    ho.stop_requested = [] { return StopSignals::requested(); };
    protocols::runHeadless(*headless, ho);
  }
  store->flush();
  const data::StoreStats stats = store->stats();

  const auto& results = session->results();
  if (outcome != nullptr) {
    *outcome =
        RunOutcome{session->sessionId(), session->status(), static_cast<int>(results.size()), seed};
  }
  int succeeded = 0, fell = 0, timed_out = 0, aborted = 0;
  nlohmann::ordered_json trials = nlohmann::ordered_json::array();
  for (const auto& r : results) {
    succeeded += r.outcome == "succeeded";
    fell += r.outcome == "fell";
    timed_out += r.outcome == "timed_out";
    aborted += r.outcome == "aborted";
    nlohmann::ordered_json t{
        {"index", r.index},           {"block", r.block},       {"block_name", r.block_name},
        {"condition", r.condition},   {"practice", r.practice}, {"repetition", r.repetition},
        {"attempt", r.attempt},       {"seed", r.seed},         {"outcome", r.outcome},
        {"survival_s", r.survival_s}, {"reason", r.reason}};
    if (r.staircase) t["staircase"] = {{"parameter", r.parameter}, {"level", r.level}};
    trials.push_back(std::move(t));
  }
  nlohmann::ordered_json stairs = nlohmann::ordered_json::array();
  for (const auto& s : session->staircases()) {
    nlohmann::ordered_json j{{"block", s.block},           {"block_name", s.block_name},
                             {"parameter", s.parameter},   {"rule", s.rule},
                             {"trials", s.trials},         {"reversals", s.reversals},
                             {"final_step", s.final_step}, {"estimate_last", s.estimate_last}};
    j["estimate"] = std::isfinite(s.estimate) ? nlohmann::ordered_json(s.estimate) : nullptr;
    stairs.push_back(std::move(j));
  }
  if (a.json) {
    nlohmann::ordered_json j{{"status", session->status()},
                             {"db", a.db},
                             {"session_id", session->sessionId()},
                             {"study", protocol.study.name},
                             {"study_version", protocol.study.version},
                             {"protocol", a.protocol},
                             {"protocol_sha256", info.protocol_sha256},
                             {"subject", a.subject},
                             {"seed", seed},
                             {"input", info.input_source},
                             {"trials", trials},
                             {"staircases", stairs},
                             {"samples_dropped", stats.samples_dropped}};
    std::cout << j.dump(2) << '\n';
  } else {
    std::cout << "session " << session->sessionId() << " " << session->status() << ": "
              << results.size() << " trials (" << succeeded << " succeeded, " << fell << " fell, "
              << timed_out << " timed out, " << aborted << " aborted), subject " << a.subject
              << ", seed " << seed << " -> " << a.db << '\n';
    for (const auto& s : session->staircases()) {
      std::cout << "staircase '" << s.block_name << "' on " << s.parameter << ": threshold "
                << (std::isfinite(s.estimate) ? fixed(s.estimate, 4) : std::string("none"))
                << " (mean of the last " << s.estimate_last << " of " << s.reversals.size()
                << " reversals, " << s.trials << " trials, final step " << s.final_step << ")\n";
    }
  }
  if (stats.samples_dropped > 0) {
    std::cerr << "balancelab run: " << stats.samples_dropped
              << " samples were dropped (the database could not keep up); see the queue_overflow "
                 "events\n";
    return kExitData;
  }
  return StopSignals::exitCode();
}

void addRunCommand(CLI::App& root, int& exit_code) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd = root.add_subcommand(
      "run",
      "Run one session of a protocol headless (model subject or script) into the trial database");
  cmd->add_option("PROTOCOL", args->protocol, "the protocol file (TOML; protocols/README.md)");
  cmd->add_option("--subject", args->subject, "pseudonymous subject code, e.g. S01 (no names)")
      ->required();
  cmd->add_option("--db", args->db, "the trial database to write (created if missing)")->required();
  cmd->add_option("--seed", args->seed,
                  "session seed: the schedule's shuffles and every trial's seed (default: drawn at "
                  "random, printed and stored)");
  cmd->add_option("--input", args->input,
                  "who plays: model (the protocol's model subject) or script:FILE "
                  "(CSV t,u; README.md)")
      ->capture_default_str();
  cmd->add_flag(
      "--realtime", args->realtime,
      "pace the session by the wall clock (countdowns, trials, rests take their real time)");
  cmd->add_option("--session-number", args->session_number,
                  "the subject's session number in this study")
      ->capture_default_str();
  cmd->add_option("--field", args->fields,
                  "a subject field the protocol declares, name=value (repeatable)");
  cmd->add_option("--counterbalance", args->counterbalance,
                  "Latin-square row index (0-based), instead of the number in the subject code");
  cmd->add_flag("--json", args->json, "print a JSON summary on stdout");
  if (const WindowedRun* ui = windowedRun()) ui->addOptions(*cmd, args->window);
  cmd->add_flag("--quiet", args->quiet, "no progress lines on stderr");
  cmd->footer(
      "\nProgress: one line per trial on stderr. Exit codes: 0 done, 2 bad arguments or protocol, "
      "3 unusable database, 130/143/129 stopped by SIGINT/SIGTERM/SIGHUP (the session is kept, "
      "marked aborted).\n"
      "Example: balancelab run protocols/library/quickstart.toml --subject S01 --db demo.db");
  cmd->callback([args, &exit_code] { exit_code = runSession(*args); });
}

}  // namespace balance::app
