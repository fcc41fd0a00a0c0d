// `balancelab` with no subcommand: the set-up screen. In-process: a protocol with errors
// lists every diagnostic with its line and column and keeps Start disabled; every rejected
// value has its reason; a good protocol's choice is the RunArgs `run` gets. Under a private
// Xvfb, XTest types the path, subject and seed into the real panel, clicks Load, the model
// input and Start; the session then runs (in the window, real SQLite) and its database row
// equals that of `balancelab run ... --window` with the same values; the set-up screen comes
// back for the next subject with the subject cleared.
//
// BALANCE_DOCS_DIR set: the README's screenshot of the set-up screen is written there
// (docs/launcher.png, docs/launcher_errors.png).

#include <gtest/gtest.h>
#include <unistd.h>

#include <SDL.h>

#include <algorithm>
#include <filesystem>

#include "app/launcher.h"
#include "data/trial_reader.h"
#include "tests/app/run_command.h"
#include "tests/protocols/bad_protocol.h"
#include "tests/ui/fixtures.h"
#include "tests/ui/window_fixtures.h"

namespace balance::app {
namespace {
namespace BALANCE_UNITY_ID {

namespace fs = std::filesystem;

// `run --window` as main() registers it: the set-up screen's sessions are windowed runs.
[[maybe_unused]] const bool kWindowedRun = [] {
  useWindowedRun(&uiWindowedRun());
  return true;
}();

testing::XvfbServer& xvfb() {
  return testing::sharedXvfb();
}

const testing::TempFiles temp{"launcher"};

std::string write(const std::string& name, const std::string& text) {
  return testing::writeFile(temp(name), text);
}

// Three problems, at known places (tests/protocols/bad_protocol.h).
constexpr const char* kBad = testing::kBadProtocol;

// Two 1 s trials of the ball on a see-saw under angle control, the model subject's gains of
// quickstart.toml, two declared subject fields.
std::string goodProtocol() {
  testing::SeeSawProtocol p;
  p.study = "launcher test";
  p.version = "3";
  p.subject_fields = R"(["age", "handedness"])";
  p.gain = "0.3";
  p.model = "gains = { Px = 0.0896164, Dx = 0.156697 }\nreaction_delay = 0.1\n";
  return testing::seeSawProtocol(p);
}
const std::string kGood = goodProtocol();

// The same without the model subject's gains (the model input is then refused).
std::string noModel() {
  std::string s = kGood;
  s.erase(s.find("[defaults.model]"), s.find("[[blocks]]") - s.find("[defaults.model]"));
  return s;
}

LauncherOptions options(const std::string& db) {
  LauncherOptions o;
  o.db = db;
  return o;
}

int inputIndex(const std::string& name) {
  const auto& in = launcherInputs();
  return static_cast<int>(std::find(in.begin(), in.end(), name) - in.begin());
}

TEST(LauncherState, AProtocolWithErrorsListsEveryProblemWithItsLineAndStartStaysDisabled) {
  const std::string bad = write("bad.toml", kBad);
  LauncherState s(options(temp("bad.db")));
  s.fields().protocol.set(bad);
  s.fields().subject.set("S01");
  s.load();
  const auto& v = s.view();
  EXPECT_FALSE(v.loaded);
  ASSERT_EQ(v.diagnostics.size(), 3u);
  EXPECT_EQ(v.diagnostics[0].rfind(bad + ":7:16: visual_delay = -0.5 is out of range", 0), 0u)
      << v.diagnostics[0];
  EXPECT_EQ(v.diagnostics[1].rfind(bad + ":8:24: 'Q' is not a gain of stick-cart", 0), 0u)
      << v.diagnostics[1];
  EXPECT_EQ(v.diagnostics[2].rfind(bad + ":10:1: unknown key 'ordr'", 0), 0u) << v.diagnostics[2];
  EXPECT_NE(v.protocol_error.find("3 problem(s)"), std::string::npos) << v.protocol_error;
  EXPECT_FALSE(v.can_start);
  EXPECT_FALSE(s.choice().has_value());
  EXPECT_TRUE(v.subject_error.empty()) << v.subject_error;  // only the protocol is wrong

  // A file that is not there: one diagnostic without position.
  s.fields().protocol.set("/nonexistent/p.toml");
  s.load();
  ASSERT_EQ(s.view().diagnostics.size(), 1u);
  EXPECT_EQ(s.view().diagnostics[0].rfind("/nonexistent/p.toml: ", 0), 0u)
      << s.view().diagnostics[0];
  EXPECT_FALSE(s.view().can_start);
}

TEST(LauncherState, EveryRejectedValueHasItsOneLineReason) {
  LauncherState s(options(temp("reasons.db")));
  EXPECT_FALSE(s.view().can_start);
  EXPECT_NE(s.view().protocol_error.find("no protocol"), std::string::npos);
  EXPECT_NE(s.view().subject_error.find("required"), std::string::npos);

  s.fields().protocol.set(write("good.toml", kGood));
  s.load();
  ASSERT_TRUE(s.view().loaded) << (s.view().diagnostics.empty() ? "" : s.view().diagnostics[0]);
  EXPECT_EQ(s.view().study, "launcher test v3");
  EXPECT_EQ(s.view().summary, "1 block(s), 2 scheduled trials");
  ASSERT_EQ(s.view().field_names, (std::vector<std::string>{"age", "handedness"}));
  ASSERT_EQ(s.fields().subject_fields.size(), 2u);

  s.fields().subject.set("Jane Doe");  // a name, not a code
  s.fields().seed.set("12x");
  s.fields().db.set(temp("no-such-folder") + "/lab.db");
  s.check();
  const auto& v = s.view();
  EXPECT_NE(v.subject_error.find("is not a subject code"), std::string::npos) << v.subject_error;
  EXPECT_NE(v.seed_error.find("'12x' is not a non-negative integer"), std::string::npos)
      << v.seed_error;
  EXPECT_NE(v.db_error.find("does not exist"), std::string::npos) << v.db_error;
  EXPECT_NE(v.field_errors.at(0).find("required"), std::string::npos);
  EXPECT_NE(v.field_errors.at(1).find("required"), std::string::npos);
  EXPECT_FALSE(v.can_start);
  for (const std::string* e : {&v.subject_error, &v.seed_error, &v.db_error, &v.field_errors[0]}) {
    EXPECT_EQ(e->find('\n'), std::string::npos) << *e;
  }

  // Fixed one by one: Start is enabled only when everything is accepted.
  s.fields().subject.set("S01");
  s.fields().seed.set("");
  s.fields().db.set(temp("reasons.db"));
  s.fields().subject_fields[0].set("31");
  s.check();
  EXPECT_TRUE(s.view().subject_error.empty());
  EXPECT_TRUE(s.view().seed_error.empty());
  EXPECT_TRUE(s.view().db_error.empty());
  EXPECT_FALSE(s.view().can_start);
  s.fields().subject_fields[1].set("left");
  s.check();
  EXPECT_TRUE(s.view().can_start) << s.view().start_hint;

  // The model input on a protocol without the model subject's gains: `run`'s own check says why.
  s.fields().protocol.set(write("nomodel.toml", noModel()));
  s.load();
  EXPECT_EQ(s.fields().subject_fields[1].str(), "left");  // same field names: values kept
  s.fields().input = inputIndex("model");
  s.check();
  EXPECT_FALSE(s.view().can_start);
  EXPECT_FALSE(s.view().input_error.empty());
  s.fields().input = inputIndex("joystick");
  s.check();
  EXPECT_TRUE(s.view().can_start) << s.view().input_error << s.view().protocol_error;

  // The session window's display.
  s.fields().display.set("one");
  s.check();
  EXPECT_FALSE(s.view().can_start);
  EXPECT_NE(s.view().display_error.find("'one' is not a non-negative integer"), std::string::npos)
      << s.view().display_error;
  s.fields().display.set("1");
  s.fields().fullscreen = true;
  s.check();
  EXPECT_TRUE(s.view().can_start);
  EXPECT_TRUE(s.choice()->window.fullscreen);
  EXPECT_EQ(s.choice()->window.display, "1");
  EXPECT_EQ(s.choice()->window.console_display, "");  // the console over the scene

  // The console in its own window on the experimenter's monitor (run --console-display N).
  s.fields().console_window = true;
  s.fields().console_display.set("-1");
  s.check();
  EXPECT_FALSE(s.view().can_start);
  EXPECT_FALSE(s.view().console_display_error.empty());
  s.fields().console_display.set("0");
  s.check();
  EXPECT_TRUE(s.view().can_start) << s.view().console_display_error;
  EXPECT_EQ(s.choice()->window.console_display, "0");
  EXPECT_NE(s.view().start_hint.find("the console on display 0"), std::string::npos);
  s.fields().console_window = false;
  s.check();

  // An edited path is not the loaded protocol until Load.
  s.fields().protocol.set(write("good.toml", kGood) + "x");
  s.check();
  EXPECT_FALSE(s.view().can_start);
  EXPECT_NE(s.view().protocol_error.find("press Load"), std::string::npos);
}

TEST(LauncherState, TheChoiceIsWhatRunGetsAndTheNextSubjectStartsClean) {
  const std::string good = write("good.toml", kGood), db = temp("choice.db");
  LauncherState s(options(db));
  EXPECT_EQ(s.fields().db.str(), db);
  EXPECT_EQ(launcherInputs().at(std::size_t(s.fields().input)), "joystick");  // the default
  s.fields().protocol.set(good);
  s.load();
  s.fields().subject.set("S07");
  s.fields().seed.set("42");
  s.fields().subject_fields[0].set("31");
  s.fields().subject_fields[1].set("left");
  s.fields().input = inputIndex("mouse");
  s.check();
  const auto c = s.choice();
  ASSERT_TRUE(c.has_value()) << s.view().start_hint;
  // `balancelab run GOOD --subject S07 --seed 42 --field age=31 --field handedness=left
  //  --db DB --window --input mouse`:
  EXPECT_EQ(c->protocol, good);
  EXPECT_EQ(c->subject, "S07");
  EXPECT_EQ(c->seed, "42");
  EXPECT_EQ(c->fields, (std::vector<std::string>{"age=31", "handedness=left"}));
  EXPECT_EQ(c->db, db);
  EXPECT_EQ(c->input, "mouse");
  EXPECT_TRUE(c->window.window);
  EXPECT_FALSE(c->window.fullscreen);  // `run --window` without --fullscreen
  EXPECT_EQ(c->window.display, "0");
  const RunArgs defaults;
  EXPECT_EQ(c->session_number, defaults.session_number);
  EXPECT_EQ(c->counterbalance, defaults.counterbalance);
  EXPECT_FALSE(c->realtime);
  EXPECT_FALSE(c->json);
  EXPECT_NO_THROW(checkRun(*c));

  s.sessionEnded("subject S07: session 1 completed");
  EXPECT_EQ(s.fields().subject.str(), "");
  EXPECT_EQ(s.fields().subject_fields[0].str(), "");
  EXPECT_EQ(s.fields().seed.str(), "");
  EXPECT_EQ(s.fields().protocol.str(), good);
  EXPECT_EQ(s.fields().db.str(), db);
  EXPECT_EQ(launcherInputs().at(std::size_t(s.fields().input)), "mouse");
  EXPECT_TRUE(s.view().loaded);
  EXPECT_FALSE(s.view().can_start);  // the next subject's code first
  EXPECT_EQ(s.view().last_session, "subject S07: session 1 completed");
}

TEST(LauncherState, ListsTheBundledProtocols) {
  LauncherState s(LauncherOptions{});
  const auto& lib = s.view().library;
  const auto has = [&](const std::string& name) {
    return std::any_of(lib.begin(), lib.end(),
                       [&](const std::string& p) { return fs::path(p).filename() == name; });
  };
  for (const char* name : {"quickstart.toml", "seesaw-ball.toml", "stick-length.toml"}) {
    EXPECT_TRUE(has(name)) << name;
  }
  // The same folder twice lists its protocols once.
  const std::string dir = LauncherOptions::defaultLibraryDirs().front();
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.path().extension() == ".toml";
  LauncherOptions twice;
  twice.library_dirs = {dir, dir};
  EXPECT_EQ(LauncherState(twice).view().library.size(), files);
  // Picking one loads it.
  const auto it = std::find_if(lib.begin(), lib.end(), [](const std::string& p) {
    return fs::path(p).filename() == "quickstart.toml";
  });
  ASSERT_NE(it, lib.end());
  s.pick(static_cast<int>(it - lib.begin()));
  EXPECT_TRUE(s.view().loaded);
  EXPECT_EQ(s.view().study, "quickstart v1");
}

// ---- the real panel under Xvfb ----

// BALANCE_DOCS_DIR set: the window's pixels (from the X server) as DIR/name.
void savePng(LauncherWindow& w, const std::string& name) {
  testing::saveDocsPng(testing::grabWindow(w.window().handle()), name);
}

class LauncherWindowTest : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_FALSE(xvfb().display().empty()); }

  static void frames(LauncherWindow& w, int n) {
    for (int i = 0; i < n; ++i) w.frame();
  }
  // Clicks a control; returns what the frames said (Start, Quit or None).
  static LauncherWindow::Result click(LauncherWindow& w, const char* id) {
    const auto r = w.screen().controlRect(id);
    EXPECT_TRUE(r.has_value()) << "no control " << id;
    LauncherWindow::Result result = LauncherWindow::Result::None;
    if (!r) return result;
    testing::clickAt(w.window().handle(), *r, [&] {
      const auto f = w.frame();
      if (f != LauncherWindow::Result::None) result = f;
    });
    return result;
  }
  static void type(LauncherWindow& w, const char* id, const std::string& text) {
    click(w, id);
    testing::fakeType(text);
    frames(w, 4);
  }
};

TEST_F(LauncherWindowTest, TypedAndClickedTheSessionRunsAsRunWouldRunIt) {
  std::string good = kGood;
  good.erase(good.find("[subject]"), good.find("[defaults]") - good.find("[subject]"));
  const std::string protocol = write("xtest.toml", good);
  const std::string db = temp("xtest.db"), cli_db = temp("xtest-cli.db");
  LauncherOptions o = options(db);
  o.window.unattended = true;  // the session runs and closes by itself (the test has no hands)
  o.window.size = "640x360";
  LauncherState state(o);
  std::optional<RunArgs> run;
  {
    LauncherWindow w(state, launcherWindowConfig());
    frames(w, 3);
    EXPECT_FALSE(state.view().can_start);
    type(w, "protocol_field", protocol);
    EXPECT_EQ(state.fields().protocol.str(), protocol);
    EXPECT_FALSE(state.view().loaded);
    click(w, "load");
    ASSERT_TRUE(state.view().loaded) << state.view().protocol_error;
    EXPECT_EQ(state.view().study, "launcher test v3");
    type(w, "subject_field", "S01");
    type(w, "seed_field", "5");
    click(w, "input_model");
    EXPECT_EQ(launcherInputs().at(std::size_t(state.fields().input)), "model");
    ASSERT_TRUE(state.view().can_start) << state.view().start_hint;
    ASSERT_EQ(click(w, "start"), LauncherWindow::Result::Start);
    run = state.choice();
  }
  ASSERT_TRUE(run.has_value());
  EXPECT_EQ(run->protocol, protocol);
  EXPECT_EQ(run->subject, "S01");
  EXPECT_EQ(run->seed, "5");
  EXPECT_EQ(run->input, "model");
  RunOutcome out;
  ASSERT_EQ(runSession(*run, &out), 0);
  EXPECT_EQ(out.status, "completed");
  EXPECT_EQ(out.trials, 2);
  EXPECT_EQ(out.seed, 5u);

  // The command line's session with the same values.
  const auto r =
      testing::runBalancelab("run " + protocol + " --subject S01 --seed 5 --db " + cli_db +
                             " --window --unattended --size 640x360 --input model --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  data::TrialReader a(db), b(cli_db);
  ASSERT_EQ(a.sessions().size(), 1u);
  ASSERT_EQ(b.sessions().size(), 1u);
  const auto sa = a.sessions().at(0);  // a copy: sessions() returns a temporary
  const auto sb = b.sessions().at(0);
  EXPECT_EQ(sa.subject, sb.subject);
  EXPECT_EQ(sa.seed, sb.seed);
  EXPECT_EQ(sa.protocol_path, sb.protocol_path);
  EXPECT_EQ(sa.protocol_sha256, sb.protocol_sha256);
  EXPECT_EQ(sa.input_source, sb.input_source);
  EXPECT_EQ(sa.mode, sb.mode);
  EXPECT_EQ(sa.status, "completed");
  EXPECT_EQ(sa.app_version, sb.app_version);
  const auto ta = a.trials(), tb = b.trials();
  ASSERT_EQ(ta.size(), 2u);
  ASSERT_EQ(tb.size(), 2u);
  for (std::size_t i = 0; i < ta.size(); ++i) {
    EXPECT_EQ(ta[i].seed, tb[i].seed);
    EXPECT_EQ(ta[i].outcome, tb[i].outcome);
    EXPECT_EQ(ta[i].visual_delay, tb[i].visual_delay);
  }

  // Back to the set-up screen: the next subject.
  state.sessionEnded("subject S01: session " + std::to_string(out.session_id) + " completed");
  LauncherWindow w(state, launcherWindowConfig());
  frames(w, 3);
  EXPECT_EQ(state.fields().subject.str(), "");
  EXPECT_EQ(state.fields().protocol.str(), protocol);
  EXPECT_EQ(state.fields().db.str(), db);
  EXPECT_FALSE(state.view().can_start);
  ASSERT_EQ(click(w, "start"), LauncherWindow::Result::None);  // disabled: no subject yet
  EXPECT_EQ(click(w, "quit"), LauncherWindow::Result::Quit);
}

TEST_F(LauncherWindowTest, ABadProtocolShowsItsProblemsThenAPickedOneItsStudyAndFields) {
  LauncherOptions o = options(temp("docs.db"));
  o.db = "balancelab.db";  // as the experimenter sees it (nothing is written here)
  LauncherState state(o);
  LauncherWindow w(state, launcherWindowConfig());
  frames(w, 3);
  // The protocol with three problems: typed, Load, listed with their positions.
  const std::string bad = write("bad.toml", kBad);
  type(w, "protocol_field", bad);
  type(w, "subject_field", "S01");
  click(w, "load");
  ASSERT_EQ(state.view().diagnostics.size(), 3u);
  EXPECT_EQ(state.view().diagnostics[0].rfind(bad + ":7:16: ", 0), 0u);
  EXPECT_FALSE(state.view().can_start);
  EXPECT_EQ(click(w, "start"), LauncherWindow::Result::None);
  frames(w, 3);
  savePng(w, "launcher_errors.png");
  // A bundled protocol picked from the list replaces it.
  const auto& lib = state.view().library;
  const auto it = std::find_if(lib.begin(), lib.end(), [](const std::string& p) {
    return fs::path(p).filename() == "seesaw-ball.toml";
  });
  ASSERT_NE(it, lib.end());
  const std::string id = "library_" + std::to_string(it - lib.begin());
  click(w, id.c_str());
  ASSERT_TRUE(state.view().loaded);
  EXPECT_TRUE(state.view().diagnostics.empty());
  EXPECT_EQ(state.fields().subject.str(), "S01");  // kept
  ASSERT_EQ(state.view().field_names.size(), 2u);  // age, handedness
  type(w, "field_0", "31");
  frames(w, 3);
  EXPECT_FALSE(state.view().can_start);  // handedness is still missing
  EXPECT_FALSE(state.view().field_errors.at(1).empty());
  type(w, "field_1", "right");
  EXPECT_TRUE(state.view().can_start) << state.view().start_hint;
  frames(w, 3);
  savePng(w, "launcher.png");
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::app
