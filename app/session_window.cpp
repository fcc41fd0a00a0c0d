#include "app/session_window.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "app/realtime/clock.h"
#include "app/target_zone.h"
#include "app/window_setup.h"
#include "sim/actuation.h"
#include "sim/plant_registry.h"

namespace balance::app {

namespace {

constexpr std::size_t kMessageLineChars = 48;  // instructions are wrapped at this width

// Greedy word wrap for the subject's messages (the scene draws one line per '\n').
std::string wrap(const std::string& text, std::size_t width) {
  std::string out, line, word;
  const auto flushWord = [&] {
    if (word.empty()) return;
    if (!line.empty() && line.size() + 1 + word.size() > width) {
      out += line + '\n';
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
    word.clear();
  };
  for (char c : text) {
    if (c == ' ' || c == '\n' || c == '\t') {
      flushWord();
    } else {
      word += c;
    }
  }
  flushWord();
  return out + line;
}

int scheduledTrials(const protocols::Schedule& s) {
  int n = 0;
  for (const auto& b : s.blocks) {
    if (b.trials.empty()) return 0;  // a staircase: its length is not known in advance
    n += static_cast<int>(b.trials.size());
  }
  return n;
}

bool isStartKey(const SDL_Event& e) {
  if (e.type != SDL_KEYDOWN || e.key.repeat != 0) return false;
  const SDL_Keycode k = e.key.keysym.sym;
  return k == SDLK_SPACE || k == SDLK_RETURN || k == SDLK_KP_ENTER;
}

}  // namespace

SessionWindow::SessionWindow(const protocols::Protocol& protocol, protocols::SessionInfo info,
                             protocols::TrialSink& sink, protocols::SessionOptions session_options,
                             SessionWindowOptions options)
    : opt_(std::move(options)),
      sink_(sink),
      session_sink_(*this, sink),
      protocol_path_(info.protocol_path),
      study_(protocol.study.name + " v" + protocol.study.version),
      series_({}, 2, 1),
      scheduler_(0.001),
      pacer_(1),
      stats_(1.0 / kDefaultPacingHz),
      period_s_(1.0 / kDefaultPacingHz) {
  if (opt_.input == "script" && opt_.script == nullptr) {
    throw std::runtime_error("input 'script' needs the script");
  }
  device_ = makeInputDevice(opt_.input, opt_.gamepad, opt_.mouse);
  if (opt_.latency_threshold) {
    if (!device_) {
      throw std::runtime_error(
          "the latency check needs a device input (joystick, mouse, "
          "mouse-relative or keyboard): it flashes when the device's input "
          "crosses the threshold");
    }
    latency_check_ = std::make_unique<ui::LatencyCheck>(*opt_.latency_threshold);
  }
  startSdlInput();
  try {
    window_ = std::make_unique<ui::SdlWindow>(opt_.window);
    renderer_ = std::make_unique<ui::GlRenderer>(window_->procAddress());
    if (opt_.console && opt_.console_window) {
      ui::WindowConfig c = opt_.console_config;
      c.vsync = false;
      if (c.title == ui::WindowConfig{}.title) c.title = opt_.window.title + " (console)";
      console_window_ = std::make_unique<ui::SdlWindow>(c);
      console_renderer_ = std::make_unique<ui::GlRenderer>(console_window_->procAddress());
      console_ = std::make_unique<ui::Console>(*console_window_);
    } else if (opt_.console) {
      console_ = std::make_unique<ui::Console>(*window_);
    }
  } catch (...) {
    console_.reset();
    console_renderer_.reset();
    console_window_.reset();
    renderer_.reset();
    window_.reset();
    device_.reset();
    stopSdlInput();
    throw;
  }
  period_s_ = pacedFramePeriodS(opt_.pacing_hz, *window_);
  pacer_ = FramePacer(static_cast<std::int64_t>(std::llround(period_s_ * 1e9)));
  stats_ = FrameStats(period_s_);
  attachDevice(device_.get(), *window_, steadyNowNs(), timeline_, device_events_);
  // The device's state at opening is where the input starts, not an input event to time.
  if (latency_check_) latency_check_->prime(timeline_);
  if (!timeline_.samples().empty()) latency_scanned_ns_ = timeline_.samples().back().t_ns;

  info.display_width = window_->width();
  info.display_height = window_->height();
  info.refresh_hz = window_->refreshHz();
  info.mode = "window";
  if (device_) {
    info.input_source = opt_.input;
    info.input_device_name = device_->name();
    info.input_device_id = device_->id();
  }
  session_options.model_subject = opt_.input == "model";
  session_options.auto_start = opt_.unattended;
  session_ = std::make_unique<protocols::Session>(protocol, std::move(info), session_sink_,
                                                  std::move(session_options));
  trials_scheduled_ = scheduledTrials(session_->schedule());
  // Two frames before the clock starts (ImGui shows auto-sized windows on the second), so
  // shader compilation and the first swap do not count as the session's first frames.
  for (int i = 0; i < 2; ++i) {
    list_.clear(ui::palette::kBackground);
    window_->makeCurrent();
    renderer_->render(list_, textView());
    if (console_ && !console_window_) console_->draw(consoleModel());
    window_->present();
    if (console_window_) drawConsoleWindow();
  }
  origin_ns_ = steadyNowNs();
  session_->begin(0.0);
  protocols::EventRecord e;
  e.t = 0.0;
  e.kind = "frame_pacing";
  e.payload_json = nlohmann::json{{"vsync", window_->hasVsync()},
                                  {"period_s", period_s_},
                                  {"paced_by_app", !window_->hasVsync()}}
                       .dump();
  sink_.event(e);
}

ui::View SessionWindow::textView() const {
  // Any view of the window's size: text items are placed in pixels.
  return ui::fitView(ui::WorldBox{}, window_->width(), window_->height());
}

SessionWindow::~SessionWindow() {
  try {
    if (session_ && !session_->finished()) session_->abortSession(sessionTime(), "window closed");
  } catch (...) {
    // The store's error (e.g. disk full) was reported by the call that met it; a destructor
    // must not throw.
  }
  if (SDL_GetRelativeMouseMode()) SDL_SetRelativeMouseMode(SDL_FALSE);
  session_.reset();
  console_.reset();
  console_renderer_.reset();
  console_window_.reset();
  renderer_.reset();
  window_.reset();
  device_.reset();  // closes the controller before SDL's subsystems go
  stopSdlInput();
}

double SessionWindow::sessionTimeAt(std::int64_t wall_ns) const {
  std::int64_t held = held_ns_;
  if (held_) held += wall_ns - hold_start_ns_;
  return static_cast<double>(wall_ns - origin_ns_ - held) * 1e-9;
}

double SessionWindow::sessionTime() const {
  return sessionTimeAt(steadyNowNs());
}

std::int64_t SessionWindow::wallNsOf(double session_t) const {
  return origin_ns_ + held_ns_ + static_cast<std::int64_t>(std::llround(session_t * 1e9));
}

double SessionWindow::eventTime() const {
  // As protocols::Session: the trial's sim time while a trial is recorded.
  const auto* m = session_->trial();
  if (m != nullptr &&
      (m->phase() == protocols::TrialPhase::Countdown ||
       m->phase() == protocols::TrialPhase::Running) &&
      session_->simulation() != nullptr) {
    return session_->simulation()->time();
  }
  return sessionTime();
}

void SessionWindow::event(const std::string& kind, const std::string& payload_json) {
  sink_.event({eventTime(), kind, payload_json});
}

void SessionWindow::handleDeviceEvents(std::int64_t now_ns) {
  for (const ui::DeviceEvent& d : device_events_) {
    const std::string name(ui::deviceEventName(d.kind));
    device_log_.push_back(name + ": " + d.detail);
    if (device_log_.size() > kDeviceLogLines) device_log_.erase(device_log_.begin());
    if (session_->finished()) continue;
    if (d.kind == ui::DeviceEvent::Kind::Lost) {
      // Unplugged: the session holds where it is (a running trial's physics stops between two
      // steps, a countdown or rest stops too); everything logged so far stays.
      device_lost_ = true;
      const bool running = session_->acceptsSteps();
      event("device_lost", nlohmann::json{{"device", d.detail},
                                          {"session_t", sessionTimeAt(now_ns)},
                                          {"trial_running", running}}
                               .dump());
      if (!held_) {
        held_ = true;
        hold_start_ns_ = now_ns;
        if (running && !scheduler_.paused()) scheduler_.pause(now_ns);
      }
    } else if (d.kind == ui::DeviceEvent::Kind::Back && device_lost_) {
      device_lost_ = false;
      event("device_back", nlohmann::json{{"device", d.detail}}.dump());
    }
  }
  device_events_.clear();
}

void SessionWindow::start() {
  if (session_->finished()) return;
  const std::int64_t now_ns = steadyNowNs();
  if (held_) {
    if (device_lost_) return;  // nothing to play with yet
    const double resumed_at = sessionTimeAt(now_ns);
    held_ns_ += now_ns - hold_start_ns_;
    held_ = false;
    if (scheduler_.paused() && session_->acceptsSteps()) {
      scheduler_.resume(now_ns, session_->simulation()->stepIndex());
    }
    event("device_resume", nlohmann::json{{"session_t", resumed_at}}.dump());
    return;
  }
  const double now = sessionTimeAt(now_ns);
  switch (session_->waitingFor()) {
    case protocols::SessionWait::Acknowledge:
      session_->acknowledge(now);
      break;
    case protocols::SessionWait::Resume:
      session_->resume(now);
      break;
    default:
      if (session_->pausePending()) session_->resume(now);  // withdraws the pending pause
      break;
  }
}

void SessionWindow::pause() {
  if (!session_->finished()) session_->requestPause(sessionTime());
}

void SessionWindow::abortTrial() {
  if (session_->finished()) return;
  if (session_->abortTrial(sessionTime())) scheduled_sim_ = nullptr;
}

void SessionWindow::abortSession(const std::string& reason) {
  if (session_->finished()) return;
  session_->abortSession(sessionTime(), reason);
}

void SessionWindow::note(const std::string& text) {
  if (session_->finished() || text.empty()) return;
  session_->note(sessionTime(), text);
  notes_.push_back(text);
}

void SessionWindow::scanInputForLatency() {
  // Before the physics prunes the timeline: every event drained this frame is seen.
  if (latency_check_) latency_check_->update(timeline_);
  for (const ui::InputSample& e : timeline_.samples()) {
    if (e.t_ns <= latency_scanned_ns_) continue;
    input_latency_.arrived(e.t_ns);
    latency_scanned_ns_ = e.t_ns;
  }
}

void SessionWindow::logLatencyPatch(std::int64_t presented_ns) {
  if (!latency_check_) return;
  const std::size_t before = latency_check_->latenciesMs().size();
  latency_check_->presented(presented_ns);
  if (latency_check_->latenciesMs().size() == before || session_->finished()) return;
  // A flip reached the screen: when (session time of the presentation, to align a
  // photodiode or camera recording) and the software part of its latency.
  event("latency_patch",
        nlohmann::json{{"on", latency_check_->on()},
                       {"present_session_t", sessionTimeAt(presented_ns)},
                       {"software_latency_ms", latency_check_->latenciesMs().back()}}
            .dump());
}

void SessionWindow::logSoftwareLatency() {
  // Once, as the session ends (completed, aborted, window closed): the store still takes
  // events. Sessions without a device (model, script) have no input events to time.
  if (latency_logged_ || !device_) return;
  latency_logged_ = true;
  const Distribution d = input_latency_.summary();
  nlohmann::json j{{"definition",
                    "per frame with new input: oldest input event (SDL timestamp) "
                    "to that frame's presentation; excludes the visual delay"},
                   {"device", std::string(device_->kind())},
                   {"frames_with_input", input_latency_.samples()},
                   {"mean_ms", d.mean},
                   {"p50_ms", d.p50},
                   {"p95_ms", d.p95},
                   {"p99_ms", d.p99},
                   {"max_ms", d.max},
                   {"min_ms", d.min},
                   {"vsync", window_->hasVsync()},
                   {"frame_period_s", period_s_}};
  if (latency_check_) {
    const Distribution c = distribution(latency_check_->latenciesMs());
    j["latency_check"] = {{"threshold", latency_check_->threshold()},
                          {"flips", latency_check_->latenciesMs().size()},
                          {"p50_ms", c.p50},
                          {"max_ms", c.max}};
  }
  sink_.event({sessionTime(), "software_latency", j.dump()});
}

void SessionWindow::runPhysics(std::int64_t now_ns, double now) {
  if (!session_->acceptsSteps()) return;
  const sim::Simulation& sim = *session_->simulation();
  if (scheduled_sim_ != &sim || session_->trialInfo()->index != trial_frames_index_) {
    // A new trial's running phase: sim time 0 is the phase's start in session time.
    scheduler_ = StepScheduler(sim.dt());
    trial_start_ns_ = wallNsOf(session_->trial()->phaseStart());
    scheduler_.start(trial_start_ns_);
    scheduled_sim_ = &sim;
    trial_frames_index_ = session_->trialInfo()->index;
    trial_frames_ = 0;
    series_.clear();
  }
  const int n = scheduler_.due(now_ns, sim.stepIndex());
  for (int i = 0; i < n && session_->acceptsSteps(); ++i) {
    const std::int64_t k = sim.stepIndex();
    const sim::StepRecord& r =
        opt_.input == "model"    ? session_->stepModel()
        : opt_.input == "script" ? session_->step(opt_.script->at(sim.time()))
                                 : session_->step(timeline_.valueAt(scheduler_.wallTimeOfStep(k)));
    last_input_ = r.input;
    double values[sim::kMaxState + 2];
    const int w = static_cast<int>(r.displayed.size());
    for (int j = 0; j < w; ++j) values[j] = r.displayed[j];
    values[w] = r.input;
    values[w + 1] = r.mv;
    series_.push(values);
  }
  timeline_.prune(scheduler_.wallTimeOfStep(sim.stepIndex()));
  if (!session_->acceptsSteps()) session_->advance(now);
}

void SessionWindow::updateScene() {
  const sim::Simulation* sim = session_->simulation();
  const protocols::TrialInfo* t = session_->trialInfo();
  if (sim == nullptr || t == nullptr) return;
  if (scene_ && scene_trial_ == t && scene_index_ == t->index) return;
  scene_ = std::make_unique<ui::Scene>(sim->plant(), window_->width(), window_->height());
  camera_.emplace(*sim, scene_->cameraRate());
  scene_trial_ = t;
  scene_index_ = t->index;
  target_ = session_->trialSpec() != nullptr ? targetZoneOf(*session_->trialSpec(), sim->plant())
                                             : std::nullopt;
  std::vector<std::string> names;
  for (int i = 0; i < sim->plant().stateSize(); ++i)
    names.push_back(sim->plant().stateName(i) + " shown");
  names.emplace_back("input u");
  names.emplace_back("mv");
  series_ = ui::LiveSeries(names, 1000, 10);
}

void SessionWindow::buildOverlay(double now) {
  using protocols::SessionPhase;
  using protocols::TrialPhase;
  ui::SceneOverlay o;
  o.target = target_;
  const protocols::TrialInfo* info = session_->trialInfo();
  const std::string of_n =
      info == nullptr
          ? ""
          : "trial " + std::to_string(info->index) +
                (trials_scheduled_ > 0 ? " of " + std::to_string(trials_scheduled_) : "") +
                (info->practice ? " (practice)" : "");
  switch (session_->phase()) {
    case SessionPhase::NotStarted:
      o.hide_plant = true;
      break;
    case SessionPhase::Instructions:
      o.hide_plant = true;
      o.message = wrap(session_->instructions(), kMessageLineChars);
      break;
    case SessionPhase::Break:
      o.hide_plant = true;
      o.message = "break";
      break;
    case SessionPhase::Paused:
      o.hide_plant = true;
      o.message = "paused";
      break;
    case SessionPhase::Finished:
      o.hide_plant = true;
      o.message = session_->status() == "completed" ? "the session is complete: thank you"
                                                    : "the session has ended";
      break;
    case SessionPhase::Trial: {
      const protocols::TrialStateMachine* m = session_->trial();
      const TrialPhase p = m != nullptr ? m->phase() : TrialPhase::Ready;
      if (p == TrialPhase::Ready) {
        o.message = of_n + "\nget ready";
      } else if (p == TrialPhase::Countdown) {
        o.message = of_n;
        const double left = m->phaseStart() + m->timing().countdown - now;
        o.countdown = std::to_string(std::max(1, static_cast<int>(std::ceil(left - 1e-9))));
      } else if (p == TrialPhase::Running) {
        // Nothing over the plant while the subject balances.
      } else if (p == TrialPhase::Feedback) {
        const protocols::TrialOutcome out = m->outcome();
        o.message = out == protocols::TrialOutcome::Succeeded  ? "well done"
                    : out == protocols::TrialOutcome::Fell     ? "it fell"
                    : out == protocols::TrialOutcome::TimedOut ? "time is up"
                                                               : "trial stopped";
      } else {
        o.hide_plant = true;
        o.message = "rest";
      }
      break;
    }
  }
  if (held_) {
    o.message = device_lost_ ? "paused: the controller was disconnected" : "paused";
    o.countdown.clear();
  }
  overlay_ = std::move(o);
}

ui::ConsoleModel SessionWindow::consoleModel() {
  using protocols::SessionWait;
  ui::ConsoleModel m;
  ui::SessionView& v = view_;
  v = {};
  if (session_) {
    const protocols::Session& s = *session_;
    v.protocol = protocol_path_;
    v.study = study_;
    v.subject = s.info().subject;
    v.seed = s.info().seed;
    v.finished = s.finished();
    const protocols::TrialInfo* info = s.trialInfo();
    const protocols::TrialStateMachine* tm = s.trial();
    v.phase = protocols::sessionPhaseName(s.phase());
    if (info != nullptr && s.phase() == protocols::SessionPhase::Trial) {
      v.phase = "trial " + std::to_string(info->index) +
                (trials_scheduled_ > 0 ? " of " + std::to_string(trials_scheduled_) : "") + " (" +
                info->block_name + ", " + info->condition_name +
                "): " + (tm != nullptr ? protocols::phaseName(tm->phase()) : "");
    }
    const SessionWait w = s.waitingFor();
    if (held_) {
      v.status = device_lost_ ? "device lost: the session is held; plug the controller back in"
                              : "device back: press Resume to go on";
      v.start_label = "Resume";
      v.can_start = !device_lost_;
    } else if (w == SessionWait::Acknowledge) {
      const bool instructions = s.phase() == protocols::SessionPhase::Instructions;
      v.status = instructions ? "the subject reads the instructions; Start when ready"
                              : "Start the trial when the subject is ready";
      v.start_label = instructions ? "Continue" : "Start";
      v.can_start = true;
    } else if (w == SessionWait::Resume) {
      v.status = "paused: Resume starts the next trial";
      v.start_label = "Resume";
      v.can_start = true;
    } else if (s.finished()) {
      v.status = "session " + s.status();
    } else {
      v.status = s.pausePending() ? "pause requested: takes effect after this trial" : "running";
      v.start_label = s.pausePending() ? "Resume" : "Start";
      v.can_start = s.pausePending();
    }
    v.pause_pending = s.pausePending();
    v.can_pause = !s.finished() && !s.pausePending() && w != SessionWait::Resume;
    v.can_abort_trial = tm != nullptr && (tm->phase() == protocols::TrialPhase::Countdown ||
                                          tm->phase() == protocols::TrialPhase::Running);
    v.can_abort_session = !s.finished();
    for (const auto& r : s.results()) {
      v.trials.push_back(
          {r.index, r.block_name, r.condition, r.practice, r.attempt, r.outcome, r.survival_s});
    }
    v.notes = notes_;
    m.session = &v;
  }
  const sim::Simulation* sim = session_ ? session_->simulation() : nullptr;
  if (sim != nullptr) {
    const sim::PlantKind kind = sim->plant().kind();
    m.trial.plant = std::string(sim::plantName(kind));
    m.trial.sim_time_s = sim->time();
  }
  m.trial.input_source = opt_.input;
  m.device.kind = device_ ? std::string(device_->kind()) : opt_.input;
  m.device.name = device_                 ? device_->name()
                  : opt_.input == "model" ? "delayed PD (model subject)"
                                          : "input script";
  m.device.id = device_ ? device_->id() : "";
  m.device.state = device_ ? std::string(ui::deviceStateName(device_->state())) : "connected";
  m.device.input = device_ ? device_->value() : last_input_;
  m.device.log = device_log_;
  m.timing = timingView(stats_, period_s_, window_->hasVsync(), lead_ns_, scheduler_.resyncs());
  m.series = sim != nullptr ? &series_ : nullptr;
  return m;
}

ui::ConsoleActions SessionWindow::drawConsoleWindow() {
  console_window_->makeCurrent();
  ui::DrawList blank;
  blank.clear(ui::palette::kBackground);
  console_renderer_->render(
      blank, ui::fitView(ui::WorldBox{}, console_window_->width(), console_window_->height()));
  const ui::ConsoleActions a = console_->draw(consoleModel());
  console_window_->present();
  return a;
}

void SessionWindow::apply(const ui::ConsoleActions& a) {
  if (a.start) start();
  if (a.pause) pause();
  if (a.abort_trial) abortTrial();
  if (a.abort_session) abortSession();
  if (!a.note.empty()) note(a.note);
  if (a.quit) quit_ = true;
}

bool SessionWindow::frame() {
  const std::int64_t start_ns = steadyNowNs();
  const std::int64_t cpu0 = threadCpuNs();

  // 1-2. Input and the device's comings and goings.
  bool start_key = false;
  const Uint32 console_id = console_window_ ? SDL_GetWindowID(console_window_->handle()) : 0;
  const Uint32 subject_id = SDL_GetWindowID(window_->handle());
  const ui::PumpResult pumped = pump_.drain(
      device_.get(), timeline_, device_events_,
      [this, &start_key, console_id, subject_id](const SDL_Event& e) {
        const Uint32 w = ui::eventWindowId(e);
        // With two windows each gets its own: the console's clicks and keys go to ImGui,
        // the subject's window gives Space/Enter.
        if (console_ && (console_id == 0 || w == 0 || w == console_id)) console_->handleEvent(e);
        if (console_id == 0 || w == subject_id) start_key |= isStartKey(e);
      },
      console_id != 0 ? subject_id : 0);
  if (pumped.quit) quit_ = true;
  handleDeviceEvents(start_ns);
  scanInputForLatency();
  // Without the console on screen (--no-console, or F1), Space or Enter is its Start button.
  if (start_key && (!console_ || !console_->visible())) start();

  // 3. The session and the physics up to now.
  const double now = sessionTimeAt(start_ns);
  if (!held_ && !session_->finished()) {
    session_->advance(now);
    if (opt_.unattended && session_->waitingFor() == protocols::SessionWait::Resume) {
      session_->resume(now);
    }
    runPhysics(start_ns, now);
  }

  // 4. The subject's view: the state at (predicted present time - visual delay).
  updateScene();
  buildOverlay(now);
  const sim::Simulation* sim = session_->simulation();
  const bool running = session_->acceptsSteps() && !held_;
  double shown_t = 0;
  ui::View view = textView();
  if (sim != nullptr && scene_) {
    const double tau_v = session_->trialInfo()->config.visual_delay;
    double t_read = 0;
    if (running) {
      const std::int64_t predicted = start_ns + static_cast<std::int64_t>(lead_ns_);
      t_read = std::min(scheduler_.simTimeAt(predicted), sim->time() + tau_v);  // no future
    } else if (session_->trial() != nullptr &&
               session_->trial()->phase() != protocols::TrialPhase::Countdown &&
               session_->trial()->phase() != protocols::TrialPhase::Ready) {
      t_read = sim->time();  // after the trial: what the last frames showed
    }
    shown_t = t_read - tau_v;
    view = scene_->build(sim->displayedAt(t_read), camera_->aimAt(*sim, t_read), overlay_, list_);
  } else {
    // Between trials (instructions, the end): the text alone.
    list_.clear(ui::palette::kBackground);
    ui::addOverlayText(overlay_, window_->width(), window_->height(), list_);
  }
  if (latency_check_) latency_check_->draw(textView(), list_);  // screen space: any view
  const std::int64_t core_cpu = threadCpuNs() - cpu0;
  window_->makeCurrent();
  renderer_->render(list_, view);
  ui::ConsoleActions actions;
  if (console_ && !console_window_) actions = console_->draw(consoleModel());
  if (capture_) {
    captured_ = renderer_->readPixels(window_->width(), window_->height());
    capture_ = false;
  }

  // 5. Present, log the frame while the trial runs, pace.
  window_->present();
  const std::int64_t presented = steadyNowNs();
  // The console's own window after the subject's frame is out (it does not delay it); its
  // work is the loop's too, so it counts in the frame's CPU time.
  if (console_window_) actions = drawConsoleWindow();
  const std::int64_t cpu = threadCpuNs() - cpu0;
  const double lead = static_cast<double>(presented - start_ns);
  lead_ns_ = stats_.frames() == 0 ? lead : lead_ns_ + kPresentLeadSmoothing * (lead - lead_ns_);
  const FrameTiming ft = stats_.add(presented, cpu, core_cpu);
  input_latency_.presented(presented);
  logLatencyPatch(presented);
  if (running && session_->acceptsSteps()) {
    protocols::FrameRecord f;
    f.index = trial_frames_++;
    f.present_s = static_cast<double>(presented - trial_start_ns_) * 1e-9;
    f.sim_time_shown = shown_t;
    f.interval_s = ft.interval_s;
    f.dropped = ft.dropped;
    sink_.frame(f);
  }
  // What the experimenter pressed, once the frame is logged: it showed the state before.
  apply(actions);
  if (!window_->hasVsync()) sleepUntilNs(pacer_.nextDeadline(steadyNowNs()));
  if (quit_) return false;
  return !(opt_.unattended && session_->finished());
}

}  // namespace balance::app
