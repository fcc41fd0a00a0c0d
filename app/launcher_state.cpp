#include "app/launcher_state.h"

#include <algorithm>
#include <filesystem>
#include <system_error>

#include "app/cli_util.h"
#include "app/resource_paths.h"
#include "protocols/protocol_parser.h"

namespace balance::app {

namespace fs = std::filesystem;

namespace {

// "name: 2 conditions x 3 repetitions, shuffled" (what cmd_check counts, per block).
std::string blockLine(const protocols::Block& b) {
  std::string s = b.name + (b.practice ? " (practice)" : "") + ": ";
  if (b.staircase) {
    s += "staircase on " + b.staircase->parameter;
  } else {
    s += std::to_string(b.conditions.size()) + " condition(s) x " + std::to_string(b.repetitions) +
         " = " + std::to_string(b.conditions.size() * b.repetitions) + " trials, " +
         protocols::blockOrderName(b.order);
  }
  return s;
}

// The text after "arg: " of a UsageError (the panel shows it next to the argument's field).
std::string afterArg(const std::string& what, const std::string& arg) {
  const std::string prefix = arg + ": ";
  return what.rfind(prefix, 0) == 0 ? what.substr(prefix.size()) : what;
}

// A path as the experimenter would type it: relative to the current directory when it is
// under it (what `run` is then given and stores), else as found.
std::string shortPath(const fs::path& p) {
  std::error_code ec;
  const fs::path rel = fs::relative(p, fs::current_path(ec), ec);
  if (ec || rel.empty() || *rel.begin() == "..") return p.lexically_normal().string();
  return rel.string();
}

}  // namespace

std::vector<std::string> LauncherOptions::defaultLibraryDirs() {
  std::vector<std::string> dirs;
  if (const ResourceDir d = findResourceDir(Resource::Protocols); d.found())
    dirs.push_back(d.path.string());
  dirs.emplace_back(".");
  return dirs;
}

const std::vector<std::string>& launcherInputs() {
  static const std::vector<std::string> inputs{"joystick", "mouse", "mouse-relative", "keyboard",
                                               "model"};
  return inputs;
}

LauncherState::LauncherState(const LauncherOptions& o) : opt_(o) {
  view_.inputs = launcherInputs();
  fields_.db.set(opt_.db);
  fields_.fullscreen = opt_.window.fullscreen;
  fields_.display.set(opt_.window.display);
  fields_.console_window = !opt_.window.console_display.empty();
  fields_.console_display.set(opt_.window.console_display.empty() ? "0"
                                                                  : opt_.window.console_display);
  std::string shown;
  std::vector<fs::path> seen;  // canonical paths: a folder given twice lists its files once
  for (const std::string& dir : opt_.library_dirs) {
    std::error_code ec;
    std::vector<std::string> found;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
      const fs::path canonical = fs::weakly_canonical(e.path(), ec);
      if (std::find(seen.begin(), seen.end(), canonical) != seen.end()) continue;
      if (e.path().extension() == ".toml" && e.is_regular_file(ec)) {
        seen.push_back(canonical);
        found.push_back(shortPath(e.path()));
      }
    }
    if (found.empty()) continue;
    std::sort(found.begin(), found.end());
    view_.library.insert(view_.library.end(), found.begin(), found.end());
    shown += (shown.empty() ? "" : ", ") +
             (dir == "." ? std::string("current directory") : shortPath(dir));
  }
  view_.library_dir = shown;
  check();
}

void LauncherState::pick(int index) {
  if (index < 0 || index >= static_cast<int>(view_.library.size())) return;
  fields_.protocol.set(view_.library[static_cast<std::size_t>(index)]);
  load();
}

void LauncherState::load() {
  const std::string path = fields_.protocol.str();
  protocol_.reset();
  loaded_path_ = path;
  view_.diagnostics.clear();
  view_.blocks.clear();
  view_.study.clear();
  view_.summary.clear();
  view_.loaded = false;
  std::vector<std::string> old_names = view_.field_names;
  std::vector<ui::TextField> old_values = fields_.subject_fields;
  view_.field_names.clear();
  fields_.subject_fields.clear();
  if (!path.empty()) {
    const protocols::ProtocolLoad load = protocols::loadProtocolFile(path);
    for (const auto& d : load.diagnostics) {
      view_.diagnostics.push_back(protocols::formatDiagnostic(path, d));
    }
    if (load.protocol) {
      protocol_ = *load.protocol;
      view_.loaded = true;
      view_.study = protocol_->study.name + " v" + protocol_->study.version;
      int trials = 0, staircases = 0;
      for (const auto& b : protocol_->blocks) {
        view_.blocks.push_back(blockLine(b));
        if (b.staircase) {
          ++staircases;
        } else {
          trials += b.repetitions * static_cast<int>(b.conditions.size());
        }
      }
      view_.summary = std::to_string(protocol_->blocks.size()) + " block(s), " +
                      std::to_string(trials) + " scheduled trials";
      if (staircases > 0)
        view_.summary += " + " + std::to_string(staircases) + " staircase block(s)";
      // One field per declared subject field; a value typed for the same name is kept.
      for (const std::string& name : protocol_->subject_fields) {
        view_.field_names.push_back(name);
        ui::TextField f;
        const auto it = std::find(old_names.begin(), old_names.end(), name);
        if (it != old_names.end()) f = old_values[static_cast<std::size_t>(it - old_names.begin())];
        fields_.subject_fields.push_back(f);
      }
    }
  }
  check();
}

RunArgs LauncherState::args() const {
  RunArgs a;
  a.protocol = loaded_path_;
  a.subject = fields_.subject.str();
  a.db = fields_.db.str();
  a.seed = fields_.seed.str();
  a.input = launcherInputs().at(static_cast<std::size_t>(
      std::clamp(fields_.input, 0, static_cast<int>(launcherInputs().size()) - 1)));
  for (std::size_t i = 0; i < view_.field_names.size() && i < fields_.subject_fields.size(); ++i) {
    a.fields.push_back(view_.field_names[i] + "=" + fields_.subject_fields[i].str());
  }
  a.window = opt_.window;
  a.window.window = true;
  a.window.fullscreen = fields_.fullscreen;
  a.window.display = fields_.display.str();
  a.window.console_display = fields_.console_window ? fields_.console_display.str() : "";
  return a;
}

void LauncherState::check() {
  view_.protocol_error.clear();
  view_.subject_error.clear();
  view_.seed_error.clear();
  view_.db_error.clear();
  view_.input_error.clear();
  view_.display_error.clear();
  view_.console_display_error.clear();
  view_.field_errors.assign(view_.field_names.size(), "");
  view_.can_start = false;

  const std::string path = fields_.protocol.str();
  if (path.empty()) {
    view_.protocol_error = "no protocol: type its path and press Load, or pick a bundled one";
  } else if (path != loaded_path_) {
    view_.protocol_error = "not loaded yet: press Load to check it";
  } else if (!protocol_) {
    view_.protocol_error = std::to_string(view_.diagnostics.size()) +
                           " problem(s) (listed below): fix the file and press Load again";
  }
  const std::string subject = fields_.subject.str();
  if (subject.empty()) {
    view_.subject_error = "required: the subject's pseudonymous code, e.g. S01";
  } else if (const auto problem = subjectCodeProblem(subject)) {
    view_.subject_error = *problem;
  }
  for (std::size_t i = 0; i < view_.field_names.size() && i < fields_.subject_fields.size(); ++i) {
    if (fields_.subject_fields[i].str().empty()) {
      view_.field_errors[i] =
          "required: the protocol's [subject] section asks for '" + view_.field_names[i] + "'";
    }
  }
  const std::string seed = fields_.seed.str();
  if (!seed.empty()) {
    try {
      parseCount(seed, "seed");
    } catch (const UsageError& e) {
      view_.seed_error = afterArg(e.what(), "seed") + " (leave empty to draw one)";
    }
  }
  const std::string db = fields_.db.str();
  if (db.empty()) {
    view_.db_error = "required: the database file to write, e.g. balancelab.db";
  } else {
    std::error_code ec;
    const fs::path p(db);
    const fs::path parent = p.has_parent_path() ? p.parent_path() : fs::path(".");
    if (fs::is_directory(p, ec)) {
      view_.db_error = "'" + db + "' is a folder: give a file name inside it, e.g. " +
                       (p / "balancelab.db").string();
    } else if (!fs::is_directory(parent, ec)) {
      view_.db_error = "folder '" + parent.string() + "' does not exist: create it or pick another";
    }
  }

  try {
    parseCount(fields_.display.str(), "display");
  } catch (const UsageError& e) {
    view_.display_error = afterArg(e.what(), "display") + " (0 is the first display)";
  }
  if (fields_.console_window) {
    try {
      parseCount(fields_.console_display.str(), "display");
    } catch (const UsageError& e) {
      view_.console_display_error = afterArg(e.what(), "display") + " (0 is the first display)";
    }
  }

  const bool fields_ok = view_.protocol_error.empty() && view_.subject_error.empty() &&
                         view_.seed_error.empty() && view_.db_error.empty() &&
                         view_.display_error.empty() && view_.console_display_error.empty() &&
                         std::all_of(view_.field_errors.begin(), view_.field_errors.end(),
                                     [](const std::string& e) { return e.empty(); });
  if (fields_ok) {
    // The rest is what `run` checks before it opens the database (the model subject's gains,
    // a Latin square's subject number, the fields' names): the same function says it.
    try {
      checkRun(args());
      view_.can_start = true;
    } catch (const UsageError& e) {
      const std::string what = e.what();
      if (what.rfind("--subject", 0) == 0) {
        view_.subject_error = afterArg(what, "--subject");
      } else if (what.rfind("--input", 0) == 0) {
        view_.input_error = afterArg(afterArg(what, "--input model"), "--input");
      } else if (what.rfind("--console-display", 0) == 0) {
        view_.console_display_error = afterArg(what, "--console-display");
      } else if (what.rfind("--display", 0) == 0) {
        view_.display_error = afterArg(what, "--display");
      } else if (what.rfind("--seed", 0) == 0) {
        view_.seed_error = afterArg(what, "--seed");
      } else if (what.rfind("--field", 0) == 0 && !view_.field_errors.empty()) {
        view_.field_errors.front() = afterArg(what, "--field");
      } else {
        view_.protocol_error = afterArg(afterArg(what, loaded_path_), "PROTOCOL");
      }
    }
  }
  if (view_.can_start) {
    const RunArgs a = args();
    view_.start_hint =
        "runs subject " + a.subject + " with " + a.input + ", seed " +
        (a.seed.empty() ? std::string("drawn") : a.seed) + ", into " + a.db +
        (a.window.fullscreen ? ", full screen on display " + a.window.display : "") +
        (a.window.console_display.empty() ? ""
                                          : ", the console on display " + a.window.console_display);
  } else {
    view_.start_hint = "Start needs every field above accepted";
  }
}

std::optional<RunArgs> LauncherState::choice() const {
  if (!view_.can_start) return std::nullopt;
  return args();
}

void LauncherState::sessionEnded(const std::string& summary) {
  view_.last_session = summary;
  fields_.subject.set("");
  for (auto& f : fields_.subject_fields) f.set("");
  // A seed typed for one subject is not silently reused for the next (empty: drawn).
  fields_.seed.set("");
  check();
}

}  // namespace balance::app
