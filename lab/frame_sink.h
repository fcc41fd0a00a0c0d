#pragma once
// `balancelab run ... --frames DIR`: PNG frames of every trial while a headless session runs.
// A TrialSink in front of the database: it passes every call on, and after each sample
// draws the frames the session's simulation now covers (lab/frame_renderer.h), into
// DIR/trial_NNNN/ (NNNN = the trial's index in the session). The frames are those
// `balancelab render --db DB --trial ID` gives for the same trial.

#include <functional>
#include <memory>
#include <string>

#include "lab/frame_renderer.h"
#include "protocols/session.h"
#include "protocols/trial_sink.h"

namespace balance::lab {

class FrameSink final : public protocols::TrialSink {
 public:
  // `session` gives the session whose simulation is drawn (it is made after this sink, which
  // it writes to).
  FrameSink(protocols::TrialSink& inner, std::string dir, FrameRendererOptions options,
            std::function<const protocols::Session*()> session);
  std::int64_t framesWritten() const { return total_frames_; }

  std::int64_t beginSession(const protocols::SessionInfo& s) override;
  std::int64_t beginTrial(const protocols::TrialInfo& t) override;
  void sample(const sim::StepRecord& r) override;
  void frame(const protocols::FrameRecord& f) override;
  void event(const protocols::EventRecord& e) override;
  void endTrial(const protocols::TrialResult& r) override;
  void endSession(const std::string& status) override;

 private:
  void closeTrial();

  protocols::TrialSink& inner_;
  std::string dir_;
  FrameRendererOptions options_;
  std::function<const protocols::Session*()> session_;
  int trial_index_ = 0;
  std::unique_ptr<FrameRenderer> renderer_;  // of the open trial (made at its first sample)
  std::int64_t total_frames_ = 0;
};

}  // namespace balance::lab
