#include "lab/frame_sink.h"

#include <cstdio>
#include <filesystem>

#include "lab/target_zone.h"

namespace balance::lab {

FrameSink::FrameSink(protocols::TrialSink& inner, std::string dir, FrameRendererOptions options,
                     std::function<const protocols::Session*()> session)
    : inner_(inner),
      dir_(std::move(dir)),
      options_(std::move(options)),
      session_(std::move(session)) {}

std::int64_t FrameSink::beginSession(const protocols::SessionInfo& s) {
  return inner_.beginSession(s);
}

std::int64_t FrameSink::beginTrial(const protocols::TrialInfo& t) {
  closeTrial();
  trial_index_ = t.index;
  return inner_.beginTrial(t);
}

void FrameSink::sample(const sim::StepRecord& r) {
  inner_.sample(r);
  const protocols::Session* session = session_ ? session_() : nullptr;
  const sim::Simulation* sim = session != nullptr ? session->simulation() : nullptr;
  if (sim == nullptr) return;
  if (!renderer_) {
    char name[32];
    std::snprintf(name, sizeof name, "trial_%04d", trial_index_);
    FrameRendererOptions o = options_;
    o.to = std::min(o.to, session->trialInfo()->config.duration);
    if (!o.overlay.target && session->trialSpec() != nullptr) {
      o.overlay.target = targetZoneOf(*session->trialSpec(), sim->plant());
    }
    renderer_ = std::make_unique<FrameRenderer>(sim->plant(),
                                                (std::filesystem::path(dir_) / name).string(), o);
    // Frame 0 (t = 0) is drawn now: the history holds the state at 0 and after the step.
  }
  renderer_->renderDue(*sim);
}

void FrameSink::frame(const protocols::FrameRecord& f) {
  inner_.frame(f);
}
void FrameSink::event(const protocols::EventRecord& e) {
  inner_.event(e);
}

void FrameSink::endTrial(const protocols::TrialResult& r) {
  closeTrial();
  inner_.endTrial(r);
}

void FrameSink::endSession(const std::string& status) {
  closeTrial();
  inner_.endSession(status);
}

void FrameSink::closeTrial() {
  if (!renderer_) return;
  renderer_->finish();
  total_frames_ += renderer_->frames();
  renderer_.reset();
}

}  // namespace balance::lab
