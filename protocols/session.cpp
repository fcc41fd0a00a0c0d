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
  std::optional<ReactionState> reaction;  // reaction trials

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
      if (b.reaction) continue;  // the reaction model has defaults (protocols/reaction.h)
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
  std::optional<ReactionState> reaction;
  if (blk.reaction) {
    reaction.emplace();
    reaction->spec = *blk.reaction;
    reaction->plan = planReaction(*blk.reaction, next.trial.seed);
    if (!blk.reaction->feedback) spec.timing.feedback = 0.0;
  }
  active_ = std::make_unique<Active>(std::move(info), std::move(spec), next);
  active_->reaction = std::move(reaction);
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
  if (!a.reaction) {  // a reaction trial records its physics but runs none
    a.sim = std::make_unique<sim::Simulation>(r.plant, r.spec);
    a.run.emplace(*a.sim, sim::durationSteps(a.info.config.duration, a.sim->dt()));
    a.criteria.emplace(a.spec, a.sim->plant(), a.sim->dt());
  }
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
        if (a.reaction) {
          a.reaction->running_start = t.at;
          const ReactionPlan& p = a.reaction->plan;
          event(0.0, "start",
                json({{"trial", a.info.index},
                      {"seed", a.info.config.seed},
                      {"task", reactionKindName(a.reaction->spec.kind)},
                      {"foreperiod_s", p.foreperiod},
                      {"catch", p.catch_trial}}));
        } else {
          onRunning();
        }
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
  } else if (a.ending) {
    r.survival_s = a.ending->t;
    r.reason = a.ending->reason;
  }
  if (a.reaction) {
    r.reaction = reactionRecord();
    if (o != TrialOutcome::Aborted) r.outcome = r.reaction->outcome;
    r.survival_s = o == TrialOutcome::Aborted ? a.abort_t : a.reaction->decided_at;
    r.reason = o == TrialOutcome::Aborted ? a.abort_reason : "";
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
  if (a.reaction) {
    s.reaction = true;
    s.rt = r.reaction->rt;
  }

  const bool invalid = a.reaction && a.reaction->outcome && reactionInvalid(*a.reaction->outcome);
  if (invalid && a.reaction->spec.repeat_invalid) {
    Pending again = a.pending;
    ++again.attempt;
    again.trial.seed = trialSeed(info_.seed, again.trial.block, again.trial.slot, again.attempt);
    queue_.push_back(again);
  } else if (o == TrialOutcome::Aborted) {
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
        if (a.reaction && a.machine.phase() == TrialPhase::Running) {
          if (!a.reaction->outcome) decideReaction(now - a.reaction->running_start);
          if (a.reaction->outcome) {
            // Feedback starts when the outcome was decided (the response, or the window's
            // end), not at the call that notices: a jump-to-deadline caller sees the same.
            a.machine.finish(TrialOutcome::Responded,
                             a.reaction->running_start + a.reaction->decided_at);
            a.machine.update(now);
          }
        } else if (a.machine.phase() == TrialPhase::Running && a.ending) {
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
  if (a.reaction && p == TrialPhase::Running) a.abort_t = now - a.reaction->running_start;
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
    if (a.reaction && a.reaction->outcome && a.machine.phase() == TrialPhase::Running) {
      a.machine.finish(TrialOutcome::Responded, now);  // it did finish: keep its outcome
    } else if (a.ending) {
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
  if (in_trial && active_->reaction) {
    const double start = active_->reaction->running_start;
    return std::isnan(start) ? 0.0 : std::max(0.0, std::max(now, last_now_) - start);
  }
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
  if (p == TrialPhase::Running && active_->reaction)
    return active_->reaction->outcome ? SessionWait::Deadline : SessionWait::Response;
  if (p == TrialPhase::Running) return active_->ending ? SessionWait::Deadline : SessionWait::Steps;
  return SessionWait::Deadline;
}

double Session::nextDeadline() const {
  if (phase_ == SessionPhase::Break) return break_end_;
  if (phase_ != SessionPhase::Trial || !active_) return kInf;
  if (active_->machine.phase() == TrialPhase::Running && active_->reaction) {
    const ReactionState& r = *active_->reaction;
    return r.outcome ? std::max(last_now_, r.running_start + r.decided_at)
                     : r.running_start + r.windowEnd();
  }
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

const ReactionState* Session::reaction() const {
  if (phase_ != SessionPhase::Trial || !active_ || !active_->reaction) return nullptr;
  if (active_->machine.phase() != TrialPhase::Running) return nullptr;
  return &*active_->reaction;
}

bool Session::stimulusDue(double t) const {
  const ReactionState* r = reaction();
  if (r == nullptr || r->plan.catch_trial || r->outcome) return false;
  return !std::isnan(r->onset) || t >= r->running_start + r->plan.foreperiod;
}

void Session::reactionFrame(std::int64_t index, double flip, bool stimulus_drawn) {
  if (reaction() == nullptr || !stimulus_drawn) return;
  ReactionState& r = *active_->reaction;
  if (!std::isnan(r.onset) || r.outcome) return;
  r.onset = flip - r.running_start;
  r.onset_frame = index;
  event(r.onset, "stimulus",
        json({{"frame", index},
              {"onset_s", r.onset},
              {"stimulus", r.plan.stimulus == 0  ? "disc"
                           : r.plan.stimulus < 0 ? "left"
                                                 : "right"},
              {"late_s", r.onset - r.plan.foreperiod}}));
}

void Session::respond(double t, int direction) {
  if (reaction() == nullptr) return;
  ReactionState& r = *active_->reaction;
  if (r.outcome || !std::isnan(r.response)) return;
  r.response = t - r.running_start;
  r.direction = direction;
  event(r.response, "response", json({{"t", r.response}, {"direction", direction}}));
  decideReaction(std::max(r.response, last_now_ - r.running_start));
}

void Session::decideReaction(double trial_now) {
  ReactionState& r = *active_->reaction;
  const auto o = classifyReaction(r.spec, r.plan, r.onset, r.response, r.direction, trial_now);
  if (!o) return;
  r.outcome = o;
  const bool responded = *o != ReactionOutcome::Miss && *o != ReactionOutcome::CorrectRejection;
  r.decided_at = responded ? r.response : r.windowEnd();
  nlohmann::ordered_json j{{"outcome", reactionOutcomeName(*o)}};
  const ReactionRecord rec = reactionRecord();
  j["rt_s"] = std::isnan(rec.rt) ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(rec.rt);
  event(r.decided_at, "reaction", json(j));
}

ReactionRecord Session::reactionRecord() const {
  const ReactionState& r = *active_->reaction;
  ReactionRecord rec;
  rec.task = reactionKindName(r.spec.kind);
  rec.catch_trial = r.plan.catch_trial;
  rec.stimulus = r.plan.catch_trial     ? "none"
                 : r.plan.stimulus == 0 ? "disc"
                 : r.plan.stimulus < 0  ? "left"
                                        : "right";
  rec.foreperiod = r.plan.foreperiod;
  rec.onset_t = r.onset;
  rec.onset_frame = r.onset_frame;
  rec.response_t = r.response;
  if (!std::isnan(r.response)) {
    rec.response = r.direction == 0 ? "button" : r.direction < 0 ? "left" : "right";
  }
  if (!std::isnan(r.response) && !std::isnan(r.onset)) rec.rt = r.response - r.onset;
  if (r.outcome) {
    rec.outcome = reactionOutcomeName(*r.outcome);
    rec.correct =
        *r.outcome == ReactionOutcome::Correct || *r.outcome == ReactionOutcome::CorrectRejection;
    rec.anticipation = *r.outcome == ReactionOutcome::Anticipation;
    rec.miss = *r.outcome == ReactionOutcome::Miss;
  } else {
    rec.outcome = "aborted";
  }
  return rec;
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
