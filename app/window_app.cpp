#include "app/window_app.h"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "app/realtime/clock.h"
#include "app/version.h"
#include "app/window_setup.h"
#include "sim/actuation.h"
#include "sim/plant_registry.h"

namespace balance::app {

namespace {

std::string utcNow() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::vector<std::string> seriesNames(const sim::Plant& p) {
  std::vector<std::string> names;
  for (int i = 0; i < p.stateSize(); ++i) names.push_back(p.stateName(i) + " shown");
  names.emplace_back("input u");
  names.emplace_back("mv");
  return names;
}

}  // namespace

WindowApp::WindowApp(WindowAppOptions options)
    : opt_(std::move(options)),
      resolved_(sim::resolve(opt_.trial)),
      series_({}, 2, 1),
      scheduler_(opt_.trial.dt),
      pacer_(1),
      stats_(1.0 / kDefaultPacingHz),
      period_s_(1.0 / kDefaultPacingHz),
      model_(opt_.input == "model") {
  if (model_ != resolved_.spec.model.has_value()) {
    // A device drives the trial: the model subject does not play.
    if (!model_) resolved_.spec.model.reset();
    if (model_ && !resolved_.spec.model)
      throw std::runtime_error("--input model needs the model subject");
  }
  if (opt_.latency_threshold && model_) {
    throw std::runtime_error(
        "the latency check needs a device input (--input joystick, mouse, keyboard)");
  }
  device_ = makeInputDevice(opt_.input, opt_.gamepad, opt_.mouse);
  startSdlInput();
  try {
    window_ = std::make_unique<ui::SdlWindow>(opt_.window);
    renderer_ = std::make_unique<ui::GlRenderer>(window_->procAddress());
    if (opt_.console) console_ = std::make_unique<ui::Console>(*window_);
  } catch (...) {
    console_.reset();
    renderer_.reset();
    window_.reset();
    stopSdlInput();
    throw;
  }
  period_s_ = pacedFramePeriodS(opt_.pacing_hz, *window_);
  pacer_ = FramePacer(static_cast<std::int64_t>(std::llround(period_s_ * 1e9)));
  stats_ = FrameStats(period_s_);
  if (opt_.latency_threshold)
    latency_ = std::make_unique<ui::LatencyCheck>(*opt_.latency_threshold);
  scene_ = std::make_unique<ui::Scene>(*resolved_.plant, window_->width(), window_->height());
  series_ = ui::LiveSeries(seriesNames(*resolved_.plant), 1000, 10);

  attachDevice(device_.get(), *window_, steadyNowNs(), timeline_, device_events_);
  if (opt_.sink != nullptr) {
    protocols::SessionInfo s;
    s.study = "balancelab window";
    s.subject = "-";
    s.app_version = kVersion;
    s.git_revision = kGitRevision;
    s.seed = opt_.trial.seed;
    s.display_width = window_->width();
    s.display_height = window_->height();
    s.refresh_hz = window_->refreshHz();
    s.input_source = opt_.input;
    s.input_device_name = device_ ? device_->name() : "model";
    s.input_device_id = device_ ? device_->id() : "";
    s.mode = "window";
    s.started_utc = utcNow();
    opt_.sink->beginSession(s);
    protocols::EventRecord e;
    e.kind = "frame_pacing";
    e.payload_json = nlohmann::json{{"vsync", window_->hasVsync()},
                                    {"period_s", period_s_},
                                    {"paced_by_app", !window_->hasVsync()}}
                         .dump();
    opt_.sink->event(e);
  }
  warmUp();
  startTrial(steadyNowNs());
}

void WindowApp::warmUp() {
  // Draw the initial state once (twice for ImGui, whose auto-sized windows appear on their
  // second frame) before the trial's clock starts: shader compilation and the first
  // swap's setup take tens of ms and must not count as the trial's first frame.
  sim::Simulation probe(resolved_.plant, resolved_.spec);
  const ui::View view =
      scene_->build(probe.displayedAt(0.0),
                    ui::FollowCamera(probe, scene_->cameraRate()).aimAt(probe, 0.0), {}, list_);
  for (int i = 0; i < 2; ++i) {
    window_->makeCurrent();
    renderer_->render(list_, view);
    if (console_) {
      sim_ = std::make_unique<sim::Simulation>(resolved_.plant, resolved_.spec);
      console_->draw(consoleModel());
    }
    window_->present();
  }
}

WindowApp::~WindowApp() {
  if (trial_open_) endTrial("aborted", "window closed");
  if (opt_.sink != nullptr) opt_.sink->endSession(quit_ ? "completed" : "aborted");
  if (SDL_GetRelativeMouseMode()) SDL_SetRelativeMouseMode(SDL_FALSE);
  console_.reset();
  renderer_.reset();
  window_.reset();
  device_.reset();  // closes the controller before SDL's subsystems go
  stopSdlInput();
}

void WindowApp::event(const std::string& kind, const std::string& payload_json) {
  if (opt_.sink == nullptr) return;
  opt_.sink->event({sim_ ? sim_->time() : 0.0, kind, payload_json});
}

void WindowApp::startTrial(std::int64_t now_ns) {
  sim_ = std::make_unique<sim::Simulation>(resolved_.plant, resolved_.spec);
  camera_.emplace(*sim_, scene_->cameraRate());
  series_.clear();
  ++trial_index_;
  trial_over_ = false;
  trial_start_ns_ = now_ns;
  scheduler_.start(now_ns);
  status_ = "running";
  if (opt_.sink != nullptr) {
    protocols::TrialInfo t;
    t.index = trial_index_;
    t.block = 1;
    t.config = opt_.trial;
    t.config.model_subject = model_;
    t.started_utc = utcNow();
    opt_.sink->beginTrial(t);
    trial_open_ = true;
    event("start");
  }
  if (device_lost_) pause();
}

void WindowApp::endTrial(const std::string& outcome, const std::string& reason) {
  trial_over_ = true;
  if (!trial_open_) return;
  trial_open_ = false;
  protocols::TrialResult r;
  r.outcome = outcome;
  r.survival_s = sim_->failure() != nullptr ? sim_->failureTime() : sim_->time();
  r.reason = reason;
  r.ended_utc = utcNow();
  opt_.sink->endTrial(r);
}

void WindowApp::pause() {
  if (trial_over_) return;
  scheduler_.pause(steadyNowNs());
  status_ = device_lost_ ? "paused: device lost" : "paused";
  event("pause");
}

void WindowApp::resume() {
  if (trial_over_ || device_lost_ || !scheduler_.paused()) return;
  scheduler_.resume(steadyNowNs(), sim_->stepIndex());
  status_ = "running";
  event("resume");
}

void WindowApp::restart() {
  if (trial_open_) endTrial("aborted", "restarted by the experimenter");
  startTrial(steadyNowNs());
}

void WindowApp::handleDeviceEvents(std::int64_t now_ns) {
  for (const ui::DeviceEvent& d : device_events_) {
    const std::string name(ui::deviceEventName(d.kind));
    device_log_.push_back(name + ": " + d.detail);
    if (device_log_.size() > kDeviceLogLines) device_log_.erase(device_log_.begin());
    event(
        name,
        nlohmann::json{{"device", d.detail}, {"wall_s", (d.t_ns - trial_start_ns_) * 1e-9}}.dump());
    if (d.kind == ui::DeviceEvent::Kind::Lost) {
      // Unplugged mid-trial: the trial stops where it is; nothing already logged is lost.
      device_lost_ = true;
      if (!scheduler_.paused()) {
        scheduler_.pause(now_ns);
        event("pause", R"({"reason":"device_lost"})");
      }
      status_ = "paused: device lost";
    } else if (d.kind == ui::DeviceEvent::Kind::Back && device_lost_) {
      device_lost_ = false;
      status_ = "device back: press Resume";
    }
  }
  device_events_.clear();
}

void WindowApp::runPhysics(std::int64_t now_ns) {
  if (trial_over_) return;
  const int n = scheduler_.due(now_ns, sim_->stepIndex());
  for (int i = 0; i < n; ++i) {
    const std::int64_t k = sim_->stepIndex();
    const sim::StepRecord& r =
        model_ ? sim_->stepModel() : sim_->step(timeline_.valueAt(scheduler_.wallTimeOfStep(k)));
    if (opt_.sink != nullptr) opt_.sink->sample(r);
    last_input_ = r.input;
    double values[sim::kMaxState + 2];
    const int w = static_cast<int>(r.displayed.size());
    for (int j = 0; j < w; ++j) values[j] = r.displayed[j];
    values[w] = r.input;
    values[w + 1] = r.mv;
    series_.push(values);
    if (sim_->failure() != nullptr) {
      status_ = std::string("fell: ") + sim_->failure();
      event("fall", nlohmann::json{{"reason", sim_->failure()}}.dump());
      scheduler_.pause(now_ns);
      endTrial("fell", sim_->failure());
      break;
    }
    if (sim_->time() >= opt_.trial.duration - 1e-9) {
      status_ = "trial length reached";
      scheduler_.pause(now_ns);
      endTrial("timed_out", "trial length reached");
      break;
    }
  }
  timeline_.prune(scheduler_.wallTimeOfStep(sim_->stepIndex()));
}

ui::ConsoleModel WindowApp::consoleModel() const {
  ui::ConsoleModel m;
  const sim::PlantKind kind = resolved_.plant->kind();
  m.trial.plant = std::string(sim::plantName(kind));
  m.trial.actuation = std::string(sim::actuationName(kind, resolved_.spec.actuation));
  m.trial.input_source = opt_.input;
  m.trial.sim_time_s = sim_->time();
  m.trial.visual_delay_s = resolved_.spec.visual_delay;
  m.trial.status = status_;
  m.trial.paused = scheduler_.paused() || trial_over_;
  m.trial.can_resume = !trial_over_ && !device_lost_;
  m.device.kind = device_ ? std::string(device_->kind()) : "model";
  m.device.name = device_ ? device_->name() : "delayed PD (model subject)";
  m.device.id = device_ ? device_->id() : "";
  m.device.state = device_ ? std::string(ui::deviceStateName(device_->state())) : "connected";
  m.device.input = device_ ? device_->value() : last_input_;
  m.device.log = device_log_;
  m.timing = timingView(stats_, period_s_, window_->hasVsync(), lead_ns_, scheduler_.resyncs());
  m.series = &series_;
  return m;
}

bool WindowApp::frame() {
  const std::int64_t start = steadyNowNs();
  const std::int64_t cpu0 = threadCpuNs();
  FrameReport rep;

  // 1. Input.
  const ui::PumpResult pumped =
      pump_.drain(device_.get(), timeline_, device_events_, [this](const SDL_Event& e) {
        if (console_) console_->handleEvent(e);
      });
  if (pumped.quit) quit_ = true;
  handleDeviceEvents(start);
  // Before the physics prunes the timeline: every event of this frame is seen.
  if (latency_) latency_->update(timeline_);

  // 2. Physics up to now.
  const std::int64_t before = sim_->stepIndex();
  runPhysics(start);
  rep.steps = static_cast<int>(sim_->stepIndex() - before);

  // 3. The state at (predicted present time - visual delay).
  const std::int64_t predicted = start + static_cast<std::int64_t>(lead_ns_);
  const double tau_v = resolved_.spec.visual_delay;
  const double t_present = scheduler_.simTimeAt(predicted);
  rep.wanted_state_t = t_present - tau_v;
  rep.predicted_present_s = static_cast<double>(predicted - trial_start_ns_) * 1e-9;
  rep.predicted_present_t = t_present;
  const double t_read = std::min(t_present, sim_->time() + tau_v);  // no state from the future
  rep.shown_state_t = t_read - tau_v;
  if (!scheduler_.paused()) {
    const double shortfall = rep.wanted_state_t - rep.shown_state_t;
    max_shortfall_s_ = std::max(max_shortfall_s_, shortfall);
    shortfalls_ms_.push_back(static_cast<float>(shortfall * 1e3));
  }
  ui::SceneOverlay overlay;
  overlay.target = opt_.target;
  if (trial_over_) overlay.message = status_;
  const ui::View view =
      scene_->build(sim_->displayedAt(t_read), camera_->aimAt(*sim_, t_read), overlay, list_);
  if (latency_) latency_->draw(view, list_);
  const std::int64_t core_cpu = threadCpuNs() - cpu0;
  window_->makeCurrent();
  renderer_->render(list_, view);
  if (console_) {
    const ui::ConsoleActions a = console_->draw(consoleModel());
    if (a.pause) pause();
    if (a.resume) resume();
    if (a.restart) restart();
    if (a.quit) quit_ = true;
  }
  if (capture_) {
    captured_ = renderer_->readPixels(window_->width(), window_->height());
    capture_ = false;
  }

  // 4. Present and log.
  window_->present();
  const std::int64_t presented = steadyNowNs();
  const std::int64_t cpu = threadCpuNs() - cpu0;
  const double lead = static_cast<double>(presented - start);
  lead_ns_ = stats_.frames() == 0 ? lead : lead_ns_ + kPresentLeadSmoothing * (lead - lead_ns_);
  const FrameTiming ft = stats_.add(presented, cpu, core_cpu);
  if (latency_) latency_->presented(presented);
  rep.index = ft.index;
  rep.dropped = ft.dropped;
  rep.present_s = static_cast<double>(presented - trial_start_ns_) * 1e-9;
  if (opt_.sink != nullptr && trial_open_) {
    protocols::FrameRecord f;
    f.index = ft.index;
    f.present_s = rep.present_s;
    f.sim_time_shown = rep.shown_state_t;
    f.interval_s = ft.interval_s;
    f.dropped = ft.dropped;
    opt_.sink->frame(f);
  }
  last_ = rep;

  // 5. Pace where the display does not.
  if (!window_->hasVsync()) sleepUntilNs(pacer_.nextDeadline(steadyNowNs()));
  return !quit_;
}

}  // namespace balance::app
