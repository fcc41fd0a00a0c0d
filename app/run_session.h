#pragma once
// One session of a protocol as `balancelab run` runs it (app/cmd_run.cpp): the arguments,
// their checks, and the run itself. The set-up screen (app/launcher.h) fills the same
// arguments and calls the same function, so a session started there is the session the
// command line would have run (same store, SessionInfo, provenance and summary).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "app/cli_util.h"  // subjectCodeProblem: the rule this file's checks apply
#include "app/windowed_run.h"

namespace balance::app {

struct RunArgs {
  std::string protocol;
  std::string subject;
  std::string db;
  std::string seed;  // empty: drawn, printed and stored
  std::string input = "model";
  std::string session_number = "1";
  std::string counterbalance;
  std::vector<std::string> fields;  // name=value, as --field
  bool realtime = false;
  bool json = false;
  bool quiet = false;
  RunWindowArgs window;  // --window, --frames and their options (app/windowed_run.h)
};

// Every check `run` makes before it opens the database (protocol, subject, input, seed,
// fields, the session's own checks). Throws UsageError naming the argument ("PROTOCOL" or
// the protocol's path, "--subject", "--seed", "--field", "--input", "--input model", ...);
// a protocol's diagnostics are printed on stderr first, as `run` prints them.
void checkRun(const RunArgs& a);

// What a finished run amounts to (for the set-up screen's "last session" line).
struct RunOutcome {
  std::int64_t session_id = 0;
  std::string status;  // "completed", "aborted"
  int trials = 0;      // trials run
  std::uint64_t seed = 0;
};

// Runs the session and prints its summary (stdout) and progress (stderr); returns the exit
// code (0, 2 the window cannot open: no display, 3 samples dropped, 128 + the signal when
// SIGINT, SIGTERM or SIGHUP stopped it: app/stop_signals.h). Throws UsageError,
// data::DatabaseError.
int runSession(const RunArgs& a, RunOutcome* outcome = nullptr);

}  // namespace balance::app
