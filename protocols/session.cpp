#include "protocols/session.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "protocols/trial_keys.h"
#include "sim/enum_names.h"
#include "sim/spec_error.h"

namespace balance::protocols {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string json(const nlohmann::ordered_json& j) {
  return j.dump();
}

}  // namespace

std::string sessionPhaseName(SessionPhase p) {
  static constexpr std::string_view kNames[] = {"not_started", "instructions", "trial",
                                                "break",       "paused",       "finished"};
  return std::string(sim::enumName(p, kNames));
}

// The trial in progress: its record, its physics once running, and how it ends.
struct Session::Active {
  TrialInfo info;
  TrialSpec spec;
  TrialStateMachine machine;
  Pending pending;
  bool staircase = false;
  double level = 0.0;
  std::size_t seen_transitions = 0;
  bool sink_open = false;  // beginTrial called, endTrial not yet
  std::unique_ptr<sim::Simulation> sim;
  std::optional<sim::TrialRun> run;  // steps `sim` to the trial's duration or a fall
  std::optional<TrialCriteria> criteria;
  std::optional<TrialEnding> ending;  // decided by the physics, not yet moved to feedback
  std::string abort_reason;
  double abort_t = 0.0;

  Active(TrialInfo i, TrialSpec s, Pending p)
      : info(std::move(i)), spec(std::move(s)), machine(spec.timing), pending(p) {}
};

Session::Session(const Protocol& protocol, SessionInfo info, TrialSink& sink,
                 SessionOptions options)
    : protocol_(protocol), info_(std::move(info)), sink_(sink), options_(std::move(options)) {
  if (protocol_.blocks.empty())
    throw SessionError(SessionError::Cause::Protocol, "the protocol has no blocks");
  if (options_.model_subject) {
    for (const auto& b : protocol_.blocks) {
      for (const auto& c : b.conditions) {
        if (!c.spec.model_declared) {
          throw SessionError(SessionError::Cause::ModelSubject,
                             "the model subject cannot play condition '" + c.name + "' of block '" +
                                 b.name + "': the protocol gives no model.gains for it");
        }
      }
    }
  }
  // Subject fields: exactly the declared ones.
  std::string missing;
  for (const auto& f : protocol_.subject_fields) {
    const bool given = std::any_of(info_.subject_fields.begin(), info_.subject_fields.end(),
                                   [&](const auto& kv) { return kv.first == f; });
    if (!given) missing += (missing.empty() ? "" : ", ") + f;
  }
  if (!missing.empty()) {
    throw SessionError(SessionError::Cause::SubjectFields,
                       "the protocol asks for subject field(s) " + missing + "; give each value");
  }
  for (const auto& [k, v] : info_.subject_fields) {
    if (std::find(protocol_.subject_fields.begin(), protocol_.subject_fields.end(), k) ==
        protocol_.subject_fields.end()) {
      throw SessionError(
          SessionError::Cause::SubjectFields,
          "subject field '" + k + "' is not declared by the protocol ([subject] fields)");
    }
  }
  try {
    schedule_ = makeSchedule(protocol_, info_.subject, info_.seed, options_.counterbalance);
  } catch (const ScheduleError& e) {
    throw SessionError(SessionError::Cause::Counterbalance, e.what());
  }
  info_.study = protocol_.study.name;
  info_.study_version = protocol_.study.version;
  info_.schedule_json = scheduleJson(protocol_, schedule_);
}

Session::~Session() = default;

std::string Session::stamp() const {
  return options_.utc_now ? options_.utc_now() : std::string();
}

void Session::event(double t, const std::string& kind, const std::string& payload) {
  sink_.event(EventRecord{t, kind, payload});
}

void Session::begin(double now) {
  if (phase_ != SessionPhase::NotStarted) return;
  last_now_ = now;
  if (info_.started_utc.empty()) info_.started_utc = stamp();
  session_id_ = sink_.beginSession(info_);
  event(now, "session_start", json({{"subject", info_.subject}, {"seed", info_.seed}}));
  enterBlock(0, now);
}

void Session::enterBlock(std::size_t b, double now) {
  block_ = b;
  if (b >= protocol_.blocks.size()) {
    finishSession(now, "completed", "");
    return;
  }
  const Block& blk = protocol_.blocks[b];
  queue_.clear();
  queue_pos_ = 0;
  staircase_.reset();
  staircase_slot_ = 0;
  if (blk.staircase) {
    staircase_ = std::make_unique<Staircase>(*blk.staircase);
  } else {
    for (const auto& t : schedule_.blocks[b].trials) queue_.push_back({t, 0});
  }
  event(now, "block_start",
        json({{"block", b + 1}, {"name", blk.name}, {"practice", blk.practice}}));
  if (!blk.instructions.empty()) {
    phase_ = SessionPhase::Instructions;
    event(now, "instructions", json({{"block", b + 1}, {"text", blk.instructions}}));
    if (options_.auto_start) acknowledge(now);
    return;
  }
  nextTrial(now);
}

void Session::endBlock(double now) {
  const Block& blk = protocol_.blocks[block_];
  if (staircase_) {
    StaircaseSummary s;
    s.block = static_cast<int>(block_) + 1;
    s.block_name = blk.name;
    s.parameter = blk.staircase->parameter;
    s.rule = staircaseRuleName(*blk.staircase);
    s.trials = static_cast<int>(staircase_->history().size());
    s.reversals = staircase_->reversals();
    s.final_step = blk.staircase->steps.back();
    s.estimate = staircase_->estimate();
    s.estimate_last = blk.staircase->estimate_last;
    nlohmann::ordered_json j{{"block", s.block},         {"parameter", s.parameter},
                             {"rule", s.rule},           {"trials", s.trials},
                             {"reversals", s.reversals}, {"estimate_last", s.estimate_last}};
    j["estimate"] = std::isfinite(s.estimate) ? nlohmann::ordered_json(s.estimate) : nullptr;
    event(now, "staircase_result", json(j));
    staircase_results_.push_back(std::move(s));
  }
  event(now, "block_end", json({{"block", block_ + 1}, {"name", blk.name}}));
  const bool last = block_ + 1 >= protocol_.blocks.size();
  if (!last && blk.break_s > 0.0) {
    phase_ = SessionPhase::Break;
    break_end_ = now + blk.break_s;
    event(now, "break", json({{"block", block_ + 1}, {"duration_s", blk.break_s}}));
    return;
  }
  enterBlock(block_ + 1, now);
}

void Session::nextTrial(double now) {
  active_.reset();
  const Block& blk = protocol_.blocks[block_];
  Pending next;
  bool is_staircase = false;
  double level = 0.0;
  if (staircase_) {
    if (staircase_->done()) {
      endBlock(now);
      return;
    }
    is_staircase = true;
    level = staircase_->level();
    const int slot = ++staircase_slot_;
    next.trial = {static_cast<int>(block_) + 1, slot, slot, 0,
                  trialSeed(info_.seed, static_cast<int>(block_) + 1, slot, 0)};
  } else {
    if (queue_pos_ >= queue_.size()) {
      endBlock(now);
      return;
    }
    next = queue_[queue_pos_++];
  }
  const Condition& cond = blk.conditions[static_cast<std::size_t>(next.trial.condition)];
  TrialSpec spec = cond.spec;
  nlohmann::ordered_json cj = nlohmann::ordered_json::parse(cond.overrides_json);
  if (is_staircase) {
    const std::string problem = setTrialKey(spec, blk.staircase->parameter, level);
    if (!problem.empty()) throw sim::SpecError("staircase level: " + problem);
    cj["staircase"] = {{"parameter", blk.staircase->parameter}, {"level", level}};
  }
  TrialInfo info;
  info.index = ++trial_counter_;
  info.block = static_cast<int>(block_) + 1;
  info.block_name = blk.name;
  info.practice = blk.practice;
  info.repetition = next.trial.repetition;
  info.condition_name = cond.name;
  info.condition_json = cj.dump();
  info.config = trialConfigFor(spec, next.trial.seed, options_.model_subject);
  active_ = std::make_unique<Active>(std::move(info), std::move(spec), next);
  active_->staircase = is_staircase;
  active_->level = level;
  phase_ = SessionPhase::Trial;
  if (pause_pending_) {
    pause_pending_ = false;
    phase_ = SessionPhase::Paused;
    event(now, "pause", json({{"next_trial", active_->info.index}}));
    return;
  }
  if (options_.auto_start) startTrial(now);
}

void Session::startTrial(double now) {
  Active& a = *active_;
  a.info.started_utc = stamp();
  // Resolve before anything is written, so a trial that cannot be built leaves no row.
  const sim::ResolvedTrial r = sim::resolve(a.info.config);
  a.sim = std::make_unique<sim::Simulation>(r.plant, r.spec);
  a.run.emplace(*a.sim, sim::durationSteps(a.info.config.duration, a.sim->dt()));
  a.criteria.emplace(a.spec, a.sim->plant(), a.sim->dt());
  sink_.beginTrial(a.info);
  a.sink_open = true;
  a.machine.start(now);
  handleTransitions();
}

void Session::handleTransitions() {
  Active& a = *active_;
  const auto& ts = a.machine.transitions();
  while (a.seen_transitions < ts.size()) {
    const PhaseTransition t = ts[a.seen_transitions++];
    switch (t.to) {
      case TrialPhase::Countdown:
        event(0.0, "countdown", json({{"duration_s", a.spec.timing.countdown}}));
        break;
      case TrialPhase::Running:
        onRunning();
        break;
      case TrialPhase::Feedback:
        onOutcome(t.at);
        break;
      case TrialPhase::Rest:
        event(t.at, "rest", json({{"trial", a.info.index}, {"duration_s", a.spec.timing.rest}}));
        break;
      default:
        break;
    }
  }
}

void Session::onRunning() {
  Active& a = *active_;
  event(0.0, "start", json({{"trial", a.info.index}, {"seed", a.info.config.seed}}));
  // A plant that fails in its initial state ends at once.
  if (a.sim->failure() != nullptr) {
    a.ending = TrialEnding{TrialOutcome::Fell, 0.0, a.sim->failure()};
    event(0.0, "fall", json({{"reason", a.ending->reason}}));
  }
}

void Session::onOutcome(double now) {
  Active& a = *active_;
  TrialResult r;
  const TrialOutcome o = a.machine.outcome();
  r.outcome = outcomeName(o);
  if (o == TrialOutcome::Aborted) {
    r.survival_s = a.abort_t;
    r.reason = a.abort_reason;
  } else {
    r.survival_s = a.ending->t;
    r.reason = a.ending->reason;
  }
  r.ended_utc = stamp();
  sink_.endTrial(r);
  a.sink_open = false;
  event(now, "feedback",
        json({{"trial", a.info.index},
              {"outcome", r.outcome},
              {"survival_s", r.survival_s},
              {"duration_s", a.spec.timing.feedback}}));

  const Block& blk = protocol_.blocks[block_];
  TrialSummary s;
  s.index = a.info.index;
  s.block = a.info.block;
  s.block_name = a.info.block_name;
  s.condition = a.info.condition_name;
  s.practice = a.info.practice;
  s.repetition = a.info.repetition;
  s.attempt = a.pending.attempt;
  s.seed = a.info.config.seed;
  s.outcome = r.outcome;
  s.survival_s = r.survival_s;
  s.reason = r.reason;
  s.staircase = a.staircase;
  if (a.staircase) {
    s.parameter = blk.staircase->parameter;
    s.level = a.level;
  }

  if (o == TrialOutcome::Aborted) {
    if (!a.staircase && blk.repeat_aborted) {
      Pending again = a.pending;
      ++again.attempt;
      again.trial.seed = trialSeed(info_.seed, again.trial.block, again.trial.slot, again.attempt);
      queue_.push_back(again);
    }
  } else if (a.staircase) {
    staircase_->record(o == TrialOutcome::Succeeded);
    const auto& h = staircase_->history().back();
    event(now, "staircase",
          json({{"trial", a.info.index},
                {"parameter", blk.staircase->parameter},
                {"level", h.level},
                {"success", h.success},
                {"step", h.step_direction},
                {"reversal", h.reversal},
                {"next_level", staircase_->level()}}));
  }
  results_.push_back(s);
  if (options_.on_trial_end) options_.on_trial_end(s);
}

void Session::finishSession(double now, const std::string& status, const std::string& reason) {
  event(now, status == "completed" ? "session_end" : "session_abort",
        json({{"status", status}, {"reason", reason}}));
  sink_.endSession(status);
  status_ = status;
  phase_ = SessionPhase::Finished;
  active_.reset();
}

void Session::advance(double now) {
  now = std::max(now, last_now_);
  last_now_ = now;
  // Each pass either changes the phase or returns; zero-length phases chain within one call.
  for (int guard = 0; guard < 100000; ++guard) {
    switch (phase_) {
      case SessionPhase::Break:
        if (break_end_ > now) return;
        event(break_end_, "break_end", json({{"block", block_ + 1}}));
        enterBlock(block_ + 1, break_end_);
        continue;
      case SessionPhase::Trial: {
        Active& a = *active_;
        if (a.machine.phase() == TrialPhase::Running && a.ending) {
          a.machine.finish(a.ending->outcome, now);
        } else {
          a.machine.update(now);
        }
        handleTransitions();
        if (a.machine.phase() != TrialPhase::Done) return;
        nextTrial(a.machine.phaseStart());
        continue;
      }
      default:
        return;
    }
  }
}

bool Session::acknowledge(double now) {
  now = std::max(now, last_now_);
  if (phase_ == SessionPhase::Instructions) {
    event(now, "instructions_done", json({{"block", block_ + 1}}));
    phase_ = SessionPhase::Trial;
    nextTrial(now);
    return true;
  }
  if (phase_ == SessionPhase::Trial && active_ && active_->machine.phase() == TrialPhase::Ready) {
    startTrial(now);
    return true;
  }
  return false;
}

void Session::requestPause(double now) {
  now = std::max(now, last_now_);
  if (phase_ == SessionPhase::Paused || phase_ == SessionPhase::Finished || pause_pending_) return;
  if (phase_ == SessionPhase::Trial && active_ && active_->machine.phase() == TrialPhase::Ready) {
    phase_ = SessionPhase::Paused;
    event(now, "pause", json({{"next_trial", active_->info.index}}));
    return;
  }
  pause_pending_ = true;
  event(eventTime(now), "pause_requested", "{}");
}

bool Session::resume(double now) {
  now = std::max(now, last_now_);
  if (phase_ != SessionPhase::Paused) {
    const bool was = pause_pending_;
    pause_pending_ = false;  // a pending pause is withdrawn
    if (was) event(eventTime(now), "pause_withdrawn", "{}");
    return was;
  }
  event(now, "resume", "{}");
  phase_ = SessionPhase::Trial;
  if (options_.auto_start) startTrial(now);
  return true;
}

bool Session::abortTrial(double now, const std::string& reason) {
  now = std::max(now, last_now_);
  if (phase_ != SessionPhase::Trial || !active_) return false;
  Active& a = *active_;
  const TrialPhase p = a.machine.phase();
  if ((p != TrialPhase::Countdown && p != TrialPhase::Running) || a.ending) return false;
  a.abort_reason = reason;
  a.abort_t = a.sim && p == TrialPhase::Running ? a.sim->time() : 0.0;
  event(a.abort_t, "abort", json({{"reason", reason}, {"phase", phaseName(p)}}));
  a.machine.abort(now);
  handleTransitions();
  advance(now);
  return true;
}

void Session::abortSession(double now, const std::string& reason) {
  now = std::max(now, last_now_);
  if (phase_ == SessionPhase::Finished) return;
  if (phase_ == SessionPhase::NotStarted) {
    session_id_ = sink_.beginSession(info_);
  }
  if (active_ && active_->sink_open) {
    Active& a = *active_;
    if (a.ending) {
      a.machine.finish(a.ending->outcome, now);  // it did finish: keep its real outcome
    } else {
      a.abort_reason = "session aborted: " + reason;
      a.abort_t = a.sim && a.machine.phase() == TrialPhase::Running ? a.sim->time() : 0.0;
      event(a.abort_t, "abort", json({{"reason", a.abort_reason}}));
      a.machine.abort(now);
    }
    handleTransitions();
  }
  finishSession(now, "aborted", reason);
}

void Session::note(double now, const std::string& text) {
  event(eventTime(now), "note", json({{"text", text}}));
}

double Session::eventTime(double now) const {
  const bool in_trial = active_ && active_->sink_open;
  if (in_trial) return active_->sim ? active_->sim->time() : 0.0;
  return std::max(now, last_now_);
}

SessionWait Session::waitingFor() const {
  switch (phase_) {
    case SessionPhase::NotStarted:
      return SessionWait::Begin;
    case SessionPhase::Instructions:
      return SessionWait::Acknowledge;
    case SessionPhase::Break:
      return SessionWait::Deadline;
    case SessionPhase::Paused:
      return SessionWait::Resume;
    case SessionPhase::Finished:
      return SessionWait::Nothing;
    case SessionPhase::Trial:
      break;
  }
  const TrialPhase p = active_->machine.phase();
  if (p == TrialPhase::Ready) return SessionWait::Acknowledge;
  if (p == TrialPhase::Running) return active_->ending ? SessionWait::Deadline : SessionWait::Steps;
  return SessionWait::Deadline;
}

double Session::nextDeadline() const {
  if (phase_ == SessionPhase::Break) return break_end_;
  if (phase_ != SessionPhase::Trial || !active_) return kInf;
  if (active_->machine.phase() == TrialPhase::Running) return active_->ending ? last_now_ : kInf;
  return active_->machine.deadline();
}

bool Session::acceptsSteps() const {
  return phase_ == SessionPhase::Trial && active_ &&
         active_->machine.phase() == TrialPhase::Running && !active_->ending;
}

const sim::StepRecord& Session::step(double u) {
  if (!acceptsSteps()) throw std::logic_error("Session::step called while no trial is running");
  const sim::StepRecord& rec = active_->run->stepOnce(sim::Drive::Input, {u});
  afterStep(rec);
  return rec;
}

const sim::StepRecord& Session::stepModel() {
  if (!acceptsSteps())
    throw std::logic_error("Session::stepModel called while no trial is running");
  const sim::StepRecord& rec = active_->run->stepOnce(sim::Drive::Model);
  afterStep(rec);
  return rec;
}

void Session::afterStep(const sim::StepRecord& rec) {
  Active& a = *active_;
  sink_.sample(rec);
  if (auto e = a.criteria->afterStep(*a.run)) {
    a.ending = e;
    const char* kind = e->outcome == TrialOutcome::Fell        ? "fall"
                       : e->outcome == TrialOutcome::Succeeded ? "success"
                                                               : "timeout";
    event(e->t, kind, json({{"reason", e->reason}}));
  }
}

const sim::Simulation* Session::simulation() const {
  return active_ ? active_->sim.get() : nullptr;
}
const TrialStateMachine* Session::trial() const {
  return active_ ? &active_->machine : nullptr;
}
const TrialInfo* Session::trialInfo() const {
  return active_ ? &active_->info : nullptr;
}
const TrialSpec* Session::trialSpec() const {
  return active_ ? &active_->spec : nullptr;
}

const Block* Session::currentBlock() const {
  return block_ < protocol_.blocks.size() && phase_ != SessionPhase::NotStarted
             ? &protocol_.blocks[block_]
             : nullptr;
}

const std::string& Session::instructions() const {
  static const std::string none;
  const Block* b = currentBlock();
  return b != nullptr ? b->instructions : none;
}

}  // namespace balance::protocols
