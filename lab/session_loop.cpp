#include "lab/session_loop.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "lab/reaction_view.h"
#include "lab/realtime/clock.h"
#include "lab/subject_overlay.h"
#include "lab/target_zone.h"
#include "lab/window_setup.h"
#include "ui/image.h"

namespace balance::lab {

namespace {

bool isStartKey(const SDL_Event& e) {
  if (e.type != SDL_KEYDOWN || e.key.repeat != 0) return false;
  const SDL_Keycode k = e.key.keysym.sym;
  return k == SDLK_SPACE || k == SDLK_RETURN || k == SDLK_KP_ENTER;
}

}  // namespace

SessionLoop::SessionLoop(const protocols::Protocol& protocol, protocols::SessionInfo info,
                         protocols::TrialSink& sink, protocols::SessionOptions session_options,
                         SessionLoopOptions options)
    : opt_(std::move(options)),
      sink_(sink),
      session_sink_(*this, sink),
      series_({}, 2, 1),
      scheduler_(0.001),
      pacer_(1),
      stats_(1.0 / kDefaultPacingHz),
      period_s_(1.0 / kDefaultPacingHz) {
  if (opt_.input == "script" && opt_.script == nullptr) {
    throw std::runtime_error("input 'script' needs the script");
  }
  facts_.protocol_path = info.protocol_path;
  facts_.study = protocol.study.name + " v" + protocol.study.version;
  facts_.one_trial = opt_.one_trial_console;
  facts_.input = opt_.input;
  device_ = makeInputDevice(opt_.input, opt_.gamepad, opt_.mouse);
  facts_.device = device_.get();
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
  // Motion queued before this loop (a launcher, an earlier loop) belongs to no trial of it:
  // drained on the first frame it would become the input at the trial's start.
  SDL_FlushEvent(SDL_JOYAXISMOTION);
  SDL_FlushEvent(SDL_CONTROLLERAXISMOTION);
  try {
    open(protocol, std::move(info), std::move(session_options));
  } catch (...) {
    closeAll();
    throw;
  }
}

void SessionLoop::open(const protocols::Protocol& protocol, protocols::SessionInfo info,
                       protocols::SessionOptions session_options) {
  if (opt_.input == "joystick") {
    joystick_poller_ = std::make_unique<ui::JoystickPoller>();
    pump_.useJoystickStamps(&joystick_poller_->stamps());
  }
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
  session_options.auto_start = opt_.auto_start;
  protocols::TrialSink* into = &session_sink_;
  if (opt_.chart_panel && opt_.console && !opt_.one_trial_console) {
    IdentifyWorkerOptions wo;
    wo.seed = info.seed;
    identify_ = std::make_unique<IdentifyWorker>(wo);
    capture_sink_ = std::make_unique<CaptureSink>(session_sink_, *identify_);
    into = capture_sink_.get();
  }
  session_ = std::make_unique<protocols::Session>(protocol, std::move(info), *into,
                                                  std::move(session_options));
  facts_.trials_scheduled = scheduledTrials(session_->schedule());
  warmUp();
  origin_ns_ = steadyNowNs();
  session_->begin(0.0);
  sink_.event({0.0, "frame_pacing",
               nlohmann::json{{"vsync", window_->hasVsync()},
                              {"period_s", period_s_},
                              {"paced_by_app", !window_->hasVsync()}}
                   .dump()});
}

void SessionLoop::warmUp() {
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
}

ui::View SessionLoop::textView() const {
  // Any view of the window's size: text items are placed in pixels.
  return ui::fitView(ui::WorldBox{}, window_->width(), window_->height());
}

SessionLoop::~SessionLoop() {
  try {
    if (session_ && !session_->finished()) session_->abortSession(sessionTime(), "window closed");
  } catch (...) {
    // The store's error (e.g. disk full) was reported by the call that met it; a destructor
    // must not throw.
  }
  closeAll();
}

void SessionLoop::closeAll() {
  // In this order: the session (its sinks end in the chart panel's worker), the console and
  // the windows with their GL contexts, the joystick poller (it calls into SDL's joysticks),
  // the device (it closes its controller before SDL's subsystems go), SDL's input.
  if (SDL_GetRelativeMouseMode()) SDL_SetRelativeMouseMode(SDL_FALSE);
  session_.reset();
  console_.reset();
  console_renderer_.reset();
  console_window_.reset();
  renderer_.reset();
  window_.reset();
  pump_.useJoystickStamps(nullptr);
  joystick_poller_.reset();
  device_.reset();
  stopSdlInput();
}

double SessionLoop::sessionTimeAt(std::int64_t wall_ns) const {
  std::int64_t held_ns = held_ns_;
  if (held()) held_ns += wall_ns - hold_start_ns_;
  return static_cast<double>(wall_ns - origin_ns_ - held_ns) * 1e-9;
}

double SessionLoop::sessionTime() const {
  return sessionTimeAt(steadyNowNs());
}

std::int64_t SessionLoop::wallNsOf(double session_t) const {
  return origin_ns_ + held_ns_ + static_cast<std::int64_t>(std::llround(session_t * 1e9));
}

double SessionLoop::eventTime() const {
  // As protocols::Session: the trial's sim time while a trial is recorded.
  const auto* m = session_ ? session_->trial() : nullptr;
  if (m != nullptr &&
      (m->phase() == protocols::TrialPhase::Countdown ||
       m->phase() == protocols::TrialPhase::Running) &&
      session_->simulation() != nullptr) {
    return session_->simulation()->time();
  }
  return session_ ? sessionTime() : 0.0;
}

void SessionLoop::event(const std::string& kind, const std::string& payload_json) {
  sink_.event({eventTime(), kind, payload_json});
}

void SessionLoop::beginHold(Hold why, std::int64_t now_ns) {
  if (!held()) {
    hold_start_ns_ = now_ns;
    if (session_->acceptsSteps() && !scheduler_.paused()) scheduler_.pause(now_ns);
  }
  hold_ = why;
}

void SessionLoop::endHold(std::int64_t now_ns) {
  held_ns_ += now_ns - hold_start_ns_;
  hold_ = Hold::None;
  if (scheduler_.paused() && session_->acceptsSteps()) {
    scheduler_.resume(now_ns, session_->simulation()->stepIndex());
  }
}

void SessionLoop::handleDeviceEvents(std::int64_t now_ns) {
  for (const ui::DeviceEvent& d : device_events_) {
    const std::string name(ui::deviceEventName(d.kind));
    device_log_.push_back(name + ": " + d.detail);
    if (device_log_.size() > kDeviceLogLines) device_log_.erase(device_log_.begin());
    if (session_->finished()) continue;
    if (d.kind == ui::DeviceEvent::Kind::Lost) {
      // Unplugged: the session holds where it is (a running trial's physics stops between two
      // steps, a countdown or rest stops too); everything logged so far stays.
      event("device_lost", nlohmann::json{{"device", d.detail},
                                          {"session_t", sessionTimeAt(now_ns)},
                                          {"trial_running", session_->acceptsSteps()}}
                               .dump());
      beginHold(Hold::DeviceLost, now_ns);
    } else if (d.kind == ui::DeviceEvent::Kind::Back && hold_ == Hold::DeviceLost) {
      hold_ = Hold::DeviceBack;
      event("device_back", nlohmann::json{{"device", d.detail}}.dump());
    }
  }
  device_events_.clear();
}

void SessionLoop::start() {
  if (session_->finished()) return;
  const std::int64_t now_ns = steadyNowNs();
  if (held()) {
    if (hold_ == Hold::DeviceLost) return;  // nothing to play with yet
    const bool device = hold_ == Hold::DeviceBack;
    const double resumed_at = sessionTimeAt(now_ns);
    endHold(now_ns);
    event(device ? "device_resume" : "resume", nlohmann::json{{"session_t", resumed_at}}.dump());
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

void SessionLoop::pause() {
  if (!session_->finished()) session_->requestPause(sessionTime());
}

void SessionLoop::holdTrial() {
  // The one-trial console's Pause: the running trial stops between two steps (as for a lost
  // device) until Resume; between trials there is nothing to hold.
  if (session_->finished() || held() || !session_->acceptsSteps()) return;
  const std::int64_t now_ns = steadyNowNs();
  event("pause", nlohmann::json{{"session_t", sessionTimeAt(now_ns)}, {"hold", true}}.dump());
  beginHold(Hold::Experimenter, now_ns);
}

void SessionLoop::abortTrial() {
  if (session_->finished()) return;
  if (hold_ == Hold::Experimenter) endHold(steadyNowNs());  // Restart while paused
  if (session_->abortTrial(sessionTime())) scheduled_sim_ = nullptr;
}

void SessionLoop::abortSession(const std::string& reason) {
  if (session_->finished()) return;
  session_->abortSession(sessionTime(), reason);
}

void SessionLoop::note(const std::string& text) {
  if (session_->finished() || text.empty()) return;
  session_->note(sessionTime(), text);
  notes_.push_back(text);
}

void SessionLoop::scanInputForLatency() {
  // Before the physics prunes the timeline: every event drained this frame is seen.
  if (latency_check_) latency_check_->update(timeline_);
  for (const ui::InputSample& e : timeline_.samples()) {
    if (e.t_ns <= latency_scanned_ns_) continue;
    input_latency_.arrived(e.t_ns);
    latency_scanned_ns_ = e.t_ns;
  }
}

void SessionLoop::logLatencyPatch(std::int64_t presented_ns) {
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

void SessionLoop::logSoftwareLatency() {
  // Once, as the session ends (completed, aborted, window closed): the store still takes
  // events. Sessions without a device (model, script) have no input events to time.
  if (latency_logged_ || !device_) return;
  latency_logged_ = true;
  const Distribution d = input_latency_.summary();
  const std::string poller =
      !joystick_poller_
          ? std::string("none: stamped at the frame's pump")
          : std::to_string(joystick_poller_->period().count()) + " us, " +
                (joystick_poller_->realtime() ? "real-time priority" : "normal priority");
  nlohmann::json j{{"definition",
                    "per frame with new input: oldest input event (its event time) "
                    "to that frame's presentation; excludes the visual delay"},
                   {"device", std::string(device_->kind())},
                   {"joystick_poller", poller},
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

void SessionLoop::takeReactionResponse() {
  const protocols::ReactionState* r = session_->reaction();
  if (r == nullptr || r->outcome || !std::isnan(r->response) || held()) return;
  const bool choice = r->spec.kind == protocols::ReactionSpec::Kind::Choice;
  const double now = sessionTime();
  if (opt_.input == "model") {  // as headless: its RT after the onset, in its direction
    if (r->plan.catch_trial || std::isnan(r->onset)) return;
    const double t = r->running_start + r->onset + r->plan.model_rt;
    if (now >= t) session_->respond(t, r->plan.model_direction);
    return;
  }
  if (opt_.input == "script") {  // as headless: the first sample with |u| >= 0.5, at its t
    const auto c = opt_.script->firstResponse();
    const double t = c ? r->running_start + c->t : 0.0;
    if (c && now >= t) session_->respond(t, choice ? c->direction : 0);
    return;
  }
  // A device: the first input event of the running phase at or past the threshold, or the
  // first button press that responds, whichever came first, at the event's own time (the
  // poller's or the SDL stamp on steady_clock, ui/input/event_pump.h), not the frame's.
  const std::int64_t start_ns = wallNsOf(r->running_start);
  struct Response {
    std::int64_t t_ns;
    int direction;  // -1 left, +1 right (choice), 0 simple
  };
  std::optional<Response> first;
  for (const ui::InputSample& e : timeline_.samples()) {
    if (e.t_ns < start_ns || std::abs(e.u) < kReactionThreshold) continue;
    first = Response{e.t_ns, choice ? (e.u < 0 ? -1 : 1) : 0};
    break;
  }
  for (const ui::ButtonPress& b : presses_) {
    const int direction = b.button == kLeftButton ? -1 : b.button == kRightButton ? 1 : 0;
    if (b.t_ns < start_ns || (choice && direction == 0)) continue;
    if (!first || b.t_ns < first->t_ns) first = Response{b.t_ns, choice ? direction : 0};
    break;
  }
  if (first) session_->respond(sessionTimeAt(first->t_ns), first->direction);
}

int SessionLoop::stepFrame(std::int64_t now_ns) {
  const sim::Simulation& sim = *session_->simulation();
  const int n = scheduler_.due(now_ns, sim.stepIndex());
  int done = 0;
  for (; done < n && session_->acceptsSteps(); ++done) {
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
  steps_run_ += done;
  return done;
}

void SessionLoop::runPhysics(std::int64_t now_ns, double now) {
  if (!session_->acceptsSteps()) return;
  if (const protocols::ReactionState* r = session_->reaction()) {
    // A reaction trial runs no physics; its frames are logged on the same clock (s since the
    // running phase began), so its onset is the stimulus frame's present_s.
    if (session_->trialInfo()->index != reaction_trial_) {
      reaction_trial_ = session_->trialInfo()->index;
      trial_start_ns_ = wallNsOf(r->running_start);
      trial_frames_ = 0;
      reaction_onset_ns_.reset();
      scheduled_sim_ = nullptr;
    }
    return;
  }
  const sim::Simulation& sim = *session_->simulation();
  if (scheduled_sim_ != &sim || session_->trialInfo()->index != trial_frames_index_) {
    // A new trial's running phase: sim time 0 is the phase's start in session time.
    resyncs_ += scheduler_.resyncs();
    scheduler_ = StepScheduler(sim.dt());
    trial_start_ns_ = wallNsOf(session_->trial()->phaseStart());
    scheduler_.start(trial_start_ns_);
    scheduled_sim_ = &sim;
    trial_frames_index_ = session_->trialInfo()->index;
    trial_frames_ = 0;
    series_.clear();
  }
  last_.steps = stepFrame(now_ns);
  if (!session_->acceptsSteps()) session_->advance(now);
}

void SessionLoop::updateScene() {
  const sim::Simulation* sim = session_->simulation();
  const protocols::TrialInfo* t = session_->trialInfo();
  if (sim == nullptr || t == nullptr) return;
  if (scene_ && scene_trial_ == t && scene_index_ == t->index) return;
  scene_ = std::make_unique<ui::Scene>(sim->plant(), window_->width(), window_->height());
  camera_.emplace(*sim, scene_->cameraRate());
  scene_trial_ = t;
  scene_index_ = t->index;
  target_ = opt_.target                        ? opt_.target
            : session_->trialSpec() != nullptr ? targetZoneOf(*session_->trialSpec(), sim->plant())
                                               : std::nullopt;
  std::vector<std::string> names;
  for (int i = 0; i < sim->plant().stateSize(); ++i)
    names.push_back(sim->plant().stateName(i) + " shown");
  names.emplace_back("input u");
  names.emplace_back("mv");
  series_ = ui::LiveSeries(names, 1000, 10);
}

const ui::ConsoleModel& SessionLoop::consoleModel() {
  facts_.hold = hold_;
  facts_.last_input = last_input_;
  facts_.device_log = &device_log_;
  facts_.notes = &notes_;
  facts_.timing = timingView(stats_, period_s_, window_->hasVsync(), lead_ns_, resyncs());
  facts_.series = &series_;
  if (identify_) {
    identify_->latest(chart_view_, chart_generation_);  // a copy only when it changed
    facts_.chart = &chart_view_;
  }
  return console_view_.build(*session_, facts_);
}

ui::ConsoleActions SessionLoop::drawConsoleWindow() {
  console_window_->makeCurrent();
  ui::DrawList blank;
  blank.clear(ui::palette::kBackground);
  console_renderer_->render(
      blank, ui::fitView(ui::WorldBox{}, console_window_->width(), console_window_->height()));
  const ui::ConsoleActions a = console_->draw(consoleModel());
  console_window_->present();
  return a;
}

void SessionLoop::apply(const ui::ConsoleActions& a) {
  if (a.start || a.resume) start();
  if (a.pause) opt_.one_trial_console ? holdTrial() : pause();
  if (a.abort_trial || a.restart) abortTrial();
  if (a.abort_session) abortSession();
  if (!a.note.empty()) note(a.note);
  if (a.quit) quit_ = true;
}

ui::View SessionLoop::drawSubjectView(std::int64_t start_ns, bool running) {
  // What the simulation shows at the predicted present time: while the trial runs, the
  // frame's predicted presentation on the trial's sim clock; before it (ready, countdown),
  // its start; after it, its end (what the last frames showed).
  const sim::Simulation* sim = session_->simulation();
  if (sim != nullptr && scene_) {
    const protocols::TrialStateMachine* m = session_->trial();
    const bool before = m != nullptr && (m->phase() == protocols::TrialPhase::Ready ||
                                         m->phase() == protocols::TrialPhase::Countdown);
    const std::int64_t predicted = start_ns + static_cast<std::int64_t>(lead_ns_);
    const double t_present = running ? scheduler_.simTimeAt(predicted) : before ? 0.0 : sim->time();
    const sim::Simulation::Shown shown = sim->shownAt(t_present);
    last_.predicted_present_s = static_cast<double>(predicted - trial_start_ns_) * 1e-9;
    last_.predicted_present_t = t_present;
    last_.shown_state_t = shown.t;
    last_.wanted_state_t = shown.t_wanted;
    // The camera's aim is a function of the shown history too (ui/follow_camera.h), at the
    // display time of the state shown: when the frame's lead is longer than the visual delay
    // the wanted state is in the future, the simulation shows its newest, and the camera
    // (which holds no future either) must aim at that one, not at t_present.
    const double t_aim = shown.t + sim->spec().visual_delay;
    const ui::View view = scene_->build(shown.state, camera_->aimAt(*sim, t_aim), overlay_, list_);
    if (latency_check_) latency_check_->draw(textView(), list_);  // screen space: any view
    return view;
  }
  // Between trials (instructions, the end): the text alone; a reaction trial's countdown and
  // running phase add the fixation and, from the onset, the stimulus.
  list_.clear(ui::palette::kBackground);
  ui::addOverlayText(overlay_, window_->width(), window_->height(), list_);
  stimulus_drawn_ = false;
  const protocols::Block* b = session_->currentBlock();
  const protocols::TrialStateMachine* m = session_->trial();
  if (b != nullptr && b->reaction && m != nullptr && !held() &&
      (m->phase() == protocols::TrialPhase::Countdown ||
       m->phase() == protocols::TrialPhase::Running)) {
    const protocols::ReactionState* r = session_->reaction();
    // Drawn in the frame whose predicted presentation is at or past the foreperiod's end.
    const std::int64_t predicted = start_ns + static_cast<std::int64_t>(lead_ns_);
    stimulus_drawn_ = r != nullptr && session_->stimulusDue(sessionTimeAt(predicted));
    addReactionView(window_->width(), window_->height(), stimulus_drawn_,
                    r != nullptr ? r->plan.stimulus : 0, list_);
  }
  if (latency_check_) latency_check_->draw(textView(), list_);
  return textView();
}

bool SessionLoop::frame() {
  const std::int64_t start_ns = steadyNowNs();
  const std::int64_t cpu0 = threadCpuNs();
  last_ = {};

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
  if (device_) device_->takePresses(presses_);
  handleDeviceEvents(start_ns);
  scanInputForLatency();
  // Without the console on screen (--no-console, or F1), Space or Enter is its Start button.
  if (start_key && (!console_ || !console_->visible())) start();

  // 3. The session and the physics up to now.
  const double now = sessionTimeAt(start_ns);
  if (!held() && !session_->finished()) {
    // A response drained this frame counts before a deadline this frame passes (the miss).
    takeReactionResponse();
    session_->advance(now);
    if (opt_.auto_start && session_->waitingFor() == protocols::SessionWait::Resume) {
      session_->resume(now);
    }
    takeReactionResponse();
    runPhysics(start_ns, now);
  }
  if (const protocols::ReactionState* r = session_->reaction()) {
    // No physics takes the input in a reaction trial: keep what its response still needs
    // (balancing trials prune it in stepFrame()).
    const std::int64_t running_ns = wallNsOf(r->running_start);
    timeline_.prune(running_ns);
    std::erase_if(presses_, [running_ns](const ui::ButtonPress& b) { return b.t_ns < running_ns; });
  } else {
    presses_.clear();  // a press outside a reaction trial's running phase responds to nothing
  }

  // 4. The subject's view, then the console.
  updateScene();
  overlay_ = subjectOverlay(*session_, facts_.trials_scheduled, now, hold_, target_);
  const bool running = session_->acceptsSteps() && !held();
  const ui::View view = drawSubjectView(start_ns, running);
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
  last_.index = ft.index;
  last_.dropped = ft.dropped;
  last_.present_s = static_cast<double>(presented - trial_start_ns_) * 1e-9;
  last_.running = running && session_->acceptsSteps();
  if (last_.running && session_->reaction() != nullptr) {
    // The flip is the frame's presentation: the first frame with the stimulus is the onset.
    protocols::FrameRecord f;
    f.index = trial_frames_++;
    f.present_s = last_.present_s;
    f.interval_s = ft.interval_s;
    f.dropped = ft.dropped;
    sink_.frame(f);
    const bool had_onset = !std::isnan(session_->reaction()->onset);
    session_->reactionFrame(f.index, sessionTimeAt(presented), stimulus_drawn_);
    if (!had_onset && !std::isnan(session_->reaction()->onset)) reaction_onset_ns_ = presented;
  } else if (last_.running) {
    shortfalls_ms_.push_back(
        static_cast<float>((last_.wanted_state_t - last_.shown_state_t) * 1e3));
    protocols::FrameRecord f;
    f.index = trial_frames_++;
    f.present_s = last_.present_s;
    f.sim_time_shown = last_.shown_state_t;
    f.interval_s = ft.interval_s;
    f.dropped = ft.dropped;
    sink_.frame(f);
  }
  // What the experimenter pressed, once the frame is logged: it showed the state before.
  apply(actions);
  if (!window_->hasVsync()) sleepUntilNs(pacer_.nextDeadline(steadyNowNs()));
  if (quit_) return false;
  return !(opt_.close_at_end && session_->finished());
}

void runFrames(SessionLoop& loop, const FrameRun& run) {
  for (long long n = 0; run.max_frames == 0 || n < run.max_frames; ++n) {
    if (run.stop_requested && run.stop_requested()) {
      loop.abortSession("stopped (interrupt)");
      break;
    }
    if (!run.screenshot.empty() && run.max_frames > 0 && n == run.max_frames - 1) {
      loop.captureNextFrame();
    }
    if (!loop.frame()) break;
  }
  if (!loop.session().finished()) loop.abortSession("window closed");
  if (!run.screenshot.empty()) {
    if (loop.captured().rgba.empty()) {
      loop.captureNextFrame();
      loop.frame();
    }
    ui::writePng(run.screenshot, loop.captured());
  }
}

}  // namespace balance::lab
