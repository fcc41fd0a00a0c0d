#include "lab/console_view.h"

#include "lab/subject_overlay.h"
#include "sim/actuation.h"
#include "sim/plant_registry.h"

namespace balance::lab {

namespace {

bool trialAbortable(const protocols::TrialStateMachine* tm) {
  return tm != nullptr && (tm->phase() == protocols::TrialPhase::Countdown ||
                           tm->phase() == protocols::TrialPhase::Running);
}

}  // namespace

const ui::ConsoleModel& ConsoleView::build(const protocols::Session& s, const LoopFacts& f) {
  model_ = {};
  if (f.one_trial) {
    buildOneTrial(s, f);
  } else {
    buildSession(s, f);
    model_.session = &session_;
  }
  const sim::Simulation* sim = s.simulation();
  if (sim != nullptr) {
    const sim::PlantKind kind = sim->plant().kind();
    model_.trial.plant = std::string(sim::plantName(kind));
    model_.trial.actuation = std::string(sim::actuationName(kind, sim->spec().actuation));
    model_.trial.sim_time_s = sim->time();
    model_.trial.visual_delay_s = sim->spec().visual_delay;
  }
  model_.trial.input_source = f.input;
  const ui::InputDevice* d = f.device;
  model_.device.kind = d != nullptr ? std::string(d->kind()) : f.input;
  model_.device.name = d != nullptr         ? d->name()
                       : f.input == "model" ? "delayed PD (model subject)"
                                            : "input script";
  model_.device.id = d != nullptr ? d->id() : "";
  model_.device.state = d != nullptr ? std::string(ui::deviceStateName(d->state())) : "connected";
  model_.device.input = d != nullptr ? d->value() : f.last_input;
  if (f.device_log != nullptr) model_.device.log = *f.device_log;
  model_.timing = f.timing;
  model_.series = sim != nullptr ? f.series : nullptr;
  model_.chart = f.one_trial ? nullptr : f.chart;
  return model_;
}

std::string ConsoleView::oneTrialStatus(const protocols::Session& s, Hold hold) {
  if (hold == Hold::DeviceLost) return "paused: device lost";
  if (hold == Hold::DeviceBack) return "device back: press Resume";
  if (hold == Hold::Experimenter) return "paused";
  if (s.acceptsSteps()) return "running";
  const protocols::TrialStateMachine* tm = s.trial();
  const bool decided = tm == nullptr || tm->outcome() != protocols::TrialOutcome::None;
  if (decided && !s.results().empty()) {
    const protocols::TrialSummary& r = s.results().back();  // the trial just ended
    return r.outcome + (r.reason.empty() ? "" : ": " + r.reason);
  }
  return s.finished() ? "session " + s.status() : "starting";
}

void ConsoleView::buildOneTrial(const protocols::Session& s, const LoopFacts& f) {
  ui::TrialView& t = model_.trial;
  t.status = oneTrialStatus(s, f.hold);
  t.paused = f.hold != Hold::None || !s.acceptsSteps();
  t.can_resume = f.hold == Hold::Experimenter || f.hold == Hold::DeviceBack;
}

void ConsoleView::buildSession(const protocols::Session& s, const LoopFacts& f) {
  using protocols::SessionWait;
  ui::SessionView& v = session_;
  v = {};
  v.protocol = f.protocol_path;
  v.study = f.study;
  v.subject = s.info().subject;
  v.seed = s.info().seed;
  v.finished = s.finished();
  const protocols::TrialInfo* info = s.trialInfo();
  const protocols::TrialStateMachine* tm = s.trial();
  v.phase = protocols::sessionPhaseName(s.phase());
  if (info != nullptr && s.phase() == protocols::SessionPhase::Trial) {
    v.phase = trialOfN(info, f.trials_scheduled) + " (" + info->block_name + ", " +
              info->condition_name +
              "): " + (tm != nullptr ? protocols::phaseName(tm->phase()) : "");
  }
  const SessionWait w = s.waitingFor();
  if (f.hold != Hold::None) {
    v.status = f.hold == Hold::DeviceLost
                   ? "device lost: the session is held; plug the controller back in"
                   : "device back: press Resume to go on";
    v.start_label = "Resume";
    v.can_start = f.hold != Hold::DeviceLost;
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
  v.can_abort_trial = trialAbortable(tm);
  v.can_abort_session = !s.finished();
  for (const auto& r : s.results()) {
    v.trials.push_back(
        {r.index, r.block_name, r.condition, r.practice, r.attempt, r.outcome, r.survival_s});
  }
  if (f.notes != nullptr) v.notes = *f.notes;
}

}  // namespace balance::lab
