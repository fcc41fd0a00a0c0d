#include "protocols/headless_runner.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace balance::protocols {

namespace {

// Steps between polls of stop_requested and of the clock.
constexpr int kStepsPerPoll = 64;

void stepOnce(Session& s, const HeadlessOptions& o) {
  if (o.script != nullptr) {
    s.step(o.script->at(s.simulation()->time()));
  } else {
    s.stepModel();
  }
}

}  // namespace

void runHeadless(Session& s, const HeadlessOptions& o) {
  double now = o.clock != nullptr ? o.clock->now() : 0.0;
  const double origin = now;
  s.begin(0.0);
  const auto sessionTime = [&] { return o.clock != nullptr ? o.clock->now() - origin : now; };
  while (!s.finished()) {
    if (o.stop_requested && o.stop_requested()) {
      s.abortSession(sessionTime(), "stopped (interrupt)");
      break;
    }
    switch (s.waitingFor()) {
      case SessionWait::Begin:
        s.begin(sessionTime());
        break;
      case SessionWait::Acknowledge:
        s.acknowledge(sessionTime());
        break;
      case SessionWait::Resume:
        s.resume(sessionTime());
        break;
      case SessionWait::Nothing:
        return;
      case SessionWait::Deadline: {
        const double d = s.nextDeadline();
        if (!std::isfinite(d))
          throw std::logic_error("session waits for a deadline that never comes");
        if (o.clock != nullptr) {
          o.clock->sleepUntil(origin + d);
        } else {
          now = std::max(now, d);
        }
        s.advance(sessionTime());
        break;
      }
      case SessionWait::Response: {
        const ReactionState& r = *s.reaction();
        const double start = r.running_start;
        const auto waitTo = [&](double t) {
          if (o.clock != nullptr) {
            o.clock->sleepUntil(origin + t);
          } else {
            now = std::max(now, t);
          }
        };
        double onset = kNoTime;
        std::int64_t frame = -1;
        if (!r.plan.catch_trial) {
          frame = static_cast<std::int64_t>(std::ceil(r.plan.foreperiod * kHeadlessFrameHz - 1e-9));
          onset = static_cast<double>(frame) / kHeadlessFrameHz;
        }
        double response = kNoTime;
        int direction = 0;
        if (o.script != nullptr) {
          if (const auto c = o.script->firstResponse()) {
            response = c->t;
            direction = r.spec.kind == ReactionSpec::Kind::Choice ? c->direction : 0;
          }
        } else if (!r.plan.catch_trial) {
          response = onset + r.plan.model_rt;
          direction = r.plan.model_direction;
        }
        const double end = reactionWindowEnd(r.spec, r.plan, onset);
        const bool responds = !std::isnan(response) && response < end;
        // Events in time order: a response before the onset frame ends the trial without it.
        if (!std::isnan(onset) && !(responds && response < onset)) {
          waitTo(start + onset);
          s.reactionFrame(frame, start + onset, true);
        }
        if (responds) {
          waitTo(start + response);
          s.respond(start + response, direction);
        } else {
          waitTo(start + end);
        }
        s.advance(sessionTime());
        break;
      }
      case SessionWait::Steps: {
        const sim::Simulation& sim = *s.simulation();
        const double start = s.trial()->phaseStart();  // session time the running phase began
        if (o.clock == nullptr) {
          for (int i = 0; i < kStepsPerPoll && s.acceptsSteps(); ++i) stepOnce(s, o);
          now = std::max(now, start + sim.time());
        } else {
          // Paced: step while the physics is behind the clock, then sleep to the next step.
          const double behind = sessionTime() - start;
          for (int i = 0; i < kStepsPerPoll && s.acceptsSteps() && sim.time() < behind; ++i) {
            stepOnce(s, o);
          }
          if (s.acceptsSteps() && sim.time() >= behind)
            o.clock->sleepUntil(origin + start + sim.time());
        }
        if (!s.acceptsSteps()) s.advance(o.clock == nullptr ? now : sessionTime());
        break;
      }
    }
  }
}

}  // namespace balance::protocols
