#pragma once
// Signals that ask a command to stop: SIGINT (Ctrl-C), SIGTERM (a lab PC shutting down, a
// cluster scheduler ending a job, `kill`) and SIGHUP (the terminal closed). While a
// StopSignals guard lives, each of them only raises a flag the command polls: the running
// trial is recorded as aborted, the session is marked, and the command exits with
// 128 + the signal's number (130, 143, 129), as a shell reports a process ended by it.
// Without the guard (outside a session) they end the process as usual.

namespace balance::app {

// Sets the signal dispositions every command shares (main() calls it first): SIGXFSZ is
// ignored, so a file-size limit (ulimit -f) makes write() fail with EFBIG, which reaches the
// error path (one line, exit 3, the session marked failed), instead of killing the process.
void setUpProcessSignals();

class StopSignals {
 public:
  StopSignals();   // installs the handlers, clears the flag
  ~StopSignals();  // restores the previous handlers
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  // A stop signal arrived (async-signal-safe to poll from any thread).
  static bool requested();
  // 128 + the first stop signal received, or 0.
  static int exitCode();
};

}  // namespace balance::app
