#pragma once
// Provenance of a session started from the command line: app version and git revision
// (app/version.h), host, the command line itself, and the start time. data/ cannot include
// app/, so app/ fills these in.

#include <string>

#include "protocols/trial_sink.h"

namespace balance::app {

// A session's SessionInfo with every provenance field this process knows filled in.
protocols::SessionInfo cliSessionInfo();

// The command line of this process, words separated by spaces (from /proc/self/cmdline).
std::string commandLine();

}  // namespace balance::app
