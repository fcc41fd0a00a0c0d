#pragma once
// The set-up screen's state (`balancelab` with no subcommand), without its window: what the
// experimenter typed, the loaded protocol, and every value checked with the rules of
// `balancelab run` (app/run_session.h), each rejected value with its one-line reason. When
// everything is accepted, choice() is the RunArgs `run PROTOCOL --subject S --db DB --window`
// would have had. Built with BALANCE_BUILD_UI only.
//
// Bundled protocols: the *.toml files of the bundled protocols' folder (app/resource_paths.h)
// and of the current directory (LauncherOptions::library_dirs).

#include <optional>
#include <string>
#include <vector>

#include "app/run_session.h"
#include "protocols/protocol.h"
#include "ui/setup_model.h"

namespace balance::app {

struct LauncherOptions {
  std::vector<std::string> library_dirs = defaultLibraryDirs();
  std::string db = "balancelab.db";  // the database field's first value
  RunWindowArgs window;              // the session window's options (as `run --window`)
  long long max_frames = 0;          // close the set-up screen after N frames (tests; 0: never)

  static std::vector<std::string> defaultLibraryDirs();
};

// The input devices the set-up screen offers, in its order (the first is the default).
const std::vector<std::string>& launcherInputs();

class LauncherState {
 public:
  explicit LauncherState(const LauncherOptions& o);

  ui::SetupFields& fields() { return fields_; }
  const ui::SetupView& view() const { return view_; }

  // Loads and validates the protocol named by the protocol field (protocols::loadProtocolFile):
  // on problems every diagnostic is listed as file:line:column: message.
  void load();
  // A bundled protocol: its path into the field, then load().
  void pick(int index);
  // Checks every value again (after an edit).
  void check();
  // The run's arguments, when every value is accepted (view().can_start).
  std::optional<RunArgs> choice() const;
  // After a session: `summary` becomes the last-session line, the subject code and the
  // subject fields and the seed are cleared (the next subject); protocol, db, device stay.
  void sessionEnded(const std::string& summary);

 private:
  RunArgs args() const;

  LauncherOptions opt_;
  ui::SetupFields fields_;
  ui::SetupView view_;
  std::optional<protocols::Protocol> protocol_;
  std::string loaded_path_;  // the path protocol_ was loaded from
};

}  // namespace balance::app
