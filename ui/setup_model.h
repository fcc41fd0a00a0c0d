#pragma once
// What the set-up screen ("launcher", `balancelab` with no subcommand) shows and what its
// controls ask for. Plain data, as ui/console_model.h: the panel (ui/panels/setup_panel.cpp)
// draws it; the app (app/launcher.h) loads and checks the protocol and the values.

#include <algorithm>
#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace balance::ui {

// An editable one-line text field (ImGui edits the buffer in place).
struct TextField {
  std::array<char, 1024> buf{};
  std::string str() const { return std::string(buf.data()); }
  void set(std::string_view s) {
    buf.fill('\0');
    s.copy(buf.data(), std::min(s.size(), buf.size() - 1));
  }
};

// What the experimenter edits: kept between frames, and between sessions (the subject is
// cleared after each session, the rest stays).
struct SetupFields {
  TextField protocol;                     // path of the protocol file
  TextField subject;                      // pseudonymous code
  std::vector<TextField> subject_fields;  // one per field the protocol declares ([subject])
  TextField seed;                         // empty: drawn at random and logged
  TextField db;                           // trial database path
  int input = 0;                          // index into SetupView::inputs
  bool fullscreen = false;                // the session's window full screen on `display`
  TextField display;                      // display (monitor) index, "0" the first
  bool console_window = false;  // the session's console in its own window on console_display
  TextField console_display;    // the experimenter's monitor
};

struct SetupView {
  std::vector<std::string> library;  // bundled protocols (paths), shown as a list to pick from
  std::string library_dir;           // where they were found (shown)
  // The protocol: after Load, either the study or every problem.
  bool loaded = false;
  std::string protocol_error;            // one line: what is wrong, how to fix it
  std::vector<std::string> diagnostics;  // "file:line:column: message", one per problem
  std::string study;                     // "name v1"
  std::string summary;                   // "3 blocks, 20 scheduled trials"
  std::vector<std::string> blocks;       // one line per block
  std::vector<std::string> field_names;  // the protocol's [subject] fields
  // One-line reasons next to the fields (empty: accepted).
  std::string subject_error;
  std::vector<std::string> field_errors;  // per subject field
  std::string seed_error;
  std::string db_error;
  std::string input_error;
  std::string display_error;
  std::string console_display_error;
  std::vector<std::string> inputs;  // joystick, mouse, mouse-relative, keyboard, model
  bool can_start = false;
  std::string start_hint;    // why Start is disabled, or what Start will do
  std::string last_session;  // one line about the previous session (its summary or error)
};

struct SetupActions {
  bool edited = false;  // a field changed (the app checks the values again)
  bool load = false;    // Load pressed
  int pick = -1;        // a bundled protocol picked (index into SetupView::library)
  bool start = false;
  bool quit = false;
};

}  // namespace balance::ui
