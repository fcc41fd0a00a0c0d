#pragma once
// `balancelab window`: one trial described by options, as a protocol of one block with one
// condition and one repetition, so the window runs it in the one real-time loop
// (lab/session_loop.h) and the trial ends by the protocol's trial criteria, exactly as a
// headless session's would: a fall ends it `fell`, reaching its duration `succeeded` (the
// survive criterion). No countdown and no rest: the trial starts with the window; its
// outcome stays on screen for `feedback` seconds, then the session's end is shown.

#include <cstdint>
#include <string>

#include "protocols/protocol.h"
#include "protocols/trial_sink.h"
#include "sim/trial_config.h"

namespace balance::lab {

inline constexpr double kOneTrialFeedbackSeconds = 2.0;  // the outcome on screen

// The protocol; `study` names it in the session's record. Aborting the trial (the console's
// Restart) runs it again (repeat_aborted).
protocols::Protocol oneTrialProtocol(const sim::TrialConfig& trial, const std::string& study);

// Where `balancelab window`'s session goes: nowhere (it keeps no database; a pilot that must
// be recorded runs `run --window`). Ids count up as a store's would.
class DiscardSink final : public protocols::TrialSink {
 public:
  std::int64_t beginSession(const protocols::SessionInfo&) override { return 1; }
  std::int64_t beginTrial(const protocols::TrialInfo&) override { return ++trials_; }
  void sample(const sim::StepRecord&) override {}
  void frame(const protocols::FrameRecord&) override {}
  void event(const protocols::EventRecord&) override {}
  void endTrial(const protocols::TrialResult&) override {}
  void endSession(const std::string&) override {}

 private:
  std::int64_t trials_ = 0;
};

}  // namespace balance::lab
