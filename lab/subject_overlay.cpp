#include "lab/subject_overlay.h"

#include <algorithm>
#include <cmath>

namespace balance::lab {

std::string wrapText(const std::string& text, std::size_t width) {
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

std::string trialOfN(const protocols::TrialInfo* info, int trials_scheduled) {
  if (info == nullptr) return "";
  return "trial " + std::to_string(info->index) +
         (trials_scheduled > 0 ? " of " + std::to_string(trials_scheduled) : "") +
         (info->practice ? " (practice)" : "");
}

namespace {

std::string feedback(protocols::TrialOutcome out) {
  switch (out) {
    case protocols::TrialOutcome::Succeeded:
      return "well done";
    case protocols::TrialOutcome::Fell:
      return "it fell";
    case protocols::TrialOutcome::TimedOut:
      return "time is up";
    case protocols::TrialOutcome::Responded:  // a reaction trial's (its outcome is stored)
      return "done";
    default:
      return "trial stopped";
  }
}

// The overlay of a trial's own phases (ready, countdown, running, feedback, rest).
void trialPhaseOverlay(const protocols::Session& s, int trials_scheduled, double now,
                       ui::SceneOverlay& o) {
  using protocols::TrialPhase;
  const protocols::TrialStateMachine* m = s.trial();
  const TrialPhase p = m != nullptr ? m->phase() : TrialPhase::Ready;
  const std::string of_n = trialOfN(s.trialInfo(), trials_scheduled);
  if (p == TrialPhase::Ready) {
    o.message = of_n + "\nget ready";
  } else if (p == TrialPhase::Countdown) {
    o.message = of_n;
    const double left = m->phaseStart() + m->timing().countdown - now;
    o.countdown = std::to_string(std::max(1, static_cast<int>(std::ceil(left - 1e-9))));
    // A reaction trial's countdown is the fixation cross (lab/reaction_view.h), no digits.
    const protocols::Block* b = s.currentBlock();
    if (b != nullptr && b->reaction) o.countdown.clear();
  } else if (p == TrialPhase::Running) {
    // Nothing over the plant while the subject balances.
  } else if (p == TrialPhase::Feedback) {
    o.message = feedback(m->outcome());
  } else {
    o.hide_plant = true;
    o.message = "rest";
  }
}

}  // namespace

ui::SceneOverlay subjectOverlay(const protocols::Session& s, int trials_scheduled, double now,
                                Hold hold, std::optional<ui::TargetZone> target) {
  using protocols::SessionPhase;
  ui::SceneOverlay o;
  o.target = std::move(target);
  switch (s.phase()) {
    case SessionPhase::NotStarted:
      o.hide_plant = true;
      break;
    case SessionPhase::Instructions:
      o.hide_plant = true;
      o.message = wrapText(s.instructions(), kMessageLineChars);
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
      o.message = s.status() == "completed" ? "the session is complete: thank you"
                                            : "the session has ended";
      break;
    case SessionPhase::Trial:
      trialPhaseOverlay(s, trials_scheduled, now, o);
      break;
  }
  if (hold != Hold::None) {
    o.message = hold == Hold::DeviceLost ? "paused: the controller was disconnected" : "paused";
    o.countdown.clear();
  }
  return o;
}

}  // namespace balance::lab
